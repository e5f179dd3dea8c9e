"""3D textures: ``Texture3D`` and GLSL's ``sampler3D`` (GL 4.6 §8.14.1-§8.14.3), numpy.

A 3D lookup is the 2D one with a third axis throughout:

* u = s w, v = t h, w' = r d (texel space of the level), each coordinate wrapped by its
  own mode (wrap_s, wrap_t, wrap_r; Table 8.20 via ``wrap.wrap``);
* NEAREST reads texel (floor u, floor v, floor w'); LINEAR blends the 2x2x2 texels
  i0 = floor(u - 1/2), j0, k0 and their +1 neighbours with weights alpha, beta, gamma
  = frac(u - 1/2), ... (eq. 8.11 with the gamma term): the bilinear blends of slices
  k0 and k1, then (1 - gamma) tau_k0 + gamma tau_k1;
* the scale factor has the w terms (eq. 8.7-8.9): rho = max(|dP/dx|, |dP/dy|) of the
  texel-space derivatives (du, dv, dw'); lambda and the level plan are ``lod``'s, and
  the LINEAR_MIPMAP_LINEAR blend of two levels makes the filter trilinear across slices
  and levels at once. Anisotropic filtering is not applied to 3D textures (isotropic);
* textureOffset & co take an ivec3 offset (du, dv, dw') added in texel space.

Mip levels halve every axis (max(1, floor(size / 2)), §8.14.4); ``mipmaps=True`` builds
them with the area filter of ``mipmaps.tap_weights`` along each axis (the 2x2x2 box on
even sizes). Lookups run in numpy (no numba twin yet).
"""
from __future__ import annotations

import numpy as np

from . import lod as _lod
from . import lookup as _lookup
from .binding import checked_binding
from .filter_reference import texel_space
from .formats import image_format
from .mipmaps import full_chain_length, tap_weights
from .query import query_lod, unclamped_sampler
from .sampler import Sampler
from .targets import (LevelSizes, TargetSampler, coordinates, implicit_derivatives, integer_coordinates,
                      level_of, per_element_levels)
from .wrap import BORDER, wrap

F32 = np.float32


def _reduce_axis(a: np.ndarray, axis: int) -> np.ndarray:
    """One axis of the area-average reduction (mipmaps.tap_weights), float64."""
    first, num, den = tap_weights(a.shape[axis])
    n = a.shape[axis]
    out = 0
    for k in range(3):
        taken = np.take(a, np.minimum(first + k, n - 1), axis=axis)
        shape = [1] * a.ndim
        shape[axis] = len(first)
        out = out + taken * num[:, k].reshape(shape)
    return out / den


