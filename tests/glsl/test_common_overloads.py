"""GLSL 4.60 §8.1 (hyperbolic) and §8.3 (common functions): analytic cases, int/uint overloads, properties."""
import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

import softgl as sg
from softgl.testing import strategies as gs

finite = gs.vec(4, -1e6, 1e6)
int32s = hnp.arrays(np.int32, 6, elements=st.integers(-2**31, 2**31 - 1))
uint32s = hnp.arrays(np.uint32, 6, elements=st.integers(0, 2**32 - 1))
any_float32 = hnp.arrays(np.float32, 6, elements=st.floats(width=32, allow_nan=True))


@pytest.mark.parametrize("fn,ref", [(sg.sinh, math.sinh), (sg.cosh, math.cosh), (sg.tanh, math.tanh),
                                    (sg.asinh, math.asinh), (sg.exp, math.exp), (sg.log, math.log)])
def test_float64_evaluated_functions_are_correctly_rounded(fn, ref):
    x = np.linspace(0.01, 10, 201, dtype=np.float32) * np.float32([[1], [-1]])
    got = fn(x)
    assert got.dtype == np.float32
    with np.errstate(invalid="ignore"):
        want = np.float32([[ref(float(v)) if ref is not math.log or v > 0 else np.nan for v in row] for row in x])
    np.testing.assert_array_equal(got, want)


def test_inverse_hyperbolic_domains():
    assert float(sg.acosh(1.0)) == 0.0 and np.isnan(sg.acosh(0.5))
    assert float(sg.atanh(1.0)) == np.inf and np.isnan(sg.atanh(1.5))
    assert float(sg.tanh(100.0)) == 1.0 and float(sg.sinh(-0.0)) == 0.0 and np.signbit(sg.sinh(-0.0))


def test_atan_of_two_arguments_is_atan2():
    assert float(sg.atan(1.0, -1.0)) == np.float32(3 * np.pi / 4)


def test_trunc_round_round_even():
    x = np.float32([-2.5, -1.5, -0.5, 0.5, 1.5, 2.5, 2.7, -2.7, 4.5e19])
    np.testing.assert_array_equal(sg.trunc(x), np.float32([-2, -1, -0.0, 0, 1, 2, 2, -2, 4.5e19]))
    np.testing.assert_array_equal(sg.roundEven(x), np.float32([-2, -2, -0.0, 0, 2, 2, 3, -3, 4.5e19]))
    np.testing.assert_array_equal(sg.round(x), sg.roundEven(x))
    assert np.signbit(sg.trunc(-0.5)) and np.signbit(sg.round(-0.4))


@given(finite)
def test_modf_parts_add_up_and_keep_the_sign(x):
    frac, whole = sg.modf(x)
    assert frac.dtype == whole.dtype == np.float32
    np.testing.assert_array_equal(frac + whole, x)
    np.testing.assert_array_equal(whole, np.trunc(x))
    assert (np.abs(frac) < 1).all() and ((frac == 0) | (np.sign(frac) == np.sign(x))).all()


def test_isnan_isinf():
    x = np.float32([np.nan, np.inf, -np.inf, 0.0, 3e38, -1e-45])
    np.testing.assert_array_equal(sg.isnan(x), [True, False, False, False, False, False])
    np.testing.assert_array_equal(sg.isinf(x), [False, True, True, False, False, False])
    assert sg.isnan(x).dtype == np.bool_


@given(any_float32)
def test_float_bits_round_trip_exactly(x):
    i, u = sg.floatBitsToInt(x), sg.floatBitsToUint(x)
    assert i.dtype == np.int32 and u.dtype == np.uint32
    np.testing.assert_array_equal(sg.intBitsToFloat(i).view(np.uint32), x.view(np.uint32))
    np.testing.assert_array_equal(sg.uintBitsToFloat(u).view(np.uint32), x.view(np.uint32))


def test_float_bits_known_values():
    assert int(sg.floatBitsToUint(1.0)) == 0x3F800000 and int(sg.floatBitsToInt(-0.0)) == -2**31
    assert float(sg.uintBitsToFloat(0x40490FDB)) == np.float32(np.pi)
    assert np.isnan(sg.intBitsToFloat(-1))


