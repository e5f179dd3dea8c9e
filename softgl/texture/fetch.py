"""texelFetch with a level per element (GLSL 4.60 §8.9.8, GL 4.6 §11.1.3.2).

Texel (i, j) of level d of image ``face`` is read unfiltered from a texture's storage
(``data`` rows ``offsets[face * n_levels + d] + j * w + i``, see softgl.texture.textures).
A level outside [0, n_levels) or a texel outside its level reads (0, 0, 0, 0), as on
llvmpipe (GL leaves both undefined).
"""
from __future__ import annotations

import numpy as np


def fetch_texels(tex, face, levels: np.ndarray, i: np.ndarray, j: np.ndarray) -> np.ndarray:
    """(n, 4) float32 texels of ``tex`` at absolute levels ``levels`` (n,) int64, (i, j) (n,)."""
    levels, i, j = (np.asarray(a, np.int64).reshape(-1) for a in (levels, i, j))
    valid = (levels >= 0) & (levels < tex.n_levels)
    d = np.where(valid, levels, 0)
    w, h = tex.sizes[d, 0], tex.sizes[d, 1]
    inside = valid & (i >= 0) & (i < w) & (j >= 0) & (j < h)
    rows = tex.offsets[np.asarray(face) * tex.n_levels + d] + np.where(inside, j * w + i, 0)
    return np.where(inside[:, None], tex.data[rows], np.float32(0)).astype(np.float32)
