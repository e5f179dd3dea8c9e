"""Vector relational functions, GLSL 4.60 §8.7.

Comparisons are component-wise on float, int, uint (and, for ``equal`` / ``notEqual``,
bool) vectors ``(..., n)`` broadcast together, and return bool arrays of the broadcast
shape. The operands are first brought to one base type as GLSL's implicit conversions do
(``_args.gentype``). ``any`` and ``all`` reduce a bvec ``(..., n)`` to a GLSL bool per
element, shape ``(..., 1)``. GLSL's ``not`` is a Python keyword: softgl calls it ``not_``.
A comparison with NaN is false (``notEqual`` true), as in IEEE arithmetic.
"""
from __future__ import annotations

import numpy as np

from ._args import components, unify
from .trace import Traced, traceable


def _compare(op, kinds, x, y):
    x, y = unify(kinds, x=x, y=y)
    return op(x, y)[()]


def _bvec(name, x) -> np.ndarray:
    a = x if isinstance(x, Traced) else np.asarray(x)
    if a.dtype != np.bool_:
        raise TypeError(f"{name}: expected a bool vector, got dtype {a.dtype}")
    if a.ndim == 0:
        raise ValueError(f"{name}: expected shape (..., n), got a scalar")
    components(name, a)
    return a


@traceable
def lessThan(x, y):
    """``x < y`` per component (§8.7)."""
    return _compare(np.less, "fiu", x, y)


@traceable
def lessThanEqual(x, y):
    """``x <= y`` per component (§8.7)."""
    return _compare(np.less_equal, "fiu", x, y)


@traceable
def greaterThan(x, y):
    """``x > y`` per component (§8.7)."""
    return _compare(np.greater, "fiu", x, y)


@traceable
def greaterThanEqual(x, y):
    """``x >= y`` per component (§8.7)."""
    return _compare(np.greater_equal, "fiu", x, y)


@traceable
def equal(x, y):
    """``x == y`` per component, for float, int, uint or bool vectors (§8.7)."""
    return _compare(np.equal, "fiub", x, y)


@traceable
def notEqual(x, y):
    """``x != y`` per component, for float, int, uint or bool vectors (§8.7)."""
    return _compare(np.not_equal, "fiub", x, y)


@traceable
def any(x):
    """True where any component of the bvec ``x`` is true (§8.7) -> ``(..., 1)`` bool."""
    return np.any(_bvec("x", x), axis=-1, keepdims=True)


@traceable
def all(x):
    """True where every component of the bvec ``x`` is true (§8.7) -> ``(..., 1)`` bool."""
    return np.all(_bvec("x", x), axis=-1, keepdims=True)


@traceable
def not_(x):
    """GLSL's ``not(x)``: the component-wise complement of the bvec ``x`` (§8.7)."""
    return np.logical_not(_bvec("x", x))
