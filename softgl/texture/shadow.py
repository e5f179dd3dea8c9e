"""Depth textures with comparison: GLSL's ``sampler2DShadow`` (GL 4.6 §8.23.1, GLSL §8.9).

A lookup compares a reference value r (the coordinate's last component, clamped to
[0, 1] for a depth texture, §8.23.1) with the texel's depth D_t by the sampler's compare
function; the result is 1.0 where ``r <func> D_t`` holds, else 0.0. With NEAREST filtering
that is one texel's comparison, exactly. GL filters the comparisons of the LINEAR taps
(an implementation-defined weighting); softgl does not implement that and says so.
"""
from __future__ import annotations

import numpy as np

from ..enums import COMPARE_FUNCS, LINEAR, NEAREST, NEAREST_MIPMAP_NEAREST, compare_func_code
from .binding import sampler2D
from .lookup import texture, textureLod

_COMPARE = (lambda r, d: np.zeros_like(r, bool), np.less, np.equal, np.less_equal, np.greater,
            np.not_equal, np.greater_equal, lambda r, d: np.ones_like(r, bool))
_DEPTH_MODES = ("luminance", "intensity", "alpha", "red")


class sampler2DShadow(sampler2D):  # noqa: N801  (GLSL's name)
    """A one-channel depth Texture2D with its Sampler and compare function (default
    "lequal", GL's TEXTURE_COMPARE_FUNC), as a GLSL ``sampler2DShadow`` uniform.

    ``depth_mode`` is the compatibility profile's DEPTH_TEXTURE_MODE, which fills the
    vec4 that the 1.10-1.20 ``shadow2D*`` functions return from the result r:
    luminance (r, r, r, 1), intensity (r, r, r, r), alpha (0, 0, 0, r), red (r, 0, 0, 1).
    """

    def __init__(self, texture, sampler=None, compare_func="lequal", depth_mode="luminance"):
        super().__init__(texture, sampler)
        if self.sampler.min_filter not in (NEAREST, NEAREST_MIPMAP_NEAREST) or self.sampler.mag_filter == LINEAR:
            raise NotImplementedError("sampler2DShadow: filtered depth comparison (LINEAR taps); "
                                      "use NEAREST or NEAREST_MIPMAP_NEAREST filters")
        self.compare = compare_func_code("compare_func", compare_func)
        if depth_mode not in _DEPTH_MODES:
            raise ValueError(f"depth_mode: expected one of {', '.join(_DEPTH_MODES)}, got {depth_mode!r}")
        self.depth_mode = depth_mode

    def __repr__(self):
        return (f"sampler2DShadow({self.texture!r}, compare {COMPARE_FUNCS[self.compare]}, "
                f"lookups={self.lookups})")


def texture_shadow(s: sampler2DShadow, P, bias=None, lod=None) -> np.ndarray:
    """``texture(sampler2DShadow, vec3 P [, bias])`` (or ``textureLod`` with ``lod``):
    (..., 1) float32, 1.0 where ``clamp(P.z, 0, 1) <func> D_t``."""
    if not isinstance(s, sampler2DShadow):
        raise TypeError(f"s: expected a sampler2DShadow, got {type(s).__name__}")
    P = np.asarray(P, np.float32)
    if P.ndim == 0 or P.shape[-1] != 3:
        raise ValueError(f"P: expected shape (..., 3) (s, t, reference), got {P.shape}")
    st = P[..., :2]
    depth = (texture(s, st, bias) if lod is None else textureLod(s, st, lod))[..., :1]
    ref = np.clip(P[..., 2:3], 0.0, 1.0)
    return _COMPARE[s.compare](ref, depth).astype(np.float32)


def depth_mode_vec4(s: sampler2DShadow, r) -> np.ndarray:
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
