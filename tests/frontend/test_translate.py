"""GLSL semantics of the translation, on a 4x4 window (uv = pixel centre / 4)."""
import numpy as np
import pytest

import softgl as sg
from tests.frontend.frontend_helpers import QUAD, VERTEX, fragment, shade

U = (np.arange(4) + 0.5) / 4          # uv.x by column, uv.y by row


def red(body, decls="", **uniforms):
    return shade(fragment(body, decls), uniforms)[..., 0]


def test_integer_division_truncates_and_wraps():
    out = red("  int a = -7 / 2; int b = -7 % 3; int c = 2147483647 + 1;\n"
              "  color = vec4(a == -3 && b == -1 && c == -2147483647 - 1 ? 1.0 : 0.0);")
    assert (out == 1).all()


def test_uint_shifts_and_bits():
    out = red("  uint u = 0xF0000000u >> 28; uint v = 1u << 31; int s = -16 >> 2;\n"
              "  color = vec4(u == 15u && v == 2147483648u && s == -4 && (5 ^ 3) == 6 ? 1.0 : 0.0);")
    assert (out == 1).all()


def test_swizzle_writes_and_matrix_columns():
    out = shade(fragment("  vec4 v = vec4(0.0); v.zx = vec2(0.25, 0.5); mat2 m = mat2(1.0, 2.0, 3.0, 4.0);\n"
                         "  m[1].y = v.x; color = vec4(v.x, v.z, m[1][1], (m * vec2(1.0, 0.0)).y);"))
    assert np.allclose(out[0, 0], [0.5, 0.25, 0.5, 2.0])


def test_per_fragment_loop_with_break_and_continue():
    out = red("  float s = 0.0;\n  for (int i = 0; i < 8; i++) {\n"
              "    if (i == 1) continue;\n    if (float(i) > uv.x * 8.0) break;\n    s += 1.0;\n  }\n"
              "  color = vec4(s);")
    # counts i = 0, 2, 3, ... up to floor(uv.x * 8)
    expect = np.array([sum(1 for i in range(8) if i != 1 and i <= u * 8) for u in U])
    assert (out == expect).all()


def test_return_inside_a_branch_and_out_parameters():
    decls = ("float f(float x, out float twice) {\n  twice = 2.0 * x;\n"
             "  if (x > 0.5) return 1.0;\n  twice = 0.0;\n  return -1.0;\n}")
    out = shade(fragment("  float t; float r = f(uv.x, t); color = vec4(r, t, 0.0, 1.0);", decls))
    assert (out[0, :, 0] == np.where(U > 0.5, 1, -1)).all()
    assert np.allclose(out[0, :, 1], np.where(U > 0.5, 2 * U, 0))


def test_structs_arrays_and_dynamic_indexing():
    decls = "struct L { vec3 c; float w[2]; };\nuniform L lights[2];"
    body = ("  int k = uv.x < 0.5 ? 0 : 1; float a[3] = float[3](0.5, 0.25, 0.125);\n"
            "  a[k] += 1.0; color = vec4(lights[k].c * lights[1].w[1], a[k]);")
    lights = [{"c": [1, 0, 0], "w": [0, 2]}, {"c": [0, 1, 0], "w": [0, 3]}]
    out = shade(fragment(body, "#version 430\n" if False else decls), {"lights": lights})
    assert np.allclose(out[0, 0], [3, 0, 0, 1.5]) and np.allclose(out[0, 3], [0, 3, 0, 1.25])


def test_switch_with_fallthrough_and_default():
    body = ("  int k = int(uv.x * 4.0); float s = 0.0;\n"
            "  switch (k) { case 0: s += 1.0; case 1: s += 2.0; break; default: s = 10.0; }\n"
            "  color = vec4(s);")
    assert (red(body)[0] == [3, 2, 10, 10]).all()


def test_side_effects_run_only_where_selected():
    body = ("  int n = 0;\n  bool b = uv.x > 0.5 && (n++ > -1);\n  float t = uv.x < 0.5 ? float(n += 10) : 0.0;\n"
            "  color = vec4(float(n), b ? 1.0 : 0.0, t, 1.0);")
    out = shade(fragment(body))
    assert (out[0, :, 0] == np.where(U > 0.5, 1, 10)).all()
    assert (out[0, :, 2] == np.where(U < 0.5, 10, 0)).all()


def test_discard_keeps_the_cleared_colour():
    out = red("  if (uv.x > 0.5) discard;\n  color = vec4(1.0);")
    assert (out[:, :2] == 1).all() and (out[:, 2:] == 0).all()


def test_untaken_branches_do_no_lookups():
    import softgl as sg
    tex = sg.sampler2D(sg.Texture2D(np.ones((4, 4, 4), np.float32)),
                       sg.Sampler(min_filter=sg.NEAREST, mag_filter=sg.NEAREST))
    body = ("  color = vec4(0.0);\n  if (uv.x > 0.5) color = texture(t, uv);\n"
            "  if (uv.x > 2.0) color = texture(t, uv * 2.0);")
    before = tex.lookups
    out = red(body, "uniform sampler2D t;", t=tex)
    assert tex.lookups - before == 8                       # the right half only, once
    assert (out[:, 2:] == 1).all() and (out[:, :2] == 0).all()


