"""Array textures: ``sampler2DArray`` and ``samplerCubeArray`` (GL 4.6 §8.13, §8.14.2).

An array texture is a stack of layers that share one size and mip chain; a lookup reads
the layer l = clamp(RNE(r), 0, layers - 1) of its last coordinate r (GL 4.6 §8.14.2,
``targets.array_layer``) and is then the 2D (or cube map) lookup of that layer, with the
level of detail of the 2D (cube) coordinates alone. So softgl keeps each layer as a
Texture2D (TextureCube) and runs every lookup on the 2D (cube) path of its layer, one
call per distinct layer of a batch: the same numbers as ``sg.texture`` on that layer.
texelFetch takes a per-element level; a level, layer or texel outside the texture reads
(0, 0, 0, 0), as llvmpipe does (GL leaves it undefined, §11.1.3.2).
"""
from __future__ import annotations

import numpy as np

from . import lookup as _lookup
from .binding import sampler2D, samplerCube
from .fetch import fetch_texels
from .query import textureQueryLod
from .sampler import Sampler
from .targets import (LevelSizes, TargetSampler, array_layer, coordinates, implicit_derivatives,
                      integer_coordinates, level_of, per_element_levels)
from .textures import Texture2D, TextureCube


class _ArrayTexture(LevelSizes):
    layer_type: type = Texture2D
    axes = 4                                     # (layers, H, W, C)

    def __init__(self, layers, mipmaps: bool = False, srgb: bool = False, mipmap_filter: str = "area"):
        given = list(layers) if isinstance(layers, (list, tuple)) else [layers]
        arrays = [np.asarray(lv) for lv in given]
        for d, a in enumerate(arrays):
            if a.ndim != self.axes:
                raise ValueError(f"layers{'' if len(arrays) == 1 else f'[{d}]'}: expected {self.axes} "
                                 f"axes (layers, ..., channels), got shape {a.shape}")
        if not len(arrays) or not len(arrays[0]):
            raise ValueError("layers: expected at least one layer")
        if any(len(a) != len(arrays[0]) for a in arrays):
            raise ValueError(f"layers: every level must have {len(arrays[0])} layers, got "
                             f"{[len(a) for a in arrays]}")
        self.layers = [self.layer_type([a[k] for a in arrays] if len(arrays) > 1 else arrays[0][k],
                                       mipmaps=mipmaps, srgb=srgb, mipmap_filter=mipmap_filter)
                       for k in range(len(arrays[0]))]
        first = self.layers[0]
        self.format, self.n_levels, self.sizes = first.format, first.n_levels, first.sizes

    @property
    def depth(self) -> int:
        """The number of layers."""
        return len(self.layers)

    def __repr__(self):
        return (f"{type(self).__name__}({self.width}x{self.height}x{self.depth} layers, "
                f"{self.format.channels}ch {self.format.dtype}, {self.n_levels} levels)")


class Texture2DArray(_ArrayTexture):
    """A 2D array texture: ``layers`` (L, H, W, C) (uint8 unorm, float16, float32, as
    Texture2D), or a list of levels each (L, h, w, C); ``mipmaps=True`` builds each
    layer's chain as Texture2D does (glGenerateMipmap filters within a layer)."""


class TextureCubeArray(_ArrayTexture):
    """A cube map array: ``layers`` (L, 6, S, S, C), layer k's faces in GL order (as
    TextureCube), or a list of levels each (L, 6, s, s, C)."""

    layer_type = TextureCube
    axes = 5


