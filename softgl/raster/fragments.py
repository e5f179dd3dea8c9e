"""Quad assembly and fragment attributes (GL 4.6 §14.6.1, §14.9, §15.1; GLSL §7.1.2).

The rasterizers hand over *quad records*: a 2x2 pixel block at even window (qx, qy)
together with one triangle and a 4-bit mask of the pixels that the record writes.
Each record becomes four fragments, quad-major as softgl.glsl.derivatives requires
(fragment 4r + j is pixel (qx + j % 2, qy + j // 2)); fragments outside the mask are
*helpers*: shaded, never written, there so that dFdx/dFdy see whole quads.

Per fragment at pixel centre (x + 0.5, y + 0.5), with window-space barycentrics b_i
(setup.py) and 1 / w_i of the triangle's vertices:

- ``gl_FragCoord`` (k, 4) = (x + 0.5, y + 0.5, z_w, 1 / w) with z_w linear in window
  space (§14.6.1 eq. 14.10, the value the depth test uses) and 1 / w = sum_i b_i / w_i;
- smooth varyings, perspective-correct (eq. 14.9): sum_i b_i f_i / w_i / (sum_i b_i / w_i);
- ``flat`` varyings: the provoking (last) vertex of the source triangle (§13.6);
- ``gl_FrontFacing`` (k,) bool from the sign of the window-space area (§14.6.1);
- ``gl_PrimitiveID`` (k,) int32, the source primitive's number within its instance.

Interpolation is written once: the numpy reference ``interpolate`` and its
scalar numba twins ``triangle_weights`` / ``fragment_weights`` / ``interpolated``, the
same float64 expressions in the same order, which both the fast path here and the
fragment kernels softgl.compile generates call.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..numba_config import njit_numpy_errors, njit_parallel, prange
from .setup import Triangles, edge_values


@dataclass
class Quads:
    """r quad records: qx, qy (r,) int64 even pixel coordinates, tri (r,) int64 triangle,
    mask (r,) int64 bits j = 0..3 of the pixels the record writes. ``tile_start``
    (T + 1,) int64: records of screen tile T lie in tile_start[T]:tile_start[T + 1]
    (fast path; None when the records are simply in primitive order)."""
    qx: np.ndarray
    qy: np.ndarray
    tri: np.ndarray
    mask: np.ndarray
    tile_start: np.ndarray | None = None

    def __len__(self) -> int:
        return len(self.tri)

    def fragment_pixels(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(x, y, writes) per fragment, each (4r,): pixel coordinates and mask bit."""
        j = np.tile(np.arange(4), len(self))
        x = np.repeat(self.qx, 4) + (j & 1)
        y = np.repeat(self.qy, 4) + (j >> 1)
        return x, y, (np.repeat(self.mask, 4) >> j) & 1 == 1


def interpolate(tri: Triangles, quads: Quads, smooth: np.ndarray):
    """numpy path: gl_FragCoord (4r, 4) float32, smooth varyings (4r, C) float32,
    gl_FrontFacing (4r,) bool. The expressions are fragment_weights', vectorized."""
    x, y, _ = quads.fragment_pixels()
    t = np.repeat(quads.tri, 4)
    e = edge_values(tri, t, x, y).astype(np.float64)
    zs = tri.zs[t]
    depth = e[:, 0] * zs[:, 0] + e[:, 1] * zs[:, 1] + e[:, 2] * zs[:, 2]
    with np.errstate(divide="ignore", invalid="ignore"):
        pw = e * (tri.inv_w[t] / tri.area2[t][:, None])      # b_i / w_i
        one_over_w = pw[:, 0] + pw[:, 1] + pw[:, 2]
        p = pw * (1.0 / one_over_w)[:, None]
        v = smooth[tri.vert[t]]                              # (4r, 3, C)
        values = p[:, 0:1] * v[:, 0] + p[:, 1:2] * v[:, 1] + p[:, 2:3] * v[:, 2]
    frag_coord = np.stack([x + 0.5, y + 0.5, depth, one_over_w], axis=1).astype(np.float32)
    return frag_coord, values.astype(np.float32), tri.front[t]


@njit_numpy_errors
def triangle_weights(inv_w, area2, t):
    """Scalar twin, per triangle: w_i = (1 / w_i) / (2 area), so that b_i / w_i = E_i w_i."""
    a = np.float64(area2[t])
    return inv_w[t, 0] / a, inv_w[t, 1] / a, inv_w[t, 2] / a


