"""Bit-level equality of two result arrays: what "the two paths agree bit for bit" means.

``np.testing.assert_array_equal`` equates -0.0 and +0.0, and a tolerance hides a last-bit
difference; twin tests (a numba fast path against its numpy reference, compiled against
eager shaders) need the stricter relation of :func:`assert_bits_equal`.
"""
from __future__ import annotations

import numpy as np

_UINT = {2: np.uint16, 4: np.uint32, 8: np.uint64}


def assert_bits_equal(a, b, err_msg: str = "") -> None:
    """Raise AssertionError unless ``a`` and ``b`` hold the same values bit for bit.

    The shapes and dtypes must be equal (no conversion). Floating-point values compare by
    their bit patterns, so -0.0 differs from +0.0, except that any NaN equals any NaN
    (payloads and signs of NaN are not compared) while a NaN never equals a number.
    Other dtypes compare exactly.

    >>> assert_bits_equal(np.float32([0.0, np.nan]), np.float32([0.0, -np.nan]))
    >>> assert_bits_equal(np.float32([0.0]), np.float32([-0.0]))
    Traceback (most recent call last):
    ...
    AssertionError: 1 of 1 elements differ in their bits; first at (0,): 0.0 vs -0.0
    """
    a, b = np.asarray(a), np.asarray(b)
    prefix = f"{err_msg}: " if err_msg else ""
    if a.shape != b.shape:
        raise AssertionError(f"{prefix}shapes differ: {a.shape} vs {b.shape}")
    if a.dtype != b.dtype:
        raise AssertionError(f"{prefix}dtypes differ: {a.dtype} vs {b.dtype}")
    if a.dtype.kind == "f":
        u = _UINT[a.dtype.itemsize]
        nan_a, nan_b = np.isnan(a), np.isnan(b)
        same = np.where(nan_a | nan_b, nan_a & nan_b,
                        np.ascontiguousarray(a).view(u) == np.ascontiguousarray(b).view(u))
    else:
        same = a == b
    if not np.all(same):
        bad = np.argwhere(~np.asarray(same))
        first = tuple(int(i) for i in bad[0])
        raise AssertionError(f"{prefix}{len(bad)} of {a.size} elements differ in their bits; first at "
                             f"{first}: {a[first].item()!r} vs {b[first].item()!r}")
