"""The generated per-state kernels (softgl.texture.specialize) agree bit for bit with the numpy
reference (filter_reference), in every mode and storage format, on hostile inputs.

Bit for bit: the float32 results compared as uint32 (-0.0 and 0.0 differ, NaN payloads count).
"""
import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

import softgl as sg
from softgl.enums import MAG_FILTERS, MIN_FILTERS, WRAP_MODES
from softgl.texture import filter_reference, specialize

_RNG = np.random.default_rng(11)
TEXTURES = [sg.Texture2D(_RNG.random((12, 7, 4)).astype(np.float32), mipmaps=True),
            sg.Texture2D(_RNG.integers(0, 256, (16, 16, 4), np.uint8), mipmaps=True, srgb=True),
            sg.Texture2D(_RNG.random((1, 5, 2)).astype(np.float16), mipmaps=True)]
CUBES = [sg.TextureCube(_RNG.random((6, 8, 8, 4)).astype(np.float32), mipmaps=True),
         sg.TextureCube(_RNG.integers(0, 256, (6, 2, 2, 3), np.uint8), mipmaps=True)]

SPECIAL = [np.nan, np.inf, -np.inf, 0.0, -0.0, 1e30, -1e30, 1e-45, -1e-45, 0.5, 1.0, -1.0,
           2.0 ** 30, 3e9, -3e9]
f32 = st.one_of(st.floats(width=32, allow_nan=True, allow_infinity=True),
                st.floats(-4, 4, width=32), st.sampled_from(SPECIAL))
deriv = st.one_of(st.just(0.0), st.just(np.inf), st.just(np.nan), st.floats(-1, 1, width=32),
                  st.floats(width=32), st.sampled_from(SPECIAL))
states = st.builds(
    sg.Sampler, min_filter=st.sampled_from(MIN_FILTERS), mag_filter=st.sampled_from(MAG_FILTERS),
    wrap_s=st.sampled_from(WRAP_MODES), wrap_t=st.sampled_from(WRAP_MODES),
    border_color=st.sampled_from([(0.1, 0.2, 0.3, 0.4), (-0.0, 2.0, -5.0, 1.0)]),
    lod_bias=st.floats(-3, 3), base_level=st.sampled_from([0, 1]),
    min_lod=st.sampled_from([-1000.0, 0.0, 0.5]), max_lod=st.sampled_from([1000.0, 2.0, 1.25]),
    max_anisotropy=st.sampled_from([1.0, 1.5, 2.0, 16.0]), seamless=st.booleans(),
    approximate_lod=st.booleans())


def bits(a):
    return np.asarray(a, np.float32).view(np.uint32)


def run_both(s, P, lod=None, g=None, bias=None, offset=(0, 0)):
    """specialize.sample and filter_reference.sample on the same lookups."""
    n, dim = P.shape
    bias = np.zeros(n, np.float32) if bias is None else bias
    fast = np.empty((n, 4), np.float32)
    specialize.sample(s, P, lod, g, bias, fast, offset)
    with np.errstate(all="ignore"):
        ref = filter_reference.sample(s.texture, s.sampler, P, lod, None if g is None else g[:, :dim],
                                      None if g is None else g[:, dim:], bias, offset)
    return fast, ref


def rows(n, dim, grad):
    cols = [f32] * dim + ([deriv] * (2 * dim) if grad else [st.floats(-3, 8, width=32) | st.sampled_from(SPECIAL)])
    return st.lists(st.tuples(*cols, st.floats(-20, 20, width=32)), min_size=1, max_size=n)


@settings(max_examples=80, deadline=None)
@given(smp=states, data=st.data(), cube=st.booleans(), grad=st.booleans())
def test_every_mode_matches_the_reference(smp, data, cube, grad):
    dim = 3 if cube else 2
    tex = data.draw(st.sampled_from(CUBES if cube else TEXTURES))
    s = (sg.samplerCube if cube else sg.sampler2D)(tex, smp)
    a = np.array(data.draw(rows(24, dim, grad)), np.float32)
    P, extra, bias = np.ascontiguousarray(a[:, :dim]), np.ascontiguousarray(a[:, dim:-1]), a[:, -1].copy()
    offset = (0, 0) if cube else data.draw(st.sampled_from([(0, 0), (0, 0), (-8, 7), (3, 0)]))
    fast, ref = run_both(s, P, None if grad else extra[:, 0].copy(), extra if grad else None, bias, offset)
    np.testing.assert_array_equal(bits(fast), bits(ref))


FORMATS = [np.uint8, np.uint16, np.int8, np.int16, np.float16, np.float32]


