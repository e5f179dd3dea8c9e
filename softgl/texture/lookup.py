"""GLSL texture lookup functions (GLSL 4.60 §8.9; GL 4.6 §8.13-§8.15), the public entry.

Arguments are checked here only; the sampling itself runs on the numba fast path
(``specialize``: a generated kernel per sampler state) or, under ``use_backend("numpy")``, the reference path
(``filter_reference``). Shapes: P (..., 2) for sampler2D, (..., 3) for samplerCube, float;
lod / bias per element (..., 1) or a Python float; results (..., 4) float32.
"""
from __future__ import annotations

import numpy as np

from ..glsl.trace import traceable
from ..glsl.derivatives import dFdxCoarse, dFdyCoarse, in_fragment_stage
from ..numba_config import current_backend
from . import filter_reference, specialize, targets
from .binding import _BoundSampler, sampler2D
from .fetch import fetch_texels
from .targets import other_targets, per_element_levels

def check_sampler(s) -> int:
    if not isinstance(s, _BoundSampler):
        raise TypeError(f"sampler: expected a sampler2D or samplerCube, got {type(s).__name__}")
    return 2 if isinstance(s, sampler2D) else 3


def coordinates(name: str, s, P) -> np.ndarray:
    """``P`` checked as the (..., 2 | 3) float coordinates of sampler ``s``, float32."""
    return targets.coordinates(name, P, check_sampler(s), type(s).__name__)


def per_element(name: str, value, shape, compact: bool = False) -> np.ndarray:
    """A (..., 1) array or float broadcast to the lookups' batch shape, float32 flat; with
    ``compact``, one value stays one element (the fast path reads it for every lookup)."""
    a = np.asarray(value)
    if a.dtype.kind not in "fiu":
        raise TypeError(f"{name}: expected a float or a numeric (..., 1) array, got dtype {a.dtype}")
    if a.ndim and a.shape[-1] != 1:
        raise ValueError(f"{name}: expected shape (..., 1) or a float, got {a.shape}")
    try:
        b = np.broadcast_to(a.reshape(a.shape[:-1]) if a.ndim else a, shape)
    except ValueError:
        raise ValueError(f"{name}: shape {a.shape} does not broadcast against the coordinates' "
                         f"batch shape {shape}") from None
    if compact and a.size == 1:
        return a.astype(np.float32).reshape(1)
    return np.ascontiguousarray(b, np.float32).reshape(-1)


def sample_batch(s, P, lod=None, dpdx=None, dpdy=None, bias=None, offset=(0, 0)) -> np.ndarray:
    """Sample ``s`` (2D or cube) at checked coordinates ``P`` (..., dim) with an explicit
    ``lod`` or derivatives, on the current backend: the (..., 4) float32 texels."""
    batch = P.shape[:-1]
    coords = np.ascontiguousarray(P.reshape(-1, P.shape[-1]))
    n = len(coords)
    fast = current_backend() != "numpy"
    bias = np.zeros(1 if fast else n, np.float32) if bias is None else per_element("bias", bias, batch, fast)
    lod = None if lod is None else per_element("lod", lod, batch, fast)
    s.lookups += n
    if fast and dpdx is not None and dpdx.size == dpdy.size == P.shape[-1]:
        grads = np.concatenate([dpdx.reshape(1, -1), dpdy.reshape(1, -1)], axis=1).astype(np.float32)
    else:
        flat = [None if d is None else np.broadcast_to(d, P.shape).reshape(-1, P.shape[-1]).astype(np.float32)
                for d in (dpdx, dpdy)]
        if not fast:
            out = filter_reference.sample(s.texture, s.sampler, coords, lod, flat[0], flat[1], bias, offset)
            return out.reshape(batch + (4,))
        grads = None if lod is not None else np.ascontiguousarray(np.concatenate(flat, axis=1))
    out = np.empty((n, 4), np.float32)
    specialize.sample(s, coords, lod, grads, bias, out, offset)
    return out.reshape(batch + (4,))


def texel_offset(name: str, s, offset) -> tuple[int, int]:
    """The checked texel offset (du, dv) of ``name`` (a *Offset function) on sampler ``s``."""
    if not isinstance(s, sampler2D):
        raise TypeError(f"s: {name} takes a sampler2D (GLSL has no cube map offsets), got "
                        f"{type(s).__name__}")
    return tuple(int(o) for o in checked_offset(offset))


