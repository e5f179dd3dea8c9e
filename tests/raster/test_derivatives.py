"""Derivatives in a draw (GLSL 4.60 §8.14.1) against Mesa llvmpipe, eager and compiled.

llvmpipe computes dFdx along each fragment's quad row and dFdy along its column (fine),
for dFdx, dFdxFine and dFdxCoarse alike; softgl's default ``Program(derivatives="fine")``
gives the same. Measured on p = x^2 y of gl_FragCoord (exact in float32) over a 16x12
target: softgl's dFdx, dFdy, fwidth and the *Fine functions equal llvmpipe's bit for bit
on both paths; before (plain derivatives were coarse) dFdx and dFdy differed by up to 30
and fwidth by 60, in 44% of the outputs. softgl's *Coarse functions follow §8.14.1 (one
value per quad, from its bottom row / left column); llvmpipe's do not, so they are checked
against the definition. texture()'s implicit LOD stays per quad, as llvmpipe's: with
approximate_lod the lambda of a non-affine mapping is within 4.8e-7 of llvmpipe's at
every pixel (0.043 with the exact log2), for texture(), textureOffset() and textureProj().
"""
import numpy as np
import pytest
from hypothesis import given, strategies as st

import softgl as sg
from softgl.testing import llvmpipe_texture as gl_oracle
from softgl.testing.llvmpipe import GL_TEXTURE_2D, apply_sampler_state
from softgl.testing import assert_bits_equal

W, H = 16, 12
POS = np.array([[-1, -1, 0, 1], [1, -1, 0, 1], [-1, 1, 0, 1], [1, 1, 0, 1]], np.float32)
QUAD = np.array([[0, 1, 2], [2, 1, 3]])
_X, _Y = np.meshgrid(np.arange(W, dtype=np.float32) + 0.5, np.arange(H, dtype=np.float32) + 0.5)
P = _X * _X * _Y                                        # (H, W): p at each pixel centre

_GLSL_VS = "#version 450\nin vec4 a_pos; void main() { gl_Position = a_pos; }"
_GLSL_FS = """#version 450
uniform sampler2D tex;
out vec4 color;
void main() {{ vec2 c = gl_FragCoord.xy; float p = c.x * c.x * c.y; color = {expr}; }}"""


def _llvmpipe(gl, expr, texture=None):
    import moderngl

    prog = gl.program(vertex_shader=_GLSL_VS, fragment_shader=_GLSL_FS.format(expr=expr))
    fbo = gl.framebuffer(color_attachments=[gl.texture((W, H), 4, dtype="f4")])
    vbo = gl.buffer(POS.tobytes())
    vao = gl.vertex_array(prog, [(vbo, "4f", "a_pos")])
    fbo.use()
    gl.viewport = (0, 0, W, H)
    fbo.clear()
    if texture is not None:
        texture.use(0)
    vao.render(moderngl.TRIANGLE_STRIP)
    gl.finish()
    out = np.frombuffer(fbo.read(components=4, dtype="f4"), np.float32).reshape(H, W, 4).copy()
    for obj in (vao, vbo, fbo, prog):
        obj.release()
    return out


def _softgl(fn, compile, uniforms=None, **program):
    def vs(v, u):
        return {"gl_Position": v.a_pos}

    def fs(f, u):
        c = f.gl_FragCoord
        return fn(c[:, 0:1] * c[:, 0:1] * c[:, 1:2], u)
    fb = sg.Framebuffer(W, H)
    sg.draw(fb, sg.Program(vertex=vs, fragment=fs, compile=compile, **program), {"a_pos": POS},
            indices=QUAD, uniforms=uniforms, depth_test=False)
    return fb.color


