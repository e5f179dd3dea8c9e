"""The lecture's cube-map program, as C-style GL calls, on softgl.gl.

Six faces are uploaded with glTexImage2D to the GL_TEXTURE_CUBE_MAP_POSITIVE_X ...
NEGATIVE_Z targets, the sampling state is set with glTexParameteri, and two spheres
are drawn in front of the sky box: the left one reflects the cube map (reflect), the
right one refracts it (refract, glass with eta = 1 / 1.5).

    python examples/lecture_cube_map.py [out.png]

``render(GL, width, height)`` takes the GL module it calls: ``softgl.gl`` here, and
PyOpenGL's ``OpenGL.GL`` on a real driver, where tests/moderngl/test_gl.py runs the very
same function on Mesa llvmpipe and compares the pictures.
"""
import ctypes
import sys

import numpy as np

from softgl.scene.mesh import uv_sphere
from softgl.scene.transforms import clip_from_view, view_from_world

VERTEX = """#version 330 core
layout(location = 0) in vec3 aPos;
uniform mat4 uModel;
uniform mat4 uViewProj;
out vec3 vNormal;
out vec3 vWorld;
void main() {
    vec4 world = uModel * vec4(aPos, 1.0);
    vWorld = world.xyz;
    vNormal = mat3(uModel) * aPos;
    gl_Position = uViewProj * world;
}
"""
FRAGMENT = """#version 330 core
in vec3 vNormal;
in vec3 vWorld;
uniform samplerCube uCubeTex;
uniform vec3 uEye;
uniform int uRefract;
out vec4 fragColor;
void main() {
    vec3 n = normalize(vNormal);
    vec3 i = normalize(vWorld - uEye);
    vec3 dir = uRefract == 1 ? refract(i, n, 1.0 / 1.5) : reflect(i, n);
    vec3 tint = uRefract == 1 ? vec3(0.85, 0.95, 1.0) : vec3(0.95, 0.9, 0.8);
    fragColor = vec4(texture(uCubeTex, dir).rgb * tint, 1.0);
}
"""
SKY_VERTEX = """#version 330 core
layout(location = 0) in vec2 aPos;
uniform mat4 uInvViewProj;
out vec3 vDir;
void main() {
    vec4 far = uInvViewProj * vec4(aPos, 1.0, 1.0);
    vDir = far.xyz / far.w;
    gl_Position = vec4(aPos, 1.0, 1.0);
}
"""
SKY_FRAGMENT = """#version 330 core
in vec3 vDir;
uniform samplerCube uCubeTex;
out vec4 fragColor;
void main() { fragColor = texture(uCubeTex, vDir); }
"""


