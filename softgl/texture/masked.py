"""A lookup at the fragments a mask covers (GLSL 4.60 §8.9 ``texture`` inside a branch).

Inside a fragment shader the implicit LOD of ``texture()`` needs whole 2x2 quads, so a
lookup under a per-fragment condition takes its derivatives on the full quad arrays
first, then samples with ``textureGrad`` at the covered fragments alone: the result
equals ``texture()`` there and no lookup is spent elsewhere. The compiler's twin
(softgl.compile.builtins) is a real per-fragment branch around the lookup.
"""
import numpy as np

from ..glsl.trace import traceable
from ..glsl.derivatives import dFdxCoarse, dFdyCoarse
from .lookup import textureGrad


@traceable
def texture_where(sampler, P, mask, fill=0.0):
    """``texture(sampler, P)`` where ``mask`` (k,) is true, ``fill`` elsewhere; (k, 4) float32."""
    out = np.full(P.shape[:-1] + (4,), fill, np.float32)
    idx = np.flatnonzero(mask)
    if idx.size:
        dx, dy = dFdxCoarse(P), dFdyCoarse(P)                 # texture()'s per-quad LOD
        out[idx] = textureGrad(sampler, P[idx], dx[idx], dy[idx])
    return out
