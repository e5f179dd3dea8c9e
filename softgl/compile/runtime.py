"""Scalar helpers that generated kernels call: GLSL pow (textures: softgl.compile.lookups)."""
from __future__ import annotations

import numpy as np

from ..numba_config import njit

_NAN32 = np.float32(np.nan)


@njit
def gpow(x, y):
    """softgl.glsl.pow: NaN for x < 0, else IEEE pow (in float64 there, as softgl.glsl.pow)."""
    if x < 0:
        return _NAN32
    return np.power(x, y)
