"""What translated GLSL calls at run time: masks, stores, conversions, constructors, operators.

Values follow types.py: ``(N,) + value_shape`` numpy arrays (N = invocations, or 1 for a
uniform value that broadcasts), dicts for structs, lists for arrays of structs or samplers.

Per-invocation control flow runs SIMD-style (GLSL 4.60 §6): a *mask* says which
invocations execute a statement -- ``True`` (all), ``False`` (none) or an ``(N,)`` bool
array. Assignments under a mask keep the old value elsewhere (``merge``); a block whose mask
is ``False`` is skipped, so an untaken branch costs nothing, texture lookups included; a
uniform condition never builds a per-invocation mask at all.
"""
from __future__ import annotations

import numpy as np

from .. import glsl as _glsl
from ..glsl.trace import Traced, Unsupported
from ..texture import lookup as _lookup
from ..texture import gather as _gather
from ..texture import query as _query
from ..texture.masked import texture_where
from ..texture.targets import TargetSampler
from ..texture.shadow import depth_mode_vec4, texture_shadow

# While softgl.compile traces a shader, per-fragment values are symbolic (Traced, with no
# fragment axis) and uniform values stay numpy arrays; every helper below takes both.


def _traced(*xs) -> bool:
    return any(isinstance(x, Traced) for x in xs)

# ----- masks -----

def _normal(m):
    if m is True or m is False:
        return m
    if m.all():
        return True
    return m if m.any() else False


def cond(c):
    """A bool (N, 1) or (1, 1) condition as a mask."""
    if _traced(c):
        return c              # traced: (k, 1), so it broadcasts against vectors as it should
    c = np.asarray(c)
    if c.size == 1:
        return bool(c.reshape(()))
    return _normal(c.reshape(len(c)))


def land(m, c):
    """Mask ``m`` restricted to where mask or condition ``c`` holds."""
    if not isinstance(c, (bool, np.ndarray, Traced)) or (isinstance(c, np.ndarray) and c.ndim != 1):
        c = cond(c)
    if m is False or c is False:
        return False
    if m is True:
        return c
    if c is True:
        return m
    return (m & c) if _traced(m, c) else _normal(m & c)


def lnot(m):
    if m is True or m is False:
        return not m
    return ~m


def andnot(m, *exits):
    """Mask ``m`` without the invocations in the exit sets ``exits`` (masks)."""
    for e in exits:
        m = land(m, lnot(e))
    return m


def lor(a, b):
    if a is True or b is True:
        return True
    if a is False:
        return b
    if b is False:
        return a
    return (a | b) if _traced(a, b) else _normal(a | b)


def loop_mask(m):
    """A loop's mask: a loop whose trip count differs per fragment is not traced."""
    if _traced(m):
        raise Unsupported("a loop whose trip count depends on the fragment")
    return m


def merge(m, new, old):
    """``new`` where mask ``m`` holds, ``old`` elsewhere."""
    if m is True:
        return new
    if m is False:
        return old
    if _traced(m, new, old):
        return np.where(m, new, old)
    if isinstance(old, dict):
        return {k: merge(m, new[k], old[k]) for k in old}
    if isinstance(old, list):
        return [merge(m, a, b) for a, b in zip(new, old)]
    new, old = np.asarray(new), np.asarray(old)
    return np.where(m.reshape((-1,) + (1,) * (max(new.ndim, old.ndim) - 1)), new, old)


# ----- stores into l-values (functional: values are never changed in place) -----

def _lanes(*arrays) -> int:
    return max(np.shape(a)[0] for a in arrays)


def _widen(x, n):
    return np.array(np.broadcast_to(x, (max(n, x.shape[0]),) + x.shape[1:]))


