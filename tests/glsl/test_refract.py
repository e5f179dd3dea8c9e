"""refract(I, N, eta) hard cases (GLSL 4.60 §8.5).

k = 1 - eta^2 (1 - dot(N, I)^2); k < 0 gives exactly vec3(0), otherwise
eta I - (eta dot(N, I) + sqrt(k)) N. The critical-angle cases are constructed so that k
is exactly 0, or the nearest float32 value either side of it that a neighbouring input
reaches, and are checked against Mesa llvmpipe (transform feedback), which agrees bit
for bit there.
"""
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

import softgl as sg
from softgl.testing import llvmpipe
from softgl.testing import strategies as gs
from softgl.testing import assert_bits_equal

from tests.helpers.hard_cases import F32, refract_formula

N_UP = np.array([0.0, 1.0, 0.0], F32)
ETA2 = F32(2.0)


def _critical_inputs():
    """With eta = 2 (exact) and N = +Y: d0 = float32(-sqrt(3)/2) gives k == 0 exactly in
    float32; its neighbours towards 0 / towards -1 give the nearest k < 0 / k > 0."""
    d0 = F32(-np.sqrt(0.75))
    d_tir = np.nextafter(d0, F32(0))          # |d| smaller: further from the normal
    d_in = np.nextafter(d0, F32(-1))
    ds = np.array([d0, d_tir, d_in], F32)
    I = np.stack([np.sqrt(1 - ds.astype(np.float64) ** 2).astype(F32), ds, np.zeros(3, F32)], 1)
    return I, np.tile(N_UP, (3, 1))


def test_critical_angle_k_exactly_zero():
    """k == 0 exactly: not TIR (k < 0 is false), result eta I - eta d N = (eta I.x, 0, 0)."""
    I, N = _critical_inputs()
    t, k = refract_formula(I[:1], N[:1], ETA2)
    assert k[0, 0] == 0.0
    out = sg.refract(I[:1], N[:1], 2.0)
    assert_bits_equal(out, t)
    assert out[0, 1] == 0.0 and out[0, 0] == ETA2 * I[0, 0] and out.any()


def test_critical_angle_k_one_step_below_zero_is_exact_zero_vector():
    """The nearest float32 input past the critical angle gives k = -2^-21 < 0: exactly
    vec3(+0.0) (GLSL returns genType(0.0)), not a tiny vector."""
    I, N = _critical_inputs()
    _, k = refract_formula(I[1:2], N[1:2], ETA2)
    assert k[0, 0] == -2.0 ** -21
    out = sg.refract(I[1:2], N[1:2], 2.0)
    assert (out == 0).all() and not np.signbit(out).any()


def test_critical_angle_k_one_step_above_zero_refracts():
    """The nearest input on the other side gives k = +2^-22 > 0: sqrt(k) = 2^-11 enters,
    the result is a real (non-zero) direction just inside the surface."""
    I, N = _critical_inputs()
    t, k = refract_formula(I[2:3], N[2:3], ETA2)
    assert k[0, 0] == 2.0 ** -22
    out = sg.refract(I[2:3], N[2:3], 2.0)
    assert_bits_equal(out, t)
    assert out[0, 1] < 0 and out[0, 0] > 0


def test_critical_angle_matches_llvmpipe_bit_for_bit(gl):
    """llvmpipe evaluates the same float32 expression: identical bits for all three inputs."""
    I, N = _critical_inputs()
    theirs = llvmpipe.evaluate("refract(I, N, 2.0)", {"I": I, "N": N}, 3)
    assert_bits_equal(sg.refract(I, N, 2.0), theirs)


def _unit_incidents(n=400, seed=1):
    rng = np.random.default_rng(seed)
    I = rng.normal(size=(n, 3)).astype(F32)
    I[:, 1] = -np.abs(I[:, 1])
    return (I / np.linalg.norm(I, axis=1, keepdims=True)).astype(F32)


def test_eta_one_returns_I_for_unit_vectors():
    """eta = 1: k = d^2 mathematically, so t = I - (d + |d|) N = I for d <= 0. In float32,
    k = 1 - (1 - d*d) cancels: t = I within 3e-7 where |d| >= 0.25, and within
    sqrt(2^-24) ~ 2.5e-4 near grazing (k rounds to 0 once d*d < 2^-25: the normal
    component is lost). Head-on (d = -1) is exact."""
    I = _unit_incidents()
    N = np.tile(N_UP, (len(I), 1))
    out = sg.refract(I, N, 1.0)
    steep = np.abs(I[:, 1]) >= 0.25
    np.testing.assert_allclose(out[steep], I[steep], rtol=0, atol=3e-7)
    np.testing.assert_allclose(out, I, rtol=0, atol=2.5e-4)
    assert (sg.refract(-N_UP, N_UP, 1.0) == -N_UP).all()
    graze = np.array([[1.0, -1e-4, 0.0]], F32)
    assert sg.refract(graze, N_UP, 1.0)[0, 1] == 0.0          # d*d = 1e-8 < 2^-25


