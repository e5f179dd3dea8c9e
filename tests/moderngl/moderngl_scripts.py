"""moderngl scripts written once, run on real moderngl (llvmpipe) and on softgl.moderngl.

Each takes the module and a context (``mgl``, ``ctx``) and returns the bytes it read back.
"""
import numpy as np

from softgl.scene.mesh import uv_sphere
from softgl.scene.transforms import clip_from_view, view_from_world

QUAD_VS = """#version 330
in vec2 in_pos;
in vec2 in_uv;
out vec2 v_uv;
void main() { v_uv = in_uv; gl_Position = vec4(in_pos, 0.0, 1.0); }
"""
QUAD_FS = """#version 330
uniform sampler2D tex;
uniform vec4 tint;
in vec2 v_uv;
out vec4 color;
void main() { color = texture(tex, v_uv) * tint; }
"""


def textured_quad(mgl, ctx):
    """A NEAREST-filtered RGB texture on a triangle-strip quad, rotated by a uniform matrix."""
    rng = np.random.default_rng(1)
    tex = ctx.texture((7, 5), 3, rng.integers(0, 256, (5, 7, 3), dtype=np.uint8).tobytes())
    tex.filter = (mgl.NEAREST, mgl.NEAREST)
    tex.repeat_x = False
    prog = ctx.program(vertex_shader=QUAD_VS, fragment_shader=QUAD_FS)
    prog["tint"].value = (1.0, 0.5, 1.0, 1.0)
    quad = np.array([-0.9, -0.8, -0.2, -0.1, 0.8, -0.9, 1.3, 0.0,
                     -0.7, 0.9, -0.1, 1.2, 0.9, 0.8, 1.1, 1.1], np.float32)
    vao = ctx.vertex_array(prog, [(ctx.buffer(quad.tobytes()), "2f 2f", "in_pos", "in_uv")])
    fbo = ctx.framebuffer(color_attachments=[ctx.texture((64, 48), 4)])
    fbo.use()
    fbo.clear(0.1, 0.2, 0.3, 1.0)
    tex.use(3)
    prog["tex"].value = 3
    vao.render(mgl.TRIANGLE_STRIP)
    return fbo.read(components=4) + fbo.color_attachments[0].read() + fbo.read((5, 7, 13, 9), 3)


MESH_VS = """#version 330
uniform mat4 mvp;
in vec3 in_pos;
in vec4 in_color;
out vec4 v_color;
void main() { v_color = in_color; gl_Position = mvp * vec4(in_pos, 1.0); }
"""
MESH_FS = """#version 330
in vec4 v_color;
out vec4 color;
void main() { color = v_color; }
"""


