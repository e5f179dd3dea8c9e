"""Texture lookups through real GLSL on Mesa llvmpipe (transform feedback, float32 out).

Give it mip levels and a softgl Sampler; every field of the sampler is set on the GL
texture (``llvmpipe.apply_sampler_state``), so the same lookups can be compared with
softgl's, or with :func:`softgl.verify`.
"""
from __future__ import annotations

import functools

import numpy as np

from .llvmpipe import (_BORDER_COLOR, GL_TEXTURE_2D, GL_TEXTURE_CUBE_MAP, GL_TEXTURE_CUBE_MAP_SEAMLESS,
                       apply_sampler_state, gl_functions)

GL_TEXTURE_CUBE_MAP_POSITIVE_X = 0x8515
_GL_RGBA, _GL_FLOAT, _GL_UNSIGNED_BYTE = 0x1908, 0x1406, 0x1401

_VS = """#version 450
uniform {kind} tex;
in {pvec} in_p; in float in_lod; in {dvec} in_dx; in {dvec} in_dy;
{out} out_c;
void main() {{ out_c = {call}; }}
"""
#: ``call``: one of these names, or any vec4 GLSL expression of tex, in_p, in_lod, in_dx, in_dy
#: (in_p is vec2 for a sampler2D, vec3 for a samplerCube, vec4 where ``p`` has 4 columns)
_CALLS = {"lod": "textureLod(tex, in_p, in_lod)", "grad": "textureGrad(tex, in_p, in_dx, in_dy)",
          "fetch": "texelFetch(tex, ivec2(in_p), int(in_lod))"}


#: the varying each result kind is read back through
_OUTS = {"f": ("out vec4", np.float32), "i": ("flat out ivec4", np.int32), "u": ("flat out uvec4", np.uint32)}


def _vec(n):
    return "float" if n == 1 else f"vec{n}"


@functools.lru_cache(maxsize=None)
def _program(ctx, kind, call, dim, ddim, out):
    source = _VS.format(kind=kind, pvec=_vec(dim), dvec=_vec(ddim), out=_OUTS[out][0],
                        call=_CALLS.get(call, call))
    return ctx.program(vertex_shader=source, varyings=["out_c"])


def _run(ctx, kind, tex, target, smp, p, lod, dx, dy, call, out="f", after_state=None):
    n, dim = p.shape
    dx = np.zeros_like(p) if dx is None else np.asarray(dx, np.float32)
    dy = np.zeros_like(p) if dy is None else np.asarray(dy, np.float32)
    ddim = dx.shape[1]
    prog = _program(ctx, kind, call, dim, ddim, out)
    lod = np.broadcast_to(np.asarray(0.0 if lod is None else lod, np.float32).reshape(-1), (n,))
    attrs = np.concatenate([p, lod[:, None], dx, dy], axis=1).astype("f4")
    vbo = ctx.buffer(attrs.tobytes())
    widths = {"in_p": dim, "in_lod": 1, "in_dx": ddim, "in_dy": ddim}
    names = [a for a in widths if a in prog]
    # the compiler drops unused inputs: skip them with padding
    layout = " ".join(f"{widths[a]}f" if a in prog else f"{widths[a]}x4" for a in widths)
    vao = ctx.vertex_array(prog, [(vbo, layout, *names)] if names else [])
    buf = ctx.buffer(reserve=n * 16)
    tex.use(0)
    apply_sampler_state(target, smp)
    if after_state is not None:
        after_state()
    import moderngl
    vao.transform(buf, mode=moderngl.POINTS, vertices=n)
    result = np.frombuffer(buf.read(), _OUTS[out][1]).reshape(n, 4).copy()
    for obj in (vao, vbo, buf):
        obj.release()
    return result


#: moderngl dtype of each texel dtype: uint8 is RGBA8 (unorm), uint16 RGBA16 (unorm), float16
#: RGBA16F, else RGBA32F.
_DTYPES = {np.dtype(np.uint8): "f1", np.dtype(np.uint16): "nu2", np.dtype(np.float16): "f2"}


def _texels(a):
    """``a`` as the contiguous texels of its GL format (uint8, float16 or float32) and that format."""
    a = np.asarray(a)
    dtype = _DTYPES.get(a.dtype, "f4")
    return np.ascontiguousarray(a if dtype != "f4" else a.astype(np.float32)), dtype


