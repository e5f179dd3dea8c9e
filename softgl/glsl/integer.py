"""Integer functions, GLSL 4.60 §8.8.

Component-wise on int32 and uint32 arrays of any shape (Python ints are int32); the
result keeps the argument's type unless stated. Results wrap modulo 2^32 as GLSL's do.
GLSL returns some results through ``out`` arguments; here they are returned as a tuple
in the ``out`` arguments' order. Where GLSL leaves a result undefined (a bitfield
``offset`` or ``bits`` outside 0..32 or ``offset + bits > 32``), the result is 0, so an
inactive lane of a masked shader cannot raise.
"""
from __future__ import annotations

import numpy as np

from ._args import integer, quiet, unify
from .trace import traceable

_U32 = np.uint32
_MASK32 = np.uint64(0xFFFFFFFF)


def _uints(**named) -> list[np.ndarray]:
    return unify("u", **named)


def _bits_u32(x: np.ndarray) -> np.ndarray:
    return x.view(_U32) if x.dtype == np.int32 else x


@traceable
def uaddCarry(x, y):
    """``(x + y mod 2^32, carry)`` for uint (§8.8): carry is 1 where the sum overflowed, else 0."""
    x, y = _uints(x=x, y=y)
    with quiet():
        s = x + y
    return s[()], (s < x).astype(_U32)[()]


@traceable
def usubBorrow(x, y):
    """``(x - y mod 2^32, borrow)`` for uint (§8.8): borrow is 1 where y > x, else 0."""
    x, y = _uints(x=x, y=y)
    with quiet():
        d = x - y
    return d[()], (x < y).astype(_U32)[()]


@traceable
def umulExtended(x, y):
    """``(msb, lsb)``: the high and low 32 bits of the 64-bit product of two uint (§8.8)."""
    x, y = _uints(x=x, y=y)
    p = x.astype(np.uint64) * y.astype(np.uint64)
    return (p >> np.uint64(32)).astype(_U32)[()], (p & _MASK32).astype(_U32)[()]


@traceable
def imulExtended(x, y):
    """``(msb, lsb)``: the high and low 32 bits of the 64-bit product of two int (§8.8), both int32."""
    x, y = unify("i", x=x, y=y)
    p = x.astype(np.int64) * y.astype(np.int64)
    return (p >> np.int64(32)).astype(np.int32)[()], p.astype(np.int32)[()]


def _field(offset, bits, shape) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(offset, bits, defined) as int64 arrays broadcast to ``shape``."""
    o = np.broadcast_to(integer("offset", offset).astype(np.int64), shape)
    b = np.broadcast_to(integer("bits", bits).astype(np.int64), shape)
    ok = (o >= 0) & (b >= 0) & (o + b <= 32)
    return np.where(ok, o, 0), np.where(ok, b, 0), ok


@traceable
def bitfieldExtract(value, offset, bits):
    """Bits ``[offset, offset + bits)`` of ``value`` in the low bits of the result (§8.8).

    uint: the high bits are 0; int: the field is sign-extended from bit ``bits - 1``.
    ``bits == 0`` gives 0.
    """
    v = integer("value", value)
    shape = np.broadcast_shapes(v.shape, np.shape(offset), np.shape(bits))
    o, b, ok = _field(offset, bits, shape)
    field = (_bits_u32(np.broadcast_to(v, shape)).astype(np.int64) >> o) & ((np.int64(1) << b) - 1)
    if v.dtype == np.int32:
        sign = (b > 0) & ((field >> np.maximum(b - 1, 0)) & 1 == 1)
        field = np.where(sign, field - (np.int64(1) << b), field)
    return np.where(ok, field, 0).astype(v.dtype)[()]


@traceable
def bitfieldInsert(base, insert, offset, bits):
    """``base`` with bits ``[offset, offset + bits)`` replaced by the low ``bits`` bits of ``insert`` (§8.8)."""
    base, insert = unify("iu", base=base, insert=insert)
    o, b, ok = _field(offset, bits, base.shape)
    mask = (((np.int64(1) << b) - 1) << o).astype(np.uint64)
    u_base, u_ins = _bits_u32(base).astype(np.uint64), _bits_u32(insert).astype(np.uint64)
    r = (u_base & ~mask) | ((u_ins << o.astype(np.uint64)) & mask)
    r = np.where(ok, r & _MASK32, 0).astype(_U32)
    return (r.view(np.int32) if base.dtype == np.int32 else r)[()]


@traceable
def bitfieldReverse(value):
    """``value`` with bit n moved to bit 31 - n (§8.8)."""
    v = integer("value", value)
    u = _bits_u32(v).copy()
    for shift, mask in ((1, 0x55555555), (2, 0x33333333), (4, 0x0F0F0F0F), (8, 0x00FF00FF), (16, 0x0000FFFF)):
        s, m = _U32(shift), _U32(mask)
        u = ((u >> s) & m) | ((u & m) << s)
    return (u.view(np.int32) if v.dtype == np.int32 else u)[()]


@traceable
def bitCount(value):
    """Number of 1 bits in ``value`` (§8.8) -> int32 (for int and uint)."""
    return np.bitwise_count(_bits_u32(integer("value", value))).astype(np.int32)[()]


def _msb(u: np.ndarray) -> np.ndarray:
    # float64 holds every uint32 exactly; frexp's exponent is the bit length
    return np.where(u == 0, -1, np.frexp(u.astype(np.float64))[1] - 1).astype(np.int32)


@traceable
def findLSB(value):
    """Index of the lowest 1 bit of ``value``, -1 for 0 (§8.8) -> int32."""
    u = _bits_u32(integer("value", value))
    with quiet():
        return _msb(u & (~u + _U32(1)))[()]


@traceable
def findMSB(value):
    """Index of the highest bit that differs from the sign bit (§8.8) -> int32.

    uint: the highest 1 bit; int: the highest 1 bit of a positive value and the highest
    0 bit of a negative one. 0 (and -1 for int) give -1.
    """
    v = integer("value", value)
    if v.dtype == np.int32:
        v = np.where(v < 0, ~v, v)
    return _msb(_bits_u32(np.asarray(v)))[()]