def depth_and_culling(mgl, ctx):
    """Indexed triangles (2-byte indices), normalized byte colours "4f1", padding "x4",
    depth test, back-face culling, a viewport and a scissor box, a triangle fan."""
    pos = np.array([[-1, -1, 0.5], [1, -1, -0.5], [0, 1, 0.0], [-1, 1, 0.2], [1, 1, 0.2],
                    [0, -1, 0.9]], np.float32)
    col = np.array([[255, 0, 0, 255], [0, 255, 0, 255], [0, 0, 255, 255], [255, 255, 0, 255],
                    [0, 255, 255, 255], [255, 0, 255, 255]], np.uint8)
    rec = np.zeros(6, [("p", np.float32, 3), ("pad", np.float32), ("c", np.uint8, 4)])
    rec["p"], rec["c"] = pos, col
    idx = np.array([0, 1, 2, 3, 5, 4, 2, 1, 0], np.uint16)   # the last one faces away
    prog = ctx.program(vertex_shader=MESH_VS, fragment_shader=MESH_FS)
    prog["mvp"].write(np.diag([0.9, 0.9, 1.0, 1.0]).astype(np.float32).T.tobytes())
    vao = ctx.vertex_array(prog, [(ctx.buffer(rec.tobytes()), "3f x4 4f1", "in_pos", "in_color")],
                           index_buffer=ctx.buffer(idx.tobytes()), index_element_size=2)
    fbo = ctx.simple_framebuffer((40, 32))
    fbo.use()
    fbo.clear(0.0, 0.0, 0.0, 1.0)
    ctx.enable(mgl.DEPTH_TEST | mgl.CULL_FACE)
    vao.render()
    ctx.viewport = (20, 16, 20, 16)
    ctx.scissor = (22, 16, 14, 12)
    fan = np.array([0, 0, 0.8, 0.0, 0.0, 0.8, -0.8, 0.0, 0.0, -0.8, 0.8, 0.0], np.float32)
    prog2 = ctx.program(vertex_shader=MESH_VS.replace("in vec4 in_color", "vec4 in_color = vec4(1.0)"),
                        fragment_shader=MESH_FS)
    prog2["mvp"].value = tuple(np.eye(4).reshape(-1))
    vao2 = ctx.vertex_array(prog2, [(ctx.buffer(fan.tobytes()), "2f", "in_pos")])
    ctx.disable(mgl.DEPTH_TEST)
    vao2.render(mgl.TRIANGLE_FAN)
    ctx.scissor = None
    ctx.viewport = (0, 0, 40, 32)
    ctx.disable(mgl.CULL_FACE)
    ctx.enable(mgl.DEPTH_TEST)
    fbo.color_mask, fbo.depth_mask = (False, True, True, False), False
    prog["mvp"].write(np.diag([-0.7, 0.8, 0.5, 1.0]).astype(np.float32).tobytes())
    vao.render(vertices=6)              # moderngl applies depth_mask now, color_mask at use()
    fbo.use()
    prog["mvp"].write(np.diag([0.5, -0.6, 0.4, 1.0]).astype(np.float32).tobytes())
    vao.render(vertices=6)
    fbo.color_mask, fbo.depth_mask = (True, True, True, True), True
    fbo.use()
    ctx.disable(mgl.DEPTH_TEST)
    return fbo.read(components=4) + fbo.read(components=1, attachment=-1, dtype="f4")


INSTANCE_VS = """#version 330
in vec2 in_pos;
in vec2 in_offset;
in vec3 in_color;
out vec3 v_color;
void main() {
    v_color = in_color * (0.5 + 0.1 * float(gl_InstanceID));
    gl_Position = vec4(in_pos * 0.2 + in_offset, 0.0, 1.0);
}
"""
INSTANCE_FS = """#version 330
in vec3 v_color;
out vec4 color;
void main() { color = vec4(v_color, 0.5); }
"""


def instanced_quads(mgl, ctx):
    """Five instanced quads, per-instance offsets "2f/i" and colours "3f1 x/i", alpha-blended."""
    quad = np.array([-1, -1, 1, -1, -1, 1, 1, 1], np.float32)
    offsets = np.array([[-0.6, -0.6], [-0.3, -0.2], [0.0, 0.1], [0.3, 0.4], [0.6, 0.6]], np.float32)
    colors = np.array([[255, 0, 0, 0], [0, 255, 0, 0], [0, 0, 255, 0], [255, 255, 0, 0],
                       [255, 0, 255, 0]], np.uint8)
    prog = ctx.program(vertex_shader=INSTANCE_VS, fragment_shader=INSTANCE_FS)
    vao = ctx.vertex_array(prog, [(ctx.buffer(quad.tobytes()), "2f", "in_pos"),
                                  (ctx.buffer(offsets.tobytes()), "2f/i", "in_offset"),
                                  (ctx.buffer(colors.tobytes()), "3f1 x/i", "in_color")],
                           index_buffer=ctx.buffer(np.array([0, 1, 2, 2, 1, 3], np.int32).tobytes()))
    fbo = ctx.simple_framebuffer((48, 48))
    fbo.use()
    fbo.clear(0.2, 0.2, 0.2, 1.0)
    ctx.enable(mgl.BLEND)
    ctx.blend_func = mgl.DEFAULT_BLENDING
    vao.render(instances=5)
    ctx.disable(mgl.BLEND)
    return fbo.read(components=4)


