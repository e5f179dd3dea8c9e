"""Properties of the common, exponential and trigonometric builtins (GLSL 4.60 §8.1-§8.3)."""
import numpy as np
from hypothesis import given
from hypothesis import strategies as st

import softgl as sg
from softgl.testing import strategies as gs

finite = gs.vec(4, -1e6, 1e6)
positive = gs.vec(4, 1e-3, 1e6)


@given(finite, positive)
def test_mod_takes_the_sign_of_y_and_stays_in_range(x, y):
    m = sg.mod(x, y)
    assert m.dtype == np.float32
    # Range [0, y] up to the rounding of y * floor(x / y), which float32 makes as large as
    # one ulp of x (as on a GPU): mod(807904.44, 1.3) is -0.0625. Where x / y underflows
    # to (-)0 (a subnormal x), floor gives 0 and the formula returns x itself.
    # Float32 arithmetic, not bugs.
    slack = np.spacing(np.abs(x))
    underflow = (x / y == 0) & (x != 0)
    assert (((m >= -slack) & (m <= y + slack)) | (underflow & (m == x))).all()
    # With y < 0 the result is <= 0, with the same slack and the same exception.
    m_neg = sg.mod(x, -y)
    assert ((m_neg <= slack) | (underflow & (m_neg == x))).all()


def test_mod_is_not_fmod():
    assert float(sg.mod(-1.0, 3.0)) == 2.0 and float(np.fmod(-1.0, 3.0)) == -1.0


@given(finite)
def test_fract_is_in_unit_interval(x):
    f = sg.fract(x)
    assert ((f >= 0) & (f <= 1)).all()
    np.testing.assert_array_equal(f, x - np.floor(x))


@given(finite, finite, finite)
def test_clamp_min_greater_than_max_returns_max(x, a, b):
    lo, hi = np.maximum(a, b), np.minimum(a, b)
    np.testing.assert_array_equal(sg.clamp(x, lo, hi), hi)


@given(finite, finite, st.floats(0, 1, width=32))
def test_mix_endpoints_are_exact(x, y, a):
    np.testing.assert_array_equal(sg.mix(x, y, 0.0), x)
    np.testing.assert_array_equal(sg.mix(x, y, 1.0), y)
    np.testing.assert_array_equal(sg.mix(x, y, np.array([True, False, True, False])),
                                  np.where([True, False, True, False], y, x))


@given(gs.vec(4, -5, 5))
def test_smoothstep_is_monotone_and_bounded(x):
    s = sg.smoothstep(-1.0, 2.0, np.sort(x))
    assert ((s >= 0) & (s <= 1)).all() and (np.diff(s) >= 0).all()


def test_smoothstep_with_reversed_edges_evaluates_the_formula():
    np.testing.assert_array_equal(sg.smoothstep(1.0, 0.0, np.array([0.0, 1.0], np.float32)), [1.0, 0.0])


def test_step_edges():
    np.testing.assert_array_equal(sg.step(1.0, np.array([0.5, 1.0, 2.0])), [0.0, 1.0, 1.0])


def test_sign_and_nan():
    np.testing.assert_array_equal(sg.sign(np.array([-2.0, -0.0, 0.0, 3.0])), [-1, 0, 0, 1])
    assert np.isnan(sg.sign(np.float32("nan")))


def test_pow_negative_base_is_nan():
    assert np.isnan(sg.pow(-2.0, 2.0)) and float(sg.pow(2.0, 3.0)) == 8.0


def test_nan_propagates_per_element_without_touching_neighbours():
    x = np.array([[np.nan, 1.0, 2.0], [1.0, 2.0, 3.0]], np.float32)
    for f in (sg.normalize, sg.fract, sg.sqrt, sg.sin, sg.sinh, sg.tanh, sg.exp, sg.log, sg.trunc, sg.round,
              sg.sign, lambda x: sg.modf(x)[0], lambda x: sg.fma(x, x, 1.0),
              lambda x: sg.mul(np.eye(3, dtype=np.float32), x, kind="mat*vec")):
        r = f(x)
        assert np.isnan(r[0, 0]) and np.isfinite(r[1]).all()


@given(finite)
def test_angle_conversion_round_trips(x):
    np.testing.assert_allclose(sg.degrees(sg.radians(x)), x, rtol=1e-6, atol=1e-37)  # subnormals lose bits


@given(st.sampled_from([sg.sin, sg.cos, sg.exp2, sg.sqrt, sg.fract, sg.abs, sg.sinh, sg.trunc, sg.roundEven,
                        sg.sign, sg.log2]))
def test_results_are_float32_for_float64_input(f):
    assert f(np.linspace(0, 1, 5)).dtype == np.float32
