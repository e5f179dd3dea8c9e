"""Texel coordinate wrapping, GL 4.6 §8.14.2, Table 8.20 (reference path, numpy).

Applied to integer texel coordinates (i = floor(u) for NEAREST, i0 = floor(u - 1/2) and
i0 + 1 for LINEAR), with ``size`` the level's width or height:

    REPEAT                mod(i, size)
    CLAMP_TO_EDGE         clamp(i, 0, size - 1)
    CLAMP_TO_BORDER       clamp(i, -1, size)          (-1 and size read the border colour)
    MIRRORED_REPEAT       (size - 1) - mirror(mod(i, 2 size) - size)
    MIRROR_CLAMP_TO_EDGE  clamp(mirror(i), 0, size - 1)

with mirror(a) = a if a >= 0 else -(1 + a). The result is in [0, size - 1], or -1 for a
border texel (CLAMP_TO_BORDER only).

``wrap`` is the numpy reference; ``wrap_numba`` its scalar twin (one coordinate), which the
generated sampling kernels call with the mode as a literal, so LLVM keeps only that mode's
arithmetic. Every mode maps [0, size) to itself; REPEAT on a power-of-two size is a mask,
and on other sizes one step for the neighbours of the edges, so the common cases need no
integer division. ``wrap_source`` writes REPEAT and CLAMP_TO_EDGE as an expression for a
generated kernel to hold in line.
"""
from __future__ import annotations

import numpy as np

from ..enums import CLAMP_TO_BORDER, CLAMP_TO_EDGE, MIRROR_CLAMP_TO_EDGE, MIRRORED_REPEAT, REPEAT

from ..numba_config import njit

BORDER = -1


def mirror(a: np.ndarray) -> np.ndarray:
    """Table 8.20's mirror(a): a if a >= 0 else -(1 + a)."""
    return np.where(a >= 0, a, -(1 + a))


def wrap(i: np.ndarray, size, mode: int) -> np.ndarray:
    """Wrap int64 texel coordinates ``i`` into [0, size) per Table 8.20 (BORDER = -1 outside).

    ``size`` is an int or an int64 array broadcasting with ``i``.
    """
    if mode == REPEAT:
        return np.mod(i, size)
    if mode == CLAMP_TO_EDGE:
        return np.clip(i, 0, size - 1)
    if mode == CLAMP_TO_BORDER:
        return np.where((i < 0) | (i >= size), BORDER, i)
    if mode == MIRRORED_REPEAT:
        return (size - 1) - mirror(np.mod(i, 2 * size) - size)
    if mode == MIRROR_CLAMP_TO_EDGE:
        return np.clip(mirror(i), 0, size - 1)
    raise ValueError(f"mode: unknown wrap mode {mode:#x}")


@njit
def mirror_numba(a):
    """:func:`mirror` of one integer."""
    return a if a >= 0 else -(1 + a)


@njit
def wrap_numba(i, size, mode):
    """:func:`wrap` of one integer texel coordinate (BORDER = -1 outside, CLAMP_TO_BORDER)."""
    if mode == REPEAT and size & (size - 1) == 0:
        return i & (size - 1)
    if 0 <= i < size:
        return i
    if mode == REPEAT:
        if -size <= i < 0:
            return i + size
        if size <= i < 2 * size:
            return i - size
        return i % size
    if mode == CLAMP_TO_EDGE:
        return min(max(i, 0), size - 1)
    if mode == CLAMP_TO_BORDER:
        return BORDER
    if mode == MIRRORED_REPEAT:
        return (size - 1) - mirror_numba(i % (2 * size) - size)
    return min(max(mirror_numba(i), 0), size - 1)          # MIRROR_CLAMP_TO_EDGE


def wrap_source(mode: int, i: str, size: str) -> str:
    """:func:`wrap_numba` of CLAMP_TO_EDGE, or of REPEAT on a power-of-two ``size`` (a mask),
    as a Python expression of the names ``i`` and ``size``, for a generated kernel."""
    if mode == REPEAT:
        return f"({i}) & ({size} - 1)"
    if mode == CLAMP_TO_EDGE:
        return f"min(max({i}, 0), {size} - 1)"
    raise ValueError(f"mode: wrap_source writes REPEAT and CLAMP_TO_EDGE, got {mode:#x}")
