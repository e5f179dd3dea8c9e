"""Texture-coordinate and LOD hard cases (GL 4.6 §8.14.1-§8.15, Table 8.20).

2D lookups on a texel-coded 4x4 texture (A = (4 j + i) / 16 names the texel). The
expected texel is computed independently here: u = float32(s * w), i = floor(u),
wrapped by Table 8.20 in integers.
"""
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

import softgl as sg
from softgl.testing import strategies as gs
from softgl.testing import assert_bits_equal

from tests.helpers.hard_cases import F32, level_coded, texel_coded_2d

W = 4
IMG = texel_coded_2d(W, W)
WRAPS = {"repeat": sg.REPEAT, "mirrored_repeat": sg.MIRRORED_REPEAT}
T_ROW = 0.375                        # v = 1.5: row j = 1 for NEAREST, exact centre for LINEAR


def _smp(wrap, filt="nearest", **kw):
    return sg.Sampler(min_filter=filt, mag_filter=filt, wrap_s=wrap, wrap_t=wrap, **kw)


def _lookup(s, smp, backend="numba", img=IMG, lod=0.0):
    P = np.stack([np.asarray(s, F32), np.full(len(s), T_ROW, F32)], 1)
    with sg.use_backend(backend):
        return sg.textureLod(sg.sampler2D(sg.Texture2D(img), smp), P, lod)


def _texel_index(s, wrap):
    """Table 8.20 in integers on i = floor(float32(s) * w)."""
    i = np.floor(np.asarray(s, F32) * F32(W)).astype(np.int64)
    if wrap == sg.REPEAT:
        return np.mod(i, W)
    m = np.mod(i, 2 * W) - W
    return (W - 1) - np.where(m >= 0, m, -(1 + m))


LARGE = [2.0 ** 16 + 0.3, 1e7, 1e7 + 1, -0.3, -2.0 ** 16 - 0.3, -1e7, 3.7, -3.7, 2.0 ** 23 + 1]


@pytest.mark.parametrize("wrap", WRAPS.values(), ids=WRAPS.keys())
def test_large_and_negative_coordinates_nearest(wrap):
    """s = 2^16 + 0.3 (float32 65536.296875), 1e7, negatives: the Table 8.20 texel of
    floor(float32(s) w) -- float32 s has already lost the fraction at 1e7 (texel 0)."""
    out = _lookup(LARGE, _smp(wrap))
    assert (out[:, 3] * 16).astype(int).tolist() == (4 + _texel_index(LARGE, wrap)).tolist()


@pytest.mark.parametrize("wrap", WRAPS.values(), ids=WRAPS.keys())
def test_large_coordinates_match_llvmpipe(gl, wrap):
    """llvmpipe agrees (measured) for NEAREST and LINEAR at these magnitudes, 1e-6."""
    from softgl.testing import llvmpipe_texture as gl_oracle
    P = np.stack([np.array(LARGE, F32), np.full(len(LARGE), T_ROW, F32)], 1)
    for filt in ("nearest", "linear"):
        smp = _smp(wrap, filt)
        theirs = gl_oracle.sample_2d(gl, [IMG], smp, P, lod=0.0)
        np.testing.assert_allclose(_lookup(LARGE, smp), theirs, atol=1e-6)


def test_repeat_is_periodic_at_2_16_plus_0_3():
    """REPEAT LINEAR at 65536.296875 equals the lookup at its exact fraction 0.296875."""
    a = _lookup([2.0 ** 16 + 0.3], _smp(sg.REPEAT, "linear"))
    b = _lookup([float(F32(2.0 ** 16 + 0.3)) - 65536], _smp(sg.REPEAT, "linear"))
    assert_bits_equal(a, b)


BOUNDARIES = [k / W for k in range(-8, 9)]


@pytest.mark.parametrize("wrap", WRAPS.values(), ids=WRAPS.keys())
def test_exactly_on_texel_boundaries_nearest(wrap):
    """s = k / w exactly: NEAREST takes floor(u) = k, wrapped (the texel to the right)."""
    out = _lookup(BOUNDARIES, _smp(wrap))
    assert (out[:, 3] * 16).astype(int).tolist() == (4 + _texel_index(BOUNDARIES, wrap)).tolist()


def test_texel_centres_linear_are_exact_texels():
    """s = (i + 1/2) / w: LINEAR has alpha = 0, the texel's value exactly (no blending)."""
    s = [(i + 0.5) / W for i in range(-4, 8)]
    out = _lookup(s, _smp(sg.REPEAT, "linear"))
    assert_bits_equal(out, IMG[1, _texel_index(s, sg.REPEAT)])