def store(x, path, value, m=True):
    """``x`` with the part named by ``path`` set to ``value`` where mask ``m`` holds.

    path: [("f", member) | ("i", index) | ("s", components)], outermost first; an index is
    a Python int or an (N, 1) int array (a per-invocation index).
    """
    if not path:
        return merge(m, value, x)
    (kind, key), rest = path[0], path[1:]
    if kind == "f":
        out = dict(x)
        out[key] = store(x[key], rest, value, m)
        return out
    if kind == "i" and not isinstance(key, (int, np.integer)):
        key = np.asarray(key).reshape(-1)
        if key.size == 1:
            key = int(key[0])
        else:                             # one store per possible index, each under its mask
            size = len(x) if isinstance(x, list) else x.shape[1]
            key = np.clip(key, 0, size - 1)   # out of range (undefined in GLSL): clamped, as reads are
            for k in range(size):
                x = store(x, [("i", k)] + rest, value, land(m, key == k))
            return x
    if isinstance(x, list):
        out = list(x)
        k = min(max(key, 0), len(x) - 1)
        out[k] = store(x[k], rest, value, m)
        return out
    if _traced(x, value, m):
        return _store_components(x, kind, key, rest, value, m)
    if kind == "i":
        sel = (slice(None), min(max(key, 0), x.shape[1] - 1))
        if x.ndim == 2:                    # a vector's component keeps its (N, 1) shape
            sel = (slice(None), slice(sel[1], sel[1] + 1))
    else:
        sel = (slice(None), list(key))
    part = store(x[sel], rest, value, m)
    out = _widen(x, np.shape(part)[0])
    out[sel] = part
    return out


def _store_components(x, kind, key, rest, value, m):
    """store() into a vector's components, rebuilt from single components (traced values)."""
    if rest or _rank(x) > 1:
        raise Unsupported("assignment into a per-fragment array or matrix")
    parts = [x[..., i:i + 1] for i in range(_count(x))]
    chosen = [key] if kind == "i" else list(key)
    for j, i in enumerate(chosen):
        parts[i] = merge(m, value[..., j:j + 1], parts[i])
    return np.concatenate(parts, axis=-1)


def _count(x) -> int:
    return x.vshape[-1] if isinstance(x, Traced) else np.shape(x)[-1]


def _rank(x) -> int:
    """Axes of one value (1 for vectors and scalars, 2 for matrices and arrays)."""
    return len(x.vshape) if isinstance(x, Traced) else np.ndim(x) - 1


# ----- reads -----

def index(x, i):
    """``x[i]`` for a per-invocation or uniform index i: (N, 1) int array or int (§5.7)."""
    if _traced(i):
        raise Unsupported("indexing with a per-fragment index")
    i = np.asarray(i).reshape(-1)
    if _traced(x):
        if _rank(x) > 1:
            raise Unsupported("a per-fragment array or matrix")
        k = min(max(int(i[0]), 0), _count(x) - 1)
        return x[..., k:k + 1]
    if isinstance(x, list):
        if i.size == 1:
            return x[min(max(int(i[0]), 0), len(x) - 1)]
        out = x[0]
        for k in range(1, len(x)):
            out = merge(cond(i == k), x[k], out)
        return out
    size = x.shape[1]
    if i.size == 1:
        k = min(max(int(i[0]), 0), size - 1)
        return x[:, k:k + 1] if x.ndim == 2 else x[:, k]
    n = _lanes(x, i[:, None])
    xb = np.broadcast_to(x, (n,) + x.shape[1:])
    out = xb[np.arange(n), np.clip(i, 0, size - 1)]
    return out[:, None] if x.ndim == 2 else out


# ----- conversions and constructors (§5.4) -----

def convert(x, dtype):
    """A value converted to ``dtype`` as GLSL converts (float -> int truncates; -> bool is != 0)."""
    dtype = np.dtype(dtype)
    if _traced(x):
        if x.dtype == dtype:
            return x
        if dtype == np.bool_:
            return x != 0
        if dtype.kind != "f":
            raise Unsupported("integer per-fragment values")
        return x.astype(dtype)
    x = np.asarray(x)
    if x.dtype == dtype:
        return x
    if dtype == np.bool_:
        return x != 0
    if x.dtype.kind == "f" and dtype.kind in "iu":
        with np.errstate(all="ignore"):
            t = np.trunc(x)
            if dtype.kind == "u":                     # negative -> wrap, as drivers do
                return np.where(t < 0, t.astype(np.int64, casting="unsafe").astype(np.uint32),
                                np.clip(t, 0, 4294967295).astype(np.uint32))
            return np.clip(t, -2147483648, 2147483647).astype(np.int32)
    return x.astype(dtype)


def _components(a, dtype):
    a = convert(a, dtype)
    return a.reshape(a.shape[0], -1)


def vector(dtype, n, *args):
    """vecN / scalar constructor: components of the arguments in order, or one scalar filled."""
    if _traced(*args):
        comps = [c for a in args for c in (convert(a, dtype)[..., i:i + 1] for i in range(_count(a)))]
        comps = comps * n if len(comps) == 1 else comps[:n]
        return comps[0] if n == 1 else np.concatenate(comps, axis=-1)
    parts = [_components(a, dtype) for a in args]
    if len(parts) == 1 and parts[0].shape[1] == 1:
        return np.repeat(parts[0], n, axis=1)
    lanes = _lanes(*parts)
    flat = np.concatenate([np.broadcast_to(p, (lanes, p.shape[1])) for p in parts], axis=1)
    return np.ascontiguousarray(flat[:, :n])


