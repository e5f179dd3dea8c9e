"""PyOpenGL's names for the C-style GL calls, over one current softgl context.

    import softgl.gl as gl
    gl.create_context(512, 512)            # the "window": RGBA8 colour + depth, made current
    from softgl.gl import *                # then glGenTextures, glTexImage2D, ... as in C

Objects are named by integers as GL names them (§2.6.2); the calls translate the GL state
machine (texture units §8.1, bindings, vertex attribute pointers §10.3, uniform
locations §7.6) onto softgl.moderngl, which draws with softgl. Errors follow GL (§2.3.1):
a bad call sets the first error flag, returned and cleared by glGetError, and does
nothing else; ``create_context(..., debug=True)`` raises GLError at the faulty call
instead. A name that is not GL's (``GL_TEXTURE_MAP_WRAP_S``) raises AttributeError saying
which GL name it is near. Features outside softgl.moderngl's subset raise
NotImplementedError naming them.
"""
from __future__ import annotations

import ctypes
import difflib
import functools
import re

import numpy as np

from . import moderngl as _mgl
from .frontend import GLSLError
from .frontend.program import compile_stage
from .moderngl.textures import DTYPES, unpack

_ENUMS = {
    "GL_FALSE": 0, "GL_TRUE": 1, "GL_NO_ERROR": 0, "GL_INVALID_ENUM": 0x0500,
    "GL_INVALID_VALUE": 0x0501, "GL_INVALID_OPERATION": 0x0502, "GL_OUT_OF_MEMORY": 0x0505,
    "GL_INVALID_FRAMEBUFFER_OPERATION": 0x0506,
    "GL_POINTS": 0, "GL_LINES": 1, "GL_LINE_LOOP": 2, "GL_LINE_STRIP": 3, "GL_TRIANGLES": 4,
    "GL_TRIANGLE_STRIP": 5, "GL_TRIANGLE_FAN": 6,
    "GL_TEXTURE_2D": 0x0DE1, "GL_TEXTURE_CUBE_MAP": 0x8513, "GL_TEXTURE0": 0x84C0,
    "GL_TEXTURE_CUBE_MAP_POSITIVE_X": 0x8515, "GL_TEXTURE_CUBE_MAP_NEGATIVE_X": 0x8516,
    "GL_TEXTURE_CUBE_MAP_POSITIVE_Y": 0x8517, "GL_TEXTURE_CUBE_MAP_NEGATIVE_Y": 0x8518,
    "GL_TEXTURE_CUBE_MAP_POSITIVE_Z": 0x8519, "GL_TEXTURE_CUBE_MAP_NEGATIVE_Z": 0x851A,
    "GL_TEXTURE_MAG_FILTER": 0x2800, "GL_TEXTURE_MIN_FILTER": 0x2801, "GL_TEXTURE_WRAP_S": 0x2802,
    "GL_TEXTURE_WRAP_T": 0x2803, "GL_TEXTURE_WRAP_R": 0x8072, "GL_TEXTURE_BORDER_COLOR": 0x1004,
    "GL_TEXTURE_MIN_LOD": 0x813A, "GL_TEXTURE_MAX_LOD": 0x813B, "GL_TEXTURE_BASE_LEVEL": 0x813C,
    "GL_TEXTURE_MAX_LEVEL": 0x813D, "GL_TEXTURE_MAX_ANISOTROPY": 0x84FE,
    "GL_TEXTURE_MAX_ANISOTROPY_EXT": 0x84FE, "GL_TEXTURE_LOD_BIAS": 0x8501,
    "GL_NEAREST": 0x2600, "GL_LINEAR": 0x2601, "GL_NEAREST_MIPMAP_NEAREST": 0x2700,
    "GL_LINEAR_MIPMAP_NEAREST": 0x2701, "GL_NEAREST_MIPMAP_LINEAR": 0x2702,
    "GL_LINEAR_MIPMAP_LINEAR": 0x2703, "GL_REPEAT": 0x2901, "GL_CLAMP_TO_EDGE": 0x812F,
    "GL_CLAMP_TO_BORDER": 0x812D, "GL_MIRRORED_REPEAT": 0x8370, "GL_MIRROR_CLAMP_TO_EDGE": 0x8743,
    "GL_RED": 0x1903, "GL_RG": 0x8227, "GL_RGB": 0x1907, "GL_RGBA": 0x1908, "GL_R8": 0x8229,
    "GL_RG8": 0x822B, "GL_RGB8": 0x8051, "GL_RGBA8": 0x8058, "GL_R16F": 0x822D, "GL_RG16F": 0x822F,
    "GL_RGB16F": 0x881B, "GL_RGBA16F": 0x881A, "GL_R32F": 0x822E, "GL_RG32F": 0x8230,
    "GL_RGB32F": 0x8815, "GL_RGBA32F": 0x8814, "GL_DEPTH_COMPONENT": 0x1902,
    "GL_BYTE": 0x1400, "GL_UNSIGNED_BYTE": 0x1401, "GL_SHORT": 0x1402, "GL_UNSIGNED_SHORT": 0x1403,
    "GL_INT": 0x1404, "GL_UNSIGNED_INT": 0x1405, "GL_FLOAT": 0x1406, "GL_HALF_FLOAT": 0x140B,
    "GL_UNPACK_ALIGNMENT": 0x0CF5, "GL_PACK_ALIGNMENT": 0x0D05,
    "GL_VERTEX_SHADER": 0x8B31, "GL_FRAGMENT_SHADER": 0x8B30, "GL_GEOMETRY_SHADER": 0x8DD9,
    "GL_COMPILE_STATUS": 0x8B81, "GL_LINK_STATUS": 0x8B82, "GL_INFO_LOG_LENGTH": 0x8B84,
    "GL_SHADER_TYPE": 0x8B4F,
    "GL_ARRAY_BUFFER": 0x8892, "GL_ELEMENT_ARRAY_BUFFER": 0x8893, "GL_STREAM_DRAW": 0x88E0,
    "GL_STATIC_DRAW": 0x88E4, "GL_DYNAMIC_DRAW": 0x88E8,
    "GL_COLOR_BUFFER_BIT": 0x4000, "GL_DEPTH_BUFFER_BIT": 0x0100, "GL_STENCIL_BUFFER_BIT": 0x0400,
    "GL_DEPTH_TEST": 0x0B71, "GL_CULL_FACE": 0x0B44, "GL_BLEND": 0x0BE2, "GL_SCISSOR_TEST": 0x0C11,
    "GL_STENCIL_TEST": 0x0B90, "GL_DITHER": 0x0BD0, "GL_MULTISAMPLE": 0x809D,
    "GL_TEXTURE_CUBE_MAP_SEAMLESS": 0x884F, "GL_PROGRAM_POINT_SIZE": 0x8642,
    "GL_POLYGON_OFFSET_FILL": 0x8037, "GL_DEPTH_CLAMP": 0x864F,
    "GL_FRONT": 0x0404, "GL_BACK": 0x0405, "GL_FRONT_AND_BACK": 0x0408, "GL_CW": 0x0900,
    "GL_CCW": 0x0901,
    "GL_NEVER": 0x0200, "GL_LESS": 0x0201, "GL_EQUAL": 0x0202, "GL_LEQUAL": 0x0203,
    "GL_GREATER": 0x0204, "GL_NOTEQUAL": 0x0205, "GL_GEQUAL": 0x0206, "GL_ALWAYS": 0x0207,
    "GL_ZERO": 0, "GL_ONE": 1, "GL_SRC_COLOR": 0x0300, "GL_ONE_MINUS_SRC_COLOR": 0x0301,
    "GL_SRC_ALPHA": 0x0302, "GL_ONE_MINUS_SRC_ALPHA": 0x0303, "GL_DST_ALPHA": 0x0304,
    "GL_ONE_MINUS_DST_ALPHA": 0x0305, "GL_DST_COLOR": 0x0306, "GL_ONE_MINUS_DST_COLOR": 0x0307,
    "GL_SRC_ALPHA_SATURATE": 0x0308, "GL_CONSTANT_COLOR": 0x8001,
    "GL_ONE_MINUS_CONSTANT_COLOR": 0x8002, "GL_CONSTANT_ALPHA": 0x8003,
    "GL_ONE_MINUS_CONSTANT_ALPHA": 0x8004,
    "GL_PRIMITIVE_RESTART": 0x8F9D, "GL_PRIMITIVE_RESTART_FIXED_INDEX": 0x8D69,
    "GL_FIRST_VERTEX_CONVENTION": 0x8E4D, "GL_LAST_VERTEX_CONVENTION": 0x8E4E,
    "GL_FUNC_ADD": 0x8006, "GL_FUNC_SUBTRACT": 0x800A, "GL_FUNC_REVERSE_SUBTRACT": 0x800B,
    "GL_MIN": 0x8007, "GL_MAX": 0x8008,
    "GL_VENDOR": 0x1F00, "GL_RENDERER": 0x1F01, "GL_VERSION": 0x1F02,
}
globals().update(_ENUMS)