def texture_2d(ctx, levels):
    """A GL 2D texture holding the given mip levels [(H, W, 4), ...]: RGBA8 for uint8 levels,
    RGBA16F for float16, else RGBA32F."""
    h, w = levels[0].shape[:2]
    dtype = _texels(levels[0])[1]
    tex = ctx.texture((w, h), 4, dtype=dtype)
    if len(levels) > 1:
        tex.build_mipmaps(0, len(levels) - 1)   # allocates the chain; the levels overwrite it
    for i, lv in enumerate(levels):
        tex.write(_texels(lv)[0].tobytes(), level=i)
    return tex


def texture_cube(ctx, faces, n_levels=1, upper=()):
    """A GL cube map of ``faces`` (6, S, S, 4) (RGBA8, RGBA16F or RGBA32F, as texture_2d); with
    ``n_levels`` > 1 glGenerateMipmap builds the rest, and the levels 1, 2, ... given in
    ``upper`` (each (6, s, s, 4)) then overwrite the generated ones (moderngl writes cube
    level 0 only, so they go through glTexSubImage2D)."""
    s = faces.shape[1]
    texels, dtype = _texels(faces)
    tex = ctx.texture_cube((s, s), 4, dtype=dtype)
    for f in range(6):
        tex.write(f, texels[f].tobytes())
    if n_levels > 1:
        tex.build_mipmaps(0, n_levels - 1)
    if len(upper):
        tex.use(0)
        for d, level in enumerate(upper, start=1):
            for f in range(6):
                write_cube_face(level[f], f, d)
    return tex


def read_cube_face(size: int, face: int, level: int) -> np.ndarray:
    """Level ``level`` of face ``face`` (GL order) of the cube map bound to unit 0, as
    (size, size, 4) float32 (glGetTexImage)."""
    out = np.empty((size, size, 4), np.float32)
    gl_functions()["get"](GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, level, _GL_RGBA, _GL_FLOAT,
                           out.ctypes.data)
    return out


def write_cube_face(texels: np.ndarray, face: int, level: int) -> None:
    """glTexSubImage2D of (s, s, 4) ``texels`` into level ``level`` of ``face`` of the cube
    map bound to unit 0 (uint8 texels as unsigned bytes, others as float32)."""
    a, dtype = _texels(texels)
    a, kind = (a, _GL_UNSIGNED_BYTE) if dtype == "f1" else (a.astype(np.float32), _GL_FLOAT)
    gl_functions()["sub"](GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, level, 0, 0, a.shape[1], a.shape[0],
                           _GL_RGBA, kind, a.ctypes.data)


def sample_2d(ctx, levels, smp, p, lod=None, dx=None, dy=None, call="lod"):
    """Look up a 2D texture given as mip levels [(H, W, 4)...] (see texture_2d); returns (n, 4)."""
    tex = texture_2d(ctx, levels)
    try:
        return _run(ctx, "sampler2D", tex, GL_TEXTURE_2D, smp, np.asarray(p, np.float32),
                    lod, dx, dy, call)
    finally:
        tex.release()


def sample_cube(ctx, levels, smp, p, lod=None, dx=None, dy=None, call="lod"):
    """Look up a cube map given as mip levels [(6, S, S, 4), (6, S/2, S/2, 4), ...]; returns (n, 4)."""
    tex = texture_cube(ctx, levels[0], len(levels), levels[1:])
    (ctx.enable_direct if smp.seamless else ctx.disable_direct)(GL_TEXTURE_CUBE_MAP_SEAMLESS)
    try:
        return _run(ctx, "samplerCube", tex, GL_TEXTURE_CUBE_MAP, smp, np.asarray(p, np.float32),
                    lod, dx, dy, call)
    finally:
        tex.release()


