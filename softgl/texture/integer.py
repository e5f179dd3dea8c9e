"""Integer textures: ``isampler*`` / ``usampler*`` of 2D, 3D, 2D array and cube map
textures (GL 4.6 §8.17, §11.1.3.5; GLSL 4.60 §8.9), unfiltered.

An integer texture holds signed (int8/16/32) or unsigned (uint8/16/32) texels that a
lookup returns unconverted as an ivec4 / uvec4 (missing channels G = B = 0, A = 1).
It is *complete* (§8.17) only with mag filter NEAREST and min filter NEAREST or
NEAREST_MIPMAP_NEAREST (the latter with every level of the chain); an incomplete
integer texture reads (0, 0, 0, 1) in every lookup, texelFetch included (§11.1.3.5),
which is what GL does with Sampler()'s default LINEAR filters. (llvmpipe returns
(0, 0, 0, 0) from texelFetch there and the bits of 1.0f as alpha from texture().)

softgl selects texels by the float targets' own NEAREST paths: each integer texture
keeps a float32 *index texture* of its target whose texel value is 1 + the texel's row in
the integer storage, sampled with NEAREST filters and a border of 0 (exact in float32
below 2**24 texels); a lookup maps the index back to the integer texel, 0 to the border
colour (the Sampler's border_color, as integers) or, for texelFetch, to (0, 0, 0, 0)
outside the level. So wrap modes, levels, offsets and layers are the float targets'.
textureGather reads component ``comp`` of the four footprint texels (not on cube maps,
whose corner rule averages texels).
"""
from __future__ import annotations

import dataclasses

import numpy as np

from ..enums import NEAREST, NEAREST_MIPMAP_NEAREST
from . import gather as _gather
from . import lookup as _lookup
from .arrays import Texture2DArray, sampler2DArray
from .binding import sampler2D, samplerCube
from .mipmaps import full_chain_length
from .sampler import Sampler
from .targets import TargetSampler
from .texture3d import Texture3D, sampler3D
from .textures import Texture2D, TextureCube

#: target -> (float texture class, float sampler class, level axes without channels)
_TARGETS = {"2D": (Texture2D, sampler2D, 2), "3D": (Texture3D, sampler3D, 3),
            "2DArray": (Texture2DArray, sampler2DArray, 3), "Cube": (TextureCube, samplerCube, 3)}
_LIMIT = 1 << 24


class IntegerTexture:
    """An integer texture of ``target`` "2D" (H, W, C), "3D" (D, H, W, C), "2DArray"
    (L, H, W, C) or "Cube" (6, S, S, C): ``texels`` an integer array of that shape (C in
    1..4) or a list of its mip levels. Signed dtypes make an isampler's texture, unsigned
    ones a usampler's. GL generates no mipmaps for integer formats: give the levels."""

    def __init__(self, texels, target: str = "2D"):
        if target not in _TARGETS:
            raise ValueError(f"target: expected one of {', '.join(_TARGETS)}, got {target!r}")
        kind, _, axes = _TARGETS[target]
        given = list(texels) if isinstance(texels, (list, tuple)) else [texels]
        arrays = [np.asarray(a) for a in given]
        for d, a in enumerate(arrays):
            if a.dtype.kind not in "iu" or a.dtype.itemsize > 4:
                raise TypeError(f"texels: expected (u)int8/16/32 texels, got {a.dtype}")
            if a.ndim != axes + 1 or not 1 <= a.shape[-1] <= 4:
                raise ValueError(f"texels[{d}]: expected {axes} axes and 1..4 channels for a {target} "
                                 f"texture, got shape {a.shape}")
            if a.dtype.kind != arrays[0].dtype.kind:
                raise TypeError("texels: every level must be signed, or every level unsigned")
        self.target, self.signed = target, arrays[0].dtype.kind == "i"
        dtype = np.int32 if self.signed else np.uint32
        fill = np.array([0, 0, 0, 1], dtype)
        rows, index, start = [], [], 0
        for a in arrays:
            flat = np.empty((a[..., 0].size, 4), dtype)
            flat[:] = fill
            flat[:, :a.shape[-1]] = a.reshape(-1, a.shape[-1])
            rows.append(flat)
            index.append((start + 1 + np.arange(len(flat), dtype=np.float64)).astype(np.float32)
                         .reshape(a.shape[:-1] + (1,)))
            start += len(flat)
        if start >= _LIMIT:
            raise ValueError(f"texels: {start} texels; integer textures hold fewer than 2**24")
        self.data = np.concatenate(rows)
        self.index = kind(index if len(index) > 1 else index[0])
        self.n_levels, self.sizes = self.index.n_levels, self.index.sizes

    def __repr__(self):
        return (f"IntegerTexture({self.target}, {'signed' if self.signed else 'unsigned'}, "
                f"{self.n_levels} levels)")


