"""normalize, reflect, faceforward hard cases (GLSL 4.60 §8.5)."""
import numpy as np
import pytest
from hypothesis import given

import softgl as sg
from softgl.testing import llvmpipe
from softgl.testing import strategies as gs
from softgl.testing import assert_bits_equal

from tests.helpers.hard_cases import F32


def test_normalize_zero_vector_is_nan():
    """normalize(0): no direction; GLSL undefined, softgl documents NaN (0/0) in every
    component, +0 and -0 alike. llvmpipe also gives NaN (measured)."""
    z = np.array([[0, 0, 0], [-0.0, 0, -0.0]], F32)
    assert np.isnan(sg.normalize(z)).all()


def test_normalize_zero_matches_llvmpipe(gl):
    z = np.array([[0, 0, 0], [-0.0, 0, -0.0]], F32)
    assert np.isnan(llvmpipe.evaluate("normalize(v)", {"v": z}, 3)).all()


def test_normalize_denormal_vector_keeps_its_direction():
    """A non-zero vector has a direction however small: where dot(x, x) underflows,
    softgl.glsl.geometric.normalize divides by the largest |component| first."""
    v = np.array([[1e-40, 0, 0], [1e-40, 1e-40, 0], [-1e-45, 0, 0]], F32)
    h = np.float32(1) / np.sqrt(np.float32(2))
    assert_bits_equal(sg.normalize(v), np.array([[1, 0, 0], [h, h, 0], [-1, 0, 0]], F32))


def test_normalize_denormal_vector_llvmpipe_is_nan(gl):
    """llvmpipe (FTZ/DAZ) gives all-NaN for denormal vectors; softgl deliberately does
    not follow it there (the case above)."""
    v = np.array([[1e-40, 0, 0], [1e-40, 1e-40, 0]], F32)
    assert np.isnan(llvmpipe.evaluate("normalize(v)", {"v": v}, 3)).all()


def test_normalize_tiny_normal_vector_keeps_direction():
    """(1e-20, 0, 0): dot = 1e-40 is a denormal, so the vector is rescaled first: exactly
    (1, 0, 0)."""
    assert_bits_equal(sg.normalize(np.array([1e-20, 0, 0], F32)), np.array([1, 0, 0], F32))


def test_normalize_huge_vector_is_a_unit_vector():
    """(1e30, 0, 0): dot overflows to inf, so the vector is rescaled first: (1, 0, 0)
    (llvmpipe returns x / inf = 0 there)."""
    assert_bits_equal(sg.normalize(np.array([1e30, 0, 0], F32)), np.array([1, 0, 0], F32))
    assert_bits_equal(sg.normalize(np.array([-3e38, 3e38, 0], F32)),
                      np.array([-1, 1, 0], F32) / np.sqrt(np.float32(2)))


def test_normalize_nan_lane_isolated():
    v = np.array([[np.nan, 1, 0], [3, 4, 0]], F32)
    out = sg.normalize(v)
    assert np.isnan(out[0]).all()
    assert_bits_equal(out[1], np.array([0.6, 0.8, 0], F32))


def test_reflect_with_unnormalized_N_is_the_formula():
    """reflect(I, N) = I - 2 dot(N, I) N with no renormalization: with N scaled by s the
    normal component scales by s^2, so |R| != |I| (GLSL: N must be unit for a mirror)."""
    I = np.array([[0.6, -0.8, 0.0]], F32)
    N = np.array([[0.0, 2.0, 0.0]], F32)
    out = sg.reflect(I, N)
    assert_bits_equal(out, np.array([[0.6, -0.8 + 2 * 0.8 * 4, 0.0]], F32))
    assert not np.allclose(sg.length(out), 1.0)
    assert_bits_equal(sg.reflect(I, N / 2), np.array([[0.6, 0.8, 0.0]], F32))


def test_reflect_unnormalized_matches_llvmpipe(gl):
    I = np.array([[0.6, -0.8, 0.0]] * 3, F32)
    N = np.array([[0, 2, 0], [0, 1e-30, 0], [0, 1e30, 0]], F32)
    assert_bits_equal(sg.reflect(I, N), llvmpipe.evaluate("reflect(I, N)", {"I": I, "N": N}, 3))


def test_faceforward_at_zero_dot_returns_minus_N():
    """faceforward(N, I, Nref) = N if dot(Nref, I) < 0 else -N: at dot = +0 and -0 (and
    NaN) the test is false, so -N. llvmpipe agrees bit for bit (measured)."""
    N = np.tile(np.array([0, 1, 0], F32), (4, 1))
    I = np.array([[1, 0, 0], [1, -0.0, 0], [1, 1e-30, 0], [np.nan, 0, 0]], F32)
    out = sg.faceforward(N, I, N)
    assert (out == -N).all()


def test_faceforward_zero_dot_matches_llvmpipe(gl):
    N = np.tile(np.array([0, 1, 0], F32), (3, 1))
    I = np.array([[1, 0, 0], [1, -0.0, 0], [1, 1e-30, 0]], F32)
    assert_bits_equal(sg.faceforward(N, I, N),
                      llvmpipe.evaluate("faceforward(N, I, N)", {"N": N, "I": I}, 3))


@given(gs.unit_vec3(), gs.unit_vec3())
def test_property_reflect_unit_keeps_length_and_involution(i, n):
    """Unit I, N: |reflect(I, N)| = 1 within 1e-5; reflecting twice gives I back (1e-5)."""
    r = sg.reflect(i, n)
    assert abs(float(sg.length(r)[0]) - 1) < 1e-5
    np.testing.assert_allclose(sg.reflect(r, n), i, atol=1e-5)


@given(gs.vec(3, -1e3, 1e3), gs.vec(3, -1e3, 1e3), gs.vec(3, -1e3, 1e3))
def test_property_faceforward_is_plus_or_minus_N(n, i, nref):
    """faceforward returns exactly N or -N, chosen by dot(Nref, I) < 0."""
    out = sg.faceforward(n, i, nref)
    want = n if float(sg.dot(nref, i)[0]) < 0 else -n
    assert_bits_equal(out, want)
