"""GLSL sampler objects: a texture bound with a Sampler (GL 4.6 §8.2, §8.17 completeness).

``sampler2D(tex, smp)`` / ``samplerCube(cube, smp)`` are what shaders receive. Each keeps
a public ``lookups`` counter, increased by the number of lookups of every call (scenes use
it to prove that a disabled effect never samples). Binding checks completeness (§8.17):
a min filter that needs mipmaps on a texture without all its levels raises ValueError
naming the filter and the missing levels (GL would silently return (0, 0, 0, 1)).
"""
from __future__ import annotations

from ..enums import NAMES
from .mipmaps import full_chain_length
from .sampler import Sampler
from .textures import Texture2D, TextureCube


def checked_binding(texture, sampler, texture_type) -> Sampler:
    """The Sampler (GL's defaults for None) that binds ``texture`` complete (§8.17: a
    mipmap filter needs the chain down from the base level's largest axis), else
    TypeError / ValueError naming the argument."""
    if not isinstance(texture, texture_type):
        raise TypeError(f"texture: expected a {texture_type.__name__}, got {type(texture).__name__}")
    sampler = Sampler() if sampler is None else sampler
    if not isinstance(sampler, Sampler):
        raise TypeError(f"sampler: expected a softgl Sampler or None, got {type(sampler).__name__}")
    base = sampler.base_level
    if base >= texture.n_levels:
        raise ValueError(f"sampler: base_level {base} but the texture has {texture.n_levels} levels")
    needed = min(base + full_chain_length(int(max(texture.sizes[base])), 1) - 1, sampler.max_level)
    if sampler.uses_mipmaps and needed > texture.n_levels - 1:
        default = (" (GL's default min_filter, used when no Sampler is given or it sets none)"
                   if sampler.min_filter == Sampler().min_filter else "")
        raise ValueError(
            f"min_filter {NAMES[sampler.min_filter]!r}{default} needs mip levels {base}..{needed} but the "
            f"texture has levels 0..{texture.n_levels - 1} (missing {texture.n_levels}..{needed}): "
            f"build it with mipmaps=True, give the levels, or pass "
            f"sg.Sampler(min_filter=sg.LINEAR) for a texture without mipmaps")
    return sampler


class _BoundSampler:
    texture_type: type = object

    def __init__(self, texture, sampler: Sampler | None = None):
        sampler = checked_binding(texture, sampler, self.texture_type)
        self.texture, self.sampler = texture, sampler
        self.last_level = min(texture.n_levels - 1, sampler.max_level)
        self.lookups = 0

    def __repr__(self):
        return f"{type(self).__name__}({self.texture!r}, lookups={self.lookups})"


class sampler2D(_BoundSampler):  # noqa: N801  (GLSL's name)
    """A Texture2D with its Sampler, as a GLSL ``sampler2D`` uniform."""

    texture_type = Texture2D


class samplerCube(_BoundSampler):  # noqa: N801
    """A TextureCube with its Sampler, as a GLSL ``samplerCube`` uniform."""

    texture_type = TextureCube


class sampler1D(sampler2D):  # noqa: N801  (GLSL's name)
    """A 1D texture with its Sampler, as a GLSL ``sampler1D`` uniform: a Texture2D one texel
    high. A lookup at s is the 2D lookup at (s, 0.5): with t constant, the t weights select
    the one row and the LOD's scale factor has no t term, which is GL's 1D filtering
    (GL 4.6 §8.14.1 with v = 0, §8.14.2 with only i, alpha)."""

    def __init__(self, texture, sampler: Sampler | None = None):
        if isinstance(texture, Texture2D) and texture.sizes[0][1] != 1:
            raise ValueError(f"texture: a 1D texture is one texel high, got height {texture.sizes[0][1]}")
        super().__init__(texture, sampler)
