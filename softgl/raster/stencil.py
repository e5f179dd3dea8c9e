"""The stencil test and its operations (GL 4.6 §17.3.3).

A fragment passes if ``(ref & mask) <func> (stencil & mask)``, func one of the comparison
functions of the depth test (NEVER ... ALWAYS). Then one of three operations updates the
stored value -- ``sfail`` when the stencil test fails (the fragment is discarded),
``dpfail`` when it passes and the depth test fails, ``dppass`` when both pass (or the
depth test is off) -- through the write mask: ``s = (s & ~wmask) | (new & wmask)``.
Operations: KEEP, ZERO, REPLACE (ref), INCR / DECR (clamped to [0, 255]), INVERT,
INCR_WRAP / DECR_WRAP. Front and back faces have their own state (glStencilFuncSeparate,
glStencilOpSeparate, glStencilMaskSeparate); points and lines are front faces.

The state arrives packed by ``stencil_state`` as (2, 7) int64 rows, front then back:
(func code, ref, mask, sfail, dpfail, dppass, write mask), operations as indices into OPS.
``op_value`` (numba) and ``op_array`` (numpy) are the two paths of one rule.
"""
from __future__ import annotations

import numpy as np

from ..enums import compare_func_code
from ..numba_config import njit
from .state import gl_enum

KEEP, REPLACE, INCR, DECR, INVERT, INCR_WRAP, DECR_WRAP = 0x1E00, 0x1E01, 0x1E02, 0x1E03, 0x150A, 0x8507, 0x8508
ZERO = 0x0000
OPS = {KEEP: "keep", ZERO: "zero", REPLACE: "replace", INCR: "incr", DECR: "decr", INVERT: "invert",
       INCR_WRAP: "incr_wrap", DECR_WRAP: "decr_wrap"}


def _faces(argument: str, value, size: int):
    """One state for both faces, or a (front, back) pair of them."""
    if isinstance(value, dict):
        return value["front"], value["back"]
    items = tuple(value) if not isinstance(value, (str, int)) else (value,)
    if len(items) == 2 and all(isinstance(v, (tuple, list)) for v in items):
        return items
    if len(items) != size:
        raise ValueError(f"{argument}: expected {size} values or a (front, back) pair, got {value!r}")
    return items, items


def stencil_state(func, op, write_mask) -> np.ndarray:
    """The packed (2, 7) state of glStencilFunc(func, ref, mask) = ``func``,
    glStencilOp(sfail, dpfail, dppass) = ``op`` and glStencilMask = ``write_mask`` (each
    for both faces, or a dict / pair per face)."""
    funcs, ops = _faces("stencil_func", func, 3), _faces("stencil_op", op, 3)
    masks = write_mask if isinstance(write_mask, (tuple, list)) else (write_mask, write_mask)
    if len(masks) != 2:
        raise ValueError(f"stencil_write_mask: expected a mask or a (front, back) pair, got {write_mask!r}")
    rows = []
    for (f, ref, mask), ops3, wmask in zip(funcs, ops, masks):
        if len(ops3) != 3:
            raise ValueError(f"stencil_op: expected (sfail, dpfail, dppass), got {ops3!r}")
        codes = [list(OPS).index(gl_enum("stencil_op", o, OPS)) for o in ops3]
        rows.append([compare_func_code("stencil_func", f), min(max(int(ref), 0), 255), int(mask) & 255]
                    + codes + [int(wmask) & 255])
    return np.array(rows, np.int64)


@njit
def op_value(op: int, s: int, ref: int, wmask: int) -> int:
    """Fast path: the stored stencil value after operation code ``op`` on ``s``."""
    if op == 0:
        v = s
    elif op == 1:
        v = 0
    elif op == 2:
        v = ref
    elif op == 3:
        v = min(s + 1, 255)
    elif op == 4:
        v = max(s - 1, 0)
    elif op == 5:
        v = ~s & 255
    elif op == 6:
        v = (s + 1) & 255
    else:
        v = (s - 1) & 255
    return (s & ~wmask) | (v & wmask)


def op_array(op: int, s: np.ndarray, ref, wmask) -> np.ndarray:
    """Reference path of op_value over (k,) int64 stored values (ref, wmask scalars or (k,))."""
    v = (s, np.zeros_like(s), s * 0 + ref, np.minimum(s + 1, 255), np.maximum(s - 1, 0),
         ~s & 255, (s + 1) & 255, (s - 1) & 255)[op]
    return (s & ~wmask) | (v & wmask)


def stencil_array(st: np.ndarray, s: np.ndarray, depth_passed: np.ndarray):
    """Reference path: the stencil test of fragments with states ``st`` (k, 7) over stored
    values ``s`` (k,) int64, given their depth test results; (passed (k,) bool, new values)."""
    from .depth import depth_pass_array
    ok = np.zeros(len(s), bool)
    for code in np.unique(st[:, 0]):
        sel = st[:, 0] == code
        ok[sel] = depth_pass_array(int(code), st[sel, 1] & st[sel, 2], s[sel] & st[sel, 2])
    column = np.where(~ok, 3, np.where(~depth_passed, 4, 5))
    op = st[np.arange(len(s)), column]
    new = s.copy()
    for code in np.unique(op):
        sel = op == code
        new[sel] = op_array(int(code), s[sel], st[sel, 1], st[sel, 6])
    return ok & depth_passed, new
