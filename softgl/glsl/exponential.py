"""Exponential functions, GLSL 4.60 §8.2.

Component-wise on any shape; float32 in, float32 out. Where GLSL leaves a result
undefined, softgl returns NaN (documented per function) so that bad math is visible.
``pow``, ``exp``, ``exp2``, ``log`` and ``log2`` are evaluated in float64 and rounded once
to float32 (``_args.in_float64``), on the eager path and in compiled kernels alike: the
two paths' float32 libraries (numpy's SIMD loops, libm) differ in the last bit. The
compiled kernels trace these functions as written (softgl.glsl.trace), so pow's NaN rule
below is the only statement of it.
"""
from __future__ import annotations

import numpy as np

from ._args import as_float32, broadcast, in_float64, quiet
from .trace import traceable


def _pow(x, y):
    # GLSL pow's rule in softgl: NaN for every x < 0, else IEEE pow.
    return np.where(x < 0, np.nan, np.power(x, y))


@traceable
def pow(x, y):
    """``x`` raised to ``y`` (§8.2).

    GLSL leaves ``x < 0`` and ``x == 0, y <= 0`` undefined. softgl returns NaN for
    every ``x < 0`` (even integral ``y``, which a GPU computing ``exp2(y*log2(x))``
    would also get wrong) and IEEE ``pow`` for ``x == 0``: ``pow(0, 0) = 1``,
    ``pow(0, -1) = inf``.

    >>> pow(-8.0, 1/3), pow(2.0, 10.0)
    (np.float32(nan), np.float32(1024.0))
    """
    x, y = broadcast(x=as_float32("x", x), y=as_float32("y", y))
    return in_float64(_pow, x, y)[()]


@traceable
def exp(x):
    """Natural exponentiation ``e^x`` (§8.2)."""
    return in_float64(np.exp, as_float32("x", x))


@traceable
def log(x):
    """Natural logarithm; NaN for ``x < 0``, -inf at 0 (undefined for ``x <= 0`` in §8.2)."""
    return in_float64(np.log, as_float32("x", x))


@traceable
def exp2(x):
    """``2^x`` (§8.2)."""
    return in_float64(np.exp2, as_float32("x", x))


@traceable
def log2(x):
    """Base-2 logarithm; NaN for ``x < 0``, -inf at 0 (undefined for ``x <= 0`` in §8.2)."""
    return in_float64(np.log2, as_float32("x", x))


@traceable
def sqrt(x):
    """Square root; NaN for ``x < 0`` (undefined in §8.2)."""
    with quiet():
        return np.sqrt(as_float32("x", x))


@traceable
def inversesqrt(x):
    """``1 / sqrt(x)``; inf at 0, NaN for ``x < 0`` (undefined for ``x <= 0`` in §8.2)."""
    with quiet():
        return 1.0 / np.sqrt(as_float32("x", x))
