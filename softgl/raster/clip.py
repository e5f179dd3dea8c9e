"""Clipping in homogeneous clip space (GL 4.6 §13.7).

The view volume is -w <= x, y, z <= w. softgl clips exactly against the near (z = -w)
and far (z = w) planes, and against a guard band |x|, |y| <= GUARD * w instead of the
x and y planes: pixels outside the viewport are never visited (setup.py clamps each
triangle's bounding box), so clipping at the guard band only keeps window coordinates
within fixed-point range. Triangles wholly outside one view-volume plane are dropped,
as are triangles with a non-finite clip coordinate (NaN or Inf: GL leaves them
undefined; softgl defines them as not drawn).

Clipping is Sutherland-Hodgman, vectorized over the triangles that cross a plane. A new
vertex on edge (inside P, outside Q) is P + t (Q - P), t = d_P / (d_P - d_Q), with every
varying re-interpolated linearly in clip space (§13.7, eq. 13.5). It is always computed
from the inside end, so the two triangles sharing an edge get the same point and stay
watertight. A clipped polygon becomes a triangle fan; each fan triangle remembers the
primitive it came from (for flat varyings and primitive order).

Huge coordinates: in float64, d = x + GUARD w rounds to x once |x| / |w| exceeds ~2^53 /
GUARD, and P + t (Q - P) cancels catastrophically when the endpoints are far larger than
the point it lands on (a square of +-1e30 would be clipped to (0, 0) instead of
(-63, -63)). Positive rescaling of the homogeneous endpoints does not help (the
cancellation is geometric), so an intersection on an edge with an endpoint coordinate
beyond EXACT_ABOVE is computed in exact rational arithmetic (fractions.Fraction: every
float64 is a rational) and rounded once to float64. The choice depends only on the
edge's two endpoints, so triangles sharing an edge still get the same point.
"""
from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

import numpy as np

from ..numba_config import current_backend, njit

#: Guard band in NDC units: window coordinates stay within (GUARD + 1) * MAX_SIZE / 2
#: = 2^19.0x pixels, which keeps setup.py's 8-sub-pixel-bit edge functions in int64.
GUARD = 63.0

#: An edge with an endpoint clip coordinate above this in magnitude is clipped exactly
#: (see the module docstring); below it float64 keeps ~1e-11 relative accuracy at the
#: guard band.
EXACT_ABOVE = 2.0 ** 16

#: Clip planes as rows p with p . (x, y, z, w) >= 0 inside: near, far, then the guard band.
_CLIP_PLANES = np.array([[0, 0, 1, 1], [0, 0, -1, 1],
                         [1, 0, 0, GUARD], [-1, 0, 0, GUARD],
                         [0, 1, 0, GUARD], [0, -1, 0, GUARD]], np.float64)
#: The view volume's own planes, for trivial rejection.
_VIEW_PLANES = np.array([[0, 0, 1, 1], [0, 0, -1, 1], [1, 0, 0, 1], [-1, 0, 0, 1],
                         [0, 1, 0, 1], [0, -1, 0, 1]], np.float64)


@dataclass
class Clipped:
    """Triangles ready for setup, in primitive order.

    position: (N, 4) float64 clip coordinates; smooth: (N, C) float32 varyings
    (the input vertices first, then the vertices clipping made).
    tris: (m, 3) int64 vertex indices; prim: (m,) int64 index of the source triangle.
    """
    position: np.ndarray
    smooth: np.ndarray
    tris: np.ndarray
    prim: np.ndarray


def _exact_intersection(a: np.ndarray, b: np.ndarray, plane: np.ndarray) -> np.ndarray:
    """The point of edge a (inside) -> b (outside) on ``plane`` (a row over all D
    columns), computed exactly in rationals and rounded once to float64."""
    fa = [Fraction(float(v)) for v in a]
    fb = [Fraction(float(v)) for v in b]
    fp = [Fraction(float(v)) for v in plane]
    da = sum(p * v for p, v in zip(fp, fa))
    db = sum(p * v for p, v in zip(fp, fb))
    if da == db:                           # degenerate: float and exact signs disagree
        return a.copy()
    t = min(max(da / (da - db), Fraction(0)), Fraction(1))
    return np.array([float(u + t * (v - u)) for u, v in zip(fa, fb)], np.float64)


