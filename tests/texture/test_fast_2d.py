"""The specialised 2D textureGrad kernel (kernels._kernel_2d_grad_fast) agrees bit for bit with
the numpy reference and with the generic kernel, on hostile coordinates and derivatives."""
import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

import softgl as sg
from softgl.texture import filter_reference, kernels
from softgl.testing import assert_bits_equal

_RNG = np.random.default_rng(11)
TEXTURES = [sg.Texture2D(_RNG.random((12, 7, 4)).astype(np.float32), mipmaps=True),
            sg.Texture2D(_RNG.random((16, 16, 4)).astype(np.float32), mipmaps=True),
            sg.Texture2D(_RNG.random((1, 5, 4)).astype(np.float32), mipmaps=True)]

SPECIAL = [np.nan, np.inf, -np.inf, 0.0, -0.0, 1e30, -1e30, 1e-45, -1e-45, 0.5, 1.0, -1.0,
           2.0 ** 30, 3e9, -3e9]
f32 = st.one_of(st.floats(width=32, allow_nan=True, allow_infinity=True),
                st.floats(-4, 4, width=32), st.sampled_from(SPECIAL))
deriv = st.one_of(st.just(0.0), st.just(np.inf), st.just(-np.inf), st.just(np.nan),
                  st.floats(-1, 1, width=32), st.floats(width=32), st.sampled_from(SPECIAL))

fast_states = st.builds(
    sg.Sampler, min_filter=st.sampled_from(["linear", "linear_mipmap_linear"]),
    mag_filter=st.just("linear"),
    wrap_s=st.sampled_from(["repeat", "clamp_to_edge"]), wrap_t=st.sampled_from(["repeat", "clamp_to_edge"]),
    lod_bias=st.floats(-3, 3), base_level=st.sampled_from([0, 1]),
    min_lod=st.sampled_from([-1000.0, 0.0, 0.5]), max_lod=st.sampled_from([1000.0, 2.0, 1.25]),
    max_anisotropy=st.sampled_from([1.0, 1.0, 2.0, 4.0, 16.0]))


def _lookups(n):
    return st.lists(st.tuples(f32, f32, deriv, deriv, deriv, deriv, st.floats(-20, 20, width=32)),
                    min_size=1, max_size=n)


def _run_both(s, rows):
    """sample_kernel (which picks the fast kernel) and filter_reference.sample, with a bias."""
    a = np.array(rows, np.float32)
    P, dx, dy, bias = (np.ascontiguousarray(a[:, 0:2]), np.ascontiguousarray(a[:, 2:4]),
                       np.ascontiguousarray(a[:, 4:6]), a[:, 6].copy())
    t = s.texture
    ints, fs = s.state
    fast = np.empty((len(a), 4), np.float32)
    kernels.sample_kernel(t.data, t.offsets, t.sizes, ints, fs, P, np.zeros(0, np.float32),
                          np.ascontiguousarray(np.concatenate([dx, dy], 1)), bias, fast)
    with np.errstate(all="ignore"):
        ref = filter_reference.sample(t, s.sampler, P, None, dx, dy, bias)
    return fast, ref


@settings(max_examples=300, deadline=None)
@given(smp=fast_states, tex=st.sampled_from(range(len(TEXTURES))), rows=_lookups(40))
def test_fast_kernel_matches_reference(smp, tex, rows):
    s = sg.sampler2D(TEXTURES[tex], smp)
    assert kernels.fast_2d_grad_applies(s.state[0])
    fast, ref = _run_both(s, rows)
    assert_bits_equal(fast, ref)
    assert np.array_equal(fast.view(np.uint32), ref.view(np.uint32))   # -0.0 vs 0.0 too


@settings(max_examples=60, deadline=None)
@given(smp=fast_states, tex=st.sampled_from(range(len(TEXTURES))), seed=st.integers(0, 2**32 - 1),
       pool=st.lists(st.tuples(deriv, deriv, deriv, deriv), min_size=1, max_size=4))
def test_repeated_derivatives_match_reference(smp, tex, seed, pool):
    """Runs of equal derivatives (the kernel reuses log2 of a repeated rho), across chunks."""
    rng = np.random.default_rng(seed)
    n = 3 * kernels._FAST_CHUNK + 5
    P = rng.uniform(-3, 4, (n, 2)).astype(np.float32)
    P[::7] = np.float32(np.nan)
    runs = np.repeat(rng.integers(0, len(pool), n // 3 + 1), 3)[:n]
    d = np.array(pool, np.float32)[runs]
    bias = rng.choice(np.array([0, -0.0, 0.5, -2, 40], np.float32), n)
    rows = np.concatenate([P, d, bias[:, None]], 1)
    fast, ref = _run_both(sg.sampler2D(TEXTURES[tex], smp), rows)
    assert_bits_equal(fast, ref)


@settings(max_examples=100, deadline=None)
@given(smp=fast_states, rows=_lookups(40))
def test_fast_kernel_matches_generic_kernel(smp, rows):
    s = sg.sampler2D(TEXTURES[0], smp)
    a = np.array(rows, np.float32)
    coords, grads, bias = np.ascontiguousarray(a[:, 0:2]), np.ascontiguousarray(a[:, 2:6]), a[:, 6].copy()
    ints, fs = s.state
    t = s.texture
    outs = []
    for kern in (kernels._kernel_2d_grad_fast, kernels._kernel_2d_grad):
        out = np.empty((len(a), 4), np.float32)
        kern(t.data, t.offsets, t.sizes, ints, fs, coords, np.zeros(0, np.float32), grads, bias, out)
        outs.append(out.view(np.uint32))
    assert_bits_equal(outs[0], outs[1])


def test_grid_of_special_values():
    bad = np.array(SPECIAL, np.float32)
    P = np.stack(np.meshgrid(bad, bad), -1).reshape(-1, 2)
    for mn in ("linear", "linear_mipmap_linear"):
        for ws in ("repeat", "clamp_to_edge"):
            s = sg.sampler2D(TEXTURES[0], sg.Sampler(min_filter=mn, wrap_s=ws, wrap_t="repeat"))
            with np.errstate(all="ignore"):
                cases = ((P, P[::-1]), (P[::-1] * 0, P), (P[:, ::-1], P * np.float32(1e-3)))
            for dx, dy in cases:
                with np.errstate(all="ignore"):
                    fast = sg.textureGrad(s, P, dx, dy)
                    with sg.use_backend("numpy"):
                        ref = sg.textureGrad(s, P, dx, dy)
                assert_bits_equal(fast, ref)
                assert np.isfinite(fast).all()


@pytest.mark.parametrize("spec", [dict(min_filter="linear_mipmap_linear", approximate_lod=True),
                                  dict(min_filter="nearest_mipmap_linear"),
                                  dict(min_filter="linear", mag_filter="nearest"),
                                  dict(min_filter="linear", wrap_s="mirrored_repeat"),
                                  dict(min_filter="linear", wrap_t="clamp_to_border")])
def test_other_states_take_the_generic_kernel(spec):
    s = sg.sampler2D(TEXTURES[0], sg.Sampler(**spec))
    assert not kernels.fast_2d_grad_applies(s.state[0])


def test_cube_never_takes_the_fast_kernel():
    cube = sg.TextureCube(_RNG.random((6, 8, 8, 3)).astype(np.float32), mipmaps=True)
    s = sg.samplerCube(cube, sg.Sampler(min_filter="linear_mipmap_linear"))
    assert not kernels.fast_2d_grad_applies(s.state[0])
