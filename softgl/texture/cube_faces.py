"""Cube map face selection and seamless edge adjacency (GL 4.6 §8.13, Table 8.19).

Table 8.19 gives, for the major axis direction (the component of largest magnitude),
the face and the coordinates (sc, tc, ma); then (eq. 8.1)

    s = (sc / |ma| + 1) / 2,     t = (tc / |ma| + 1) / 2.

Face  ma   sc   tc          Face  ma   sc   tc
+X    rx  -rz  -ry          -X    rx  +rz  -ry
+Y    ry  +rx  +rz          -Y    ry  +rx  -rz
+Z    rz  +rx  -ry          -Z    rz  -rx  -ry

Ties, signed zeros, denormals and NaN (the spec leaves them open) follow one rule,
measured on Mesa llvmpipe 22.3 (tests/hard_cases/test_cube_directions.py):

* denormal components are flushed to zero, keeping their sign (llvmpipe runs FTZ);
* X is the major axis only if |x| > |y| and |x| > |z|; otherwise Y if |y| > |z|;
  otherwise Z. So ties go to Z over Y over X, and the zero vector selects a Z face;
* the face's sign is the sign *bit* of the major component: -0.0 selects the - face;
* a non-finite quotient sc/|ma| (zero vector, NaN input) reads as 0, the face centre.

The lecture's worked example R = (-4, 3, -1): |x| is largest and x < 0, face -X, with
sc = +rz = -1, tc = -ry = -3, |ma| = 4:

>>> import numpy as np
>>> face, s, t = face_coordinates(np.array([[-4.0, 3.0, -1.0]], np.float32))
>>> int(face[0]), FACE_NAMES[int(face[0])], float(s[0]), float(t[0])
(1, '-X', 0.375, 0.125)

The simplified remap s = 1/2 + y/2, t = 1/2 + z/2 (on y/|ma|, z/|ma|) gives
(0.875, 0.375) instead: it mirrors s and t and uses the wrong axis for s.

>>> 0.5 + (3 / 4) / 2, 0.5 + (-1 / 4) / 2
(0.875, 0.375)

Each numpy function ``x`` has its scalar numba twin ``x_numba`` (one lookup, the same
float32 operations), which the generated sampling kernels (``specialize``) call.
"""
from __future__ import annotations

import math

import numpy as np

from ..numba_config import njit

FACE_NAMES = ("+X", "-X", "+Y", "-Y", "+Z", "-Z")
#: Table 8.19 per face (GL order +X,-X,+Y,-Y,+Z,-Z): which component and sign give ma, sc, tc.
MA_AXIS = np.array([0, 0, 1, 1, 2, 2], np.int64)
MA_SIGN = np.array([1, -1, 1, -1, 1, -1], np.int64)
SC_AXIS = np.array([2, 2, 0, 0, 0, 0], np.int64)
SC_SIGN = np.array([-1, 1, 1, 1, 1, -1], np.int64)
TC_AXIS = np.array([1, 1, 2, 2, 1, 1], np.int64)
TC_SIGN = np.array([-1, -1, 1, -1, -1, -1], np.int64)

_TINY = np.float32(np.finfo(np.float32).tiny)


def flush_denormals(r: np.ndarray) -> np.ndarray:
    """Replace float32 denormals by a zero of the same sign."""
    return np.where(np.abs(r) < _TINY, np.copysign(np.float32(0), r), r).astype(np.float32)


def select_face(r: np.ndarray) -> np.ndarray:
    """(n, 3) float32 directions (already flushed) -> (n,) int64 face index (Table 8.19 + tie rule)."""
    a = np.abs(r)
    axis = np.where((a[:, 0] > a[:, 1]) & (a[:, 0] > a[:, 2]), 0, np.where(a[:, 1] > a[:, 2], 1, 2))
    negative = np.signbit(np.take_along_axis(r, axis[:, None], 1)[:, 0])
    return 2 * axis + negative


def face_components(r: np.ndarray, face: np.ndarray):
    """(sc, tc, ma) per Table 8.19 for each direction of ``r`` (n, 3) on ``face`` (n,)."""
    def pick(axis, sign):
        return np.take_along_axis(r, axis[face][:, None], 1)[:, 0] * sign[face].astype(np.float32)
    return pick(SC_AXIS, SC_SIGN), pick(TC_AXIS, TC_SIGN), pick(MA_AXIS, MA_SIGN)


