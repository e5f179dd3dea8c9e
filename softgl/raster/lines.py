"""Lines of width 1 (GL 4.6 §10.1.2-§10.1.4 assembly, §13.7 clipping, §14.5 rasterization).

Assembly: LINES pairs (2i, 2i + 1), LINE_STRIP (i, i + 1), LINE_LOOP the strip and
(last, first); primitive restart ends a strip or loop. The provoking vertex (Table 13.3)
is the second vertex of a segment (LAST_VERTEX_CONVENTION) or the first.

Clipping: each segment is cut to the near and far planes (not with GL_DEPTH_CLAMP), the
guard band of clip.py and the enabled user clip distances, in clip space, its varyings
re-interpolated linearly there (§13.7 eq. 13.5).

Rasterization follows the diamond-exit rule (§14.5.1) as Mesa llvmpipe implements it: a
segment becomes a parallelogram one pixel across its minor axis, whose two ends are
moved by half a pixel along the major axis where the rule says the end pixel is (or is
not) drawn -- the pixel of the start point is drawn if the segment leaves its diamond
|x - x_c| + |y - y_c| < 1/2, the end point's if the segment reaches its diamond without
ending inside it. softgl draws the parallelogram as two triangles through the triangle
pipeline, so every state (depth, blending, masks, formats, the compiled shader) applies.
Window positions and the rule's tests are computed in float32, as llvmpipe does, and
the corners snapped as its fixed point snaps them (round half away from zero).

Varyings: as on llvmpipe, a varying is linear along the major axis in window space and
perspective-correct (§14.5.1 eq. 14.5 evaluated on the unmoved segment): each corner gets
the value the segment's interpolation gives at its major coordinate, with the clip w of
that point, so the triangles' perspective-correct rule reproduces it everywhere. Lines
face the front. The per-segment decisions are scalar numba functions (their plain-Python
twins run under NUMBA_DISABLE_JIT, and a test compares the two); the rest is numpy.
"""
from __future__ import annotations

import numpy as np

from ..numba_config import njit
from .assembly import _element_indices
from .clip import GUARD
from .state import LINE_LOOP, LINES
from .vertex_stage import VertexOutput

_F = np.float32