def matrix(cols, rows, *args):
    """matCxR constructor (§5.4.2): a scalar on the diagonal, a matrix copied over the
    identity, or components in column-major order."""
    if _traced(*args):
        raise Unsupported("a per-fragment matrix")
    if len(args) == 1:
        a = convert(args[0], np.float32)
        if a.ndim == 3:
            out = np.broadcast_to(np.eye(cols, rows, dtype=np.float32), (a.shape[0], cols, rows)).copy()
            c, r = min(cols, a.shape[1]), min(rows, a.shape[2])
            out[:, :c, :r] = a[:, :c, :r]
            return out
        if a.shape[1] == 1:
            return a[:, :, None] * np.eye(cols, rows, dtype=np.float32)
    return vector(np.float32, cols * rows, *args).reshape(-1, cols, rows)


def array(*elements):
    """An array constructor (§5.4.4): elements stacked after the invocation axis."""
    if _traced(*elements):
        raise Unsupported("a per-fragment array")
    if isinstance(elements[0], (dict, list)) or not isinstance(elements[0], np.ndarray):
        return list(elements)
    lanes = _lanes(*elements)
    return np.stack([np.broadcast_to(e, (lanes,) + e.shape[1:]) for e in elements], axis=1)


# ----- operators (§5.9-§5.11) -----

def scalar_to_matrix(s):
    """An (N, 1) scalar shaped to broadcast against (N, C, R) matrices."""
    return s[:, :, None]


def idiv(a, b):
    """Integer division, truncating toward zero (§5.9); x / 0 is undefined: 0 here."""
    a64, b64 = a.astype(np.int64), b.astype(np.int64)
    safe = np.where(b64 == 0, 1, b64)
    q = np.abs(a64) // np.abs(safe) * np.where((a64 < 0) != (safe < 0), -1, 1)
    return np.where(b64 == 0, 0, q).astype(a.dtype)


def imod(a, b):
    """Integer remainder with the sign of the dividend (§5.9); x % 0 is undefined: 0 here."""
    a64, b64 = a.astype(np.int64), b.astype(np.int64)
    q = idiv(a64, b64)
    return np.where(b64 == 0, 0, a64 - b64 * q).astype(a.dtype)


def shift_left(a, b):
    return np.left_shift(a, (np.asarray(b) & 31).astype(a.dtype))


def shift_right(a, b):
    return np.right_shift(a, (np.asarray(b) & 31).astype(a.dtype))


def equal(a, b):
    """``a == b`` for any type: (N, 1) bool, true where every component is equal (§5.9)."""
    if _traced(a, b):
        if isinstance(a, (dict, list)):
            raise Unsupported("comparing per-fragment structs or arrays")
        return (a == b).all(axis=-1)[..., None]
    if isinstance(a, dict):
        out = np.ones((1, 1), bool)
        for k in a:
            out = out & equal(a[k], b[k])
        return out
    if isinstance(a, list):
        out = np.ones((1, 1), bool)
        for x, y in zip(a, b):
            out = out & equal(x, y)
        return out
    e = np.asarray(a == b)
    return e.reshape(e.shape[0], -1).all(axis=1, keepdims=True)


# ----- texture lookups and derivatives (§8.9, §8.14) -----

def _broadcast(x, n):
    x = np.asarray(x)
    return np.broadcast_to(x, (n,) + x.shape[1:]) if x.shape[0] != n else x