class _IntegerSampler(TargetSampler):
    """An integer texture of one target with its Sampler (module docstring)."""

    target, signed = "2D", True

    def __init__(self, texture, sampler: Sampler | None = None):
        name = type(self).__name__
        if not isinstance(texture, IntegerTexture):
            raise TypeError(f"texture: expected an IntegerTexture, got {type(texture).__name__}")
        if texture.target != self.target or texture.signed != self.signed:
            raise TypeError(f"texture: a {name} reads a {'signed' if self.signed else 'unsigned'} "
                            f"{self.target} IntegerTexture, got {texture!r}")
        sampler = Sampler() if sampler is None else sampler
        if not isinstance(sampler, Sampler):
            raise TypeError(f"sampler: expected a softgl Sampler or None, got {type(sampler).__name__}")
        self.texture, self.sampler = texture, sampler
        self.result_dtype = np.int32 if self.signed else np.uint32
        self.border = np.array([int(c) for c in sampler.border_color]).astype(self.result_dtype)
        base = min(sampler.base_level, texture.n_levels - 1)
        chain = base + full_chain_length(int(texture.sizes[base].max()), 1) - 1
        self.complete = (sampler.mag_filter == NEAREST and sampler.base_level < texture.n_levels and (
            sampler.min_filter == NEAREST or (sampler.min_filter == NEAREST_MIPMAP_NEAREST
                                              and min(chain, sampler.max_level) < texture.n_levels)))
        index_sampler = dataclasses.replace(sampler, border_color=(0.0, 0.0, 0.0, 0.0), mag_filter=NEAREST,
                                            min_filter=sampler.min_filter if self.complete else NEAREST)
        self.index = _TARGETS[self.target][1](texture.index, index_sampler)
        self.last_level = self.index.last_level
        self.lookups = 0

    def _texels(self, index: np.ndarray, outside) -> np.ndarray:
        """Integer texels of float indices (..., 4) (component 0): 0 reads ``outside``."""
        rows = index[..., 0].astype(np.int64)
        out = np.where((rows > 0)[..., None], self.texture.data[np.maximum(rows - 1, 0)], outside)
        return self._complete(out.astype(self.result_dtype))

    def _complete(self, out):
        self.lookups += int(np.prod(out.shape[:-1]))
        if not self.complete:                     # §11.1.3.5: an incomplete texture reads (0, 0, 0, 1)
            out = np.zeros_like(out)
            out[..., 3] = 1
        return out

    def _lookup(self, function, *args):
        return self._texels(getattr(_lookup, function)(self.index, *args), self.border)

    def texture(self, P, bias=None):
        return self._lookup("texture", P, bias)

    def textureLod(self, P, lod):  # noqa: N802  (GLSL's names)
        return self._lookup("textureLod", P, lod)

    def textureGrad(self, P, dPdx, dPdy):  # noqa: N802
        return self._lookup("textureGrad", P, dPdx, dPdy)

    def texelFetch(self, P, lod):  # noqa: N802
        return self._texels(_lookup.texelFetch(self.index, P, lod), np.zeros(4, self.result_dtype))

    def textureSize(self, lod):  # noqa: N802
        return _lookup.textureSize(self.index, lod)

    def textureQueryLevels(self):  # noqa: N802
        return _lookup.textureQueryLevels(self.index)


class _Offsets:
    """The offset and projective lookups (2D, 3D and 2D array targets)."""

    def textureOffset(self, P, offset, bias=None):  # noqa: N802
        return self._lookup("textureOffset", P, offset, bias)

    def textureLodOffset(self, P, lod, offset):  # noqa: N802
        return self._lookup("textureLodOffset", P, lod, offset)

    def textureGradOffset(self, P, dPdx, dPdy, offset):  # noqa: N802
        return self._lookup("textureGradOffset", P, dPdx, dPdy, offset)

    def texelFetchOffset(self, P, lod, offset):  # noqa: N802
        return self._texels(_lookup.texelFetchOffset(self.index, P, lod, offset),
                            np.zeros(4, self.result_dtype))

    def textureGather(self, P, comp=0, offset=(0, 0)):  # noqa: N802
        comp = _gather.component(self, comp)
        fn = _gather.textureGatherOffset if any(offset) else _gather.textureGather
        rows = fn(self.index, P, *((np.asarray(offset),) if any(offset) else ()), 0).astype(np.int64)
        texels = self.texture.data[np.maximum(rows - 1, 0), comp]
        out = np.where(rows > 0, texels, self.border[comp]).astype(self.result_dtype)
        return self._complete(out)


class _Projective:
    def textureProj(self, P, bias=None):  # noqa: N802
        return self._lookup("textureProj", P, bias)

    def textureProjLod(self, P, lod):  # noqa: N802
        return self._lookup("textureProjLod", P, lod)

    def textureProjGrad(self, P, dPdx, dPdy):  # noqa: N802
        return self._lookup("textureProjGrad", P, dPdx, dPdy)


def _sampler(name, target, signed, *mixins):
    doc = (f"A {'signed' if signed else 'unsigned'} {target} IntegerTexture with its Sampler, as a "
           f"GLSL ``{name}`` uniform (softgl.texture.integer).")
    return type(name, (*mixins, _IntegerSampler), {"target": target, "signed": signed, "__doc__": doc,
                                                   "__module__": __name__})


isampler2D = _sampler("isampler2D", "2D", True, _Offsets, _Projective)
usampler2D = _sampler("usampler2D", "2D", False, _Offsets, _Projective)
isampler3D = _sampler("isampler3D", "3D", True, _Offsets, _Projective)
usampler3D = _sampler("usampler3D", "3D", False, _Offsets, _Projective)
isampler2DArray = _sampler("isampler2DArray", "2DArray", True, _Offsets)
usampler2DArray = _sampler("usampler2DArray", "2DArray", False, _Offsets)
isamplerCube = _sampler("isamplerCube", "Cube", True)
usamplerCube = _sampler("usamplerCube", "Cube", False)
