"""Common functions, GLSL 4.60 §8.3.

Component-wise on any shape (vectors ``(..., n)`` or per-element scalars ``(..., 1)``
broadcast together). Float functions take and return float32. Where GLSL also has int
and uint overloads (abs, sign, min, max, clamp, mix with a bool selector) the base type
follows the arguments (``_args.gentype``): int32 and uint32 arrays stay integers and
wrap around as GLSL's do. NaN propagates per element.
"""
from __future__ import annotations

import numpy as np

from ._args import as_float32, broadcast, gentype, in_float64, integer, quiet, unify
from .trace import Traced, traceable


@traceable
def abs(x):
    """Absolute value of a float or int (§8.3); int wraps: ``abs(int32(-2**31)) == -2**31``."""
    (x,) = gentype("fi", x=x)
    return np.abs(x)


@traceable
def sign(x):
    """1 if x > 0, 0 if x == 0, -1 if x < 0, for float or int (§8.3); NaN stays NaN.

    ``sign(-0.0)`` is +0.0 (the zero branch computes ``x + 0.0``), on the eager and the
    compiled path alike.
    """
    (x,) = gentype("fi", x=x)
    if x.dtype != np.float32:
        return np.sign(x)
    with quiet():
        return np.where(x > 0.0, 1.0, np.where(x < 0.0, -1.0, x + 0.0))[()]


@traceable
def floor(x):
    """Nearest integer <= x (§8.3)."""
    return np.floor(as_float32("x", x))


@traceable
def ceil(x):
    """Nearest integer >= x (§8.3)."""
    return np.ceil(as_float32("x", x))


@traceable
def trunc(x):
    """Nearest integer whose absolute value is <= |x| (§8.3); keeps the sign of zero."""
    return np.trunc(as_float32("x", x))


@traceable
def round(x):
    """Nearest integer (§8.3); halves round to even, as ``roundEven`` and llvmpipe do.

    GLSL lets ``round`` pick either direction for a half; softgl picks one rule for both
    functions: ``round(2.5) == 2.0``, ``round(-0.5) == -0.0``.
    """
    return np.rint(as_float32("x", x))


@traceable
def roundEven(x):
    """Nearest integer; a half rounds to the even neighbour: ``roundEven(1.5) == roundEven(2.5) == 2`` (§8.3)."""
    return np.rint(as_float32("x", x))


@traceable
def modf(x):
    """``(x - trunc(x), trunc(x))`` (§8.3): a tuple (fraction, whole part), both float32 with the sign of x.

    GLSL returns the fraction and writes the whole part to an ``out`` argument; here both
    are returned. For ±inf the fraction is NaN (inf - inf).
    """
    x = as_float32("x", x)
    whole = np.trunc(x)
    with quiet():
        return x - whole, whole


@traceable
def fract(x):
    """``x - floor(x)`` (§8.3), in [0, 1) up to float32 rounding.

    For tiny negative x the float32 subtraction rounds to exactly 1.0, as it does on a
    GPU: ``fract(-1e-9) == 1.0``.
    """
    x = as_float32("x", x)
    with quiet():
        return x - np.floor(x)


@traceable
def mod(x, y):
    """``x - y * floor(x / y)`` (§8.3): the sign of y, not C's fmod.

    >>> float(mod(-1.0, 3.0)), float(mod(5.5, -2.0))
    (2.0, -0.5)
    """
    x, y = broadcast(x=as_float32("x", x), y=as_float32("y", y))
    with quiet():
        return (x - y * np.floor(x / y))[()]


def _min(x, y):
    if _dtype(x) != np.float32:
        return np.minimum(x, y)
    return np.where(np.isnan(x) | np.less(y, x), y, x)


def _max(x, y):
    if _dtype(x) != np.float32:
        return np.maximum(x, y)
    return np.where(np.isnan(x) | np.greater(y, x), y, x)


def _dtype(x):
    # the float32 literal of a symbolic call is a Python float
    return np.dtype(np.float32) if isinstance(x, float) else x.dtype


@traceable
def min(x, y):
    """Component-wise minimum of float, int or uint: ``y < x ? y : x`` (§8.3).

    Where one operand is NaN the other is returned, as llvmpipe does (GLSL leaves NaN
    undefined; this is IEEE 754 minNum): ``x`` is replaced by ``y`` where ``x`` is NaN,
    and the formula returns ``x`` where ``y`` is. Between ±0 the formula returns ``x``.
    """
    x, y = unify(x=x, y=y)
    return _min(x, y)[()]


@traceable
def max(x, y):
    """Component-wise maximum of float, int or uint: ``x < y ? y : x`` (§8.3).

    NaN as in :func:`min`: the other operand is returned, ``max(NaN, -42.0) == -42.0``
    (llvmpipe's result), and ``max(NaN, NaN)`` is NaN. Between ±0 it returns ``x``.
    """
    x, y = unify(x=x, y=y)
    return _max(x, y)[()]


