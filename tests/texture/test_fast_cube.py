"""The specialised seamless cube textureGrad (kernels.cube_grad_fast) agrees bit for bit with the
generic kernel and the numpy reference, on hostile directions and derivatives."""
import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

import softgl as sg
from softgl.texture import filter_reference, kernels
from softgl.testing import assert_bits_equal

_RNG = np.random.default_rng(5)
CUBES = [sg.TextureCube(_RNG.random((6, 8, 8, 4)).astype(np.float32), mipmaps=True),
         sg.TextureCube(_RNG.random((6, 2, 2, 3)).astype(np.float32), mipmaps=True)]

SPECIAL = [np.nan, np.inf, -np.inf, 0.0, -0.0, 1e30, -1e30, 1e-45, -1e-45, 0.5, 1.0, -1.0, 1e-3]
f32 = st.one_of(st.floats(-2, 2, width=32), st.sampled_from(SPECIAL), st.floats(width=32))
deriv = st.one_of(st.just(0.0), st.floats(-0.5, 0.5, width=32), st.sampled_from(SPECIAL))

fast_states = st.builds(
    sg.Sampler, min_filter=st.sampled_from(["linear", "linear_mipmap_linear"]), mag_filter=st.just("linear"),
    seamless=st.just(True), lod_bias=st.floats(-3, 3), base_level=st.sampled_from([0, 1]),
    min_lod=st.sampled_from([-1000.0, 0.0, 0.5]), max_lod=st.sampled_from([1000.0, 2.0, 1.25]),
    max_anisotropy=st.sampled_from([1.0, 1.0, 2.0, 4.0, 16.0]))

rows_of = st.lists(st.tuples(*([f32] * 3 + [deriv] * 6 + [st.floats(-20, 20, width=32)])), min_size=1, max_size=40)


def _arrays(rows):
    a = np.array(rows, np.float32)
    return np.ascontiguousarray(a[:, 0:3]), np.ascontiguousarray(a[:, 3:9]), a[:, 9].copy()


@settings(max_examples=200, deadline=None)
@given(smp=fast_states, cube=st.sampled_from(range(len(CUBES))), rows=rows_of)
def test_fast_cube_matches_generic_kernel_and_reference(smp, cube, rows):
    s = sg.samplerCube(CUBES[cube], smp)
    ints, fs = s.state
    assert kernels.fast_cube_grad_applies(ints)
    t = s.texture
    R, g, bias = _arrays(rows)
    outs = []
    for kern in (kernels._kernel_cube_grad_fast, kernels._kernel_cube_grad):
        out = np.empty((len(R), 4), np.float32)
        kern(t.data, t.offsets, t.sizes, ints, fs, R, np.zeros(0, np.float32), g, bias, out)
        outs.append(out)
    with np.errstate(all="ignore"):
        ref = filter_reference.sample(t, s.sampler, R, None, g[:, :3], g[:, 3:], bias)
    assert_bits_equal(outs[0], outs[1])
    assert_bits_equal(outs[0], ref)


@pytest.mark.parametrize("spec", [dict(min_filter="linear_mipmap_linear", seamless=False),
                                  dict(min_filter="linear_mipmap_linear", approximate_lod=True),
                                  dict(min_filter="nearest_mipmap_linear"),
                                  dict(min_filter="linear", mag_filter="nearest")])
def test_other_cube_states_take_the_generic_kernel(spec):
    s = sg.samplerCube(CUBES[0], sg.Sampler(**spec))
    assert not kernels.fast_cube_grad_applies(s.state[0])


def test_2d_never_takes_the_fast_cube_kernel():
    s = sg.sampler2D(sg.Texture2D(_RNG.random((4, 4, 4)).astype(np.float32)), sg.Sampler(min_filter="linear"))
    assert not kernels.fast_cube_grad_applies(s.state[0])