_FACES = range(0x8515, 0x851B)
#: internal format -> (components, moderngl dtype)
_INTERNAL = {0x1903: (1, "f1"), 0x8227: (2, "f1"), 0x1907: (3, "f1"), 0x1908: (4, "f1"),
             0x8229: (1, "f1"), 0x822B: (2, "f1"), 0x8051: (3, "f1"), 0x8058: (4, "f1"),
             0x822D: (1, "f2"), 0x822F: (2, "f2"), 0x881B: (3, "f2"), 0x881A: (4, "f2"),
             0x822E: (1, "f4"), 0x8230: (2, "f4"), 0x8815: (3, "f4"), 0x8814: (4, "f4")}
_FORMATS = {0x1903: 1, 0x8227: 2, 0x1907: 3, 0x1908: 4}
_TYPES = {0x1401: np.uint8, 0x1406: np.float32, 0x140B: np.float16}
_ATTRIB_TYPES = {0x1406: "f", 0x1401: "u1", 0x1400: "i1", 0x1403: "u2", 0x1402: "i2",
                 0x1405: "u", 0x1404: "i"}
_INDEX_TYPES = {0x1401: 1, 0x1403: 2, 0x1405: 4}
_FLAGS = {0x0B71: _mgl.DEPTH_TEST, 0x0B44: _mgl.CULL_FACE, 0x0BE2: _mgl.BLEND}
_FACE_NAMES = {0x0404: "front", 0x0405: "back", 0x0408: "front_and_back"}
_DEPTH = dict(zip(range(0x0200, 0x0208), ("0", "<", "==", "<=", ">", "!=", ">=", "1")))


def __getattr__(name: str):
    """A GL_ name that is not GL's: say which one it is near (the lecture's GL_TEXTURE_MAP_WRAP_S)."""
    if name.startswith("GL_"):
        near = difflib.get_close_matches(name, _ENUMS, n=1, cutoff=0.6) or \
            [n for n in _ENUMS if set(n.split("_")) <= set(name.split("_")) and len(n) > 8][:1]
        hint = f"; did you mean {near[0]}?" if near else ""
        raise AttributeError(f"{name} is not a GL name{hint}")
    raise AttributeError(f"module 'softgl.gl' has no attribute {name!r}")


class GLError(Exception):
    """A GL error raised at the faulty call (contexts made with debug=True)."""

    def __init__(self, code: int, call: str, message: str):
        self.code = code
        names = {v: k for k, v in _ENUMS.items() if k.startswith("GL_INVALID") or k == "GL_OUT_OF_MEMORY"}
        super().__init__(f"{call}: {names.get(code, hex(code))}: {message}")


class _Fault(Exception):
    def __init__(self, code: int, message: str):
        super().__init__(message)
        self.code = code


class _Shader:
    def __init__(self, kind: str):
        self.kind, self.source, self.compiled, self.log = kind, "", False, ""


class _ProgramObject:
    def __init__(self):
        self.shaders, self.linked, self.log, self.program = [], False, "", None
        self.bound_locations, self.locations = {}, {}


