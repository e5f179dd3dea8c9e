"""Triangle setup: perspective divide, viewport transform, fixed point, edge functions.

GL 4.6 §13.8 (coordinate transformations): normalized device coordinates are clip
coordinates divided by w; the viewport (x, y, W, H) maps them to window coordinates
x_w = (x_d + 1) W / 2 + x, y_w = (y_d + 1) H / 2 + y, and the depth range (n, f) maps
z_d to z_w = z_d (f - n) / 2 + (n + f) / 2, clamped to [min(n, f), max(n, f)] (§13.8.1;
with GL_DEPTH_CLAMP each fragment's depth is clamped instead, draw.py).
Pixels are visited only inside ``rect``, the viewport cut by the framebuffer and the
scissor box (§14.9.2): clipping against the view volume (clip.py uses a guard band
instead) would keep every fragment inside the viewport, so clamping each triangle's
pixel bounding box to the rectangle is the same thing, and is also the scissor test.

§14.6.1 (basic polygon rasterization): window x, y are snapped to a fixed-point grid of
SUBPIXEL_BITS = 8 sub-pixel bits (as llvmpipe does; GL requires at least 4: the
implementation-dependent SUBPIXEL_BITS of the GL 4.6 state tables, chapter 23). All coverage decisions are then exact int64 arithmetic,
so two triangles sharing an edge decide every pixel centre the same way. The signed
area of the snapped triangle (eq. 14.8) gives its facing (front = counter-clockwise
unless glFrontFace(GL_CW)); zero-area triangles are dropped. Each triangle is reordered counter-clockwise and gets three edge functions

    E_i(P) = A_i P_x + B_i P_y + C_i,  i opposite vertex i,  E_0 + E_1 + E_2 = 2 area,

positive inside; barycentrics are b_i = E_i / (2 area) at the pixel centre
(x + 0.5, y + 0.5) (§14.6.1, eq. 14.9 and 14.10 use them).

Fill rule: a centre exactly on an edge belongs to the triangle if the edge is a *left*
edge or a *bottom* edge (interior to its right, or above it, in GL's y-up window space);
§14.6.1 requires only that such a centre belong to exactly one of two triangles sharing
the edge. This is D3D's "top-left" rule seen with y pointing down, and what llvmpipe
does for GL (tests/raster/test_llvmpipe.py checks centres exactly on edges). In
integers: covered iff E_i + bias_i > 0 for all i, bias_i = 1 on left/bottom edges, else 0.

Edge functions are stored per pixel step: ``edge[t, i] = (E_i at the centre of pixel
(0, 0), E_i step per pixel in x, E_i step per pixel in y)``, so the value at the centre
of pixel (x, y) is ``edge[t, i, 0] + x edge[t, i, 1] + y edge[t, i, 2]``, exactly.

Two paths: the numpy reference below and ``_setup_numba`` (backend "numba"), one serial
pass over the vertices and then the triangles, with the same float64 expressions in the
same order and the same int64 arithmetic, so their outputs are identical.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..numba_config import current_backend, njit
from .assembly import survives_culling

SUBPIXEL_BITS = 8
_ONE = 1 << SUBPIXEL_BITS
_HALF = _ONE // 2


@dataclass
class Triangles:
    """Set-up triangles, m of them, in primitive order (struct of arrays).

    vert: (m, 3) int64 vertex indices, counter-clockwise in window space.
    prim: (m,) int64 source primitive; front: (m,) bool (gl_FrontFacing).
    edge: (m, 3, 3) int64 (see the module docstring); bias: (m, 3) int64 fill-rule bias.
    area2: (m,) int64 twice the snapped area, > 0.
    zs: (m, 3) float64 window depth per vertex / area2, so that z_w = sum_i E_i zs_i.
    inv_w: (m, 3) float64 1 / w_clip per vertex.
    bbox: (m, 4) int64 pixel bounding box (x0, y0, x1, y1), inclusive, inside ``rect``.
    """
    vert: np.ndarray
    prim: np.ndarray
    front: np.ndarray
    edge: np.ndarray
    bias: np.ndarray
    area2: np.ndarray
    zs: np.ndarray
    inv_w: np.ndarray
    bbox: np.ndarray

    def __len__(self) -> int:
        return len(self.prim)


_CULL_CODES = {None: 0, "back": 1, "front": 2}


@njit
def _setup_numba(position, tris, prim, vp, dr, rect, cull, cw, clamp_later):
    n, m = len(position), len(tris)
    fx = np.empty(n, np.int64)
    fy = np.empty(n, np.int64)
    zw = np.empty(n, np.float64)
    inv_w = np.empty(n, np.float64)
    ok = np.empty(n, np.bool_)
    half_w, half_h = 0.5 * vp[2], 0.5 * vp[3]
    half_d, mid_d = 0.5 * (dr[1] - dr[0]), 0.5 * (dr[0] + dr[1])
    z_lo, z_hi = (-np.inf, np.inf) if clamp_later else (min(dr[0], dr[1]), max(dr[0], dr[1]))
    for v in range(n):
        w = position[v, 3]
        iw = 1.0 / w if w != 0.0 else np.copysign(np.inf, w)   # numpy's 1 / +-0
        x = np.rint(((position[v, 0] * iw + 1.0) * half_w + vp[0]) * _ONE)
        y = np.rint(((position[v, 1] * iw + 1.0) * half_h + vp[1]) * _ONE)
        z = min(max(position[v, 2] * iw * half_d + mid_d, z_lo), z_hi)
        inv_w[v], zw[v] = iw, z
        ok[v] = np.isfinite(x) and np.isfinite(y) and np.isfinite(z)
        fx[v] = np.int64(x) if ok[v] else 0
        fy[v] = np.int64(y) if ok[v] else 0
    vert = np.empty((m, 3), np.int64)
    oprim = np.empty(m, np.int64)
    front = np.empty(m, np.bool_)
    edge = np.empty((m, 3, 3), np.int64)
    bias = np.empty((m, 3), np.int64)
    area2 = np.empty(m, np.int64)
    zs = np.empty((m, 3), np.float64)
    iws = np.empty((m, 3), np.float64)
    bbox = np.empty((m, 4), np.int64)
    X = np.empty(3, np.int64)
    Y = np.empty(3, np.int64)
    V = np.empty(3, np.int64)
    r = 0
    for t in range(m):
        V[0], V[1], V[2] = tris[t, 0], tris[t, 1], tris[t, 2]
        if not (ok[V[0]] and ok[V[1]] and ok[V[2]]):
            continue
        a2 = ((fx[V[1]] - fx[V[0]]) * (fy[V[2]] - fy[V[0]])
              - (fx[V[2]] - fx[V[0]]) * (fy[V[1]] - fy[V[0]]))
        if a2 == 0:
            continue
        is_front = (a2 > 0) != cw
        if (cull == 1 and not is_front) or (cull == 2 and is_front):
            continue
        if a2 < 0:                         # reorder counter-clockwise: swap vertices 1, 2
            V[1], V[2] = V[2], V[1]
        for i in range(3):
            X[i], Y[i] = fx[V[i]], fy[V[i]]
        x0 = max(-((_HALF - min(X[0], X[1], X[2])) // _ONE), rect[0])
        y0 = max(-((_HALF - min(Y[0], Y[1], Y[2])) // _ONE), rect[1])
        x1 = min((max(X[0], X[1], X[2]) - _HALF) // _ONE, rect[2])
        y1 = min((max(Y[0], Y[1], Y[2]) - _HALF) // _ONE, rect[3])
        if x0 > x1 or y0 > y1:
            continue
        a2 = abs(a2)
        for i in range(3):
            a, b = (i + 1) % 3, (i + 2) % 3          # edge i runs from vertex a to b
            dx, dy = X[b] - X[a], Y[b] - Y[a]
            A, B = -dy, dx
            C = -(A * X[a] + B * Y[a])
            edge[r, i, 0] = A * _HALF + B * _HALF + C
            edge[r, i, 1] = A * _ONE
            edge[r, i, 2] = B * _ONE
            bias[r, i] = 1 if (dy < 0 or (dy == 0 and dx > 0)) else 0
            vert[r, i] = V[i]
            zs[r, i] = zw[V[i]] / a2
            iws[r, i] = inv_w[V[i]]
        oprim[r], front[r], area2[r] = prim[t], is_front, a2
        bbox[r, 0], bbox[r, 1], bbox[r, 2], bbox[r, 3] = x0, y0, x1, y1
        r += 1
    return (vert[:r], oprim[:r], front[:r], edge[:r], bias[:r], area2[:r], zs[:r], iws[:r],
            bbox[:r])


@dataclass
class Window:
    """Where a draw lands: viewport (x, y, W, H), depth range (n, f), the pixel rectangle
    (x0, y0, x1, y1) inclusive it may touch, whether front faces are clockwise, and
    GL_DEPTH_CLAMP (vertex depths are then not clamped: each fragment's is, draw.py)."""
    viewport: tuple
    depth_range: tuple
    rect: tuple
    clockwise: bool = False
    depth_clamp: bool = False

    @classmethod
    def whole(cls, width: int, height: int) -> "Window":
        """The defaults for a width x height framebuffer: GL's initial state."""
        return cls((0, 0, width, height), (0.0, 1.0), (0, 0, width - 1, height - 1))


def setup_triangles(position: np.ndarray, tris: np.ndarray, prim: np.ndarray,
                    window: Window, cull_face) -> Triangles:
    """Set up ``tris`` (m, 3) over clip-space ``position`` (N, 4) float64 for ``window``."""
    if current_backend() == "numba":
        return Triangles(*_setup_numba(np.ascontiguousarray(position, np.float64),
                                       np.ascontiguousarray(tris, np.int64),
                                       np.ascontiguousarray(prim, np.int64),
                                       np.array(window.viewport, np.float64),
                                       np.array(window.depth_range, np.float64),
                                       np.array(window.rect, np.int64),
                                       _CULL_CODES[cull_face], bool(window.clockwise),
                                       bool(window.depth_clamp)))
    return setup_reference(position, tris, prim, window, cull_face)


def setup_reference(position: np.ndarray, tris: np.ndarray, prim: np.ndarray,
                    window: Window, cull_face) -> Triangles:
    """numpy reference path of setup_triangles."""
    vx, vy, vw, vh = (float(v) for v in window.viewport)
    n, f = window.depth_range
    with np.errstate(divide="ignore", invalid="ignore"):
        inv_w = 1.0 / position[:, 3]
        xw = (position[:, 0] * inv_w + 1.0) * (0.5 * vw) + vx
        yw = (position[:, 1] * inv_w + 1.0) * (0.5 * vh) + vy
        zw = position[:, 2] * inv_w * (0.5 * (f - n)) + 0.5 * (n + f)
        if not window.depth_clamp:
            zw = np.clip(zw, min(n, f), max(n, f))
        fx, fy = np.rint(xw * _ONE), np.rint(yw * _ONE)
    ok_vertex = np.isfinite(fx) & np.isfinite(fy) & np.isfinite(zw)
    fxi = np.where(ok_vertex, fx, 0).astype(np.int64)
    fyi = np.where(ok_vertex, fy, 0).astype(np.int64)
    X, Y = fxi[tris], fyi[tris]
    area2 = (X[:, 1] - X[:, 0]) * (Y[:, 2] - Y[:, 0]) - (X[:, 2] - X[:, 0]) * (Y[:, 1] - Y[:, 0])
    front = (area2 > 0) != bool(window.clockwise)
    keep = np.flatnonzero(ok_vertex[tris].all(axis=1) & (area2 != 0)
                          & survives_culling(front, cull_face))

    # Reorder clockwise triangles counter-clockwise by swapping vertices 1 and 2.
    vert = tris[keep]
    back = area2[keep] < 0
    vert[back, 1:] = vert[back, :0:-1]
    X, Y = fxi[vert], fyi[vert]

    a, b = [1, 2, 0], [2, 0, 1]                        # edge i runs from vertex a[i] to b[i]
    dx, dy = X[:, b] - X[:, a], Y[:, b] - Y[:, a]
    A, B = -dy, dx
    C = -(A * X[:, a] + B * Y[:, a])
    edge = np.stack([A * _HALF + B * _HALF + C, A * _ONE, B * _ONE], axis=2)
    bias = ((dy < 0) | ((dy == 0) & (dx > 0))).astype(np.int64)   # left or bottom edge

    lo = np.stack([np.minimum(np.minimum(X[:, 0], X[:, 1]), X[:, 2]),
                   np.minimum(np.minimum(Y[:, 0], Y[:, 1]), Y[:, 2])], axis=1)
    hi = np.stack([np.maximum(np.maximum(X[:, 0], X[:, 1]), X[:, 2]),
                   np.maximum(np.maximum(Y[:, 0], Y[:, 1]), Y[:, 2])], axis=1)
    # Pixel p's centre p * ONE + HALF lies in [lo, hi] iff ceil((lo - HALF)/ONE) <= p <= floor((hi - HALF)/ONE).
    rect = np.asarray(window.rect, np.int64)
    bbox = np.concatenate([np.maximum(-((_HALF - lo) // _ONE), rect[:2]),
                           np.minimum((hi - _HALF) // _ONE, rect[2:])], axis=1)
    visible = (bbox[:, 0] <= bbox[:, 2]) & (bbox[:, 1] <= bbox[:, 3])
    vert_v = vert[visible]
    kept = keep[visible]
    area2 = np.abs(area2[kept])
    return Triangles(vert=vert_v, prim=prim[kept], front=front[kept],
                     edge=np.ascontiguousarray(edge[visible]),
                     bias=np.ascontiguousarray(bias[visible]),
                     area2=area2, zs=zw[vert_v] / area2[:, None], inv_w=inv_w[vert_v],
                     bbox=np.ascontiguousarray(bbox[visible]))


def polygon_offset(tri: Triangles, factor: float, units: float, depth_code: int) -> None:
    """glPolygonOffset (GL 4.6 §14.6.5) applied to ``tri`` in place: each triangle's depth
    moves by o = factor * max(|dz/dx|, |dz/dy|) + units * r, its window-space depth slope
    and the depth buffer's minimum resolvable difference r (implementation-defined): for
    DEPTH_COMPONENT24 (``depth_code`` 1) 2^-23, two 24-bit steps, as Mesa llvmpipe uses; for
    float32 depth 2^(e - 23), e the exponent of the triangle's largest vertex depth. As sum_i E_i = 2 area exactly, adding o / (2 area)
    to each zs_i adds o to the interpolated depth; one numpy step after either backend's
    setup, so both agree."""
    if len(tri) == 0:
        return
    dzdx = np.abs((tri.edge[:, :, 1] * tri.zs).sum(axis=1))
    dzdy = np.abs((tri.edge[:, :, 2] * tri.zs).sum(axis=1))
    if depth_code == 1:
        r = np.full(len(tri), 2.0 ** -23)
    else:
        zmax = (tri.zs * tri.area2[:, None]).max(axis=1)
        r = np.ldexp(1.0, np.frexp(zmax)[1] - 24)           # frexp's exponent is e + 1
    offset = factor * np.maximum(dzdx, dzdy) + units * r
    tri.zs += (offset / tri.area2)[:, None]


def edge_values(tri: Triangles, t: np.ndarray, x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """E_i at the centres of pixels (x, y) of triangles t, all (k,): (k, 3) int64."""
    e = tri.edge[t]
    return e[:, :, 0] + x[:, None] * e[:, :, 1] + y[:, None] * e[:, :, 2]


def depth_from_edges(tri: Triangles, t: np.ndarray, e: np.ndarray) -> np.ndarray:
    """Window depth (k,) float32, interpolated linearly in window space (§14.6.1 eq. 14.10)."""
    zs = tri.zs[t]
    ef = e.astype(np.float64)
    return (ef[:, 0] * zs[:, 0] + ef[:, 1] * zs[:, 1] + ef[:, 2] * zs[:, 2]).astype(np.float32)
