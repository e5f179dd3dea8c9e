"""The numba fast path and the numpy reference agree bit for bit, on random inputs, in every mode.

Tolerance: none (the float32 bits, so -0.0 and 0.0 differ); both evaluate the same float32
operations in the same order, with log2 correctly rounded from float64.
"""
import os
import subprocess
import sys

import numpy as np
from hypothesis import given, strategies as st

import softgl as sg
from softgl.enums import MAG_FILTERS, MIN_FILTERS, WRAP_MODES

_RNG = np.random.default_rng(7)
TEX2D = sg.Texture2D(_RNG.random((12, 7, 4)).astype(np.float32), mipmaps=True)
CUBE = sg.TextureCube(_RNG.random((6, 8, 8, 3)).astype(np.float32), mipmaps=True)

states = st.builds(
    sg.Sampler, min_filter=st.sampled_from(MIN_FILTERS), mag_filter=st.sampled_from(MAG_FILTERS),
    wrap_s=st.sampled_from(WRAP_MODES), wrap_t=st.sampled_from(WRAP_MODES),
    border_color=st.just((0.1, 0.2, 0.3, 0.4)), lod_bias=st.floats(-2, 2),
    max_anisotropy=st.sampled_from([1.0, 2.0, 16.0]), seamless=st.booleans(),
    base_level=st.sampled_from([0, 1]), approximate_lod=st.booleans())


def both(fn):
    fast = fn()
    with sg.use_backend("numpy"):
        ref = fn()
    return fast, ref


@given(smp=states, seed=st.integers(0, 2**32 - 1), cube=st.booleans(), grad=st.booleans())
def test_fast_path_matches_reference(smp, seed, cube, grad):
    rng = np.random.default_rng(seed)
    dim, n = (3, 64) if cube else (2, 64)
    s = (sg.samplerCube(CUBE, smp) if cube else sg.sampler2D(TEX2D, smp))
    P = rng.uniform(-2, 3, (n, dim)).astype(np.float32)
    P[:4] = np.round(P[:4])                                 # ties and exact edges
    if grad:
        dx, dy = (rng.normal(0, 10 ** rng.uniform(-3, 0), (n, dim)).astype(np.float32) for _ in "xy")
        fast, ref = both(lambda: sg.textureGrad(s, P, dx, dy))
    else:
        lod = rng.uniform(-2, 6, (n, 1)).astype(np.float32)
        fast, ref = both(lambda: sg.textureLod(s, P, lod))
    np.testing.assert_array_equal(fast.view(np.uint32), ref.view(np.uint32))


def test_nan_and_inf_inputs_are_defined_on_both_paths():
    smp = sg.Sampler(min_filter="linear_mipmap_linear", max_anisotropy=16)
    bad = np.array([np.nan, np.inf, -np.inf, 0.0, 1e30, -1e-45], np.float32)
    P2 = np.stack(np.meshgrid(bad, bad), -1).reshape(-1, 2)
    P3 = np.stack(np.meshgrid(bad, bad, bad), -1).reshape(-1, 3)
    for s, P in ((sg.sampler2D(TEX2D, smp), P2), (sg.samplerCube(CUBE, smp), P3)):
        for call in (lambda: sg.textureGrad(s, P, P, P[::-1]), lambda: sg.textureLod(s, P, P[:, :1])):
            fast, ref = both(call)
            np.testing.assert_array_equal(fast.view(np.uint32), ref.view(np.uint32))
            assert np.isfinite(fast).all()


def test_nan_inputs_under_numba_boundscheck():
    code = ("import numpy as np, softgl as sg\n"
            "from tests.texture.test_paths_agree import test_nan_and_inf_inputs_are_defined_on_both_paths as t\n"
            "t()\n")
    env = dict(os.environ, NUMBA_BOUNDSCHECK="1", NUMBA_CACHE_DIR="/tmp/softgl-boundscheck-cache")
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    run = subprocess.run([sys.executable, "-c", code], env=env, cwd=root, capture_output=True, text=True,
                         timeout=300)
    assert run.returncode == 0, run.stderr[-2000:]
