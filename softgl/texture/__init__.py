"""Textures and samplers (GL 4.6 §8.13-§8.17, GLSL 4.60 §8.9).

Two paths, one semantics: ``filter_reference`` (numpy, reads like the spec) and
``specialize`` (a generated numba kernel per sampler state, the default);
``softgl.use_backend("numpy")`` selects the reference.
"""
from .binding import sampler1D, sampler2D, samplerCube
from .lookup import (texelFetch, texelFetchOffset, texture, textureGrad, textureGradOffset, textureLod,
                     textureLodOffset, textureOffset, textureProj, textureProjGrad, textureProjLod,
                     textureQueryLevels, textureSize)
from .masked import texture_where
from .sampler import Sampler
from .shadow import sampler1DShadow, sampler2DShadow, texture_shadow
from .textures import Texture2D, TextureCube
from .verify import verify

__all__ = ["Texture2D", "TextureCube", "Sampler", "sampler2D", "samplerCube", "texture",
           "textureLod", "textureGrad", "texelFetch", "textureSize", "textureProj", "textureProjLod",
           "textureProjGrad", "textureQueryLevels", "texelFetchOffset", "textureOffset",
           "textureLodOffset", "textureGradOffset", "texture_where", "sampler2DShadow", "texture_shadow", "sampler1D", "sampler1DShadow", "verify"]
