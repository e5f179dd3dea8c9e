"""Sampler state (GL 4.6 §8.2, Table 23.18): a frozen dataclass with GL's defaults.

Filters and wrap modes take the GL integers (softgl's or moderngl's constants) or their
lower-case names, and are stored as GL integers. ``max_anisotropy`` is
EXT_texture_filter_anisotropic's TEXTURE_MAX_ANISOTROPY (core in GL 4.6, §8.14.1);
softgl uses its integer part as the largest tap count. ``seamless`` is
TEXTURE_CUBE_MAP_SEAMLESS (§8.13.1). ``base_level``/``max_level`` are the texture's
TEXTURE_BASE_LEVEL / TEXTURE_MAX_LEVEL, kept here so one object carries all lookup state.
``approximate_lod`` replaces the exact lambda_base = log2(rho) of eq. 8.6 by Mesa llvmpipe's
0.5 * fastlog2(rho^2), fastlog2 being the piecewise-linear log2 (exponent + mantissa - 1)
of gallivm (``softgl.texture.lod``): measured on textureGrad lookups, softgl's lambda is
then within 1e-3 of llvmpipe's on 2D textures and cube maps (tests/texture/test_approximate_lod.py),
where the exact log2 differs by up to 0.043.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from ..enums import (LINEAR, LINEAR_MIPMAP_LINEAR, LINEAR_MIPMAP_NEAREST, MAG_FILTERS,
                     MIN_FILTERS, NEAREST_MIPMAP_LINEAR, NEAREST_MIPMAP_NEAREST, REPEAT,
                     WRAP_MODES, parse_enum)

MIPMAP_FILTERS = (NEAREST_MIPMAP_NEAREST, LINEAR_MIPMAP_NEAREST, NEAREST_MIPMAP_LINEAR,
                  LINEAR_MIPMAP_LINEAR)
#: GL's MAX_TEXTURE_LOD_BIAS (Mesa uses 16 too): |bias_texobj + bias_shader| is clamped to it.
MAX_TEXTURE_LOD_BIAS = 16.0
MAX_TEXTURE_MAX_ANISOTROPY = 16.0


def _number(name, value, lo=-math.inf, hi=math.inf) -> float:
    try:
        if isinstance(value, (bool, str)):
            raise TypeError
        v = float(value)
    except (TypeError, ValueError):
        raise TypeError(f"{name}: expected a number, got {value!r}") from None
    if math.isnan(v) or not lo <= v <= hi:
        raise ValueError(f"{name}: expected a number in [{lo}, {hi}], got {value!r}")
    return v


@dataclass(frozen=True)
class Sampler:
    """GL sampler state; every field is validated and normalised on construction."""

    min_filter: int = NEAREST_MIPMAP_LINEAR
    mag_filter: int = LINEAR
    wrap_s: int = REPEAT
    wrap_t: int = REPEAT
    wrap_r: int = REPEAT
    border_color: tuple = (0.0, 0.0, 0.0, 0.0)
    min_lod: float = -1000.0
    max_lod: float = 1000.0
    lod_bias: float = 0.0
    max_anisotropy: float = 1.0
    seamless: bool = True
    base_level: int = 0
    max_level: int = 1000
    approximate_lod: bool = False

    def __post_init__(self):
        put = object.__setattr__
        put(self, "min_filter", parse_enum("min_filter", self.min_filter, MIN_FILTERS))
        put(self, "mag_filter", parse_enum("mag_filter", self.mag_filter, MAG_FILTERS))
        for name in ("wrap_s", "wrap_t", "wrap_r"):
            put(self, name, parse_enum(name, getattr(self, name), WRAP_MODES))
        border = tuple(self.border_color) if hasattr(self.border_color, "__len__") else ()
        if len(border) != 4:
            raise ValueError(f"border_color: expected 4 numbers (RGBA), got {self.border_color!r}")
        put(self, "border_color", tuple(_number("border_color", c) for c in border))
        put(self, "min_lod", _number("min_lod", self.min_lod))
        put(self, "max_lod", _number("max_lod", self.max_lod))
        if self.min_lod > self.max_lod:
            raise ValueError(f"min_lod: {self.min_lod} is above max_lod {self.max_lod}")
        put(self, "lod_bias", _number("lod_bias", self.lod_bias))
        put(self, "max_anisotropy", _number("max_anisotropy", self.max_anisotropy,
                                            1.0, MAX_TEXTURE_MAX_ANISOTROPY))
        for name in ("base_level", "max_level"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int) or v < 0:
                raise ValueError(f"{name}: expected an integer >= 0, got {v!r}")
        if self.base_level > self.max_level:
            raise ValueError(f"base_level: {self.base_level} is above max_level {self.max_level}")
        put(self, "seamless", bool(self.seamless))
        put(self, "approximate_lod", bool(self.approximate_lod))

    @property
    def uses_mipmaps(self) -> bool:
        """True if the min filter reads levels other than the base (§8.14.3)."""
        return self.min_filter in MIPMAP_FILTERS

    @property
    def mag_threshold(self) -> float:
        """c of §8.15: 0.5 for mag LINEAR with min NEAREST_MIPMAP_{NEAREST,LINEAR}, else 0."""
        special = self.mag_filter == LINEAR and self.min_filter in (NEAREST_MIPMAP_NEAREST,
                                                                    NEAREST_MIPMAP_LINEAR)
        return 0.5 if special else 0.0
