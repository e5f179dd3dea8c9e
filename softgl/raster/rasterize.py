"""Reference rasterizer in plain numpy: slow, short, and the fast path's specification.

GL 4.6 §14.6.1: a pixel is covered by a triangle if its centre is inside all three edge
functions, with the fill rule deciding centres on an edge (setup.py). §14.9 and §17.3:
fragments reach the per-fragment operations in primitive order.

Every triangle's quad-aligned bounding box is enumerated at once (no per-triangle
loop). Per-fragment operations must see fragments in primitive order *per pixel*;
``_layers`` splits the fragments into layers, layer L holding each pixel's L-th
fragment, so one layer touches every pixel at most once and is one vectorized step.
"""
from __future__ import annotations

import numpy as np

from .blend import ColorWrite, write_array
from .depth import depth_pass_array, stored_depth_array
from .stencil import stencil_array
from .fragments import Quads
from .setup import Triangles, depth_from_edges, edge_values


def covered_quads(tri: Triangles, width: int, height: int) -> Quads:
    """All (quad, triangle) records with at least one covered pixel, in primitive order."""
    qx0, qy0 = tri.bbox[:, 0] & ~1, tri.bbox[:, 1] & ~1
    nqx = (tri.bbox[:, 2] - qx0) // 2 + 1
    nqy = (tri.bbox[:, 3] - qy0) // 2 + 1
    count = nqx * nqy
    t = np.repeat(np.arange(len(tri)), count)
    local = np.arange(len(t)) - np.repeat(np.cumsum(count) - count, count)
    qx = qx0[t] + 2 * (local % nqx[t])
    qy = qy0[t] + 2 * (local // nqx[t])
    mask = np.zeros(len(t), np.int64)
    for j in range(4):
        x, y = qx + (j & 1), qy + (j >> 1)
        inside = (edge_values(tri, t, x, y) + tri.bias[t] > 0).all(axis=1)
        box = tri.bbox[t]
        inside &= (box[:, 0] <= x) & (x <= box[:, 2]) & (box[:, 1] <= y) & (y <= box[:, 3])
        mask |= inside.astype(np.int64) << j
    hit = mask != 0
    return Quads(qx[hit], qy[hit], t[hit], mask[hit])


def _layers(x: np.ndarray, y: np.ndarray, width: int):
    """Yield index arrays: the L-th fragment (in the given order) of every pixel, L = 0, 1, ..."""
    key = y * width + x
    order = np.argsort(key, kind="stable")
    sk = key[order]
    first = np.r_[True, sk[1:] != sk[:-1]]
    group_start = np.maximum.accumulate(np.where(first, np.arange(len(sk)), 0))
    rank = np.empty(len(sk), np.int64)
    rank[order] = np.arange(len(sk)) - group_start
    for layer in range(int(rank.max(initial=-1)) + 1):
        yield np.flatnonzero(rank == layer)


def visibility(tri: Triangles, depth: np.ndarray, code: int, write: bool, dfmt: int = 0,
               zclamp=None) -> np.ndarray:
    """Depth-only pass (early depth test): the last triangle to pass at each pixel.

    Updates ``depth`` (H, W) float32 in place if ``write``; returns (H, W) int32 triangle
    indices, -1 where no fragment passed.
    """
    height, width = depth.shape
    quads = covered_quads(tri, width, height)
    x, y, covered = quads.fragment_pixels()
    t = np.repeat(quads.tri, 4)
    x, y, t = x[covered], y[covered], t[covered]
    z = depth_from_edges(tri, t, edge_values(tri, t, x, y))
    if zclamp is not None:
        z = np.clip(z, np.float32(zclamp[0]), np.float32(zclamp[1]))
    z = stored_depth_array(dfmt, z)
    winner = np.full(depth.shape, -1, np.int32)
    for f in _layers(x, y, width):
        f = f[depth_pass_array(code, z[f], depth[y[f], x[f]])]
        if write:
            depth[y[f], x[f]] = z[f]
        winner[y[f], x[f]] = t[f]
    return winner


def visible_quads(tri: Triangles, depth: np.ndarray, code: int, write: bool, dfmt: int = 0,
                  zclamp=None) -> Quads:
    """Early depth pass and the (quad, triangle) records of the pixels each triangle won."""
    return winner_quads(visibility(tri, depth, code, write, dfmt, zclamp))


def winner_quads(winner: np.ndarray) -> Quads:
    """One record per (quad, triangle) of ``winner`` (H, W); mask = the pixels it won."""
    height, width = winner.shape
    y, x = np.nonzero(winner >= 0)
    t = winner[y, x]
    quad = (y // 2) * ((width + 1) // 2) + x // 2
    keys, inverse = np.unique(np.stack([quad, t], axis=1), axis=0, return_inverse=True)
    mask = np.zeros(len(keys), np.int64)
    np.bitwise_or.at(mask, inverse.reshape(-1), 1 << ((x & 1) + 2 * (y & 1)))
    q = keys[:, 0]
    return Quads(2 * (q % ((width + 1) // 2)), 2 * (q // ((width + 1) // 2)), keys[:, 1], mask)


def resolve(quads: Quads, z: np.ndarray, src: np.ndarray, keep: np.ndarray,
            color: np.ndarray, depth: np.ndarray, test: bool, code: int, write: bool,
            out: ColorWrite, stencil=None, sstate=None, facing=None) -> None:
    """Per-fragment operations (§17.3) on the written, kept fragments, in primitive order:
    the stencil test and its updates (``sstate`` (2, 7), stencil.py; ``facing`` (r,) bool
    per record), the depth test and writes, then blending, mask and format.

    z (4r,) float32 window depth; src (4r, 4) float32 shader colours; keep (4r,) bool
    (not discarded). Updates ``color`` (H, W, 4), ``depth`` (H, W) and ``stencil`` in place.
    """
    x, y, writes = quads.fragment_pixels()
    live = np.flatnonzero(writes & keep)
    x, y = x[live], y[live]
    for f in _layers(x, y, depth.shape[1]):
        k = live[f]
        if sstate is not None:
            st = sstate[np.where(facing[k // 4], 0, 1)]              # (n, 7) per fragment
            deep = depth_pass_array(code, z[k], depth[y[f], x[f]]) if test else np.ones(len(k), bool)
            passed, stencil[y[f], x[f]] = stencil_array(st, stencil[y[f], x[f]].astype(np.int64), deep)
            f, k = f[passed], k[passed]
        elif test:
            passed = depth_pass_array(code, z[k], depth[y[f], x[f]])
            f, k = f[passed], k[passed]
        if test and write:
            depth[y[f], x[f]] = z[k]
        color[y[f], x[f]] = write_array(out.bstate, out.bcolor, out.cmask, out.fmt, src[k],
                                        color[y[f], x[f]])
