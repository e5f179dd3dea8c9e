"""The stencil test against llvmpipe (GL calls moderngl does not wrap, through ctypes), and
its two paths against each other.

Random triangles of both facings draw with random glStencilFuncSeparate /
glStencilOpSeparate / glStencilMaskSeparate state over a random stencil buffer, the depth
test on: stencil values and colours (flat, exact multiples of 1/255; back faces show
them swizzled) are identical but for
at most 3 pixels (measured: 6 of 8 scenes exact, the others 1-2 pixels, coverage ties of
random slivers as in test_llvmpipe.py).
"""
import ctypes

import numpy as np
import pytest

import softgl as sg
from softgl.raster.stencil import OPS
from tests.moderngl.pipeline_scripts import FLAT_FS as FS
from tests.moderngl.pipeline_scripts import FLAT_VS as VS
from tests.moderngl.pipeline_scripts import gl_function

FUNCS = ("never", "less", "equal", "lequal", "greater", "notequal", "gequal", "always")
W, H = 40, 32


def _scene(seed):
    rng = np.random.default_rng(seed)
    n = 3 * 16
    pos = np.concatenate([rng.uniform(-1.2, 1.2, (n, 2)), rng.uniform(-0.9, 0.9, (n, 1)), np.ones((n, 1))], 1)
    color = rng.integers(0, 256, (n, 4)) / 255.0
    stencil = rng.integers(0, 256, (H, W)).astype(np.uint8)
    stencil[rng.random((H, W)) < 0.5] = rng.choice([0, 255, 7])
    faces = []
    for _ in range(2):
        faces.append((FUNCS[rng.integers(8)], int(rng.choice([0, 7, 255, rng.integers(256)])),
                      int(rng.choice([0xFF, 0x0F, rng.integers(256)])),
                      tuple(list(OPS)[i] for i in rng.integers(0, len(OPS), 3)),
                      int(rng.choice([0xFF, 0xF0, rng.integers(256)]))))
    return pos.astype(np.float32), color.astype(np.float32), stencil, faces


def _gl():
    """The GL calls the stencil setup needs (moderngl wraps none of them)."""
    u, i = ctypes.c_uint, ctypes.c_int
    calls = dict(gen=("glGenRenderbuffers", i, ctypes.POINTER(u)), bind=("glBindRenderbuffer", u, u),
                 storage=("glRenderbufferStorage", u, u, i, i),
                 attach=("glFramebufferRenderbuffer", u, u, u, u),
                 enable=("glEnable", u), disable=("glDisable", u),
                 func=("glStencilFuncSeparate", u, u, i, u), op=("glStencilOpSeparate", u, u, u, u),
                 mask=("glStencilMaskSeparate", u, u),
                 read=("glReadPixels", i, i, i, i, u, u, ctypes.c_void_p),
                 clear_depth=("glClearDepth", ctypes.c_double), clear=("glClear", u),
                 color_mask=("glColorMask", u, u, u, u), depth_mask=("glDepthMask", u))
    return {k: gl_function(*v) for k, v in calls.items()}


def _llvmpipe(gl, seed):
    import moderngl

    pos, color, stencil, faces = _scene(seed)
    c = _gl()
    prog = gl.program(vertex_shader=VS, fragment_shader=FS)
    data = np.concatenate([pos, color], 1)
    vao = gl.vertex_array(prog, [(gl.buffer(data.tobytes()), "4f 4f", "in_pos", "in_color")])
    fbo = gl.framebuffer(color_attachments=[gl.texture((W, H), 4)])
    rb = ctypes.c_uint()
    c["gen"](1, ctypes.byref(rb))
    c["bind"](0x8D41, rb.value)
    c["storage"](0x8D41, 0x88F0, W, H)                        # GL_DEPTH24_STENCIL8
    fbo.use()
    c["attach"](0x8D40, 0x821A, 0x8D41, rb.value)             # GL_DEPTH_STENCIL_ATTACHMENT
    fbo.clear(0.0, 0.0, 0.0, 1.0)
    c["depth_mask"](1)                        # moderngl handles only the depth attachments it made
    c["clear_depth"](1.0)
    c["clear"](0x0100)
    c["enable"](0x0B90)                                       # GL_STENCIL_TEST
    _write_stencil(gl, c, stencil, fbo)
    gl.enable_only(moderngl.DEPTH_TEST)
    for face, (func, ref, mask, ops, wmask) in zip((0x0404, 0x0405), faces):
        c["func"](face, 0x0200 + FUNCS.index(func), ref, mask)
        c["op"](face, *ops)
        c["mask"](face, wmask)
    vao.render(moderngl.TRIANGLES)
    out = np.zeros((H, W), np.uint8)
    c["read"](0, 0, W, H, 0x1901, 0x1401, out.ctypes.data)    # GL_STENCIL_INDEX
    c["disable"](0x0B90)
    gl.enable_only(moderngl.NOTHING)
    colour = np.frombuffer(fbo.read(components=4), np.uint8).reshape(H, W, 4)
    return colour, out


