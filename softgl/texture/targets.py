"""The base of samplers of the further GL targets (3D, arrays, integer; GL 4.6 §8.13-§8.14).

A sampler of these targets carries its lookups as methods named after the GLSL functions
(``texture``, ``textureLod``, ``texelFetch``, ``textureSize``, ...); the public functions
of ``softgl.texture.lookup`` hand such a sampler to its method, so ``sg.texture(s, P)``
works for every target. A function the target lacks (in GLSL, or in softgl, as
textureGather on integer cube maps) raises TypeError.
The checks shared by these targets are here too.
"""
from __future__ import annotations

import functools

import numpy as np

from ..glsl.derivatives import dFdxCoarse, dFdyCoarse, in_fragment_stage


class LevelSizes:
    """``width`` and ``height`` of level 0, from a texture's ``sizes`` (n_levels, 2 | 3)."""

    @property
    def width(self) -> int:
        return int(self.sizes[0, 0])

    @property
    def height(self) -> int:
        return int(self.sizes[0, 1])


class TargetSampler:
    """A bound sampler whose lookups are its own methods; ``lookups`` counts them."""

    #: coordinate width of texture(): P (..., coords)
    coords = 2

    def call(self, function: str, *args, **kwargs):
        method = getattr(type(self), function, None)
        if method is None:
            raise TypeError(f"s: {function}() does not take a {type(self).__name__} (not in GLSL, or not in "
                            f"softgl: see the sampler's module)")
        return method(self, *args, **kwargs)

    def __repr__(self):
        return f"{type(self).__name__}({self.texture!r}, lookups={self.lookups})"


def other_targets(fn):
    """Hand a lookup function's call on a TargetSampler to the sampler's method of its name."""
    @functools.wraps(fn)
    def dispatch(s, *args, **kwargs):
        if isinstance(s, TargetSampler):
            return s.call(fn.__name__, *args, **kwargs)
        return fn(s, *args, **kwargs)
    return dispatch


def coordinates(name: str, P, width: int, what: str) -> np.ndarray:
    """Float coordinates (..., width) as float32; TypeError / ValueError naming ``name``."""
    a = np.asarray(P)
    if a.dtype.kind != "f":
        raise TypeError(f"{name}: texture coordinates must be floating point, got {a.dtype} "
                        f"(texelFetch takes integer texel coordinates)")
    if a.ndim == 0 or a.shape[-1] != width:
        got = "a scalar" if a.ndim == 0 else f"last axis {a.shape[-1]}"
        raise ValueError(f"{name}: expected shape (..., {width}) for a {what}, got {got}")
    return a.astype(np.float32, copy=False)


def integer_coordinates(name: str, a, width: int) -> np.ndarray:
    """Integer texel coordinates (..., width) as int64."""
    a = np.asarray(a)
    if a.dtype.kind not in "iu":
        raise TypeError(f"{name}: expected integer texel coordinates, got dtype {a.dtype}")
    if a.ndim == 0 or a.shape[-1] != width:
        raise ValueError(f"{name}: expected shape (..., {width}), got {a.shape}")
    return a.astype(np.int64)


def per_element_levels(name: str, lod, batch) -> np.ndarray:
    """An int lod, or one per lookup ((..., 1) or (...) integers), as int64 of shape ``batch``."""
    a = np.asarray(lod)
    if a.dtype.kind not in "iu":
        raise TypeError(f"{name}: expected an integer level (or one per lookup), got {lod!r}")
    if a.ndim and a.shape[-1] == 1 and a.shape[:-1] == tuple(batch):
        a = a[..., 0]
    try:
        return np.broadcast_to(a, batch).astype(np.int64)
    except ValueError:
        raise ValueError(f"{name}: shape {a.shape} does not broadcast against the lookups' "
                         f"batch shape {tuple(batch)}") from None


def level_of(name: str, s, lod) -> int:
    """base_level + lod for textureSize, checked against the levels the texture has."""
    if isinstance(lod, bool) or not isinstance(lod, (int, np.integer)):
        raise TypeError(f"{name}: expected an integer level, got {lod!r}")
    d = s.sampler.base_level + int(lod)
    if not 0 <= d < s.texture.n_levels:
        raise ValueError(f"{name}: level {d} does not exist (the texture has {s.texture.n_levels})")
    return d


def implicit_derivatives(P: np.ndarray):
    """(dPdx, dPdy) of texture()'s implicit LOD in a fragment stage (per quad, as lookup.texture),
    or None outside one (a vertex shader's lookups use level-of-detail 0)."""
    if not in_fragment_stage():
        return None
    return dFdxCoarse(P), dFdyCoarse(P)


def array_layer(r: np.ndarray, layers: int) -> np.ndarray:
    """GL 4.6 §8.14.2: the layer of an array texture, clamp(RNE(r), 0, layers - 1), int64;
    a NaN r reads layer 0."""
    with np.errstate(invalid="ignore"):
        rne = np.rint(np.where(np.isnan(r), 0, r).astype(np.float64))
    return np.clip(rne, 0, layers - 1).astype(np.int64)
