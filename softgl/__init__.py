"""softgl: a GPU-free OpenGL-style rasterizer and GLSL shader emulator.

``import softgl as sg`` gives the whole public API (docs/api.md; :data:`__all__` lists
it): the GLSL builtins, the GL enums, textures and samplers, and the rasterizer;
``sg.io`` (image files) and ``sg.envmap`` (environment maps) come with it, and
``sg.render_frames`` renders sequences on Dask (:mod:`softgl.frames`).

``sg.texture`` is both the package softgl.texture and GLSL's ``texture()``: calling the
package calls the function, so ``sg.texture(s, P)`` samples while
``import softgl.texture.lookup`` and ``sg.texture.lookup`` reach its modules.
"""
import sys as _sys
import types as _types

from . import glsl as _glsl, raster as _raster
from .enums import (CLAMP_TO_BORDER, CLAMP_TO_EDGE, LINEAR, LINEAR_MIPMAP_LINEAR,
                    LINEAR_MIPMAP_NEAREST, MIRROR_CLAMP_TO_EDGE, MIRRORED_REPEAT, NEAREST,
                    NEAREST_MIPMAP_LINEAR, NEAREST_MIPMAP_NEAREST, REPEAT)
from .glsl import *  # noqa: F401,F403  the builtins are the top-level API
from .numba_config import current_backend, use_backend
from .raster import *  # noqa: F401,F403
from .texture import *  # noqa: F401,F403
from .frontend import GLSLError, glsl_program

from . import envmap, io  # noqa: E402  sg.io and sg.envmap without a separate import
from .frames import render_frames  # noqa: E402  sequences on Dask (dask is imported only when frames run)


class _TexturePackage(_types.ModuleType):
    """The package softgl.texture; called, it is GLSL's ``texture(s, P, bias=None)`` (§8.9.2)."""

    def __call__(self, s, P, bias=None):
        return self.lookup.texture(s, P, bias)


texture = _sys.modules[__name__ + ".texture"]  # noqa: F811  the package, callable as texture()
texture.__class__ = _TexturePackage

__version__ = "0.1.0"

__all__ = ["CLAMP_TO_BORDER", "CLAMP_TO_EDGE", "LINEAR", "LINEAR_MIPMAP_LINEAR", "LINEAR_MIPMAP_NEAREST",
           "MIRROR_CLAMP_TO_EDGE", "MIRRORED_REPEAT", "NEAREST", "NEAREST_MIPMAP_LINEAR",
           "NEAREST_MIPMAP_NEAREST", "REPEAT",
           *_glsl.__all__, *_raster.__all__, *texture.__all__,
           "current_backend", "use_backend", "GLSLError", "glsl_program", "envmap", "io", "render_frames",
           "__version__"]
del _glsl, _raster
