"""GLSL 4.60 §8.8 integer functions, against Python's unbounded integers."""
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

import softgl as sg

u32 = hnp.arrays(np.uint32, 5, elements=st.integers(0, 2**32 - 1))
i32 = hnp.arrays(np.int32, 5, elements=st.integers(-2**31, 2**31 - 1))
fields = st.tuples(st.integers(0, 32), st.integers(0, 32)).filter(lambda ob: ob[0] + ob[1] <= 32)


def _signed(v, bits=32):
    return v - (1 << bits) if bits and v >> (bits - 1) & 1 else v


@given(u32, u32)
def test_carry_borrow_and_wide_products(x, y):
    s, c = sg.uaddCarry(x, y)
    d, b = sg.usubBorrow(x, y)
    hi, lo = sg.umulExtended(x, y)
    for r in (s, c, d, b, hi, lo):
        assert r.dtype == np.uint32
    for k in range(5):
        a, bb = int(x[k]), int(y[k])
        assert (int(c[k]) << 32) + int(s[k]) == a + bb
        assert int(d[k]) == (a - bb) % 2**32 and int(b[k]) == (a < bb)
        assert (int(hi[k]) << 32) + int(lo[k]) == a * bb


@given(i32, i32)
def test_signed_wide_product(x, y):
    hi, lo = sg.imulExtended(x, y)
    assert hi.dtype == lo.dtype == np.int32
    for k in range(5):
        assert (int(hi[k]) << 32) + (int(lo[k]) & 0xFFFFFFFF) == int(x[k]) * int(y[k])


@given(i32, fields)
def test_bitfield_extract_and_insert(x, ob):
    offset, bits = ob
    u = x.view(np.uint32)
    ru, ri = sg.bitfieldExtract(u, offset, bits), sg.bitfieldExtract(x, offset, bits)
    assert ru.dtype == np.uint32 and ri.dtype == np.int32
    ins = sg.bitfieldInsert(x, x[::-1], offset, bits)
    assert ins.dtype == np.int32
    mask = ((1 << bits) - 1) << offset
    for k in range(5):
        field = (int(u[k]) >> offset) & ((1 << bits) - 1)
        assert int(ru[k]) == field and int(ri[k]) == _signed(field, bits)
        want = (int(u[k]) & ~mask | (int(u[::-1][k]) << offset) & mask) & 0xFFFFFFFF
        assert int(ins.view(np.uint32)[k]) == want


@given(i32)
def test_bit_reverse_count_lsb_msb(x):
    u = x.view(np.uint32)
    rev, cnt, lsb, msb_u, msb_i = (sg.bitfieldReverse(u), sg.bitCount(x), sg.findLSB(x), sg.findMSB(u),
                                   sg.findMSB(x))
    assert rev.dtype == np.uint32 and cnt.dtype == lsb.dtype == msb_u.dtype == msb_i.dtype == np.int32
    assert sg.bitfieldReverse(x).dtype == np.int32
    for k in range(5):
        v = int(u[k])
        assert int(rev[k]) == int(f"{v:032b}"[::-1], 2)
        assert int(cnt[k]) == bin(v).count("1")
        assert int(lsb[k]) == ((v & -v).bit_length() - 1)
        assert int(msb_u[k]) == v.bit_length() - 1
        s = int(x[k])
        assert int(msb_i[k]) == (s if s >= 0 else ~s).bit_length() - 1


def test_edge_values():
    assert sg.findMSB(np.int32([0, -1, 1, -2])).tolist() == [-1, -1, 0, 0]
    assert sg.findLSB(np.uint32([0, 2**31])).tolist() == [-1, 31]
    assert int(sg.bitfieldExtract(np.int32(-8), 0, 0)) == 0
    assert int(sg.bitfieldExtract(np.int32(5), 30, 4)) == 0         # offset + bits > 32: undefined -> 0
    assert int(sg.bitCount(7)) == 3                                    # a Python int is an int32


def test_type_errors_name_the_argument():
    with pytest.raises(TypeError, match="value"):
        sg.bitCount(np.float32([1.0]))
    with pytest.raises(TypeError, match="x"):
        sg.uaddCarry(np.int32([1]), np.uint32([1]))
    with pytest.raises(TypeError, match="offset"):
        sg.bitfieldExtract(np.int32([1]), 0.5, 1)