TRANSFORM_VS = """#version 330
uniform float scale;
uniform int step;
in vec3 in_value;
in int in_index;
out vec2 out_pair;
out int out_id;
void main() {
    out_pair = vec2(in_value.x + in_value.y, in_value.z * scale);
    out_id = in_index * step + gl_VertexID;
}
"""


def transform_feedback(mgl, ctx):
    """The vertex stage only: two varyings (vec2, int) interleaved into a buffer."""
    rng = np.random.default_rng(5)
    values = rng.uniform(-10, 10, (37, 3)).astype(np.float32)
    index = np.arange(37, dtype=np.int32)[::-1].copy()
    prog = ctx.program(vertex_shader=TRANSFORM_VS, varyings=["out_pair", "out_id"])
    prog["scale"].value = 0.25
    prog["step"].value = 3
    vao = ctx.vertex_array(prog, [(ctx.buffer(values.tobytes()), "3f", "in_value"),
                                  (ctx.buffer(index.tobytes()), "i", "in_index")])
    out = ctx.buffer(reserve=37 * 12)
    vao.transform(out, vertices=37)
    return out.read()


SKY_VS = """#version 330
uniform mat4 inv_view_proj;
in vec2 in_pos;
out vec3 v_dir;
void main() {
    vec4 far = inv_view_proj * vec4(in_pos, 1.0, 1.0);
    v_dir = far.xyz / far.w;
    gl_Position = vec4(in_pos, 0.999, 1.0);
}
"""
SKY_FS = """#version 330
uniform samplerCube sky;
in vec3 v_dir;
out vec4 color;
void main() { color = texture(sky, v_dir); }
"""
SPHERE_VS = """#version 330
uniform mat4 view_proj;
in vec3 in_pos;
out vec3 v_normal;
out vec3 v_pos;
void main() { v_normal = in_pos; v_pos = in_pos; gl_Position = view_proj * vec4(in_pos, 1.0); }
"""
SPHERE_FS = """#version 330
uniform samplerCube sky;
uniform vec3 eye;
in vec3 v_normal;
in vec3 v_pos;
out vec4 color;
void main() {
    vec3 n = normalize(v_normal);
    vec3 r = reflect(normalize(v_pos - eye), n);
    color = vec4(texture(sky, r).rgb * 0.9, 1.0);
}
"""


def cube_faces(size=32):
    """Six smooth, distinct RGB faces (6, size, size, 3) uint8."""
    y, x = np.mgrid[0:size, 0:size] / (size - 1)
    faces = []
    for i in range(6):
        r = 0.5 + 0.5 * np.sin(3 * x + i)
        g = 0.5 + 0.5 * np.cos(2 * y + 0.7 * i)
        b = (i + 1) / 7 + 0.1 * np.sin(5 * (x + y))
        faces.append(np.stack([r, g, b], -1))
    return np.round(np.clip(np.stack(faces), 0, 1) * 255).astype(np.uint8)


def skybox_reflection(mgl, ctx):
    """A LINEAR, mipmapped cube-map skybox and a reflective sphere, depth-tested."""
    sky = ctx.texture_cube((32, 32), 3, cube_faces().tobytes())
    sky.build_mipmaps()
    sky.filter = (mgl.LINEAR, mgl.LINEAR)
    eye = np.array([0.3, 0.8, 3.2])
    view_proj = clip_from_view(55, 1.25, 0.1, 20) @ view_from_world(eye, (0.0, 0.0, 0.0))
    sky_prog = ctx.program(vertex_shader=SKY_VS, fragment_shader=SKY_FS)
    sky_prog["inv_view_proj"].write(np.linalg.inv(view_proj).T.astype(np.float32).tobytes())
    sphere_prog = ctx.program(vertex_shader=SPHERE_VS, fragment_shader=SPHERE_FS)
    sphere_prog["view_proj"].write(view_proj.T.astype(np.float32).tobytes())
    sphere_prog["eye"].value = tuple(eye)
    quad = ctx.vertex_array(sky_prog, [(ctx.buffer(np.array([-1, -1, 1, -1, -1, 1, 1, 1], np.float32).tobytes()),
                                        "2f", "in_pos")])
    mesh = uv_sphere(1.0, 24, 32)
    pos, idx = mesh.positions, mesh.indices.astype(np.uint32).reshape(-1)
    ball = ctx.vertex_array(sphere_prog, [(ctx.buffer(pos.tobytes()), "3f", "in_pos")],
                            index_buffer=ctx.buffer(idx.tobytes()))
    fbo = ctx.framebuffer([ctx.renderbuffer((80, 64))], ctx.depth_renderbuffer((80, 64)))
    fbo.use()
    fbo.clear(depth=1.0)
    ctx.enable(mgl.DEPTH_TEST)
    sky.use(0)
    ball.render()
    ctx.depth_func = "<="
    quad.render(mgl.TRIANGLE_STRIP)
    ctx.depth_func = "<"
    ctx.disable(mgl.DEPTH_TEST)
    return fbo.read(components=3)


