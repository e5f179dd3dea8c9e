"""Primitive assembly and face culling (GL 4.6 §10.1 primitives, §13.6 provoking vertex,
§10.3.6 primitive restart, §14.6.1 culling).

A vertex sequence -- the element indices of ``indices`` or, without them, 0, 1, 2, ... --
becomes triangles by the draw's mode:

- TRIANGLES (§10.1.8): triples (3i, 3i + 1, 3i + 2); a trailing incomplete triple is
  ignored, as glDrawArrays does;
- TRIANGLE_STRIP (§10.1.6): triangle i is (i, i + 1, i + 2), with the first two swapped
  on odd i so that every triangle keeps the strip's winding;
- TRIANGLE_FAN (§10.1.7): triangle i is (0, i + 1, i + 2).

The provoking vertex (Table 13.3), whose values ``flat`` varyings take, is the last one
of each triangle (LAST_VERTEX_CONVENTION, GL's default: 3i + 2, i + 2, i + 2) or the
first one (FIRST_VERTEX_CONVENTION: 3i, i, i + 1). The triangles come out with the
provoking vertex in column 2, rotated cyclically if need be -- a rotation keeps the
winding -- so the later stages read it from one place.

Primitive restart (§10.3.6): an element equal to ``restart_index`` ends the current
strip or fan (or the current run of triples) and starts a new one; it is never a
vertex itself. Culling: the front face is counter-clockwise unless glFrontFace(GL_CW)
(setup.py decides facing from the snapped window-space area, eq. 14.8).
"""
from __future__ import annotations

import numpy as np

from .state import (FIRST_VERTEX_CONVENTION, MODES, PROVOKING, TRIANGLE_FAN, TRIANGLE_STRIP,
                    TRIANGLES, gl_enum)

CULL_FACES = (None, "back", "front")


def _element_indices(indices, n: int, restart_index) -> np.ndarray | None:
    """Check ``indices`` (a 1-D sequence of element indices into ``n`` vertices)."""
    idx = np.asarray(indices)
    if idx.dtype.kind not in "iu":
        raise TypeError(f"indices: expected an integer array, got dtype {idx.dtype}")
    if idx.ndim != 1:
        raise ValueError(f"indices: expected an (m, 3) triangle array or a 1-D element array, got shape {idx.shape}")
    vertices = idx if restart_index is None else idx[idx != restart_index]
    if vertices.size and (vertices.min() < 0 or vertices.max() >= n):
        raise ValueError(f"indices: expected values in [0, {n}) (the vertex count), "
                         f"got range [{vertices.min()}, {vertices.max()}]")
    return idx.astype(np.int64)


def _segment_triangles(seq: np.ndarray, mode: int, first: bool) -> np.ndarray:
    """Triangles (m, 3) of one restart-free vertex sequence, provoking vertex last."""
    k = len(seq)
    if mode == TRIANGLES:
        tris = seq[:3 * (k // 3)].reshape(-1, 3)
        return tris[:, [1, 2, 0]] if first else tris
    i = np.arange(max(k - 2, 0))
    if mode == TRIANGLE_STRIP:
        odd = (i & 1) == 1
        a, b = np.where(odd, i + 1, i), np.where(odd, i, i + 1)
        tris = np.stack([seq[a], seq[b], seq[i + 2]], axis=1)
        if first:                          # provoking vertex i: column 0 on even, 1 on odd
            even = tris[~odd][:, [1, 2, 0]]
            tris[odd] = tris[odd][:, [2, 0, 1]]
            tris[~odd] = even
        return tris
    tris = np.stack([np.broadcast_to(seq[:1], i.shape), seq[i + 1], seq[i + 2]], axis=1)
    return tris[:, [2, 0, 1]] if first else tris


def assemble(indices, n: int, mode=TRIANGLES, provoking_vertex=None, restart_index=None) -> np.ndarray:
    """The triangles (m, 3) int64, as indices into ``n`` vertices, provoking vertex last.

    ``indices``: None (vertices 0..n-1 in order), (m, 3) triangles (TRIANGLES only), or
    a 1-D element array. ``mode``: TRIANGLES, TRIANGLE_STRIP or TRIANGLE_FAN.
    """
    mode = gl_enum("mode", mode, MODES)
    if mode not in (TRIANGLES, TRIANGLE_STRIP, TRIANGLE_FAN):
        raise ValueError(f"mode: {MODES[mode]} is not a triangle mode")
    first = (provoking_vertex is not None and
             gl_enum("provoking_vertex", provoking_vertex, PROVOKING) == FIRST_VERTEX_CONVENTION)
    if indices is None:
        seq = np.arange(n, dtype=np.int64)
        return _segment_triangles(seq, mode, first)
    idx = np.asarray(indices)
    if idx.ndim == 2 and mode == TRIANGLES and restart_index is None:
        if idx.dtype.kind not in "iu":
            raise TypeError(f"indices: expected an integer array, got dtype {idx.dtype}")
        if idx.shape[1] != 3:
            raise ValueError(f"indices: expected shape (m, 3), got {idx.shape}")
        idx = idx.reshape(-1)
    seq = _element_indices(idx, n, restart_index)
    if restart_index is None:
        return _segment_triangles(seq, mode, first)
    restart = seq == restart_index
    segment = np.cumsum(restart)[~restart]             # which run each vertex belongs to
    runs = np.split(seq[~restart], np.flatnonzero(np.diff(segment)) + 1)
    return np.concatenate([_segment_triangles(run, mode, first) for run in runs]
                          + [np.zeros((0, 3), np.int64)])


def point_sequence(indices, n: int, restart_index=None) -> np.ndarray:
    """The vertices (p,) int64 of POINTS (§10.1.1): ``indices`` (1-D, restarts dropped) or 0..n-1."""
    if indices is None:
        return np.arange(n, dtype=np.int64)
    seq = _element_indices(np.asarray(indices).reshape(-1), n, restart_index)
    return seq if restart_index is None else seq[seq != restart_index]


def check_cull_face(cull_face) -> None:
    if not (cull_face is None or (isinstance(cull_face, str) and cull_face in CULL_FACES)):
        raise ValueError(f"cull_face: expected None, 'back' or 'front', got {cull_face!r}")


def survives_culling(front: np.ndarray, cull_face) -> np.ndarray:
    """(m,) bool: which triangles of facing ``front`` (m,) bool the cull mode keeps."""
    if cull_face is None:
        return np.ones(front.shape, bool)
    return front if cull_face == "back" else ~front
