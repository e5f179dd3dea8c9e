"""Symbolic twins of the GLSL builtins and texture functions (registered with softgl.glsl._trace).

Each one builds, per component, the same float32 operations in the same order as its eager
numpy version (softgl/glsl/*.py), so that the compiled kernel rounds exactly as the eager
path does wherever numba and numpy use the same scalar arithmetic; the functions the eager
path evaluates in float64 (``_args.in_float64``: the trigonometric, hyperbolic and
exponential functions, pow, fma) are float64 nodes here too. The tracer's values are float32, float64 or bool, so builtins
with int or uint results (bit casts, frexp, packing, §8.8) have no twin: a shader that
calls them on per-fragment values runs eagerly. Matrices are uniforms (concrete), so
``mul`` is the only matrix function with a twin.
"""
from __future__ import annotations

import numpy as np

from ..glsl import _trace
from ..glsl._trace import Unsupported
from ..glsl.derivatives import current_precision
from ..texture.lookup import texel_offset
from .sym import B, F4, F8, Graph, Sym, _concatenate, _sym_graph, elementwise, lift, logical, select

_RAD_PER_DEG = float(np.float32(np.pi / 180.0))
_DEG_PER_RAD = float(np.float32(180.0 / np.pi))
_TINY = float(np.finfo(np.float32).tiny)
_HUGE = float(np.finfo(np.float32).max)


def f32(g: Graph, x):
    """as_float32: a Sym cast to float32, or a concrete value as a float32 array."""
    if isinstance(x, Sym):
        return x if x.dt == F4 else x.astype(np.float32)
    if isinstance(x, (int, float)) and not isinstance(x, bool):
        return float(np.float32(x))      # a literal: exactly the float32 eager as_float32 makes
    a = np.asarray(x)
    if a.dtype.kind not in "fiu":
        raise TypeError(f"expected a numeric array or float, got dtype {a.dtype}")
    return a.astype(np.float32)


def _vec(g, x, sizes=(1, 2, 3, 4)):
    x = f32(g, x)
    shape = x.vshape if isinstance(x, Sym) else np.shape(x)
    if not shape or shape[-1] not in sizes:
        raise ValueError(f"expected shape (..., n) with n in {sizes}, got {shape}")
    return x


def _n(x) -> int:
    if isinstance(x, Sym):
        return x.vshape[-1]
    return np.shape(x)[-1] if np.ndim(x) else 1


def _comp(g, x, i):
    """x[..., i:i+1] for a Sym or a concrete vector."""
    return x[..., i:i + 1] if isinstance(x, Sym) else x[..., i:i + 1]


def _op(g, op, *xs):
    return elementwise(g, op, xs, dt=F4)


def _dot(g, x, y):
    acc = _op(g, "mul", _comp(g, x, 0), _comp(g, y, 0))
    for i in range(1, _n(x)):
        acc = _op(g, "add", acc, _op(g, "mul", _comp(g, x, i), _comp(g, y, i)))
    return acc


def _same(a, b):
    if _n(a) != _n(b):
        raise ValueError(f"vectors have {_n(a)} and {_n(b)} components")


def _g(*xs):
    return _sym_graph(*xs)


def _unary(op):
    def f(x):
        g = _g(x)
        return _op(g, op, f32(g, x))
    return f


def dot(x, y):
    g = _g(x, y)
    x, y = _vec(g, x), _vec(g, y)
    _same(x, y)
    return _dot(g, x, y)


def length(x):
    g = _g(x)
    x = _vec(g, x)
    return _op(g, "sqrt", _dot(g, x, x))


def distance(p0, p1):
    g = _g(p0, p1)
    p0, p1 = _vec(g, p0), _vec(g, p1)
    _same(p0, p1)
    d = _op(g, "sub", p0, p1)
    return _op(g, "sqrt", _dot(g, d, d))


def cross(x, y):
    g = _g(x, y)
    x, y = _vec(g, x, (3,)), _vec(g, y, (3,))

    def c(a, b, c_, d):
        return _op(g, "sub", _op(g, "mul", x[..., a], y[..., b]), _op(g, "mul", y[..., c_], x[..., d]))
    from .sym import _stack
    return _stack([c(1, 2, 1, 2), c(2, 0, 2, 0), c(0, 1, 0, 1)], axis=-1)


def normalize(x):
    g = _g(x)
    x = _vec(g, x)
    squared = _dot(g, x, x)
    largest = _op(g, "abs", _comp(g, x, 0))
    for i in range(1, _n(x)):
        largest = _op(g, "max", largest, _op(g, "abs", _comp(g, x, i)))
    scaled = _op(g, "div", x, largest)
    in_range = logical(g, "and", (_cmp(g, "ge", squared, _TINY), _cmp(g, "le", squared, _HUGE)))
    return select(g, in_range, _op(g, "div", x, _op(g, "sqrt", squared)),
                  _op(g, "div", scaled, _op(g, "sqrt", _dot(g, scaled, scaled))))


