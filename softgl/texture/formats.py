"""Texel formats: how an uploaded image is stored and decoded to float32 RGBA at a tap
(GL 4.6 §8.4.4, §8.24, §2.3.5, Table 15.1).

Texels are stored as uploaded, decoded where a lookup reads them: uint8 is unsigned
normalized (c / 255), optionally sRGB-encoded (decoded per §8.24, alpha stays linear),
and is stored packed, one word per texel (R8 in a uint8, RG8 in a uint16, RGB8 padded and
RGBA8 in a uint32, R in the low byte); uint16 is unsigned normalized (c / 65535); int8 and
int16 are signed normalized (max(c / (2**(b-1) - 1), -1), eq. 2.2); float16 and float32
(float64 is converted, as glTexImage does) are taken as they are. One to four channels;
the missing ones read as G = B = 0, A = 1 (Table 15.1 "texture base internal format"
conversion to RGBA). Every decode is exact: the float32 of the formula, the same whether
the numpy reference or a generated kernel computes it.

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
_BORDER_RANGE = {np.uint8: (0.0, 1.0), np.uint16: (0.0, 1.0), np.int8: (-1.0, 1.0), np.int16: (-1.0, 1.0),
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
def _quantize(values, thresholds, out):
    """out[i, c] = how many of the sorted thresholds[c] (255,) are <= values[i, c] (NaN: 0)."""
    for i in prange(values.shape[0]):
        for c in range(values.shape[1]):
            v, q = values[i, c], 0
            for step in (128, 64, 32, 16, 8, 4, 2, 1):      # branch-free binary search
                q += step * (thresholds[c, q + step - 1] <= v)
            out[i, c] = q


#: the unsigned word that holds one packed unorm8 texel of 1..4 channels
_PACKED = {1: np.uint8, 2: np.uint16, 3: np.uint32, 4: np.uint32}
#: c / scale, at least -1 (eq. 2.2 for the signed ones): the 16-bit and signed 8-bit formats
_NORM_SCALE = {np.uint16: 65535.0, np.int8: 127.0, np.int16: 32767.0}


@dataclass(frozen=True)
class Format:
    """How texels of one image are stored: ``dtype`` (uint8, uint16, int8, int16, float16,
    float32 as uploaded), channel count, sRGB."""

    dtype: np.dtype
    channels: int
    srgb: bool

    @property
    def kind(self) -> str:
        """The decode a lookup runs: "unorm8" (packed words and :attr:`table`), "norm"
        (uint16, int8, int16: :attr:`scale`), "half" (float16 by its bits and :attr:`table`;
        numba has no float16) or "float" (float32)."""
        t = np.dtype(self.dtype).type
        return ("unorm8" if t == np.uint8 else "norm" if t in _NORM_SCALE else
                "half" if t == np.float16 else "float")

    @property
    def scale(self) -> float:
        """The divisor of a normalized 16-bit or signed format (1 for the others)."""
        return _NORM_SCALE.get(np.dtype(self.dtype).type, 1.0)

    @property
    def table(self) -> np.ndarray:
        """The decode table of a lookup: for unorm8 float32 (4, 256), what byte value v of
        channel c decodes to (sRGB on R, G, B); for float16 (65536,), the float32 of each
        bit pattern (exact, NaN payloads kept); else unused, (4, 256)."""
        return _half_table() if self.kind == "half" else _tables(self.srgb)

    def kernel_texels(self, texels: np.ndarray) -> np.ndarray:
        """``texels`` as a generated kernel reads them (float16 as its uint16 bits)."""
        return texels.view(np.uint16) if self.kind == "half" else texels

    def encode(self, image: np.ndarray) -> np.ndarray:
        """Uploaded texels (..., channels) as stored: packed words (...) for uint8, else unchanged."""
        if self.kind != "unorm8":
            return np.ascontiguousarray(image)
        words = np.zeros(image.shape[:-1], _PACKED[self.channels])
        for c in range(self.channels):
            words |= image[..., c].astype(words.dtype) << words.dtype.type(8 * c)
        return words

    def decode_stored(self, stored: np.ndarray) -> np.ndarray:
        """Stored texels (as :meth:`encode` returns them) to float32 RGBA (..., 4)."""
        shape = stored.shape if self.kind == "unorm8" else stored.shape[:-1]
        out = np.empty(shape + (4,), np.float32)
        out[..., self.channels:] = _FILL[self.channels:]
        if self.kind == "unorm8":
            table = self.table
            for c in range(self.channels):
                out[..., c] = table[c, (stored >> stored.dtype.type(8 * c)) & stored.dtype.type(255)]
        elif self.kind == "norm":
            q = stored.astype(np.float32) / np.float32(self.scale)
            out[..., : self.channels] = np.maximum(q, np.float32(-1))
        else:
            out[..., : self.channels] = stored
        return out

    def decode(self, image: np.ndarray) -> np.ndarray:
        """Uploaded texels (..., channels) to float32 RGBA (..., 4)."""
        return self.decode_stored(self.encode(np.asarray(image)))

    def decode_border(self, color) -> np.ndarray:
        """TEXTURE_BORDER_COLOR as this format reads it (GL 4.6 §8.14.2): each value is
        clamped to what the format can store, [0, 1] for uint8 and uint16 (unsigned normalized,
        sRGB too: the border is not sRGB-decoded), [-1, 1] for int8 and int16, +-65504 for
        float16, +-FLT_MAX for float32; channels the format lacks are G=B=0, A=1. NaN stays NaN."""
        lo, hi = _BORDER_RANGE[np.dtype(self.dtype).type]
        out = _FILL.copy()
        out[: self.channels] = np.clip(np.asarray(color, np.float64)[: self.channels], lo, hi)
        return out

    def quantize(self, rgba: np.ndarray) -> np.ndarray:
        """Float32 RGBA values rounded to what this format holds, as uploaded texels (..., channels)
        (a generated mip level): round to nearest for the normalized formats (§2.3.5.2)."""
        values = np.ascontiguousarray(rgba[..., : self.channels], np.float32)
        if self.dtype == np.uint8:
            thresholds = np.stack([_store_thresholds(self.srgb and c < 3) for c in range(self.channels)])
            q = np.empty(values.shape, np.uint8)
            _quantize(values.reshape(-1, self.channels), thresholds, q.reshape(-1, self.channels))
            return q
        if self.kind == "norm":
            info = np.iinfo(self.dtype)
            lo = -1.0 if info.min < 0 else 0.0
            return np.round(np.clip(values.astype(np.float64), lo, 1.0) * self.scale).astype(self.dtype)
        return values.astype(self.dtype)

    def store(self, rgba: np.ndarray) -> np.ndarray:
        """Round float32 RGBA values to what this format can hold, decoded again (float32 RGBA)."""
        return self.decode(self.quantize(rgba))


@functools.lru_cache(maxsize=1)
def _half_table() -> np.ndarray:
    t = np.arange(65536, dtype=np.uint32).astype(np.uint16).view(np.float16).astype(np.float32)
    t.setflags(write=False)
    return t


@functools.lru_cache(maxsize=2)
def _tables(srgb: bool) -> np.ndarray:
    t = np.stack([_decode_table(srgb and c < 3) for c in range(4)])
    t.setflags(write=False)
    return t


def image_format(name: str, image, srgb: bool = False, ndim: int = 3) -> tuple[np.ndarray, Format]:
    """Check an uploaded image and return it as an array with its :class:`Format`.

    ``image`` must have ``ndim`` axes, the last one 1..4 channels, no empty axis, and a
    dtype of uint8, uint16, int8, int16 (normalized), float16, float32 or float64. Raises
    TypeError / ValueError naming ``name``.
    """
    a = np.asarray(image)
    if a.dtype == np.float64:
        a = a.astype(np.float32)
    if a.dtype not in (np.uint8, np.uint16, np.int8, np.int16, np.float16, np.float32):
        raise TypeError(f"{name}: expected dtype uint8 or uint16 (unorm), int8 or int16 (snorm), "
                        f"float16 or float32, got {a.dtype}")
    if a.ndim != ndim:
        raise ValueError(f"{name}: expected {ndim} axes (..., channels), got shape {a.shape}")
    if 0 in a.shape:
        raise ValueError(f"{name}: the image is empty (shape {a.shape})")
    if not 1 <= a.shape[-1] <= 4:
        raise ValueError(f"{name}: expected 1 to 4 channels in the last axis, got {a.shape[-1]}")
    if srgb and a.dtype != np.uint8:
        raise ValueError(f"{name}: srgb=True needs uint8 texels (GL's SRGB8 formats), got {a.dtype}")
    return a, Format(a.dtype, a.shape[-1], bool(srgb))