def test_texel_boundaries_match_llvmpipe_except_mirrored_ones(gl):
    """Measured: llvmpipe agrees on every boundary for REPEAT; for MIRRORED_REPEAT it
    mirrors the float coordinate before flooring, so on boundaries inside mirrored
    periods (s = k/4 with floor(s) odd, e.g. s = 1.25) it takes the texel on the other
    side. softgl follows Table 8.20 (integer mirror of floor(u))."""
    from softgl.testing import llvmpipe_texture as gl_oracle
    P = np.stack([np.array(BOUNDARIES, F32), np.full(len(BOUNDARIES), T_ROW, F32)], 1)
    smp = _smp(sg.REPEAT)
    assert_bits_equal(_lookup(BOUNDARIES, smp), gl_oracle.sample_2d(gl, [IMG], smp, P, lod=0.0))
    smp = _smp(sg.MIRRORED_REPEAT)
    ours, theirs = _lookup(BOUNDARIES, smp), gl_oracle.sample_2d(gl, [IMG], smp, P, lod=0.0)
    s = np.array(BOUNDARIES)
    mirrored_inner = (np.floor(s) % 2 == 1) & (s != np.floor(s))
    assert_bits_equal(ours[~mirrored_inner], theirs[~mirrored_inner])
    assert (ours[mirrored_inner, 3] != theirs[mirrored_inner, 3]).all()


@pytest.mark.parametrize("wrap", ["repeat", "mirrored_repeat", "clamp_to_edge",
                                  "clamp_to_border", "mirror_clamp_to_edge"])
@pytest.mark.parametrize("filt", ["nearest", "linear"])
def test_nan_and_inf_coordinates(wrap, filt):
    """NaN s reads as s = 0 and +-Inf as +-2^30 (softgl's documented rule; GL leaves them
    undefined, llvmpipe returns NaN for LINEAR -- measured); never NaN out, results in
    the texels' hull (or the border), other lanes untouched."""
    smp = _smp(wrap, filt, border_color=(0.5, 0.5, 0.5, 0.5))
    s = [np.nan, np.inf, -np.inf, 0.3]
    out = _lookup(s, smp)
    assert np.isfinite(out).all()
    assert_bits_equal(out[0], _lookup([0.0], smp)[0])
    assert_bits_equal(out[1:3], _lookup([2.0 ** 30, -2.0 ** 30], smp))
    assert_bits_equal(out[3], _lookup([0.3], smp)[0])
    assert ((out >= 0) & (out <= 1)).all()


# ---- LOD ----

LEVELS = level_coded(16, 5)                      # R = level / 8


def _grad(dx, smp, backend="numba"):
    dx = np.asarray(dx, F32)
    P = np.full((len(dx), 2), 0.3, F32)
    with sg.use_backend(backend):
        return sg.textureGrad(sg.sampler2D(sg.Texture2D(LEVELS), smp), P, dx, np.zeros_like(dx))


TRILINEAR = sg.Sampler(min_filter="linear_mipmap_linear", mag_filter="nearest")


def test_zero_derivatives_magnify():
    """dP = 0: rho = 0, lambda = log2(0) = -inf, clamped to min_lod: magnification, the mag
    filter (NEAREST here) on level 0."""
    out = _grad([[0, 0]], TRILINEAR)
    assert out[0, 0] == 0 and out[0, 1] == 0.25     # level 0, column floor(0.3 * 16) = 4


def test_inf_derivatives_take_the_last_level():
    """dP = inf (or 1e30, whose square overflows): lambda = +inf, clamped to max_lod:
    the smallest level (GL eq. 8.6 clamps; llvmpipe measured level 0 instead)."""
    out = _grad([[np.inf, 0], [1e30, 1e30]], TRILINEAR)
    assert (out[:, 0] == 4 / 8).all()


def test_nan_derivatives_read_lambda_zero():
    """NaN derivatives: lambda_base NaN reads as 0 (softgl's documented rule; llvmpipe
    measured the same level 0 result): magnified, level 0."""
    out = _grad([[np.nan, 0], [np.nan, np.nan]], TRILINEAR)
    assert (out[:, 0] == 0).all() and (out[:, 1] == 0.25).all()


def test_degenerate_derivatives_paths_agree():
    dx = [[0, 0], [np.inf, 0], [np.nan, 0], [1e30, 1e30], [1e-30, 0], [-np.inf, np.nan]]
    for smp in (TRILINEAR, sg.Sampler(min_filter="linear_mipmap_linear", max_anisotropy=8)):
        assert_bits_equal(_grad(dx, smp, "numba"), _grad(dx, smp, "numpy"))


def test_zero_and_nan_derivatives_match_llvmpipe(gl):
    from softgl.testing import llvmpipe_texture as gl_oracle
    dx = np.array([[0, 0], [np.nan, 0], [1e-30, 0]], F32)
    P = np.full((3, 2), 0.3, F32)
    theirs = gl_oracle.sample_2d(gl, LEVELS, TRILINEAR, P, dx=dx, dy=np.zeros_like(dx), call="grad")
    assert_bits_equal(_grad(dx, TRILINEAR), theirs)


def _level_at(lam, min_filter="nearest_mipmap_nearest", mag="linear", backend="numba"):
    lam = np.asarray(lam, F32)
    P = np.full((len(lam), 2), 0.3, F32)
    smp = sg.Sampler(min_filter=min_filter, mag_filter=mag)
    with sg.use_backend(backend):
        return sg.textureLod(sg.sampler2D(sg.Texture2D(LEVELS), smp), P, lam[:, None])[:, 0] * 8


