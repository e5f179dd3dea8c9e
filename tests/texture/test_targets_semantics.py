"""The further targets against the spec's definitions (GL 4.6 §8.14, §8.17, §8.23.1):
small textures whose answers can be worked out by hand, and bad input."""
import numpy as np
import pytest

import softgl as sg
from softgl.texture.query import query_lod

NEAREST = sg.Sampler(min_filter="nearest", mag_filter="nearest")
LINEAR = sg.Sampler(min_filter="linear", mag_filter="linear", wrap_s="clamp_to_edge", wrap_t="clamp_to_edge",
                    wrap_r="clamp_to_edge")


def _layers(n=4, size=2):
    """Layer k filled with the value k (red channel)."""
    return np.broadcast_to(np.arange(n, dtype=np.float32)[:, None, None, None], (n, size, size, 1)).copy()


def test_array_layer_is_round_to_nearest_even_then_clamped():
    s = sg.sampler2DArray(sg.Texture2DArray(_layers()), NEAREST)
    r = np.float32([-7, -0.5, 0.49, 0.5, 1.5, 2.5, 2.51, 3.5, 99, np.nan])
    P = np.stack([np.full(10, 0.5), np.full(10, 0.5), r], axis=1).astype(np.float32)
    assert sg.texture(s, P)[:, 0].tolist() == [0, 0, 0, 0, 2, 2, 3, 3, 3, 0]


def test_3d_trilinear_is_the_blend_of_two_slices():
    volume = np.zeros((2, 2, 2, 1), np.float32)
    volume[1] = 1.0                                       # slice r = 1 is white
    volume[0, 0, 1] = 0.5
    s = sg.sampler3D(sg.Texture3D(volume), LINEAR)
    # at the centre every weight is 1/2: the mean of the 8 texels
    assert sg.textureLod(s, np.float32([[0.5, 0.5, 0.5]]), 0.0)[0, 0] == pytest.approx((4 + 0.5) / 8)
    # r = 3/8 is gamma = 1/4 between slice 0 and 1, at texel centre (i, j) = (1, 0)
    assert sg.textureLod(s, np.float32([[0.75, 0.25, 0.375]]), 0.0)[0, 0] == pytest.approx(0.75 * 0.5 + 0.25)


def test_3d_mipmaps_average_each_axis():
    volume = np.arange(8, dtype=np.float32).reshape(2, 2, 2, 1)
    tex = sg.Texture3D(volume, mipmaps=True)
    assert tex.n_levels == 2 and tex.sizes.tolist() == [[2, 2, 2], [1, 1, 1]]
    assert tex.level(1)[0, 0, 0, 0] == pytest.approx(3.5)
    odd = sg.Texture3D(np.float32([0, 3, 9]).reshape(3, 1, 1, 1), mipmaps=True)
    assert odd.level(1)[0, 0, 0, 0] == pytest.approx(4.0)         # the area filter keeps the mean


def test_3d_lod_uses_every_axis_of_the_footprint():
    s = sg.sampler3D(sg.Texture3D(np.zeros((16, 16, 16, 1), np.float32), mipmaps=True),
                     sg.Sampler(min_filter="linear_mipmap_linear"))
    flat, lam = s.lambda_of(np.zeros((1, 3), np.float32), grads=(np.float32([[0, 0, 0.25]]),
                                                                 np.float32([[0, 0, 0]])))
    assert lam[0] == pytest.approx(2.0)                            # |dw/dx| = 16 / 4 = 4 texels


def test_gather_returns_the_footprint_in_the_spec_order():
    texels = np.float32([[1, 2], [3, 4]])[..., None]               # (i, j): t00 = 1, t10 = 2, t01 = 3, t11 = 4
    s = sg.sampler2D(sg.Texture2D(texels), LINEAR)
    assert sg.textureGather(s, np.float32([[0.5, 0.5]]))[0].tolist() == [3, 4, 2, 1]   # i0j1, i1j1, i1j0, i0j0
    assert sg.textureGather(s, np.float32([[0.5, 0.5]]), 3)[0].tolist() == [1, 1, 1, 1]  # alpha of an R texture
    off = sg.textureGatherOffset(s, np.float32([[0.5, 0.5]]), np.array([-1, 0]))
    assert off[0].tolist() == [3, 3, 1, 1]                         # i0 clamps to the edge