def segments(indices, n: int, mode: int, restart_index=None) -> np.ndarray:
    """The segments (s, 2) int64 of a LINES / LINE_STRIP / LINE_LOOP vertex sequence."""
    seq = np.arange(n, dtype=np.int64) if indices is None else _element_indices(
        np.asarray(indices).reshape(-1), n, restart_index)
    runs = [seq]
    if restart_index is not None and indices is not None:
        restart = seq == restart_index
        runs = np.split(seq[~restart], np.flatnonzero(np.diff(np.cumsum(restart)[~restart])) + 1)
    parts = [np.zeros((0, 2), np.int64)]
    for run in runs:
        if mode == LINES:
            parts.append(run[:2 * (len(run) // 2)].reshape(-1, 2))
        elif len(run) >= 2:
            parts.append(np.stack([run[:-1], run[1:]], axis=1))
            if mode == LINE_LOOP and len(run) > 2:
                parts.append(np.array([[run[-1], run[0]]]))
    return np.concatenate(parts)


def clip_segments(position, values, segs, distances, depth_clamp: bool):
    """Endpoints (k, 2, 4) and values (k, 2, C) of the parts of segments ``segs`` (s, 2)
    inside every clip plane, and which segment each part is (k,)."""
    planes = [np.array([1, 0, 0, GUARD]), np.array([-1, 0, 0, GUARD]),
              np.array([0, 1, 0, GUARD]), np.array([0, -1, 0, GUARD])]
    if not depth_clamp:
        planes += [np.array([0, 0, 1, 1]), np.array([0, 0, -1, 1])]
    p, v = position[segs], values[segs]
    d = [p @ plane for plane in planes] + [distances[segs][:, :, i] for i in range(distances.shape[1])]
    lo, hi = np.zeros(len(segs)), np.ones(len(segs))
    with np.errstate(invalid="ignore", divide="ignore"):
        for da in d:
            a, b = da[:, 0], da[:, 1]
            t = a / (a - b)
            lo = np.where((a < 0) & (b >= 0), np.maximum(lo, t), lo)
            hi = np.where((a >= 0) & (b < 0), np.minimum(hi, t), hi)
            lo = np.where((a < 0) & (b < 0), 2.0, lo)              # wholly outside
        keep = np.flatnonzero(np.isfinite(p).all(axis=(1, 2)) & (lo <= hi))
    t = np.stack([lo[keep], hi[keep]], axis=1)[:, :, None]
    ends = p[keep, :1] + t * (p[keep, 1:] - p[keep, :1])
    vals = v[keep, :1] + t * (v[keep, 1:] - v[keep, :1])
    return ends, vals, keep


@njit
def _iround(a):
    """llvmpipe's fixed-point rounding: half away from zero."""
    return np.int64(np.floor(a + 0.5)) if a >= 0 else -np.int64(np.floor(-a + 0.5))


@njit
def _sign(a):
    return a >= 0


@njit
def _start_end(d1, e1, d2, e2, f1, f2, dm, dn, slope, bottom_first: bool):
    """The diamond-exit decisions (draw the start pixel? the end pixel?) of a segment
    along its major axis m (the other axis n): d = the end points' offsets from their
    pixel centres along m, e along n, f their fractional n coordinates, dm, dn the
    segment's extent (start - end), slope dn / dm. ``bottom_first``: the y-major rule
    (passed transposed: m = -y, n = -x), whose end test includes a crossing at 0."""
    if abs(d1) + abs(e1) < _F(0.5):
        start = True
    elif _sign(d1) == _sign(-dm):
        start = False
    elif _sign(-e1) != _sign(dn):
        start = True
    else:
        cross = f1 + d1 * slope
        start = bool(_F(0) < cross < _F(1))
    if abs(d2) + abs(e2) < _F(0.5):
        end = False
    elif _sign(d2) != _sign(-dm):
        end = False
    elif _sign(-e2) == _sign(dn):
        end = True
    else:
        cross = f2 + d2 * slope
        end = bool((_F(0) <= cross if bottom_first else _F(0) < cross) and cross < _F(1))
    return start, end


@njit
def _moves(x1, y1, x2, y2):
    """The moves (x, y of the first end, x, y of the second end) of a segment's ends, in
    pixels, whether it is x-major, and whether its ends swap (the parallelogram runs
    from larger to smaller x, x-major, or from larger to smaller y, y-major)."""
    dx, dy = x1 - x2, y1 - y2
    x1d, y1d = x1 - np.floor(x1) - _F(0.5), y1 - np.floor(y1) - _F(0.5)
    x2d, y2d = x2 - np.floor(x2) - _F(0.5), y2 - np.floor(y2) - _F(0.5)
    fixed = (_iround(np.float64(x1d * _F(256))), _iround(np.float64(y1d * _F(256))),
             _iround(np.float64(x2d * _F(256))), _iround(np.float64(y2d * _F(256))))
    half = _F(0.5)
    if abs(dx) >= abs(dy):                 # x-major
        slope = dy / dx
        if y2d == -half and dy < 0:
            y2d = half
        start, end = _start_end(x1d, y1d, x2d, y2d, y1 - np.floor(y1), y2 - np.floor(y2), dx, dy,
                                slope, False)
        xo = xe = _F(0)
        if dx < 0:
            if (fixed[0] <= 0) != start:
                xe = -x1d - half
            if (fixed[2] > 0) != end:
                xo = -x2d - half
        else:
            if (fixed[0] > 0) != start:
                xo = -x1d + half
            if (fixed[2] <= 0) != end:
                xe = -x2d + half
        return (xo, xo * slope, xe, xe * slope), True, dx < 0
    slope = dx / dy                        # y-major: the same rule with x and y exchanged
    if x2d == -half and dx < 0:
        x2d = half
    start, end = _start_end(-y1d, -x1d, -y2d, -x2d, x1 - np.floor(x1), x2 - np.floor(x2), -dy, -dx,
                            -slope, True)
    yo = ye = _F(0)
    if dy > 0:                             # GL's bottom-edge fill convention
        if (fixed[1] >= 0) != start:
            ye = -y1d + half
        if (fixed[3] < 0) != end:
            yo = -y2d + half
    else:
        if (fixed[1] < 0) != start:
            yo = -y1d - half
        if (fixed[3] >= 0) != end:
            ye = -y2d - half
    return (yo * slope, yo, ye * slope, ye), False, dy > 0


@njit
def _corners(xw, yw, cx, cy, major):
    """Per segment k (window ends xw, yw (k, 2) float32): the fixed-point corners cx, cy
    (k, 4) of its parallelogram (1/256 pixel, pixel centres at integers), whether it is
    x-major; returns which segments draw (not degenerate, finite)."""
    ok = np.zeros(len(xw), np.bool_)
    for k in range(len(xw)):
        x1, y1, x2, y2 = xw[k, 0], yw[k, 0], xw[k, 1], yw[k, 1]
        if not (np.isfinite(x1) and np.isfinite(y1) and np.isfinite(x2) and np.isfinite(y2)):
            continue
        if (x1 - x2) * (x1 - x2) + (y1 - y2) * (y1 - y2) == 0:
            continue
        moves, major_x, swap = _moves(x1, y1, x2, y2)
        xo, yo, xe, ye = moves
        s, e = (1, 0) if swap else (0, 1)
        sx0 = _iround(np.float64((xw[k, s] + xo - _F(0.5)) * _F(256)))
        sx1 = _iround(np.float64((xw[k, e] + xe - _F(0.5)) * _F(256)))
        sy0 = _iround(np.float64((yw[k, s] + yo - _F(0.5)) * _F(256)))
        sy1 = _iround(np.float64((yw[k, e] + ye - _F(0.5)) * _F(256)))
        hx, hy = (0, 128) if major_x else (128, 0)             # half the width, across
        cx[k, 0], cx[k, 1], cx[k, 2], cx[k, 3] = sx0 - hx, sx1 - hx, sx1 + hx, sx0 + hx
        cy[k, 0], cy[k, 1], cy[k, 2], cy[k, 3] = sy0 - hy, sy1 - hy, sy1 + hy, sy0 + hy
        major[k] = major_x
        ok[k] = True
    return ok


def line_quads(ends, vals, viewport):
    """The parallelograms of clipped segments ``ends`` (k, 2, 4) clip coordinates with
    values ``vals`` (k, 2, C): corner clip positions (4k', 4), corner values (4k', C)
    (see the module docstring), triangles (2k', 3) over them, and the segment each
    triangle draws (2k',)."""
    vx, vy, vw, vh = (float(v) for v in viewport)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        iw = _F(1) / ends[:, :, 3].astype(_F)
        xw = np.ascontiguousarray((ends[:, :, 0].astype(_F) * iw) * _F(vw / 2) + _F(vx + vw / 2))
        yw = np.ascontiguousarray((ends[:, :, 1].astype(_F) * iw) * _F(vh / 2) + _F(vy + vh / 2))
    k = len(ends)
    cx, cy = np.zeros((k, 4), np.int64), np.zeros((k, 4), np.int64)
    major = np.zeros(k, bool)
    drawn = np.flatnonzero(_corners(xw, yw, cx, cy, major))
    cx, cy, major, ends, vals = cx[drawn], cy[drawn], major[drawn], ends[drawn], vals[drawn]
    wx, wy = cx / 256 + 0.5, cy / 256 + 0.5                   # corner window positions
    # the segment's parameter at each corner's major coordinate, in window space
    m = np.where(major[:, None], wx, wy)
    m0 = np.where(major, xw[drawn, 0], yw[drawn, 0]).astype(np.float64)[:, None]
    m1 = np.where(major, xw[drawn, 1], yw[drawn, 1]).astype(np.float64)[:, None]
    u = (m - m0) / (m1 - m0)                                  # (k', 4)
    w0, w1 = ends[:, 0, 3][:, None], ends[:, 1, 3][:, None]
    w = 1.0 / ((1 - u) / w0 + u / w1)                         # 1 / w is linear
    z = (1 - u) * (ends[:, 0, 2] / ends[:, 0, 3])[:, None] + u * (ends[:, 1, 2] / ends[:, 1, 3])[:, None]
    values = ((1 - u)[:, :, None] * (vals[:, 0] / w0)[:, None] + u[:, :, None] * (vals[:, 1] / w1)[:, None]) \
        * w[:, :, None]
    xd, yd = (wx - vx) / (vw / 2) - 1, (wy - vy) / (vh / 2) - 1
    corners = np.stack([xd * w, yd * w, z * w, w], axis=2)
    base = 4 * np.arange(len(drawn))[:, None]
    tris = np.concatenate([base + [0, 1, 2], base + [0, 2, 3]], axis=1).reshape(-1, 3)
    return (corners.reshape(-1, 4), values.reshape(4 * len(drawn), vals.shape[2]), tris, np.repeat(drawn, 2))


def expand_lines(vout: VertexOutput, segs: np.ndarray, provoking: np.ndarray, viewport,
                 distances: np.ndarray, depth_clamp: bool):
    """The parallelograms of ``segs`` (s, 2): their VertexOutput (flat varyings from each
    segment's ``provoking`` vertex), triangles and the segment each draws (index into segs)."""
    ends, vals, kept = clip_segments(vout.position, vout.smooth.astype(np.float64), segs,
                                     distances, depth_clamp)
    pos, values, tris, drawn = line_quads(ends, vals, viewport)
    seg = kept[drawn[::2]] if len(drawn) else np.zeros(0, np.int64)
    out = VertexOutput(len(pos), pos, np.ascontiguousarray(values, np.float32), vout.smooth_layout,
                       np.repeat(vout.flat[provoking[seg]], 4, axis=0), vout.flat_layout,
                       np.zeros((len(pos), 0)), None)
    return out, tris, np.repeat(seg, 2)