def faceforward(N, I, Nref):
    g = _g(N, I, Nref)
    N, I, Nref = _vec(g, N), _vec(g, I), _vec(g, Nref)
    d = _dot(g, Nref, I)
    return select(g, _cmp(g, "lt", d, 0.0), N, _op(g, "neg", N))


def _cmp(g, op, a, b):
    return elementwise(g, op, (a, b), dt=F4, out_dt=B)


def reflect(I, N):
    g = _g(I, N)
    I, N = _vec(g, I), _vec(g, N)
    _same(I, N)
    return _op(g, "sub", I, _op(g, "mul", _op(g, "mul", 2.0, _dot(g, N, I)), N))


def refract(I, N, eta):
    g = _g(I, N, eta)
    I, N = _vec(g, I), _vec(g, N)
    _same(I, N)
    eta = f32(g, eta)
    one = 1.0
    d = _dot(g, N, I)
    k = _op(g, "sub", one, _op(g, "mul", _op(g, "mul", eta, eta), _op(g, "sub", one, _op(g, "mul", d, d))))
    t = _op(g, "sub", _op(g, "mul", eta, I), _op(g, "mul", _op(g, "add", _op(g, "mul", eta, d), _op(g, "sqrt", k)), N))
    return select(g, _cmp(g, "lt", k, 0.0), 0.0, t)


def abs(x):
    return _unary("abs")(x)


def sign(x):
    g = _g(x)
    x = f32(g, x)
    return select(g, _cmp(g, "gt", x, 0.0), 1.0, select(g, _cmp(g, "lt", x, 0.0), -1.0, _op(g, "add", x, 0.0)))


def floor(x):
    return _unary("floor")(x)


def ceil(x):
    return _unary("ceil")(x)


def modf(x):
    g = _g(x)
    x = f32(g, x)
    whole = _op(g, "trunc", x)
    return _op(g, "sub", x, whole), whole


def isnan(x):
    g = _g(x)
    x = f32(g, x)
    return _cmp(g, "ne", x, x)


def isinf(x):
    g = _g(x)
    return _cmp(g, "eq", _op(g, "abs", f32(g, x)), float("inf"))


def _float64(g, x):
    """x rounded to float32, then widened to float64 (exact), as _args.in_float64 does."""
    x = f32(g, x)
    if isinstance(x, Sym):
        return x.astype(np.float64)
    return x if isinstance(x, float) else np.asarray(x, np.float64)


def _in_float64(op):
    def f(x):
        g = _g(x)
        return elementwise(g, op, (_float64(g, x),), dt=F8).astype(np.float32)
    return f


def fma(a, b, c):
    g = _g(a, b, c)
    a, b, c = (_float64(g, v) for v in (a, b, c))
    return elementwise(g, "add", (elementwise(g, "mul", (a, b), dt=F8), c), dt=F8).astype(np.float32)


def fract(x):
    g = _g(x)
    x = f32(g, x)
    return _op(g, "sub", x, _op(g, "floor", x))


def mod(x, y):
    g = _g(x, y)
    x, y = f32(g, x), f32(g, y)
    return _op(g, "sub", x, _op(g, "mul", y, _op(g, "floor", _op(g, "div", x, y))))


def _pick(g, x, y, op):
    """softgl.glsl.common._min / _max: y where x is NaN or ``op`` orders y before x, else x."""
    take_y = logical(g, "or", (_cmp(g, "ne", x, x), _cmp(g, op, y, x)))
    return select(g, take_y, y, x)


def _min(g, x, y):
    return _pick(g, x, y, "lt")


def _max(g, x, y):
    return _pick(g, x, y, "gt")


def min(x, y):
    g = _g(x, y)
    return _min(g, f32(g, x), f32(g, y))


def max(x, y):
    g = _g(x, y)
    return _max(g, f32(g, x), f32(g, y))


def clamp(x, minVal, maxVal):
    g = _g(x, minVal, maxVal)
    return _min(g, _max(g, f32(g, x), f32(g, minVal)), f32(g, maxVal))


def _is_bool(x) -> bool:
    return x.dt == B if isinstance(x, Sym) else np.asarray(x).dtype == np.bool_