def _unit(q: np.ndarray) -> np.ndarray:
    """sc/|ma| where finite, else 0 (zero vector, NaN or unordered input: the face centre)."""
    return np.where(np.isfinite(q), q, np.float32(0))


def face_coordinates(r: np.ndarray):
    """(n, 3) float32 directions -> face (n,) int64, s (n,), t (n,) float32 in [0, 1] (eq. 8.1)."""
    with np.errstate(all="ignore"):
        r = flush_denormals(np.asarray(r, np.float32))
        face = select_face(r)
        sc, tc, ma = face_components(r, face)
        ama = np.abs(ma)
        half = np.float32(0.5)
        s = (_unit(sc / ama) + np.float32(1)) * half
        t = (_unit(tc / ama) + np.float32(1)) * half
    return face, s, t


def face_derivatives(r: np.ndarray, dr: np.ndarray, face: np.ndarray):
    """(ds, dt) of eq. 8.1 for a change ``dr`` of the direction ``r`` on a fixed face.

    Quotient rule: d(sc/|ma|) = (dsc - (sc/|ma|) d|ma|) / |ma|, with d|ma| = sign(ma) dma
    (here ma >= 0 after the Table 8.19 sign, so d|ma| = dma); s = (.. + 1)/2 halves it.
    """
    with np.errstate(all="ignore"):
        r = flush_denormals(np.asarray(r, np.float32))
        sc, tc, ma = face_components(r, face)
        dsc, dtc, dma = face_components(np.asarray(dr, np.float32), face)
        ama = np.abs(ma)
        half = np.float32(0.5)
        ds = (dsc - _unit(sc / ama) * dma) / ama * half
        dt = (dtc - _unit(tc / ama) * dma) / ama * half
    return ds, dt


def fold_texel(face: np.ndarray, i: np.ndarray, j: np.ndarray, size):
    """Map texel (i, j) of ``face`` lying one texel outside the face to the adjacent face.

    Works in exact integer "doubled" coordinates where the cube has half-width ``size``:
    the texel centre is at sc2 = 2i + 1 - size, tc2 = 2j + 1 - size, ma = size. A texel
    past an edge (|sc2| = size + 1) belongs to the face across that edge: the point moves
    onto it (that axis becomes +-size, the old major axis +-(size - 1), the first row in).
    Inputs with both i and j outside (corners) are not foldable; callers handle them.
    ``size`` is an int or an int64 array like ``face``. Returns (face', i', j'), int64
    arrays; texels inside the face are returned unchanged.
    """
    size = np.broadcast_to(np.asarray(size, np.int64), face.shape)
    p = np.zeros((len(face), 3), np.int64)
    rows = np.arange(len(face))
    sc2, tc2 = 2 * i + 1 - size, 2 * j + 1 - size
    p[rows, MA_AXIS[face]] = MA_SIGN[face] * size
    p[rows, SC_AXIS[face]] = SC_SIGN[face] * sc2
    p[rows, TC_AXIS[face]] = TC_SIGN[face] * tc2
    for axis in (SC_AXIS[face], TC_AXIS[face]):
        out = np.abs(p[rows, axis]) > size
        p[rows[out], MA_AXIS[face][out]] = MA_SIGN[face][out] * (size[out] - 1)
        p[rows[out], axis[out]] = np.sign(p[rows[out], axis[out]]) * size[out]
    new_face = select_face(p.astype(np.float32))
    sc2 = SC_SIGN[new_face] * p[rows, SC_AXIS[new_face]]
    tc2 = TC_SIGN[new_face] * p[rows, TC_AXIS[new_face]]
    return new_face, (sc2 + size - 1) // 2, (tc2 + size - 1) // 2


@njit
def _pick_numba(a0, a1, a2, axis):
    """Component ``axis`` of (a0, a1, a2)."""
    return a0 if axis == 0 else (a1 if axis == 1 else a2)


@njit
def _flush_numba(x):
    return np.float32(math.copysign(0.0, x)) if abs(x) < _TINY else x


@njit
def _unit_numba(q):
    return q if (q == q and abs(q) < math.inf) else np.float32(0)


@njit
def select_face_numba(r0, r1, r2):
    """:func:`select_face` of one (flushed) direction."""
    a0, a1, a2 = abs(r0), abs(r1), abs(r2)
    ax = 0 if (a0 > a1 and a0 > a2) else (1 if a1 > a2 else 2)
    v = _pick_numba(r0, r1, r2, ax)
    return 2 * ax + (1 if math.copysign(1.0, v) < 0 else 0)