class _TextureObject:
    def __init__(self):
        self.target, self.texture, self.faces = None, None, set()
        self.state = _mgl.Sampler(None)          # parameters set before the image exists
        self.state.filter = (0x2702, 0x2601)     # GL's defaults (§8.22, Table 23.18)


class _Context:
    def __init__(self, width: int, height: int, debug: bool):
        self.mgl = _mgl.create_standalone_context()
        self.screen = self.mgl.simple_framebuffer((width, height))
        self.screen.use()
        self.mgl.seamless = False                # GL starts with it disabled (§8.13.1)
        self.debug, self.error = debug, 0
        self.names = 0
        self.textures, self.buffers, self.shaders, self.programs, self.vaos = {}, {}, {}, {}, {}
        self.unit, self.units = 0, {}            # unit -> {target: texture name}
        self.bound_buffers = {}                  # target -> name
        self.vao, self.current = 0, 0
        self.vaos[0] = {"attribs": {}, "elements": 0}
        self.clear_color, self.clear_depth = (0.0, 0.0, 0.0, 0.0), 1.0
        self.unpack_alignment = self.pack_alignment = 4
        self.scissor_test, self.scissor_box = False, (0, 0, width, height)
        self.restart, self.restart_index = set(), 0         # GL_PRIMITIVE_RESTART(_FIXED_INDEX) on
        self.mgl.primitive_restart = None                   # off, as GL starts (§10.3.6)
        self.offset, self.offset_fill = (0.0, 0.0), False    # glPolygonOffset, GL_POLYGON_OFFSET_FILL
        self.depth_range, self.depth_clamp = (0.0, 1.0), False

    def name(self) -> int:
        self.names += 1
        return self.names


_current: _Context | None = None


def create_context(width: int, height: int, debug: bool = False) -> None:
    """Make a new context current, with a width x height RGBA8 + depth default framebuffer."""
    global _current
    _current = _Context(width, height, debug)


def _gl(fn):
    """A GL entry point: GL errors become error flags (or GLError with debug=True)."""
    @functools.wraps(fn)
    def call(*args):
        if _current is None:
            raise RuntimeError(f"{fn.__name__}: no current context; call softgl.gl.create_context(width, height)")
        try:
            return fn(_current, *args)
        except _Fault as fault:
            if _current.debug:
                raise GLError(fault.code, fn.__name__, str(fault)) from None
            if _current.error == 0:
                _current.error = fault.code
            return None
    return call


def _check(ok: bool, code: int, message: str) -> None:
    if not ok:
        raise _Fault(code, message)


def _enum(value, allowed, what: str) -> int:
    _check(value in allowed, 0x0500, f"{what} {value!r} is not one of the accepted enums")
    return int(value)


def _pointer(value) -> int:
    if value is None:
        return 0
    if isinstance(value, ctypes.c_void_p):
        return value.value or 0
    return int(value)


# ----- errors, state -----
@_gl
def glGetError(ctx) -> int:
    code, ctx.error = ctx.error, 0
    return code


@_gl
def glGetString(ctx, name) -> bytes:
    info = ctx.mgl.info
    key = {0x1F00: "GL_VENDOR", 0x1F01: "GL_RENDERER", 0x1F02: "GL_VERSION"}
    return info[key[_enum(name, key, "name")]].encode()


@_gl
def glEnable(ctx, cap) -> None:
    _set_capability(ctx, cap, True)


@_gl
def glDisable(ctx, cap) -> None:
    _set_capability(ctx, cap, False)


def _set_capability(ctx, cap, on: bool) -> None:
    if cap in _FLAGS:
        (ctx.mgl.enable if on else ctx.mgl.disable)(_FLAGS[cap])
    elif cap == 0x884F:
        ctx.mgl.seamless = on
    elif cap == 0x0C11:
        ctx.scissor_test = on
        ctx.screen.scissor = ctx.scissor_box if on else None
    elif cap in (0x8F9D, 0x8D69):
        (ctx.restart.add if on else ctx.restart.discard)(cap)
        _restart_state(ctx)
    elif cap in (0x0BD0, 0x809D, 0x8642):
        return                                  # dithering and multisampling change nothing in softgl
    elif cap == 0x8037:
        ctx.offset_fill = on
        _offset_state(ctx)
    elif cap == 0x864F:
        ctx.depth_clamp = on
        _depth_state(ctx)
    elif cap == 0x0B90:
        if on:
            raise NotImplementedError("softgl.gl: glEnable(GL_STENCIL_TEST) (no stencil buffer)")
    else:
        raise _Fault(0x0500, f"cap 0x{int(cap):04X} is not a capability")


@_gl
def glViewport(ctx, x, y, width, height) -> None:
    _check(width >= 0 and height >= 0, 0x0501, "negative viewport size")
    ctx.screen.viewport = (int(x), int(y), int(width), int(height))


@_gl
def glScissor(ctx, x, y, width, height) -> None:
    ctx.scissor_box = (int(x), int(y), int(width), int(height))
    if ctx.scissor_test:
        ctx.screen.scissor = ctx.scissor_box


@_gl
def glClearColor(ctx, red, green, blue, alpha) -> None:
    ctx.clear_color = tuple(min(max(float(c), 0.0), 1.0) for c in (red, green, blue, alpha))


@_gl
def glClearDepth(ctx, depth) -> None:
    ctx.clear_depth = min(max(float(depth), 0.0), 1.0)


@_gl
def glClear(ctx, mask) -> None:
    """§17.4.3: the buffers named in ``mask``, inside the scissor box when the test is on,
    through glColorMask and glDepthMask."""
    _check(not mask & ~0x4500, 0x0501, f"mask 0x{int(mask):X} has bits that are not buffer bits")
    fbo = ctx.screen
    fbo.clear_buffers(fbo.scissor, ctx.clear_color if mask & 0x4000 else None,
                      ctx.clear_depth if mask & 0x0100 and fbo.depth_mask else None, fbo.color_mask)


