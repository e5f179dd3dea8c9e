"""A drop-in for moderngl on softgl: ``import softgl.moderngl as moderngl``.

moderngl's names, defaults and byte layouts for offscreen rendering (docs/api.md,
"Drop-ins"): buffers, programs from GLSL source, vertex arrays with moderngl's format
strings, textures, cube maps, samplers, framebuffers, transform feedback. A moderngl
feature outside this subset raises NotImplementedError naming it.
"""
from .buffer import Buffer
from .constants import *  # noqa: F401,F403  moderngl's module-level constants
from .context import Context
from .errors import Error
from .framebuffer import Framebuffer
from .program import Attribute, Program, Uniform, Varying
from .textures import Renderbuffer, Sampler, Texture, TextureCube
from .vertex_array import VertexArray


def create_context(require=None, standalone=False, share=False, **settings) -> Context:
    """A new softgl context; every context is standalone (softgl has no window system)."""
    if require is not None and require > 460:
        raise ValueError(f"Requested OpenGL version {require}, softgl offers 460")
    return Context()


def create_standalone_context(**kwargs) -> Context:
    """moderngl.create_standalone_context: ``backend`` and the other settings are accepted and unused."""
    kwargs.pop("backend", None)
    return create_context(standalone=True, require=kwargs.pop("require", None))
