"""Packed texel formats (softgl.texture.packed): every code of every channel against the
GL 4.6 formulas, written here in float64 (§2.3.5 eq. 2.1, §2.3.4.3/4, §8.5.2); the claim
that R11F_G11F_B10F and RGB9_E5 values are all exactly float16s; the public upload
(Texture2D / TextureCube.from_packed); and texelFetch / NEAREST lookups (2D and cube
maps, random words and directions) against Mesa llvmpipe given the same words through
glTexImage2D with the packed types: R11F_G11F_B10F and RGB9_E5 equal llvmpipe's exactly
(inf and NaN included); RGB10_A2 alpha is exact and RGB within one float32 ulp (``agree``).
"""
import numpy as np
import pytest

import softgl as sg
from softgl.texture import packed
from softgl.testing import llvmpipe_texture as O

RNG = np.random.default_rng(15)
NEAREST = sg.Sampler(min_filter="nearest", mag_filter="nearest")


def unorm(c, bits):
    return c.astype(np.float64) / (2.0 ** bits - 1)


def unsigned_float(code, mantissa_bits):
    """§2.3.4.3/4: 5-bit exponent e (bias 15), mantissa m of ``mantissa_bits``."""
    e, m = code >> mantissa_bits, (code & ((1 << mantissa_bits) - 1)).astype(np.float64)
    frac = m / 2.0 ** mantissa_bits
    value = np.where(e == 0, 2.0 ** -14 * frac, 2.0 ** (e.astype(np.float64) - 15) * (1 + frac))
    return np.where(e == 31, np.where(m == 0, np.inf, np.nan), value)


def shared_exponent(m, e):
    return m.astype(np.float64) * 2.0 ** (e.astype(np.float64) - 15 - 9)


def channel_words(decode, shift, codes):
    """Words holding ``codes`` in one field and zero elsewhere, decoded."""
    return decode((codes.astype(np.uint32) << np.uint32(shift)).astype(np.uint32))


def test_rgb10_a2_every_code():
    codes = np.arange(1024, dtype=np.uint32)
    for ch, (shift, bits) in enumerate(((0, 10), (10, 10), (20, 10), (30, 2))):
        c = codes[:1 << bits]
        out = channel_words(packed.decode_rgb10_a2, shift, c)
        assert out.dtype == np.float32 and out.shape == (len(c), 4)
        np.testing.assert_array_equal(out[:, ch], unorm(c, bits).astype(np.float32))
        np.testing.assert_array_equal(np.delete(out, ch, axis=1), 0)


@pytest.mark.parametrize("ch, shift, bits", [(0, 0, 11), (1, 11, 11), (2, 22, 10)])
def test_r11f_g11f_b10f_every_code(ch, shift, bits):
    codes = np.arange(1 << bits, dtype=np.uint32)
    out = channel_words(packed.decode_r11f_g11f_b10f, shift, codes)
    expected = unsigned_float(codes, bits - 5)
    np.testing.assert_array_equal(out[:, ch], expected.astype(np.float32))
    assert np.isinf(out[:, ch]).sum() == 1 and np.isnan(out[:, ch]).sum() == (1 << (bits - 5)) - 1
    np.testing.assert_array_equal(np.delete(out, ch, axis=1), [[0, 0, 1]] * len(codes))


@pytest.mark.parametrize("ch, shift", [(0, 0), (1, 9), (2, 18)])
def test_rgb9_e5_every_mantissa_and_exponent(ch, shift):
    m, e = (a.ravel().astype(np.uint32) for a in np.mgrid[0:512, 0:32])
    out = packed.decode_rgb9_e5((e << np.uint32(27)) | (m << np.uint32(shift)))
    np.testing.assert_array_equal(out[:, ch], shared_exponent(m, e).astype(np.float32))
    np.testing.assert_array_equal(np.delete(out, ch, axis=1), [[0, 0, 1]] * len(m))
    assert out[:, ch].max() == 511 * 2.0 ** 7


def test_packed_floats_are_exact_float16s():
    """The storage claim, on the float64 formulas (not the decoder): every R11F / G11F /
    B10F value and every RGB9_E5 value survives a round trip through float16."""
    m, e = np.mgrid[0:512, 0:32]
    values = [unsigned_float(np.arange(1 << 11), 6), unsigned_float(np.arange(1 << 10), 5),
              shared_exponent(m.ravel(), e.ravel())]
    for v in values:
        np.testing.assert_array_equal(v.astype(np.float16).astype(np.float64), v)
    # and a float32 RGB10_A2 store is needed: c / 1023 is not a float16 in general
    c = unorm(np.arange(1024), 10)
    assert (c.astype(np.float16) != c.astype(np.float32)).any()