def test_shadow_gather_compares_each_texel():
    depth = np.float32([[0.1, 0.2], [0.3, 0.4]])[..., None]
    s = sg.sampler2DShadow(sg.Texture2D(depth), LINEAR, compare_func="less")
    assert sg.textureGather(s, np.float32([[0.5, 0.5]]), 0.25)[0].tolist() == [1, 1, 0, 0]


def test_query_lod_picks_the_levels_a_lookup_reads():
    lam = np.float32([-1, 0.2, 0.5, 0.51, 1.7, 2.5, 9])
    nearest = query_lod(lam, lam, sg.Sampler(min_filter="nearest_mipmap_nearest"), 3)
    assert nearest[:, 0].tolist() == [0, 0, 0, 1, 2, 2, 3]
    linear = query_lod(lam, lam, sg.Sampler(), 3)
    assert linear[:, 0].tolist() == pytest.approx([0, 0.2, 0.5, 0.51, 1.7, 2.5, 3])
    assert query_lod(lam, lam, NEAREST, 3)[:, 0].tolist() == [0] * 7
    assert linear[:, 1].tolist() == pytest.approx(lam.tolist())


def test_texel_fetch_takes_a_level_per_element():
    tex = sg.Texture2D(np.arange(16, dtype=np.float32).reshape(4, 4, 1), mipmaps=True)
    s = sg.sampler2D(tex, NEAREST)
    out = sg.texelFetch(s, np.array([[1, 1], [1, 1], [0, 0], [5, 0], [0, 0]]), np.array([0, 1, 2, 0, 7]))
    assert out[:, 0].tolist() == [5, tex.level(1)[1, 1, 0], tex.level(2)[0, 0, 0], 0, 0]


def test_integer_textures_are_complete_only_unfiltered():
    texels = np.arange(16, dtype=np.int16).reshape(4, 4, 1) - 8
    tex = sg.IntegerTexture(texels)
    P = np.float32([[0.1, 0.1], [0.9, 0.9]])
    assert sg.texture(sg.isampler2D(tex, NEAREST), P).tolist() == [[-8, 0, 0, 1], [7, 0, 0, 1]]
    for smp in (sg.Sampler(), sg.Sampler(min_filter="nearest", mag_filter="linear"),
                sg.Sampler(min_filter="nearest_mipmap_nearest", mag_filter="nearest")):   # no mip levels
        s = sg.isampler2D(tex, smp)
        assert sg.texture(s, P).tolist() == [[0, 0, 0, 1]] * 2
        assert sg.texelFetch(s, np.array([[0, 0]]), 0).tolist() == [[0, 0, 0, 1]]
    border = sg.isampler2D(tex, sg.Sampler(min_filter="nearest", mag_filter="nearest", wrap_s="clamp_to_border",
                                           border_color=(-5, 6, 7, 8)))
    assert sg.texture(border, np.float32([[-0.5, 0.5]])).tolist() == [[-5, 6, 7, 8]]


def test_integer_min_nearest_reads_the_base_level():
    levels = [np.full((4, 4, 1), 1, np.int32), np.full((2, 2, 1), 2, np.int32), np.full((1, 1, 1), 3, np.int32)]
    s = sg.isampler2D(sg.IntegerTexture(levels), NEAREST)
    assert sg.textureLod(s, np.float32([[0.5, 0.5]] * 3), np.float32([[0], [1], [2]]))[:, 0].tolist() == [1, 1, 1]


def test_texture_size_of_every_target():
    assert sg.textureSize(sg.sampler3D(sg.Texture3D(np.zeros((2, 4, 8, 1), np.float32), mipmaps=True)), 2).tolist() \
        == [2, 1, 1]
    assert sg.textureSize(sg.sampler2DArray(sg.Texture2DArray(_layers(3, 4)), NEAREST), 0).tolist() == [4, 4, 3]
    cubes = sg.TextureCubeArray(np.zeros((2, 6, 4, 4, 1), np.float32))
    assert sg.textureSize(sg.samplerCubeArray(cubes, NEAREST), 0).tolist() == [4, 4, 2]
    assert sg.textureQueryLevels(sg.samplerCubeArray(cubes, NEAREST)) == 1