@_gl
def glColorMask(ctx, red, green, blue, alpha) -> None:
    ctx.screen.color_mask = ctx.screen.active_color_mask = tuple(bool(c) for c in (red, green, blue, alpha))


@_gl
def glDepthMask(ctx, flag) -> None:
    ctx.screen.depth_mask = bool(flag)


@_gl
def glDepthFunc(ctx, func) -> None:
    ctx.mgl.depth_func = _DEPTH[_enum(func, _DEPTH, "func")]


@_gl
def glCullFace(ctx, mode) -> None:
    ctx.mgl.cull_face = _FACE_NAMES[_enum(mode, _FACE_NAMES, "mode")]


@_gl
def glFrontFace(ctx, mode) -> None:
    ctx.mgl.front_face = {0x0900: "cw", 0x0901: "ccw"}[_enum(mode, (0x0900, 0x0901), "mode")]


@_gl
def glBlendFunc(ctx, sfactor, dfactor) -> None:
    ctx.mgl.blend_func = (int(sfactor), int(dfactor))


@_gl
def glBlendFuncSeparate(ctx, srcRGB, dstRGB, srcAlpha, dstAlpha) -> None:
    ctx.mgl.blend_func = (int(srcRGB), int(dstRGB), int(srcAlpha), int(dstAlpha))


_EQUATIONS = (0x8006, 0x800A, 0x800B, 0x8007, 0x8008)


@_gl
def glBlendEquation(ctx, mode) -> None:
    ctx.mgl.blend_equation = _enum(mode, _EQUATIONS, "mode")


@_gl
def glBlendEquationSeparate(ctx, modeRGB, modeAlpha) -> None:
    ctx.mgl.blend_equation = (_enum(modeRGB, _EQUATIONS, "modeRGB"), _enum(modeAlpha, _EQUATIONS, "modeAlpha"))


@_gl
def glBlendColor(ctx, red, green, blue, alpha) -> None:
    ctx.mgl.blend_color = tuple(float(c) for c in (red, green, blue, alpha))


@_gl
def glDepthRange(ctx, near, far) -> None:
    ctx.depth_range = (min(max(float(near), 0.0), 1.0), min(max(float(far), 0.0), 1.0))
    _depth_state(ctx)


def _depth_state(ctx) -> None:
    """glDepthRange and GL_DEPTH_CLAMP as softgl.moderngl keeps them (its depth_clamp_range)."""
    if ctx.depth_clamp:
        ctx.mgl.depth_clamp_range = ctx.depth_range
    else:
        ctx.mgl.depth_clamp_range = None
        ctx.mgl.depth_range = ctx.depth_range


@_gl
def glPolygonOffset(ctx, factor, units) -> None:
    ctx.offset = (float(factor), float(units))
    _offset_state(ctx)


def _offset_state(ctx) -> None:
    """GL_POLYGON_OFFSET_FILL with glPolygonOffset's values: softgl.moderngl offsets when
    either is non-zero, as moderngl does."""
    ctx.mgl.polygon_offset = ctx.offset if ctx.offset_fill else (0.0, 0.0)


@_gl
def glProvokingVertex(ctx, mode) -> None:
    ctx.mgl.provoking_vertex = _enum(mode, (0x8E4D, 0x8E4E), "mode")


@_gl
def glPrimitiveRestartIndex(ctx, index) -> None:
    ctx.restart_index = int(index)
    _restart_state(ctx)


def _restart_state(ctx) -> None:
    """§10.3.6: the fixed index (the type's largest value) wins when both are enabled."""
    ctx.mgl.primitive_restart = ("fixed" if 0x8D69 in ctx.restart else
                                 ctx.restart_index if 0x8F9D in ctx.restart else None)


@_gl
def glIsEnabled(ctx, cap) -> int:
    if cap in _FLAGS:
        return int(bool(ctx.mgl.flags & _FLAGS[cap]))
    states = {0x884F: ctx.mgl.seamless, 0x0C11: ctx.scissor_test,
              0x8F9D: 0x8F9D in ctx.restart, 0x8D69: 0x8D69 in ctx.restart,
              0x8037: ctx.offset_fill, 0x864F: ctx.depth_clamp}
    return int(bool(states[_enum(cap, states, "cap")]))


@_gl
def glPixelStorei(ctx, pname, param) -> None:
    _enum(pname, (0x0CF5, 0x0D05), "pname")
    _check(param in (1, 2, 4, 8), 0x0501, f"alignment {param!r} is not 1, 2, 4 or 8")
    if pname == 0x0CF5:
        ctx.unpack_alignment = int(param)
    else:
        ctx.pack_alignment = int(param)


@_gl
def glFinish(ctx) -> None:
    """softgl draws synchronously."""


@_gl
def glFlush(ctx) -> None:
    """softgl draws synchronously."""


@_gl
def glReadPixels(ctx, x, y, width, height, format, type):
    """Rows from the bottom (§18.2), rows padded to GL_PACK_ALIGNMENT; bytes for
    GL_UNSIGNED_BYTE, a float32 array (height, width, components) for GL_FLOAT."""
    viewport = (int(x), int(y), int(width), int(height))
    if format == 0x1902:
        _check(type == 0x1406, 0x0500, "depth is read as GL_FLOAT")
        data = ctx.screen.read(viewport, 1, -1, 4, "f4")
        return np.frombuffer(data, np.float32).reshape(height, width)
    comps = _FORMATS[_enum(format, _FORMATS, "format")]
    dtype = {0x1401: "f1", 0x1406: "f4"}[_enum(type, (0x1401, 0x1406), "type")]
    data = ctx.screen.read(viewport, comps, 0, ctx.pack_alignment if dtype == "f1" else 4, dtype)
    return data if dtype == "f1" else np.frombuffer(data, np.float32).reshape(height, width, comps)


# ----- textures (§8) -----
@_gl
def glGenTextures(ctx, n):
    names = [ctx.name() for _ in range(int(n))]
    for t in names:
        ctx.textures[t] = _TextureObject()
    return names[0] if n == 1 else names