def mix(x, y, a):
    g = _g(x, y, a)
    if _is_bool(a):
        if not (_is_bool(x) and _is_bool(y)):
            x, y = f32(g, x), f32(g, y)
        return select(g, a, y, x)
    x, y, a = f32(g, x), f32(g, y), f32(g, a)
    return _op(g, "add", _op(g, "mul", x, _op(g, "sub", 1.0, a)), _op(g, "mul", y, a))


def step(edge, x):
    g = _g(edge, x)
    return select(g, _cmp(g, "lt", f32(g, x), f32(g, edge)), 0.0, 1.0)


def smoothstep(edge0, edge1, x):
    g = _g(edge0, edge1, x)
    e0, e1, x = f32(g, edge0), f32(g, edge1), f32(g, x)
    t = _min(g, _max(g, _op(g, "div", _op(g, "sub", x, e0), _op(g, "sub", e1, e0)), 0.0), 1.0)
    return _op(g, "mul", _op(g, "mul", t, t), _op(g, "sub", 3.0, _op(g, "mul", 2.0, t)))


def pow(x, y):
    g = _g(x, y)
    return elementwise(g, "gpow", (_float64(g, x), _float64(g, y)), dt=F8).astype(np.float32)


def inversesqrt(x):
    g = _g(x)
    return _op(g, "div", 1.0, _op(g, "sqrt", f32(g, x)))


def radians(degrees):
    g = _g(degrees)
    return _op(g, "mul", f32(g, degrees), _RAD_PER_DEG)


def degrees(radians):
    g = _g(radians)
    return _op(g, "mul", f32(g, radians), _DEG_PER_RAD)


def atan(y, x=None):
    g = _g(y, x)
    if x is None:
        return _in_float64("atan")(y)
    return elementwise(g, "atan2", (_float64(g, y), _float64(g, x)), dt=F8).astype(np.float32)


def _relational(op):
    def f(x, y):
        g = _g(x, y)
        if _is_bool(x) and _is_bool(y):
            if op not in ("eq", "ne"):
                raise TypeError("x: expected a float, int, uint value, got dtype bool")
            return elementwise(g, op, (x, y), dt=B)
        return _cmp(g, op, f32(g, x), f32(g, y))
    return f


lessThan, lessThanEqual, greaterThan, greaterThanEqual, equal, notEqual = (
    _relational(op) for op in ("lt", "le", "gt", "ge", "eq", "ne"))


def _bvec(x):
    if not isinstance(x, Sym) or x.dt != B:
        raise TypeError(f"x: expected a bool vector, got {x!r}")
    if x.vshape == ():
        raise Unsupported("any/all/not of a (k,) array (eager treats it as one k-component vector)")
    return x


def _reduce(op):
    def f(x):
        r = getattr(_bvec(x), op)(axis=-1)
        return Sym(r.g, r.ids.reshape(1), B)
    return f


any, all = _reduce("any"), _reduce("all")


def not_(x):
    x = _bvec(x)
    return logical(x.g, "not", (x,))


def mul(a, b, kind=None):
    g = _g(a, b)
    if kind not in ("mat*vec", "vec*mat", "mat*mat"):  # a per-fragment operand has two axes (k, n)
        raise ValueError(f"kind: a per-fragment operand needs kind='mat*vec' or 'vec*mat', got {kind!r}")
    if isinstance(a, Sym) == isinstance(b, Sym) or kind == "mat*mat":
        raise Unsupported("a per-fragment matrix (mul of two per-fragment values)")
    m, v = (a, b) if kind == "mat*vec" else (b, a)
    if isinstance(m, Sym):
        raise Unsupported("a per-fragment matrix")
    m = np.asarray(m, np.float32)
    if m.ndim == 3 and m.shape[0] == 1:    # aligned with the fragment axis: one matrix for all
        m = m[0]
    if m.ndim != 2:
        raise Unsupported(f"mul with a {m.shape} array of matrices")
    cols, rows = m.shape
    if kind == "mat*vec":
        v = _vec(g, v, (cols,))
        acc = _op(g, "mul", m[0], _comp(g, v, 0))
        for i in range(1, cols):
            acc = _op(g, "add", acc, _op(g, "mul", m[i], _comp(g, v, i)))
        return acc
    v = _vec(g, v, (rows,))
    return _concatenate([_dot(g, v, m[i]) for i in range(cols)], axis=-1)