def cube_faces(size: int = 64) -> np.ndarray:
    """Six faces (6, size, size, 3) uint8: a coloured checkerboard each, brighter upwards."""
    j, i = np.mgrid[0:size, 0:size]
    check = ((i // (size // 8) + j // (size // 8)) % 2)[..., None]
    colours = np.array([[230, 80, 60], [60, 170, 230], [250, 240, 200], [70, 60, 50],
                        [90, 200, 90], [200, 90, 200]], np.float32)
    shade = (0.55 + 0.45 * j / (size - 1))[..., None]
    faces = [c * (0.6 + 0.4 * check) * shade for c in colours]
    return np.clip(np.stack(faces), 0, 255).astype(np.uint8)


def compile_program(GL, vertex, fragment):
    program = GL.glCreateProgram()
    for kind, source in ((GL.GL_VERTEX_SHADER, vertex), (GL.GL_FRAGMENT_SHADER, fragment)):
        shader = GL.glCreateShader(kind)
        GL.glShaderSource(shader, source)
        GL.glCompileShader(shader)
        if not GL.glGetShaderiv(shader, GL.GL_COMPILE_STATUS):
            raise RuntimeError(GL.glGetShaderInfoLog(shader).decode())
        GL.glAttachShader(program, shader)
    GL.glLinkProgram(program)
    if not GL.glGetProgramiv(program, GL.GL_LINK_STATUS):
        raise RuntimeError(GL.glGetProgramInfoLog(program).decode())
    return program


def upload(GL, data: np.ndarray, target):
    buffer = GL.glGenBuffers(1)
    GL.glBindBuffer(target, buffer)
    GL.glBufferData(target, data.nbytes, data, GL.GL_STATIC_DRAW)
    return buffer


def render(GL, width: int = 480, height: int = 320) -> bytes:
    """Draw the scene into the current framebuffer (width x height) and read it back as RGBA8."""
    GL.glViewport(0, 0, width, height)
    GL.glEnable(GL.GL_TEXTURE_CUBE_MAP_SEAMLESS)

    cube = GL.glGenTextures(1)
    GL.glActiveTexture(GL.GL_TEXTURE0)
    GL.glBindTexture(GL.GL_TEXTURE_CUBE_MAP, cube)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    faces = cube_faces()
    for k in range(6):
        GL.glTexImage2D(GL.GL_TEXTURE_CUBE_MAP_POSITIVE_X + k, 0, GL.GL_RGB, faces.shape[2], faces.shape[1],
                        0, GL.GL_RGB, GL.GL_UNSIGNED_BYTE, faces[k])
    GL.glTexParameteri(GL.GL_TEXTURE_CUBE_MAP, GL.GL_TEXTURE_MIN_FILTER, GL.GL_LINEAR)
    GL.glTexParameteri(GL.GL_TEXTURE_CUBE_MAP, GL.GL_TEXTURE_MAG_FILTER, GL.GL_LINEAR)
    GL.glTexParameteri(GL.GL_TEXTURE_CUBE_MAP, GL.GL_TEXTURE_WRAP_S, GL.GL_CLAMP_TO_EDGE)
    GL.glTexParameteri(GL.GL_TEXTURE_CUBE_MAP, GL.GL_TEXTURE_WRAP_T, GL.GL_CLAMP_TO_EDGE)
    GL.glTexParameteri(GL.GL_TEXTURE_CUBE_MAP, GL.GL_TEXTURE_WRAP_R, GL.GL_CLAMP_TO_EDGE)

    eye = np.array([0.0, 0.6, 4.2])
    view_proj = clip_from_view(50, width / height, 0.1, 50) @ view_from_world(eye, (0.0, 0.0, 0.0))

    vao = GL.glGenVertexArrays(1)
    GL.glBindVertexArray(vao)
    ball = uv_sphere(1.0, 32, 48)
    pos, idx = ball.positions, ball.indices.astype(np.uint32).reshape(-1)
    upload(GL, pos, GL.GL_ARRAY_BUFFER)
    GL.glEnableVertexAttribArray(0)
    GL.glVertexAttribPointer(0, 3, GL.GL_FLOAT, GL.GL_FALSE, 12, ctypes.c_void_p(0))
    upload(GL, idx, GL.GL_ELEMENT_ARRAY_BUFFER)

    sky_vao = GL.glGenVertexArrays(1)
    GL.glBindVertexArray(sky_vao)
    upload(GL, np.array([-1, -1, 1, -1, -1, 1, 1, 1], np.float32), GL.GL_ARRAY_BUFFER)
    GL.glEnableVertexAttribArray(0)
    GL.glVertexAttribPointer(0, 2, GL.GL_FLOAT, GL.GL_FALSE, 0, None)

    GL.glClearColor(0.0, 0.0, 0.0, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glDepthFunc(GL.GL_LEQUAL)

    objects = compile_program(GL, VERTEX, FRAGMENT)
    GL.glUseProgram(objects)
    GL.glUniform1i(GL.glGetUniformLocation(objects, "uCubeTex"), 0)
    GL.glUniform3f(GL.glGetUniformLocation(objects, "uEye"), *eye)
    GL.glUniformMatrix4fv(GL.glGetUniformLocation(objects, "uViewProj"), 1, GL.GL_TRUE,
                          view_proj.astype(np.float32))
    GL.glBindVertexArray(vao)
    for x, refracts in ((-1.15, 0), (1.15, 1)):
        model = np.eye(4, dtype=np.float32)
        model[0, 3] = x
        GL.glUniformMatrix4fv(GL.glGetUniformLocation(objects, "uModel"), 1, GL.GL_TRUE, model)
        GL.glUniform1i(GL.glGetUniformLocation(objects, "uRefract"), refracts)
        GL.glDrawElements(GL.GL_TRIANGLES, len(idx), GL.GL_UNSIGNED_INT, None)

    sky = compile_program(GL, SKY_VERTEX, SKY_FRAGMENT)
    GL.glUseProgram(sky)
    GL.glUniform1i(GL.glGetUniformLocation(sky, "uCubeTex"), 0)
    GL.glUniformMatrix4fv(GL.glGetUniformLocation(sky, "uInvViewProj"), 1, GL.GL_TRUE,
                          np.linalg.inv(view_proj).astype(np.float32))
    GL.glBindVertexArray(sky_vao)
    GL.glDrawArrays(GL.GL_TRIANGLE_STRIP, 0, 4)

    GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
    pixels = GL.glReadPixels(0, 0, width, height, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
    assert GL.glGetError() == GL.GL_NO_ERROR
    return bytes(pixels)


def main(argv) -> int:
    import time

    import softgl.gl as GL
    from softgl.io import write_image

    out = argv[1] if len(argv) > 1 else "lecture_cube_map.png"
    width, height = 480, 320
    GL.create_context(width, height)
    start = time.perf_counter()
    rgba = np.frombuffer(render(GL, width, height), np.uint8).reshape(height, width, 4)
    write_image(out, rgba)              # flips: GL rows start at the bottom, image files at the top
    print(f"wrote {out} ({width}x{height}) in {time.perf_counter() - start:.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
