"""The level of detail of a lookup, and GLSL's ``textureQueryLod`` (GL 4.6 §8.14.1,
§8.14.3; GLSL 4.60 §8.9.1).

``lambda_of`` is the lambda of §8.14.1 for a sampler2D / samplerCube lookup, as the
sampling paths compute it (``lod``'s scale factor, log2 and eq. 8.6; on a cube, the
derivatives of the face coordinates by the quotient rule), from an explicit lod, given
derivatives, or texture()'s implicit per-quad ones. Anisotropy (N taps) does not change
lambda's use here: the footprint-based lookups (filtered depth comparison) are isotropic.

textureQueryLod(s, P) returns vec2(x, y), relative to the base level:

* y = lambda' (eq. 8.6 before the [min_lod, max_lod] clamp: lambda_base plus the
  sampler's bias), the computed level of detail;
* x = the level(s) a lookup reads: 0 for a min filter without mipmaps; for
  *_MIPMAP_NEAREST the level d chosen by §8.14.3 (ceil(lambda + 1/2) - 1, 0 when
  lambda <= 1/2); for *_MIPMAP_LINEAR lambda itself, so that frac(x) is the blend
  between the two levels; clamped to [0, q - base] (q the last usable level).

Implicit derivatives need a fragment stage (GLSL allows textureQueryLod only there);
elsewhere lambda_base is 0.
"""
from __future__ import annotations

import dataclasses

import numpy as np

from ..enums import LINEAR_MIPMAP_NEAREST, NEAREST_MIPMAP_NEAREST
from . import cube_faces
from . import lod as _lod
from .binding import _BoundSampler, samplerCube
from .filter_reference import face_and_st
from .targets import TargetSampler, coordinates, implicit_derivatives

F32 = np.float32


def lambda_of(s, P, lod=None, grads=None, bias=None, unclamped=False):
    """(face, s, t, lambda) per lookup of flat coordinates P (n, 2 | 3) on sampler2D /
    samplerCube ``s``; ``unclamped`` gives lambda' (before [min_lod, max_lod])."""
    tex, smp = s.texture, s.sampler
    n = len(P)
    bias = np.zeros(n, F32) if bias is None else bias
    face, ss, tt = face_and_st(tex, P)
    if lod is None and grads is None:
        grads = implicit_derivatives(P)
        lod = np.zeros(n, F32) if grads is None else None
    if lod is not None:
        base = lod
    else:
        if tex.faces == 6:
            (dsdx, dtdx), (dsdy, dtdy) = (cube_faces.face_derivatives(P, d, face) for d in grads)
        else:
            (dsdx, dtdx), (dsdy, dtdy) = ((d[:, 0], d[:, 1]) for d in grads)
        w, h = F32(tex.sizes[smp.base_level, 0]), F32(tex.sizes[smp.base_level, 1])
        rho = _lod.scale_factor(dsdx * w, dtdx * h, dsdy * w, dtdy * h, 1.0)[0]
        base = _lod.log2(rho, smp.approximate_lod)
    return face, ss, tt, _lod.final_lambda(base, unclamped_sampler(smp) if unclamped else smp, bias)


def unclamped_sampler(smp):
    """``smp`` without its [min_lod, max_lod] range: final_lambda then gives lambda' (eq. 8.6)."""
    return dataclasses.replace(smp, min_lod=-np.inf, max_lod=np.inf)


def query_lod(lam_unclamped: np.ndarray, lam: np.ndarray, smp, last_level: int) -> np.ndarray:
    """vec2(x, y) of textureQueryLod from lambda' and lambda (module docstring), (n, 2)."""
    top = F32(last_level - smp.base_level)
    if not smp.uses_mipmaps:
        x = np.zeros_like(lam)
    elif smp.min_filter in (NEAREST_MIPMAP_NEAREST, LINEAR_MIPMAP_NEAREST):
        with np.errstate(invalid="ignore"):
            near = np.ceil(lam.astype(np.float64) + 0.5) - 1
        x = np.where(lam <= F32(0.5), F32(0), near).astype(F32)
    else:
        x = lam
    return np.stack([np.clip(x, F32(0), top), lam_unclamped], axis=-1).astype(F32)


def textureQueryLod(s, P) -> np.ndarray:  # noqa: N802  (GLSL's name)
    """GLSL textureQueryLod(sampler, P) (module docstring): (..., 2) float32. P is (..., 2)
    for 2D textures and 2D arrays (without the layer), (..., 3) for cube maps (arrays)
    and 3D textures."""
    if isinstance(s, TargetSampler):
        return s.call("textureQueryLod", P)
    if not isinstance(s, _BoundSampler):
        raise TypeError(f"s: expected a sampler, got {type(s).__name__}")
    width = 3 if isinstance(s, samplerCube) else 2
    P = coordinates("P", P, width, type(s).__name__)
    flat = P.reshape(-1, width)
    grads = implicit_derivatives(flat)
    lam_u = lambda_of(s, flat, grads=grads, unclamped=True)[3]
    lam = lambda_of(s, flat, grads=grads)[3]
    return query_lod(lam_u, lam, s.sampler, s.last_level).reshape(P.shape[:-1] + (2,))
