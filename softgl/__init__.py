"""softgl: a GPU-free OpenGL-style rasterizer and GLSL shader emulator.

``import softgl as sg`` gives the whole public API (see API.md): the GLSL builtins,
the GL enums, textures and samplers, and the rasterizer; ``sg.io`` (image files) and
``sg.envmap`` (environment maps) come with it, and ``sg.render_frames`` renders
sequences on Dask (:mod:`softgl.frames`).
"""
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

__version__ = "0.1.0"
