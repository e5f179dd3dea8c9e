"""Bad input to the builtins raises TypeError/ValueError naming the argument."""
import numpy as np
import pytest

import softgl as sg


@pytest.mark.parametrize("call,match", [
    (lambda: sg.dot(np.ones(3), np.ones(2)), "x has 3 components but y has 2"),
    (lambda: sg.cross(np.ones(4), np.ones(4)), "x: expected shape"),
    (lambda: sg.normalize(np.ones((2, 5))), "x: expected shape"),
    (lambda: sg.refract(np.ones(3), np.ones(3), np.ones(3)), "eta"),
    (lambda: sg.reflect(np.ones((4, 3)), np.ones((5, 3))), "broadcast|shape"),
    (lambda: sg.mix(np.ones((2, 3)), np.ones((3, 3)), 0.5), "shapes do not broadcast: x"),
    (lambda: sg.vec3(np.ones(2), np.ones(2), 1.0), "too many"),
    (lambda: sg.vec4(np.ones(2)), "expected 4"),
])
def test_value_errors_name_the_argument(call, match):
    with pytest.raises(ValueError, match=match):
        call()


@pytest.mark.parametrize("call", [
    lambda: sg.sin(np.array(["a"])),
    lambda: sg.dot(np.array([True, False, True]), np.ones(3)),
    lambda: sg.mod(np.array([1 + 2j]), 1.0),
])
def test_non_numeric_dtypes_raise_type_error(call):
    with pytest.raises(TypeError):
        call()


def test_derivatives_outside_a_fragment_stage_raise():
    with pytest.raises(ValueError, match="only inside a fragment shader"):
        sg.dFdx(np.ones((4, 1)))


def test_derivatives_are_exact_on_affine_functions():
    # Quad-major layout: (x, y), (x+1, y), (x, y+1), (x+1, y+1) for two quads.
    xy = np.array([[0, 0], [1, 0], [0, 1], [1, 1], [2, 0], [3, 0], [2, 1], [3, 1]], np.float32)
    p = 3.0 * xy[:, :1] - 2.0 * xy[:, 1:] + 0.25
    with sg.fragment_stage(8):
        np.testing.assert_array_equal(sg.dFdx(p), np.full((8, 1), 3.0))
        np.testing.assert_array_equal(sg.dFdy(p), np.full((8, 1), -2.0))
        np.testing.assert_array_equal(sg.fwidth(p), np.full((8, 1), 5.0))
    assert not sg.in_fragment_stage()
