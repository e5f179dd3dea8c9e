"""GLSL 4.60 §8.4 floating-point pack and unpack functions."""
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

import softgl as sg
from softgl.testing import strategies as gs

words = hnp.arrays(np.uint32, (6, 1), elements=st.integers(0, 2**32 - 1))


def test_known_words():
    assert int(sg.packUnorm2x16(np.float32([1.0, 0.0]))[0]) == 0x0000FFFF
    assert int(sg.packSnorm2x16(np.float32([-1.0, 1.0]))[0]) == 0x7FFF8001
    assert int(sg.packUnorm4x8(np.float32([1.0, 0.0, 0.5, 2.0]))[0]) == 0xFF80_00FF
    assert int(sg.packSnorm4x8(np.float32([-1.0, 0.0, 1.0, -2.0]))[0]) == 0x817F_0081
    assert int(sg.packHalf2x16(np.float32([1.0, -2.0]))[0]) == 0xC000_3C00
    np.testing.assert_array_equal(sg.unpackHalf2x16(0x7C00_B800), [-0.5, np.inf])
    np.testing.assert_array_equal(sg.unpackSnorm4x8(0x8081_7F00), [0.0, 1.0, -1.0, -1.0])
    assert sg.packUnorm4x8(np.float32([np.nan, 0, 0, 0]))[0] == 0


def test_shapes_and_dtypes():
    p = sg.packUnorm2x16(np.zeros((3, 5, 2), np.float32))
    assert p.shape == (3, 5, 1) and p.dtype == np.uint32
    assert sg.unpackUnorm4x8(p).shape == (3, 5, 4) and sg.unpackUnorm4x8(p).dtype == np.float32
    assert sg.unpackHalf2x16(7).shape == (2,)
    with pytest.raises(ValueError, match="v: expected shape"):
        sg.packUnorm2x16(np.zeros(4, np.float32))
    with pytest.raises(ValueError, match="p: expected a uint per element"):
        sg.unpackUnorm2x16(np.zeros((2, 2), np.uint32))


@pytest.mark.parametrize("pack,unpack", [(sg.packUnorm2x16, sg.unpackUnorm2x16), (sg.packSnorm2x16, sg.unpackSnorm2x16),
                                         (sg.packUnorm4x8, sg.unpackUnorm4x8), (sg.packSnorm4x8, sg.unpackSnorm4x8),
                                         (sg.packHalf2x16, sg.unpackHalf2x16)])
@given(words)
def test_unpack_then_pack_is_the_identity(pack, unpack, p):
    if pack is sg.packHalf2x16:                        # NaN payloads need not survive
        halves = p.view(np.uint16).reshape(6, 2).view(np.float16)
        p = np.where(np.isnan(halves).any(-1, keepdims=True), np.uint32(0), p)
    if pack in (sg.packSnorm2x16, sg.packSnorm4x8):    # -128 / -32768 unpack to -1 like -127 / -32767
        return _snorm_round_trip(pack, unpack, p)
    np.testing.assert_array_equal(pack(unpack(p)), p)


def _snorm_round_trip(pack, unpack, p):
    v = unpack(p)
    np.testing.assert_array_equal(unpack(pack(v)), v)


@given(gs.vec(4, -2, 2, batch=3))
def test_pack_rounds_to_nearest(v):
    fields = sg.packUnorm4x8(v).view(np.uint8).reshape(3, 4)
    np.testing.assert_array_equal(fields, np.rint(np.clip(v, 0, 1) * np.float32(255)))
    assert (np.abs(sg.unpackUnorm4x8(sg.packUnorm4x8(v)) - np.clip(v, 0, 1)) <= 0.5 / 255 + 1e-7).all()