@_gl
def glActiveTexture(ctx, texture) -> None:
    _check(0x84C0 <= texture < 0x84C0 + ctx.mgl.max_texture_units, 0x0500, "texture is not GL_TEXTUREi")
    ctx.unit = int(texture) - 0x84C0


@_gl
def glBindTexture(ctx, target, texture) -> None:
    _enum(target, (0x0DE1, 0x8513), "target")
    if texture:
        _check(texture in ctx.textures, 0x0501, f"texture {texture} is not a name from glGenTextures")
        obj = ctx.textures[texture]
        _check(obj.target in (None, target), 0x0502, "the texture was first bound to another target")
        obj.target = target
    ctx.units.setdefault(ctx.unit, {})[int(target)] = int(texture)


def _bound_texture(ctx, target) -> _TextureObject:
    base = 0x8513 if target in _FACES else target
    _enum(base, (0x0DE1, 0x8513), "target")
    name = ctx.units.get(ctx.unit, {}).get(base, 0)
    _check(name != 0, 0x0502, "no texture is bound to the target")
    return ctx.textures[name]


@_gl
def glTexImage2D(ctx, target, level, internalformat, width, height, border, format, type, pixels) -> None:
    """Level 0 of a 2D texture or of one cube face (§8.5); rows from the bottom, rows
    padded to GL_UNPACK_ALIGNMENT."""
    obj = _bound_texture(ctx, target)
    _check(border == 0, 0x0501, "border must be 0")
    if level != 0:
        raise NotImplementedError("softgl.gl: glTexImage2D of mip levels other than 0 (use glGenerateMipmap)")
    comps, dtype = _INTERNAL[_enum(internalformat, _INTERNAL, "internalformat")]
    given = _FORMATS[_enum(format, _FORMATS, "format")]
    src = _TYPES[_enum(type, _TYPES, "type")]
    _check(width > 0 and height > 0, 0x0501, "width and height must be positive")
    if np.dtype(src) != np.dtype(DTYPES[dtype]):
        raise NotImplementedError(f"softgl.gl: converting {np.dtype(src).name} pixels to internal format "
                                  f"0x{int(internalformat):04X}")
    if isinstance(pixels, np.ndarray):
        pixels = pixels.astype(src, copy=False)
    image = unpack("pixels", pixels, (height, width, given), src, ctx.unpack_alignment)
    image = np.concatenate([image, np.zeros((height, width, max(comps - given, 0)), src)], -1)[..., :comps]
    if target == 0x0DE1:
        obj.texture = _mgl.Texture(ctx.mgl, (width, height), comps, image.tobytes(), dtype=dtype)
    else:
        _check(width == height, 0x0501, "cube map faces must be square")
        tex = obj.texture
        if tex is None or tex.size != (width, height) or tex.components != comps:
            obj.texture = tex = _mgl.TextureCube(ctx.mgl, (width, height), comps, dtype=dtype)
            obj.faces = set()
        tex.write(int(target) - 0x8515, image.tobytes())
        obj.faces.add(int(target) - 0x8515)
    _apply_state(obj)


def _apply_state(obj: _TextureObject) -> None:
    tex, s = obj.texture, obj.state
    if tex is not None:
        tex.filter, tex.wrap, tex.border = s.filter, list(s.wrap), s.border
        tex.anisotropy, tex.min_lod, tex.max_lod, tex._max_level = s.anisotropy, s.min_lod, s.max_lod, s._max_level


@_gl
def glTexSubImage2D(ctx, target, level, xoffset, yoffset, width, height, format, type, pixels) -> None:
    """A rectangle of level 0 of a 2D texture or cube face (§8.6)."""
    obj = _bound_texture(ctx, target)
    _check(obj.texture is not None, 0x0502, "the texture has no image (glTexImage2D first)")
    if level != 0:
        raise NotImplementedError("softgl.gl: glTexSubImage2D of mip levels other than 0")
    tex = obj.texture
    src = _TYPES[_enum(type, _TYPES, "type")]
    _check(_FORMATS[_enum(format, _FORMATS, "format")] == tex.components, 0x0502,
           "format must have the texture's components")
    _check(np.dtype(src) == tex.image.dtype, 0x0502, "type must match the texture's internal format")
    w, h = tex.size
    _check(0 <= xoffset and 0 <= yoffset and xoffset + width <= w and yoffset + height <= h, 0x0501,
           "the rectangle is outside the texture")
    if isinstance(pixels, np.ndarray):
        pixels = pixels.astype(src, copy=False)
    data = unpack("pixels", pixels, (height, width, tex.components), src, ctx.unpack_alignment).tobytes()
    viewport = (int(xoffset), int(yoffset), int(width), int(height))
    if target == 0x0DE1:
        tex.write(data, viewport)
    else:
        tex.write(int(target) - 0x8515, data, viewport)


_FILTERS = (0x2600, 0x2601, 0x2700, 0x2701, 0x2702, 0x2703)
_WRAPS = (0x2901, 0x812F, 0x812D, 0x8370, 0x8743)


def _tex_parameter(ctx, target, pname, value) -> None:
    """glTexParameter* (§8.10, Table 23.18)."""
    obj = _bound_texture(ctx, target)
    s = obj.state
    if pname == 0x2801:
        s.filter = (_enum(value, _FILTERS, "GL_TEXTURE_MIN_FILTER"), s.filter[1])
    elif pname == 0x2800:
        s.filter = (s.filter[0], _enum(value, _FILTERS[:2], "GL_TEXTURE_MAG_FILTER"))
    elif pname in (0x2802, 0x2803, 0x8072):
        s.wrap[{0x2802: 0, 0x2803: 1, 0x8072: 2}[pname]] = _enum(value, _WRAPS, "wrap mode")
    elif pname == 0x1004:
        _check(np.size(value) == 4, 0x0501, "GL_TEXTURE_BORDER_COLOR takes 4 values")
        s.border = tuple(float(c) for c in np.ravel(value))
    elif pname == 0x84FE:
        _check(float(value) >= 1.0, 0x0501, "GL_TEXTURE_MAX_ANISOTROPY must be >= 1")
        s.anisotropy = float(value)
    elif pname in (0x813A, 0x813B):
        setattr(s, "min_lod" if pname == 0x813A else "max_lod", float(value))
    elif pname == 0x813D:
        s._max_level = int(value)
    elif pname in (0x813C, 0x8501):
        if value:
            raise NotImplementedError("softgl.gl: GL_TEXTURE_BASE_LEVEL and GL_TEXTURE_LOD_BIAS of a texture")
    else:
        raise _Fault(0x0500, f"pname 0x{int(pname):04X} is not a texture parameter")
    _apply_state(obj)


