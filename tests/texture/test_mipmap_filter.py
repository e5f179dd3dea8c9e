"""mipmap_filter: "area" (softgl's default) and "bilinear" (Mesa's glGenerateMipmap), GL 4.6 §8.14.4.

Measured against llvmpipe's glGenerateMipmap (moderngl build_mipmaps, levels read back with
glGetTexImage), RGBA32F, NPOT sizes 1x3 to 31x17 and 64x48, every level: "bilinear" is
within 1.7e-6 (llvmpipe's blit interpolates its texture coordinates and lerps in its own
float32 order), "area" differs by up to 0.52 (e.g. the row (0, 3, 9): area 4, llvmpipe 3).
RGBA8, level 1: "bilinear" within 1/255, "area" off by up to 106/255 (31x17). llvmpipe
filters 8-bit texels in fixed point and rounds differently (even 16x16 differs by 1/255
in half the texels), so deeper RGBA8 levels drift apart by a few 1/255; they are not
compared. Cube maps (7x7, 13x13, per face, RGBA32F): as 2D.
"""
import numpy as np
import pytest
from hypothesis import given, strategies as st

import softgl as sg
from softgl.testing import llvmpipe_texture as gl_oracle

SIZES = [(1, 3), (5, 7), (13, 9), (17, 31), (64, 48), (33, 1), (6, 10)]
FLOAT_TOL = 2e-6
UNORM_TOL = 1 / 255 + 1e-6


def _gl_levels(gl, image):
    """glGenerateMipmap's chain of a 2D ``image`` (h, w, 4), every level as float32 (h', w', 4)."""
    h, w = image.shape[:2]
    tex = gl_oracle.texture_2d(gl, [image])
    tex.build_mipmaps()
    levels, d = [], 0
    while True:
        lw, lh = max(1, w >> d), max(1, h >> d)
        a = np.frombuffer(tex.read(level=d), image.dtype).reshape(lh, lw, 4)
        levels.append(a.astype(np.float32) / (255 if image.dtype == np.uint8 else 1))
        if lw == lh == 1:
            tex.release()
            return levels
        d += 1


def _error(tex, levels, face=0):
    return max(np.abs(tex.level(d, face) - levels[d]).max() for d in range(1, tex.n_levels))


def test_odd_row_area_keeps_the_mean_bilinear_takes_the_centre():
    row = np.zeros((1, 3, 1), np.float32)
    row[0, :, 0] = (0, 3, 9)
    assert sg.Texture2D(row, mipmaps=True).level(1)[0, 0, 0] == 4
    assert sg.Texture2D(row, mipmaps=True, mipmap_filter="bilinear").level(1)[0, 0, 0] == 3


def test_even_sizes_are_the_box_filter_either_way():
    image = np.random.default_rng(2).random((16, 8, 4)).astype(np.float32)
    area = sg.Texture2D(image, mipmaps=True)
    bilinear = sg.Texture2D(image, mipmaps=True, mipmap_filter="bilinear")
    for d in range(1, area.n_levels):
        np.testing.assert_allclose(bilinear.level(d), area.level(d), rtol=0, atol=3e-7)


@pytest.mark.parametrize("h,w", SIZES)
def test_bilinear_matches_llvmpipe_generate_mipmap(gl, h, w):
    image = np.random.default_rng(h * 100 + w).random((h, w, 4)).astype(np.float32)
    levels = _gl_levels(gl, image)
    assert _error(sg.Texture2D(image, mipmaps=True, mipmap_filter="bilinear"), levels) <= FLOAT_TOL
    if h * w > 3 and (h % 2 or w % 2):
        assert _error(sg.Texture2D(image, mipmaps=True), levels) > 0.01     # area: another filter


@pytest.mark.parametrize("h,w", [(13, 9), (31, 17), (5, 7)])
def test_bilinear_unorm8_matches_llvmpipe(gl, h, w):
    image = np.random.default_rng(8).integers(0, 256, (h, w, 4), dtype=np.uint8)
    level1 = _gl_levels(gl, image)[1]
    assert np.abs(sg.Texture2D(image, mipmaps=True, mipmap_filter="bilinear").level(1) - level1).max() <= UNORM_TOL
    assert np.abs(sg.Texture2D(image, mipmaps=True).level(1) - level1).max() > 0.1


@pytest.mark.parametrize("size", [7, 13])
def test_bilinear_cube_matches_llvmpipe(gl, size):
    faces = np.random.default_rng(size).random((6, size, size, 4)).astype(np.float32)
    cube = sg.TextureCube(faces, mipmaps=True, mipmap_filter="bilinear")
    tex = gl_oracle.texture_cube(gl, faces, cube.n_levels)
    tex.use(0)
    for f in range(6):
        levels = [gl_oracle.read_cube_face(size >> d, f, d) for d in range(cube.n_levels)]
        assert _error(cube, levels, f) <= FLOAT_TOL
    tex.release()


@given(h=st.integers(1, 20), w=st.integers(1, 20), seed=st.integers(0, 2**32 - 1),
       dtype=st.sampled_from([np.float32, np.uint8]))
def test_bilinear_chain_is_the_same_on_both_backends(h, w, seed, dtype):
    image = (np.random.default_rng(seed).random((h, w, 4)) * 255).astype(dtype)
    fast = sg.Texture2D(image, mipmaps=True, mipmap_filter="bilinear")
    with sg.use_backend("numpy"):
        ref = sg.Texture2D(image, mipmaps=True, mipmap_filter="bilinear")
    np.testing.assert_array_equal(fast.data, ref.data)


def test_unknown_mipmap_filter_is_named():
    with pytest.raises(ValueError, match="mipmap_filter"):
        sg.Texture2D(np.zeros((2, 2, 1), np.float32), mipmaps=True, mipmap_filter="box")
    with pytest.raises(TypeError, match="mipmap_filter"):
        sg.TextureCube(np.zeros((6, 2, 2, 1), np.float32), mipmap_filter=None)