def test_bad_input_is_named():
    with pytest.raises(ValueError, match="layers: expected 4 axes"):
        sg.Texture2DArray(np.zeros((4, 4, 1), np.float32))
    with pytest.raises(ValueError, match=r"volume\[1\]: expected \(D, H, W\)"):
        sg.Texture3D([np.zeros((4, 4, 4, 1), np.float32), np.zeros((1, 2, 2, 1), np.float32)])
    with pytest.raises(ValueError, match=r"min_filter 'nearest_mipmap_linear' \(GL's default.*needs mip levels"):
        sg.sampler3D(sg.Texture3D(np.zeros((2, 2, 2, 1), np.float32)))
    s = sg.sampler3D(sg.Texture3D(np.zeros((2, 2, 2, 1), np.float32)), NEAREST)
    with pytest.raises(ValueError, match=r"P: expected shape \(\.\.\., 3\) for a sampler3D"):
        sg.texture(s, np.zeros((3, 2), np.float32))
    with pytest.raises(TypeError, match="P: expected integer texel coordinates"):
        sg.texelFetch(s, np.zeros((3, 3), np.float32), 0)
    with pytest.raises(TypeError, match="offset: expected three integers"):
        sg.textureOffset(s, np.zeros((1, 3), np.float32), np.array([1, 1]))
    with pytest.raises(TypeError, match=r"textureGather\(\) does not take a sampler3D"):
        sg.textureGather(s, np.zeros((1, 3), np.float32))
    with pytest.raises(ValueError, match="comp: expected a constant int 0..3"):
        sg.textureGather(sg.sampler2D(sg.Texture2D(np.zeros((2, 2, 1), np.float32)), NEAREST),
                         np.zeros((1, 2), np.float32), 4)
    with pytest.raises(TypeError, match="texels: expected \\(u\\)int8/16/32"):
        sg.IntegerTexture(np.zeros((2, 2, 1), np.float32))
    with pytest.raises(TypeError, match="a isampler2D reads a signed 2D"):
        sg.isampler2D(sg.IntegerTexture(np.zeros((2, 2, 1), np.uint8)))
    with pytest.raises(TypeError, match="lod: expected an integer level"):
        sg.texelFetch(sg.sampler2DArray(sg.Texture2DArray(_layers()), NEAREST), np.zeros((1, 3), int), 0.5)
    with pytest.raises(ValueError, match=r"P: expected shape \(\.\.\., 4\)"):
        sg.texture_shadow(sg.samplerCubeShadow(sg.TextureCube(np.zeros((6, 2, 2, 1), np.float32)), NEAREST),
                          np.zeros((1, 3), np.float32))


def test_a_sampler_uniform_takes_its_own_target():
    quad = np.float32([[-1, -1, 0, 1], [1, -1, 0, 1], [-1, 1, 0, 1], [1, 1, 0, 1]])
    vs = "#version 450\nin vec4 a_pos;\nvoid main() { gl_Position = a_pos; }"
    fs = "#version 450\nuniform sampler3D tex;\nout vec4 color;\nvoid main() { color = texture(tex, vec3(0.5)); }"
    prog = sg.Program.from_glsl(vs, fs, compile=False)
    flat = sg.sampler2D(sg.Texture2D(np.zeros((2, 2, 1), np.float32)), LINEAR)
    with pytest.raises(TypeError, match="uniform 'tex': a sampler3D takes an sg.sampler3D, got sampler2D"):
        sg.draw(sg.Framebuffer(2, 2), prog, {"a_pos": quad}, indices=np.array([[0, 1, 2], [2, 1, 3]]),
                uniforms={"tex": flat}, depth_test=False)
    fb = sg.Framebuffer(2, 2)
    volume = sg.sampler3D(sg.Texture3D(np.full((2, 2, 2, 1), 0.25, np.float32)), LINEAR)
    sg.draw(fb, prog, {"a_pos": quad}, indices=np.array([[0, 1, 2], [2, 1, 3]]), uniforms={"tex": volume},
            depth_test=False)
    assert (fb.color == np.float32([0.25, 0, 0, 1])).all()
