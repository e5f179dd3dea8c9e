"""softgl's builtins on piglit's own test vectors and tolerances (generated_tests/builtin_function.py).

Runs only where ``SOFTGL_PIGLIT`` names a piglit checkout (its generator needs only
numpy); nothing of piglit is stored here. piglit's check: a float result passes where
the Euclidean norm of (result - expected) is <= its tolerance (the whole matrix for a
matrix), an int, uint or bool result where it is equal. piglit's matrices are numpy
(row, column) arrays: softgl's (C, R) layout is their transpose.
"""
import functools
import importlib.util
import os
from pathlib import Path

import numpy as np
import pytest

import softgl as sg

FUNCTIONS = ["radians", "degrees", "sin", "cos", "tan", "asin", "acos", "atan", "sinh", "cosh", "tanh",
             "asinh", "acosh", "atanh", "pow", "exp", "log", "exp2", "log2", "sqrt", "inversesqrt", "abs",
             "sign", "floor", "trunc", "round", "roundEven", "ceil", "fract", "mod", "min", "max", "clamp",
             "mix", "step", "smoothstep", "length", "distance", "dot", "cross", "normalize", "faceforward",
             "reflect", "refract", "matrixCompMult", "outerProduct", "transpose", "determinant", "inverse",
             "lessThan", "lessThanEqual", "greaterThan", "greaterThanEqual", "equal", "notEqual", "any", "all",
             "not", "op-mult"]


@functools.lru_cache(maxsize=1)
def _piglit():
    root = os.environ.get("SOFTGL_PIGLIT")
    path = Path(root or "") / "generated_tests" / "builtin_function.py"
    if not root or not path.is_file():
        pytest.skip("set SOFTGL_PIGLIT to a piglit checkout to run piglit's builtin vectors")
    spec = importlib.util.spec_from_file_location("piglit_builtin_function", path)
    module = importlib.util.module_from_spec(spec)
    with np.errstate(all="ignore"):            # its int vectors overflow on purpose
        spec.loader.exec_module(module)
    return module


def _softgl_value(bf, v):
    if bf.glsl_type_of(v).is_matrix:
        return np.ascontiguousarray(np.asarray(v, np.float32).T)
    a = np.asarray(v)
    return a.astype(np.float32) if a.dtype.kind == "f" else a


def _function(sig):
    if sig.name != "op-mult":
        return getattr(sg, "not_" if sig.name == "not" else sig.name)
    a, b = sig.argtypes
    kind = "mat*mat" if a.is_matrix and b.is_matrix else "mat*vec" if a.is_matrix else "vec*mat"
    return lambda x, y: sg.mul(x, y, kind=kind)


def _signatures(bf, name):
    for sig, vectors in bf.test_suite.items():
        types = (sig.rettype,) + tuple(sig.argtypes)
        if sig.name != name or sig.extension or any(t.name.startswith(("d", "i64", "u64")) for t in types):
            continue
        matrix_product = any(t.is_matrix for t in sig.argtypes) and not any(t.is_scalar for t in sig.argtypes)
        if name == "op-mult" and not matrix_product:
            continue
        yield sig, vectors


@pytest.mark.parametrize("name", FUNCTIONS)
def test_piglit_vectors_pass_piglit_tolerance(name):
    bf = _piglit()
    failures, count = [], 0
    for sig, vectors in _signatures(bf, name):
        fn = _function(sig)
        for tv in vectors:
            count += 1
            got = np.asarray(fn(*[_softgl_value(bf, a) for a in tv.arguments]))
            if sig.rettype.is_matrix:
                got = got.T
            got = got.reshape(np.shape(tv.result))
            expected = np.asarray(tv.result)
            if expected.dtype.kind == "f":
                ok = got.dtype == np.float32 and np.linalg.norm(got - expected.astype(np.float64)) <= tv.tolerance
            else:
                ok = got.dtype.kind == expected.dtype.kind and np.array_equal(got, expected)
            if not ok:
                failures.append((sig.argtypes, tv.arguments, tv.result, got))
    assert count > 0
    assert not failures, f"{len(failures)} of {count} fail: {failures[:3]}"
