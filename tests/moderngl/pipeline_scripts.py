"""moderngl scripts of random pipeline state, run on llvmpipe and on softgl.moderngl.

Each builds its scene and state from a seed, so both runs see the same inputs; colours
are multiples of 1/255 and ``flat``, so what reaches the colour buffer is exact on both
(no interpolation error), and any difference is coverage, ordering or state.
"""
import ctypes
import ctypes.util
import functools

import numpy as np

FLAT_VS = """#version 330
in vec4 in_pos;
in vec4 in_color;
flat out vec4 v_color;
void main() { v_color = in_color; gl_Position = in_pos; }
"""
FLAT_FS = """#version 330
flat in vec4 v_color;
out vec4 color;
void main() { color = gl_FrontFacing ? v_color : v_color.bgra; }
"""
INSTANCED_VS = """#version 330
in vec2 in_pos;
in vec2 in_offset;
flat out vec4 v_color;
void main() {
    v_color = vec4(float(gl_VertexID) / 16.0, float(gl_InstanceID) / 8.0, 0.25, 1.0);
    gl_Position = vec4(in_pos * 0.3 + in_offset, 0.0, 1.0);
}
"""
BLEND_FACTORS = ("ZERO", "ONE", "SRC_COLOR", "ONE_MINUS_SRC_COLOR", "DST_COLOR", "ONE_MINUS_DST_COLOR",
                 "SRC_ALPHA", "ONE_MINUS_SRC_ALPHA", "DST_ALPHA", "ONE_MINUS_DST_ALPHA")
#: GL factors moderngl has no names for
EXTRA_FACTORS = {"SRC_ALPHA_SATURATE": 0x0308, "CONSTANT_COLOR": 0x8001,
                 "ONE_MINUS_CONSTANT_COLOR": 0x8002, "CONSTANT_ALPHA": 0x8003,
                 "ONE_MINUS_CONSTANT_ALPHA": 0x8004}
EQUATIONS = ("FUNC_ADD", "FUNC_SUBTRACT", "FUNC_REVERSE_SUBTRACT", "MIN", "MAX")
MODES = ("TRIANGLES", "TRIANGLE_STRIP", "TRIANGLE_FAN")
DEPTH_FUNCS = ("<", "<=", ">", ">=", "==", "!=", "1")


@functools.lru_cache(maxsize=None)
def gl_function(name: str, *argtypes):
    """A GL entry point moderngl does not wrap, on the current (llvmpipe) context."""
    egl = ctypes.CDLL(ctypes.util.find_library("EGL"))
    egl.eglGetProcAddress.restype = ctypes.c_void_p
    egl.eglGetProcAddress.argtypes = [ctypes.c_char_p]
    return ctypes.CFUNCTYPE(None, *argtypes)(egl.eglGetProcAddress(name.encode()))


def _gl_calls():
    """glBlendColor and glDepthRange: moderngl wraps neither."""
    f, d = ctypes.c_float, ctypes.c_double
    return gl_function("glBlendColor", f, f, f, f), gl_function("glDepthRange", d, d)


def _blend_color_and_depth_range(mgl, ctx, rgba, near_far):
    if mgl.__name__ == "moderngl":
        blend_color, depth_range = _gl_calls()
        blend_color(*rgba)
        depth_range(*near_far)
    else:
        ctx.blend_color, ctx.depth_range = tuple(rgba), tuple(near_far)


