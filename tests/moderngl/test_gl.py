"""softgl.gl: PyOpenGL's C-style calls; the lecture's cube-map program against llvmpipe."""
import ctypes
import importlib.util
import os
import sys
from pathlib import Path

import numpy as np
import pytest

import softgl.gl as sgl
from softgl.testing.llvmpipe_frame import psnr

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "lecture_cube_map.py"


def _lecture():
    spec = importlib.util.spec_from_file_location("lecture_cube_map", EXAMPLE)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_lecture_matches_llvmpipe(gl):
    os.environ.setdefault("PYOPENGL_PLATFORM", "egl")
    if "OpenGL" not in sys.modules and importlib.util.find_spec("OpenGL") is None:
        pytest.skip("PyOpenGL is not installed")
    from OpenGL import GL

    lecture, (w, h) = _lecture(), (240, 160)
    fbo = gl.simple_framebuffer((w, h))
    fbo.use()
    try:
        expected = lecture.render(GL, w, h)
    finally:
        GL.glDisable(GL.GL_DEPTH_TEST)
        GL.glDepthFunc(GL.GL_LESS)
        GL.glBindVertexArray(0)
        GL.glUseProgram(0)
        fbo.release()
    sgl.create_context(w, h)
    got = lecture.render(sgl, w, h)
    a, b = (np.frombuffer(x, np.uint8).reshape(h, w, 4) for x in (expected, got))
    assert psnr(a / 255.0, b / 255.0) >= 40.0
    assert np.mean(np.abs(a.astype(int) - b) > 8) < 0.002


def test_errors_are_flags_unless_debug():
    sgl.create_context(4, 4)
    assert sgl.glGetError() == sgl.GL_NO_ERROR
    sgl.glEnable(0x1234)
    sgl.glBindTexture(sgl.GL_TEXTURE_2D, 999)
    assert sgl.glGetError() == sgl.GL_INVALID_ENUM          # the first error is kept
    assert sgl.glGetError() == sgl.GL_NO_ERROR
    sgl.create_context(4, 4, debug=True)
    with pytest.raises(sgl.GLError, match="glBindTexture: GL_INVALID_VALUE"):
        sgl.glBindTexture(sgl.GL_TEXTURE_2D, 999)


def test_lecture_typos_are_named():
    with pytest.raises(AttributeError, match="did you mean GL_TEXTURE_WRAP_S"):
        sgl.GL_TEXTURE_MAP_WRAP_S
    sgl.create_context(4, 4)
    shader = sgl.glCreateShader(sgl.GL_FRAGMENT_SHADER)
    sgl.glShaderSource(shader, "#version 330\nuniform samplerCube uCubeTex;\nout vec4 c;\n"
                               "void main() {\n    vec4 dir = vec4(1.0);\n    c = texture(uCubeTex, dir);\n}\n")
    sgl.glCompileShader(shader)
    assert sgl.glGetShaderiv(shader, sgl.GL_COMPILE_STATUS) == sgl.GL_FALSE
    assert sgl.glGetShaderInfoLog(shader).decode().startswith("fragment 6:")


def test_cube_faces_and_parameters_reach_the_sampler():
    sgl.create_context(2, 2)
    tex = sgl.glGenTextures(1)
    sgl.glBindTexture(sgl.GL_TEXTURE_CUBE_MAP, tex)
    for k in range(6):
        sgl.glTexImage2D(sgl.GL_TEXTURE_CUBE_MAP_POSITIVE_X + k, 0, sgl.GL_RGBA8, 2, 2, 0, sgl.GL_RGBA,
                         sgl.GL_UNSIGNED_BYTE, np.full((2, 2, 4), 40 * k, np.uint8))
    sgl.glTexParameteri(sgl.GL_TEXTURE_CUBE_MAP, sgl.GL_TEXTURE_WRAP_S, sgl.GL_MIRRORED_REPEAT)
    sgl.glTexParameterf(sgl.GL_TEXTURE_CUBE_MAP, sgl.GL_TEXTURE_MAX_ANISOTROPY, 4.0)
    obj = sgl._current.textures[tex]
    assert obj.texture.image[5, 0, 0, 0] == 200
    s = obj.texture.sg_sampler(True, True, obj.texture._max_level)
    assert s.wrap_s == sgl.GL_MIRRORED_REPEAT and s.max_anisotropy == 4.0
    assert s.min_filter == sgl.GL_NEAREST_MIPMAP_LINEAR                # GL's default
    assert sgl.glGetError() == sgl.GL_NO_ERROR