@traceable
@other_targets
def texture(s, P, bias=None) -> np.ndarray:
    """GLSL texture(): implicit LOD from the 2x2-quad derivatives of P in a fragment stage
    (GL 4.6 §8.14.1), one per quad (dFdxCoarse / dFdyCoarse, as llvmpipe's per-quad LOD,
    whatever the draw's derivative precision), level-of-detail 0 elsewhere (as in a
    vertex shader)."""
    return _implicit(s, coordinates("P", s, P), bias, (0, 0))


def _implicit(s, P, bias, offset):
    """texture() / textureOffset() of checked coordinates: the implicit LOD of a fragment stage."""
    if in_fragment_stage():
        return sample_batch(s, P, dpdx=dFdxCoarse(P), dpdy=dFdyCoarse(P), bias=bias, offset=offset)
    return sample_batch(s, P, lod=0.0, bias=bias, offset=offset)


@traceable
@other_targets
def textureOffset(s, P, offset, bias=None) -> np.ndarray:  # noqa: N802
    """GLSL textureOffset(sampler2D, P, ivec2 offset [, bias]): texture() with (du, dv) =
    offset added to u, v at every level (GL 4.6 §8.14.2); lambda is texture()'s."""
    offset = texel_offset("textureOffset", s, offset)
    return _implicit(s, coordinates("P", s, P), bias, offset)


@traceable
@other_targets
def textureLodOffset(s, P, lod, offset) -> np.ndarray:  # noqa: N802
    """GLSL textureLodOffset(sampler2D, P, lod, ivec2 offset): textureLod with a texel offset."""
    offset = texel_offset("textureLodOffset", s, offset)
    return sample_batch(s, coordinates("P", s, P), lod=lod, offset=offset)


@traceable
@other_targets
def textureGradOffset(s, P, dPdx, dPdy, offset) -> np.ndarray:  # noqa: N802
    """GLSL textureGradOffset(sampler2D, P, dPdx, dPdy, ivec2 offset): textureGrad with a texel offset."""
    offset = texel_offset("textureGradOffset", s, offset)
    P, dx, dy = _grad_args(s, P, dPdx, dPdy)
    return sample_batch(s, P, dpdx=dx, dpdy=dy, offset=offset)


@traceable
@other_targets
def textureLod(s, P, lod) -> np.ndarray:  # noqa: N802  (GLSL's name)
    """GLSL textureLod(): lambda_base = lod (§8.14.1), then bias and [min_lod, max_lod]."""
    return sample_batch(s, coordinates("P", s, P), lod=lod)


@traceable
@other_targets
def textureGrad(s, P, dPdx, dPdy) -> np.ndarray:  # noqa: N802
    """GLSL textureGrad(): explicit derivatives of P; on a cube, of the direction (quotient rule)."""
    P, dx, dy = _grad_args(s, P, dPdx, dPdy)
    return sample_batch(s, P, dpdx=dx, dpdy=dy)


def _grad_args(s, P, dPdx, dPdy):
    P = coordinates("P", s, P)
    grads = [coordinates(name, s, d) for name, d in (("dPdx", dPdx), ("dPdy", dPdy))]
    for name, g in zip(("dPdx", "dPdy"), grads):
        try:
            np.broadcast_shapes(g.shape, P.shape)
        except ValueError:
            raise ValueError(f"{name}: shape {g.shape} does not broadcast against P {P.shape}") from None
    return P, grads[0], grads[1]


def _projected(s, P) -> np.ndarray:
    """textureProj's coordinates (GLSL 4.60 §8.9.2): P.xy / P.z for a vec3 P, P.xy / P.w for
    a vec4 (whose z is ignored), on a sampler2D."""
    if not isinstance(s, sampler2D):
        raise TypeError(f"s: the textureProj functions take a sampler2D, got {type(s).__name__}")
    a = np.asarray(P)
    if a.dtype.kind != "f":
        raise TypeError(f"P: texture coordinates must be floating point, got {a.dtype}")
    if a.ndim == 0 or a.shape[-1] not in (3, 4):
        raise ValueError(f"P: expected shape (..., 3) or (..., 4) for textureProj, got "
                         f"{'a scalar' if a.ndim == 0 else a.shape}")
    a = a.astype(np.float32, copy=False)
    with np.errstate(all="ignore"):
        return a[..., :2] / a[..., -1:]


@traceable
@other_targets
def textureProj(s, P, bias=None) -> np.ndarray:  # noqa: N802
    """GLSL textureProj(sampler2D, vec3 | vec4 P [, bias]): texture() at the projected
    coordinates (:func:`_projected`); the implicit LOD is that of the projected coordinates."""
    return texture(s, _projected(s, P), bias)


