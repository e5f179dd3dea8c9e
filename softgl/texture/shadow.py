"""Depth textures with comparison: ``sampler2DShadow``, ``samplerCubeShadow``,
``sampler2DArrayShadow`` and ``sampler1DShadow`` (GL 4.6 §8.23.1, GLSL 4.60 §8.9).

A lookup compares a reference value r (the coordinate's last component, clamped to
[0, 1] for a depth texture, §8.23.1) with each texel's depth D_t by the sampler's
compare function: 1.0 where ``r <func> D_t`` holds, else 0.0. GL lets the
implementation filter these results; softgl does what llvmpipe does: each tap of the
filter compares, then the results are weighted as the colours would be. NEAREST gives
one texel's comparison; LINEAR the bilinear blend (eq. 8.11) of the four comparisons
of its footprint (``softgl.texture.footprint``: wrap modes, border depth, seamless cube
edges; a cube-corner tap is the mean of the other three comparisons); mipmapped filters
blend the results of two levels as §8.14.3 blends texels. The level of detail is that
of the colour lookup (``query.lambda_of``), without anisotropy. Lookups run in numpy.

A cube map's direction is P.xyz and r = P.w; a 2D array's layer is P.z (the layer rule
of softgl.texture.arrays) and r = P.w.
"""
from __future__ import annotations

import numpy as np

from ..enums import COMPARE_FUNCS, compare_func_code
from . import footprint
from . import lod as _lod
from .arrays import sampler2DArray
from .binding import sampler2D, samplerCube
from .query import lambda_of
from .targets import coordinates, implicit_derivatives

F32 = np.float32
_COMPARE = (lambda r, d: np.zeros(np.broadcast_shapes(r.shape, d.shape), bool), np.less, np.equal,
            np.less_equal, np.greater, np.not_equal, np.greater_equal,
            lambda r, d: np.ones(np.broadcast_shapes(r.shape, d.shape), bool))
_DEPTH_MODES = ("luminance", "intensity", "alpha", "red")


class _Compare:
    """The compare state of a depth sampler (TEXTURE_COMPARE_FUNC; DEPTH_TEXTURE_MODE)."""

    def _compare_state(self, compare_func, depth_mode):
        self.compare = compare_func_code("compare_func", compare_func)
        if depth_mode not in _DEPTH_MODES:
            raise ValueError(f"depth_mode: expected one of {', '.join(_DEPTH_MODES)}, got {depth_mode!r}")
        self.depth_mode = depth_mode

    def compare_depths(self, ref: np.ndarray, depth: np.ndarray) -> np.ndarray:
        """1.0 where ``ref <func> depth`` (ref (n,) broadcasting against depth (..., n)), float32."""
        return _COMPARE[self.compare](ref, depth).astype(F32)

    @staticmethod
    def reference(ref, batch) -> np.ndarray:
        """clamp(ref, 0, 1) (§8.23.1) broadcast to ``batch``, float32."""
        a = np.asarray(ref, F32)
        if a.ndim and a.shape[-1] == 1 and a.shape[:-1] == tuple(batch):
            a = a[..., 0]
        return np.clip(np.broadcast_to(a, batch), F32(0), F32(1))

    def __repr__(self):
        return (f"{type(self).__name__}({self.texture!r}, compare {COMPARE_FUNCS[self.compare]}, "
                f"lookups={self.lookups})")


class sampler2DShadow(_Compare, sampler2D):  # noqa: N801  (GLSL's name)
    """A one-channel depth Texture2D with its Sampler and compare function (default
    "lequal", GL's TEXTURE_COMPARE_FUNC), as a GLSL ``sampler2DShadow`` uniform.

    ``depth_mode`` is the compatibility profile's DEPTH_TEXTURE_MODE, which fills the
    vec4 that the 1.10-1.20 ``shadow2D*`` functions return from the result r:
    luminance (r, r, r, 1), intensity (r, r, r, r), alpha (0, 0, 0, r), red (r, 0, 0, 1).
    """

    def __init__(self, texture, sampler=None, compare_func="lequal", depth_mode="luminance"):
        super().__init__(texture, sampler)
        self._compare_state(compare_func, depth_mode)


class samplerCubeShadow(_Compare, samplerCube):  # noqa: N801
    """A one-channel depth TextureCube with its compare state, as a GLSL ``samplerCubeShadow``."""

    def __init__(self, texture, sampler=None, compare_func="lequal", depth_mode="luminance"):
        super().__init__(texture, sampler)
        self._compare_state(compare_func, depth_mode)


class sampler2DArrayShadow(_Compare, sampler2DArray):  # noqa: N801
    """A one-channel depth Texture2DArray with its compare state, as a GLSL
    ``sampler2DArrayShadow``: each layer is a sampler2DShadow."""

    def __init__(self, texture, sampler=None, compare_func="lequal", depth_mode="luminance"):
        self._compare_state(compare_func, depth_mode)
        self.layer_sampler = lambda t, smp: sampler2DShadow(t, smp, compare_func, depth_mode)
        super().__init__(texture, sampler)

    # GLSL's other sampler2DArrayShadow functions (textureGrad, textureOffset) are not here
    textureLod = textureGrad = textureOffset = textureLodOffset = textureGradOffset = None
    texelFetch = texelFetchOffset = None

    def texture(self, P, bias=None):
        return texture_shadow(self, P, bias)

    def textureGather(self, P, ref, offset=(0, 0)):  # noqa: N802
        from .gather import gather
        batch, st, layer = self._split("P", coordinates("P", P, 3, "sampler2DArrayShadow"))
        refs = self.reference(ref, batch).reshape(-1)
        return self._each_layer(batch, layer, lambda s, idx: gather(s, st[idx], refs[idx], offset))