def texture(m, lanes, function, sampler, coords, extra=(), offset=None, bias=None, comp=None):
    """``function(sampler, coords, *extra, offset=, bias=, comp=)`` where mask ``m`` holds, (N, 4).

    Implicit-LOD lookups under a partial mask take their derivatives over the whole quad
    arrays first, then sample the active invocations alone (as ``texture()`` would there).
    """
    fn = getattr(_lookup, function, None) or getattr(_gather, function)
    if function.startswith("texelFetch"):       # one int level for the call, else one per invocation
        levels = None if _traced(extra[0]) else np.unique(np.asarray(extra[0]))
        if levels is not None and levels.size == 1:
            extra = (int(levels[0]),)
        elif _traced(m, coords, *extra):
            raise Unsupported("texelFetch with a level that differs per invocation")
    traced = _traced(m, coords, bias, comp, *extra)
    if traced and (isinstance(sampler, TargetSampler) or fn.__module__ != _lookup.__name__):
        raise Unsupported(f"{function}() on a {type(sampler).__name__} in the compiler")
    if not traced:
        coords = _broadcast(coords, lanes)
        extra = [e if isinstance(e, int) else _broadcast(e, lanes) for e in extra]
        bias = None if bias is None else _broadcast(bias, lanes)
        comp = comp if comp is None or isinstance(comp, int) else _broadcast(comp, lanes)   # a shadow refZ
    fixed = {k: v for k, v in (("offset", offset), ("bias", bias), ("comp", comp)) if v is not None}
    implicit = function in ("texture", "textureOffset") and (traced or _glsl.in_fragment_stage())
    zero = None if traced else np.zeros((lanes, 4), getattr(sampler, "result_dtype", np.float32))
    if m is True:
        return fn(sampler, coords, *extra, **fixed)
    if m is False:
        return fn(sampler, coords, *extra, **fixed) if traced else zero
    if implicit and function == "texture" and not fixed and not isinstance(sampler, TargetSampler):
        return texture_where(sampler, coords, m[..., 0] if traced else _broadcast(m, lanes))
    if traced or implicit:              # an implicit LOD needs the whole quads: all, then merge
        full = fn(sampler, coords, *extra, **fixed)
        return full if traced else merge(m, full, zero)
    out = zero
    idx = np.flatnonzero(_broadcast(m, lanes))
    if idx.size:
        at = {k: (v[idx] if k == "bias" or (k == "comp" and not isinstance(v, int)) else v)
              for k, v in fixed.items()}
        out[idx] = fn(sampler, coords[idx], *[e if isinstance(e, int) else e[idx] for e in extra], **at)
    return out


def texture_query_lod(m, lanes, sampler, coords):
    """textureQueryLod(sampler, P) (softgl.texture.query): (N, 2), from the whole quads."""
    if _traced(m, coords):
        raise Unsupported("textureQueryLod() in the compiler")
    out = _query.textureQueryLod(sampler, _broadcast(coords, lanes))
    return merge(m, out, np.zeros_like(out)) if m is not True else out


def shadow(m, lanes, sampler, coords, bias=None, lod=None, grads=None, offset=(0, 0), legacy=False):
    """A depth-comparison lookup (softgl.texture.shadow): (N, 1), or the compatibility
    ``shadow2D*`` vec4 of the sampler's depth mode (``legacy``). Where the mask is partial
    every invocation compares (an implicit LOD needs whole quads) and the result merges."""
    if _traced(m, coords, bias, lod, *(grads or ())):
        raise Unsupported("depth-comparison lookups in the compiler")
    coords = _broadcast(coords, lanes)
    each = (lambda x: None if x is None else _broadcast(x, lanes))
    r = texture_shadow(sampler, coords, each(bias), each(lod),
                       None if grads is None else tuple(each(g) for g in grads), offset)
    out = depth_mode_vec4(sampler, r) if legacy else r
    return merge(m, out, np.zeros_like(out)) if m is not True else out


def texture_size(sampler, lod):
    """textureSize(sampler, lod) (§8.9.1): a uniform ivec2 / ivec3 (1, 2 | 3), or one per
    invocation (N, 2 | 3) where the level differs per invocation."""
    if _traced(lod):
        raise Unsupported("textureSize with a level that differs per invocation")
    levels = np.asarray(lod).reshape(-1)
    sizes = {int(d): np.asarray(_lookup.textureSize(sampler, int(d)), np.int32) for d in np.unique(levels)}
    if len(sizes) == 1:
        return next(iter(sizes.values())).reshape(1, -1)
    return np.stack([sizes[int(d)] for d in levels])


def texture_levels(sampler):
    """textureQueryLevels(sampler) as a uniform int (1, 1) (§8.9.1)."""
    return np.array([[_lookup.textureQueryLevels(sampler)]], np.int32)


def derivative(function, x, lanes):
    """dFdx / dFdy / fwidth of a value (uniform values have zero derivatives)."""
    if _traced(x):
        return getattr(_glsl, function)(x)
    x = np.asarray(x)
    if x.shape[0] == 1:
        return np.zeros((lanes or 1,) + x.shape[1:], np.float32)
    return getattr(_glsl, function)(x)