def _write_stencil(gl, c, stencil, fbo):
    """Load ``stencil`` into the bound stencil buffer: a full-screen REPLACE pass of 0,
    then one per bit, each writing only its bit where the texel has it."""
    import moderngl
    prog = gl.program(vertex_shader="#version 330\nin vec2 p; void main() { gl_Position = vec4(p, 0, 1); }",
                      fragment_shader="#version 330\nuniform sampler2D s; uniform int bit; out vec4 c;\n"
                                      "void main() { int v = int(texelFetch(s, ivec2(gl_FragCoord.xy), 0).r * 255.0 + 0.5);"
                                      " if (bit >= 0 && (v & (1 << bit)) == 0) discard; c = vec4(0); }")
    quad = np.array([-1, -1, 3, -1, -1, 3], np.float32)
    vao = gl.vertex_array(prog, [(gl.buffer(quad.tobytes()), "2f", "p")])
    tex = gl.texture((W, H), 1, stencil.tobytes())
    tex.filter = (moderngl.NEAREST, moderngl.NEAREST)
    tex.use(0)
    prog["s"].value = 0
    gl.enable_only(moderngl.NOTHING)
    c["color_mask"](0, 0, 0, 0)
    c["op"](0x0408, 0x1E00, 0x1E00, 0x1E01)                    # REPLACE where drawn
    for bit in range(-1, 8):
        prog["bit"].value = bit
        c["func"](0x0408, 0x0207, 0 if bit < 0 else 0xFF, 0xFF)  # ALWAYS
        c["mask"](0x0408, 0xFF if bit < 0 else 1 << bit)
        vao.render(moderngl.TRIANGLES)
    c["color_mask"](1, 1, 1, 1)


def _softgl(seed, backend="numba"):
    pos, color, stencil, faces = _scene(seed)
    fb = sg.Framebuffer(W, H, color_format=sg.RGBA8, depth_format=sg.DEPTH_COMPONENT24, stencil=True)
    fb.clear((0.0, 0.0, 0.0, 1.0), depth=1.0)
    fb.stencil[...] = stencil
    prog = sg.Program.from_glsl(VS, FS)
    with sg.use_backend(backend):
        sg.draw(fb, prog, {"in_pos": pos, "in_color": color}, stencil_test=True,
                stencil_func=tuple(f[:3] for f in faces), stencil_op=tuple(f[3] for f in faces),
                stencil_write_mask=tuple(f[4] for f in faces))
    return np.rint(fb.color * 255).astype(np.uint8), fb.stencil


@pytest.mark.parametrize("seed", range(8))
def test_stencil_matches_llvmpipe(gl, seed):
    colour, stencil = _llvmpipe(gl, seed)
    ours_colour, ours_stencil = _softgl(seed)
    assert np.count_nonzero(ours_stencil != stencil) <= 3
    assert np.count_nonzero((ours_colour != colour).any(-1)) <= 3
    assert (stencil != _scene(seed)[2]).any() or (colour[..., :3] == 0).all()   # the state acted


@pytest.mark.parametrize("seed", range(8))
def test_stencil_paths_agree(seed):
    fast, ref = _softgl(seed, "numba"), _softgl(seed, "numpy")
    np.testing.assert_array_equal(fast[1], ref[1])
    np.testing.assert_array_equal(fast[0], ref[0])
