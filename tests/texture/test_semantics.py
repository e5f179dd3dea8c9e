"""Tiny analytic cases for wrap modes, filters, mip chains, formats, completeness, bad input."""
import doctest

import numpy as np
import pytest

import softgl as sg
from softgl.texture import cube_faces, formats, mipmaps

LIT = np.zeros((3, 3, 1), np.float32)
LIT[0, 0, 0] = 1.0                       # texel (i=0, j=0) lit: t = 0 row, s = 0 column


def nearest(wrap, s):
    smp = sg.Sampler(min_filter="nearest", mag_filter="nearest", wrap_s=wrap, wrap_t="clamp_to_edge",
                     border_color=(0.5, 0, 0, 0))
    P = np.stack([np.asarray(s, np.float32), np.full(len(s), 0.1, np.float32)], -1)
    return sg.texture(sg.sampler2D(sg.Texture2D(LIT), smp), P)[:, 0]


# texel centres s = (i + 0.5) / 3 for i = -3..5
S = (np.arange(-3, 6) + 0.5) / 3


@pytest.mark.parametrize("wrap,expected", [
    ("repeat", [1, 0, 0, 1, 0, 0, 1, 0, 0]),
    ("clamp_to_edge", [1, 1, 1, 1, 0, 0, 0, 0, 0]),
    ("clamp_to_border", [.5, .5, .5, 1, 0, 0, .5, .5, .5]),
    ("mirrored_repeat", [0, 0, 1, 1, 0, 0, 0, 0, 1]),
    ("mirror_clamp_to_edge", [0, 0, 1, 1, 0, 0, 0, 0, 0]),
])
def test_wrap_modes_on_one_lit_texel(wrap, expected, backend):
    with sg.use_backend(backend):
        np.testing.assert_array_equal(nearest(wrap, S), np.array(expected, np.float32))


@pytest.fixture(params=["numba", "numpy"])
def backend(request):
    return request.param


def test_linear_blends_texel_centres(backend):
    img = np.array([[[0.0], [1.0]]], np.float32)          # 2x1: s = 0.25 -> 0, s = 0.75 -> 1
    s = sg.sampler2D(sg.Texture2D(img), sg.Sampler(min_filter="linear", wrap_s="clamp_to_edge"))
    with sg.use_backend(backend):
        r = sg.texture(s, np.array([[0.25, 0.5], [0.5, 0.5], [0.625, 0.5], [1.0, 0.5]], np.float32))
    np.testing.assert_array_equal(r[:, 0], [0, 0.5, 0.75, 1])
    np.testing.assert_array_equal(r[:, 1:], [[0, 0, 1]] * 4)       # G = B = 0, A = 1


def test_mipmap_chain_is_a_box_filter_and_handles_odd_sizes():
    img = np.arange(16, dtype=np.float32).reshape(4, 4, 1)
    tex = sg.Texture2D(img, mipmaps=True)
    assert tex.n_levels == 3 and tex.level(1).shape == (2, 2, 4)
    np.testing.assert_array_equal(tex.level(1)[..., 0], [[2.5, 4.5], [10.5, 12.5]])
    assert tex.level(2)[0, 0, 0] == 7.5
    odd = sg.Texture2D(np.ones((5, 3, 2), np.float32), mipmaps=True)
    assert [tuple(s) for s in odd.sizes] == [(3, 5), (1, 2), (1, 1)]
    np.testing.assert_allclose(odd.level(2)[..., :2], 1.0)          # area weights sum to 1
    first, numerators, denominator = mipmaps.tap_weights(5)
    assert numerators.sum(1).tolist() == [denominator] * 2 and numerators[0].tolist() == [2, 2, 1]


def test_formats_unorm_srgb_float16_and_channel_fill():
    u8 = sg.Texture2D(np.array([[[255, 0]]], np.uint8))
    np.testing.assert_array_equal(u8.level(0)[0, 0], [1, 0, 0, 1])
    srgb = sg.Texture2D(np.array([[[188, 188, 188, 188]]], np.uint8), srgb=True).level(0)[0, 0]
    assert abs(srgb[0] - 0.5029) < 1e-3 and srgb[3] == np.float32(188 / 255)
    f16 = sg.Texture2D(np.full((1, 1, 3), 0.1, np.float16)).level(0)[0, 0]
    assert f16[0] == np.float32(np.float16(0.1)) and f16[3] == 1
    assert formats.Format(np.dtype(np.uint8), 1, False).decode_border((.2, .3, .4, .5)).tolist() == \
        [np.float32(.2), 0, 0, 1]


