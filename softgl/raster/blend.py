"""Blending, the colour write mask and the colour buffer's format (GL 4.6 §17.3.6, §17.4.2).

Blending combines the fragment's colour s with the stored colour d per channel,
``s * S <op> d * D``, with the factors S, D of glBlendFuncSeparate (Table 17.2, separate
ones for RGB and alpha) and the equation of glBlendEquationSeparate (Table 17.1):
FUNC_ADD ``s S + d D``, FUNC_SUBTRACT ``s S - d D``, FUNC_REVERSE_SUBTRACT ``d D - s S``,
MIN ``min(s, d)`` and MAX ``max(s, d)`` (factors unused). The state arrives packed by
state.blend_state: ``bstate = (on, src_rgb, dst_rgb, src_a, dst_a, eq_rgb, eq_a)`` as
codes (indices into state.BLEND_FACTORS / BLEND_EQUATIONS) and the blend colour (4,).

The colour buffer's format (framebuffer.py) decides what a written value becomes
(§17.3.6.1, §2.3.5): RGBA32F keeps float32 (nothing clamped); RGBA16F rounds to the
nearest float16; RGBA8 (unsigned normalized) clamps source, destination and blend
colour to [0, 1] before blending, and stores round-to-nearest-even(255 c) / 255.
Only the channels the colour mask enables are written (§17.4.2).

Two paths with one rule: ``write_pixel`` (numba, one pixel, scalar) and ``write_array``
(numpy, k pixels); both evaluate the same float32 expressions in the same order.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..numba_config import njit

#: The ``blend=`` shorthands besides GL factors (state.BLEND_SHORTHANDS).
BLEND_MODES = (None, "alpha", "additive")

#: colour buffer formats, in the order of their kernel codes
FORMAT_RGBA32F, FORMAT_RGBA16F, FORMAT_RGBA8 = 0, 1, 2

_F0, _F1 = np.float32(0.0), np.float32(1.0)
_F255 = np.float32(255.0)


@njit
def _factor(code: int, channel: int, s0, s1, s2, s3, d0, d1, d2, d3, k0, k1, k2, k3):
    """Blend factor ``code`` (Table 17.2) for ``channel`` (0..3) of source s, dest d, constant k."""
    s = (s0, s1, s2, s3)[channel]
    d = (d0, d1, d2, d3)[channel]
    k = (k0, k1, k2, k3)[channel]
    if code == 0:
        return _F0
    if code == 1:
        return _F1
    if code == 2:
        return s
    if code == 3:
        return _F1 - s
    if code == 4:
        return s3
    if code == 5:
        return _F1 - s3
    if code == 6:
        return d3
    if code == 7:
        return _F1 - d3
    if code == 8:
        return d
    if code == 9:
        return _F1 - d
    if code == 10:                         # SRC_ALPHA_SATURATE: (f, f, f, 1), f = min(As, 1 - Ad)
        return _F1 if channel == 3 else np.minimum(s3, _F1 - d3)
    if code == 11:
        return k
    if code == 12:
        return _F1 - k
    if code == 13:
        return k3
    return _F1 - k3


@njit
def _equation(code: int, s, sf, d, df):
    if code == 0:
        return s * sf + d * df
    if code == 1:
        return s * sf - d * df
    if code == 2:
        return d * df - s * sf
    if code == 3:
        return np.minimum(s, d)
    return np.maximum(s, d)


@njit
def _store(fmt: int, v):
    """What the colour buffer of format ``fmt`` holds for a written float32 ``v``."""
    if fmt == 2:
        c = min(max(v, _F0), _F1)          # NaN -> 0 (GL leaves it undefined)
        if not c == c:
            c = _F0
        return np.float32(np.rint(np.float32(c * _F255)) / _F255)
    if fmt == 1:
        return _half(v)
    return v


@njit
def _half(v):
    """float32 ``v`` rounded to the nearest float16 (ties to even), as a float32: the
    quantum of v's binade at 10 mantissa bits, 2^-24 below the normal range."""
    if not (v == v) or v == np.inf or v == -np.inf:
        return v
    e = math.frexp(v)[1]
    q = math.ldexp(1.0, max(e - 11, -24))
    r = np.rint(np.float64(v) / q) * q
    if abs(r) > 65504.0:
        r = math.copysign(math.inf, v)
    return np.float32(r)


@njit
def _clamp01(v):
    return min(max(v, _F0), _F1) if v == v else _F0


