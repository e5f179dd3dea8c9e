"""softgl.moderngl without llvmpipe: formats, byte layouts, and NotImplementedError outside the subset."""
import numpy as np
import pytest

import softgl.moderngl as mgl
from softgl.moderngl.vertex_formats import parse_format
from tests.moderngl import moderngl_scripts as scripts


@pytest.fixture
def ctx():
    return mgl.create_standalone_context()


def test_format_strings():
    lay = parse_format("3f 2x4 4f1 i/i")
    assert lay.stride == 12 + 8 + 4 + 4 and lay.divisor == "i"
    rec = np.zeros(2, [("p", "<f4", 3), ("pad", "<f4", 2), ("c", "u1", 4), ("k", "<i4")])
    rec["p"], rec["c"], rec["k"] = [[1, 2, 3], [4, 5, 6]], [[255, 0, 51, 255]] * 2, [7, -8]
    p, c, k = lay.read(rec.tobytes())
    assert p.tolist() == [[1, 2, 3], [4, 5, 6]] and k.ravel().tolist() == [7, -8]
    assert np.allclose(c[0], [1, 0, 0.2, 1])
    with pytest.raises(ValueError, match="token"):
        parse_format("3q")


def test_info_names_softgl(ctx):
    assert "softgl" in ctx.info["GL_RENDERER"]


def test_uniform_values_and_membership(ctx):
    prog = ctx.program(vertex_shader=scripts.MESH_VS, fragment_shader=scripts.MESH_FS)
    assert "mvp" in prog and "in_pos" in prog and "nope" not in prog
    assert prog.get("nope", None) is None and set(prog) >= {"mvp", "in_pos", "in_color"}
    prog["mvp"].value = tuple(range(16))
    assert prog["mvp"].value == tuple(float(i) for i in range(16))
    with pytest.raises(mgl.Error):
        prog["mvp"].value = (1.0, 2.0)


def test_compile_error_is_moderngl_error(ctx):
    with pytest.raises(mgl.Error, match="fragment 3"):
        ctx.program(vertex_shader=scripts.MESH_VS,
                    fragment_shader="#version 330\nout vec4 c;\nvoid main() { c = undefined_name; }")


def _triangle(ctx):
    prog = ctx.program(vertex_shader=scripts.MESH_VS, fragment_shader=scripts.MESH_FS)
    data = np.array([[-1, -1, 0], [1, -1, 0], [0, 1, 0]], np.float32)
    return prog, ctx.vertex_array(prog, [(ctx.buffer(data.tobytes()), "3f", "in_pos")])


@pytest.mark.parametrize("mode, name", [(mgl.LINES_ADJACENCY, "LINES_ADJACENCY"),
                                        (mgl.TRIANGLES_ADJACENCY, "TRIANGLES_ADJACENCY"),
                                        (mgl.PATCHES, "PATCHES")])
def test_adjacency_and_patches_are_not_implemented(ctx, mode, name):
    _, vao = _triangle(ctx)
    ctx.simple_framebuffer((4, 4)).use()
    with pytest.raises(NotImplementedError, match=name):
        vao.render(mode)


@pytest.mark.parametrize("setup, feature", [
    (lambda ctx: setattr(ctx, "wireframe", True), "wireframe"),
])
def test_fixed_function_outside_the_subset(ctx, setup, feature):
    _, vao = _triangle(ctx)
    ctx.simple_framebuffer((4, 4)).use()
    ctx.enable(mgl.BLEND)
    setup(ctx)
    with pytest.raises(NotImplementedError, match=feature):
        vao.render()


@pytest.mark.parametrize("call, feature", [
    (lambda ctx: ctx.texture3d((2, 2, 2), 1), "texture3d"),
    (lambda ctx: ctx.texture_array((2, 2, 2), 1), "texture_array"),
    (lambda ctx: ctx.texture((2, 2), 4, samples=4), "multisample"),
    (lambda ctx: ctx.texture((2, 2), 4, dtype="i4"), "'i4'"),
    (lambda ctx: ctx.compute_shader("void main() {}"), "compute"),
    (lambda ctx: ctx.program(vertex_shader=scripts.MESH_VS, geometry_shader="x"), "geometry_shader"),
])
def test_objects_outside_the_subset(ctx, call, feature):
    with pytest.raises(NotImplementedError, match=feature):
        call(ctx)


def test_depth_comparison_is_not_implemented(ctx):
    prog = ctx.program(vertex_shader=scripts.QUAD_VS, fragment_shader=scripts.QUAD_FS)
    vao = ctx.vertex_array(prog, [(ctx.buffer(np.zeros(12, np.float32).tobytes()), "2f 2f", "in_pos", "in_uv")])
    ctx.simple_framebuffer((4, 4)).use()
    ctx.depth_texture((4, 4)).use(0)
    with pytest.raises(NotImplementedError, match="compare_func"):
        vao.render()


def test_front_and_back_culling_draws_nothing(ctx):
    prog, vao = _triangle(ctx)
    prog["mvp"].value = tuple(np.eye(4).reshape(-1))
    fbo = ctx.simple_framebuffer((8, 8))
    fbo.use()
    ctx.enable(mgl.CULL_FACE)
    ctx.cull_face = "front_and_back"
    vao.render()
    assert not any(fbo.read(components=4))
    ctx.cull_face = "back"
    ctx.front_face = "cw"
    vao.render()
    assert not any(fbo.read(components=4))
    ctx.front_face = "ccw"
    vao.render()
    assert any(fbo.read(components=4))


def test_vertex_array_with_a_buffer_reads_the_format_from_the_shader(ctx):
    prog = ctx.program(vertex_shader=scripts.QUAD_VS, fragment_shader=scripts.QUAD_FS)
    vao = ctx.vertex_array(prog, ctx.buffer(np.zeros(16, np.float32).tobytes()), "in_pos", "in_uv")
    assert vao.vertices == 4
    assert [lay.stride for _, lay, _ in vao._bindings] == [16]