@njit
def face_coordinates_numba(r0, r1, r2):
    """:func:`face_coordinates` of one direction: (face, |ma|, sc/|ma|, tc/|ma|, s, t), the
    quotients (finite, else 0) kept for :func:`face_derivatives_numba`."""
    half, one = np.float32(0.5), np.float32(1)
    r0, r1, r2 = _flush_numba(r0), _flush_numba(r1), _flush_numba(r2)
    face = select_face_numba(r0, r1, r2)
    ama = abs(_pick_numba(r0, r1, r2, MA_AXIS[face]) * np.float32(MA_SIGN[face]))
    qs = _unit_numba(_pick_numba(r0, r1, r2, SC_AXIS[face]) * np.float32(SC_SIGN[face]) / ama)
    qt = _unit_numba(_pick_numba(r0, r1, r2, TC_AXIS[face]) * np.float32(TC_SIGN[face]) / ama)
    return face, ama, qs, qt, (qs + one) * half, (qt + one) * half


@njit
def face_derivatives_numba(face, ama, qs, qt, g0, g1, g2):
    """:func:`face_derivatives` of one direction change (g0, g1, g2), from
    :func:`face_coordinates_numba`'s face, |ma| and quotients: (ds, dt)."""
    half = np.float32(0.5)
    dma = _pick_numba(g0, g1, g2, MA_AXIS[face]) * np.float32(MA_SIGN[face])
    ds = (_pick_numba(g0, g1, g2, SC_AXIS[face]) * np.float32(SC_SIGN[face]) - qs * dma) / ama * half
    dt = (_pick_numba(g0, g1, g2, TC_AXIS[face]) * np.float32(TC_SIGN[face]) - qt * dma) / ama * half
    return ds, dt


@njit
def fold_texel_numba(face, i, j, size):
    """:func:`fold_texel` of one texel: (face', i', j')."""
    vma = MA_SIGN[face] * size
    vsc = SC_SIGN[face] * (2 * i + 1 - size)
    vtc = TC_SIGN[face] * (2 * j + 1 - size)
    if abs(vsc) > size:
        vma, vsc = MA_SIGN[face] * (size - 1), (size if vsc > 0 else -size)
    if abs(vtc) > size:
        vma, vtc = MA_SIGN[face] * (size - 1), (size if vtc > 0 else -size)
    ma, sc = MA_AXIS[face], SC_AXIS[face]
    p0 = vma if ma == 0 else (vsc if sc == 0 else vtc)
    p1 = vma if ma == 1 else (vsc if sc == 1 else vtc)
    p2 = vma if ma == 2 else (vsc if sc == 2 else vtc)
    ax = 0 if (abs(p0) > abs(p1) and abs(p0) > abs(p2)) else (1 if abs(p1) > abs(p2) else 2)
    nf = 2 * ax + (1 if _pick_numba(p0, p1, p2, ax) < 0 else 0)
    sc2 = SC_SIGN[nf] * _pick_numba(p0, p1, p2, SC_AXIS[nf])
    tc2 = TC_SIGN[nf] * _pick_numba(p0, p1, p2, TC_AXIS[nf])
    return nf, (sc2 + size - 1) // 2, (tc2 + size - 1) // 2


@njit
def seamless_plan_numba(face, i, j, size):
    """The texels of tap (i, j) of ``face`` on a seamless cube (§8.13.1), as the reference
    path's seamless tap reads them: (count, (face, row) x 3), row = j * size + i.

    count 1: the tap itself, or folded onto the adjacent face across an edge; count 3: a
    corner, the mean of the two folded neighbours and the face's own corner texel, summed
    in this order.
    """
    i, j = min(max(i, -1), size), min(max(j, -1), size)
    ci, cj = min(max(i, 0), size - 1), min(max(j, 0), size - 1)
    oi, oj = i != ci, j != cj
    if oi and oj:
        fa, ia, ja = fold_texel_numba(face, i, cj, size)
        fb, ib, jb = fold_texel_numba(face, ci, j, size)
        return 3, fa, ja * size + ia, fb, jb * size + ib, face, cj * size + ci
    f2, i2, j2 = fold_texel_numba(face, i, j, size) if (oi or oj) else (face, i, j)
    return 1, f2, j2 * size + i2, 0, 0, 0, 0