def random_state(seed: int, size=(53, 41)) -> dict:
    """A random scene and pipeline state (plain numbers, for both runs)."""
    rng = np.random.default_rng(seed)
    w, h = size
    n = int(rng.integers(12, 40))
    pos = np.concatenate([rng.uniform(-1.2, 1.2, (n, 2)), rng.uniform(-0.9, 0.9, (n, 1)),
                          np.ones((n, 1))], 1).astype(np.float32)
    color = (rng.integers(0, 256, (n, 4)) / 255.0).astype(np.float32)
    mode = MODES[seed % 3]
    idx = rng.integers(0, n, int(rng.integers(20, 60))).astype(np.uint32)
    idx[rng.random(len(idx)) < 0.1] = 0xFFFFFFFF                  # primitive restarts
    vx, vy = (int(v) for v in rng.integers(-8, 12, 2))
    state = dict(size=size, pos=pos, color=color, indices=idx, mode=mode,
                 provoking=("FIRST_VERTEX_CONVENTION", "LAST_VERTEX_CONVENTION")[int(rng.integers(2))],
                 front_face=("ccw", "cw")[int(rng.integers(2))],
                 cull=None if rng.random() < 0.5 else ("back", "front")[int(rng.integers(2))],
                 depth=None if rng.random() < 0.3 else DEPTH_FUNCS[int(rng.integers(len(DEPTH_FUNCS)))],
                 depth_range=tuple(float(v) for v in rng.uniform(0, 1, 2).round(3)),
                 viewport=(vx, vy, int(rng.integers(20, w + 10)), int(rng.integers(20, h + 10))),
                 scissor=None if rng.random() < 0.4 else
                 (int(rng.integers(0, 20)), int(rng.integers(0, 20)), int(rng.integers(5, 40)),
                  int(rng.integers(5, 40))),
                 color_mask=tuple(bool(b) for b in rng.random(4) < 0.75),
                 clear=tuple(float(v) for v in rng.integers(0, 256, 4) / 255.0),
                 blend=None)
    if rng.random() < 0.6:
        names = BLEND_FACTORS + tuple(EXTRA_FACTORS)
        state["blend"] = tuple(names[int(i)] for i in rng.integers(0, len(names), 4))
        state["equation"] = tuple(EQUATIONS[int(i)] for i in rng.integers(0, len(EQUATIONS), 2))
        state["blend_color"] = tuple(float(v) for v in rng.integers(0, 256, 4) / 255.0)
    return state


def _factor(mgl, name):
    return EXTRA_FACTORS[name] if name in EXTRA_FACTORS else getattr(mgl, name)


def state_scene(mgl, ctx, seed, dtype="f1"):
    """Draw random_state(seed) into an RGBA ``dtype`` texture + depth; colour and depth bytes."""
    s = random_state(seed)
    prog = ctx.program(vertex_shader=FLAT_VS, fragment_shader=FLAT_FS)
    data = np.concatenate([s["pos"], s["color"]], 1)
    vao = ctx.vertex_array(prog, [(ctx.buffer(data.tobytes()), "4f 4f", "in_pos", "in_color")],
                           ctx.buffer(s["indices"].tobytes()), 4)
    fbo = ctx.framebuffer(color_attachments=[ctx.texture(s["size"], 4, dtype=dtype)],
                          depth_attachment=ctx.depth_renderbuffer(s["size"]))
    fbo.use()
    fbo.clear(*s["clear"], depth=0.5)
    flags = mgl.NOTHING
    if s["cull"]:
        flags |= mgl.CULL_FACE
        ctx.cull_face = s["cull"]
    ctx.front_face = s["front_face"]
    ctx.provoking_vertex = getattr(mgl, s["provoking"])
    if s["depth"]:
        flags |= mgl.DEPTH_TEST
        ctx.depth_func = s["depth"]
    if s["blend"]:
        flags |= mgl.BLEND
        ctx.blend_func = tuple(_factor(mgl, f) for f in s["blend"])
        ctx.blend_equation = tuple(getattr(mgl, e) for e in s["equation"])
        _blend_color_and_depth_range(mgl, ctx, s["blend_color"], s["depth_range"])
    else:
        _blend_color_and_depth_range(mgl, ctx, (0.0, 0.0, 0.0, 0.0), s["depth_range"])
    ctx.enable_only(flags)
    fbo.viewport = s["viewport"]
    fbo.scissor = s["scissor"]
    fbo.color_mask = s["color_mask"]
    fbo.use()                                  # moderngl applies the colour mask on use()
    vao.render(getattr(mgl, s["mode"]))
    fbo.color_mask = (True, True, True, True)
    fbo.use()
    out = fbo.read(components=4, dtype=dtype) + fbo.read(components=1, attachment=-1, dtype="f4")
    _blend_color_and_depth_range(mgl, ctx, (0.0, 0.0, 0.0, 0.0), (0.0, 1.0))
    fbo.scissor = None
    ctx.front_face, ctx.provoking_vertex = "ccw", mgl.LAST_VERTEX_CONVENTION
    return out


def instanced_attributeless(mgl, ctx):
    """A triangle strip per instance, placed by a per-instance attribute, coloured by
    gl_VertexID and gl_InstanceID (exact multiples of 1/16 and 1/8)."""
    prog = ctx.program(vertex_shader=INSTANCED_VS, fragment_shader=FLAT_FS)
    quad = np.array([-1, -1, 1, -1, -1, 1, 1, 1, 0, 1.6], np.float32)
    offsets = np.array([[x, y] for y in (-0.6, 0.0, 0.6) for x in (-0.6, 0.0, 0.6)], np.float32)
    vao = ctx.vertex_array(prog, [(ctx.buffer(quad.tobytes()), "2f", "in_pos"),
                                  (ctx.buffer(offsets.tobytes()), "2f/i", "in_offset")])
    fbo = ctx.framebuffer(color_attachments=[ctx.texture((40, 40), 4)])
    fbo.use()
    fbo.clear(0.0, 0.0, 0.0, 1.0)
    ctx.provoking_vertex = mgl.FIRST_VERTEX_CONVENTION
    vao.render(mgl.TRIANGLE_STRIP, instances=9)
    ctx.provoking_vertex = mgl.LAST_VERTEX_CONVENTION
    return fbo.read(components=4)


