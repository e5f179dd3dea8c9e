"""The reference sampling path in plain numpy (GL 4.6 §8.13-§8.15), one lookup per row.

This is the semantics softgl defines; the kernels ``specialize.py`` generates are its fast
twin and must agree bit for bit. For coordinates (n, 2) on a Texture2D or directions (n, 3)
on a TextureCube:

1. cube: face and (s, t) by Table 8.19 (``cube_faces``), derivatives by the quotient rule;
2. lambda from the lod or the derivatives, and the level plan of §8.14.3 (``lod``);
3. per level, a NaN coordinate reads as 0; u = s * w, v = t * h (float32, clamped to
   +-2**30), plus the texel offset (du, dv) of textureOffset & co. (§8.14.2: the same
   integer offset in the texels of every level; it does not change lambda); NEAREST takes texel (floor u, floor v); LINEAR blends i0 = floor(u - 1/2),
   i1 = i0 + 1 with alpha = frac(u - 1/2) (eq. 8.11), summing t00, t10, t01, t11 in this
   order; coordinates wrap per Table 8.20, or, on a seamless cube, cross to the adjacent
   face (§8.13.1: a corner texel is the mean of the three real ones; NEAREST clamps);
4. levels blend as (1 - frac) tau1 + frac tau2;
5. anisotropy: N lookups at P + (i/(N+1) - 1/2) dP_major, i = 1..N, summed in order / N.
"""
from __future__ import annotations

import numpy as np

from . import cube_faces, lod
from .wrap import BORDER, wrap

F32 = np.float32
U_LIMIT = F32(2.0 ** 30)


def texel_space(x: np.ndarray, size: np.ndarray, offset: int = 0) -> np.ndarray:
    with np.errstate(all="ignore"):
        x = np.where(np.isnan(x), F32(0), x)
        u = np.clip(x * size.astype(F32), -U_LIMIT, U_LIMIT)
        return u + F32(offset) if offset else u


def _fetch(tex, image, w, i, j, border):
    """Texels (i, j) of per-lookup image ``image`` (face * n_levels + level); BORDER reads border."""
    outside = (i == BORDER) | (j == BORDER)
    rows = tex.offsets[image] + np.where(outside, 0, j * w + i)
    return np.where(outside[:, None], border, tex.fetch(rows))


def tap(tex, smp, face, level, i, j, w, h, border):
    """One tap (i, j) per lookup, wrapped (Table 8.20) or folded across cube faces."""
    if tex.faces == 1 or not smp.seamless:
        return _fetch(tex, face * tex.n_levels + level, w,
                      wrap(i, w, smp.wrap_s), wrap(j, h, smp.wrap_t), border)
    i, j = np.clip(i, -1, w), np.clip(j, -1, w)
    ci, cj = np.clip(i, 0, w - 1), np.clip(j, 0, w - 1)
    oi, oj = i != ci, j != cj

    def at(f, ii, jj):
        return _fetch(tex, f * tex.n_levels + level, w, ii, jj, border)
    across_s, across_t, own = at(*cube_faces.fold_texel(face, i, cj, w)), \
        at(*cube_faces.fold_texel(face, ci, j, w)), at(face, ci, cj)
    corner = (across_s + across_t + own) / F32(3)
    return np.where((oi & oj)[:, None], corner,
                    np.where(oi[:, None], across_s, np.where(oj[:, None], across_t, own)))