@pytest.mark.parametrize("expr, value", [("float(true) + float(int(-2.7))", -1.0),
                                         ("float(uint(3.9)) + float(bool(0.5))", 4.0),
                                         ("dot(vec3(mat3(2.0)[1]), vec3(1.0))", 2.0),
                                         ("float(ivec2(vec2(1.5, -1.5)).y)", -1.0)])
def test_conversions_and_constructors(expr, value):
    assert (red(f"  color = vec4({expr});") == value).all()


def test_texture_functions_with_offsets_projection_and_levels():
    import softgl as sg
    img = np.arange(8 * 8 * 4, dtype=np.float32).reshape(8, 8, 4) / 256
    s = sg.sampler2D(sg.Texture2D(img, mipmaps=True),
                     sg.Sampler(min_filter=sg.NEAREST_MIPMAP_NEAREST, mag_filter=sg.NEAREST))
    body = ("  vec4 a = textureLodOffset(t, uv, 0.0, ivec2(1, -1));\n"
            "  vec4 b = textureProjLod(t, vec3(uv * 2.0, 2.0), 0.0);\n"
            "  vec4 c = texelFetchOffset(t, ivec2(2, 3), 0, ivec2(1, 1));\n"
            "  color = vec4(a.r, b.r, c.r, float(textureQueryLevels(t)));")
    out = shade(fragment(body, "uniform sampler2D t;"), {"t": s}, size=8)
    direct = sg.textureLodOffset(s, np.float32([[0.5 / 8 * 5, 0.5 / 8 * 3]]), 0.0, (1, -1))
    assert out[1, 2, 0] == direct[0, 0]                     # pixel (2, 1): uv = (5/16, 3/16)
    assert out[1, 2, 1] == img[1, 2, 0]
    assert (out[..., 2] == img[4, 3, 0]).all() and (out[..., 3] == 4).all()


def test_1d_and_shadow_samplers_from_glsl():
    import softgl as sg
    ramp = sg.Texture2D(np.float32([[0.0, 1 / 3, 2 / 3, 1.0]])[..., None])
    nearest = sg.Sampler(min_filter=sg.NEAREST, mag_filter=sg.NEAREST)
    body = ("  float d = texture1D(t, uv.x).r;\n"
            "  float c = shadow2D(s, vec3(uv, 0.5)).r;\n"
            "  color = vec4(d, c, texture(s, vec3(uv, 0.5)), 1.0);")
    out = shade(fragment(body, "uniform sampler1D t;\nuniform sampler2DShadow s;"),
                {"t": sg.sampler1D(ramp, nearest),
                 "s": sg.sampler2DShadow(sg.Texture2D(np.tile(ramp.level(0), (4, 1, 1))), nearest, "less")})
    assert out[0, :, 0].tolist() == pytest.approx([0, 1 / 3, 2 / 3, 1])
    assert out[0, :, 1].tolist() == [0, 0, 1, 1] == out[0, :, 2].tolist()      # 0.5 < depth


def test_arrays_sized_by_their_constant_indices():
    # GLSL 1.20 §4.1.9: ``a[]`` takes one more than its largest constant index; a later
    # declaration may size it; .length() sees the implicit size.
    out = shade(fragment("  float a[];\n  a[4] = uv.x;\n  g[2] = 0.25;\n"
                         "  float b[];\n  float b[] = float[](0.5, 0.75);\n"
                         "  color = vec4(a[4], float(a.length()) + g[2], b[1], float(g.length()));",
                         "float g[];"))
    assert np.array_equal(out[0, :, 0], U.astype(np.float32))
    assert (out[..., 1] == 5.25).all() and (out[..., 2] == 0.75).all() and (out[..., 3] == 3).all()


def test_unsized_array_without_constant_index_is_an_error():
    with pytest.raises(sg.GLSLError, match=r"array 'a' has no size and no constant index gives it one"):
        shade(fragment("  float a[];\n  color = vec4(0.0);"))


def test_a_function_hides_a_builtin_only_in_its_own_shader():
    # GL 4.6 §7.3: the shaders of a stage are compiled apart; shader 1's abs() is not
    # what shader 2 calls.
    first = fragment("  color = vec4(abs(-1.0), other(-1.0), 0.0, 1.0);",
                     "float other(float);\nfloat abs(float f) { return f - 1.0; }")
    second = "#version 130\nfloat other(float f) { return abs(f); }\n"
    fb = sg.Framebuffer(4, 4)
    sg.draw(fb, sg.Program.from_glsl(VERTEX, [first, second], compile=False),
            attributes={"a_pos": QUAD}, depth_test=False)
    assert (fb.color[..., :2] == [-2.0, 1.0]).all()


def test_compatibility_vertex_colours_are_clamped():
    # CLAMP_VERTEX_COLOR is TRUE by default: gl_FrontColor reaches gl_Color in [0, 1].
    vertex = ("attribute vec2 a_pos;\nvoid main() { gl_Position = vec4(a_pos, 0.0, 1.0);\n"
              "  gl_FrontColor = vec4(-2.0, 0.5, 3.0, 1.0); }\n")
    fb = sg.Framebuffer(4, 4)
    sg.draw(fb, sg.Program.from_glsl(vertex, "void main() { gl_FragColor = gl_Color * 0.5; }\n"),
            attributes={"a_pos": QUAD}, depth_test=False)
    assert (fb.color == [0.0, 0.25, 0.5, 0.5]).all()