def _program(vertex, fragment):
    prog = sgl.glCreateProgram()
    for kind, src in ((sgl.GL_VERTEX_SHADER, vertex), (sgl.GL_FRAGMENT_SHADER, fragment)):
        sh = sgl.glCreateShader(kind)
        sgl.glShaderSource(sh, src)
        sgl.glCompileShader(sh)
        sgl.glAttachShader(prog, sh)
    sgl.glLinkProgram(prog)
    assert sgl.glGetProgramiv(prog, sgl.GL_LINK_STATUS), sgl.glGetProgramInfoLog(prog)
    return prog


def test_uniform_array_elements_and_draw_arrays():
    sgl.create_context(8, 8)
    prog = _program("#version 330\nlayout(location = 0) in vec2 p;\nvoid main() { gl_Position = vec4(p, 0, 1); }",
                    "#version 330\nuniform vec3 colors[3];\nout vec4 c;\nvoid main() { c = vec4(colors[2], 1); }")
    sgl.glUseProgram(prog)
    sgl.glUniform3f(sgl.glGetUniformLocation(prog, "colors[2]"), 0.0, 1.0, 0.0)
    vao = sgl.glGenVertexArrays(1)
    sgl.glBindVertexArray(vao)
    buf = sgl.glGenBuffers(1)
    sgl.glBindBuffer(sgl.GL_ARRAY_BUFFER, buf)
    data = np.array([-1, -1, 3, -1, -1, 3], np.float32)
    sgl.glBufferData(sgl.GL_ARRAY_BUFFER, data.nbytes, data, sgl.GL_STATIC_DRAW)
    sgl.glEnableVertexAttribArray(0)
    sgl.glVertexAttribPointer(0, 2, sgl.GL_FLOAT, sgl.GL_FALSE, 0, None)
    sgl.glDrawArrays(sgl.GL_TRIANGLES, 0, 3)
    assert sgl.glReadPixels(3, 3, 1, 1, sgl.GL_RGBA, sgl.GL_UNSIGNED_BYTE) == bytes([0, 255, 0, 255])
    assert sgl.glGetError() == sgl.GL_NO_ERROR
    sgl.glDrawArrays(sgl.GL_POINTS, 0, 3)
    assert sgl.glGetError() == sgl.GL_NO_ERROR
    with pytest.raises(NotImplementedError, match="LINES_ADJACENCY"):
        sgl.glDrawArrays(0x000A, 0, 3)


def test_sub_images_and_deletes():
    sgl.create_context(2, 2)
    tex = sgl.glGenTextures(1)
    sgl.glBindTexture(sgl.GL_TEXTURE_2D, tex)
    sgl.glPixelStorei(sgl.GL_UNPACK_ALIGNMENT, 1)
    sgl.glTexImage2D(sgl.GL_TEXTURE_2D, 0, sgl.GL_RGB, 3, 2, 0, sgl.GL_RGB, sgl.GL_UNSIGNED_BYTE, bytes(18))
    sgl.glTexSubImage2D(sgl.GL_TEXTURE_2D, 0, 1, 1, 2, 1, sgl.GL_RGB, sgl.GL_UNSIGNED_BYTE, bytes(range(1, 7)))
    assert sgl._current.textures[tex].texture.read() == bytes(12) + bytes(range(1, 7))
    sgl.glTexSubImage2D(sgl.GL_TEXTURE_2D, 0, 2, 1, 2, 1, sgl.GL_RGB, sgl.GL_UNSIGNED_BYTE, bytes(6))
    assert sgl.glGetError() == sgl.GL_INVALID_VALUE
    sgl.glDeleteTextures([tex])
    assert tex not in sgl._current.textures and sgl.glIsEnabled(sgl.GL_DEPTH_TEST) == 0