def test_eta_one_matches_llvmpipe(gl):
    """Measured: llvmpipe agrees within 1e-7 where |d| >= 0.25, but near grazing it keeps
    the normal component that softgl's literal float32 evaluation loses (it contracts the
    expression into FMAs, which GLSL allows): there they differ by up to 2.5e-4."""
    I = _unit_incidents()
    N = np.tile(N_UP, (len(I), 1))
    theirs = llvmpipe.evaluate("refract(I, N, 1.0)", {"I": I, "N": N}, 3)
    ours = sg.refract(I, N, 1.0)
    steep = np.abs(I[:, 1]) >= 0.25
    np.testing.assert_allclose(ours[steep], theirs[steep], rtol=0, atol=1e-7)
    np.testing.assert_allclose(ours, theirs, rtol=0, atol=2.5e-4)


def test_eta_one_tiny_I_loses_normal_component():
    """eta = 1 returns I only for unit I: with |I| = 1e-30, d*d underflows to 0, k = 0 and
    t = I - d N drops the normal component (GLSL requires unit I; documented, as llvmpipe)."""
    I = np.array([[6e-31, -8e-31, 0.0]], F32)
    out = sg.refract(I, N_UP, 1.0)
    assert out[0, 0] == I[0, 0] and out[0, 1] == 0.0


def test_eta_zero_gives_minus_N():
    """eta = 0: k = 1, t = 0 I - (0 + 1) N = -N for every finite unit I (value; the sign
    of zero components may differ: llvmpipe returns -0.0 where softgl returns +0.0)."""
    I = np.array([[0.6, -0.8, 0], [0, -1, 0], [1, 0, 0], [-0.0, -1, -0.0]], F32)
    out = sg.refract(I, N_UP, 0.0)
    assert (out == -N_UP).all()


def test_grazing_incidence_dot_zero():
    """N.I = 0 (grazing): k = 1 - eta^2. eta > 1 -> exactly 0 (TIR); eta < 1 ->
    eta I - sqrt(1 - eta^2) N; eta = 1 -> k = 0, t = I."""
    I = np.array([[1.0, 0.0, 0.0]], F32)
    assert (sg.refract(I, N_UP, 1.5) == 0).all()
    out = sg.refract(I, N_UP, 0.5)
    assert_bits_equal(out, refract_formula(I, N_UP, 0.5)[0])
    assert out[0, 1] == -np.sqrt(F32(0.75))
    assert_bits_equal(sg.refract(I, N_UP, 1.0), I)


def test_grazing_incidence_minus_zero_dot():
    """I = (1, -0.0, 0): dot(N, I) = -0.0, same as +0.0 (k = 1 - eta^2)."""
    I = np.array([[1.0, -0.0, 0.0]], F32)
    assert (sg.refract(I, N_UP, 1.5) == 0).all()
    assert_bits_equal(sg.refract(I, N_UP, 0.5), refract_formula(I, N_UP, 0.5)[0])


def test_unnormalized_I_and_N_evaluate_the_formula():
    """GLSL says I and N 'should' be unit; unnormalized inputs evaluate the same formula
    (no renormalization), exactly as the float32 expression."""
    I = np.array([[0.6, -0.8, 0.0], [3.0, -4.0, 0.0], [0.6, -0.8, 0.0]], F32)
    N = np.array([[0.0, 2.0, 0.0], [0.0, 1.0, 0.0], [0.0, 1e-30, 0.0]], F32)
    for eta in (0.66, 1.5):
        assert_bits_equal(sg.refract(I, N, eta), refract_formula(I, N, eta)[0])


def test_unnormalized_matches_llvmpipe(gl):
    I = np.array([[0.6, -0.8, 0.0], [3.0, -4.0, 0.0], [0.6, -0.8, 0.0]], F32)
    N = np.array([[0.0, 2.0, 0.0], [0.0, 1.0, 0.0], [0.0, 1e-30, 0.0]], F32)
    theirs = llvmpipe.evaluate("refract(I, N, 0.66)", {"I": I, "N": N}, 3)
    np.testing.assert_allclose(sg.refract(I, N, 0.66), theirs, rtol=1e-6)


def test_I_parallel_to_N():
    """I = -N (head-on): d = -1, k = 1, t = -eta N - (1 - eta) N = -N: passes straight on."""
    for eta in (0.5, 0.66, 1.5, 2.417):                      # value (signs of zeros vary)
        assert (sg.refract(-N_UP, N_UP, eta) == -N_UP).all()
    # I = +N (from behind): d = 1, k = 1, t = eta N - (eta + 1) N = -N.
    assert (sg.refract(N_UP, N_UP, 1.5) == -N_UP).all()


