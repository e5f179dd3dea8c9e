"""Textures and samplers (GL 4.6 §8.13-§8.17, GLSL 4.60 §8.9).

Two paths, one semantics: ``filter_reference`` (numpy, reads like the spec) and
``specialize`` (a generated numba kernel per sampler state, the default);
``softgl.use_backend("numpy")`` selects the reference. The further targets (``texture3d``,
``arrays``, ``integer``, ``shadow``, ``gather``, ``query``) sample in numpy; arrays and
integer textures do so through the 2D / cube paths.
"""
from .arrays import Texture2DArray, TextureCubeArray, sampler2DArray, samplerCubeArray
from .binding import sampler1D, sampler2D, samplerCube
from .gather import textureGather, textureGatherOffset
from .lookup import (texelFetch, texelFetchOffset, texture, textureGrad, textureGradOffset, textureLod,
                     textureLodOffset, textureOffset, textureProj, textureProjGrad, textureProjLod,
                     textureQueryLevels, textureSize)
from .integer import (IntegerTexture, isampler2D, isampler2DArray, isampler3D, isamplerCube, usampler2D,
                      usampler2DArray, usampler3D, usamplerCube)
from .masked import texture_where
from .sampler import Sampler
from .query import textureQueryLod
from .shadow import sampler1DShadow, sampler2DArrayShadow, sampler2DShadow, samplerCubeShadow, texture_shadow
from .texture3d import Texture3D, sampler3D
from .textures import Texture2D, TextureCube
from .verify import verify

__all__ = ["Texture2D", "TextureCube", "Sampler", "sampler2D", "samplerCube", "texture",
           "textureLod", "textureGrad", "texelFetch", "textureSize", "textureProj", "textureProjLod",
           "textureProjGrad", "textureQueryLevels", "texelFetchOffset", "textureOffset",
           "textureLodOffset", "textureGradOffset", "texture_where", "sampler2DShadow", "texture_shadow", "sampler1D", "sampler1DShadow", "verify",
           "Texture3D", "sampler3D", "Texture2DArray", "TextureCubeArray", "sampler2DArray",
           "samplerCubeArray", "samplerCubeShadow", "sampler2DArrayShadow", "textureGather",
           "textureGatherOffset", "textureQueryLod", "IntegerTexture", "isampler2D", "usampler2D",
           "isampler3D", "usampler3D", "isampler2DArray", "usampler2DArray", "isamplerCube", "usamplerCube"]
