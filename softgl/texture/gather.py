"""GLSL ``textureGather`` and ``textureGatherOffset`` (GLSL 4.60 §8.9.4, GL 4.6 §8.14.2).

A gather reads the 2x2 texels that LINEAR filtering would blend at the base level
(the footprint of ``softgl.texture.footprint``: texel offsets, wrap modes and seamless
cube edges and corners included) and returns one component of each, unblended, in the
spec's order vec4(T_i0j1, T_i1j1, T_i1j0, T_i0j0). ``comp`` (a constant 0..3, default 0)
selects R, G, B or A; components the format lacks read G = B = 0, A = 1. On a shadow
sampler the third argument is refZ instead: each texel's depth comparison with
clamp(refZ, 0, 1) (§8.23.1), 1.0 or 0.0. Filters, lod and bias play no part.
"""
from __future__ import annotations

import numpy as np

from ..glsl.trace import traceable
from . import footprint
from .binding import _BoundSampler, samplerCube
from .filter_reference import face_and_st
from .lookup import checked_offset
from .targets import TargetSampler, coordinates

#: footprint order (i0j0, i1j0, i0j1, i1j1) -> gather order (i0j1, i1j1, i1j0, i0j0)
GATHER_ORDER = (2, 3, 1, 0)


def gather(s, P, comp_or_ref, offset=(0, 0)) -> np.ndarray:
    """The gather of checked flat coordinates P (n, 2 | 3) on a sampler2D / samplerCube
    (or their shadow samplers, where ``comp_or_ref`` is refZ (n,)): (n, 4)."""
    tex, smp = s.texture, s.sampler
    n = len(P)
    face, ss, tt = face_and_st(tex, P)
    level = np.full(n, smp.base_level, np.int64)
    rows, _, _ = footprint.linear_rows(tex, smp, face, level, ss, tt, offset)
    texels = footprint.values(tex, rows, np.asarray(tex.format.decode_border(smp.border_color), np.float32))
    if hasattr(s, "compare"):
        taps = s.compare_depths(comp_or_ref, texels[..., 0])[..., None]
    else:
        taps = texels[..., comp_or_ref:comp_or_ref + 1]
    taps = footprint.fill_corners(taps, rows)
    s.lookups += n
    return np.ascontiguousarray(taps[list(GATHER_ORDER), :, 0].T, getattr(s, "result_dtype", np.float32))


def component(s, comp):
    if hasattr(s, "compare"):
        return comp
    if isinstance(comp, (bool, np.bool_)) or not isinstance(comp, (int, np.integer)) or not 0 <= comp <= 3:
        raise ValueError(f"comp: expected a constant int 0..3 (R, G, B, A), got {comp!r}")
    return int(comp)


def _checked(s, P, comp_or_ref, offset):
    if isinstance(s, TargetSampler):
        return s.call("textureGather", P, comp_or_ref, offset)
    if not isinstance(s, _BoundSampler):
        raise TypeError(f"s: expected a sampler, got {type(s).__name__}")
    width = 3 if isinstance(s, samplerCube) else 2
    P = coordinates("P", P, width, type(s).__name__)
    flat = P.reshape(-1, width)
    arg = component(s, comp_or_ref)
    if hasattr(s, "compare"):
        arg = s.reference(arg, P.shape[:-1]).reshape(-1)
    return gather(s, flat, arg, offset).reshape(P.shape[:-1] + (4,))


@traceable
def textureGather(s, P, comp=0) -> np.ndarray:  # noqa: N802  (GLSL's name)
    """GLSL textureGather(sampler, P [, comp]) / (shadow sampler, P, refZ): (..., 4)."""
    return _checked(s, P, comp, (0, 0))


@traceable
def textureGatherOffset(s, P, offset, comp=0) -> np.ndarray:  # noqa: N802
    """GLSL textureGatherOffset(sampler2D, P, ivec2 offset [, comp]): the gather with the
    texel offset (du, dv) added at the base level (§8.14.2)."""
    if isinstance(s, samplerCube):
        raise TypeError("s: textureGatherOffset takes a sampler2D (GLSL has no cube map offsets)")
    return _checked(s, P, comp, tuple(int(o) for o in checked_offset(offset)))
