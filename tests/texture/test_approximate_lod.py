"""Sampler(approximate_lod=True) reproduces llvmpipe's level of detail: 0.5 * fastlog2(rho^2).

The LOD is read back directly: every texel of level d holds the value d, so a
LINEAR_MIPMAP_LINEAR lookup returns lambda itself wherever 0 < lambda < q. Measured over
3000 textureGrad lookups (derivatives over 2.5 decades, any direction), 2D 64x64 and cube
64x64, against llvmpipe: the exact log2 (the default) differs by up to 0.043 on both, the
approximate LOD by at most 9.5e-7 (2D and cube: float32 rounding of the level blend),
where fastlog2(rho) without the squaring differed by 0.0857 (2D) and 0.0858 (cube).
"""
import numpy as np
import pytest
from hypothesis import given, strategies as st

import softgl as sg
from softgl.texture import lod
from softgl.testing import llvmpipe_texture as gl_oracle

SIZE, N_LEVELS = 64, 7
LEVELS_2D = [np.full((SIZE >> d, SIZE >> d, 4), d, np.float32) for d in range(N_LEVELS)]
LEVELS_CUBE = [np.full((6, SIZE >> d, SIZE >> d, 4), d, np.float32) for d in range(N_LEVELS)]
TOLERANCE = 1e-3


def _lookups(dim, n=3000, seed=3):
    rng = np.random.default_rng(seed)
    P = rng.uniform(0, 1, (n, 2)) if dim == 2 else rng.normal(size=(n, 3))
    scale = 10 ** rng.uniform(-2.5, 0, (n, 1))
    dx, dy = (rng.normal(size=(n, dim)) * scale for _ in "xy")
    return P.astype(np.float32), dx.astype(np.float32), dy.astype(np.float32)


def _lambda_error(gl, cube, approximate):
    """max |lambda_softgl - lambda_llvmpipe| over lookups with 0 < lambda < q on both."""
    smp = sg.Sampler(min_filter="linear_mipmap_linear", approximate_lod=approximate)
    P, dx, dy = _lookups(3 if cube else 2)
    if cube:
        s = sg.samplerCube(sg.TextureCube(LEVELS_CUBE), smp)
        theirs = gl_oracle.sample_cube(gl, LEVELS_CUBE, smp, P, dx=dx, dy=dy, call="grad")[:, 0]
    else:
        s = sg.sampler2D(sg.Texture2D(LEVELS_2D), smp)
        theirs = gl_oracle.sample_2d(gl, LEVELS_2D, smp, P, dx=dx, dy=dy, call="grad")[:, 0]
    ours = sg.textureGrad(s, P, dx, dy)[:, 0]
    inside = (np.minimum(ours, theirs) > 0.01) & (np.maximum(ours, theirs) < N_LEVELS - 1.01)
    assert inside.sum() > 1500
    return np.abs(ours - theirs)[inside].max()


@pytest.mark.parametrize("cube", [False, True], ids=["2d", "cube"])
def test_approximate_lod_matches_llvmpipe(gl, cube):
    assert _lambda_error(gl, cube, approximate=True) <= TOLERANCE


@pytest.mark.parametrize("cube", [False, True], ids=["2d", "cube"])
def test_exact_lod_differs_from_llvmpipe_by_its_log2_only(gl, cube):
    assert 0.03 < _lambda_error(gl, cube, approximate=False) <= 0.0431


def test_fastlog2_is_exact_at_powers_of_two_and_linear_between():
    x = np.float32([0.25, 1, 1.5, 2, 3, 1024, 1536])
    np.testing.assert_array_equal(lod.fastlog2(x), np.float32([-2, 0, 0.5, 1, 1.5, 10, 10.5]))
    np.testing.assert_array_equal(lod.log2(np.float32([2, 8, np.sqrt(8)]), approximate=True),
                                  np.float32([1, 3, 1.5]))


@given(rho=st.floats(0, float(np.float32(1e30)), width=32) | st.sampled_from([np.inf, np.nan, 2.0 ** -140, 2.0 ** -149]))
def test_approximate_log2_on_both_paths(rho):
    ref = lod.log2(np.float32([rho]), approximate=True)[0]
    fast = lod.log2_numba(np.float32(rho), True)
    assert np.float32(fast).tobytes() == ref.tobytes()