def test_pipeline_state_calls_reach_the_draw(gl):
    """glBlendFuncSeparate / glBlendEquationSeparate / glBlendColor, glPolygonOffset with
    GL_POLYGON_OFFSET_FILL, glDepthRange with GL_DEPTH_CLAMP, glProvokingVertex and
    GL_PRIMITIVE_RESTART_FIXED_INDEX through softgl.gl give llvmpipe's pixels."""
    import moderngl

    from tests.moderngl.pipeline_scripts import gl_function
    u, f, d = ctypes.c_uint, ctypes.c_float, ctypes.c_double
    names = {"glBlendFuncSeparate": (u, u, u, u), "glBlendEquationSeparate": (u, u),
             "glBlendColor": (f, f, f, f), "glPolygonOffset": (f, f), "glDepthRange": (d, d),
             "glProvokingVertex": (u,), "glEnable": (u,), "glDisable": (u,)}
    calls = [("glEnable", 0x0BE2), ("glBlendFuncSeparate", 0x8001, 0x0304, 0x0300, 0x0001),
             ("glBlendEquationSeparate", 0x800B, 0x8008), ("glBlendColor", 0.25, 0.5, 0.75, 0.5),
             ("glEnable", 0x8037), ("glPolygonOffset", 1.0, 30.0), ("glEnable", 0x864F),
             ("glDepthRange", 0.2, 0.7), ("glProvokingVertex", 0x8E4D), ("glEnable", 0x0B71)]
    vs = "#version 330\nin vec4 p; in vec4 c; flat out vec4 v; void main() { v = c; gl_Position = p; }"
    fs = "#version 330\nflat in vec4 v; out vec4 o; void main() { o = v; }"
    rng = np.random.default_rng(2)
    data = np.concatenate([rng.uniform(-1, 1, (9, 2)), rng.uniform(-1.5, 1.5, (9, 1)), np.ones((9, 1)),
                           rng.integers(0, 256, (9, 4)) / 255], 1).astype(np.float32)
    fbo = gl.framebuffer(color_attachments=[gl.texture((16, 16), 4)], depth_attachment=gl.depth_renderbuffer((16, 16)))
    fbo.use()
    fbo.clear(0.5, 0.25, 0.75, 1.0, depth=1.0)
    prog = gl.program(vertex_shader=vs, fragment_shader=fs)
    vao = gl.vertex_array(prog, [(gl.buffer(data.tobytes()), "4f 4f", "p", "c")])
    for name, *args in calls:
        gl_function(name, *names[name])(*args)
    vao.render(moderngl.TRIANGLE_STRIP)
    expected = np.frombuffer(fbo.read(components=4), np.uint8)
    for name, *args in calls[::-1]:                 # GL's initial state back for the other tests
        if name == "glEnable":
            gl_function("glDisable", u)(*args)
    for name, *args in [("glDepthRange", 0.0, 1.0), ("glProvokingVertex", 0x8E4E), ("glPolygonOffset", 0.0, 0.0),
                        ("glBlendFuncSeparate", 1, 0, 1, 0), ("glBlendEquationSeparate", 0x8006, 0x8006),
                        ("glBlendColor", 0.0, 0.0, 0.0, 0.0)]:
        gl_function(name, *names[name])(*args)
    gl.enable_only(moderngl.NOTHING)

    sgl.create_context(16, 16)
    prog = _program(vs, fs)
    sgl.glUseProgram(prog)
    sgl.glClearColor(0.5, 0.25, 0.75, 1.0)
    sgl.glClear(sgl.GL_COLOR_BUFFER_BIT | sgl.GL_DEPTH_BUFFER_BIT)
    sgl.glBindVertexArray(sgl.glGenVertexArrays(1))
    sgl.glBindBuffer(sgl.GL_ARRAY_BUFFER, sgl.glGenBuffers(1))
    sgl.glBufferData(sgl.GL_ARRAY_BUFFER, data.nbytes, data, sgl.GL_STATIC_DRAW)
    for index, name in enumerate(("p", "c")):
        loc = sgl.glGetAttribLocation(prog, name)
        sgl.glEnableVertexAttribArray(loc)
        sgl.glVertexAttribPointer(loc, 4, sgl.GL_FLOAT, sgl.GL_FALSE, 32, ctypes.c_void_p(16 * index))
    for name, *args in calls:
        getattr(sgl, name)(*args)
    sgl.glDrawArrays(sgl.GL_TRIANGLE_STRIP, 0, 9)
    assert sgl.glGetError() == sgl.GL_NO_ERROR
    got = np.frombuffer(sgl.glReadPixels(0, 0, 16, 16, sgl.GL_RGBA, sgl.GL_UNSIGNED_BYTE), np.uint8)
    diff = np.abs(got.astype(int) - expected.astype(int)).reshape(-1, 4).max(axis=1)
    drawn = (expected.reshape(-1, 4) != np.array([128, 64, 191, 255])).any(axis=1)
    assert drawn.mean() > 0.25
    # measured: 84 % identical, the rest 1/255 off (llvmpipe blends unorm8 in fixed point)
    assert (diff <= 1).all() and (diff == 0).mean() >= 0.75, (diff > 0).mean()
