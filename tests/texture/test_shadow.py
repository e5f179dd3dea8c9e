"""Depth comparison (GL 4.6 §8.23.1): a 4x1 depth ramp, one texel per comparison."""
import numpy as np
import pytest

import softgl as sg

RAMP = sg.Texture2D(np.float32([[0.0, 1 / 3, 2 / 3, 1.0]])[..., None])
NEAREST = sg.Sampler(min_filter=sg.NEAREST, mag_filter=sg.NEAREST)
CENTRES = (np.arange(4) + 0.5) / 4


@pytest.mark.parametrize("func, expect", [("lequal", [0, 0, 1, 1]), ("greater", [1, 1, 0, 0]),
                                          ("always", [1, 1, 1, 1]), ("never", [0, 0, 0, 0]),
                                          (0x0202, [0, 0, 0, 0])])          # GL_EQUAL
def test_each_texel_compares_with_the_reference(func, expect):
    s = sg.sampler2DShadow(RAMP, NEAREST, compare_func=func)
    P = np.stack([CENTRES, np.full(4, 0.5), np.full(4, 0.5)], axis=1).astype(np.float32)
    assert sg.texture_shadow(s, P).ravel().tolist() == expect
    assert s.lookups == 4


def test_the_reference_is_clamped_to_the_depth_range():
    s = sg.sampler2DShadow(RAMP, NEAREST, compare_func="lequal")
    P = np.float32([[0.9, 0.5, 7.0], [0.1, 0.5, -3.0]])             # 1.0 <= 1.0, 0.0 <= 0.0
    assert sg.texture_shadow(s, P).ravel().tolist() == [1.0, 1.0]


def test_bad_state_is_named():
    with pytest.raises(ValueError, match="compare_func"):
        sg.sampler2DShadow(RAMP, NEAREST, compare_func="sometimes")
    with pytest.raises(ValueError, match=r"P: expected shape \(\.\.\., 3\)"):
        sg.texture_shadow(sg.sampler2DShadow(RAMP, NEAREST), np.float32([[0.5, 0.5]]))


def test_linear_filtering_blends_the_comparisons():
    smp = sg.Sampler(min_filter=sg.LINEAR, mag_filter=sg.LINEAR, wrap_s="clamp_to_edge")
    s = sg.sampler2DShadow(RAMP, smp, compare_func="lequal")
    # s = 0.5 lies halfway between texels 1 (1/3) and 2 (2/3): 0.5 <= 1/3 fails, 0.5 <= 2/3 holds
    P = np.float32([[0.5, 0.5, 0.5], [0.5, 0.5, 0.2], [0.5, 0.5, 0.9], [0.4375, 0.5, 0.5]])
    assert sg.texture_shadow(s, P).ravel().tolist() == [0.5, 1.0, 0.0, 0.25]     # alpha = 1/4 at s = 7/16


def test_one_dimensional_samplers_are_one_texel_high():
    s = sg.sampler1D(RAMP, NEAREST)
    out = sg.texture(s, np.stack([CENTRES, np.full(4, 0.5)], axis=1).astype(np.float32))
    assert out[:, 0].tolist() == pytest.approx([0, 1 / 3, 2 / 3, 1])
    d = sg.sampler1DShadow(RAMP, NEAREST, compare_func="gequal")
    P = np.stack([CENTRES, np.full(4, 0.5), np.full(4, 0.5)], axis=1).astype(np.float32)
    assert sg.texture_shadow(d, P).ravel().tolist() == [1, 1, 0, 0]
    with pytest.raises(ValueError, match="one texel high"):
        sg.sampler1D(sg.Texture2D(np.zeros((2, 4, 1), np.float32)), NEAREST)