# ----- further targets (3D, arrays, depth compare, integer) through raw GL calls -----
GL_TEXTURE_1D, GL_TEXTURE_3D, GL_TEXTURE_2D_ARRAY, GL_TEXTURE_CUBE_MAP_ARRAY = 0x0DE0, 0x806F, 0x8C1A, 0x9009
_COMPARE_MODE, _COMPARE_FUNC, _COMPARE_REF_TO_TEXTURE = 0x884C, 0x884D, 0x884E
#: texel dtype -> (internal format, format, type) of glTexImage*
_FORMATS = {"f": (0x8814, _GL_RGBA, _GL_FLOAT), "i": (0x8D82, 0x8D99, 0x1404),
            "u": (0x8D70, 0x8D99, 0x1405), "depth": (0x8CAC, 0x1902, _GL_FLOAT),
            # packed texels, one uint32 word each (GL 4.6 Table 8.8): RGB10_A2 from
            # UNSIGNED_INT_2_10_10_10_REV, R11F_G11F_B10F from UNSIGNED_INT_10F_11F_11F_REV,
            # RGB9_E5 from UNSIGNED_INT_5_9_9_9_REV
            "RGB10_A2": (0x8059, _GL_RGBA, 0x8368), "R11F_G11F_B10F": (0x8C3A, 0x1907, 0x8C3B),
            "RGB9_E5": (0x8C3D, 0x1907, 0x8C3E)}
_WORDS = {"u", "RGB10_A2", "R11F_G11F_B10F", "RGB9_E5"}


@functools.lru_cache(maxsize=1)
def _raw():
    import ctypes
    import ctypes.util

    egl = ctypes.CDLL(ctypes.util.find_library("EGL"))
    egl.eglGetProcAddress.restype = ctypes.c_void_p
    egl.eglGetProcAddress.argtypes = [ctypes.c_char_p]
    u, i, p = ctypes.c_uint, ctypes.c_int, ctypes.c_void_p

    def fn(name, *args):
        return ctypes.CFUNCTYPE(None, *args)(egl.eglGetProcAddress(name))
    return {"gen": fn(b"glGenTextures", i, p), "delete": fn(b"glDeleteTextures", i, p),
            "bind": fn(b"glBindTexture", u, u), "active": fn(b"glActiveTexture", u),
            "image1d": fn(b"glTexImage1D", u, i, i, i, i, u, u, p),
            "image2d": fn(b"glTexImage2D", u, i, i, i, i, i, u, u, p),
            "image3d": fn(b"glTexImage3D", u, i, i, i, i, i, i, u, u, p),
            "Iiv": fn(b"glTexParameterIiv", u, u, p), "Iuiv": fn(b"glTexParameterIuiv", u, u, p),
            "store": fn(b"glPixelStorei", u, i), "buffer": fn(b"glBindBuffer", u, u),
            "uniform1i": fn(b"glProgramUniform1i", u, i, i)}


#: GL_PIXEL_UNPACK_BUFFER, and the unpack state glTexImage reads (alignment, row length,
#: image height, skipped pixels, rows and images) with the values for tightly packed texels
_UNPACK_BUFFER = 0x88EC
_UNPACK = ((0x0CF5, 1), (0x0CF2, 0), (0x806E, 0), (0x0CF4, 0), (0x0CF3, 0), (0x806D, 0))


class RawTexture:
    """A GL texture object of any target made with glTexImage2D / 3D; ``use(0)`` binds it.

    ``levels`` [(D, H, W, 4) ...] for 3D and array targets (a cube map array's layer-faces
    as D = 6 * layers), [(H, W, 4)] for 2D, [(W, 4)] for 1D, [(6, S, S, 4)] for a cube map; ``kind`` "f"
    (RGBA32F), "i" (RGBA32I), "u" (RGBA32UI) or "depth" (DEPTH_COMPONENT32F, one channel,
    compare mode on with ``compare`` the GL compare function, e.g. 0x0203 for LEQUAL), or
    a packed format "RGB10_A2", "R11F_G11F_B10F", "RGB9_E5" with levels of uint32 words
    [(H, W)] ([(6, S, S)] for a cube map)."""

    def __init__(self, target, levels, kind="f", compare=None):
        import ctypes

        gl = _raw()
        self.target, self.name = target, ctypes.c_uint(0)
        gl["gen"](1, ctypes.byref(self.name))
        self.use(0)
        gl["buffer"](_UNPACK_BUFFER, 0)          # texels come from client memory, tightly packed
        for pname, value in _UNPACK:
            gl["store"](pname, value)
        internal, fmt, typ = _FORMATS[kind]
        dtype = np.int32 if kind == "i" else np.uint32 if kind in _WORDS else np.float32
        for d, lv in enumerate(levels):
            a = np.ascontiguousarray(lv, dtype)
            if target == GL_TEXTURE_1D:
                gl["image1d"](target, d, internal, a.shape[0], 0, fmt, typ, a.ctypes.data)
            elif target == GL_TEXTURE_2D:
                gl["image2d"](target, d, internal, a.shape[1], a.shape[0], 0, fmt, typ, a.ctypes.data)
            elif target == GL_TEXTURE_CUBE_MAP:
                for f in range(6):
                    gl["image2d"](GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, d, internal, a.shape[2], a.shape[1], 0,
                                  fmt, typ, np.ascontiguousarray(a[f]).ctypes.data)
            else:
                gl["image3d"](target, d, internal, a.shape[2], a.shape[1], a.shape[0], 0, fmt, typ,
                              a.ctypes.data)
        gl_functions()["i"](target, _COMPARE_MODE, _COMPARE_REF_TO_TEXTURE if compare else 0)
        if compare:
            gl_functions()["i"](target, _COMPARE_FUNC, compare)

    def use(self, unit=0):
        gl = _raw()
        gl["active"](0x84C0 + unit)
        gl["bind"](self.target, self.name.value)

    def release(self):
        import ctypes

        _raw()["delete"](1, ctypes.byref(self.name))