def _clip_polygons(poly: np.ndarray, count: np.ndarray, plane: np.ndarray):
    """Clip convex polygons (t, K, D) with ``count`` (t,) vertices against one plane.

    Columns 0..3 of D are clip coordinates, then the varyings, then the user clip
    distances; ``plane`` is a row over all D columns (inside where ``plane . v >= 0``).
    Returns (t, K+1, D) and the new counts.
    """
    t, k, _ = poly.shape
    d = poly @ plane
    i = np.arange(k)
    valid = i < count[:, None]
    nxt = (i + 1) % np.maximum(count, 1)[:, None]
    d_next = np.take_along_axis(d, nxt, axis=1)
    q = np.take_along_axis(poly, nxt[:, :, None], axis=1)
    inside, next_inside = d >= 0, d_next >= 0
    crossing = valid & (inside != next_inside)
    # Interpolate from the inside end of the edge (see the module docstring).
    a = np.where(inside[:, :, None], poly, q)
    b = np.where(inside[:, :, None], q, poly)
    da, db = np.where(inside, d, d_next), np.where(inside, d_next, d)
    with np.errstate(invalid="ignore", divide="ignore"):
        s = np.where(crossing, da / (da - db), 0.0)
    new = a + s[:, :, None] * (b - a)
    huge = crossing & (np.maximum(np.abs(a[:, :, :4]).max(axis=2),
                                  np.abs(b[:, :, :4]).max(axis=2)) > EXACT_ABOVE)
    for ti, ki in zip(*np.nonzero(huge)):
        new[ti, ki] = _exact_intersection(a[ti, ki], b[ti, ki], plane)
    candidates = np.stack([poly, new], axis=2).reshape(t, 2 * k, -1)
    keep = np.stack([valid & inside, crossing], axis=2).reshape(t, 2 * k)
    order = np.argsort(~keep, axis=1, kind="stable")[:, :k + 1]
    return np.take_along_axis(candidates, order[:, :, None], axis=1), keep.sum(axis=1)


def _classify_reference(position: np.ndarray, tris: np.ndarray, depth_clamp: bool = False):
    """(keep, whole) (m,) bool: not dropped (finite, not wholly outside one view-volume
    plane); and of those, inside every clip plane. Plane distances are the elementwise
    float64 expressions z + w, w - z, x + GUARD w, ... (no fused multiply-add), which
    _classify_numba evaluates identically. ``depth_clamp``: no near and far planes
    (GL_DEPTH_CLAMP, §13.7), whose distances then read as positive."""
    x, y, z, w = position.T
    with np.errstate(invalid="ignore", over="ignore"):
        finite = np.isfinite(position).all(axis=1)[tris].all(axis=1)
        near, far = (np.abs(w) + 1.0, np.abs(w) + 1.0) if depth_clamp else (z + w, w - z)
        view = np.stack([near, far, x + w, w - x, y + w, w - y], axis=1)
        gw = GUARD * w
        guard = np.stack([near, far, x + gw, gw - x, y + gw, gw - y], axis=1)
        outside_view = (view < 0)[tris].all(axis=1).any(axis=1)
        inside_all = (guard >= 0).all(axis=1)[tris].all(axis=1)
    keep = finite & ~outside_view
    return keep, keep & inside_all