QUALIFIERS_VS = """#version 330
in vec4 in_pos;
in vec4 in_value;
noperspective out vec4 v_linear;
smooth out vec4 v_smooth;
flat out vec4 v_flat;
void main() { v_linear = in_value; v_smooth = in_value; v_flat = in_value; gl_Position = in_pos; }
"""
QUALIFIERS_FS = """#version 330
noperspective in vec4 v_linear;
smooth in vec4 v_smooth;
flat in vec4 v_flat;
uniform int which;
out vec4 color;
void main() { color = which == 0 ? v_linear : which == 1 ? v_smooth : v_flat; }
"""


def interpolation_qualifiers(mgl, ctx, seed):
    """Random triangles under strong perspective (w from 0.3 to 3, some crossing the near
    plane); each qualifier's values into an RGBA32F target, one draw each."""
    rng = np.random.default_rng(seed)
    n = 3 * 12
    w = rng.uniform(0.3, 3.0, (n, 1))
    pos = np.concatenate([rng.uniform(-1.2, 1.2, (n, 2)) * w, rng.uniform(-1.3, 1.0, (n, 1)) * w, w], 1)
    value = rng.random((n, 4))
    prog = ctx.program(vertex_shader=QUALIFIERS_VS, fragment_shader=QUALIFIERS_FS)
    data = np.concatenate([pos, value], 1).astype(np.float32)
    vao = ctx.vertex_array(prog, [(ctx.buffer(data.tobytes()), "4f 4f", "in_pos", "in_value")])
    out = b""
    for which in range(3):
        fbo = ctx.framebuffer(color_attachments=[ctx.texture((48, 40), 4, dtype="f4")])
        fbo.use()
        fbo.clear(-1.0, -1.0, -1.0, -1.0)
        prog["which"].value = which
        vao.render(mgl.TRIANGLES)
        out += fbo.read(components=4, dtype="f4")
    return out


MRT_FS = """#version 330
flat in vec4 v_color;
layout(location = 1) out vec4 second;
layout(location = 0) out vec4 first;
out vec2 third;
void main() {
    first = v_color;
    second = vec4(1.0) - v_color.wzyx;
    third = v_color.xy * 0.5;
    gl_FragDepth = v_color.z;
}
"""
FRAG_DATA_FS = """#version 120
uniform vec4 tint;
void main() {
    gl_FragData[0] = tint;
    gl_FragData[1] = tint.abgr;
    gl_FragDepth = 1.0 - tint.x * gl_FragCoord.x / 64.0;
}
"""


def multiple_targets(mgl, ctx, seed):
    """Three colour attachments of their own formats (f1, f4, f2) written through
    layout(location) outputs (one implicit, a vec2), depth from gl_FragDepth; then a
    GLSL 1.20 gl_FragData shader into the first two (a framebuffer of those alone: an
    attachment no output writes gets undefined values in GL). Colour and depth bytes."""
    rng = np.random.default_rng(seed)
    n = 3 * 10
    pos = np.concatenate([rng.uniform(-1.2, 1.2, (n, 2)), rng.uniform(-0.9, 0.9, (n, 1)),
                          np.ones((n, 1))], 1)
    color = rng.integers(0, 256, (n, 4)) / 255.0
    data = np.concatenate([pos, color], 1).astype(np.float32)
    size = (40, 32)
    targets = [ctx.texture(size, 4), ctx.texture(size, 4, dtype="f4"), ctx.texture(size, 4, dtype="f2")]
    depth = ctx.depth_renderbuffer(size)
    fbo = ctx.framebuffer(color_attachments=targets, depth_attachment=depth)
    fbo.use()
    fbo.clear(0.25, 0.5, 0.75, 1.0, depth=1.0)
    ctx.enable_only(mgl.DEPTH_TEST)
    prog = ctx.program(vertex_shader=FLAT_VS, fragment_shader=MRT_FS)
    vao = ctx.vertex_array(prog, [(ctx.buffer(data.tobytes()), "4f 4f", "in_pos", "in_color")])
    vao.render(mgl.TRIANGLES)
    old = ctx.program(vertex_shader="#version 120\nattribute vec4 in_pos;\n"
                                    "void main() { gl_Position = in_pos * vec4(0.5, 0.5, 1.0, 1.0); }",
                      fragment_shader=FRAG_DATA_FS)
    old["tint"].value = tuple(rng.random(4))
    vao2 = ctx.vertex_array(old, [(ctx.buffer(data[:, :4].tobytes()), "4f", "in_pos")])
    ctx.framebuffer(color_attachments=targets[:2], depth_attachment=depth).use()
    vao2.render(mgl.TRIANGLES, vertices=9)
    ctx.enable_only(mgl.NOTHING)
    return b"".join([fbo.read(components=4, attachment=0), fbo.read(components=4, attachment=1, dtype="f4"),
                     fbo.read(components=4, attachment=2, dtype="f2"),
                     fbo.read(components=1, attachment=-1, dtype="f4")])