def test_levels_given_one_by_one_and_base_max_level(backend):
    levels = [np.full((4, 4, 1), 1, np.float32), np.full((2, 2, 1), 2, np.float32),
              np.full((1, 1, 1), 3, np.float32)]
    tex = sg.Texture2D(levels)
    smp = sg.Sampler(min_filter="nearest_mipmap_nearest", base_level=1, max_level=1)
    with sg.use_backend(backend):
        r = sg.textureLod(sg.sampler2D(tex, smp), np.full((3, 2), .5, np.float32),
                          np.array([[0], [1], [5]], np.float32))
    np.testing.assert_array_equal(r[:, 0], [2, 2, 2])
    assert sg.textureSize(sg.sampler2D(tex, sg.Sampler(min_filter="nearest")), 1).tolist() == [2, 2]
    np.testing.assert_array_equal(
        sg.texelFetch(sg.sampler2D(tex, sg.Sampler(min_filter="nearest")),
                      np.array([[0, 0], [9, 0]]), 2)[:, 0], [3, 0])


def test_completeness_error_names_filter_and_missing_levels():
    tex = sg.Texture2D(np.zeros((8, 8, 4), np.float32))
    with pytest.raises(ValueError, match=r"nearest_mipmap_linear.*missing 1\.\.3"):
        sg.sampler2D(tex)                       # GL's default min filter needs mipmaps
    sg.sampler2D(tex, sg.Sampler(min_filter="linear_mipmap_linear", max_level=0))


@pytest.mark.parametrize("make,match", [
    (lambda: sg.TextureCube(np.zeros((6, 4, 3, 4), np.float32)), "square"),
    (lambda: sg.TextureCube(np.zeros((5, 4, 4, 4), np.float32)), "6 faces"),
    (lambda: sg.TextureCube([np.zeros((6, 4, 4, 4)), np.zeros((6, 1, 1, 4))]), "level 1"),
    (lambda: sg.Texture2D(np.zeros((0, 4, 4))), "empty"),
    (lambda: sg.Texture2D(np.zeros((4, 4, 5))), "channels"),
    (lambda: sg.Texture2D(np.zeros((4, 4, 0))), "empty"),
    (lambda: sg.Sampler(min_filter="bilinear"), "min_filter"),
    (lambda: sg.Sampler(wrap_t=0x1234), "wrap_t"),
    (lambda: sg.Sampler(max_anisotropy=17), "max_anisotropy"),
    (lambda: sg.Sampler(min_lod=2, max_lod=1), "min_lod"),
    (lambda: sg.textureLod(sg.sampler2D(sg.Texture2D(np.zeros((2, 2, 1), np.float32)),
                                        sg.Sampler(min_filter="linear")),
                           np.zeros((4, 2), np.float32), np.zeros((3, 1))), "lod"),
])
def test_bad_input_names_the_argument(make, match):
    with pytest.raises(ValueError, match=match):
        make()


def test_integer_coordinates_to_texture_are_a_type_error():
    s = sg.sampler2D(sg.Texture2D(np.zeros((2, 2, 1), np.float32)), sg.Sampler(min_filter="linear"))
    with pytest.raises(TypeError, match="P"):
        sg.texture(s, np.zeros((3, 2), np.int32))
    with pytest.raises(TypeError, match="uint32"):
        sg.Texture2D(np.zeros((2, 2, 1), np.uint32))


def test_lookups_counter_counts_every_lookup():
    s = sg.sampler2D(sg.Texture2D(np.zeros((2, 2, 1), np.float32)), sg.Sampler(min_filter="linear"))
    assert s.lookups == 0
    sg.texture(s, np.zeros((5, 7, 2), np.float32))
    sg.textureLod(s, np.zeros((3, 2), np.float32), 1.0)
    assert s.lookups == 38


def test_cube_faces_doctest():
    assert doctest.testmod(cube_faces).failed == 0


def test_mag_threshold_half_for_linear_mag_with_nearest_mipmap_min(backend):
    lv = [np.zeros((2, 1, 1), np.float32), np.ones((1, 1, 1), np.float32)]
    lv[0][1, 0, 0] = 1.0
    tex = sg.Texture2D(lv)
    smp = sg.Sampler(min_filter="nearest_mipmap_nearest", mag_filter="linear", wrap_t="clamp_to_edge")
    with sg.use_backend(backend):   # lambda 0.4 <= c = 0.5: magnified, LINEAR on level 0
        r = sg.textureLod(sg.sampler2D(tex, smp), np.array([[0.5, 0.5]], np.float32), 0.4)
    assert r[0, 0] == 0.5