def _fine(p):
    x0, y0 = (np.arange(W) // 2) * 2, (np.arange(H) // 2) * 2
    dx = p[:, x0 + 1] - p[:, x0]
    dy = p[y0 + 1, :] - p[y0, :]
    return dx, dy


def _coarse(p):
    x0, y0 = (np.arange(W) // 2) * 2, (np.arange(H) // 2) * 2
    dx = (p[:, x0 + 1] - p[:, x0])[y0, :]
    dy = (p[y0 + 1, :] - p[y0, :])[:, x0]
    return dx, dy


CASES = {  # softgl shader, its GLSL twin
    "plain": (lambda p, u: sg.vec4(sg.dFdx(p), sg.dFdy(p), sg.fwidth(p), 1.0),
              "vec4(dFdx(p), dFdy(p), fwidth(p), 1.0)"),
    "fine": (lambda p, u: sg.vec4(sg.dFdxFine(p), sg.dFdyFine(p), sg.fwidthFine(p), 1.0),
             "vec4(dFdxFine(p), dFdyFine(p), fwidthFine(p), 1.0)"),
}


@pytest.mark.parametrize("compile", [False, True], ids=["eager", "compiled"])
@pytest.mark.parametrize("case", sorted(CASES))
def test_derivatives_match_llvmpipe(gl, case, compile):
    fn, expr = CASES[case]
    theirs = _llvmpipe(gl, expr)
    np.testing.assert_array_equal(_softgl(fn, compile), theirs)
    dx, dy = _fine(P)
    np.testing.assert_array_equal(theirs[..., 0], dx)           # llvmpipe is fine
    np.testing.assert_array_equal(theirs[..., 1], dy)


def test_llvmpipe_coarse_is_fine(gl):
    theirs = _llvmpipe(gl, "vec4(dFdxCoarse(p), dFdyCoarse(p), fwidthCoarse(p), 1.0)")
    np.testing.assert_array_equal(theirs, _llvmpipe(gl, CASES["fine"][1]))


@pytest.mark.parametrize("compile", [False, True], ids=["eager", "compiled"])
def test_coarse_functions_and_option_follow_the_definition(compile):
    dx, dy = _coarse(P)
    expected = np.stack([dx, dy, np.abs(dx) + np.abs(dy), np.ones_like(dx)], -1)
    named = _softgl(lambda p, u: sg.vec4(sg.dFdxCoarse(p), sg.dFdyCoarse(p), sg.fwidthCoarse(p), 1.0),
                    compile)
    np.testing.assert_array_equal(named, expected)
    plain = _softgl(CASES["plain"][0], compile, derivatives="coarse")
    np.testing.assert_array_equal(plain, expected)
    fine = _softgl(CASES["fine"][0], compile, derivatives="coarse")      # named ones ignore it
    fdx, fdy = _fine(P)
    np.testing.assert_array_equal(fine[..., :2], np.stack([fdx, fdy], -1))


@pytest.mark.parametrize("compile", [False, True], ids=["eager", "compiled"])
def test_second_derivatives_are_the_same_on_both_paths(compile):
    fn = lambda p, u: sg.vec4(sg.dFdxFine(sg.dFdyFine(p)), sg.dFdx(sg.dFdxCoarse(p)),  # noqa: E731
                              sg.dFdyCoarse(sg.dFdxFine(p)), sg.fwidth(sg.dFdy(p)))
    assert_bits_equal(_softgl(fn, compile), _softgl(fn, False))
    dxy = _fine(_fine(P)[1])[0]                                  # (p11 - p01) - (p10 - p00) per quad
    np.testing.assert_array_equal(_softgl(fn, compile)[..., 0], dxy)


LOOKUPS = {  # softgl lookup of uv (k, 2), its GLSL twin of vec2 uv
    "texture": (lambda s, uv: sg.texture(s, uv), "texture(tex, uv)"),
    "textureOffset": (lambda s, uv: sg.textureOffset(s, uv, np.array([2, -3])),
                      "textureOffset(tex, uv, ivec2(2, -3))"),
    "textureProj": (lambda s, uv: sg.textureProj(s, sg.vec4(uv * 2.0, 0.0, 2.0)),
                    "textureProj(tex, vec4(uv * 2.0, 0.0, 2.0))"),
    "textureLodOffset": (lambda s, uv: sg.textureLodOffset(s, uv, 0.0, np.array([-1, 4])),
                         "textureLodOffset(tex, uv, 0.0, ivec2(-1, 4))"),
    "textureGradOffset": (lambda s, uv: sg.textureGradOffset(s, uv, uv * 0.25, sg.vec2(uv[:, 1:2], 0.0) * 0.5,
                                                             np.array([5, -8])),
                          "textureGradOffset(tex, uv, uv * 0.25, vec2(uv.y, 0.0) * 0.5, ivec2(5, -8))"),
    "textureProjLod": (lambda s, uv: sg.textureProjLod(s, sg.vec3(uv * 4.0, 4.0), 0.0),
                       "textureProjLod(tex, vec3(uv * 4.0, 4.0), 0.0)"),
}
IMPLICIT = ("texture", "textureOffset", "textureProj")


@pytest.mark.parametrize("compile", [False, True], ids=["eager", "compiled"])
@pytest.mark.parametrize("lookup", sorted(LOOKUPS))
def test_implicit_lod_is_per_quad_as_on_llvmpipe(gl, lookup, compile):
    """Every level of the texture holds its index: the lookup returns lambda (per quad for
    the implicit LOD)."""
    fn, glsl = LOOKUPS[lookup]
    levels = [np.full((64 >> d, 64 >> d, 4), d, np.float32) for d in range(7)]
    smp = sg.Sampler(min_filter="linear_mipmap_linear", approximate_lod=True)
    tex = gl_oracle.texture_2d(gl, levels)
    tex.use(0)
    apply_sampler_state(GL_TEXTURE_2D, smp)
    theirs = _llvmpipe(gl, glsl.replace("uv", "(vec2(p, c.y * c.y) / 400.0)"), tex)[..., 0]
    tex.release()
    ours = _softgl_lookup(fn, sg.sampler2D(sg.Texture2D(levels), smp), compile)[..., 0]
    if lookup in IMPLICIT:
        lam = ours.reshape(H // 2, 2, W // 2, 2)
        assert np.abs(lam - lam[:, :1, :, :1]).max() < 1e-6     # one lambda per quad (bilinear rounding)
    assert np.abs(ours - theirs).max() <= 1e-3


@pytest.mark.parametrize("compile", [False, True], ids=["eager", "compiled"])
@pytest.mark.parametrize("lookup", sorted(LOOKUPS))
def test_offset_and_projection_in_a_draw_match_llvmpipe(gl, lookup, compile):
    """Magnified NEAREST lookups of a random texture (u never on a texel edge): exact."""
    fn, glsl = LOOKUPS[lookup]
    image = np.random.default_rng(4).random((8, 8, 4)).astype(np.float32)
    smp = sg.Sampler(min_filter="nearest", mag_filter="nearest")
    tex = gl_oracle.texture_2d(gl, [image])
    tex.use(0)
    apply_sampler_state(GL_TEXTURE_2D, smp)
    theirs = _llvmpipe(gl, glsl.replace("uv", "(c / 32.0)"), tex)
    tex.release()
    ours = _softgl_lookup(fn, sg.sampler2D(sg.Texture2D(image), smp), compile, magnified=True)
    np.testing.assert_array_equal(ours, theirs)


def _softgl_lookup(fn, s, compile, magnified=False):
    """The draw of ``fn(u.tex, uv)`` with uv = (x^2 y, y^2) / 400 of gl_FragCoord, or with
    ``magnified`` uv = (x, y) / 32."""
    def vs(v, u):
        return {"gl_Position": v.a_pos}

    def fs(f, u):
        c = f.gl_FragCoord
        if magnified:
            return fn(u.tex, c[:, :2] / 32.0)
        p = c[:, 0:1] * c[:, 0:1] * c[:, 1:2]
        return fn(u.tex, sg.vec2(p, c[:, 1:2] * c[:, 1:2]) / 400.0)
    fb = sg.Framebuffer(W, H)
    sg.draw(fb, sg.Program(vertex=vs, fragment=fs, compile=compile), {"a_pos": POS}, indices=QUAD,
            uniforms={"tex": s}, depth_test=False)
    return fb.color


def test_derivatives_option_is_checked():
    with pytest.raises(ValueError, match="derivatives"):
        sg.Program(vertex=lambda v, u: {}, fragment=lambda f, u: None, derivatives="medium")
    with pytest.raises(TypeError, match="derivatives"):
        sg.Program(vertex=lambda v, u: {}, fragment=lambda f, u: None, derivatives=True)


def _all_derivatives(f, u):
    p = f.v_val * f.v_val[:, ::-1]                          # non-affine: fine != coarse
    first = [sg.dFdx(p[:, 0:1]), sg.dFdy(p[:, 1:2]), sg.fwidth(p[:, 2:3]),
             sg.dFdxFine(p[:, 3:4]), sg.dFdyFine(p[:, 0:1]), sg.fwidthFine(p[:, 1:2]),
             sg.dFdxCoarse(p[:, 2:3]), sg.dFdyCoarse(p[:, 3:4]), sg.fwidthCoarse(p[:, 0:1])]
    total = first[0]
    for k, d in enumerate(first[1:]):
        total = total + d * float(k + 2)
    return sg.vec4(total, sg.dFdxFine(sg.dFdy(p[:, 0:1])), sg.dFdx(sg.dFdyCoarse(p[:, 1:2])), 1.0)


@given(seed=st.integers(0, 2**32 - 1), derivatives=st.sampled_from(["fine", "coarse"]))
def test_eager_and_compiled_derivatives_agree_bit_for_bit(seed, derivatives):
    rng = np.random.default_rng(seed)
    pos = np.concatenate([rng.uniform(-1.2, 1.2, (3, 2)), np.zeros((3, 1)), rng.uniform(0.5, 2, (3, 1))], 1)
    pos[:, :2] *= pos[:, 3:]
    attrs = {"a_pos": pos.astype(np.float32), "a_val": rng.normal(0, 10, (3, 4)).astype(np.float32)}
    out = []
    for compile in (False, True):
        fb = sg.Framebuffer(W, H)
        prog = sg.Program(vertex=lambda v, u: {"gl_Position": v.a_pos, "v_val": v.a_val},
                          fragment=_all_derivatives, compile=compile, derivatives=derivatives)
        sg.draw(fb, prog, attrs, depth_test=False, cull_face=None)
        out.append(fb.color)
    assert_bits_equal(out[1], out[0])
