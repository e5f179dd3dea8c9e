"""Fast rasterizer: triangles binned into screen tiles, numba kernels parallel over tiles.

Same semantics as rasterize.py (GL 4.6 §14.6.1 coverage with the fill rule
of setup.py, §17.3 per-fragment operations in primitive order) and the same integer
edge functions and float64 depth expression, so coverage and depth agree bit for bit.

Each TILE x TILE block of pixels is one unit of parallel work: its triangles (binned
by bounding box, in primitive order) are walked pixel by pixel with incremental int64
edge functions, and everything a kernel touches (depth, winner, colour rows of the
tile) stays in cache. Tiles are disjoint, so the kernels need no atomics, and each
tile is processed serially in primitive order, so the result does not depend on the
number of threads. Quad records come out tile-major with ``tile_start`` offsets.
"""
from __future__ import annotations

import numpy as np

from ..numba_config import njit, njit_inline, njit_parallel, prange
from .blend import ColorWrite, write_pixel
from .depth import depth_pass, stored_depth
from .stencil import op_value
from .fragments import Quads
from .setup import Triangles

#: Tile edge in pixels (even, so 2x2 quads never straddle tiles).
TILE = 64


@njit
def _bin(bbox, tile, ntx, nty):
    """Triangles per tile in primitive order: (start (T + 1,), items) int64."""
    start = np.zeros(ntx * nty + 1, np.int64)
    for t in range(len(bbox)):
        for ty in range(bbox[t, 1] // tile, bbox[t, 3] // tile + 1):
            for tx in range(bbox[t, 0] // tile, bbox[t, 2] // tile + 1):
                start[ty * ntx + tx + 1] += 1
    start = np.cumsum(start)
    fill = start[:-1].copy()
    items = np.empty(start[-1], np.int64)
    for t in range(len(bbox)):
        for ty in range(bbox[t, 1] // tile, bbox[t, 3] // tile + 1):
            for tx in range(bbox[t, 0] // tile, bbox[t, 2] // tile + 1):
                items[fill[ty * ntx + tx]] = t
                fill[ty * ntx + tx] += 1
    return start, items


@njit
def _clip_box(bbox, t, k, tile, ntx, width, height):
    """The part (x0, y0, x1, y1) of triangle t's bounding box inside tile k."""
    tx0, ty0 = (k % ntx) * tile, (k // ntx) * tile
    return (max(bbox[t, 0], tx0), max(bbox[t, 1], ty0),
            min(bbox[t, 2], tx0 + tile - 1, width - 1), min(bbox[t, 3], ty0 + tile - 1, height - 1))


@njit
def _span(e, d, x0, lo, hi):
    """Narrow [lo, hi] to the x with e + (x - x0) d >= 0 (exact integers)."""
    if d > 0:
        lo = max(lo, x0 + -((e) // d) if e < 0 else lo)
    elif d < 0:
        hi = min(hi, x0 + e // -d) if e >= 0 else lo - 1
    elif e < 0:
        hi = lo - 1
    return lo, hi


@njit_inline
def _tile_depth_pass(k, start, items, edge, bias, zs, bbox, depth, winner, code, write, dfmt,
                     clamp, zlo, zhi, tile, ntx):
    """The early depth pass of tile k: its triangles in primitive order, row spans found
    exactly; ``winner`` gets, per pixel, the last triangle to pass. Fragment depths are
    clamped to [zlo, zhi] if ``clamp`` and stored as depth format code ``dfmt`` (constants
    in the common kernel, so those branches fold away)."""
    height, width = depth.shape
    tx0, ty0 = (k % ntx) * tile, (k // ntx) * tile
    tx1, ty1 = min(tx0 + tile, width), min(ty0 + tile, height)
    for y in range(ty0, ty1):
        for x in range(tx0, tx1):
            winner[y, x] = -1
    for n in range(start[k], start[k + 1]):
        t = items[n]
        x0, y0, x1, y1 = _clip_box(bbox, t, k, tile, ntx, width, height)
        c0, c1, c2 = bias[t, 0] - 1, bias[t, 1] - 1, bias[t, 2] - 1
        dx0, dx1, dx2 = edge[t, 0, 1], edge[t, 1, 1], edge[t, 2, 1]
        z0, z1, z2 = zs[t, 0], zs[t, 1], zs[t, 2]
        for y in range(y0, y1 + 1):
            e0 = edge[t, 0, 0] + x0 * dx0 + y * edge[t, 0, 2]
            e1 = edge[t, 1, 0] + x0 * dx1 + y * edge[t, 1, 2]
            e2 = edge[t, 2, 0] + x0 * dx2 + y * edge[t, 2, 2]
            # The covered span of this row, exactly: e_i + c_i + (x - x0) dx_i >= 0.
            lo, hi = x0, x1
            lo, hi = _span(e0 + c0, dx0, x0, lo, hi)
            lo, hi = _span(e1 + c1, dx1, x0, lo, hi)
            lo, hi = _span(e2 + c2, dx2, x0, lo, hi)
            for x in range(lo, hi + 1):
                s = x - x0
                zf = np.float32(np.float64(e0 + s * dx0) * z0 + np.float64(e1 + s * dx1) * z1
                                + np.float64(e2 + s * dx2) * z2)
                if clamp:                                 # GL_DEPTH_CLAMP
                    zf = min(max(zf, zlo), zhi)
                if dfmt:
                    zf = stored_depth(dfmt, zf)
                if depth_pass(code, zf, depth[y, x]):
                    if write:
                        depth[y, x] = zf
                    winner[y, x] = t


@njit_inline
def _tile_records(k, winner, tile, ntx, rec_xy, rec_tri):
    """Tile k's winning (quad, triangle) records into its own scratch rows (rec_xy: local
    qx | qy << 8 | mask << 16; rec_tri), quad by quad, each quad's triangles in order of
    first pixel; returns how many."""
    height, width = winner.shape
    tx0, ty0 = (k % ntx) * tile, (k // ntx) * tile
    tx1, ty1 = min(tx0 + tile, width), min(ty0 + tile, height)
    r = 0
    w = np.empty(4, np.int64)
    for y in range(ty0, ty1, 2):
        for x in range(tx0, tx1, 2):
            for j in range(4):
                inside = x + (j & 1) < width and y + (j >> 1) < height
                w[j] = winner[y + (j >> 1), x + (j & 1)] if inside else -1
            if w[0] == w[1] and w[0] == w[2] and w[0] == w[3]:     # the common case
                if w[0] >= 0:
                    rec_xy[k, r] = (x - tx0) | ((y - ty0) << 8) | (15 << 16)
                    rec_tri[k, r] = w[0]
                    r += 1
                continue
            for j in range(4):
                seen = w[j] < 0
                for i in range(j):
                    seen = seen or w[i] == w[j]
                if seen:
                    continue
                m = 0
                for i in range(j, 4):
                    if w[i] == w[j]:
                        m |= 1 << i
                rec_xy[k, r] = (x - tx0) | ((y - ty0) << 8) | (m << 16)
                rec_tri[k, r] = w[j]
                r += 1
    return r


@njit_parallel
def _visible_records(start, items, edge, bias, zs, bbox, depth, winner, code, write, tile, ntx,
                     rec_xy, rec_tri, count):
    """The early depth pass and the winning-quad list, fused per tile (still in cache):
    float32 depth, no depth clamp."""
    for k in prange(len(start) - 1):
        _tile_depth_pass(k, start, items, edge, bias, zs, bbox, depth, winner, code, write, 0,
                         False, np.float32(0.0), np.float32(0.0), tile, ntx)
        count[k] = _tile_records(k, winner, tile, ntx, rec_xy, rec_tri)


@njit_parallel
def _visible_records_stored(start, items, edge, bias, zs, bbox, depth, winner, code, write, dfmt,
                            clamp, zlo, zhi, tile, ntx, rec_xy, rec_tri, count):
    """_visible_records for another depth format or with the depth clamp."""
    for k in prange(len(start) - 1):
        _tile_depth_pass(k, start, items, edge, bias, zs, bbox, depth, winner, code, write, dfmt,
                         clamp, zlo, zhi, tile, ntx)
        count[k] = _tile_records(k, winner, tile, ntx, rec_xy, rec_tri)


@njit_parallel
def _compact_records(rec_xy, rec_tri, tile_start, tile, ntx, qx, qy, qtri, qmask):
    for k in prange(len(tile_start) - 1):
        tx0, ty0 = (k % ntx) * tile, (k // ntx) * tile
        o = tile_start[k]
        for r in range(tile_start[k + 1] - o):
            v = rec_xy[k, r]
            qx[o + r] = tx0 + (v & 255)
            qy[o + r] = ty0 + ((v >> 8) & 255)
            qmask[o + r] = v >> 16
            qtri[o + r] = rec_tri[k, r]


@njit
def _quad_mask(edge, bias, bbox, t, qx, qy):
    """The covered pixels of quad (qx, qy) of triangle t, inside its (clamped) bounding box."""
    mask = 0
    for j in range(4):
        x, y = qx + (j & 1), qy + (j >> 1)
        if bbox[t, 0] <= x <= bbox[t, 2] and bbox[t, 1] <= y <= bbox[t, 3]:
            inside = True
            for i in range(3):
                if edge[t, i, 0] + x * edge[t, i, 1] + y * edge[t, i, 2] + bias[t, i] <= 0:
                    inside = False
                    break
            if inside:
                mask |= 1 << j
    return mask


@njit_parallel
def _covered_quads(start, items, edge, bias, bbox, width, height, tile, ntx,
                   count, out_start, qx, qy, qtri, qmask, emit):
    """Count (emit=False) or write (emit=True) the covered quad records of every tile:
    per quad row, only the quads over the covered spans of its two pixel rows (exact, as
    in _visible_records) are tested, so a thin triangle costs its area, not its box."""
    for k in prange(len(start) - 1):
        r = out_start[k] if emit else 0
        for n in range(start[k], start[k + 1]):
            t = items[n]
            x0, y0, x1, y1 = _clip_box(bbox, t, k, tile, ntx, width, height)
            for y in range(y0 & ~1, y1 + 1, 2):
                ulo, uhi = x1 + 1, x0 - 1
                for yy in range(max(y, y0), min(y + 1, y1) + 1):
                    lo, hi = x0, x1
                    for i in range(3):
                        e = edge[t, i, 0] + x0 * edge[t, i, 1] + yy * edge[t, i, 2] + bias[t, i] - 1
                        lo, hi = _span(e, edge[t, i, 1], x0, lo, hi)
                    if lo <= hi:
                        ulo, uhi = min(ulo, lo), max(uhi, hi)
                for x in range(ulo & ~1, uhi + 1, 2):
                    m = _quad_mask(edge, bias, bbox, t, x, y)
                    if m:
                        if emit:
                            qx[r], qy[r], qtri[r], qmask[r] = x, y, t, m
                        r += 1
        count[k] = r - (out_start[k] if emit else 0)


def _two_pass(kernel, ntiles, *args) -> Quads:
    """Run a count-then-write record kernel; return the records, tile-major."""
    count = np.zeros(ntiles, np.int64)
    none = np.zeros(0, np.int64)
    kernel(*args, count, count, none, none, none, none, False)
    tile_start = np.concatenate([[0], np.cumsum(count)])
    r = int(tile_start[-1])
    qx, qy, qtri, qmask = (np.empty(r, np.int64) for _ in range(4))
    kernel(*args, count, tile_start[:-1].copy(), qx, qy, qtri, qmask, True)
    return Quads(qx, qy, qtri, qmask, tile_start)


def _grid(width, height):
    return -(-width // TILE), -(-height // TILE)


def covered_quads(tri: Triangles, width: int, height: int) -> Quads:
    """All (quad, triangle) records with a covered pixel; per tile in primitive order."""
    ntx, nty = _grid(width, height)
    start, items = _bin(tri.bbox, TILE, ntx, nty)
    return _two_pass(_covered_quads, ntx * nty, start, items, tri.edge, tri.bias, tri.bbox,
                     width, height, TILE, ntx)


def visible_quads(tri: Triangles, depth: np.ndarray, code: int, write: bool, dfmt: int = 0,
                  zclamp=None):
    """Early depth pass and its winning quad records, in one kernel per tile (fragment
    depths clamped to ``zclamp`` (lo, hi) if given, then as a buffer of format code
    ``dfmt`` stores them).

    Updates ``depth`` if ``write``; returns the Quads of every (quad, triangle) pair that
    won a pixel, mask = the pixels it won (rasterize.visible_quads).
    """
    height, width = depth.shape
    ntx, nty = _grid(width, height)
    start, items = _bin(tri.bbox, TILE, ntx, nty)
    winner = np.empty(depth.shape, np.int32)
    ntiles = ntx * nty
    rec_xy = np.empty((ntiles, TILE * TILE), np.int32)      # <= 4 records a quad
    rec_tri = np.empty((ntiles, TILE * TILE), np.int32)
    count = np.empty(ntiles, np.int64)
    if dfmt == 0 and zclamp is None:
        _visible_records(start, items, tri.edge, tri.bias, tri.zs, tri.bbox, depth, winner,
                         code, write, TILE, ntx, rec_xy, rec_tri, count)
    else:
        lo, hi = (0.0, 1.0) if zclamp is None else zclamp
        _visible_records_stored(start, items, tri.edge, tri.bias, tri.zs, tri.bbox, depth, winner,
                                code, write, int(dfmt), zclamp is not None, np.float32(lo),
                                np.float32(hi), TILE, ntx, rec_xy, rec_tri, count)
    tile_start = np.zeros(ntiles + 1, np.int64)
    np.cumsum(count, out=tile_start[1:])
    r = int(tile_start[-1])
    qx, qy, qtri, qmask = (np.empty(r, np.int64) for _ in range(4))
    _compact_records(rec_xy, rec_tri, tile_start, TILE, ntx, qx, qy, qtri, qmask)
    return Quads(qx, qy, qtri, qmask, tile_start)


@njit_parallel
def _resolve_replace(tile_start, qx, qy, qmask, src, color):
    """_resolve without test, discard or blending (the early-depth path): copy each
    record's written fragments."""
    for k in prange(len(tile_start) - 1):
        for r in range(tile_start[k], tile_start[k + 1]):
            m, x, y = qmask[r], qx[r], qy[r]
            for j in range(4):
                if (m >> j) & 1:
                    f = 4 * r + j
                    yy, xx = y + (j >> 1), x + (j & 1)
                    color[yy, xx, 0] = src[f, 0]
                    color[yy, xx, 1] = src[f, 1]
                    color[yy, xx, 2] = src[f, 2]
                    color[yy, xx, 3] = src[f, 3]


@njit_parallel
def _resolve(tile_start, qx, qy, qmask, z, src, keep, color, depth, test, code, write,
             bstate, bcolor, cmask, fmt, stencil, sstate, facing):
    sten = len(sstate) > 0
    for k in prange(len(tile_start) - 1):
        for r in range(tile_start[k], tile_start[k + 1]):
            for j in range(4):
                f = 4 * r + j
                if not (qmask[r] >> j) & 1 or not keep[f]:
                    continue
                x, y = qx[r] + (j & 1), qy[r] + (j >> 1)
                if sten:
                    st = sstate[0] if facing[r] else sstate[1]
                    s = np.int64(stencil[y, x])
                    if not depth_pass(st[0], st[1] & st[2], s & st[2]):
                        stencil[y, x] = op_value(st[3], s, st[1], st[6])
                        continue
                    if test and not depth_pass(code, z[f], depth[y, x]):
                        stencil[y, x] = op_value(st[4], s, st[1], st[6])
                        continue
                    stencil[y, x] = op_value(st[5], s, st[1], st[6])
                elif test and not depth_pass(code, z[f], depth[y, x]):
                    continue
                if test and write:
                    depth[y, x] = z[f]
                write_pixel(bstate, bcolor, cmask, fmt, color, y, x, src, f)


def resolve(quads: Quads, z, src, keep, color, depth, test, code, write, out: ColorWrite,
            stencil=None, sstate=None, facing=None) -> None:
    """Per-fragment operations; see rasterize.resolve (records must be tile-major)."""
    if not test and out.replaces and keep.all() and sstate is None:
        _resolve_replace(quads.tile_start, quads.qx, quads.qy, quads.mask, src, color)
        return
    if sstate is None:
        stencil, sstate, facing = np.zeros((1, 1), np.uint8), np.zeros((0, 7), np.int64), np.zeros(1, bool)
    _resolve(quads.tile_start, quads.qx, quads.qy, quads.mask, z, src, keep, color, depth,
             test, code, write, out.bstate, out.bcolor, out.cmask, out.fmt, stencil, sstate, facing)
