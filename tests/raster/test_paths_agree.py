"""The numba fast path against the numpy reference path on random triangles (hypothesis)."""
import numpy as np
from hypothesis import given
from hypothesis import strategies as st

from softgl.testing import assert_bits_equal

from tests.helpers.raster import render

W, H = 37, 29


@st.composite
def scenes(draw):
    seed = draw(st.integers(0, 2**32 - 1))
    rng = np.random.default_rng(seed)
    m = draw(st.integers(1, 12))
    w = rng.uniform(0.2, 2.0, (3 * m, 1))
    ndc = rng.uniform(-1.5, 1.5, (3 * m, 2))
    if draw(st.booleans()):                       # fill-rule ties: half-pixel lattice
        ndc = np.round((ndc + 1) * [W, H]) / [W, H] - 1
    z = rng.uniform(-1.3, 1.3, (3 * m, 1))        # some vertices beyond near/far: clipping
    pos = np.concatenate([ndc * w, z * w, w], 1).astype(np.float32)
    color = rng.random((3 * m, 4)).astype(np.float32)
    options = draw(st.sampled_from([{}, {"blend": "alpha", "depth_test": False},
                                    {"blend": "additive"}, {"depth_func": "greater"},
                                    {"cull_face": "back"}]))
    return pos, color, options


@given(scenes())
def test_fast_and_reference_paths_agree(scene):
    pos, color, options = scene
    fast = render(pos, W, H, "numba", attrs={"a_color": color}, **options)
    ref = render(pos, W, H, "numpy", attrs={"a_color": color}, **options)
    assert_bits_equal(fast.depth, ref.depth)             # same coverage, same z
    np.testing.assert_array_equal(fast.color[..., 3] != 0, ref.color[..., 3] != 0)
    np.testing.assert_allclose(fast.color, ref.color, rtol=1e-6, atol=1e-6)
