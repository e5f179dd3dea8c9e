"""The texels a lookup reads, as storage rows: what textureGather returns and what a
filtered depth comparison compares (GL 4.6 §8.14.2, §8.13.1, §8.23.1).

For one level of a Texture2D or TextureCube (image ``face * n_levels + level``), with
u = s w + du, v = t h + dv in texel space (NaN reads 0, as on the sampling paths):

* NEAREST reads (floor u, floor v), wrapped per Table 8.20 (``wrap.wrap``); on a
  seamless cube clamped to the face (CLAMP_TO_EDGE, §8.13.1);
* LINEAR reads i0 = floor(u - 1/2), j0 = floor(v - 1/2) and their +1 neighbours, in the
  order i0j0, i1j0, i0j1, i1j1, with alpha = frac(u - 1/2), beta = frac(v - 1/2)
  (eq. 8.11); on a seamless cube a texel one past an edge is the one across it
  (``cube_faces.fold_texel``), and a texel past a corner is the mean of the other three
  of the footprint (the convention of softgl's sampling paths and llvmpipe's).

A row is an index into ``tex.data``; BORDER_ROW marks a border texel, CORNER_ROW a cube
corner. ``values`` turns rows into texels, ``fill_corners`` applies the corner mean to
whatever per-tap values the caller derived (texels, or depth comparisons).
"""
from __future__ import annotations

import numpy as np

from . import cube_faces
from .filter_reference import texel_space
from .wrap import BORDER, wrap

F32 = np.float32
BORDER_ROW, CORNER_ROW = -1, -2


def _rows(tex, smp, face, level, i, j):
    """Storage rows of texels (i, j) (int64, (n,)) of level ``level`` of image ``face``."""
    w, h = tex.sizes[level, 0], tex.sizes[level, 1]
    if tex.faces == 1 or not smp.seamless:
        i, j = wrap(i, w, smp.wrap_s), wrap(j, h, smp.wrap_t)
        outside = (i == BORDER) | (j == BORDER)
        rows = tex.offsets[face * tex.n_levels + level] + np.where(outside, 0, j * w + i)
        return np.where(outside, BORDER_ROW, rows)
    i, j = np.clip(i, -1, w), np.clip(j, -1, w)
    ci, cj = np.clip(i, 0, w - 1), np.clip(j, 0, w - 1)
    oi, oj = i != ci, j != cj
    f, fi, fj = cube_faces.fold_texel(face, np.where(oj, ci, i), np.where(oi, cj, j), w)
    rows = tex.offsets[f * tex.n_levels + level] + fj * w + fi
    return np.where(oi & oj, CORNER_ROW, rows)


def nearest_rows(tex, smp, face, level, s, t, offset=(0, 0)) -> np.ndarray:
    """(n,) rows of the NEAREST texel."""
    w, h = tex.sizes[level, 0], tex.sizes[level, 1]
    with np.errstate(all="ignore"):
        i = np.floor(texel_space(s, w, offset[0])).astype(np.int64)
        j = np.floor(texel_space(t, h, offset[1])).astype(np.int64)
    if tex.faces == 6 and smp.seamless:
        i, j = np.clip(i, 0, w - 1), np.clip(j, 0, h - 1)
    return _rows(tex, smp, face, level, i, j)


def linear_rows(tex, smp, face, level, s, t, offset=(0, 0)):
    """((4, n) rows i0j0, i1j0, i0j1, i1j1; alpha (n,); beta (n,)) of the LINEAR footprint."""
    w, h = tex.sizes[level, 0], tex.sizes[level, 1]
    with np.errstate(all="ignore"):
        u = texel_space(s, w, offset[0]) - F32(0.5)
        v = texel_space(t, h, offset[1]) - F32(0.5)
        fu, fv = np.floor(u), np.floor(v)
    i0, j0 = fu.astype(np.int64), fv.astype(np.int64)
    rows = np.stack([_rows(tex, smp, face, level, i0 + di, j0 + dj)
                     for di, dj in ((0, 0), (1, 0), (0, 1), (1, 1))])
    return rows, (u - fu).astype(F32), (v - fv).astype(F32)


def values(tex, rows: np.ndarray, border: np.ndarray) -> np.ndarray:
    """Texels (rows.shape + (4,)) of storage rows; the border colour at BORDER_ROW (corner
    rows read texel 0 here: ``fill_corners`` replaces them)."""
    return np.where((rows == BORDER_ROW)[..., None], border, tex.data[np.maximum(rows, 0)])


def fill_corners(taps: np.ndarray, rows: np.ndarray) -> np.ndarray:
    """Per-tap values (4, n, k) of a LINEAR footprint with each CORNER_ROW tap replaced by
    the mean of the other three taps."""
    corner = rows == CORNER_ROW
    if not corner.any():
        return taps
    total = taps.sum(axis=0)
    others = (total[None] - taps) / F32(3)
    return np.where(corner[..., None], others, taps).astype(F32)


def bilinear(taps: np.ndarray, alpha: np.ndarray, beta: np.ndarray) -> np.ndarray:
    """eq. 8.11 of taps (4, n, k) in footprint order: (n, k) float32."""
    a, b, one = alpha[:, None], beta[:, None], F32(1)
    return ((one - a) * (one - b) * taps[0] + a * (one - b) * taps[1] + (one - a) * b * taps[2]
            + a * b * taps[3]).astype(F32)