@njit
def write_pixel(bstate, bcolor, cmask, fmt: int, color, y: int, x: int, src, f: int) -> None:
    """Fast path: blend ``src[f]`` (of (k, 4)) into ``color[y, x]`` through the mask and format."""
    s0, s1, s2, s3 = src[f, 0], src[f, 1], src[f, 2], src[f, 3]
    if bstate[0] == 0:
        v = (s0, s1, s2, s3)
    else:
        d0, d1, d2, d3 = color[y, x, 0], color[y, x, 1], color[y, x, 2], color[y, x, 3]
        k0, k1, k2, k3 = bcolor[0], bcolor[1], bcolor[2], bcolor[3]
        if fmt == 2:
            s0, s1, s2, s3 = _clamp01(s0), _clamp01(s1), _clamp01(s2), _clamp01(s3)
            k0, k1, k2, k3 = _clamp01(k0), _clamp01(k1), _clamp01(k2), _clamp01(k3)
        out = np.empty(4, np.float32)
        for c in range(4):
            a = 0 if c < 3 else 1
            sf = _factor(bstate[1 + 2 * a], c, s0, s1, s2, s3, d0, d1, d2, d3, k0, k1, k2, k3)
            df = _factor(bstate[2 + 2 * a], c, s0, s1, s2, s3, d0, d1, d2, d3, k0, k1, k2, k3)
            out[c] = _equation(bstate[5 + a], (s0, s1, s2, s3)[c], sf, (d0, d1, d2, d3)[c], df)
        v = (out[0], out[1], out[2], out[3])
    for c in range(4):
        if cmask[c]:
            color[y, x, c] = _store(fmt, v[c])


def _factors_array(code: int, alpha: bool, s, d, k):
    """Reference path of _factor: the factor (k, n) for channels s, d (k, n), constant k (n,)."""
    one = np.float32(1.0)
    sa, da, ka = s[:, 3:4], d[:, 3:4], k[3]
    table = [lambda: np.zeros_like(s), lambda: np.ones_like(s), lambda: s, lambda: one - s,
             lambda: np.broadcast_to(sa, s.shape), lambda: np.broadcast_to(one - sa, s.shape),
             lambda: np.broadcast_to(da, s.shape), lambda: np.broadcast_to(one - da, s.shape),
             lambda: d, lambda: one - d,
             lambda: (np.ones_like(s) if alpha else np.broadcast_to(np.minimum(sa, one - da), s.shape)),
             lambda: np.broadcast_to(k, s.shape), lambda: np.broadcast_to(one - k, s.shape),
             lambda: np.full_like(s, ka), lambda: np.full_like(s, one - ka)]
    return table[code]()


def _store_array(fmt: int, v: np.ndarray) -> np.ndarray:
    if fmt == FORMAT_RGBA8:
        c = np.where(np.isnan(v), np.float32(0), np.clip(v, 0, 1)).astype(np.float32)
        return (np.rint(c * _F255) / _F255).astype(np.float32)
    if fmt == FORMAT_RGBA16F:
        return v.astype(np.float16).astype(np.float32)
    return v


def write_array(bstate, bcolor, cmask, fmt: int, src: np.ndarray, dst: np.ndarray) -> np.ndarray:
    """Reference path: the stored colours (k, 4) float32 after writing sources ``src`` over
    destinations ``dst`` (both (k, 4) float32)."""
    with np.errstate(all="ignore"):        # NaN and overflow propagate as GL's arithmetic does
        return _write_array(bstate, bcolor, cmask, fmt, np.asarray(src, np.float32), dst)


def _write_array(bstate, bcolor, cmask, fmt, src, dst):
    if bstate[0] == 0:
        v = src
    else:
        k = np.asarray(bcolor, np.float32)
        if fmt == FORMAT_RGBA8:
            src = np.where(np.isnan(src), np.float32(0), np.clip(src, 0, 1)).astype(np.float32)
            k = np.where(np.isnan(k), np.float32(0), np.clip(k, 0, 1)).astype(np.float32)
        v = np.empty_like(src)
        for a, cols in ((0, slice(0, 3)), (1, slice(3, 4))):
            sf = _factors_array(int(bstate[1 + 2 * a]), bool(a), src, dst, k)[:, cols]
            df = _factors_array(int(bstate[2 + 2 * a]), bool(a), src, dst, k)[:, cols]
            s, d, eq = src[:, cols], dst[:, cols], int(bstate[5 + a])
            v[:, cols] = (s * sf + d * df, s * sf - d * df, d * df - s * sf,
                          np.minimum(s, d), np.maximum(s, d))[eq]
    return np.where(np.asarray(cmask, bool), _store_array(fmt, v), dst)


@dataclass
class ColorWrite:
    """What a draw does to the colour buffer: blend state (state.blend_state), colour
    mask (4,) bool and format code (FORMAT_*)."""
    bstate: np.ndarray
    bcolor: np.ndarray
    cmask: np.ndarray
    fmt: int

    @property
    def replaces(self) -> bool:
        """True if a written fragment's colour simply replaces the stored one."""
        return self.bstate[0] == 0 and bool(self.cmask.all()) and self.fmt == FORMAT_RGBA32F