@_gl
def glTexParameteri(ctx, target, pname, param) -> None:
    _tex_parameter(ctx, target, pname, param)


@_gl
def glTexParameterf(ctx, target, pname, param) -> None:
    _tex_parameter(ctx, target, pname, param)


@_gl
def glTexParameterfv(ctx, target, pname, params) -> None:
    _tex_parameter(ctx, target, pname, params if pname == 0x1004 else np.ravel(params)[0])


glTexParameteriv = glTexParameterfv


@_gl
def glGenerateMipmap(ctx, target) -> None:
    """glGenerateMipmap (§8.14.4); the filters stay as they were set."""
    obj = _bound_texture(ctx, target)
    _check(obj.texture is not None, 0x0502, "the texture has no image")
    obj.texture.build_mipmaps()
    _apply_state(obj)


# ----- shaders and programs (§7) -----
_KINDS = {0x8B31: "vertex", 0x8B30: "fragment"}


@_gl
def glCreateShader(ctx, shader_type) -> int:
    if shader_type == 0x8DD9:
        raise NotImplementedError("softgl.gl: geometry shaders (vertex and fragment only)")
    kind = _KINDS[_enum(shader_type, _KINDS, "shaderType")]
    name = ctx.name()
    ctx.shaders[name] = _Shader(kind)
    return name


def _shader(ctx, name) -> _Shader:
    _check(name in ctx.shaders, 0x0501, f"{name} is not a shader")
    return ctx.shaders[name]


@_gl
def glShaderSource(ctx, shader, source, *lengths) -> None:
    parts = [source] if isinstance(source, (str, bytes)) else list(source)
    _shader(ctx, shader).source = "".join(p.decode() if isinstance(p, bytes) else p for p in parts)


@_gl
def glCompileShader(ctx, shader) -> None:
    sh = _shader(ctx, shader)
    try:
        compile_stage(sh.source, sh.kind)
        sh.compiled, sh.log = True, ""
    except GLSLError as err:
        sh.compiled, sh.log = False, str(err)


@_gl
def glGetShaderiv(ctx, shader, pname) -> int:
    sh = _shader(ctx, shader)
    values = {0x8B81: int(sh.compiled), 0x8B84: len(sh.log) + 1 if sh.log else 0,
              0x8B4F: {v: k for k, v in _KINDS.items()}[sh.kind]}
    return values[_enum(pname, values, "pname")]


@_gl
def glGetShaderInfoLog(ctx, shader) -> bytes:
    return _shader(ctx, shader).log.encode()


@_gl
def glDeleteShader(ctx, shader) -> None:
    ctx.shaders.pop(shader, None)


@_gl
def glCreateProgram(ctx) -> int:
    name = ctx.name()
    ctx.programs[name] = _ProgramObject()
    return name


def _program(ctx, name) -> _ProgramObject:
    _check(name in ctx.programs, 0x0501, f"{name} is not a program")
    return ctx.programs[name]


@_gl
def glAttachShader(ctx, program, shader) -> None:
    _program(ctx, program).shaders.append(_shader(ctx, shader))


@_gl
def glBindAttribLocation(ctx, program, index, name) -> None:
    _program(ctx, program).bound_locations[name.decode() if isinstance(name, bytes) else name] = int(index)


_LAYOUT = re.compile(r"layout\s*\(\s*location\s*=\s*(\d+)\s*\)\s*in\s+\w+\s+(\w+)")


@_gl
def glLinkProgram(ctx, program) -> None:
    """Link (§7.3); attributes get their layout(location), glBindAttribLocation or the next free index."""
    p = _program(ctx, program)
    sources = {kind: [s.source for s in p.shaders if s.kind == kind] for kind in ("vertex", "fragment")}
    try:
        if not sources["vertex"] or not all(s.compiled for s in p.shaders):
            raise GLSLError("a vertex shader and compiled shaders are needed", stage="link")
        p.program = _mgl.Program(ctx.mgl, "\n".join(sources["vertex"]),
                                 "\n".join(sources["fragment"]) if sources["fragment"] else None)
        p.linked, p.log = True, ""
    except (GLSLError, _mgl.Error) as err:
        p.linked, p.log = False, str(err)
        return
    fixed = {n: int(i) for i, n in _LAYOUT.findall(" ".join(sources["vertex"]))}
    fixed.update(p.bound_locations)
    free = (i for i in range(64) if i not in fixed.values())
    p.locations = {n: fixed[n] if n in fixed else next(free) for n in p.program.attributes()}


@_gl
def glGetProgramiv(ctx, program, pname) -> int:
    p = _program(ctx, program)
    values = {0x8B82: int(p.linked), 0x8B84: len(p.log) + 1 if p.log else 0}
    return values[_enum(pname, values, "pname")]


@_gl
def glGetProgramInfoLog(ctx, program) -> bytes:
    return _program(ctx, program).log.encode()


@_gl
def glUseProgram(ctx, program) -> None:
    _check(program == 0 or _program(ctx, program).linked, 0x0502, "the program is not linked")
    ctx.current = int(program)


@_gl
def glDeleteProgram(ctx, program) -> None:
    ctx.programs.pop(program, None)


@_gl
def glGetAttribLocation(ctx, program, name) -> int:
    p = _program(ctx, program)
    _check(p.linked, 0x0502, "the program is not linked")
    return p.locations.get(name.decode() if isinstance(name, bytes) else name, -1)


_ELEMENTS = 4096     # a uniform's location is index * _ELEMENTS + array element