def test_fma_rounds_once():
    a = np.float32(1 + 2**-12)
    # a*a = 1 + 2^-11 + 2^-24: rounding the product first loses the 2^-24
    assert float(sg.fma(a, a, -1.0)) == 2**-11 + 2**-24
    assert float(a * a - np.float32(1)) == 2**-11


@given(finite)
def test_frexp_ldexp_round_trip(x):
    m, e = sg.frexp(x)
    assert m.dtype == np.float32 and e.dtype == np.int32
    assert (((np.abs(m) >= 0.5) & (np.abs(m) < 1)) | (x == 0)).all()
    np.testing.assert_array_equal(sg.ldexp(m, e), x)


def test_frexp_of_a_denormal_and_ldexp_overflow():
    m, e = sg.frexp(np.float32(1e-45))
    assert float(m) == 0.5 and int(e) == -148
    assert float(sg.ldexp(1.0, 128)) == np.inf and float(sg.ldexp(1.0, -149)) == np.float32(1e-45)
    with pytest.raises(TypeError, match="exp"):
        sg.ldexp(1.0, 2.5)


@pytest.mark.parametrize("values,dtype", [(np.int32([-7, 0, 3, -2**31]), np.int32),
                                          (np.uint32([0, 9, 2**32 - 1, 5]), np.uint32)])
def test_integer_overloads_keep_their_type(values, dtype):
    for r in (sg.min(values, 4), sg.max(values, 4), sg.clamp(values, 1, 6),
              sg.mix(values, values[::-1], np.array([True, False, True, False]))):
        assert r.dtype == dtype
    np.testing.assert_array_equal(sg.clamp(values, 1, 6), np.clip(values, 1, 6))
    if dtype == np.int32:
        np.testing.assert_array_equal(sg.abs(values), [7, 0, 3, -2**31])      # wraps, as GLSL int
        np.testing.assert_array_equal(sg.sign(values), [-1, 0, 1, -1])
        assert sg.abs(values).dtype == sg.sign(values).dtype == np.int32
    else:
        with pytest.raises(TypeError, match="x"):
            sg.abs(values)


def test_floats_win_and_python_numbers_are_literals():
    assert sg.min(np.int32([1, 5]), 2.5).dtype == np.float32
    assert sg.max(np.int32([1, 5]), np.uint32(3)).dtype == np.uint32
    assert sg.min(1, 2).dtype == np.float32
    assert sg.mix(np.array([True, False]), np.array([False, False]), np.array([True, True])).dtype == np.bool_
    with pytest.raises(TypeError, match="bool"):
        sg.mix(np.array([True]), np.float32([1.0]), np.array([True]))
    with pytest.raises(TypeError, match="x"):
        sg.min(np.array([True]), 1.0)


@given(int32s, int32s)
def test_int_min_max_clamp_match_numpy(x, y):
    np.testing.assert_array_equal(sg.min(x, y), np.minimum(x, y))
    np.testing.assert_array_equal(sg.max(x, y), np.maximum(x, y))
    lo, hi = np.minimum(x, y), np.maximum(x, y)
    np.testing.assert_array_equal(sg.clamp(x[::-1], lo, hi), np.clip(x[::-1], lo, hi))


@given(uint32s)
def test_uint_clamp_stays_in_range(x):
    r = sg.clamp(x, np.uint32(10), np.uint32(2**31))
    assert r.dtype == np.uint32 and ((r >= 10) & (r <= 2**31)).all()


def test_sign_of_signed_zero_is_positive_zero():
    assert sg.sign(np.float32([-0.0, 0.0])).view(np.uint32).tolist() == [0, 0]


def test_min_max_clamp_smoothstep_with_nan_return_the_other_operand():
    nan = np.float32(np.nan)
    assert float(sg.max(nan, -42.0)) == -42.0 and float(sg.min(1.0, nan)) == 1.0
    assert np.isnan(sg.min(nan, nan)) and float(sg.clamp(nan, 0.0, 1.0)) == 0.0
    assert float(sg.smoothstep(0.0, 1.0, nan)) == 0.0
    # between ±0 the spec's formula returns x
    assert np.signbit(sg.min(np.float32(-0.0), 0.0)) and not np.signbit(sg.min(np.float32(0.0), -0.0))
    assert np.signbit(sg.max(np.float32(-0.0), 0.0))
