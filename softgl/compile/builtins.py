"""Symbolic texture functions: the compiler's form of the GLSL lookups (§8.9), registered
with softgl.glsl.trace.

The other builtins need no symbolic twin: they are traced as written (their numpy code
runs on :class:`~softgl.compile.sym.Sym` values, softgl.glsl.trace). A lookup instead
becomes one "tex" node of the kernel, which softgl.compile.lookups turns into a call of
a sampling kernel specialised on the sampler's state; the argument checks mirror
softgl.texture.lookup's, on symbolic coordinates.
"""
from __future__ import annotations

import numpy as np

from ..glsl import trace
from ..glsl.derivatives import dFdxCoarse, dFdyCoarse
from ..glsl.trace import Unsupported
from ..texture.binding import sampler2D, samplerCube
from ..texture.lookup import texel_offset
from .sym import B, F4, Graph, Sym, elementwise, lift


def f32(g: Graph, x):
    """A Sym cast to float32, a Python number as the float32 literal, an array as float32."""
    if isinstance(x, Sym):
        return x if x.dt == F4 else x.astype(np.float32)
    if isinstance(x, (int, float)) and not isinstance(x, bool):
        return float(np.float32(x))
    a = np.asarray(x)
    if a.dtype.kind not in "fiu":
        raise TypeError(f"expected a numeric array or float, got dtype {a.dtype}")
    return a.astype(np.float32)


def _g(*xs) -> Graph:
    for x in xs:
        if isinstance(x, Sym):
            return x.g
    raise Unsupported("no traced operand")


# ----- texture lookups -----

def _sampler(s):
    if not isinstance(s, (sampler2D, samplerCube)):
        raise TypeError(f"sampler: expected a sampler2D or samplerCube, got {type(s).__name__}")
    return 2 if isinstance(s, sampler2D) else 3


def _coords(g, s, P):
    dim = _sampler(s)
    if not isinstance(P, Sym):
        raise Unsupported("a texture lookup at uniform coordinates")
    if P.dt == B:
        raise TypeError("texture coordinates must be floating point")
    P = f32(g, P)
    if P.vshape != (dim,):
        raise ValueError(f"expected shape (..., {dim}) coordinates, got (k, {P.vshape})")
    return P, dim


def _lookup(g, s, P, dim, kind, extra, mask=None, fill=0.0, offset=(0, 0)):
    """A 'tex' node and its 4 component nodes. kind: 'grad' (extra = dPdx ids + dPdy ids) or 'lod'."""
    slot = g.sampler_slot(s, offset)
    m = -1 if mask is None else int(lift(g, mask, (), B)[()])
    coords = tuple(int(i) for i in P.ids)
    node = g.add("tex", (slot, dim, kind, coords, tuple(extra), m, repr(float(np.float32(fill)))), F4)
    comps = [g.add("texc", (node, c), F4) for c in range(4)]
    return Sym(g, np.asarray(comps + [None], object)[:-1], F4)


def _per_elem(g, name, v):
    """A (k, 1) Sym or a float: the node of one float32 per lookup."""
    v = f32(g, v)
    if isinstance(v, Sym):
        if v.vshape != (1,):
            raise ValueError(f"{name}: expected shape (..., 1) or a float, got (k, {v.vshape})")
        return int(v.ids[0])
    if isinstance(v, float):                 # a Python number: a literal
        return g.const(v, F4)
    if np.size(v) != 1:
        raise ValueError(f"{name}: expected shape (..., 1) or a float, got {np.shape(v)}")
    return int(lift(g, v.reshape(()), (), F4)[()])


def _quad_grads(P):
    """Node ids of dFdxCoarse(P) and dFdyCoarse(P): texture()'s per-quad implicit LOD."""
    return [int(i) for i in dFdxCoarse(P).ids] + [int(i) for i in dFdyCoarse(P).ids]


def _implicit(s, P, bias, offset):
    g = _g(s, P, bias)
    P, dim = _coords(g, s, P)
    grads = _quad_grads(P)
    b = g.const(0.0, F4) if bias is None else _per_elem(g, "bias", bias)
    return _lookup(g, s, P, dim, "grad", grads + [b], offset=offset)


def _explicit_grad(s, P, dPdx, dPdy, offset):
    g = _g(s, P, dPdx, dPdy)
    P, dim = _coords(g, s, P)
    gx = lift(g, f32(g, dPdx), (dim,), F4).tolist()
    gy = lift(g, f32(g, dPdy), (dim,), F4).tolist()
    return _lookup(g, s, P, dim, "grad", gx + gy + [g.const(0.0, F4)], offset=offset)


def _explicit_lod(s, P, lod, offset):
    g = _g(s, P, lod)
    P, dim = _coords(g, s, P)
    return _lookup(g, s, P, dim, "lod", [_per_elem(g, "lod", lod), g.const(0.0, F4)], offset=offset)


def texture(s, P, bias=None):
    return _implicit(s, P, bias, (0, 0))


def textureGrad(s, P, dPdx, dPdy):
    return _explicit_grad(s, P, dPdx, dPdy, (0, 0))


def textureLod(s, P, lod):
    return _explicit_lod(s, P, lod, (0, 0))


def textureOffset(s, P, offset, bias=None):
    return _implicit(s, P, bias, texel_offset("textureOffset", s, offset))


def textureLodOffset(s, P, lod, offset):
    return _explicit_lod(s, P, lod, texel_offset("textureLodOffset", s, offset))


def textureGradOffset(s, P, dPdx, dPdy, offset):
    return _explicit_grad(s, P, dPdx, dPdy, texel_offset("textureGradOffset", s, offset))


def _projected(s, P):
    """textureProj's P.xy / P.z (vec3) or P.xy / P.w (vec4), as softgl.texture.lookup projects."""
    if not isinstance(s, sampler2D):
        raise TypeError(f"s: the textureProj functions take a sampler2D, got {type(s).__name__}")
    if not isinstance(P, Sym):
        raise Unsupported("a texture lookup at uniform coordinates")
    g = _g(P)
    P = f32(g, P)
    if P.vshape not in ((3,), (4,)):
        raise ValueError(f"P: expected shape (..., 3) or (..., 4) for textureProj, got (k, {P.vshape})")
    n = P.vshape[0]
    return elementwise(g, "div", (P[..., :2], P[..., n - 1:n]), dt=F4)


def textureProj(s, P, bias=None):
    return texture(s, _projected(s, P), bias)


def textureProjLod(s, P, lod):
    return textureLod(s, _projected(s, P), lod)


def textureProjGrad(s, P, dPdx, dPdy):
    return textureGrad(s, _projected(s, P), dPdx, dPdy)


def texture_where(sampler, P, mask, fill=0.0):
    """softgl.texture.masked.texture_where: ``if mask: textureGrad(P, dFdx(P), dFdy(P)) else fill``."""
    g = _g(sampler, P, mask)
    P, dim = _coords(g, sampler, P)
    if isinstance(mask, Sym) and mask.vshape not in ((), (1,)):
        raise ValueError("texture_where: mask must be (k,)")
    mask = mask[:, 0] if isinstance(mask, Sym) and mask.vshape == (1,) else mask
    if not isinstance(mask, Sym):
        raise Unsupported("texture_where with a uniform mask")
    grads = _quad_grads(P)
    return _lookup(g, sampler, P, dim, "grad", grads + [g.const(0.0, F4)], mask=mask, fill=fill)


for _name in ("texture", "textureGrad", "textureLod", "textureProj", "textureProjLod", "textureProjGrad",
              "textureOffset", "textureLodOffset", "textureGradOffset", "texture_where"):
    trace.register(_name, globals()[_name])
