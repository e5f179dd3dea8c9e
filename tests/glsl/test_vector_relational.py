"""GLSL 4.60 §8.7 vector relational functions."""
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

import softgl as sg

REL = [(sg.lessThan, np.less), (sg.lessThanEqual, np.less_equal), (sg.greaterThan, np.greater),
       (sg.greaterThanEqual, np.greater_equal), (sg.equal, np.equal), (sg.notEqual, np.not_equal)]


@pytest.mark.parametrize("fn,ref", REL)
@given(x=hnp.arrays(np.float32, 4, elements=st.floats(width=32, allow_nan=True)),
       y=hnp.arrays(np.float32, 4, elements=st.floats(width=32, allow_nan=True)))
def test_float_comparisons_are_ieee(fn, ref, x, y):
    r = fn(x, y)
    assert r.dtype == np.bool_
    np.testing.assert_array_equal(r, ref(x, y))


@pytest.mark.parametrize("fn,ref", REL)
def test_int_and_uint_compare_as_integers(fn, ref):
    i = np.int32([-2**31, -1, 0, 2**31 - 1])
    np.testing.assert_array_equal(fn(i, i[::-1]), ref(i.astype(np.int64), i[::-1].astype(np.int64)))
    u = np.uint32([0, 1, 2**31, 2**32 - 1])
    np.testing.assert_array_equal(fn(u, u[::-1]), ref(u.astype(np.int64), u[::-1].astype(np.int64)))
    # a large int does not round through float32: 16777217 != 16777216
    assert fn(np.int32([16777217]), np.int32([16777216]))[0] == ref(16777217, 16777216)


def test_bool_vectors():
    a, b = np.array([True, True, False]), np.array([True, False, False])
    np.testing.assert_array_equal(sg.equal(a, b), [True, False, True])
    np.testing.assert_array_equal(sg.notEqual(a, b), [False, True, False])
    np.testing.assert_array_equal(sg.not_(a), [False, False, True])
    assert sg.any(b).tolist() == [True] and sg.all(a).tolist() == [False]
    batch = np.array([[True, True], [False, True], [False, False]])
    assert sg.any(batch).tolist() == [[True], [True], [False]] and sg.all(batch).tolist() == [[True], [False], [False]]
    with pytest.raises(TypeError, match="x"):
        sg.lessThan(a, b)
    with pytest.raises(TypeError, match="x: expected a bool"):
        sg.any(np.float32([1, 0]))
    with pytest.raises(TypeError, match="bool"):
        sg.equal(a, np.float32([1, 0, 0]))