def sample_target(ctx, kind, target, levels, smp, p, lod=None, dx=None, dy=None, call="lod",
                  texels="f", compare=None, seamless=True):
    """Look up a GLSL sampler ``kind`` ("sampler3D", "isampler2DArray", "samplerCubeShadow",
    ...) of a RawTexture(target, levels, texels, compare) with softgl Sampler ``smp``;
    ``call`` as for sample_2d. Returns (n, 4) float32, or int32 / uint32 for integer
    samplers (``texels`` "i" / "u")."""
    tex = RawTexture(target, levels, texels, compare)
    (ctx.enable_direct if seamless else ctx.disable_direct)(GL_TEXTURE_CUBE_MAP_SEAMLESS)

    def integer_border():          # an integer texture's border colour is glTexParameterI*v's
        border = np.array([int(c) for c in smp.border_color], np.int64).astype(
            np.int32 if texels == "i" else np.uint32)
        _raw()["Iiv" if texels == "i" else "Iuiv"](target, _BORDER_COLOR, border.ctypes.data)
    try:
        out = texels if texels in ("i", "u") else "f"
        return _run(ctx, kind, tex, target, smp, np.asarray(p, np.float32), lod, dx, dy, call, out,
                    integer_border if out != "f" else None)
    finally:
        tex.release()


_QUAD_VS = "#version 450\nin vec4 a_pos;\nvoid main() { gl_Position = a_pos; }\n"
QUAD = np.array([[-1, -1, 0, 1], [1, -1, 0, 1], [-1, 1, 0, 1], [1, 1, 0, 1]], np.float32)


def render_fragment(ctx, fragment: str, size, textures: dict) -> np.ndarray:
    """Draw a full-viewport quad of (W, H) ``size`` with GLSL ``fragment`` (vertex shader:
    ``in vec4 a_pos`` passed through) into RGBA32F; ``textures`` maps each sampler uniform
    to (RawTexture, softgl Sampler). Returns (H, W, 4) float32, row 0 at the bottom."""
    import moderngl

    w, h = size
    prog = ctx.program(vertex_shader=_QUAD_VS, fragment_shader=fragment)
    fbo = ctx.framebuffer(color_attachments=[ctx.texture((w, h), 4, dtype="f4")])
    vbo = ctx.buffer(QUAD.tobytes())
    vao = ctx.vertex_array(prog, [(vbo, "4f", "a_pos")])
    for unit, (name, (tex, smp)) in enumerate(textures.items()):
        tex.use(unit)
        apply_sampler_state(tex.target, smp)
        if name in prog:           # glUniform1i: moderngl does not know every sampler type
            _raw()["uniform1i"](prog.glo, prog[name].location, unit)
    ctx.enable_direct(GL_TEXTURE_CUBE_MAP_SEAMLESS)
    previous = ctx.fbo                   # transform feedback lookups need a framebuffer bound
    fbo.use()
    ctx.viewport = (0, 0, w, h)
    fbo.clear()
    vao.render(moderngl.TRIANGLE_STRIP)
    ctx.finish()
    out = np.frombuffer(fbo.read(components=4, dtype="f4"), np.float32).reshape(h, w, 4).copy()
    previous.use()
    for obj in (vao, vbo, fbo, prog):
        obj.release()
    return out