def state_round_trips(mgl, ctx):
    """Bytes as moderngl lays them out: uniform values, buffer writes, texture alignment,
    float reads of a float texture."""
    prog = ctx.program(vertex_shader=MESH_VS, fragment_shader=MESH_FS)
    prog["mvp"].value = tuple(float(i) for i in range(16))
    buf = ctx.buffer(reserve=16)
    buf.write(b"abcd", offset=6)
    tex = ctx.texture((3, 2), 3, bytes(range(24)), alignment=4)
    ftex = ctx.texture((2, 2), 2, np.arange(8, dtype=np.float32).tobytes(), dtype="f4")
    fbo = ctx.framebuffer([ftex])
    return np.array(prog["mvp"].value, np.float32).tobytes() + prog["mvp"].read() + buf.read() \
        + tex.read() + fbo.read(components=2, dtype="f4") \
        + fbo.read(components=4, dtype="f1")


FULLSCREEN_VS = """#version 330
out vec2 v_uv;
void main() {
    vec2 p = vec2(float((gl_VertexID & 1) * 4 - 1), float((gl_VertexID & 2) * 2 - 1));
    v_uv = p * 0.5 + 0.5;
    gl_Position = vec4(p, 0.0, 1.0);
}
"""
SHOW_FS = """#version 330
uniform sampler2D picture;
uniform sampler2D depth;
uniform float lod;
in vec2 v_uv;
out vec4 color;
void main() {
    color = vec4(textureLod(picture, v_uv, lod).rgb, 1.0) + vec4(0.0, 0.0, texture(depth, v_uv).r * 0.25, 0.0);
}
"""


def render_to_texture(mgl, ctx):
    """Render into a texture with a depth texture, then show both through a buffer-less
    fullscreen triangle (gl_VertexID): mipmaps of the rendered texture, a sampler object
    with a border colour, the depth texture read with compare_func ''."""
    picture = ctx.texture((32, 32), 4)
    depth = ctx.depth_texture((32, 32))
    offscreen = ctx.framebuffer([picture], depth)
    offscreen.use()
    offscreen.clear(0.3, 0.1, 0.0, 1.0)
    ctx.enable(mgl.DEPTH_TEST)
    depth_and_culling_scene(mgl, ctx)
    ctx.disable(mgl.DEPTH_TEST)
    picture.build_mipmaps()
    depth.compare_func = ""
    depth.filter = (mgl.NEAREST, mgl.NEAREST)
    prog = ctx.program(vertex_shader=FULLSCREEN_VS, fragment_shader=SHOW_FS)
    prog["picture"].value, prog["depth"].value, prog["lod"].value = 2, 5, 0.6
    picture.use(2)
    depth.use(5)
    border = ctx.sampler(filter=(mgl.LINEAR_MIPMAP_LINEAR, mgl.LINEAR), border_color=(0.0, 1.0, 0.0, 1.0))
    border.use(2)
    screen = ctx.simple_framebuffer((37, 37))
    screen.use()
    ctx.vertex_array(prog, []).render(vertices=3)
    border.clear(2)
    return screen.read(components=4) + offscreen.read(components=1, attachment=-1, dtype="f4")