PRIMITIVE_FS = """#version 330
out vec4 color;
void main() { color = vec4(float(gl_PrimitiveID) / 16.0, float(gl_PrimitiveID % 3) / 2.0, 0.0, 1.0); }
"""


def primitive_ids(mgl, ctx):
    """gl_PrimitiveID over an indexed triangle strip (one instance, no restart: there
    llvmpipe's counting was not matched, see the test)."""
    prog = ctx.program(vertex_shader=INSTANCED_VS, fragment_shader=PRIMITIVE_FS)
    rng = np.random.default_rng(4)
    pos = rng.uniform(-2, 2, (14, 2)).astype(np.float32)
    idx = np.arange(14, dtype=np.uint16)[::-1].copy()
    vao = ctx.vertex_array(prog, [(ctx.buffer(pos.tobytes()), "2f", "in_pos"),
                                  (ctx.buffer(np.zeros(2, np.float32).tobytes()), "2f/i", "in_offset")],
                           ctx.buffer(idx.tobytes()), 2)
    fbo = ctx.framebuffer(color_attachments=[ctx.texture((48, 40), 4)])
    fbo.use()
    fbo.clear(0.0, 0.0, 1.0, 1.0)
    vao.render(mgl.TRIANGLE_STRIP)
    return fbo.read(components=4)


POINT_VS = """#version 330
in vec4 in_pos;
in vec4 in_color;
in float in_size;
flat out vec4 v_color;
void main() { v_color = in_color; gl_Position = in_pos; gl_PointSize = in_size; }
"""
POINT_FS = """#version 330
flat in vec4 v_color;
out vec4 color;
void main() { color = vec4(gl_PointCoord, v_color.zw); }
"""


def random_points(mgl, ctx, seed, program_size=True):
    """Random points (some outside the view volume, some straddling the viewport's edge)
    of random sizes, 1 to 12 pixels, from gl_PointSize (PROGRAM_POINT_SIZE) or, with a
    shader that does not write it, ctx.point_size; colour gl_PointCoord. RGBA32F bytes."""
    rng = np.random.default_rng(seed)
    n = 40
    w = rng.uniform(0.5, 2.0, (n, 1))
    pos = np.concatenate([rng.uniform(-1.1, 1.1, (n, 2)), rng.uniform(-1.1, 1.0, (n, 1)), np.ones((n, 1))], 1) * w
    data = np.concatenate([pos, rng.random((n, 4)), rng.uniform(1, 12, (n, 1))], 1).astype(np.float32)
    vs = POINT_VS if program_size else POINT_VS.replace("gl_PointSize = in_size;", "")
    prog = ctx.program(vertex_shader=vs, fragment_shader=POINT_FS)
    names = ("in_pos", "in_color", "in_size") if program_size else ("in_pos", "in_color")
    vao = ctx.vertex_array(prog, [(ctx.buffer(data.tobytes()), "4f 4f 1f" if program_size else "4f 4f 4x",
                                   *names)])
    fbo = ctx.framebuffer(color_attachments=[ctx.texture((53, 41), 4, dtype="f4")])
    fbo.use()
    fbo.clear(-1.0, -1.0, -1.0, -1.0)
    # llvmpipe cuts points sized by gl_PointSize at the viewport (GL does not clip a point's
    # square, §13.7, nor does softgl): a viewport beyond the framebuffer for those
    fbo.viewport = (-8, -8, 69, 57) if program_size else (3, -2, 47, 40)
    ctx.enable_only(mgl.PROGRAM_POINT_SIZE if program_size else mgl.NOTHING)
    ctx.point_size = float(rng.uniform(1, 9))
    vao.render(mgl.POINTS)
    ctx.enable_only(mgl.NOTHING)
    ctx.point_size = 1.0
    return fbo.read(components=4, dtype="f4")