class Texture3D(LevelSizes):
    """A 3D texture: ``volume`` (D, H, W, C), C in 1..4, uint8 (unorm), float16 or float32,
    slice 0 at r = 0 and row 0 at t = 0; or a list of levels; ``mipmaps=True`` builds the
    chain (area filter, see the module docstring). Stored decoded as float32 RGBA: level d
    is ``data[offsets[d]:...]`` of ``sizes[d] = (width, height, depth)``, index
    (k * h + j) * w + i."""

    def __init__(self, volume, mipmaps: bool = False, srgb: bool = False):
        given = list(volume) if isinstance(volume, (list, tuple)) else [volume]
        if not given:
            raise ValueError("volume: expected a (D, H, W, C) array or a non-empty list of levels")
        if mipmaps and len(given) > 1:
            raise ValueError("mipmaps: levels were given level by level; pass mipmaps=False")
        arrays = [image_format(f"volume[{d}]" if len(given) > 1 else "volume", lv, srgb, ndim=4)
                  for d, lv in enumerate(given)]
        fmt = arrays[0][1]
        if any(f != fmt for _, f in arrays):
            raise ValueError(f"volume: every level must have the format of level 0 ({fmt})")
        levels = [fmt.decode(a) for a, _ in arrays]
        for d in range(1, len(levels)):
            want = tuple(max(1, n // 2) for n in levels[d - 1].shape[:3])
            if levels[d].shape[:3] != want:
                raise ValueError(f"volume[{d}]: expected (D, H, W) {want} (half of level {d - 1}), "
                                 f"got {levels[d].shape[:3]}")
        if mipmaps:
            while len(levels) < full_chain_length(max(levels[0].shape[:3]), 1):
                nxt = levels[-1].astype(np.float64)
                for axis in range(3):
                    nxt = _reduce_axis(nxt, axis)
                levels.append(fmt.store(nxt.astype(F32)))
        self.format = fmt
        self.n_levels = len(levels)
        self.sizes = np.array([lv.shape[2::-1] for lv in levels], np.int64)
        counts = np.array([lv[..., 0].size for lv in levels], np.int64)
        self.offsets = np.concatenate([[0], np.cumsum(counts)[:-1]]).astype(np.int64)
        self.data = np.ascontiguousarray(np.concatenate([lv.reshape(-1, 4) for lv in levels]), F32)

    @property
    def depth(self) -> int:
        return int(self.sizes[0, 2])

    def level(self, d: int) -> np.ndarray:
        """Level ``d`` as a (depth, height, width, 4) float32 view."""
        w, h, dd = self.sizes[d]
        return self.data[self.offsets[d]:self.offsets[d] + w * h * dd].reshape(dd, h, w, 4)

    def __repr__(self):
        return (f"Texture3D({self.width}x{self.height}x{self.depth}, {self.format.channels}ch "
                f"{self.format.dtype}, {self.n_levels} levels)")


def _fetch(tex, level, i, j, k, border):
    outside = (i == BORDER) | (j == BORDER) | (k == BORDER)
    w, h = tex.sizes[level, 0], tex.sizes[level, 1]
    rows = tex.offsets[level] + np.where(outside, 0, (k * h + j) * w + i)
    return np.where(outside[:, None], border, tex.data[rows])


def sample_level(tex, smp, level, s, t, r, linear, border, offset=(0, 0, 0)) -> np.ndarray:
    """tau of level ``level`` (n,) per lookup: NEAREST, or trilinear where ``linear``, (n, 4)."""
    sizes = tex.sizes[level]
    u, v, w = (texel_space(x, sizes[:, a], offset[a]) for a, x in enumerate((s, t, r)))
    modes = (smp.wrap_s, smp.wrap_t, smp.wrap_r)

    def texel(ii, jj, kk):
        i, j, k = (wrap(x, sizes[:, a], modes[a]) for a, x in enumerate((ii, jj, kk)))
        return _fetch(tex, level, i, j, k, border)
    out = np.empty((len(level), 4), F32)
    if not linear.all():
        with np.errstate(all="ignore"):
            out[:] = texel(*(np.floor(x).astype(np.int64) for x in (u, v, w)))
    if not linear.any():
        return out
    with np.errstate(all="ignore"):
        low = [x - F32(0.5) for x in (u, v, w)]
        fl = [np.floor(x) for x in low]
        a, b, c = ((x - f)[:, None] for x, f in zip(low, fl))
    i0, j0, k0 = (f.astype(np.int64) for f in fl)
    one = F32(1)

    def slice_at(kk):
        t00, t10, t01, t11 = (texel(i0 + di, j0 + dj, kk) for di, dj in ((0, 0), (1, 0), (0, 1), (1, 1)))
        return (one - a) * (one - b) * t00 + a * (one - b) * t10 + (one - a) * b * t01 + a * b * t11
    trilinear = (one - c) * slice_at(k0) + c * slice_at(k0 + 1)
    return np.where(linear[:, None], trilinear, out).astype(F32)


class sampler3D(TargetSampler):  # noqa: N801  (GLSL's name)
    """A Texture3D with its Sampler, as a GLSL ``sampler3D`` uniform; binding checks the
    mip chain as sampler2D does (§8.17)."""

    coords = 3

    def __init__(self, texture, sampler: Sampler | None = None):
        sampler = checked_binding(texture, sampler, Texture3D)
        self.texture, self.sampler = texture, sampler
        self.last_level = min(texture.n_levels - 1, sampler.max_level)
        self.lookups = 0

    def textureQueryLod(self, P):  # noqa: N802
        """textureQueryLod(sampler3D, vec3) (softgl.texture.query)."""
        grads = implicit_derivatives(coordinates("P", P, 3, "sampler3D").reshape(-1, 3))
        lam_u = self.lambda_of(P, grads=grads, unclamped=True)[1]
        lam = self.lambda_of(P, grads=grads)[1]
        return query_lod(lam_u, lam, self.sampler, self.last_level).reshape(np.shape(P)[:-1] + (2,))

    def lambda_of(self, P, lod=None, grads=None, bias=None, unclamped=False):
        """(flat P (n, 3), lambda (n,)) of a lookup: the explicit lod, the derivatives
        ``grads``, or texture()'s implicit ones (module docstring; eq. 8.6-8.9);
        ``unclamped``: lambda' (before [min_lod, max_lod])."""
        P = coordinates("P", P, 3, "sampler3D")
        batch, flat = P.shape[:-1], P.reshape(-1, 3)
        n = len(flat)
        smp = unclamped_sampler(self.sampler) if unclamped else self.sampler
        bias = np.zeros(n, F32) if bias is None else _lookup.per_element("bias", bias, batch)
        if lod is None and grads is None:
            grads = implicit_derivatives(flat)
            lod = 0.0 if grads is None else None
        if lod is not None:
            return flat, _lod.final_lambda(_lookup.per_element("lod", lod, batch), smp, bias)
        size = self.texture.sizes[smp.base_level].astype(F32)
        with np.errstate(all="ignore"):
            px, py = (np.sqrt(((np.broadcast_to(coordinates(name, g, 3, "sampler3D's derivatives"),
                                                batch + (3,)).reshape(-1, 3) * size) ** 2).sum(axis=1))
                      for name, g in zip(("dPdx", "dPdy"), grads))
        rho = np.maximum(px, py).astype(F32)
        return flat, _lod.final_lambda(_lod.log2(rho, smp.approximate_lod), smp, bias)

    def _sample(self, P, lod=None, grads=None, bias=None, offset=(0, 0, 0)):
        batch = np.shape(P)[:-1]
        flat, lam = self.lambda_of(P, lod, grads, bias)
        tex, smp = self.texture, self.sampler
        linear, d1, d2, frac = _lod.mip_plan(lam, smp, self.last_level)
        border = np.asarray(tex.format.decode_border(smp.border_color), F32)
        s, t, r = flat[:, 0], flat[:, 1], flat[:, 2]
        tau1 = sample_level(tex, smp, d1, s, t, r, linear, border, offset)
        self.lookups += len(flat)
        if (d1 == d2).all():                   # one level each: nothing to blend
            return tau1.reshape(tuple(batch) + (4,))
        tau2 = sample_level(tex, smp, d2, s, t, r, linear, border, offset)
        f = frac[:, None]
        out = np.where(d1[:, None] == d2[:, None], tau1, (F32(1) - f) * tau1 + f * tau2)
        return out.astype(F32).reshape(tuple(batch) + (4,))

    def texture(self, P, bias=None):
        return self._sample(P, bias=bias)

    def textureLod(self, P, lod):  # noqa: N802  (GLSL's names)
        return self._sample(P, lod=lod)

    def textureGrad(self, P, dPdx, dPdy):  # noqa: N802
        return self._sample(P, grads=(dPdx, dPdy))

    def textureOffset(self, P, offset, bias=None):  # noqa: N802
        return self._sample(P, bias=bias, offset=_offset3(offset))

    def textureLodOffset(self, P, lod, offset):  # noqa: N802
        return self._sample(P, lod=lod, offset=_offset3(offset))

    def textureGradOffset(self, P, dPdx, dPdy, offset):  # noqa: N802
        return self._sample(P, grads=(dPdx, dPdy), offset=_offset3(offset))

    def textureProj(self, P, bias=None):  # noqa: N802
        return self.texture(_projected(P), bias)

    def textureProjLod(self, P, lod):  # noqa: N802
        return self.textureLod(_projected(P), lod)

    def textureProjGrad(self, P, dPdx, dPdy):  # noqa: N802
        return self.textureGrad(_projected(P), dPdx, dPdy)

    def texelFetch(self, P, lod, offset=(0, 0, 0)):  # noqa: N802
        """texelFetch(sampler3D, ivec3, lod): per-element lod; outside the level (0, 0, 0, 0)."""
        P = integer_coordinates("P", P, 3)
        batch, flat = P.shape[:-1], P.reshape(-1, 3) + np.asarray(offset, np.int64)
        levels = per_element_levels("lod", lod, batch).reshape(-1) + self.sampler.base_level
        tex = self.texture
        valid = (levels >= 0) & (levels < tex.n_levels)
        d = np.where(valid, levels, 0)
        inside = valid & ((flat >= 0) & (flat < tex.sizes[d])).all(axis=1)
        zero = np.zeros(4, F32)
        out = _fetch(tex, d, *(np.where(inside, flat[:, a], 0) for a in range(3)), zero)
        self.lookups += len(flat)
        return np.where(inside[:, None], out, zero).astype(F32).reshape(batch + (4,))

    def texelFetchOffset(self, P, lod, offset):  # noqa: N802
        return self.texelFetch(P, lod, _offset3(offset))

    def textureSize(self, lod):  # noqa: N802
        """ivec3 (width, height, depth) of level base + lod."""
        return self.texture.sizes[level_of("lod", self, lod)].astype(np.int32)

    def textureQueryLevels(self):  # noqa: N802
        return int(self.last_level - self.sampler.base_level + 1)


def _offset3(offset) -> np.ndarray:
    """A constant ivec3 texel offset in [MIN_TEXEL_OFFSET, MAX_TEXEL_OFFSET] (GL 4.6 §8.14.2)."""
    a = np.asarray(offset)
    if a.dtype.kind not in "iu" or a.shape != (3,):
        raise TypeError(f"offset: expected three integers (an ivec3), got {offset!r}")
    if ((a < _lookup.MIN_TEXEL_OFFSET) | (a > _lookup.MAX_TEXEL_OFFSET)).any():
        raise ValueError(f"offset: components must lie in [{_lookup.MIN_TEXEL_OFFSET}, "
                         f"{_lookup.MAX_TEXEL_OFFSET}], got {a.tolist()}")
    return a.astype(np.int64)


def _projected(P) -> np.ndarray:
    """textureProj's coordinates on a sampler3D (GLSL 4.60 §8.9.2): P.xyz / P.w of a vec4."""
    P = coordinates("P", P, 4, "textureProj on a sampler3D")
    with np.errstate(all="ignore"):
        return P[..., :3] / P[..., 3:]