class _LayeredSampler(TargetSampler):
    """Lookups of an array texture, each on the 2D / cube sampler of its layer."""

    texture_type: type = object
    layer_sampler: type = object
    coords = 3                                   # the 2D / cube coordinates, then the layer

    def __init__(self, texture, sampler: Sampler | None = None):
        if not isinstance(texture, self.texture_type):
            raise TypeError(f"texture: expected a {self.texture_type.__name__}, got {type(texture).__name__}")
        self.texture = texture
        self.layers = [self.layer_sampler(t, sampler) for t in texture.layers]
        self.sampler = self.layers[0].sampler
        self.last_level = self.layers[0].last_level

    @property
    def lookups(self) -> int:
        return sum(s.lookups for s in self.layers)

    def _split(self, name, P):
        P = coordinates(name, P, self.coords, type(self).__name__)
        flat = P.reshape(-1, self.coords)
        return P.shape[:-1], flat[:, :-1], array_layer(flat[:, -1], self.texture.depth)

    def _each_layer(self, batch, layer, run, width=4, dtype=np.float32) -> np.ndarray:
        """run(layer sampler, indices) -> (k, width) per distinct layer, assembled in order."""
        out = np.empty((len(layer), width), dtype)
        for k in np.unique(layer):
            idx = np.flatnonzero(layer == k)
            out[idx] = run(self.layers[k], idx)
        return out.reshape(tuple(batch) + (width,))

    def _sample(self, name, P, lod=None, grads=None, bias=None, offset=(0, 0)):
        batch, st, layer = self._split(name, P)
        n = len(st)
        if lod is None and grads is None:
            grads = implicit_derivatives(st)
            lod = 0.0 if grads is None else None
        lods = None if lod is None else _lookup.per_element("lod", lod, batch)
        biases = None if bias is None else _lookup.per_element("bias", bias, batch)
        if grads is not None:
            k = self.coords - 1
            grads = [np.broadcast_to(coordinates(g, d, k, f"{type(self).__name__}'s derivatives"),
                                     tuple(batch) + (k,)).reshape(-1, k) for g, d in zip(("dPdx", "dPdy"), grads)]

        def run(s, idx):
            kw = dict(offset=offset, bias=None if biases is None else biases[idx][:, None])
            if lods is not None:
                return _lookup.sample_batch(s, st[idx], lod=lods[idx][:, None], **kw)
            return _lookup.sample_batch(s, st[idx], dpdx=grads[0][idx], dpdy=grads[1][idx], **kw)
        return self._each_layer(batch, layer, run) if n else np.zeros(tuple(batch) + (4,), np.float32)

    def texture(self, P, bias=None):
        return self._sample("P", P, bias=bias)

    def textureLod(self, P, lod):  # noqa: N802  (GLSL's names)
        return self._sample("P", P, lod=lod)

    def textureGrad(self, P, dPdx, dPdy):  # noqa: N802
        return self._sample("P", P, grads=(dPdx, dPdy))

    def textureSize(self, lod):  # noqa: N802
        """ivec3 (width, height, layers) of level base + lod (GLSL 4.60 §8.9.1)."""
        w, h = self.texture.sizes[level_of("lod", self, lod)]
        return np.array([w, h, self.texture.depth], np.int32)

    def textureQueryLevels(self):  # noqa: N802
        return int(self.last_level - self.sampler.base_level + 1)

    def textureQueryLod(self, P):  # noqa: N802
        """textureQueryLod on the coordinates without the layer: every layer's is the same."""
        return textureQueryLod(self.layers[0], P)

    def textureGather(self, P, comp=0, offset=(0, 0)):  # noqa: N802
        """textureGather of each lookup's layer (softgl.texture.gather)."""
        from .gather import component, gather

        comp = component(self, comp)
        batch, st, layer = self._split("P", P)
        return self._each_layer(batch, layer, lambda s, idx: gather(s, st[idx], comp, offset))


class sampler2DArray(_LayeredSampler):  # noqa: N801  (GLSL's name)
    """A Texture2DArray with its Sampler, as a GLSL ``sampler2DArray``: P = (s, t, layer)."""

    texture_type = Texture2DArray
    layer_sampler = sampler2D

    def textureOffset(self, P, offset, bias=None):  # noqa: N802
        return self._sample("P", P, bias=bias, offset=_lookup.checked_offset(offset))

    def textureLodOffset(self, P, lod, offset):  # noqa: N802
        return self._sample("P", P, lod=lod, offset=_lookup.checked_offset(offset))

    def textureGradOffset(self, P, dPdx, dPdy, offset):  # noqa: N802
        return self._sample("P", P, grads=(dPdx, dPdy), offset=_lookup.checked_offset(offset))

    def texelFetch(self, P, lod, offset=(0, 0)):  # noqa: N802
        """texelFetch(sampler2DArray, ivec3 (i, j, layer), lod): per-element lod; outside
        the texture (0, 0, 0, 0) (module docstring)."""
        P = integer_coordinates("P", P, 3)
        batch = P.shape[:-1]
        flat = P.reshape(-1, 3)
        lods = per_element_levels("lod", lod, batch).reshape(-1) + self.sampler.base_level
        layer = flat[:, 2]
        inside = (layer >= 0) & (layer < self.texture.depth)
        out = np.zeros((len(flat), 4), np.float32)
        for k in np.unique(layer[inside]):
            idx = np.flatnonzero(layer == k)
            s = self.layers[k]
            s.lookups += len(idx)
            out[idx] = fetch_texels(s.texture, 0, lods[idx], flat[idx, 0] + offset[0], flat[idx, 1] + offset[1])
        return out.reshape(batch + (4,))

    def texelFetchOffset(self, P, lod, offset):  # noqa: N802
        return self.texelFetch(P, lod, _lookup.checked_offset(offset))


class samplerCubeArray(_LayeredSampler):  # noqa: N801
    """A TextureCubeArray with its Sampler, as a GLSL ``samplerCubeArray``: P = (x, y, z, layer)."""

    texture_type = TextureCubeArray
    layer_sampler = samplerCube
    coords = 4