@_gl
def glGetUniformLocation(ctx, program, name) -> int:
    """The location of a uniform, a struct member ("s.m") or an array element ("a[2]"), or -1."""
    p = _program(ctx, program)
    _check(p.linked, 0x0502, "the program is not linked")
    key = name.decode() if isinstance(name, bytes) else name
    m = re.fullmatch(r"(.+?)\[(\d+)\]", key)
    base, element = (m.group(1), int(m.group(2))) if m and m.group(1) in p.program else (key, 0)
    u = p.program.get(base, None)
    if not isinstance(u, _mgl.Uniform) or element >= u.array_length:
        return -1
    return u.location * _ELEMENTS + element


def _uniform(ctx, location, values, transpose=False, size=None) -> None:
    """glUniform* (§7.6.1) on the current program; location -1 is silently ignored."""
    if location == -1:
        return
    _check(ctx.current != 0, 0x0502, "no program is in use")
    prog = ctx.programs[ctx.current].program
    index, element = divmod(int(location), _ELEMENTS)
    u = next((m for m in prog.uniforms() if m.location == index), None)
    _check(u is not None, 0x0502, f"location {location} is not a uniform of the current program")
    a = np.asarray(values, np.float64 if u.element.base in ("float", "double") else np.int64)
    if transpose:
        a = np.swapaxes(a.reshape(-1, size[0], size[1]), 1, 2)
    a = a.reshape(-1)
    start = element * u.dimension
    _check(start + a.size <= u.components and a.size % u.dimension == 0, 0x0502,
           f"{a.size} values do not fit uniform {u.name!r} from element {element}")
    u.set_components(start, a)


def _vector_setter(n: int, name: str):
    @_gl
    def setter(ctx, location, *values):
        _uniform(ctx, location, values)
    setter.__name__ = setter.__qualname__ = name
    setter.__doc__ = f"{name}(location, v0 .. v{n - 1}) (§7.6.1)."
    return setter


def _array_setter(name: str):
    @_gl
    def setter(ctx, location, count, value):
        _uniform(ctx, location, value)
    setter.__name__ = setter.__qualname__ = name
    setter.__doc__ = f"{name}(location, count, values) (§7.6.1)."
    return setter


def _matrix_setter(cols: int, rows: int, name: str):
    @_gl
    def setter(ctx, location, count, transpose, value):
        _uniform(ctx, location, value, bool(transpose), (rows, cols))
    setter.__name__ = setter.__qualname__ = name
    setter.__doc__ = f"{name}(location, count, transpose, values): column-major unless transpose (§7.6.1)."
    return setter


for _n in range(1, 5):
    for _t in ("f", "i", "ui"):
        globals()[f"glUniform{_n}{_t}"] = _vector_setter(_n, f"glUniform{_n}{_t}")
        globals()[f"glUniform{_n}{_t}v"] = _array_setter(f"glUniform{_n}{_t}v")
for _c in range(2, 5):
    for _r in range(2, 5):
        _suffix = f"{_c}" if _c == _r else f"{_c}x{_r}"
        globals()[f"glUniformMatrix{_suffix}fv"] = _matrix_setter(_c, _r, f"glUniformMatrix{_suffix}fv")
del _n, _t, _c, _r, _suffix


# ----- buffers and vertex arrays (§6, §10) -----
@_gl
def glGenBuffers(ctx, n):
    names = [ctx.name() for _ in range(int(n))]
    for b in names:
        ctx.buffers[b] = None
    return names[0] if n == 1 else names


@_gl
def glBindBuffer(ctx, target, buffer) -> None:
    _enum(target, (0x8892, 0x8893), "target")
    _check(buffer == 0 or buffer in ctx.buffers, 0x0501, f"{buffer} is not a buffer name")
    if target == 0x8893:
        ctx.vaos[ctx.vao]["elements"] = int(buffer)
    else:
        ctx.bound_buffers[int(target)] = int(buffer)


@_gl
def glBufferData(ctx, target, size, data, usage) -> None:
    _enum(usage, (0x88E0, 0x88E4, 0x88E8), "usage")
    name = ctx.vaos[ctx.vao]["elements"] if target == 0x8893 else ctx.bound_buffers.get(target, 0)
    _check(name != 0, 0x0502, "no buffer is bound to the target")
    raw = b"" if data is None else (np.ascontiguousarray(data).tobytes() if isinstance(data, np.ndarray)
                                    else bytes(memoryview(data)))
    _check(data is None or len(raw) >= size, 0x0501, f"size {size} is larger than the data ({len(raw)} bytes)")
    ctx.buffers[name] = _mgl.Buffer(ctx.mgl, raw[:int(size)] if data is not None else None,
                                    reserve=0 if data is not None else int(size))


@_gl
def glBufferSubData(ctx, target, offset, size, data) -> None:
    name = ctx.vaos[ctx.vao]["elements"] if target == 0x8893 else ctx.bound_buffers.get(target, 0)
    _check(name != 0 and ctx.buffers.get(name) is not None, 0x0502, "no buffer with a data store is bound")
    raw = np.ascontiguousarray(data).tobytes() if isinstance(data, np.ndarray) else bytes(memoryview(data))
    _check(offset >= 0 and offset + size <= ctx.buffers[name].size and len(raw) >= size, 0x0501,
           "offset + size is outside the buffer or the data")
    ctx.buffers[name].write(raw[:int(size)], int(offset))


def _names(args) -> list:
    """PyOpenGL's glDelete*(names) and C's glDelete*(n, names)."""
    return [int(n) for n in np.atleast_1d(args[-1])]


@_gl
def glDeleteTextures(ctx, *args) -> None:
    for name in _names(args):
        ctx.textures.pop(name, None)
        for targets in ctx.units.values():
            for target, bound in list(targets.items()):
                if bound == name:
                    targets[target] = 0


@_gl
def glDeleteBuffers(ctx, *args) -> None:
    for name in _names(args):
        ctx.buffers.pop(name, None)