def _filtered_compare(s, coords, ref, lod=None, grads=None, bias=None, offset=(0, 0)) -> np.ndarray:
    """The filtered comparisons (n,) of flat coordinates on a sampler2DShadow / samplerCubeShadow."""
    tex, smp = s.texture, s.sampler
    face, ss, tt, lam = lambda_of(s, coords, lod, grads, bias)
    linear, d1, d2, frac = _lod.mip_plan(lam, smp, s.last_level)
    border = np.asarray(tex.format.decode_border(smp.border_color), F32)

    def level(d):
        out = np.empty(len(coords), F32)
        if linear.any():
            rows, alpha, beta = footprint.linear_rows(tex, smp, face, d, ss, tt, offset)
            taps = s.compare_depths(ref, footprint.values(tex, rows, border)[..., 0])[..., None]
            out[:] = footprint.bilinear(footprint.fill_corners(taps, rows), alpha, beta)[:, 0]
        if not linear.all():
            near = s.compare_depths(ref, footprint.values(tex, footprint.nearest_rows(
                tex, smp, face, d, ss, tt, offset), border)[..., 0])
            out[:] = np.where(linear, out, near)
        return out
    r1 = level(d1)
    s.lookups += len(coords)
    if (d1 == d2).all():                       # one level each: nothing to blend
        return r1
    r2 = level(d2)
    return np.where(d1 == d2, r1, (F32(1) - frac) * r1 + frac * r2).astype(F32)


def texture_shadow(s, P, bias=None, lod=None, grads=None, offset=(0, 0)) -> np.ndarray:
    """``texture(sampler*Shadow, P [, bias])``, or ``textureLod`` with ``lod``,
    ``textureGrad`` with ``grads`` = (dPdx, dPdy) of the coordinates without r (and the
    layer), the *Offset functions with a texel ``offset`` (du, dv) (not on cube maps):
    (..., 1) float32, the filtered comparisons of clamp(r, 0, 1) with the texels (module
    docstring). P is (s, t, r) on a sampler2DShadow / sampler1DShadow, (x, y, z, r) on a
    samplerCubeShadow, (s, t, layer, r) on a sampler2DArrayShadow."""
    if not isinstance(s, _Compare):
        raise TypeError(f"s: expected a shadow sampler, got {type(s).__name__}")
    width = 3 if isinstance(s, sampler2DShadow) else 4
    P = np.asarray(P, F32)
    if P.ndim == 0 or P.shape[-1] != width:
        raise ValueError(f"P: expected shape (..., {width}) (coordinates, reference) for a "
                         f"{type(s).__name__}, got {P.shape}")
    batch = P.shape[:-1]
    flat = P.reshape(-1, width)
    n = len(flat)
    ref = s.reference(flat[:, -1], (n,))
    lods = None if lod is None else np.broadcast_to(np.asarray(lod, F32).reshape(-1), (n,))
    biases = None if bias is None else np.broadcast_to(np.asarray(bias, F32).reshape(-1), (n,))
    if isinstance(s, samplerCubeShadow) and any(offset):
        raise TypeError("offset: GLSL has no texel offsets on cube maps")
    offset = tuple(int(o) for o in offset)
    coords = flat[:, :2] if isinstance(s, sampler2DArrayShadow) else flat[:, :-1]
    if grads is not None:
        k = coords.shape[1]
        grads = [np.broadcast_to(coordinates(name, g, k, f"{type(s).__name__}'s derivatives"),
                                 batch + (k,)).reshape(-1, k) for name, g in zip(("dPdx", "dPdy"), grads)]
    if isinstance(s, sampler2DArrayShadow):
        layer = s._split("P", P[..., :3])[2]
        if grads is None and lods is None:
            grads = implicit_derivatives(coords)                # over whole quads, before the layers
            lods = np.zeros(n, F32) if grads is None else None

        def run(layer_sampler, idx):
            pick = (lambda a: None if a is None else a[idx])
            return _filtered_compare(layer_sampler, coords[idx], ref[idx], pick(lods),
                                     None if grads is None else [g[idx] for g in grads], pick(biases),
                                     offset)[:, None]
        return s._each_layer(batch, layer, run, width=1)
    return _filtered_compare(s, coords, ref, lods, grads, biases, offset).reshape(batch + (1,))


def depth_mode_vec4(s, r) -> np.ndarray:
    """The vec4 a compatibility ``shadow2D`` returns for comparison results r (..., 1)."""
    zero, one = np.zeros_like(r), np.ones_like(r)
    parts = {"luminance": (r, r, r, one), "intensity": (r, r, r, r), "alpha": (zero, zero, zero, r),
             "red": (r, zero, zero, one)}[s.depth_mode]
    return np.concatenate(parts, axis=-1)


class sampler1DShadow(sampler2DShadow):  # noqa: N801  (GLSL's name)
    """A 1D depth texture (a Texture2D one texel high) with its compare state, as a GLSL
    ``sampler1DShadow``; look up (s, 0.5, reference), as softgl.texture.sampler1D does."""

    def __init__(self, texture, sampler=None, compare_func="lequal", depth_mode="luminance"):
        if texture.sizes[0][1] != 1:
            raise ValueError(f"texture: a 1D texture is one texel high, got height {texture.sizes[0][1]}")
        super().__init__(texture, sampler, compare_func, depth_mode)
