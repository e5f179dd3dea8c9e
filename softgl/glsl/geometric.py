"""Geometric functions, GLSL 4.60 §8.5.

Vectors are ``(..., n)`` float32 arrays, n in 1..4; scalar results (``dot``,
``length``, ``distance``) are ``(..., 1)`` so they broadcast against vectors as GLSL
floats do. ``eta`` in ``refract`` is a Python float or a ``(..., 1)`` array.
"""
from __future__ import annotations

import numpy as np

from ._args import as_float32, as_vector, broadcast, components, quiet, same_size
from .trace import traceable

# Python floats (float32 values): numpy keeps the other operand's float32, and the tracer
# makes them literals of the compiled kernel.
_TINY = float(np.finfo(np.float32).tiny)
_HUGE = float(np.finfo(np.float32).max)


def _dot(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    # Sum left to right in float32, as a GLSL compiler's mul/add chain does.
    acc = x[..., 0:1] * y[..., 0:1]
    for i in range(1, components("x", x)):
        acc = acc + x[..., i:i + 1] * y[..., i:i + 1]
    return acc


@traceable
def dot(x, y):
    """``x[0]*y[0] + x[1]*y[1] + ...`` (§8.5) -> ``(..., 1)`` float32."""
    x, y = as_vector("x", x), as_vector("y", y)
    same_size("x", x, "y", y)
    with quiet():
        return _dot(x, y)


@traceable
def length(x):
    """``sqrt(dot(x, x))`` (§8.5) -> ``(..., 1)``."""
    x = as_vector("x", x)
    with quiet():
        return np.sqrt(_dot(x, x))


@traceable
def distance(p0, p1):
    """``length(p0 - p1)`` (§8.5) -> ``(..., 1)``."""
    p0, p1 = as_vector("p0", p0), as_vector("p1", p1)
    same_size("p0", p0, "p1", p1)
    with quiet():
        d = p0 - p1
        return np.sqrt(_dot(d, d))


@traceable
def cross(x, y):
    """Cross product of two vec3 (§8.5) -> ``(..., 3)``."""
    x, y = as_vector("x", x, (3,)), as_vector("y", y, (3,))
    x, y = broadcast(x=x, y=y)
    with quiet():
        return np.stack([x[..., 1] * y[..., 2] - y[..., 1] * x[..., 2],
                         x[..., 2] * y[..., 0] - y[..., 2] * x[..., 0],
                         x[..., 0] * y[..., 1] - y[..., 0] * x[..., 1]], axis=-1)


@traceable
def normalize(x):
    """``x / length(x)`` (§8.5).

    Where ``dot(x, x)`` underflows below the smallest normal float32 or overflows (a
    tiny or huge but finite, non-zero x), x is first divided by its largest
    ``|component|``: ``normalize((1e-30, 0, 0)) == (1, 0, 0)``. Elsewhere the result is
    the plain formula's. The zero vector has no direction; GLSL leaves it undefined and
    softgl returns NaN (0/0), so that code relying on it is caught.
    """
    x = as_vector("x", x)
    with quiet():
        squared = _dot(x, x)
        in_range = (squared >= _TINY) & (squared <= _HUGE)
        largest = np.abs(x[..., 0:1])
        for i in range(1, components("x", x)):
            largest = np.maximum(largest, np.abs(x[..., i:i + 1]))
        scaled = x / largest
        return np.where(in_range, x / np.sqrt(squared), scaled / np.sqrt(_dot(scaled, scaled)))


@traceable
def faceforward(N, I, Nref):
    """``N`` if ``dot(Nref, I) < 0`` else ``-N`` (§8.5). At ``dot == 0`` (or NaN) it is ``-N``."""
    N, I, Nref = as_vector("N", N), as_vector("I", I), as_vector("Nref", Nref)
    same_size("N", N, "I", I)
    same_size("Nref", Nref, "I", I)
    with quiet():
        d = _dot(Nref, I)
    N, d = broadcast(N=N, d=d)
    return np.where(d < 0.0, N, -N)


@traceable
def reflect(I, N):
    """Reflection ``I - 2 * dot(N, I) * N`` (§8.5); N should be unit length for a true mirror."""
    I, N = as_vector("I", I), as_vector("N", N)
    same_size("I", I, "N", N)
    with quiet():
        return I - 2.0 * _dot(N, I) * N


@traceable
def refract(I, N, eta):
    """Refraction of incident ``I`` at surface normal ``N`` with ratio of indices ``eta`` (§8.5).

    ``k = 1 - eta^2 * (1 - dot(N, I)^2)``; where ``k < 0`` (total internal reflection)
    the result is exactly the zero vector, otherwise
    ``eta * I - (eta * dot(N, I) + sqrt(k)) * N``. I and N should be unit length.
    NaN in any input gives NaN (k < 0 is false for NaN).

    >>> refract(np.array([0.8, -0.6, 0.0]), np.array([0.0, 1.0, 0.0]), 1.5).tolist()
    [0.0, 0.0, 0.0]
    """
    I, N = as_vector("I", I), as_vector("N", N)
    same_size("I", I, "N", N)
    eta = as_float32("eta", eta)
    if components("eta", eta) != 1:
        raise ValueError(f"eta: expected a float or shape (..., 1), got last axis {components('eta', eta)}")
    with quiet():
        d = _dot(N, I)
        k = 1.0 - eta * eta * (1.0 - d * d)
        t = eta * I - (eta * d + np.sqrt(k)) * N
        return np.where(k < 0.0, 0.0, t)