@njit_numpy_errors
def fragment_weights(edge, zs, t, x, y, w0, w1, w2):
    """Scalar twin of interpolate at pixel (x, y) of triangle t: the
    perspective-correct weights p_i (eq. 14.9, sum 1), 1 / w and window depth z_w (eq. 14.10),
    all float64, the same expressions in the same order."""
    e0 = np.float64(edge[t, 0, 0] + x * edge[t, 0, 1] + y * edge[t, 0, 2])
    e1 = np.float64(edge[t, 1, 0] + x * edge[t, 1, 1] + y * edge[t, 1, 2])
    e2 = np.float64(edge[t, 2, 0] + x * edge[t, 2, 1] + y * edge[t, 2, 2])
    p0, p1, p2 = e0 * w0, e1 * w1, e2 * w2
    one_over_w = p0 + p1 + p2
    z = e0 * zs[t, 0] + e1 * zs[t, 1] + e2 * zs[t, 2]
    s = 1.0 / one_over_w
    return p0 * s, p1 * s, p2 * s, one_over_w, z


@njit_numpy_errors
def interpolated(p0, p1, p2, smooth, i0, i1, i2, c):
    """Scalar twin: varying column c at weights p_i of vertices i_i, rounded to float32."""
    return np.float32(p0 * smooth[i0, c] + p1 * smooth[i1, c] + p2 * smooth[i2, c])


@njit_parallel
def _interpolate(qx, qy, qtri, vert, edge, area2, zs, inv_w, front, smooth,
                 frag_coord, values, facing):
    for r in prange(len(qtri)):
        t = qtri[r]
        w0, w1, w2 = triangle_weights(inv_w, area2, t)
        v0, v1, v2 = vert[t, 0], vert[t, 1], vert[t, 2]
        fr = front[t]
        for j in range(4):
            k = 4 * r + j
            x = qx[r] + (j & 1)
            y = qy[r] + (j >> 1)
            p0, p1, p2, one_over_w, z = fragment_weights(edge, zs, t, x, y, w0, w1, w2)
            frag_coord[k, 0] = x + 0.5
            frag_coord[k, 1] = y + 0.5
            frag_coord[k, 2] = z
            frag_coord[k, 3] = one_over_w
            facing[k] = fr
            for c in range(smooth.shape[1]):
                values[k, c] = interpolated(p0, p1, p2, smooth, v0, v1, v2, c)


def interpolate_numba(tri: Triangles, quads: Quads, smooth: np.ndarray):
    """numba path of interpolate (same outputs)."""
    k = 4 * len(quads)
    frag_coord = np.empty((k, 4), np.float32)
    values = np.empty((k, smooth.shape[1]), np.float32)
    facing = np.empty(k, bool)
    _interpolate(quads.qx, quads.qy, quads.tri, tri.vert, tri.edge, tri.area2, tri.zs,
                 tri.inv_w, tri.front, smooth, frag_coord, values, facing)
    return frag_coord, values, facing


class Fragments:
    """What a fragment shader sees as ``f``: varyings as attributes, gl_FragCoord,
    gl_FrontFacing, gl_PrimitiveID, and ``discard(mask)``."""

    def __init__(self, k: int, varyings: dict, frag_coord, front_facing, may_discard: bool,
                 primitive_id=None):
        self.__dict__.update(varyings)
        self.gl_FragCoord = frag_coord
        self.gl_FrontFacing = front_facing
        self.gl_PrimitiveID = primitive_id
        self._k = k
        self._may_discard = may_discard
        self.discarded = np.zeros(k, bool)

    def discard(self, mask) -> None:
        """GLSL ``discard`` for the fragments where ``mask`` ((k,) or (k, 1) bool) is True."""
        if not self._may_discard:
            raise ValueError("discard: the fragment shader discards, so declare it with "
                             "Program(..., discard=True) (early depth testing is then off)")
        m = np.asarray(mask)
        if m.dtype != bool or m.reshape(-1).shape != (self._k,):
            raise ValueError(f"discard: mask must be a ({self._k},) bool array, "
                             f"got dtype {m.dtype} shape {m.shape}")
        self.discarded |= m.reshape(-1)


def build_fragments(tri: Triangles, quads: Quads, vout, orig_tris: np.ndarray, smooth: np.ndarray,
                    interpolate, may_discard: bool, primitive_ids=None) -> Fragments:
    """The fragment-shader input for ``quads``: 4 * len(quads) quad-major fragments.
    ``primitive_ids``: gl_PrimitiveID (§15.2.2) of each source triangle (None: 0)."""
    frag_coord, values, facing = interpolate(tri, quads, smooth)
    k = len(frag_coord)
    prim = tri.prim[np.repeat(quads.tri, 4)]
    primitive_id = (np.zeros(k, np.int32) if primitive_ids is None else primitive_ids[prim])
    varyings = {v.name: values[:, v.start:v.start + int(np.prod(v.shape, dtype=int))]
                .reshape((k,) + v.shape) for v in vout.smooth_layout}
    if vout.flat_layout:
        provoking = orig_tris[prim, 2]
        flat = vout.flat[provoking]
        varyings.update({v.name: flat[:, v.start:v.start + int(np.prod(v.shape, dtype=int))]
                         .reshape((k,) + v.shape) for v in vout.flat_layout})
    return Fragments(k, varyings, frag_coord, facing, may_discard, primitive_id)
