"""Argument checks at the public boundary of the GLSL builtins.

GLSL values are numpy arrays whose last axis holds the components; a per-element
``float`` is shape ``(..., 1)``. Every builtin converts its inputs here, so errors name
the argument and say what was expected.
"""
from __future__ import annotations

import numpy as np

_NUMERIC = "fiu"


def as_float32(name: str, x) -> np.ndarray:
    """Return ``x`` as a float32 array; raise TypeError naming ``name`` if not numeric."""
    a = np.asarray(x)
    if a.dtype.kind not in _NUMERIC:
        raise TypeError(f"{name}: expected a numeric array or float, got dtype {a.dtype}")
    return a.astype(np.float32, copy=False)


def as_vector(name: str, x, sizes=(1, 2, 3, 4)) -> np.ndarray:
    """Return ``x`` as a float32 array whose last axis is a GLSL vector size.

    Where a float is allowed (1 in ``sizes``), a scalar (a uniform float) is shape ``(1,)``.
    """
    a = as_float32(name, x)
    if a.ndim == 0 and 1 in sizes:
        a = a.reshape(1)
    if a.ndim == 0 or a.shape[-1] not in sizes:
        got = "a scalar" if a.ndim == 0 else f"last axis {a.shape[-1]}"
        raise ValueError(f"{name}: expected shape (..., n) with n in {sizes}, got {got}")
    return a


def broadcast(**arrays: np.ndarray) -> list[np.ndarray]:
    """Broadcast the named arrays together; raise ValueError naming them if they clash."""
    try:
        return list(np.broadcast_arrays(*arrays.values()))
    except ValueError:
        shapes = ", ".join(f"{k} {np.shape(v)}" for k, v in arrays.items())
        raise ValueError(f"shapes do not broadcast: {shapes}") from None


def same_size(a_name: str, a: np.ndarray, b_name: str, b: np.ndarray) -> None:
    """Require two vectors to have the same component count (GLSL genType rule)."""
    if a.shape[-1] != b.shape[-1]:
        raise ValueError(f"{a_name} has {a.shape[-1]} components but {b_name} has {b.shape[-1]}")


def quiet():
    """numpy error state for GLSL arithmetic: Inf and NaN are results, not errors."""
    return np.errstate(all="ignore")


_BASE = {"f": np.dtype(np.float32), "i": np.dtype(np.int32), "u": np.dtype(np.uint32),
         "b": np.dtype(np.bool_)}
_KIND_NAMES = {"f": "float", "i": "int", "u": "uint", "b": "bool"}


def gentype(kinds: str = "fiu", **named) -> list[np.ndarray]:
    """Convert the named arguments to one GLSL base type: float32, int32, uint32 or bool.

    ``kinds`` lists the base types the function has overloads for ("f", "i", "u", "b").
    numpy arrays and numpy scalars decide the type: any float makes every argument
    float32; otherwise any unsigned makes uint32 (GLSL converts int to uint implicitly),
    otherwise int32; bool only meets bool. Python numbers are untyped literals and take
    the others' type; Python ints alone are int32 where the function has no float
    overload and float32 where it has one. Wider integers wrap to 32 bits, as GLSL's do.
    """
    arrays = {k: np.asarray(v) for k, v in named.items()}
    strong = set()
    for k, v in named.items():
        a = arrays[k]
        kind = "b" if a.dtype == np.bool_ else a.dtype.kind
        typed = isinstance(v, (np.ndarray, np.generic)) or kind in "fb"
        if kind not in _BASE or (kind not in kinds if typed else not set(kinds) & set("fiu")):
            allowed = ", ".join(_KIND_NAMES[c] for c in kinds)
            raise TypeError(f"{k}: expected a {allowed} value, got dtype {a.dtype}")
        if typed:
            strong.add(kind)
    if "b" in strong and any(a.dtype != np.bool_ for a in arrays.values()):
        raise TypeError("bool arguments cannot be mixed with numbers: "
                        + ", ".join(f"{k} {a.dtype}" for k, a in arrays.items()))
    if not strong:
        strong = {"b"} if all(a.dtype == np.bool_ for a in arrays.values()) else {"i" if "f" not in kinds else "f"}
    target = next(_BASE[c] for c in "fubi" if c in strong)
    return [a.astype(target, copy=False) for a in arrays.values()]


def unify(kinds: str = "fiu", **named) -> list[np.ndarray]:
    """:func:`gentype`, then :func:`broadcast`: the named arguments in one type and one shape."""
    return broadcast(**dict(zip(named, gentype(kinds, **named))))


def integer(name: str, x) -> np.ndarray:
    """``x`` as int32 or uint32 (a Python int is int32); TypeError naming ``name`` otherwise."""
    return gentype("iu", **{name: x})[0]


def in_float64(fn, *xs: np.ndarray) -> np.ndarray:
    """``fn`` evaluated in float64 and rounded once to float32.

    The compiled kernels evaluate these functions the same way (softgl.compile.builtins),
    so both paths return the correctly rounded float32 result, not two float32
    libraries' differing last bits.
    """
    with quiet():
        return fn(*(x.astype(np.float64) for x in xs)).astype(np.float32)