@pytest.mark.parametrize("dtype", FORMATS)
@pytest.mark.parametrize("channels", [1, 2, 3, 4])
def test_every_storage_format_decodes_as_the_reference(dtype, channels):
    rng = np.random.default_rng(channels)
    if np.dtype(dtype).kind in "iu":
        info = np.iinfo(dtype)
        img = rng.integers(info.min, info.max, (9, 6, channels), endpoint=True).astype(dtype)
    else:
        img = (rng.normal(0, 100, (9, 6, channels))).astype(dtype)
        img.flat[:3] = [np.nan, -0.0, np.inf]
    srgb = dtype == np.uint8 and channels >= 3
    tex = sg.Texture2D(img, mipmaps=True, srgb=srgb)
    P = rng.uniform(-1, 2, (300, 2)).astype(np.float32)
    for smp in (sg.Sampler(min_filter="nearest", mag_filter="nearest"),
                sg.Sampler(min_filter="linear_mipmap_linear", wrap_s="clamp_to_border")):
        s = sg.sampler2D(tex, smp)
        fast, ref = run_both(s, P, lod=rng.uniform(-1, 4, 300).astype(np.float32))
        np.testing.assert_array_equal(bits(fast), bits(ref))
    np.testing.assert_array_equal(bits(tex.level(0)), bits(tex.format.decode(img)))


@settings(max_examples=30, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), aniso=st.sampled_from([1.0, 4.0]), approx=st.booleans(),
       pool=st.lists(st.tuples(deriv, deriv, deriv, deriv), min_size=1, max_size=4))
def test_a_run_of_equal_derivatives_reuses_log2_exactly(seed, aniso, approx, pool):
    """Lookups of equal rho share one log2 within a thread's chunk, across chunks too."""
    rng = np.random.default_rng(seed)
    n = 1541
    P = rng.uniform(-3, 4, (n, 2)).astype(np.float32)
    P[::7] = np.float32(np.nan)
    g = np.array(pool, np.float32)[np.repeat(rng.integers(0, len(pool), n // 3 + 1), 3)[:n]]
    bias = rng.choice(np.array([0, -0.0, 0.5, -2, 40], np.float32), n)
    s = sg.sampler2D(TEXTURES[0], sg.Sampler(min_filter="linear_mipmap_linear", max_anisotropy=aniso,
                                             approximate_lod=approx))
    fast, ref = run_both(s, P, g=g, bias=bias)
    np.testing.assert_array_equal(bits(fast), bits(ref))


def test_one_row_of_lod_bias_or_derivatives_serves_every_lookup():
    s = sg.sampler2D(TEXTURES[1], sg.Sampler(min_filter="linear_mipmap_linear"))
    P = _RNG.uniform(0, 1, (100, 2)).astype(np.float32)
    dx, dy = np.float32([0.05, 0.01]), np.float32([0.0, 0.2])
    np.testing.assert_array_equal(bits(sg.textureGrad(s, P, dx, dy)),
                                  bits(sg.textureGrad(s, P, np.tile(dx, (100, 1)), np.tile(dy, (100, 1)))))
    np.testing.assert_array_equal(bits(sg.textureLod(s, P, 1.5)),
                                  bits(sg.textureLod(s, P, np.full((100, 1), 1.5, np.float32))))


def test_states_share_kernels_where_only_run_time_values_differ():
    a = specialize.state_of(TEXTURES[0], sg.Sampler(min_filter="linear", wrap_s="mirrored_repeat",
                                                    lod_bias=1, border_color=(1, 0, 0, 1)), "lod")
    b = specialize.state_of(TEXTURES[0], sg.Sampler(min_filter="linear", wrap_s="clamp_to_border"), "lod")
    assert a == b
    assert a != specialize.state_of(TEXTURES[0], sg.Sampler(min_filter="linear", wrap_s="repeat"), "lod")
    assert specialize.state_of(TEXTURES[0], sg.Sampler(), "grad").pot is False
    assert specialize.state_of(TEXTURES[1], sg.Sampler(), "grad").pot is True


def test_the_kernel_holds_only_its_state_arithmetic():
    src = specialize.source(specialize.state_of(TEXTURES[1], sg.Sampler(min_filter="nearest", mag_filter="nearest"),
                                                "lod")).split("def kernel")[1]
    assert "mip_plan_numba" not in src and "w00" not in src and "wrap_numba" not in src
    assert "& (w - 1)" in src                      # REPEAT on a power-of-two texture: a mask
    trilinear = specialize.source(specialize.state_of(CUBES[0], sg.Sampler(min_filter="linear_mipmap_linear"), "grad"))
    assert "mip_plan_numba(lam, 9987, 9729" in trilinear and "_seamless_bilinear" in trilinear
