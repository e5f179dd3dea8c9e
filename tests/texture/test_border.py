"""Border colour clamping, GL 4.6 §8.14.2: "border values are clamped before they are used,
according to the format in which texture components are stored": to [0, 1] for unsigned
normalized formats, to the representable range for floating-point ones.

Measured against llvmpipe on 2D textures (RGBA8 and RGBA16F, CLAMP_TO_BORDER, NEAREST and
LINEAR, 400 lookups around the texture): RGBA16F NEAREST matches exactly, LINEAR within
2.4e-7 (the rounding of llvmpipe's bilinear weights, as in test_llvmpipe_texture); RGBA8 NEAREST within 1 ulp
(llvmpipe decodes unorm8 as c * float32(1/255), softgl as the correctly rounded c / 255),
LINEAR within 4e-3 (llvmpipe filters RGBA8 with 8-bit fixed-point weights). Before the clamp
the RGBA8 border (2, -1, 0.5, 1.5) came back unclamped: errors of 1.0 under NEAREST and LINEAR.
Cube maps are checked against the spec only: llvmpipe samples a non-seamless cube map with
CLAMP_TO_BORDER as if it were CLAMP_TO_EDGE (it never reads the border colour; measured:
within 1.8e-6 of softgl's CLAMP_TO_EDGE), which GL 4.6 §8.13.1 allows only for seamless ones.
"""
import numpy as np
import pytest
from hypothesis import given, strategies as st

import softgl as sg
from softgl.testing import llvmpipe_texture as gl_oracle

BORDER = (2.0, -1.0, 0.5, 1.5)
_RNG = np.random.default_rng(5)
IMAGE8 = _RNG.integers(0, 256, (8, 8, 4), dtype=np.uint8)
FACES8 = _RNG.integers(0, 256, (6, 8, 8, 4), dtype=np.uint8)
#: llvmpipe's unorm8 decode (NEAREST: 1 ulp of 1) and bilinear weights (8-bit for RGBA8)
TOLERANCE = {("nearest", np.uint8): 1.2e-7, ("linear", np.uint8): 4e-3,
             ("nearest", np.float16): 0.0, ("linear", np.float16): 5e-7}


def test_spec_clamps_per_format():
    expected = {np.uint8: [1, 0, 0.5, 1], np.float16: [2, -1, 0.5, 1.5], np.float32: [2, -1, 0.5, 1.5]}
    for dtype, want in expected.items():
        fmt = sg.Texture2D(np.zeros((1, 1, 4), dtype)).format
        np.testing.assert_array_equal(fmt.decode_border(BORDER), np.float32(want))
    f16 = sg.Texture2D(np.zeros((1, 1, 4), np.float16)).format
    np.testing.assert_array_equal(f16.decode_border((1e6, -1e6, 0, 1)), [65504, -65504, 0, 1])
    f32 = sg.Texture2D(np.zeros((1, 1, 4), np.float32)).format
    big = f32.decode_border((1e39, -1e39, 0, 1))
    assert np.isfinite(big).all() and big[0] == np.finfo(np.float32).max


@pytest.mark.parametrize("backend", ["numba", "numpy"])
def test_unorm_linear_at_the_edge_stays_in_range(backend):
    smp = sg.Sampler(min_filter="linear", mag_filter="linear", wrap_s="clamp_to_border",
                     wrap_t="clamp_to_border", border_color=BORDER)
    with sg.use_backend(backend):
        out = sg.textureLod(sg.sampler2D(sg.Texture2D(IMAGE8), smp), np.zeros((1, 2), np.float32), 0.0)
    assert ((out >= 0) & (out <= 1)).all(), out


@pytest.mark.parametrize("backend", ["numba", "numpy"])
def test_cube_border_is_clamped_at_a_face_edge(backend):
    """LINEAR at s = 0 on face +Z, t on the centre of row 3: half border, half texel (0, 3)."""
    smp = sg.Sampler(min_filter="linear", mag_filter="linear", wrap_s="clamp_to_border",
                     wrap_t="clamp_to_border", border_color=BORDER, seamless=False)
    cube = sg.TextureCube(FACES8)
    with sg.use_backend(backend):
        out = sg.textureLod(sg.samplerCube(cube, smp), np.array([[-1, 0.125, 1]], np.float32), 0.0)
    expected = np.float32(0.5) * np.float32([1, 0, 0.5, 1]) + np.float32(0.5) * cube.level(0, 4)[3, 0]
    np.testing.assert_array_equal(out[0], expected)


@pytest.mark.parametrize("dtype", [np.uint8, np.float16])
@pytest.mark.parametrize("filt", ["nearest", "linear"])
def test_2d_border_matches_llvmpipe(gl, dtype, filt):
    smp = sg.Sampler(min_filter=filt, mag_filter=filt, wrap_s="clamp_to_border",
                     wrap_t="clamp_to_border", border_color=BORDER)
    image = IMAGE8 if dtype == np.uint8 else (IMAGE8 / 64.0).astype(np.float16)
    P = _RNG.uniform(-0.3, 1.3, (400, 2)).astype(np.float32)
    ours = sg.textureLod(sg.sampler2D(sg.Texture2D(image), smp), P, 0.0)
    theirs = gl_oracle.sample_2d(gl, [image], smp, P, lod=0.0)
    err = np.abs(ours - theirs).max()
    assert err <= TOLERANCE[filt, dtype], err


borders = st.tuples(*[st.floats(-1e6, 1e6, width=32)] * 4)


@given(border=borders, dtype=st.sampled_from([np.uint8, np.float16, np.float32]),
       filt=st.sampled_from(["nearest", "linear"]), cube=st.booleans(), seed=st.integers(0, 2**32 - 1))
def test_fast_path_matches_reference_on_any_border(border, dtype, filt, cube, seed):
    rng = np.random.default_rng(seed)
    image = rng.integers(0, 256, (6 if cube else 1, 4, 4, 4)).astype(dtype)
    smp = sg.Sampler(min_filter=filt, mag_filter=filt, wrap_s="clamp_to_border",
                     wrap_t="clamp_to_border", border_color=border, seamless=False)
    s = sg.samplerCube(sg.TextureCube(image), smp) if cube else sg.sampler2D(sg.Texture2D(image[0]), smp)
    P = (rng.normal(size=(64, 3)) if cube else rng.uniform(-0.5, 1.5, (64, 2))).astype(np.float32)
    fast = sg.textureLod(s, P, 0.0)
    with sg.use_backend("numpy"):
        ref = sg.textureLod(s, P, 0.0)
    np.testing.assert_array_equal(fast, ref)