def all_words(shape):
    """Random words with zeros, all-ones and (for the floats) inf / NaN codes planted."""
    w = RNG.integers(0, 2 ** 32, shape, dtype=np.uint32)
    flat = w.reshape(-1)
    flat[:4] = [0, 0xFFFFFFFF, 0x7C0 | (0x7C0 << 11) | (0x3E0 << 22), 1 | (1 << 11) | (1 << 22)]
    return w


@pytest.mark.parametrize("fmt", ["RGB10_A2", "GL_R11F_G11F_B10F", "RGB9_E5"])
def test_texture2d_from_packed_fetches_the_decode(fmt):
    words = all_words((16, 8))
    tex = sg.Texture2D.from_packed(words, fmt)
    j, i = np.mgrid[0:16, 0:8]
    ours = sg.texelFetch(sg.sampler2D(tex, NEAREST), np.stack([i, j], -1).reshape(-1, 2), 0)
    decode = packed.FORMATS[fmt.removeprefix("GL_")][0]
    np.testing.assert_array_equal(ours, decode(words).reshape(-1, 4))
    assert tex.texels.dtype == (np.float32 if fmt == "RGB10_A2" else np.float16)


def test_texture_cube_from_packed_and_mipmaps():
    words = all_words((6, 4, 4)) & np.uint32(0x7FFFFFFF)   # finite, below 2^15
    cube = sg.TextureCube.from_packed(words, "RGB9_E5", mipmaps=True)
    assert cube.n_levels == 3
    for f in range(6):
        np.testing.assert_array_equal(cube.level(0, f)[..., :3], packed.decode_rgb9_e5(words[f])[..., :3])


def test_bad_arguments_name_them():
    words = np.zeros((2, 2), np.uint32)
    with pytest.raises(ValueError, match="internal_format"):
        sg.Texture2D.from_packed(words, "RGB10A2")
    with pytest.raises(TypeError, match="words"):
        sg.Texture2D.from_packed(words.astype(np.int64), "RGB10_A2")
    with pytest.raises(ValueError, match="srgb"):
        sg.Texture2D.from_packed(words, "RGB10_A2", srgb=True)


@pytest.mark.parametrize("fmt", ["RGB10_A2", "R11F_G11F_B10F", "RGB9_E5"])
def test_fetch_and_nearest_equal_llvmpipe(gl, fmt):
    h, w = 24, 40
    words = all_words((h, w))
    smp = NEAREST
    s = sg.sampler2D(sg.Texture2D.from_packed(words, fmt), smp)
    j, i = np.mgrid[0:h, 0:w]
    ij = np.stack([i, j], -1).reshape(-1, 2)
    theirs = O.sample_target(gl, "sampler2D", O.GL_TEXTURE_2D, [words], smp, ij.astype(np.float32),
                             lod=0.0, call="fetch", texels=fmt)
    agree(sg.texelFetch(s, ij, 0), theirs, fmt)
    p = ((ij + RNG.uniform(0.01, 0.99, ij.shape)) / [w, h]).astype(np.float32)
    theirs = O.sample_target(gl, "sampler2D", O.GL_TEXTURE_2D, [words], smp, p, lod=0.0, texels=fmt)
    agree(sg.textureLod(s, p, 0.0), theirs, fmt)


def agree(ours, theirs, fmt):
    """Equal, but for llvmpipe's RGB10_A2 RGB, which is c * float32(1 / 1023) where GL's
    c / 1023 is: one float32 ulp off on 24 of the 1024 codes (measured); 2-bit alpha is exact."""
    if fmt != "RGB10_A2":
        np.testing.assert_array_equal(ours, theirs)
        return
    np.testing.assert_allclose(ours[:, :3], theirs[:, :3], rtol=2.0 ** -23, atol=0)
    np.testing.assert_array_equal(ours[:, 3], theirs[:, 3])


@pytest.mark.parametrize("fmt", ["RGB10_A2", "R11F_G11F_B10F", "RGB9_E5"])
def test_cube_nearest_equals_llvmpipe(gl, fmt):
    words = all_words((6, 8, 8))
    directions = RNG.normal(size=(2000, 3)).astype(np.float32)
    s = sg.samplerCube(sg.TextureCube.from_packed(words, fmt), NEAREST)
    theirs = O.sample_target(gl, "samplerCube", O.GL_TEXTURE_CUBE_MAP, [words], NEAREST, directions,
                             lod=0.0, texels=fmt)
    agree(sg.textureLod(s, directions, 0.0), theirs, fmt)