@njit
def _classify_numba(position, tris, depth_clamp):
    n, m = len(position), len(tris)
    out_bits = np.empty(n, np.int64)        # bit p: outside view plane p
    in_all = np.empty(n, np.bool_)
    finite = np.empty(n, np.bool_)
    for v in range(n):
        x, y, z, w = position[v, 0], position[v, 1], position[v, 2], position[v, 3]
        finite[v] = np.isfinite(x) and np.isfinite(y) and np.isfinite(z) and np.isfinite(w)
        gw = GUARD * w
        near, far = (abs(w) + 1.0, abs(w) + 1.0) if depth_clamp else (z + w, w - z)
        out_bits[v] = ((near < 0) * 1 | (far < 0) * 2 | (x + w < 0) * 4 | (w - x < 0) * 8
                       | (y + w < 0) * 16 | (w - y < 0) * 32)
        in_all[v] = (near >= 0 and far >= 0 and x + gw >= 0 and gw - x >= 0
                     and y + gw >= 0 and gw - y >= 0)
    keep = np.empty(m, np.bool_)
    whole = np.empty(m, np.bool_)
    for t in range(m):
        a, b, c = tris[t, 0], tris[t, 1], tris[t, 2]
        keep[t] = (finite[a] and finite[b] and finite[c]
                   and (out_bits[a] & out_bits[b] & out_bits[c]) == 0)
        whole[t] = keep[t] and in_all[a] and in_all[b] and in_all[c]
    return keep, whole


def clip_triangles(position: np.ndarray, smooth: np.ndarray, tris: np.ndarray,
                   distances: np.ndarray | None = None, depth_clamp: bool = False) -> Clipped:
    """Drop, pass through or clip each triangle (m, 3) of vertices ``position`` (n, 4).

    ``distances`` (n, P) float64: the enabled user clip distances (gl_ClipDistance[i],
    §13.7.1), interpolated linearly like the varyings; a point is kept where every one is
    >= 0, so a triangle with all three vertices below 0 on one distance is dropped.
    ``depth_clamp``: GL_DEPTH_CLAMP, no clipping at the near and far planes (the guard band
    still drops what lies behind the eye, w <= 0).
    """
    if current_backend() == "numba":
        keep, whole = _classify_numba(np.ascontiguousarray(position, np.float64),
                                      np.ascontiguousarray(tris, np.int64), bool(depth_clamp))
    else:
        keep, whole = _classify_reference(position, tris, depth_clamp)
    user = np.zeros((len(position), 0)) if distances is None else np.asarray(distances, np.float64)
    if user.shape[1]:
        with np.errstate(invalid="ignore"):
            below = (user < 0)[tris]                          # (m, 3, P)
        keep = keep & ~below.all(axis=1).any(axis=1)
        whole = whole & keep & ~below.any(axis=(1, 2))
    cross = np.flatnonzero(keep & ~whole)
    prim_whole = np.flatnonzero(whole)
    if len(cross) == 0:
        return Clipped(position, smooth, tris[prim_whole], prim_whole)

    v = tris[cross]
    c = smooth.shape[1]
    poly = np.concatenate([position[v], smooth[v].astype(np.float64), user[v]], axis=2)
    count = np.full(len(cross), 3)
    fixed = _CLIP_PLANES[2:] if depth_clamp else _CLIP_PLANES
    planes = np.zeros((len(fixed) + user.shape[1], poly.shape[2]))
    planes[:len(fixed), :4] = fixed
    planes[np.arange(len(fixed), len(planes)), 4 + c + np.arange(user.shape[1])] = 1.0
    for plane in planes:
        poly, count = _clip_polygons(poly, count, plane)
    # Fan triangulation (0, j, j + 1), j = 1 .. count - 2, of each clipped polygon.
    k = poly.shape[1]
    base = len(position) + k * np.arange(len(cross))
    j = np.arange(1, k - 1)
    fan_ok = j[None, :] < (count - 1)[:, None]                 # (t, k - 2)
    fan = np.stack([np.broadcast_to(base[:, None], fan_ok.shape), base[:, None] + j,
                    base[:, None] + j + 1], axis=2)[fan_ok]
    fan_prim = np.broadcast_to(cross[:, None], fan_ok.shape)[fan_ok]
    flat_poly = poly.reshape(-1, poly.shape[2])
    all_tris = np.concatenate([tris[prim_whole], fan])
    all_prim = np.concatenate([prim_whole, fan_prim])
    order = np.argsort(all_prim, kind="stable")
    return Clipped(np.concatenate([position, flat_poly[:, :4]]),
                   np.concatenate([smooth, flat_poly[:, 4:4 + c].astype(np.float32)]),
                   all_tris[order], all_prim[order])
