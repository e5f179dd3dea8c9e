"""The depth buffer test and depth writes (GL 4.6 §17.3.4).

A fragment passes if ``z_fragment <func> z_buffer``; if it passes and depth writes are
on, its depth replaces the stored one. With the test disabled no fragment is rejected
and the depth buffer is never written (§17.3.4). Functions are named as in GL, by
string or by their GL enum value.

The depth buffer's format decides what a fragment's depth is tested and stored as
(§13.8.1, §2.3.5.2): DEPTH_COMPONENT32F keeps the float32 window z; DEPTH_COMPONENT24
converts it to 24-bit fixed point, round(clamp(z, 0, 1) (2^24 - 1)), held in ``fb.depth``
as the float32 nearest to k / (2^24 - 1) (distinct k stay distinct and ordered).
"""
from __future__ import annotations

import numpy as np

from ..enums import COMPARE_FUNCS, compare_func_code
from ..numba_config import njit

NEVER, LESS, EQUAL, LEQUAL, GREATER, NOTEQUAL, GEQUAL, ALWAYS = range(0x0200, 0x0208)
DEPTH_FUNCS = COMPARE_FUNCS
DEPTH_COMPONENT24, DEPTH_COMPONENT32F = 0x81A6, 0x8CAC
DEPTH_FORMATS = {DEPTH_COMPONENT32F: "depth32f", DEPTH_COMPONENT24: "depth24"}
#: depth format -> kernel code
DEPTH_CODES = {DEPTH_COMPONENT32F: 0, DEPTH_COMPONENT24: 1}
_TOP24 = np.float64(2 ** 24 - 1)


@njit
def stored_depth(fmt: int, z):
    """Fast path: the window depth ``z`` (float32) as a buffer of format code ``fmt`` holds it."""
    if fmt == 1:
        return np.float32(np.rint(min(max(np.float64(z), 0.0), 1.0) * _TOP24) / _TOP24)
    return z


def stored_depth_array(fmt: int, z: np.ndarray) -> np.ndarray:
    """Reference path of stored_depth over an array."""
    if fmt == 1:
        return (np.rint(np.clip(z.astype(np.float64), 0.0, 1.0) * _TOP24) / _TOP24).astype(np.float32)
    return z


def depth_func_code(depth_func) -> int:
    """Return the index 0..7 of ``depth_func`` (a name of DEPTH_FUNCS or a GL enum)."""
    return compare_func_code("depth_func", int(depth_func) if isinstance(depth_func, np.integer) else depth_func)


@njit
def depth_pass(code: int, z: float, stored: float) -> bool:
    """Scalar depth test of the fast path (``code`` from depth_func_code)."""
    if code == 1:
        return z < stored
    if code == 3:
        return z <= stored
    if code == 4:
        return z > stored
    if code == 6:
        return z >= stored
    if code == 2:
        return z == stored
    if code == 5:
        return z != stored
    return code == 7


_UFUNCS = (None, np.less, np.equal, np.less_equal, np.greater, np.not_equal,
           np.greater_equal, None)


def depth_pass_array(code: int, z: np.ndarray, stored: np.ndarray) -> np.ndarray:
    """Vectorized depth test of the reference path: (k,) float32 x (k,) float32 -> (k,) bool."""
    if _UFUNCS[code] is None:
        return np.full(z.shape, code == 7)
    return _UFUNCS[code](z, stored)