def depth_and_culling_scene(mgl, ctx):
    """Two crossing triangles of MESH_VS / MESH_FS, depth-tested."""
    rec = np.array([[-1, -1, 0.5, 1, 0, 0], [1, -1, -0.5, 0, 1, 0], [0, 1, 0.0, 0, 0, 1],
                    [-1, 1, 0.2, 1, 1, 0], [0, -1, 0.9, 1, 0, 1], [1, 1, 0.2, 0, 1, 1]], np.float32)
    prog = ctx.program(vertex_shader=MESH_VS, fragment_shader=MESH_FS)
    prog["mvp"].value = tuple(np.eye(4).reshape(-1))
    ctx.vertex_array(prog, [(ctx.buffer(rec.tobytes()), "3f 3f", "in_pos", "in_color")]).render()


def float_targets(mgl, ctx):
    """A half-float texture, NEAREST, drawn into a float32 colour texture through
    simple_vertex_array and ctx.clear; read back as f4 and as f1."""
    rng = np.random.default_rng(9)
    texels = rng.uniform(-2, 2, (4, 6, 4)).astype(np.float16)
    tex = ctx.texture((6, 4), 4, texels.tobytes(), dtype="f2")
    tex.filter = (mgl.NEAREST, mgl.NEAREST)
    prog = ctx.program(vertex_shader=QUAD_VS, fragment_shader=QUAD_FS)
    prog["tint"].value = (1.0, -1.0, 0.5, 2.0)
    quad = np.array([-1, -1, 0, 0, 1, -1, 1, 0, -1, 1, 0, 1, 1, 1, 1, 1], np.float32)
    vao = ctx.simple_vertex_array(prog, ctx.buffer(quad.tobytes()), "in_pos", "in_uv")
    target = ctx.texture((24, 16), 4, dtype="f4")
    fbo = ctx.framebuffer(target)
    fbo.use()
    ctx.clear(0.25, 0.5, 0.75, 1.0)
    tex.use(0)
    vao.render(mgl.TRIANGLE_STRIP, vertices=4)
    return fbo.read(components=4, dtype="f4") + fbo.read(components=3) + target.read()


CUBES_VS = """#version 330
uniform mat4 view_proj;
in vec3 in_pos;
in vec3 in_normal;
in vec3 in_offset;
in vec4 in_color;
out vec3 v_normal;
flat out vec4 v_color;
void main() {
    float a = 0.4 * float(gl_InstanceID);
    mat3 turn = mat3(cos(a), 0.0, -sin(a), 0.0, 1.0, 0.0, sin(a), 0.0, cos(a));
    v_normal = turn * in_normal;
    v_color = in_color;
    gl_Position = view_proj * vec4(turn * in_pos * 0.35 + in_offset, 1.0);
}
"""
CUBES_FS = """#version 330
in vec3 v_normal;
flat in vec4 v_color;
out vec4 color;
void main() {
    float light = 0.3 + 0.7 * max(dot(normalize(v_normal), normalize(vec3(0.4, 0.8, 0.6))), 0.0);
    color = vec4(v_color.rgb * light, 1.0);
}
"""


