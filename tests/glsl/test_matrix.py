"""GLSL 4.60 §8.6 matrix functions and §5.10's matrix products on the (..., C, R) layout."""
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

import softgl as sg
from softgl.testing import strategies as gs

# mat3x2 with columns (1, 2), (3, 4), (5, 6): GLSL mat3x2(1, 2, 3, 4, 5, 6)
M32 = np.float32([[1, 2], [3, 4], [5, 6]])
sizes = st.sampled_from([2, 3, 4])


def _math(m):
    """The textbook (row, column) matrix of a GLSL (C, R) array."""
    return np.swapaxes(m, -1, -2).astype(np.float64)


def _square(n):
    return hnp.arrays(np.float32, (3, n, n), elements=gs.floats32(-4, 4))


def test_layout_examples():
    np.testing.assert_array_equal(sg.mul(M32, np.float32([1, 0, 0])), [1, 2])       # m * v: column 0
    np.testing.assert_array_equal(sg.mul(M32, np.float32([0, 0, 1])), [5, 6])
    np.testing.assert_array_equal(sg.mul(np.float32([1, 1]), M32), [3, 7, 11])      # v * m: dot with columns
    np.testing.assert_array_equal(sg.transpose(M32), [[1, 3, 5], [2, 4, 6]])         # mat2x3
    np.testing.assert_array_equal(sg.outerProduct(np.float32([1, 2]), np.float32([1, 10, 100])),
                                  [[1, 2], [10, 20], [100, 200]])                     # mat3x2
    np.testing.assert_array_equal(sg.matrixCompMult(M32, M32), M32 * M32)
    assert float(sg.determinant(np.float32([[1, 2], [3, 4]]))[0]) == -2.0          # 1*4 - 3*2
    np.testing.assert_array_equal(sg.inverse(np.float32([[2, 0], [0, 4]])), [[0.5, 0], [0, 0.25]])


def test_mul_of_a_batch_needs_the_kind():
    v = np.ones((5, 3), np.float32)
    with pytest.raises(ValueError, match="kind"):
        sg.mul(M32, v)
    assert sg.mul(M32, v, kind="mat*vec").shape == (5, 2)
    with pytest.raises(ValueError, match="kind"):
        sg.mul(M32, v, kind="m*v")
    with pytest.raises(ValueError, match="b: expected a vector of shape"):
        sg.mul(M32, np.ones(2, np.float32))
    with pytest.raises(ValueError, match="columns"):
        sg.mul(M32, M32, kind="mat*mat")


@given(sizes, sizes, sizes, st.data())
def test_products_match_textbook_algebra(c, r, k, data):
    a = data.draw(hnp.arrays(np.float32, (2, c, r), elements=gs.floats32(-8, 8)))
    b = data.draw(hnp.arrays(np.float32, (2, k, c), elements=gs.floats32(-8, 8)))
    v = data.draw(hnp.arrays(np.float32, (2, c), elements=gs.floats32(-8, 8)))
    w = data.draw(hnp.arrays(np.float32, (2, r), elements=gs.floats32(-8, 8)))
    tol = dict(rtol=1e-5, atol=1e-4)
    np.testing.assert_allclose(sg.mul(a, v, kind="mat*vec"), np.einsum("...rc,...c->...r", _math(a), v), **tol)
    np.testing.assert_allclose(sg.mul(w, a, kind="vec*mat"), np.einsum("...r,...rc->...c", w, _math(a)), **tol)
    np.testing.assert_allclose(_math(sg.mul(a, b, kind="mat*mat")), _math(a) @ _math(b), **tol)
    np.testing.assert_array_equal(sg.transpose(sg.transpose(a)), a)


@given(sizes.flatmap(_square))
def test_determinant_and_inverse(m):
    det = sg.determinant(m)
    assert det.shape == (3, 1) and det.dtype == np.float32
    np.testing.assert_allclose(det[:, 0], np.linalg.det(_math(m)), rtol=1e-4, atol=1e-3)
    well = np.abs(np.linalg.det(_math(m))) > 0.5
    inv = sg.inverse(m)
    assert inv.shape == m.shape
    with np.errstate(invalid="ignore", over="ignore"):          # singular ones hold inf
        product = _math(inv) @ _math(m)
    np.testing.assert_allclose(product[well], np.broadcast_to(np.eye(m.shape[-1]), m.shape)[well], atol=2e-3)


def test_singular_inverse_is_not_finite_and_bad_shapes_raise():
    assert not np.isfinite(sg.inverse(np.ones((3, 3), np.float32))).all()
    with pytest.raises(ValueError, match="square"):
        sg.determinant(M32)
    with pytest.raises(ValueError, match="m: expected a matrix"):
        sg.transpose(np.ones(3))
    with pytest.raises(ValueError, match="columns x rows"):
        sg.matrixCompMult(M32, sg.transpose(M32))
