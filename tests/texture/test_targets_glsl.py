"""GLSL shaders with the further samplers, run by sg.Program.from_glsl and by llvmpipe.

The same fragment shader source runs on both; each pixel reads its coordinates from a
float data texture with texelFetch (exact on both), so the implicit LOD of texture() and
textureQueryLod comes from the same per-quad differences. Measured: textureQueryLod
within 1e-3 of llvmpipe with approximate_lod (its y with a lod bias differs by 8e-4,
else by 5e-7); lookups, implicit-LOD ones included (approximate_lod), within LINEAR_TOL
(cube maps CUBE_TOL); integer and gather results exact. In the
compiled path a shader with these samplers runs eagerly with one CompileFallbackWarning.
llvmpipe's textureSize takes one level per 4x4 fragment block; GLSL's (and softgl's) is
per invocation.
"""
import warnings

import numpy as np
import pytest

import softgl as sg
from softgl.compile import CompileFallbackWarning
from softgl.testing import llvmpipe_texture as O

RNG = np.random.default_rng(16)
W = H = 32
QUAD = np.array([[0, 1, 2], [2, 1, 3]])
NEAREST = sg.Sampler(min_filter="nearest", mag_filter="nearest")
LINEAR_TOL = 5e-7
CUBE_TOL = 1e-6               # a seamless cube's corner taps are means of three: one more rounding
_FS = """#version 450
uniform sampler2D data;
uniform {kind} tex;
out vec4 color;
void main() {{ vec4 p = texelFetch(data, ivec2(gl_FragCoord.xy), 0); color = {expr}; }}"""


