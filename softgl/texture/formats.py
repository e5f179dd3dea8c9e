"""Texel formats: decode an uploaded image into float32 RGBA (GL 4.6 §8.4.4, §8.24, Table 15.1).

uint8 is unsigned normalized (c / 255), optionally sRGB-encoded (decoded per §8.24,
alpha stays linear); float16 and float32 (float64 is converted, as glTexImage does) are
taken as they are. One to four channels; the missing ones read as G = B = 0, A = 1
(Table 15.1 "texture base internal format" conversion to RGBA).

uint8 has only 256 values, so decoding is a table lookup (the formula evaluated once per
value), and storing a float (a generated mip level) into uint8 is a search among the 255
float32 thresholds where the rounded value steps up, found once by bisection on the
formula itself: both give exactly what the formulas give, at a fraction of the cost.
"""
from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np

from ..numba_config import njit_parallel, prange

_FILL = np.array([0.0, 0.0, 0.0, 1.0], np.float32)
#: the range each texel dtype stores, to which border colours are clamped (GL 4.6 §8.14.2)
_BORDER_RANGE = {np.uint8: (0.0, 1.0),
                 np.float16: (-float(np.finfo(np.float16).max), float(np.finfo(np.float16).max)),
                 np.float32: (-float(np.finfo(np.float32).max), float(np.finfo(np.float32).max))}


def srgb_to_linear(c: np.ndarray) -> np.ndarray:
    """GL 4.6 eq. 8.17: sRGB-encoded c in [0, 1] to linear, float32."""
    c = c.astype(np.float64)
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4).astype(np.float32)


def linear_to_srgb(c: np.ndarray) -> np.ndarray:
    """Inverse of :func:`srgb_to_linear` (used when a generated mip level is stored as sRGB8)."""
    c = np.clip(c.astype(np.float64), 0.0, 1.0)
    return np.where(c <= 0.0031308, c * 12.92, 1.055 * c ** (1 / 2.4) - 0.055)


def unorm8(c: np.ndarray, srgb: bool) -> np.ndarray:
    """The uint8 a float (linear) value is stored as: round(255 clamp(encode(c), 0, 1)) (§8.24)."""
    c = c.astype(np.float64)
    if srgb:
        c = linear_to_srgb(c)
    return np.round(np.clip(c, 0.0, 1.0) * 255).astype(np.uint8)


@functools.lru_cache(maxsize=2)
def _decode_table(srgb: bool) -> np.ndarray:
    """float32 (256,): what each uint8 value decodes to (c / 255, then sRGB when ``srgb``)."""
    c = np.arange(256, dtype=np.float32) / np.float32(255)
    return srgb_to_linear(c) if srgb else c


@functools.lru_cache(maxsize=2)
def _store_thresholds(srgb: bool) -> np.ndarray:
    """float32 (255,): entry k - 1 is the least float32 c with unorm8(c, srgb) >= k.

    unorm8 is non-decreasing in c and steps within [0, 1], where float32 bit patterns
    are ordered like the values, so a bisection over the bits finds every step exactly.
    """
    k = np.arange(1, 256)
    lo = np.zeros(255, np.uint32)                            # unorm8(lo) < k
    hi = np.full(255, np.float32(1).view(np.uint32))         # unorm8(hi) >= k
    while (hi - lo > 1).any():
        mid = lo + (hi - lo) // 2
        up = unorm8(mid.view(np.float32), srgb) >= k
        hi, lo = np.where(up, mid, hi), np.where(up, lo, mid)
    return hi.view(np.float32)


@njit_parallel
def _decode_unorm8(texels, tables, out):
    """out[i, :C] = tables[c, texels[i, c]]; the other channels keep what ``out`` holds."""
    for i in prange(texels.shape[0]):
        for c in range(texels.shape[1]):
            out[i, c] = tables[c, texels[i, c]]


@njit_parallel
def _quantize(values, thresholds, out):
    """out[i, c] = how many of the sorted thresholds[c] (255,) are <= values[i, c] (NaN: 0)."""
    for i in prange(values.shape[0]):
        for c in range(values.shape[1]):
            v, q = values[i, c], 0
            for step in (128, 64, 32, 16, 8, 4, 2, 1):      # branch-free binary search
                q += step * (thresholds[c, q + step - 1] <= v)
            out[i, c] = q


@dataclass(frozen=True)
class Format:
    """How texels of one image are stored: ``dtype`` (uint8, float16, float32), channel count, sRGB."""

    dtype: np.dtype
    channels: int
    srgb: bool

    def decode(self, image: np.ndarray) -> np.ndarray:
        """Stored texels (..., channels) to float32 RGBA (..., 4)."""
        out = np.empty(image.shape[:-1] + (4,), np.float32)
        out[..., self.channels:] = _FILL[self.channels:]
        if self.dtype == np.uint8:
            tables = np.stack([_decode_table(self.srgb and c < 3) for c in range(self.channels)])
            _decode_unorm8(np.ascontiguousarray(image).reshape(-1, self.channels), tables,
                           out.reshape(-1, 4))
        else:
            out[..., : self.channels] = image
        return out

    def decode_border(self, color) -> np.ndarray:
        """TEXTURE_BORDER_COLOR as this format reads it (GL 4.6 §8.14.2): each value is
        clamped to what the format can store, [0, 1] for uint8 (unsigned normalized, sRGB
        too: the border is not sRGB-decoded), +-65504 for float16, +-FLT_MAX for float32;
        channels the format lacks are G=B=0, A=1. NaN stays NaN."""
        lo, hi = _BORDER_RANGE[self.dtype.type]
        out = _FILL.copy()
        out[: self.channels] = np.clip(np.asarray(color, np.float64)[: self.channels], lo, hi)
        return out

    def store(self, rgba: np.ndarray) -> np.ndarray:
        """Round float32 RGBA values to what this format can hold (a generated mip level)."""
        if self.dtype == np.uint8:
            thresholds = np.stack([_store_thresholds(self.srgb and c < 3) for c in range(self.channels)])
            values = np.ascontiguousarray(rgba[..., : self.channels], np.float32)
            q = np.empty(values.shape, np.uint8)
            _quantize(values.reshape(-1, self.channels), thresholds, q.reshape(-1, self.channels))
        else:
            q = rgba[..., : self.channels].astype(self.dtype)
        return self.decode(q)


def image_format(name: str, image, srgb: bool = False, ndim: int = 3) -> tuple[np.ndarray, Format]:
    """Check an uploaded image and return it as an array with its :class:`Format`.

    ``image`` must have ``ndim`` axes, the last one 1..4 channels, no empty axis, and a
    dtype of uint8, float16, float32 or float64. Raises TypeError / ValueError naming ``name``.
    """
    a = np.asarray(image)
    if a.dtype == np.float64:
        a = a.astype(np.float32)
    if a.dtype not in (np.uint8, np.float16, np.float32):
        raise TypeError(f"{name}: expected dtype uint8 (unorm), float16 or float32, got {a.dtype}")
    if a.ndim != ndim:
        raise ValueError(f"{name}: expected {ndim} axes (..., channels), got shape {a.shape}")
    if 0 in a.shape:
        raise ValueError(f"{name}: the image is empty (shape {a.shape})")
    if not 1 <= a.shape[-1] <= 4:
        raise ValueError(f"{name}: expected 1 to 4 channels in the last axis, got {a.shape[-1]}")
    if srgb and a.dtype != np.uint8:
        raise ValueError(f"{name}: srgb=True needs uint8 texels (GL's SRGB8 formats), got {a.dtype}")
    return a, Format(a.dtype, a.shape[-1], bool(srgb))
