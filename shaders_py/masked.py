"""Shade an effect only on the fragments it covers.

Inside a fragment shader the implicit LOD of ``texture()`` needs whole 2x2 quads, so
an effect that covers only some fragments takes its derivatives on the full quad
arrays first, then samples with ``textureGrad`` at the covered fragments alone: the
result equals ``texture()`` there and no lookup is spent elsewhere.
"""
import numpy as np

import softgl as sg
from softgl.glsl._trace import traceable


@traceable
def texture_where(sampler, P, mask, fill=0.0):
    """``texture(sampler, P)`` where ``mask`` (k,) is true, ``fill`` elsewhere; (k, 4) float32."""
    out = np.full(P.shape[:-1] + (4,), fill, np.float32)
    idx = np.flatnonzero(mask)
    if idx.size:
        dx, dy = sg.dFdxCoarse(P), sg.dFdyCoarse(P)           # texture()'s per-quad LOD
        out[idx] = sg.textureGrad(sampler, P[idx], dx[idx], dy[idx])
    return out