def sample_level(tex, smp, face, level, s, t, linear, border, offset=(0, 0)):
    """tau of one level per lookup: NEAREST or LINEAR where ``linear`` (§8.14.2), (n, 4)."""
    w, h = tex.sizes[level, 0], tex.sizes[level, 1]
    u, v = texel_space(s, w, offset[0]), texel_space(t, h, offset[1])
    with np.errstate(all="ignore"):
        ni, nj = np.floor(u).astype(np.int64), np.floor(v).astype(np.int64)
        if tex.faces == 6 and smp.seamless:                     # NEAREST: CLAMP_TO_EDGE
            ni, nj = np.clip(ni, 0, w - 1), np.clip(nj, 0, h - 1)
        nearest = tap(tex, smp, face, level, ni, nj, w, h, border)
        u0, v0 = u - F32(0.5), v - F32(0.5)
        fu, fv = np.floor(u0), np.floor(v0)
        a, b = (u0 - fu)[:, None], (v0 - fv)[:, None]
    i0, j0 = fu.astype(np.int64), fv.astype(np.int64)
    t00, t10, t01, t11 = (tap(tex, smp, face, level, i0 + di, j0 + dj, w, h, border)
                          for di, dj in ((0, 0), (1, 0), (0, 1), (1, 1)))
    one = F32(1)
    bilinear = (one - a) * (one - b) * t00 + a * (one - b) * t10 + (one - a) * b * t01 + a * b * t11
    return np.where(linear[:, None], bilinear, nearest).astype(F32)


def _filtered(tex, smp, face, s, t, lam, border, offset):
    linear, d1, d2, frac = lod.mip_plan(lam, smp, last_level(tex, smp))
    tau1 = sample_level(tex, smp, face, d1, s, t, linear, border, offset)
    tau2 = sample_level(tex, smp, face, d2, s, t, linear, border, offset)
    f = frac[:, None]
    return np.where(d1[:, None] == d2[:, None], tau1, (F32(1) - f) * tau1 + f * tau2).astype(F32)


def last_level(tex, smp) -> int:
    """q of §8.14.3: the last level a mipmap filter may use."""
    return int(min(tex.n_levels - 1, smp.max_level))


def face_and_st(tex, coords):
    """(face, s, t) per lookup: Table 8.19 on a cube, (0, s, t) on a 2D texture."""
    if tex.faces == 6:
        return cube_faces.face_coordinates(coords)
    return np.zeros(len(coords), np.int64), coords[:, 0], coords[:, 1]


def sample(tex, smp, coords, lod_value=None, dpdx=None, dpdy=None, bias=None, offset=(0, 0)):
    """Full lookup: coords (n, 2|3) float32; lod_value (n,) or dpdx, dpdy (n, 2|3); bias (n,);
    ``offset`` the texel offset (du, dv) (2D only).

    Exactly one of ``lod_value`` (textureLod) or the derivative pair (texture in a fragment
    stage, textureGrad) is given. Returns (n, 4) float32.
    """
    n = len(coords)
    border = np.asarray(tex.format.decode_border(smp.border_color), F32)
    bias = np.zeros(n, F32) if bias is None else bias
    face, s, t = face_and_st(tex, coords)
    if lod_value is not None:
        lam = lod.final_lambda(lod_value, smp, bias)
        return _filtered(tex, smp, face, s, t, lam, border, offset)
    if tex.faces == 6:
        (dsdx, dtdx), (dsdy, dtdy) = (cube_faces.face_derivatives(coords, d, face) for d in (dpdx, dpdy))
    else:
        dsdx, dtdx, dsdy, dtdy = dpdx[:, 0], dpdx[:, 1], dpdy[:, 0], dpdy[:, 1]
    w, h = F32(tex.sizes[smp.base_level, 0]), F32(tex.sizes[smp.base_level, 1])
    rho, taps, major_x = lod.scale_factor(dsdx * w, dtdx * h, dsdy * w, dtdy * h, smp.max_anisotropy)
    lam = lod.final_lambda(lod.log2(rho, smp.approximate_lod), smp, bias)
    ds, dt = np.where(major_x, dsdx, dsdy), np.where(major_x, dtdx, dtdy)
    total = np.zeros((n, 4), F32)
    for k in range(1, int(taps.max()) + 1):
        use = taps >= k
        off = F32(k) / (taps + F32(1)) - F32(0.5)
        one_tap = (taps == 1)
        with np.errstate(all="ignore"):
            sk, tk = np.where(one_tap, s, s + off * ds), np.where(one_tap, t, t + off * dt)
        tau = _filtered(tex, smp, face, sk, tk, lam, border, offset)
        total = np.where(use[:, None], total + tau, total)
    return (total / taps[:, None]).astype(F32)
