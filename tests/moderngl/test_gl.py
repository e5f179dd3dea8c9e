"""softgl.gl: PyOpenGL's C-style calls; the lecture's cube-map program against llvmpipe."""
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