def test_huge_magnitudes_overflow_as_ieee_without_crashing():
    """|I| = 1e30: d*d overflows to inf, k = +inf, t has -inf and 0*inf = NaN components:
    the IEEE result of GLSL's formula (llvmpipe gives the same), never an exception."""
    I = np.array([[6e29, -8e29, 0.0]], F32)
    out = sg.refract(I, N_UP, 1.5)
    assert np.isneginf(out[0, 1]) and np.isnan(out[0, 0]) and np.isnan(out[0, 2])


def test_huge_magnitudes_match_llvmpipe(gl):
    I = np.array([[6e29, -8e29, 0.0], [0.6, -0.8, 0]], F32)
    N = np.array([[0, 1, 0], [0, 1e30, 0]], F32)
    assert_bits_equal(sg.refract(I, N, 1.5), llvmpipe.evaluate("refract(I, N, 1.5)", {"I": I, "N": N}, 3))


def test_tiny_I_is_total_internal_reflection_for_eta_above_one():
    """|I| = 1e-30 head-on: d*d underflows to 0, k = 1 - eta^2 < 0 for eta > 1: exactly 0,
    although a unit I would pass straight through (the formula needs unit I)."""
    I = np.array([[0.0, -1e-30, 0.0]], F32)
    assert (sg.refract(I, N_UP, 1.5) == 0).all()
    out = sg.refract(I, N_UP, 0.66)                           # eta < 1: k > 0
    assert_bits_equal(out, refract_formula(I, N_UP, 0.66)[0])


def test_denormal_inputs_are_finite_and_isolated():
    """Denormal I (6e-40, -8e-40, 0): finite output, no NaN; softgl keeps gradual underflow
    (llvmpipe flushes the denormal to 0; the values agree within 1e-38)."""
    I = np.array([[6e-40, -8e-40, 0.0], [0.6, -0.8, 0.0]], F32)
    N = np.array([N_UP, [1e-40, 1.0, 0.0]], F32)
    out = sg.refract(I, N, 0.66)
    assert np.isfinite(out).all()
    assert_bits_equal(out, refract_formula(I, N, 0.66)[0])
    assert_bits_equal(out[1:], sg.refract(I[1:], N[1:], 0.66))


def test_minus_zero_components():
    """-0.0 components of I: same values as +0.0; the TIR branch returns +0.0 (not -0.0)."""
    I = np.array([[-0.0, -1.0, -0.0], [0.8, -0.6, -0.0]], F32)
    out = sg.refract(I, N_UP, 1.5)
    assert_bits_equal(out, refract_formula(I, N_UP, 1.5)[0])
    assert (out[0] == -N_UP).all()
    assert (out[1] == 0).all() and not np.signbit(out[1]).any()


def test_nan_in_one_lane_does_not_leak():
    """NaN in I, N or eta gives NaN in that element only (k < 0 is false for NaN)."""
    I = np.array([[np.nan, -1, 0], [0.6, -0.8, 0], [0.6, -0.8, 0]], F32)
    eta = np.array([[1.5], [np.nan], [0.66]], F32)
    out = sg.refract(I, N_UP, eta)
    assert np.isnan(out[0]).any() and np.isnan(out[1]).all()
    assert_bits_equal(out[2], sg.refract(I[2], N_UP, 0.66))


# ---- properties at scale (hypothesis; profile "ci" bounds the examples) ----

@given(gs.normals_and_incidents())
def test_property_tir_is_exact_zero_else_unit_length(nie):
    """For unit N, I facing N: k < 0 -> exactly vec3(0); else |t| = 1 within 1e-5 and t
    points into the surface (dot(N, t) <= 0). Checked against the float32 formula."""
    n, i, eta = nie
    out = sg.refract(i, n, eta)
    t, k = refract_formula(i, n, eta)
    assert_bits_equal(out, t)
    if k[0] < 0:
        assert (out == 0).all()
    else:
        assert abs(float(np.linalg.norm(out.astype(np.float64))) - 1) < 1e-5
        assert float(np.dot(out.astype(np.float64), n)) <= 1e-6


@given(gs.vec(3, -1e30, 1e30, allow_nan=True), gs.vec(3, -1e30, 1e30), gs.etas(),
       st.integers(0, 3))
def test_property_any_finite_or_nan_input_is_elementwise(i, n, eta, lane):
    """Arbitrary I (NaN allowed) and N: refract never raises, equals the formula, and the
    other lanes of a batch are unaffected by the inputs in one lane."""
    batch_i = np.tile(np.array([0.6, -0.8, 0.0], F32), (4, 1))
    batch_n = np.tile(N_UP, (4, 1))
    batch_i[lane], batch_n[lane] = i, n
    out = sg.refract(batch_i, batch_n, eta)
    assert_bits_equal(out, refract_formula(batch_i, batch_n, eta)[0])
    others = np.arange(4) != lane
    assert_bits_equal(out[others], np.tile(sg.refract(batch_i[0 if lane else 1], N_UP, eta),
                                           (3, 1)))