@traceable
@other_targets
def textureProjLod(s, P, lod) -> np.ndarray:  # noqa: N802
    """GLSL textureProjLod(sampler2D, vec3 | vec4 P, lod): textureLod at the projected coordinates."""
    return textureLod(s, _projected(s, P), lod)


@traceable
@other_targets
def textureProjGrad(s, P, dPdx, dPdy) -> np.ndarray:  # noqa: N802
    """GLSL textureProjGrad(sampler2D, vec3 | vec4 P, vec2 dPdx, vec2 dPdy): textureGrad at the
    projected coordinates; dPdx, dPdy are derivatives of the projected coordinates (§8.9.2)."""
    return textureGrad(s, _projected(s, P), dPdx, dPdy)


@other_targets
def textureQueryLevels(s) -> int:  # noqa: N802
    """GLSL textureQueryLevels() (§8.9.1): the levels a lookup can reach, q - level_base + 1
    with q = min(last level held, max_level) (GL 4.6 §8.14.3); llvmpipe returns the same."""
    check_sampler(s)
    return int(s.last_level - s.sampler.base_level + 1)


#: GL 4.6 Table 23.53: MIN_PROGRAM_TEXEL_OFFSET, MAX_PROGRAM_TEXEL_OFFSET (llvmpipe's too)
MIN_TEXEL_OFFSET, MAX_TEXEL_OFFSET = -8, 7


def checked_offset(offset) -> np.ndarray:
    """A texel offset: two integers in [MIN_TEXEL_OFFSET, MAX_TEXEL_OFFSET] (GLSL requires a
    constant expression; GL 4.6 §8.14.2), as int64 (2,)."""
    a = np.asarray(offset)
    if a.dtype.kind not in "iu":
        raise TypeError(f"offset: expected two integers (an ivec2), got dtype {a.dtype}")
    if a.shape != (2,):
        raise ValueError(f"offset: expected shape (2,) (one constant ivec2), got {a.shape}")
    if ((a < MIN_TEXEL_OFFSET) | (a > MAX_TEXEL_OFFSET)).any():
        raise ValueError(f"offset: components must lie in [{MIN_TEXEL_OFFSET}, {MAX_TEXEL_OFFSET}], "
                         f"got {a.tolist()}")
    return a.astype(np.int64)


@other_targets
def texelFetch(s, ij, lod) -> np.ndarray:  # noqa: N802
    """GLSL texelFetch(sampler2D, ivec2, int) (§8.9.8 / GL 4.6 §11.1.3.2): texel ij of level
    base + lod, unfiltered; texels outside the level read (0, 0, 0, 0)."""
    return _fetch(s, "texelFetch", ij, lod, np.zeros(2, np.int64))


@other_targets
def texelFetchOffset(s, ij, lod, offset) -> np.ndarray:  # noqa: N802
    """GLSL texelFetchOffset(sampler2D, ivec2, int, ivec2 offset): texelFetch of ij + offset
    (§8.9.8), offset in [-8, 7] per component."""
    return _fetch(s, "texelFetchOffset", ij, lod, checked_offset(offset))


def _fetch(s, name, ij, lod, offset) -> np.ndarray:
    if not isinstance(s, sampler2D):
        raise TypeError(f"s: {name} takes a sampler2D, got {type(s).__name__}")
    a = np.asarray(ij)
    if a.dtype.kind not in "iu":
        raise TypeError(f"ij: expected integer texel coordinates, got dtype {a.dtype}")
    if a.ndim == 0 or a.shape[-1] != 2:
        raise ValueError(f"ij: expected shape (..., 2), got {a.shape}")
    i, j = a[..., 0].astype(np.int64) + offset[0], a[..., 1].astype(np.int64) + offset[1]
    if np.ndim(lod):                  # a level per element (fetch.fetch_texels)
        levels = per_element_levels("lod", lod, a.shape[:-1]) + s.sampler.base_level
        s.lookups += i.size
        return fetch_texels(s.texture, 0, levels, i, j).reshape(a.shape[:-1] + (4,))
    d = targets.level_of("lod", s, lod)
    w, h = s.texture.sizes[d]
    inside = (i >= 0) & (i < w) & (j >= 0) & (j < h)
    rows = s.texture.offsets[d] + np.where(inside, j * w + i, 0)
    s.lookups += inside.size
    return np.where(inside[..., None], s.texture.fetch(rows), np.float32(0)).astype(np.float32)


@other_targets
def textureSize(s, lod) -> np.ndarray:  # noqa: N802
    """GLSL textureSize(): (width, height) int32 of level base + lod (cube: (S, S))."""
    check_sampler(s)
    return s.texture.sizes[targets.level_of("lod", s, lod)].astype(np.int32)
