"""Floating-point pack and unpack functions, GLSL 4.60 §8.4.

A pack function takes a vec2 or vec4 ``(..., n)`` and returns one uint32 per element,
shape ``(..., 1)``; an unpack function takes a uint ``(..., 1)`` (or a Python int / 0-d
array, for a uniform) and returns float32 ``(..., n)``. The first component goes to the
least significant bits. Conversions round to nearest with halves to even (the rule of
``round`` in softgl); a NaN component packs as 0, the value Mesa's clamp gives it.
"""
from __future__ import annotations

import numpy as np

from ._args import as_vector, integer, quiet
from .trace import traceable

_FORMATS = {  # (components, bits, signed)
    "Unorm2x16": (2, 16, False), "Snorm2x16": (2, 16, True),
    "Unorm4x8": (4, 8, False), "Snorm4x8": (4, 8, True),
}


def _pack_fields(fields: np.ndarray, bits: int) -> np.ndarray:
    """uint32 of the low ``bits`` bits of each field (int64, ``(..., n)``), component 0 lowest."""
    word = np.zeros(fields.shape[:-1] + (1,), np.uint64)
    mask = (1 << bits) - 1
    for i in range(fields.shape[-1]):
        word |= (fields[..., i:i + 1].astype(np.uint64) & np.uint64(mask)) << np.uint64(bits * i)
    return word.astype(np.uint32)


def _unpack_fields(name: str, p, n: int, bits: int) -> np.ndarray:
    """The n fields of uint ``p`` as uint32 ``(..., n)``."""
    u = integer(name, p).astype(np.uint32)
    if u.ndim and u.shape[-1] != 1:
        raise ValueError(f"{name}: expected a uint per element, shape (..., 1), got last axis {u.shape[-1]}")
    u = u.reshape(u.shape[:-1] + (1,)) if u.ndim else u.reshape(1)
    shifts = np.arange(n, dtype=np.uint32) * np.uint32(bits)
    return (u >> shifts) & np.uint32((1 << bits) - 1)


def _pack_norm(fmt: str, v) -> np.ndarray:
    n, bits, signed = _FORMATS[fmt]
    v = as_vector("v", v, (n,))
    scale = np.float32((1 << (bits - 1)) - 1 if signed else (1 << bits) - 1)
    with quiet():
        c = np.clip(np.nan_to_num(v, nan=0.0), -1.0 if signed else 0.0, 1.0)
        return _pack_fields(np.rint(c * scale).astype(np.int64), bits)


def _unpack_norm(fmt: str, p) -> np.ndarray:
    n, bits, signed = _FORMATS[fmt]
    f = _unpack_fields("p", p, n, bits)
    if not signed:
        return f.astype(np.float32) / np.float32((1 << bits) - 1)
    half = 1 << (bits - 1)
    s = f.astype(np.int32) - np.where(f >= half, np.int32(1 << bits), np.int32(0))
    return np.maximum(s.astype(np.float32) / np.float32(half - 1), np.float32(-1.0))


@traceable
def packUnorm2x16(v):
    """``round(clamp(c, 0, 1) * 65535)`` of each component of a vec2, in 16 bits each (§8.4)."""
    return _pack_norm("Unorm2x16", v)


@traceable
def packSnorm2x16(v):
    """``round(clamp(c, -1, 1) * 32767)`` of each component of a vec2, two's complement in 16 bits (§8.4)."""
    return _pack_norm("Snorm2x16", v)


@traceable
def packUnorm4x8(v):
    """``round(clamp(c, 0, 1) * 255)`` of each component of a vec4, in 8 bits each (§8.4)."""
    return _pack_norm("Unorm4x8", v)


@traceable
def packSnorm4x8(v):
    """``round(clamp(c, -1, 1) * 127)`` of each component of a vec4, two's complement in 8 bits (§8.4)."""
    return _pack_norm("Snorm4x8", v)


@traceable
def unpackUnorm2x16(p):
    """Two 16-bit fields ``f`` of uint ``p`` as ``f / 65535`` -> vec2 (§8.4)."""
    return _unpack_norm("Unorm2x16", p)


@traceable
def unpackSnorm2x16(p):
    """Two signed 16-bit fields ``f`` of uint ``p`` as ``clamp(f / 32767, -1, 1)`` -> vec2 (§8.4)."""
    return _unpack_norm("Snorm2x16", p)


@traceable
def unpackUnorm4x8(p):
    """Four 8-bit fields ``f`` of uint ``p`` as ``f / 255`` -> vec4 (§8.4)."""
    return _unpack_norm("Unorm4x8", p)


@traceable
def unpackSnorm4x8(p):
    """Four signed 8-bit fields ``f`` of uint ``p`` as ``clamp(f / 127, -1, 1)`` -> vec4 (§8.4)."""
    return _unpack_norm("Snorm4x8", p)


@traceable
def packHalf2x16(v):
    """The two components of a vec2 as IEEE half floats (float16, round to nearest even), x in bits 0-15 (§8.4).

    Values beyond the float16 range become ±inf; NaN stays a NaN.
    """
    v = as_vector("v", v, (2,))
    with quiet():
        return _pack_fields(v.astype(np.float16).view(np.uint16).astype(np.int64), 16)


@traceable
def unpackHalf2x16(p):
    """The two 16-bit fields of uint ``p`` read as IEEE half floats -> vec2 float32, exactly (§8.4)."""
    return _unpack_fields("p", p, 2, 16).astype(np.uint16).view(np.float16).astype(np.float32)
