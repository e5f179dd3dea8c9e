"""moderngl's Context on softgl: object factories and the fixed-function state of draws.

State moderngl keeps on the context (GL 4.6 §17.3 per-fragment operations, §14.6.1
culling, §8.1 texture units) lives here as plain attributes; ``viewport`` and
``scissor`` are the bound framebuffer's, as in moderngl. softgl.moderngl.pipeline reads
them at each draw.
"""
from __future__ import annotations

from .. import __version__
from . import constants as C
from .buffer import Buffer
from .errors import Error
from .framebuffer import Framebuffer
from .program import Program
from .textures import Renderbuffer, Sampler, Texture, TextureCube
from .vertex_array import VertexArray


def _missing(feature: str):
    def method(self, *args, **kwargs):
        raise NotImplementedError(f"softgl.moderngl: {feature}")
    method.__doc__ = f"Not in softgl's subset of moderngl: raises NotImplementedError ({feature})."
    return method


class Context:
    """create_context(standalone=True) / create_standalone_context()."""

    def __init__(self):
        self.version_code = 330
        self.fbo, self.screen, self.extra = None, None, None
        self.flags = C.NOTHING
        self.blend_func = C.DEFAULT_BLENDING
        self.blend_equation = C.FUNC_ADD
        self.depth_func = "<"
        self.front_face, self.cull_face = "ccw", "back"
        self.wireframe, self.polygon_offset = False, (0.0, 0.0)
        self.provoking_vertex = C.LAST_VERTEX_CONVENTION
        # GL state moderngl does not wrap, for softgl.gl: glBlendColor, glDepthRange, and
        # primitive restart ("fixed": GL_PRIMITIVE_RESTART_FIXED_INDEX, which moderngl
        # enables; None: off; an int: glPrimitiveRestartIndex)
        self.blend_color, self.depth_range = (0.0, 0.0, 0.0, 0.0), (0.0, 1.0)
        self.primitive_restart = "fixed"
        self._depth_clamp_range = None
        self.point_size, self.line_width = 1.0, 1.0
        self.texture_units, self.sampler_units = {}, {}
        self.max_texture_units, self.max_anisotropy, self.max_samples = 32, 16.0, 0
        self.error = "GL_NO_ERROR"
        self.seamless = True     # TEXTURE_CUBE_MAP_SEAMLESS, which moderngl enables (§8.13.1)

    for _name in [n for n in dir(C) if n.isupper()]:
        locals()[_name] = getattr(C, _name)
    del _name

    @property
    def info(self) -> dict:
        return {"GL_VENDOR": "softgl", "GL_RENDERER": f"softgl {__version__} (CPU, numpy + numba)",
                "GL_VERSION": "3.3 softgl", "GL_SHADING_LANGUAGE_VERSION": "4.60"}

    # ----- state -----
    def enable(self, flags: int) -> None:
        self.flags |= flags

    def disable(self, flags: int) -> None:
        self.flags &= ~flags

    def enable_only(self, flags: int) -> None:
        self.flags = flags

    @property
    def viewport(self):
        return self._bound().viewport

    @viewport.setter
    def viewport(self, value) -> None:
        self._bound().viewport = tuple(value) if len(value) == 4 else (0, 0, *value)

    @property
    def scissor(self):
        return self._bound().scissor

    @scissor.setter
    def scissor(self, value) -> None:
        self._bound().scissor = None if value is None else tuple(value)

    @property
    def depth_clamp_range(self):
        """moderngl's depth clamp: (near, far) enables GL_DEPTH_CLAMP with that glDepthRange;
        None disables it (and restores the depth range (0, 1))."""
        return self._depth_clamp_range

    @depth_clamp_range.setter
    def depth_clamp_range(self, value) -> None:
        self._depth_clamp_range = None if value is None else tuple(float(v) for v in value)
        self.depth_range = (0.0, 1.0) if value is None else self._depth_clamp_range

    def _bound(self) -> Framebuffer:
        if self.fbo is None:
            raise Error("no framebuffer is bound: call fbo.use() first")
        return self.fbo

    def bind_texture(self, unit: int, texture) -> None:
        """glActiveTexture(GL_TEXTURE0 + unit); glBindTexture (§8.1)."""
        if not 0 <= unit < self.max_texture_units:
            raise ValueError(f"location: expected 0..{self.max_texture_units - 1}, got {unit!r}")
        self.texture_units[unit] = texture

    def bind_sampler(self, unit: int, sampler) -> None:
        """glBindSampler (§8.2); None unbinds."""
        if sampler is None:
            self.sampler_units.pop(unit, None)
        else:
            self.sampler_units[unit] = sampler

    def clear(self, red=0.0, green=0.0, blue=0.0, alpha=0.0, depth=1.0, viewport=None, color=None):
        self._bound().clear(red, green, blue, alpha, depth, viewport, color)

    def finish(self) -> None:
        """glFinish: softgl draws synchronously, so everything is already done."""

    def clear_samplers(self, start=0, end=-1) -> None:
        for unit in list(self.sampler_units):
            if unit >= start and (end < 0 or unit < end):
                del self.sampler_units[unit]

    def copy_buffer(self, dst, src, size=-1, read_offset=0, write_offset=0) -> None:
        dst.write(src.read(size, read_offset), write_offset)

    def release(self) -> None:
        """Nothing to free."""

    def __enter__(self):
        return self

    def __exit__(self, *exc) -> None:
        """softgl contexts need no making current."""

    @property
    def extensions(self) -> set:
        return set()

    # ----- objects -----
    def buffer(self, data=None, reserve=0, dynamic=False) -> Buffer:
        return Buffer(self, data, reserve, dynamic)

    def program(self, vertex_shader=None, fragment_shader=None, geometry_shader=None,
                tess_control_shader=None, tess_evaluation_shader=None, varyings=(),
                fragment_outputs=None, attributes=None, varyings_capture_mode="interleaved") -> Program:
        for name, src in (("geometry_shader", geometry_shader), ("tess_control_shader", tess_control_shader),
                          ("tess_evaluation_shader", tess_evaluation_shader)):
            if src is not None:
                raise NotImplementedError(f"softgl.moderngl: {name} (vertex and fragment stages only)")
        if varyings_capture_mode != "interleaved":
            raise NotImplementedError("softgl.moderngl: varyings_capture_mode 'separate'")
        if fragment_outputs or attributes:
            raise NotImplementedError("softgl.moderngl: fragment_outputs / attributes locations")
        return Program(self, vertex_shader, fragment_shader, varyings)

    def vertex_array(self, *args, **kwargs) -> VertexArray:
        """vertex_array(program, content, index_buffer=None, index_element_size=4,
        skip_errors=False, mode=None), or vertex_array(program, buffer, *attributes)."""
        if len(args) > 1 and isinstance(args[1], Buffer):
            return self.simple_vertex_array(*args, **kwargs)
        kwargs.pop("skip_errors", None)
        return VertexArray(self, *args, **kwargs)

    def simple_vertex_array(self, program, buffer, *attributes, index_buffer=None,
                            index_element_size=4, mode=None) -> VertexArray:
        """A VertexArray whose format is read from the attributes' types (moderngl.detect_format)."""
        attrs = program.attributes()
        fmt = " ".join(f"{attrs[a].array_length * attrs[a].dimension}"
                       f"{ {'f': 'f', 'i': 'i', 'I': 'u', 'd': 'f8'}[attrs[a].shape] }" for a in attributes)
        return VertexArray(self, program, [(buffer, fmt, *attributes)], index_buffer,
                           index_element_size, mode)

    def texture(self, size, components, data=None, samples=0, alignment=1, dtype="f1",
                internal_format=None, renderbuffer=False) -> Texture:
        if internal_format:
            raise NotImplementedError("softgl.moderngl: internal_format")
        return Texture(self, size, components, data, samples, alignment, dtype)

    def depth_texture(self, size, data=None, samples=0, alignment=4, renderbuffer=False) -> Texture:
        return Texture(self, size, 1, data, samples, alignment, "f4", depth=True)

    def texture_cube(self, size, components, data=None, alignment=1, dtype="f1",
                     internal_format=None) -> TextureCube:
        if internal_format:
            raise NotImplementedError("softgl.moderngl: internal_format")
        return TextureCube(self, size, components, data, alignment, dtype)

    def sampler(self, repeat_x=True, repeat_y=True, repeat_z=True, filter=None, anisotropy=1.0,
                compare_func="?", border_color=None, min_lod=-1000.0, max_lod=1000.0,
                texture=None) -> Sampler:
        return Sampler(self, repeat_x, repeat_y, repeat_z, filter, anisotropy, compare_func,
                       border_color, min_lod, max_lod, texture)

    def framebuffer(self, color_attachments=(), depth_attachment=None) -> Framebuffer:
        return Framebuffer(self, color_attachments, depth_attachment)

    def simple_framebuffer(self, size, components=4, samples=0, dtype="f1") -> Framebuffer:
        return Framebuffer(self, self.renderbuffer(size, components, samples, dtype),
                           self.depth_renderbuffer(size, samples))

    def renderbuffer(self, size, components=4, samples=0, dtype="f1") -> Renderbuffer:
        return Renderbuffer(self, size, components, samples, dtype)

    def depth_renderbuffer(self, size, samples=0) -> Renderbuffer:
        return Renderbuffer(self, size, 1, samples, "f4", depth=True)

    for _name, _feature in {
            "texture3d": "texture3d (use sg.Texture3D with sg.Program.from_glsl)",
            "texture_array": "texture_array (use sg.Texture2DArray with sg.Program.from_glsl)",
            "depth_texture_cube": "depth_texture_cube", "compute_shader": "compute shaders",
            "query": "queries", "scope": "scopes", "empty_framebuffer": "empty_framebuffer",
            "copy_framebuffer": "copy_framebuffer", "external_buffer": "external_buffer",
            "detect_framebuffer": "detect_framebuffer (softgl has no window system)",
            "external_texture": "external_texture", "memory_barrier": "memory_barrier"}.items():
        locals()[_name] = _missing(_feature)
    del _name, _feature