def test_nearest_mipmap_level_rounding_around_one_and_a_half():
    """§8.14.3: d = ceil(lambda + 1/2) - 1. lambda = 1.5 - 1e-5 -> 1, 1.5 -> 1 (the spec
    rounds half down; llvmpipe measured level 2 at exactly 1.5), 1.5 + 1e-5 -> 2."""
    for backend in ("numba", "numpy"):
        assert _level_at([1.5 - 1e-5, 1.5, 1.5 + 1e-5], backend=backend).tolist() == [1, 1, 2]


def test_nearest_mipmap_level_one_ulp_above_one_and_a_half():
    """lambda = nextafter(1.5, 2) = 1.50000012: exactly, ceil(2.00000012) - 1 = 2; likewise
    lambda = nextafter(0.5, 1) (minified, as lambda > c = 0.5): ceil(1.00000006) - 1 = 1."""
    lams = [np.nextafter(F32(1.5), F32(2)), np.nextafter(F32(0.5), F32(1))]
    for backend in ("numba", "numpy"):
        assert _level_at(lams, backend=backend).tolist() == [2, 1]


def test_linear_mipmap_blend_at_one_and_a_half():
    """NEAREST_MIPMAP_LINEAR at lambda = 1.5 +- 1e-5: levels 1 and 2 blended by frac(lambda)."""
    lam = np.array([1.5 - 1e-5, 1.5, 1.5 + 1e-5], F32)
    got = _level_at(lam, "nearest_mipmap_linear")
    np.testing.assert_allclose(got, 1 + (lam - 1), rtol=0, atol=2e-6)


def test_magnification_threshold_c_is_half_for_linear_mag_nearest_mipmap_min():
    """§8.15: c = 0.5 when mag = LINEAR and min = NEAREST_MIPMAP_{NEAREST,LINEAR}: lambda in
    (0, 0.5] is magnification (bilinear level 0); just above 0.5 it is minified.
    With min = LINEAR_MIPMAP_LINEAR, c = 0: lambda = 0.25 is already minification.
    (llvmpipe measured c = 0 in every case: it blends levels 0 and 1 at lambda = 0.25.)"""
    lam = [0.25, 0.5, 0.5 + 1e-5]
    assert _level_at(lam, "nearest_mipmap_linear").tolist()[:2] == [0, 0]
    assert _level_at(lam, "nearest_mipmap_linear")[2] > 0.5
    assert _level_at(lam, "nearest_mipmap_nearest").tolist() == [0, 0, 1]
    np.testing.assert_allclose(_level_at([0.25], "linear_mipmap_linear"), [0.25], atol=1e-6)
    smp = sg.Sampler(min_filter="nearest_mipmap_linear", mag_filter="linear")
    assert smp.mag_threshold == 0.5
    assert sg.Sampler(min_filter="linear_mipmap_linear", mag_filter="linear").mag_threshold == 0
    assert sg.Sampler(min_filter="nearest_mipmap_linear", mag_filter="nearest").mag_threshold == 0


# ---- properties ----

@given(gs.texture_images(6), gs.sampler_states(mipmaps=False),
       gs.vec(2, -1e7, 1e7, allow_nan=True, batch=5), st.booleans())
def test_property_results_in_hull_no_nan_paths_agree(img, smp, P, use_lod):
    """Any image, wrap and filter, coordinates up to 1e7 and NaN/Inf: no NaN, every result
    within [min, max] of the texels and the border colour, numba == numpy bit for bit,
    and each lane equals its lookup alone (no leaks between lanes)."""
    tex = sg.sampler2D(sg.Texture2D(img), smp)
    fast = sg.textureLod(tex, P, 0.0)
    with sg.use_backend("numpy"):
        ref = sg.textureLod(tex, P, 0.0)
    assert_bits_equal(fast, ref)
    decoded = tex.texture.data
    border = np.asarray(tex.texture.format.decode_border(smp.border_color), F32)
    lo = np.minimum(decoded.min(0), border) - 1e-6
    hi = np.maximum(decoded.max(0), border) + 1e-6
    assert np.isfinite(fast).all() and (fast >= lo).all() and (fast <= hi).all()
    assert_bits_equal(fast[2:3], sg.textureLod(tex, P[2:3], 0.0))


@given(gs.vec(2, -1e3, 1e3, allow_nan=True, batch=3), gs.vec(2, -1e3, 1e3, allow_nan=True, batch=3),
       st.sampled_from([1.0, 4.0, 16.0]))
def test_property_degenerate_gradients_never_nan(dx, dy, aniso):
    """textureGrad with arbitrary (NaN-bearing) derivatives: finite, in the mip levels'
    hull, numba == numpy."""
    smp = sg.Sampler(min_filter="linear_mipmap_linear", max_anisotropy=aniso)
    tex = sg.sampler2D(sg.Texture2D(LEVELS), smp)
    P = np.full((3, 2), 0.3, F32)
    fast = sg.textureGrad(tex, P, dx, dy)
    with sg.use_backend("numpy"):
        assert_bits_equal(fast, sg.textureGrad(tex, P, dx, dy))
    assert np.isfinite(fast).all() and (fast >= 0).all() and (fast <= 1).all()
