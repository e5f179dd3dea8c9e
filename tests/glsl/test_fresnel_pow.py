"""Fresnel weight hard cases: the shipped shader (shaders_py/envmap.py fresnel_weight) and
sg.pow for a negative base.

Normalized float32 vectors can give dot(I, N) a hair below -1 (e.g. -1.0000001). The
empirical term (1 + I.N)^power then has a negative base; with a fractional power that is
NaN (GLSL 4.60 §8.2: pow is undefined for x < 0; softgl returns NaN, documented). The
shader clamps, so it never produces NaN.
"""
from types import SimpleNamespace

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

import softgl as sg
from softgl.testing import llvmpipe
from softgl.testing import strategies as gs
from shaders_py.envmap import fresnel_weight

from tests.helpers.hard_cases import F32


def _uniforms(schlick=False, power=5.0):
    return SimpleNamespace(schlick=schlick, ior=F32(1.5), fresnel_offset=F32(0.04),
                           fresnel_scale=F32(0.96), fresnel_power=F32(power))


def _hair_below_minus_one():
    """Pairs of normalized float32 vectors whose float32 dot is < -1 (found by search)."""
    rng = np.random.default_rng(7)
    v = rng.normal(size=(20000, 3)).astype(F32)
    n = sg.normalize(v)
    i = sg.normalize(-v * F32(1.0000001))
    d = sg.dot(i, n)[:, 0]
    pick = d < -1
    assert pick.sum() >= 10, "the search must find such pairs"
    return i[pick], n[pick]


def test_dot_a_hair_below_minus_one_exists():
    """The premise: normalize() in float32 does give |I.N| > 1 for opposite vectors."""
    i, n = _hair_below_minus_one()
    assert (sg.dot(i, n) < -1).all() and (1 + sg.dot(i, n) < 0).all()


@pytest.mark.parametrize("power", [5.0, 0.5, 2.2, 1.0, 0.0])
@pytest.mark.parametrize("schlick", [False, True])
def test_fresnel_weight_never_nan_below_minus_one(schlick, power):
    """fresnel_weight at I.N < -1 is finite, in [0, 1], and equals its value at I.N = -1
    exactly (head-on: offset + scale * 0^power, or Schlick's f0)."""
    i, n = _hair_below_minus_one()
    w = fresnel_weight(i, n, _uniforms(schlick, power))
    assert np.isfinite(w).all() and ((w >= 0) & (w <= 1)).all()
    e = np.array([[0.0, 1.0, 0.0]], F32)                 # dot exactly -1
    head_on = fresnel_weight(-e, e, _uniforms(schlick, power))
    assert (w == head_on).all()


def test_unclamped_formula_would_be_nan():
    """Why the clamp matters: the naive (1 + I.N)^0.5 is NaN there (negative base)."""
    i, n = _hair_below_minus_one()
    assert np.isnan(sg.pow(1.0 + sg.dot(i, n), 0.5)).all()


@pytest.mark.parametrize("x,y", [(-1.0, 0.5), (-1e-7, 0.5), (-8.0, 1 / 3), (-2.0, 2.0),
                                 (-2.0, 3.0), (-0.0, 0.5)])
def test_pow_negative_base(x, y):
    """sg.pow(x < 0, y) is NaN for every y, integral ones included (documented: GLSL leaves
    it undefined; GPUs compute exp2(y log2 x) = NaN). -0.0 is not < 0: pow(-0, 0.5) = 0."""
    r = sg.pow(x, y)
    if x < 0:
        assert np.isnan(r)
    else:
        assert r == 0


def test_pow_negative_base_matches_llvmpipe(gl):
    """llvmpipe also gives NaN for x < 0 (measured, including integral exponents)."""
    x = np.array([[-1.0], [-1e-7], [-8.0], [-2.0]], F32)
    y = np.array([[0.5], [0.5], [1 / 3], [2.0]], F32)
    assert np.isnan(llvmpipe.evaluate("pow(x, y)", {"x": x, "y": y}, 1)).all()
    assert np.isnan(sg.pow(x, y)).all()


def test_pow_zero_base_is_ieee():
    """pow(0, 0) = 1, pow(0, -1) = inf (IEEE, documented); llvmpipe measured 0 for both
    (undefined in GLSL), so shaders must not rely on either."""
    assert sg.pow(0.0, 0.0) == 1 and np.isposinf(sg.pow(0.0, -1.0))


def test_fresnel_glsl_twin_never_nan(gl):
    """The GLSL twin (shaders_py/envmap.glsl) has the same clamp: on llvmpipe it is finite
    and in [0, 1] at I.N < -1, for fractional powers too."""
    i, n = _hair_below_minus_one()
    expr = ("clamp(0.04 + 0.96 * pow(max(1.0 - clamp(-dot(i, n), 0.0, 1.0), 0.0), 0.5), "
            "0.0, 1.0)")
    w = llvmpipe.evaluate(expr, {"i": i, "n": n}, 1)
    assert np.isfinite(w).all() and ((w >= 0) & (w <= 1)).all()


def test_glsl_twin_contains_the_clamp():
    """The twin really does clamp (so the expression above is the shipped one)."""
    from shaders_py import glsl_source
    src = glsl_source("envmap")
    assert "clamp(-dot(i, n), 0.0, 1.0)" in src and "max(1.0 - cos_i, 0.0)" in src


@given(gs.unit_vec3(), gs.floats32(-2e-7, 2e-7), st.sampled_from([5.0, 0.5, 2.2]),
       st.booleans())
def test_property_fresnel_weight_in_unit_interval(n, jitter, power, schlick):
    """For I = -N (1 + jitter) renormalized, or any unit pair: weight finite in [0, 1]."""
    i = sg.normalize(-n * F32(1 + jitter) + F32(jitter))
    w = fresnel_weight(i[None], n[None], _uniforms(schlick, power))
    assert np.isfinite(w).all() and 0 <= float(w[0, 0]) <= 1