@_gl
def glDeleteVertexArrays(ctx, *args) -> None:
    for name in _names(args):
        if name:
            ctx.vaos.pop(name, None)
            ctx.vao = 0 if ctx.vao == name else ctx.vao


@_gl
def glGenVertexArrays(ctx, n):
    names = [ctx.name() for _ in range(int(n))]
    for v in names:
        ctx.vaos[v] = {"attribs": {}, "elements": 0}
    return names[0] if n == 1 else names


@_gl
def glBindVertexArray(ctx, array) -> None:
    _check(array in ctx.vaos, 0x0502, f"{array} is not a vertex array name")
    ctx.vao = int(array)


@_gl
def glEnableVertexAttribArray(ctx, index) -> None:
    ctx.vaos[ctx.vao]["attribs"].setdefault(int(index), {})["enabled"] = True


@_gl
def glDisableVertexAttribArray(ctx, index) -> None:
    ctx.vaos[ctx.vao]["attribs"].setdefault(int(index), {})["enabled"] = False


@_gl
def glVertexAttribPointer(ctx, index, size, type, normalized, stride, pointer) -> None:
    """§10.3.2: ``size`` components of ``type`` every ``stride`` bytes (0: packed) from
    byte ``pointer`` of the buffer bound to GL_ARRAY_BUFFER."""
    _check(1 <= size <= 4, 0x0501, "size must be 1..4")
    kind = _ATTRIB_TYPES[_enum(type, _ATTRIB_TYPES, "type")]
    buffer = ctx.bound_buffers.get(0x8892, 0)
    _check(buffer != 0, 0x0502, "no buffer is bound to GL_ARRAY_BUFFER")
    if kind != "f" and normalized and kind != "u1":
        raise NotImplementedError("softgl.gl: normalized attributes other than GL_UNSIGNED_BYTE")
    if kind == "u1" and not normalized:
        raise NotImplementedError("softgl.gl: GL_UNSIGNED_BYTE attributes that are not normalized")
    fmt = "f1" if kind == "u1" else kind
    item = {"f": 4, "f1": 1, "i1": 1, "u2": 2, "i2": 2, "u": 4, "i": 4}[fmt]
    attrib = ctx.vaos[ctx.vao]["attribs"].setdefault(int(index), {})
    attrib.update(buffer=buffer, fmt=fmt, size=int(size), offset=_pointer(pointer),
                  stride=int(stride) or int(size) * item, width=int(size) * item)


glVertexAttribIPointer = glVertexAttribPointer


def _vertex_array(ctx):
    _check(ctx.current != 0, 0x0502, "no program is in use")
    p = ctx.programs[ctx.current]
    vao = ctx.vaos[ctx.vao]
    by_location = {loc: name for name, loc in p.locations.items()}
    content = []
    for index, a in sorted(vao["attribs"].items()):
        if not a.get("enabled") or index not in by_location or "buffer" not in a:
            continue
        buf = ctx.buffers[a["buffer"]]
        _check(buf is not None, 0x0502, f"attribute {index}'s buffer has no data store")
        tail = a["stride"] - a["offset"] % a["stride"] - a["width"]
        _check(tail >= 0, 0x0501, f"attribute {index}: the stride is smaller than the attribute")
        lead = a["offset"]
        layout = " ".join(t for t in (f"{lead}x" if lead else "", f"{a['size']}{a['fmt']}",
                                      f"{tail}x" if tail else "") if t)
        content.append((buf, layout, by_location[index]))
    return p.program, content, vao["elements"]


@_gl
def glDrawArrays(ctx, mode, first, count) -> None:
    """glDrawArrays (§10.4) into the default framebuffer."""
    prog, content, _ = _vertex_array(ctx)
    _check(count >= 0, 0x0501, "count must be >= 0")
    _bind_units(ctx)
    _mgl.VertexArray(ctx.mgl, prog, content).render(int(mode), int(count), int(first))


@_gl
def glDrawElements(ctx, mode, count, type, indices) -> None:
    """glDrawElements (§10.4): ids from the bound GL_ELEMENT_ARRAY_BUFFER at byte offset
    ``indices``, or from ``indices`` itself when it is an array."""
    prog, content, elements = _vertex_array(ctx)
    size = _INDEX_TYPES[_enum(type, _INDEX_TYPES, "type")]
    if isinstance(indices, (np.ndarray, list, tuple)):
        index_buffer, first = _mgl.Buffer(ctx.mgl, np.asarray(indices, {1: np.uint8, 2: np.uint16,
                                                                        4: np.uint32}[size])), 0
    else:
        _check(elements != 0, 0x0502, "no buffer is bound to GL_ELEMENT_ARRAY_BUFFER")
        index_buffer, offset = ctx.buffers[elements], _pointer(indices)
        _check(offset % size == 0, 0x0501, "the index offset is not a multiple of the index size")
        first = offset // size
    _bind_units(ctx)
    vao = _mgl.VertexArray(ctx.mgl, prog, content, index_buffer=index_buffer, index_element_size=size)
    vao.render(int(mode), int(count), first)


def _bind_units(ctx) -> None:
    """Texture units as the draw's samplers see them (§8.1): the one bound target per unit."""
    ctx.mgl.texture_units.clear()
    for unit, targets in ctx.units.items():
        for n in targets.values():
            missing = set(range(6)) - ctx.textures[n].faces if n and ctx.textures[n].target == 0x8513 else ()
            if missing:
                raise ValueError(f"texture {n}: cube map faces {sorted(missing)} (+X, -X, +Y, -Y, +Z, -Z "
                                 f"= 0..5) were not given the same size and format with glTexImage2D; "
                                 f"GL samples an incomplete cube map as (0, 0, 0, 1)")
        live = [ctx.textures[n].texture for n in targets.values() if n and ctx.textures[n].texture]
        if len(live) > 1:
            raise NotImplementedError("softgl.gl: a unit with both a 2D texture and a cube map bound")
        if live:
            ctx.mgl.texture_units[unit] = live[0]



__all__ = sorted(n for n in globals() if n.startswith(("GL_", "gl"))) + ["GLError", "create_context"]