def _construct(n, args):
    g = _g(args)
    if not args:
        raise ValueError(f"vec{n}: expected at least one argument")
    parts = []
    for a in args:
        a = f32(g, a)
        if isinstance(a, Sym):
            if a.vshape == ():
                raise Unsupported(f"vec{n}() of a (k,) array (eager treats it as a k-component vector)")
            parts.append(a)
        else:
            parts.append(a if isinstance(a, float) else (a[None] if a.ndim == 0 else a))
    if len(parts) == 1 and _n(parts[0]) == 1:
        parts = parts * n
    ids = []
    for p in parts:
        if not isinstance(p, Sym) and np.ndim(p) > 1:
            raise Unsupported(f"vec{n}() of a {np.shape(p)} uniform array")
        ids.extend(lift(g, p, (_n(p),), F4).tolist())
    total = len(ids)
    if total < n:
        raise ValueError(f"vec{n}: arguments give {total} components, expected {n}")
    if total - _n(parts[-1]) >= n:
        raise ValueError(f"vec{n}: too many arguments ({total} components)")
    return Sym(g, np.asarray(ids[:n] + [None], object)[:-1], F4)


def vec2(*args):
    return _construct(2, args)


def vec3(*args):
    return _construct(3, args)


def vec4(*args):
    return _construct(4, args)


def _deriv(axis, precision=None):
    """The twin of a derivative: a node "dfdx_fine", "dfdy_coarse", ...; ``precision`` None
    is the draw's (plain dFdx / dFdy), read when the shader is traced."""
    def f(p):
        g = _g(p)
        p = f32(g, p)
        op = f"dfd{axis}_{precision or current_precision()}"
        if not isinstance(p, Sym):
            raise Unsupported(f"{op} of a uniform value")
        return elementwise(g, op, (p,), dt=F4)
    return f


dFdx, dFdy = _deriv("x"), _deriv("y")
dFdxFine, dFdyFine = _deriv("x", "fine"), _deriv("y", "fine")
dFdxCoarse, dFdyCoarse = _deriv("x", "coarse"), _deriv("y", "coarse")


def _fwidth(dx, dy):
    def f(p):
        g = _g(p)
        return _op(g, "add", _op(g, "abs", dx(p)), _op(g, "abs", dy(p)))
    return f


fwidth = _fwidth(dFdx, dFdy)
fwidthFine = _fwidth(dFdxFine, dFdyFine)
fwidthCoarse = _fwidth(dFdxCoarse, dFdyCoarse)


# ----- texture lookups -----

def _sampler(s):
    from ..texture.binding import _BoundSampler, sampler2D
    if isinstance(s, Sym) or not isinstance(s, _BoundSampler):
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
    """textureProj's P.xy / P.z (vec3) or P.xy / P.w (vec4), as lookup._projected."""
    from ..texture.binding import sampler2D
    if not isinstance(s, sampler2D):
        raise TypeError(f"s: the textureProj functions take a sampler2D, got {type(s).__name__}")
    if not isinstance(P, Sym):
        raise Unsupported("a texture lookup at uniform coordinates")
    g = _g(P)
    P = f32(g, P)
    if P.vshape not in ((3,), (4,)):
        raise ValueError(f"P: expected shape (..., 3) or (..., 4) for textureProj, got (k, {P.vshape})")
    n = P.vshape[0]
    return _op(g, "div", P[..., :2], P[..., n - 1:n])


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


_NAMES = ["dot", "length", "distance", "cross", "normalize", "faceforward", "reflect", "refract",
          "abs", "sign", "floor", "ceil", "fract", "mod", "min", "max", "clamp", "mix", "step",
          "smoothstep", "pow", "inversesqrt", "radians", "degrees", "atan", "vec2", "vec3", "vec4",
          "dFdx", "dFdy", "fwidth", "dFdxFine", "dFdyFine", "dFdxCoarse", "dFdyCoarse", "fwidthFine",
          "fwidthCoarse", "texture", "textureGrad", "textureLod", "textureProj", "textureProjLod",
          "textureProjGrad", "textureOffset", "textureLodOffset", "textureGradOffset", "texture_where",
          "modf", "isnan", "isinf", "fma", "lessThan", "lessThanEqual", "greaterThan",
          "greaterThanEqual", "equal", "notEqual", "any", "all", "not_", "mul"]
for _name in _NAMES:
    _trace.register(_name, globals()[_name])
for _name, _op_name in (("sqrt", "sqrt"), ("trunc", "trunc"), ("round", "rint"), ("roundEven", "rint")):
    _trace.register(_name, _unary(_op_name))
for _name, _op_name in (("exp", "exp"), ("exp2", "exp2"), ("log", "log"), ("log2", "log2"),
                        ("sin", "sin"), ("cos", "cos"), ("tan", "tan"), ("asin", "asin"), ("acos", "acos"),
                        ("sinh", "sinh"), ("cosh", "cosh"), ("tanh", "tanh"), ("asinh", "asinh"),
                        ("acosh", "acosh"), ("atanh", "atanh")):
    _trace.register(_name, _in_float64(_op_name))