def _coordinates(width=3, lo=-0.2, hi=1.2):
    """Per-pixel coordinates, scaled per quad so that lambda varies over [-8, 3]."""
    y, x = np.mgrid[:H, :W].astype(np.float32)
    scale = np.exp2(RNG.uniform(-8, 3, (H // 2, W // 2))).repeat(2, 0).repeat(2, 1).astype(np.float32)
    p = RNG.uniform(lo, hi, (H, W, 4)).astype(np.float32)
    p[..., 0] = x * scale / W
    p[..., 1] = y * scale * RNG.uniform(0.3, 1, (H, W)) / H
    if width > 2:
        p[..., 2] = RNG.uniform(lo, hi, (H // 2, W // 2)).repeat(2, 0).repeat(2, 1) + (x + y) * scale / W
    return p


def _both(kind, expr, ours, theirs, p, compile=False):
    """(softgl, llvmpipe) images of the shader; ``ours`` the softgl sampler, ``theirs``
    (RawTexture, Sampler)."""
    fs = _FS.format(kind=kind, expr=expr)
    gl_image = O.render_fragment(GL, fs, (W, H), {"data": (O.RawTexture(O.GL_TEXTURE_2D, [p]), NEAREST),
                                                 "tex": theirs})
    fb = sg.Framebuffer(W, H)
    sg.draw(fb, sg.Program.from_glsl(O._QUAD_VS, fs, compile=compile), {"a_pos": O.QUAD}, indices=QUAD,
            uniforms={"data": sg.sampler2D(sg.Texture2D(p), NEAREST), "tex": ours}, depth_test=False)
    return fb.color, gl_image


@pytest.fixture(autouse=True)
def _context(gl):
    global GL
    GL = gl


MIP = sg.Texture2D(RNG.random((64, 64, 4)).astype(np.float32), mipmaps=True)
MIP_LEVELS = [MIP.level(d) for d in range(MIP.n_levels)]


@pytest.mark.parametrize("min_filter", ["linear_mipmap_linear", "nearest_mipmap_nearest", "linear",
                                        "linear_mipmap_nearest"])
@pytest.mark.parametrize("state", [{}, dict(min_lod=0.5, max_lod=2.2, lod_bias=0.7), dict(base_level=1, max_level=4),
                                   dict(lod_bias=-3.0)], ids=["default", "clamped", "base", "bias"])
def test_query_lod_2d(min_filter, state):
    smp = sg.Sampler(min_filter=min_filter, approximate_lod=True, **state)
    ours, theirs = _both("sampler2D", "vec4(textureQueryLod(tex, p.xy), 0.0, 1.0)", sg.sampler2D(MIP, smp),
                         (O.RawTexture(O.GL_TEXTURE_2D, MIP_LEVELS), smp), _coordinates(2))
    assert np.abs(ours[..., :2] - theirs[..., :2]).max() <= 1e-3


def test_query_lod_cube_3d_array():
    smp = sg.Sampler(min_filter="linear_mipmap_linear", approximate_lod=True)
    volume = sg.Texture3D(RNG.random((16, 16, 16, 4)).astype(np.float32), mipmaps=True)
    p = _coordinates()
    ours, theirs = _both("sampler3D", "vec4(textureQueryLod(tex, p.xyz), 0.0, 1.0)", sg.sampler3D(volume, smp),
                         (O.RawTexture(O.GL_TEXTURE_3D, [volume.level(d) for d in range(volume.n_levels)]), smp), p)
    assert np.abs(ours - theirs).max() <= 1e-3
    layers = sg.Texture2DArray(RNG.random((3, 16, 16, 4)).astype(np.float32), mipmaps=True)
    levels = [np.stack([t.level(d) for t in layers.layers]) for d in range(layers.n_levels)]
    ours, theirs = _both("sampler2DArray", "vec4(textureQueryLod(tex, p.xy), texture(tex, p.xyz).rg)",
                         sg.sampler2DArray(layers, smp), (O.RawTexture(O.GL_TEXTURE_2D_ARRAY, levels), smp), p)
    assert np.abs(ours - theirs).max() <= 1e-3


def test_3d_texture_with_implicit_lod_and_bias():
    smp = sg.Sampler(min_filter="linear_mipmap_linear", approximate_lod=True, wrap_r="mirrored_repeat")
    volume = sg.Texture3D(RNG.random((8, 8, 8, 4)).astype(np.float32), mipmaps=True)
    levels = [volume.level(d) for d in range(volume.n_levels)]
    for expr in ("texture(tex, p.xyz)", "texture(tex, p.xyz, p.w)",
                 "textureProj(tex, vec4(p.xyz, 1.0) * 2.0)"):
        ours, theirs = _both("sampler3D", expr, sg.sampler3D(volume, smp), (O.RawTexture(O.GL_TEXTURE_3D, levels), smp),
                             _coordinates())
        assert np.abs(ours - theirs).max() <= LINEAR_TOL, expr


def test_filtered_shadow_in_glsl():
    depth = sg.Texture2D(RNG.random((16, 16, 1)).astype(np.float32), mipmaps=True)
    levels = [depth.level(d)[..., :1] for d in range(depth.n_levels)]
    smp = sg.Sampler(min_filter="linear_mipmap_linear", approximate_lod=True)
    ours, theirs = _both("sampler2DShadow", "vec4(texture(tex, p.xyz), textureGather(tex, p.xy, p.z).xyz)",
                         sg.sampler2DShadow(depth, smp, compare_func="lequal"),
                         (O.RawTexture(O.GL_TEXTURE_2D, levels, "depth", compare=0x0203), smp),
                         _coordinates(3, 0.0, 1.0))
    assert np.abs(ours[..., 0] - theirs[..., 0]).max() <= LINEAR_TOL
    assert (ours[..., 1:] == theirs[..., 1:]).all()


def test_integer_samplers_and_gather_in_glsl():
    texels = RNG.integers(-1000, 1000, (16, 16, 4)).astype(np.int32)
    smp = sg.Sampler(min_filter="nearest", mag_filter="nearest")
    expr = "vec4(texelFetch(tex, ivec2(p.xy * 16.0), 0) + textureGatherOffset(tex, p.xy, ivec2(2, -1), 3))"
    ours, theirs = _both("isampler2D", expr, sg.isampler2D(sg.IntegerTexture(texels), smp),
                         (O.RawTexture(O.GL_TEXTURE_2D, [texels], "i"), smp), _coordinates(2, 0.0, 1.0))
    assert (ours == theirs).all()


@pytest.mark.parametrize("kind, size", [("sampler3D", "ivec3"), ("sampler2DArray", "ivec3"),
                                        ("samplerCubeArray", "ivec3"), ("usampler2D", "ivec2")])
def test_texture_size_every_target(kind, size):
    textures = {"sampler3D": (sg.sampler3D(sg.Texture3D(np.zeros((4, 8, 16, 1), np.float32), mipmaps=True)),
                              O.GL_TEXTURE_3D, [np.zeros((4 >> d or 1, 8 >> d or 1, 16 >> d, 4)) for d in range(5)]),
                "sampler2DArray": (sg.sampler2DArray(sg.Texture2DArray(np.zeros((3, 8, 16, 1), np.float32),
                                                                       mipmaps=True)),
                                   O.GL_TEXTURE_2D_ARRAY, [np.zeros((3, 8 >> d or 1, 16 >> d, 4)) for d in range(5)]),
                "samplerCubeArray": (sg.samplerCubeArray(sg.TextureCubeArray(np.zeros((2, 6, 8, 8, 1), np.float32),
                                                                             mipmaps=True)),
                                     O.GL_TEXTURE_CUBE_MAP_ARRAY,
                                     [np.zeros((12, 8 >> d, 8 >> d, 4)) for d in range(4)]),
                "usampler2D": (sg.usampler2D(sg.IntegerTexture([np.zeros((8 >> d or 1, 16 >> d, 1), np.uint8)
                                                                 for d in range(5)]), NEAREST),
                               O.GL_TEXTURE_2D, [np.zeros((8 >> d or 1, 16 >> d, 4)) for d in range(5)])}
    ours, target, levels = textures[kind]
    texels = "u" if kind.startswith("u") else "f"
    expr = ("vec4(textureSize(tex, 1), textureQueryLevels(tex))" if size == "ivec3" else
            "vec4(textureSize(tex, 1), textureSize(tex, 2).x, textureQueryLevels(tex))")
    mine, theirs = _both(kind, expr, ours, (O.RawTexture(target, levels, texels), ours.sampler), _coordinates(2))
    assert (mine == theirs).all(), (mine[0, 0], theirs[0, 0])


def test_compiled_path_falls_back_to_eager():
    volume = sg.Texture3D(RNG.random((4, 4, 4, 4)).astype(np.float32))
    smp = sg.Sampler(min_filter="linear")
    fs = ("#version 450\nuniform sampler3D tex;\nout vec4 color;\n"
          "void main() { color = texture(tex, vec3(gl_FragCoord.xy / 32.0, 0.4)); }")
    images = []
    for compile in ("auto", False):
        fb = sg.Framebuffer(W, H)
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            sg.draw(fb, sg.Program.from_glsl(O._QUAD_VS, fs, compile=compile), {"a_pos": O.QUAD}, indices=QUAD,
                    uniforms={"tex": sg.sampler3D(volume, smp)}, depth_test=False)
        fallbacks = [w for w in caught if issubclass(w.category, CompileFallbackWarning)]
        assert len(fallbacks) == (1 if compile else 0)
        assert not compile or "texture() on a sampler3D" in str(fallbacks[0].message)
        images.append(fb.color)
    np.testing.assert_array_equal(images[0], images[1])
    theirs = O.render_fragment(GL, fs, (W, H), {"tex": (O.RawTexture(O.GL_TEXTURE_3D, [volume.level(0)]), smp)})
    assert np.abs(images[0] - theirs).max() <= LINEAR_TOL


def test_cube_and_array_shadow_and_cube_array_in_glsl():
    p = _coordinates(3)
    p[..., :3] = RNG.normal(size=(H, W, 3))
    p[..., 3] = RNG.uniform(0, 1, (H, W))
    smp = sg.Sampler(min_filter="linear", mag_filter="linear", wrap_s="clamp_to_edge", wrap_t="clamp_to_edge")
    faces = RNG.random((6, 8, 8, 1)).astype(np.float32)
    ours, theirs = _both("samplerCubeShadow", "vec4(texture(tex, p), 0.0, 0.0, 1.0)",
                         sg.samplerCubeShadow(sg.TextureCube(faces), smp, compare_func="greater"),
                         (O.RawTexture(O.GL_TEXTURE_CUBE_MAP, [faces], "depth", compare=0x0204), smp), p)
    assert np.abs(ours - theirs).max() <= CUBE_TOL
    layers = RNG.random((3, 8, 8, 1)).astype(np.float32)
    q = p.copy()
    q[..., :2] = RNG.uniform(0, 1, (H, W, 2))
    q[..., 2] = RNG.uniform(-0.5, 2.5, (H, W))
    ours, theirs = _both("sampler2DArrayShadow", "vec4(texture(tex, p), 0.0, 0.0, 1.0)",
                         sg.sampler2DArrayShadow(sg.Texture2DArray(layers), smp, compare_func="lequal"),
                         (O.RawTexture(O.GL_TEXTURE_2D_ARRAY, [layers], "depth", compare=0x0203), smp), q)
    assert np.abs(ours - theirs).max() <= CUBE_TOL
    cubes = RNG.random((2, 6, 4, 4, 4)).astype(np.float32)
    ours, theirs = _both("samplerCubeArray", "textureLod(tex, p, 0.0) + textureGather(tex, p, 1)",
                         sg.samplerCubeArray(sg.TextureCubeArray(cubes), smp),
                         (O.RawTexture(O.GL_TEXTURE_CUBE_MAP_ARRAY, [cubes.reshape(12, 4, 4, 4)]), smp), p)
    assert np.abs(ours - theirs).max() <= CUBE_TOL


def test_texel_fetch_with_a_level_per_fragment():
    layers = sg.Texture2DArray(RNG.random((3, 16, 16, 4)).astype(np.float32), mipmaps=True)
    levels = [np.stack([t.level(d) for t in layers.layers]) for d in range(layers.n_levels)]
    smp = sg.Sampler(min_filter="nearest_mipmap_nearest", mag_filter="nearest")
    expr = "texelFetch(tex, ivec3(p.xy * 16.0, p.z * 3.0), int(p.w * 6.0) - 1)"
    ours, theirs = _both("sampler2DArray", expr, sg.sampler2DArray(layers, smp),
                         (O.RawTexture(O.GL_TEXTURE_2D_ARRAY, levels), smp), _coordinates(3, 0.0, 1.0))
    assert (ours == theirs).all()


def test_shadow_offsets_and_derivatives_in_glsl():
    depth = sg.Texture2D(RNG.random((16, 16, 1)).astype(np.float32), mipmaps=True)
    levels = [depth.level(d)[..., :1] for d in range(depth.n_levels)]
    smp = sg.Sampler(min_filter="linear_mipmap_linear", approximate_lod=True)
    expr = ("vec4(textureOffset(tex, p.xyz, ivec2(1, -2)), textureLodOffset(tex, p.xyz, p.w * 3.0, ivec2(0, 3)), "
            "textureGrad(tex, p.xyz, vec2(p.w, 0.0) * 0.1, vec2(0.0, 0.05)), textureProjLod(tex, p * 2.0, 1.5))")
    ours, theirs = _both("sampler2DShadow", expr, sg.sampler2DShadow(depth, smp, compare_func="gequal"),
                         (O.RawTexture(O.GL_TEXTURE_2D, levels, "depth", compare=0x0206), smp),
                         _coordinates(3, 0.0, 1.0))
    assert np.abs(ours - theirs).max() <= LINEAR_TOL


def test_shadow_gather_offset_under_a_branch():
    layers = RNG.random((3, 8, 8, 1)).astype(np.float32)
    smp = sg.Sampler(min_filter="linear", mag_filter="linear")
    expr = "p.w > 0.5 ? textureGatherOffset(tex, p.xyz, p.w - 0.25, ivec2(-2, 1)) : vec4(0.5)"
    p = _coordinates(3, 0.0, 1.0)
    p[..., 2] = RNG.uniform(-0.5, 2.5, (H, W))
    ours, theirs = _both("sampler2DArrayShadow", expr, sg.sampler2DArrayShadow(sg.Texture2DArray(layers), smp),
                         (O.RawTexture(O.GL_TEXTURE_2D_ARRAY, [layers], "depth", compare=0x0203), smp), p)
    assert (ours == theirs).all()


def test_1d_texel_fetch_and_size():
    row = sg.Texture2D(RNG.random((1, 16, 4)).astype(np.float32), mipmaps=True)
    smp = sg.Sampler(min_filter="nearest_mipmap_nearest", mag_filter="nearest")
    expr = ("texelFetch(tex, int(p.x * 16.0), int(p.w * 6.0) - 1) "
            "+ vec4(textureSize(tex, 1), textureSize(tex, 3), textureQueryLevels(tex), 0.0)")
    ours, theirs = _both("sampler1D", expr, sg.sampler1D(row, smp),
                         (O.RawTexture(O.GL_TEXTURE_1D, [row.level(d)[0] for d in range(row.n_levels)]), smp),
                         _coordinates(2, 0.0, 1.0))
    assert (ours == theirs).all()


def test_texture_size_with_a_level_per_fragment():
    layers = sg.Texture2DArray(np.zeros((3, 16, 32, 1), np.float32), mipmaps=True)
    levels = [np.zeros((3, 16 >> d or 1, 32 >> d, 4), np.float32) for d in range(layers.n_levels)]
    expr = "vec4(textureSize(tex, int(p.w * 5.0)), 1.0)"
    p = _coordinates(2, 0.0, 0.99)
    # llvmpipe takes one level per 4x4 fragment block (its first lane's): compare there
    p[..., 3] = p[::4, ::4, 3].repeat(4, 0).repeat(4, 1)
    ours, theirs = _both("sampler2DArray", expr, sg.sampler2DArray(layers, NEAREST),
                         (O.RawTexture(O.GL_TEXTURE_2D_ARRAY, levels), NEAREST), p)
    assert (ours == theirs).all() and len(np.unique(ours[..., 0])) == 5
    # GLSL's level is per invocation
    p = _coordinates(2, 0.0, 0.99)
    ours = _both("sampler2DArray", expr, sg.sampler2DArray(layers, NEAREST),
                 (O.RawTexture(O.GL_TEXTURE_2D_ARRAY, levels), NEAREST), p)[0]
    d = (p[..., 3] * np.float32(5)).astype(int)
    assert (ours[..., 0] == 32 >> d).all() and (ours[..., 1] == np.maximum(16 >> d, 1)).all()