def _flat_depth_target(mgl, ctx, data):
    """The flat-colour program over ``data`` (n, 8) (position, colour) and a cleared 48 x 40
    RGBA8 + 24-bit depth framebuffer, bound, the depth test on."""
    prog = ctx.program(vertex_shader=FLAT_VS, fragment_shader=FLAT_FS)
    vao = ctx.vertex_array(prog, [(ctx.buffer(data.astype(np.float32).tobytes()), "4f 4f", "in_pos", "in_color")])
    fbo = ctx.framebuffer(color_attachments=[ctx.texture((48, 40), 4)],
                          depth_attachment=ctx.depth_renderbuffer((48, 40)))
    fbo.use()
    fbo.clear(depth=1.0)
    ctx.enable_only(mgl.DEPTH_TEST)
    return vao, fbo


def polygon_offset(mgl, ctx, seed, level=False):
    """Random tilted (or, ``level``, constant-depth) triangles drawn with
    glPolygonOffset(factor, units) into a cleared 24-bit depth buffer (depth test
    ALWAYS); the depth bytes."""
    rng = np.random.default_rng(seed)
    n = 3 * 6
    pos = np.concatenate([rng.uniform(-1.2, 1.2, (n, 2)), rng.uniform(-0.6, 0.6, (n, 1)), np.ones((n, 1))], 1)
    if level:
        pos[:, 2] = np.repeat(np.round(pos[::3, 2] * 64) / 64, 3)
    vao, fbo = _flat_depth_target(mgl, ctx, np.concatenate([pos, np.ones((n, 4))], 1))
    ctx.depth_func = "1"
    ctx.polygon_offset = (float(rng.uniform(-2, 2)), float(rng.integers(-40, 40)))
    vao.render(mgl.TRIANGLES)
    ctx.polygon_offset = (0.0, 0.0)
    ctx.depth_func = "<"
    ctx.enable_only(mgl.NOTHING)
    return fbo.read(components=1, attachment=-1, dtype="f4")


def depth_clamp(mgl, ctx, seed):
    """Random triangles crossing the near and far planes drawn with depth_clamp_range
    (GL_DEPTH_CLAMP and glDepthRange) into 24-bit depth, test LESS; colour and depth bytes."""
    rng = np.random.default_rng(seed)
    n = 3 * 12
    w = rng.uniform(0.5, 2.0, (n, 1))
    pos = np.concatenate([rng.uniform(-1.2, 1.2, (n, 2)), rng.uniform(-2.5, 2.5, (n, 1)), np.ones((n, 1))], 1) * w
    vao, fbo = _flat_depth_target(mgl, ctx, np.concatenate([pos, rng.integers(0, 256, (n, 4)) / 255.0], 1))
    ctx.depth_clamp_range = tuple(sorted(rng.uniform(0, 1, 2).round(3)))
    vao.render(mgl.TRIANGLES)
    ctx.depth_clamp_range = None
    ctx.enable_only(mgl.NOTHING)
    return fbo.read(components=4) + fbo.read(components=1, attachment=-1, dtype="f4")


LINE_FS = """#version 330
smooth in vec4 v_smooth;
out vec4 color;
void main() { color = v_smooth; }
"""


def random_lines(mgl, ctx, seed, mode="LINES"):
    """Random segments under perspective (some crossing the near plane, some endpoints on
    pixel centres or diamond corners) into RGBA32F; smooth varyings."""
    rng = np.random.default_rng(seed)
    n = 30
    w = rng.uniform(0.5, 2.0, (n, 1))
    ndc = rng.uniform(-1.1, 1.1, (n, 2))
    snap = rng.random(n) < 0.3                  # on the half-pixel lattice
    ndc[snap] = np.round((ndc[snap] + 1) * [26, 20]) / [26, 20] - 1
    pos = np.concatenate([ndc, rng.uniform(-1.2, 0.9, (n, 1)), np.ones((n, 1))], 1) * w
    data = np.concatenate([pos, rng.random((n, 4))], 1).astype(np.float32)
    prog = ctx.program(vertex_shader=QUALIFIERS_VS, fragment_shader=LINE_FS)
    vao = ctx.vertex_array(prog, [(ctx.buffer(data.tobytes()), "4f 4f", "in_pos", "in_value")])
    fbo = ctx.framebuffer(color_attachments=[ctx.texture((52, 40), 4, dtype="f4")])
    fbo.use()
    fbo.clear(-1.0, -1.0, -1.0, -1.0)
    vao.render(getattr(mgl, mode))
    return fbo.read(components=4, dtype="f4")
