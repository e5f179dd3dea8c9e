"""Angle and trigonometry functions, GLSL 4.60 §8.1.

Component-wise on any shape; float32 in, float32 out. Out-of-domain inputs
(``asin(2)``, ``acosh(0.5)``, ``atanh(2)``) give NaN, as GLSL leaves them undefined.
The transcendental functions are evaluated in float64 and rounded once to float32
(``_args.in_float64``), as the compiled kernels evaluate them, so both paths give the
same, correctly rounded bits (float32 libraries differ in the last one).
"""
from __future__ import annotations

import numpy as np

from ._args import as_float32, broadcast, in_float64, quiet
from .trace import traceable

# float32 values as Python floats: literals of a compiled kernel
_DEG_PER_RAD = float(np.float32(180.0 / np.pi))
_RAD_PER_DEG = float(np.float32(np.pi / 180.0))


@traceable
def radians(degrees):
    """``radians(d) = pi/180 * d`` (§8.1)."""
    with quiet():
        return as_float32("degrees", degrees) * _RAD_PER_DEG


@traceable
def degrees(radians):
    """``degrees(r) = 180/pi * r`` (§8.1)."""
    with quiet():
        return as_float32("radians", radians) * _DEG_PER_RAD


@traceable
def sin(angle):
    """Sine, component-wise (§8.1)."""
    return in_float64(np.sin, as_float32("angle", angle))


@traceable
def cos(angle):
    """Cosine, component-wise (§8.1)."""
    return in_float64(np.cos, as_float32("angle", angle))


@traceable
def tan(angle):
    """Tangent, component-wise (§8.1)."""
    return in_float64(np.tan, as_float32("angle", angle))


@traceable
def asin(x):
    """Arc sine in [-pi/2, pi/2]; NaN where |x| > 1 (undefined in §8.1)."""
    return in_float64(np.arcsin, as_float32("x", x))


@traceable
def acos(x):
    """Arc cosine in [0, pi]; NaN where |x| > 1 (undefined in §8.1)."""
    return in_float64(np.arccos, as_float32("x", x))


@traceable
def atan(y, x=None):
    """``atan(y, x)``: angle of (x, y) in [-pi, pi]; ``atan(y_over_x)`` in [-pi/2, pi/2] (§8.1).

    ``atan(0, 0)`` is undefined in GLSL; here it is atan2's ±0 or ±pi.
    """
    y = as_float32("y", y)
    if x is None:
        return in_float64(np.arctan, y)
    y, x = broadcast(y=y, x=as_float32("x", x))
    return in_float64(np.arctan2, y, x)[()]


@traceable
def sinh(x):
    """Hyperbolic sine ``(e^x - e^-x) / 2`` (§8.1)."""
    return in_float64(np.sinh, as_float32("x", x))


@traceable
def cosh(x):
    """Hyperbolic cosine ``(e^x + e^-x) / 2`` (§8.1)."""
    return in_float64(np.cosh, as_float32("x", x))


@traceable
def tanh(x):
    """Hyperbolic tangent ``sinh(x) / cosh(x)`` (§8.1)."""
    return in_float64(np.tanh, as_float32("x", x))


@traceable
def asinh(x):
    """Inverse hyperbolic sine (§8.1)."""
    return in_float64(np.arcsinh, as_float32("x", x))


@traceable
def acosh(x):
    """Non-negative inverse hyperbolic cosine; NaN where x < 1 (undefined in §8.1)."""
    return in_float64(np.arccosh, as_float32("x", x))


@traceable
def atanh(x):
    """Inverse hyperbolic tangent; ±inf at ±1, NaN where |x| > 1 (undefined for |x| >= 1 in §8.1)."""
    return in_float64(np.arctanh, as_float32("x", x))
