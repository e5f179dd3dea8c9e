"""Argument checks at the public boundary of the GLSL builtins.

GLSL values are numpy arrays whose last axis holds the components; a per-element
``float`` is shape ``(..., 1)``. Every builtin converts its inputs here, so errors name
the argument and say what was expected.

The helpers also accept the compiler's symbolic values (:class:`.trace.Traced`), so that
one definition of each builtin serves the eager path and the tracer. In a symbolic call
a Python number stays a Python float (rounded to float32, as the eager conversion rounds
it), so the tracer makes it a literal of the kernel rather than a parameter.
"""
from __future__ import annotations

import numpy as np

from .trace import Traced, Unsupported, symbolic

_NUMERIC = "fiu"


def _number(x) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool)


def as_float32(name: str, x) -> np.ndarray:
    """Return ``x`` as a float32 array; raise TypeError naming ``name`` if not numeric."""
    if isinstance(x, Traced):
        if x.dtype.kind not in _NUMERIC:
            raise TypeError(f"{name}: expected a numeric array or float, got dtype {x.dtype}")
        return x.astype(np.float32)
    if _number(x) and symbolic():
        return float(np.float32(x))
    a = np.asarray(x)
    if a.dtype.kind not in _NUMERIC:
        raise TypeError(f"{name}: expected a numeric array or float, got dtype {a.dtype}")
    return a.astype(np.float32, copy=False)


def as_vector(name: str, x, sizes=(1, 2, 3, 4)) -> np.ndarray:
    """Return ``x`` as a float32 array whose last axis is a GLSL vector size.

    Where a float is allowed (1 in ``sizes``), a scalar (a uniform float) is shape ``(1,)``.
    """
    if isinstance(x, Traced):
        a = as_float32(name, x)
        if components(name, a) not in sizes:
            raise ValueError(f"{name}: expected shape (..., n) with n in {sizes}, got last axis {components(name, a)}")
        return a
    a = as_float32(name, np.asarray(x) if _number(x) else x)
    if a.ndim == 0 and 1 in sizes:
        a = a.reshape(1)
    if a.ndim == 0 or a.shape[-1] not in sizes:
        got = "a scalar" if a.ndim == 0 else f"last axis {a.shape[-1]}"
        raise ValueError(f"{name}: expected shape (..., n) with n in {sizes}, got {got}")
    return a


def components(name: str, x) -> int:
    """The size of the last (component) axis of ``x``: 1 for a scalar.

    A symbolic value of one value per fragment (the eager ``(k,)``) has no component axis
    the tracer can know: its eager meaning depends on k.
    """
    if isinstance(x, Traced):
        if not x.vshape:
            raise Unsupported(f"{name}: a (k,) per-fragment array as a GLSL vector (its size is k)")
        return x.vshape[-1]
    return np.shape(x)[-1] if np.ndim(x) else 1


def broadcast(**arrays: np.ndarray) -> list[np.ndarray]:
    """Broadcast the named arrays together; raise ValueError naming them if they clash.

    A symbolic value broadcasts in each operation that meets it, so with one among the
    arrays they are returned as they are.
    """
    if any(isinstance(v, Traced) for v in arrays.values()):
        return list(arrays.values())
    try:
        return list(np.broadcast_arrays(*arrays.values()))
    except ValueError:
        shapes = ", ".join(f"{k} {np.shape(v)}" for k, v in arrays.items())
        raise ValueError(f"shapes do not broadcast: {shapes}") from None


def broadcast_leading(*parts):
    """Broadcast the arrays over every axis but the last (the components); symbolic values
    broadcast in the operations that meet them, so with one among them nothing is done."""
    if any(isinstance(p, Traced) for p in parts):
        return list(parts)
    lead = np.broadcast_shapes(*(p.shape[:-1] for p in parts))
    return [np.broadcast_to(p, lead + p.shape[-1:]) for p in parts]


def same_size(a_name: str, a: np.ndarray, b_name: str, b: np.ndarray) -> None:
    """Require two vectors to have the same component count (GLSL genType rule)."""
    n, m = components(a_name, a), components(b_name, b)
    if n != m:
        raise ValueError(f"{a_name} has {n} components but {b_name} has {m}")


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
    arrays = {k: v if isinstance(v, Traced) else np.asarray(v) for k, v in named.items()}
    strong = set()
    for k, v in named.items():
        a = arrays[k]
        kind = "b" if a.dtype == np.bool_ else a.dtype.kind
        typed = isinstance(v, (np.ndarray, np.generic, Traced)) or kind in "fb"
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
    if symbolic():
        return [_literal(v, target) if _number(v) or isinstance(v, bool) else arrays[k].astype(target)
                for k, v in named.items()]
    return [a.astype(target, copy=False) for a in arrays.values()]


def _literal(v, target: np.dtype):
    """A Python number of a symbolic call in the base type ``target``, still a Python number."""
    return np.asarray(v).astype(target).item()


def unify(kinds: str = "fiu", **named) -> list[np.ndarray]:
    """:func:`gentype`, then :func:`broadcast`: the named arguments in one type and one shape."""
    return broadcast(**dict(zip(named, gentype(kinds, **named))))


def integer(name: str, x) -> np.ndarray:
    """``x`` as int32 or uint32 (a Python int is int32); TypeError naming ``name`` otherwise."""
    return gentype("iu", **{name: x})[0]


def in_float64(fn, *xs: np.ndarray) -> np.ndarray:
    """``fn`` evaluated in float64 and rounded once to float32.

    Traced, the same code makes float64 nodes of the compiled kernel, so both paths
    return the correctly rounded float32 result, not two float32 libraries' differing
    last bits.
    """
    with quiet():
        return fn(*(x if isinstance(x, float) else x.astype(np.float64) for x in xs)).astype(np.float32)