@traceable
def clamp(x, minVal, maxVal):
    """``min(max(x, minVal), maxVal)`` for float, int or uint (§8.3).

    GLSL leaves ``minVal > maxVal`` undefined; softgl evaluates the formula, so the
    result is ``maxVal`` there. With min and max's NaN rule, ``clamp(NaN, 0, 1) == 0``.
    """
    x, lo, hi = unify(x=x, minVal=minVal, maxVal=maxVal)
    return _min(_max(x, lo), hi)[()]


@traceable
def mix(x, y, a):
    """Linear blend ``x * (1 - a) + y * a`` (§8.3); a bool ``a`` selects ``y`` where true.

    The float form is the spec's formula, evaluated in float32, so ``mix(x, y, 1)`` is
    exactly ``y`` and ``mix(x, y, 0)`` exactly ``x`` for finite inputs. The selection
    form takes float, int, uint or bool ``x`` and ``y`` and keeps their type.
    """
    a_arr = a if isinstance(a, Traced) else np.asarray(a)
    if a_arr.dtype == np.bool_:
        x, y = gentype("fiub", x=x, y=y)
        x, y, a_arr = broadcast(x=x, y=y, a=a_arr)
        return np.where(a_arr, y, x)[()]
    x, y = as_float32("x", x), as_float32("y", y)
    x, y, a_arr = broadcast(x=x, y=y, a=as_float32("a", a))
    with quiet():
        return (x * (1.0 - a_arr) + y * a_arr)[()]


@traceable
def step(edge, x):
    """0.0 where ``x < edge``, else 1.0 (§8.3). A NaN in either gives 1.0, as the comparison is false."""
    edge, x = broadcast(edge=as_float32("edge", edge), x=as_float32("x", x))
    return np.where(x < edge, 0.0, 1.0).astype(np.float32)[()]


@traceable
def smoothstep(edge0, edge1, x):
    """Hermite step ``t*t*(3 - 2t)``, ``t = clamp((x - edge0)/(edge1 - edge0), 0, 1)`` (§8.3).

    GLSL leaves ``edge0 >= edge1`` undefined. softgl evaluates the formula: for
    ``edge0 > edge1`` that is a reversed step; for ``edge0 == edge1`` the quotient is
    ±inf (clamped to 0 or 1) or NaN at ``x == edge0``, which the clamp makes 0 (clamp's
    NaN rule, as for a NaN x: ``smoothstep(0, 1, NaN) == 0``, as on llvmpipe).
    """
    e0, e1, x = broadcast(edge0=as_float32("edge0", edge0), edge1=as_float32("edge1", edge1),
                          x=as_float32("x", x))
    with quiet():
        t = _min(_max((x - e0) / (e1 - e0), 0.0), 1.0)
        return (t * t * (3.0 - 2.0 * t))[()]


@traceable
def isnan(x):
    """True where x is a NaN (§8.3) -> bool, the shape of x."""
    return np.isnan(as_float32("x", x))


@traceable
def isinf(x):
    """True where x is +inf or -inf (§8.3) -> bool, the shape of x."""
    return np.isinf(as_float32("x", x))


@traceable
def floatBitsToInt(value):
    """The bits of float32 ``value`` as int32 (§8.3); NaN payloads and -0.0 are kept."""
    return as_float32("value", value).view(np.int32)


@traceable
def floatBitsToUint(value):
    """The bits of float32 ``value`` as uint32 (§8.3)."""
    return as_float32("value", value).view(np.uint32)


@traceable
def intBitsToFloat(value):
    """int32 bits read as a float32 (§8.3); a Python int or wider integer wraps to 32 bits first."""
    return integer("value", value).astype(np.int32).view(np.float32)


@traceable
def uintBitsToFloat(value):
    """uint32 bits read as a float32 (§8.3)."""
    return integer("value", value).astype(np.uint32).view(np.float32)


@traceable
def fma(a, b, c):
    """``a * b + c`` with a single rounding (§8.3), float32.

    The product of two float32 is exact in float64, so the sum is evaluated in float64
    and rounded to float32: the fused result except in rare double-rounding ties.
    """
    a, b, c = broadcast(a=as_float32("a", a), b=as_float32("b", b), c=as_float32("c", c))
    return in_float64(lambda a, b, c: a * b + c, a, b, c)[()]


@traceable
def frexp(x):
    """``(significand, exponent)`` with ``x == significand * 2**exponent`` (§8.3).

    The significand is float32 with magnitude in [0.5, 1.0) (0 for x == 0), the
    exponent int32. GLSL returns the exponent through an ``out`` argument; here the
    tuple holds both. For inf and NaN (undefined in GLSL) the significand is x and the
    exponent 0.
    """
    m, e = np.frexp(as_float32("x", x))
    return m, e.astype(np.int32)


@traceable
def ldexp(x, exp):
    """``x * 2**exp`` (§8.3): float32 x, integer exp; overflow gives ±inf (undefined in GLSL)."""
    x, e = broadcast(x=as_float32("x", x), exp=integer("exp", exp).astype(np.int32))
    with quiet():
        return np.ldexp(x, e)[()]
