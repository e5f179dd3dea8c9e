"""Packed texel formats: one 32-bit word per texel decoded to float RGBA (GL 4.6 §8.4.4,
Tables 8.8 and 8.12; §2.3.4; §8.5.2).

Each decode takes a uint32 array (...,) of words as glTexImage reads them with the packed
type named below, and returns (..., 4) float32 RGBA; alpha is 1 where the format has none
(Table 15.1 conversion to RGBA). Bit 0 is the least significant bit of the word.

- ``RGB10_A2`` (GL_RGBA, GL_UNSIGNED_INT_2_10_10_10_REV): R bits 0-9, G 10-19, B 20-29,
  A 30-31, unsigned normalized: c / (2^b - 1) (§2.3.5 eq. 2.1).
- ``R11F_G11F_B10F`` (GL_RGB, GL_UNSIGNED_INT_10F_11F_11F_REV): R bits 0-10, G 11-21, B
  22-31, unsigned floats of a 5-bit exponent (bias 15) and a 6-bit (R, G) or 5-bit (B)
  mantissa; exponent 0 is a denormal, 31 is infinity (mantissa 0) or NaN (§2.3.4.3/4).
- ``RGB9_E5`` (GL_RGB, GL_UNSIGNED_INT_5_9_9_9_REV): 9-bit mantissas R bits 0-8, G 9-17,
  B 18-26 and a shared exponent in bits 27-31: c = m * 2^(e - 15 - 9) (§8.5.2).

Every value of R11F_G11F_B10F and RGB9_E5 is exactly a float16: the packed floats have
float16's exponent field and bias and a shorter mantissa, and m * 2^(e - 24) with m < 2^9
needs at most 9 significant bits between 2^-24 (float16's least denormal) and
511 * 2^7 < 65504. So :func:`stored` keeps them as float16 RGB (6 bytes a texel) and
RGB10_A2 as float32 RGBA, and the textures then read them through their usual float formats.
"""
from __future__ import annotations

import numpy as np

_ONE = np.float32(1.0)


def _words(words) -> np.ndarray:
    a = np.asarray(words)
    if a.dtype != np.uint32:
        raise TypeError(f"words: expected uint32 packed texels (GL_UNSIGNED_INT), got {a.dtype}")
    return a


def _field(w: np.ndarray, shift: int, bits: int) -> np.ndarray:
    return (w >> np.uint32(shift)) & np.uint32((1 << bits) - 1)


def _rgba(r, g, b, a=None) -> np.ndarray:
    a = np.full(r.shape, _ONE) if a is None else a
    return np.stack([r, g, b, a], axis=-1).astype(np.float32)


def decode_rgb10_a2(words) -> np.ndarray:
    """GL_RGB10_A2 words (GL_UNSIGNED_INT_2_10_10_10_REV) to (..., 4) float32 c / (2^b - 1)."""
    w = _words(words)
    # a float32 division of the integer by 2^b - 1 is the correctly rounded eq. 2.1
    unorm = [_field(w, s, b).astype(np.float32) / np.float32((1 << b) - 1)
             for s, b in ((0, 10), (10, 10), (20, 10), (30, 2))]
    return _rgba(*unorm)


def _unsigned_float(bits: np.ndarray, mantissa_bits: int) -> np.ndarray:
    """An unsigned 11- or 10-bit float (§2.3.4.3/4) as float16: the same exponent field and
    bias, so its bits are the float16's with the mantissa moved to the top of float16's 10."""
    return (bits << np.uint32(10 - mantissa_bits)).astype(np.uint16).view(np.float16)


def decode_r11f_g11f_b10f(words) -> np.ndarray:
    """GL_R11F_G11F_B10F words (GL_UNSIGNED_INT_10F_11F_11F_REV) to (..., 4) float32."""
    w = _words(words)
    return _rgba(_unsigned_float(_field(w, 0, 11), 6), _unsigned_float(_field(w, 11, 11), 6),
                 _unsigned_float(_field(w, 22, 10), 5))


def decode_rgb9_e5(words) -> np.ndarray:
    """GL_RGB9_E5 words (GL_UNSIGNED_INT_5_9_9_9_REV) to (..., 4) float32 m * 2^(e - 24)."""
    w = _words(words)
    e = _field(w, 27, 5).astype(np.int32) - (15 + 9)
    # m < 2^9 times a power of two: ldexp is exact in float32
    return _rgba(*(np.ldexp(_field(w, s, 9).astype(np.float32), e) for s in (0, 9, 18)))


#: internal format name -> (decode, stored dtype, stored channels)
FORMATS = {"RGB10_A2": (decode_rgb10_a2, np.float32, 4),
           "R11F_G11F_B10F": (decode_r11f_g11f_b10f, np.float16, 3),
           "RGB9_E5": (decode_rgb9_e5, np.float16, 3)}


def stored(words, internal_format: str) -> np.ndarray:
    """The image a texture stores for packed ``words`` (...,) of GL ``internal_format``
    ("RGB10_A2", "R11F_G11F_B10F" or "RGB9_E5", with or without the ``GL_`` prefix):
    (..., 4) float32 for RGB10_A2, (..., 3) float16 for the others (exact, see the module
    docstring)."""
    name = internal_format.removeprefix("GL_") if isinstance(internal_format, str) else None
    if name not in FORMATS:
        raise ValueError(f"internal_format: expected one of {', '.join(FORMATS)}, got {internal_format!r}")
    decode, dtype, channels = FORMATS[name]
    return decode(words)[..., :channels].astype(dtype)
