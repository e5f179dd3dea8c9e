"""Points (GL 4.6 §14.4): each point becomes the window-aligned square it rasterizes as.

A point is kept if its vertex lies in the view volume (-w <= x, y, z <= w, §13.7; z
unbounded under GL_DEPTH_CLAMP) and on
the inside of every enabled user clip distance, else dropped whole. A kept point of size
s (gl_PointSize where the program writes it and ``program_point_size`` is on, else
glPointSize's value; clamped to [1, MAX_POINT_SIZE]) covers the pixels whose centres lie
in the s x s square centred on its window position (§14.4.1, non-antialiased points).

softgl draws that square as two triangles sharing its diagonal, so the fill rule of
setup.py decides centres on its edges, as llvmpipe's point setup does. Every corner
carries the point's own varyings and the same clip w, so perspective-correct
interpolation over the square returns them unchanged, and ``gl_PointCoord`` -- (0, 0) at
the upper-left corner, (1, 1) at the lower-right (POINT_SPRITE_COORD_ORIGIN UPPER_LEFT)
-- is linear in window space, as §14.4.1 eq. 14.4 defines it. Points are front facing.
"""
from __future__ import annotations

import numpy as np

from .vertex_stage import Varying, VertexOutput

#: The largest point size softgl rasterizes (GL's ALIASED_POINT_SIZE_RANGE upper end, as llvmpipe)
MAX_POINT_SIZE = 255.0

#: corner (dx, dy) of the square, in half sizes, and its gl_PointCoord
_CORNERS = np.array([[-1, -1], [1, -1], [-1, 1], [1, 1]], np.float64)
_COORDS = np.array([[0, 1], [1, 1], [0, 0], [1, 0]], np.float32)


def point_sizes(vout: VertexOutput, point_size, program_point_size: bool) -> np.ndarray:
    """Each vertex's point size (n,) float64 (§14.4)."""
    if program_point_size and vout.point_size is not None:
        size = vout.point_size
    else:
        if isinstance(point_size, bool) or not isinstance(point_size, (int, float, np.floating)) \
                or not point_size > 0:
            raise ValueError(f"point_size: expected a number > 0, got {point_size!r}")
        size = np.full(vout.n, float(point_size))
    with np.errstate(invalid="ignore"):
        return np.clip(np.nan_to_num(size, nan=1.0), 1.0, MAX_POINT_SIZE)


def expand_points(vout: VertexOutput, points: np.ndarray, sizes: np.ndarray, viewport,
                  distances: np.ndarray, depth_clamp: bool = False):
    """The squares of the kept ``points`` (p,) vertex indices: a VertexOutput of their
    4 p corners (varyings repeated, gl_PointCoord added as a smooth varying), the
    triangles (2 q, 3) over it (provoking corner last) and the point each triangle draws
    (2 q,) as an index into ``points``."""
    pos = vout.position[points]
    x, y, z, w = pos.T
    with np.errstate(invalid="ignore"):
        inside = (np.isfinite(pos).all(axis=1) & (np.abs(x) <= w) & (np.abs(y) <= w)
                  & ((np.abs(z) <= w) | depth_clamp))
        if distances.shape[1]:
            inside &= (distances[points] >= 0).all(axis=1)
    keep = np.flatnonzero(inside)
    p = points[keep]
    half = sizes[p][:, None] / np.array([viewport[2], viewport[3]], np.float64)   # s/2 in NDC = s / W
    corner = np.repeat(pos[keep], 4, axis=0)
    corner[:, :2] += (np.tile(_CORNERS, (len(p), 1)) * np.repeat(half, 4, axis=0)) * corner[:, 3:4]
    layout = list(vout.smooth_layout) + [Varying("gl_PointCoord", vout.smooth.shape[1], (2,))]
    smooth = np.concatenate([np.repeat(vout.smooth[p], 4, axis=0), np.tile(_COORDS, (len(p), 1))], axis=1)
    out = VertexOutput(4 * len(p), corner, np.ascontiguousarray(smooth), layout,
                       np.repeat(vout.flat[p], 4, axis=0), vout.flat_layout,
                       np.zeros((4 * len(p), 0)), None)
    base = 4 * np.arange(len(p))[:, None]
    tris = np.concatenate([base + [0, 1, 2], base + [2, 1, 3]], axis=1).reshape(-1, 3)
    return out, tris, np.repeat(keep, 2)