def instanced_cubes(mgl, ctx):
    """Nine instanced cubes (24 vertices, 36 indices), per-instance "3f 4f1/i", each turned by
    gl_InstanceID, flat colours, depth test and back-face culling."""
    corners, normals, index = [], [], []
    for axis in range(3):
        for sign in (-1.0, 1.0):
            n = np.zeros(3)
            n[axis] = sign
            u, v = np.roll(np.eye(3), 1, axis=0)[axis], np.roll(np.eye(3), 2, axis=0)[axis]
            if sign < 0:
                u, v = v, u
            base = len(corners)
            corners += [n + du * u + dv * v for du, dv in ((-1, -1), (1, -1), (1, 1), (-1, 1))]
            normals += [n] * 4
            index += [base, base + 1, base + 2, base, base + 2, base + 3]
    vertices = np.hstack([corners, normals]).astype(np.float32)
    grid = np.array([(x, y, 0.0) for y in (-1, 0, 1) for x in (-1, 0, 1)], np.float32)
    per_instance = np.zeros(9, [("offset", np.float32, 3), ("color", np.uint8, 4)])
    per_instance["offset"] = grid
    per_instance["color"] = [(40 + 25 * i, 200 - 20 * i, 90 + 15 * (i % 3) * 5, 255) for i in range(9)]
    prog = ctx.program(vertex_shader=CUBES_VS, fragment_shader=CUBES_FS)
    eye = np.array([0.8, 1.6, 4.5])
    view_proj = clip_from_view(45, 1.0, 0.5, 20) @ view_from_world(eye, (0.0, 0.0, 0.0))
    prog["view_proj"].write(view_proj.T.astype(np.float32).tobytes())
    vao = ctx.vertex_array(prog, [(ctx.buffer(vertices.tobytes()), "3f 3f", "in_pos", "in_normal"),
                                  (ctx.buffer(per_instance.tobytes()), "3f 4f1/i", "in_offset", "in_color")],
                           index_buffer=ctx.buffer(np.array(index, np.uint16).tobytes()), index_element_size=2)
    fbo = ctx.simple_framebuffer((64, 64))
    fbo.use()
    fbo.clear(0.05, 0.05, 0.1, 1.0)
    ctx.enable(mgl.DEPTH_TEST | mgl.CULL_FACE)
    vao.render(instances=9)
    ctx.disable(mgl.DEPTH_TEST | mgl.CULL_FACE)
    return fbo.read(components=3)


PLANE_VS = """#version 330
uniform mat4 view_proj;
in vec3 in_pos;
in vec2 in_uv;
out vec2 v_uv;
void main() { v_uv = in_uv; gl_Position = view_proj * vec4(in_pos, 1.0); }
"""


def mipmapped_plane(mgl, ctx, anisotropy=1.0):
    """A checkerboard floor to the horizon: build_mipmaps, LINEAR_MIPMAP_LINEAR, REPEAT."""
    j, i = np.mgrid[0:64, 0:64]
    board = np.where(((i // 8) + (j // 8)) % 2 == 0, 230, 30).astype(np.uint8)
    image = np.stack([board, (i * 4).astype(np.uint8), (255 - board // 2).astype(np.uint8)], -1)
    tex = ctx.texture((64, 64), 3, image.tobytes())
    tex.build_mipmaps()
    tex.anisotropy = anisotropy
    prog = ctx.program(vertex_shader=PLANE_VS, fragment_shader=QUAD_FS)
    prog["tint"].value = (1.0, 1.0, 1.0, 1.0)
    view_proj = clip_from_view(60, 1.5, 0.1, 100) @ view_from_world((0.0, 1.0, 0.0), (0.0, 0.6, -4.0))
    prog["view_proj"].write(view_proj.T.astype(np.float32).tobytes())
    plane = np.array([[-20, 0, 2, -10, 0], [20, 0, 2, 10, 0], [-20, 0, -60, -10, 30], [20, 0, -60, 10, 30]],
                     np.float32)
    vao = ctx.vertex_array(prog, [(ctx.buffer(plane.tobytes()), "3f 2f", "in_pos", "in_uv")])
    fbo = ctx.simple_framebuffer((96, 64))
    fbo.use()
    fbo.clear(0.5, 0.6, 0.9, 1.0)
    tex.use(0)
    vao.render(mgl.TRIANGLE_STRIP)
    return fbo.read(components=3)


def clears(mgl, ctx):
    """fbo.clear inside the scissor box, ignoring the viewport, and inside a given viewport."""
    fbo = ctx.simple_framebuffer((4, 4))
    fbo.use()
    fbo.clear(0.0, 0.0, 0.0, 1.0)
    ctx.scissor = (1, 1, 2, 2)
    fbo.clear(1.0, 1.0, 1.0, 1.0)
    ctx.viewport = (0, 0, 2, 2)
    fbo.clear(0.5, 0.5, 0.5, 1.0)
    fbo.clear(color=(0.25, 0.5, 0.75), viewport=(2, 2, 2, 2))
    ctx.scissor, ctx.viewport = None, (0, 0, 4, 4)
    return fbo.read(components=4)
