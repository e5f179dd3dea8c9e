"""Symbolic per-fragment values: the tracer's side of a fragment shader.

A :class:`Sym` stands for an eager per-fragment array of shape ``(k,) + shape`` (``shape``
is ``()`` or ``(n,)``). It holds one SSA scalar node per component, so swizzles, slices,
constructors and slice assignment are bookkeeping on node ids, and the generated kernel
works on scalars in registers. Concrete values that meet a Sym (uniforms, numpy
constants) become *parameters* of the kernel (their values are read at each draw, so the
kernel does not depend on them); Python numbers become literals. Python control flow on
concrete values (``if u.schlick``, ``if "fresnel" in effects``) simply runs at trace time:
that is how the kernel is specialised.

dtypes follow numpy's rules (NEP 50: Python scalars are weak), restricted to float32,
float64 and bool; anything else raises :class:`Unsupported`.
"""
from __future__ import annotations

import numpy as np

from ..glsl.trace import Traced, Unsupported

F4, F8, B = "f4", "f8", "b"
_NP = {F4: np.dtype(np.float32), F8: np.dtype(np.float64), B: np.dtype(bool)}
#: stands for the fragment count k in shape arithmetic
_K = 999983


def code_of(dtype) -> str:
    d = np.dtype(dtype)
    if d == np.float32:
        return F4
    if d == np.float64:
        return F8
    if d == np.bool_:
        return B
    if d.kind in "iu":
        return F8            # integer arrays promote float32 to float64, as in numpy
    raise Unsupported(f"dtype {d}")


class Graph:
    """SSA nodes ``(op, args, dtype)``, hash-consed (common subexpressions are shared)."""

    def __init__(self):
        self.nodes: list[tuple] = []
        self._index: dict = {}
        self.params = {F4: [], F8: []}
        self.samplers: list = []          # bound sampler objects, by slot
        self.sampler_offsets: list = []   # the texel offset (du, dv) of each slot's lookups

    def add(self, op: str, args: tuple, dtype: str) -> int:
        key = (op, args, dtype)
        i = self._index.get(key)
        if i is None:
            i = len(self.nodes)
            self.nodes.append(key)
            self._index[key] = i
        return i

    def const(self, value, dtype: str) -> int:
        if dtype == B:
            return self.add("const", (bool(value),), B)
        v = np.asarray(value, _NP[dtype]).item()
        return self.add("const", (repr(float(v)),), dtype)

    def param(self, value, dtype: str) -> int:
        slot = len(self.params[dtype])
        self.params[dtype].append(value)
        return self.add("param", (slot,), dtype)

    def sampler_slot(self, s, offset=(0, 0)) -> int:
        """The slot of bound sampler ``s`` read with texel offset ``offset`` (textureOffset & co.)."""
        for i, (t, o) in enumerate(zip(self.samplers, self.sampler_offsets)):
            if t is s and o == offset:
                return i
        self.samplers.append(s)
        self.sampler_offsets.append(offset)
        return len(self.samplers) - 1

    def sampler_states(self) -> list:
        """The state of each slot (lookups.slot_spec, with its texel offset)."""
        from .lookups import slot_spec
        return [slot_spec(s, o) for s, o in zip(self.samplers, self.sampler_offsets)]

    def cast(self, i: int, dtype: str) -> int:
        src = self.nodes[i]
        if src[2] == dtype:
            return i
        if src[0] == "const":
            v = src[1][0]
            return self.const(float(v) if isinstance(v, str) else v, dtype)
        return self.add("cast", (i,), dtype)


class Sym(Traced):
    """A per-fragment value: ``comps`` node ids (row-major over ``shape``), ``dtype`` code."""

    __slots__ = ("g", "ids", "dt")
    __array_priority__ = 1000

    def __init__(self, g: Graph, ids: np.ndarray, dt: str):
        if ids.ndim > 1:
            raise Unsupported(f"per-fragment arrays of more than one axis (shape (k, {', '.join(map(str, ids.shape))}))")
        self.g, self.ids, self.dt = g, ids, dt

    # ----- shape and dtype -----
    @property
    def vshape(self) -> tuple:
        return self.ids.shape

    @property
    def ndim(self) -> int:
        return 1 + self.ids.ndim

    @property
    def dtype(self):
        return _NP[self.dt]

    @property
    def shape(self):
        raise Unsupported(".shape of a per-fragment value (the fragment count is not known when tracing)")

    def __len__(self):
        raise Unsupported("len() of a per-fragment value (the fragment count is not known when tracing)")

    def __bool__(self):
        raise Unsupported("Python truth value of a per-fragment value (use np.where or sg.mix)")

    def __float__(self):
        raise Unsupported("float() of a per-fragment value")

    __int__ = __index__ = __float__

    def __iter__(self):
        raise Unsupported("iterating over the fragments of a per-fragment value")

    def __array__(self, *a, **k):
        raise Unsupported("numpy conversion of a per-fragment value (np.asarray, or a function "
                          "the compiler does not know)")

    def __repr__(self):
        return f"Sym(shape=(k, {', '.join(map(str, self.vshape))}), {self.dt})"

    # ----- indexing -----
    def _rest(self, key):
        key = key if isinstance(key, tuple) else (key,)
        if not key:
            return ()
        if key[0] is Ellipsis:
            rest = key[1:]
            if self.ids.ndim == 0 and any(k is not None for k in rest):
                raise Unsupported("indexing the fragment axis")
            return rest
        if isinstance(key[0], slice) and key[0] == slice(None):
            return key[1:]
        raise Unsupported("indexing the fragment axis (e.g. x[mask]; use np.where or a masked lookup)")

    def __getitem__(self, key):
        rest = self._rest(key)
        if any(isinstance(k, Traced) for k in rest):
            raise Unsupported("indexing with a per-fragment index")
        return Sym(self.g, np.asarray(self.ids[rest], object), self.dt)

    def __setitem__(self, key, value):
        rest = self._rest(key)
        target = self.ids[rest]
        target_shape = np.shape(target)
        v = lift(self.g, value, target_shape, self.dt)
        ids = self.ids.copy()
        ids[rest] = v
        self.ids = ids

    # ----- methods of numpy arrays that shaders use -----
    def copy(self):
        return Sym(self.g, self.ids.copy(), self.dt)

    def astype(self, dtype, copy=True):
        dt = code_of(dtype)
        return Sym(self.g, _map(lambda i: self.g.cast(i, dt), self.ids), dt)

    def _reduce(self, op, axis, keepdims):
        if self.ids.ndim != 1 or axis not in (1, -1):
            raise Unsupported(f".{op}(axis={axis}) other than over the component axis")
        ids = [self.g.cast(int(i), B) for i in self.ids]
        acc = ids[0]
        for i in ids[1:]:
            acc = self.g.add("and" if op == "all" else "or", (acc, i), B)
        return Sym(self.g, np.asarray(acc, object).reshape((1,) if keepdims else ()), B)

    def all(self, axis=None, keepdims=False):
        return self._reduce("all", axis, keepdims)

    def any(self, axis=None, keepdims=False):
        return self._reduce("any", axis, keepdims)

    def view(self, *args, **kwargs):
        raise Unsupported(".view() of a per-fragment value (a bit cast)")

    def quad_difference(self, axis: str, precision: str):
        """dFdx / dFdy of this value at ``precision``: a node "dfdx_fine", "dfdy_coarse", ..."""
        return elementwise(self.g, f"dfd{axis}_{precision}", (self,), dt=F4)

    # ----- operators -----
    def __add__(self, o): return elementwise(self.g, "add", (self, o))
    def __radd__(self, o): return elementwise(self.g, "add", (o, self))
    def __sub__(self, o): return elementwise(self.g, "sub", (self, o))
    def __rsub__(self, o): return elementwise(self.g, "sub", (o, self))
    def __mul__(self, o): return elementwise(self.g, "mul", (self, o))
    def __rmul__(self, o): return elementwise(self.g, "mul", (o, self))
    def __truediv__(self, o): return elementwise(self.g, "div", (self, o))
    def __rtruediv__(self, o): return elementwise(self.g, "div", (o, self))
    def __pow__(self, o): return power(self.g, self, o)
    def __rpow__(self, o): return power(self.g, o, self)
    def __neg__(self): return elementwise(self.g, "neg", (self,))
    def __pos__(self): return self
    def __abs__(self): return elementwise(self.g, "abs", (self,))
    def __lt__(self, o): return compare(self.g, "lt", self, o)
    def __le__(self, o): return compare(self.g, "le", self, o)
    def __gt__(self, o): return compare(self.g, "gt", self, o)
    def __ge__(self, o): return compare(self.g, "ge", self, o)
    def __eq__(self, o): return compare(self.g, "eq", self, o)
    def __ne__(self, o): return compare(self.g, "ne", self, o)
    def __and__(self, o): return logical(self.g, "and", (self, o))
    __rand__ = __and__
    def __or__(self, o): return logical(self.g, "or", (self, o))
    __ror__ = __or__
    def __xor__(self, o): return logical(self.g, "xor", (self, o))
    __rxor__ = __xor__
    def __invert__(self):
        if self.dt != B:
            raise Unsupported("~ on a float value")
        return logical(self.g, "not", (self,))

    def __matmul__(self, o):
        raise Unsupported("matrix product @ (float32 BLAS sums in its own order)")

    __rmatmul__ = __matmul__
    __hash__ = None

    # ----- numpy protocols -----
    def __array_ufunc__(self, ufunc, method, *inputs, **kwargs):
        if method != "__call__" or kwargs.get("out") is not None:
            raise Unsupported(f"np.{ufunc.__name__}.{method}")
        impl = _UFUNCS.get(ufunc.__name__)
        if impl is None:
            raise Unsupported(f"np.{ufunc.__name__}")
        g = next(x.g for x in inputs if isinstance(x, Sym))
        out = impl(g, *inputs)
        if kwargs.get("dtype") is not None:
            out = out.astype(kwargs["dtype"])
        return out

    def __array_function__(self, func, types, args, kwargs):
        impl = _FUNCTIONS.get(func.__name__)
        if impl is None:
            raise Unsupported(f"np.{func.__name__}")
        return impl(*args, **kwargs)


def _map(fn, ids: np.ndarray) -> np.ndarray:
    out = np.empty(ids.shape, object)
    for idx in np.ndindex(ids.shape):
        out[idx] = fn(int(ids[idx]))
    return out


# ----- lifting operands -----

def _weak(x) -> bool:
    return isinstance(x, (bool, int, float)) and not isinstance(x, np.generic)


def _dtype_of(x):
    """dtype code of an operand, or None for a weak Python number."""
    if isinstance(x, Sym):
        return x.dt
    if _weak(x):
        return None
    return code_of(np.asarray(x).dtype)


def _full_shape(x) -> tuple:
    return (_K,) + x.vshape if isinstance(x, Sym) else np.shape(x)


def result_shape(*xs) -> tuple:
    try:
        full = np.broadcast_shapes(*(_full_shape(x) for x in xs))
    except ValueError:
        raise ValueError("shapes do not broadcast: " + ", ".join(
            f"(k, {', '.join(map(str, x.vshape))})" if isinstance(x, Sym) else str(np.shape(x)) for x in xs)) from None
    if not full or full[0] != _K:
        raise Unsupported("broadcasting a per-fragment value along another axis")
    return full[1:]


def result_dtype(*xs, weak_kind=F4) -> str:
    strong = [d for d in (_dtype_of(x) for x in xs) if d is not None]
    if not strong:
        return weak_kind
    rt = np.result_type(*[_NP[d] for d in strong])
    if rt == np.bool_ and any(_weak(x) and not isinstance(x, bool) for x in xs):
        return F8                          # bool array with a Python number: numpy's default float
    return code_of(rt)


def lift(g: Graph, x, vshape: tuple, dt: str) -> np.ndarray:
    """Node ids (object array of shape ``vshape``) of operand ``x`` broadcast and cast to ``dt``."""
    if isinstance(x, Sym):
        ids = x.ids
        try:
            ids = np.broadcast_to(ids, vshape)
        except ValueError:
            raise ValueError(f"shape (k, {x.vshape}) does not broadcast to (k, {vshape})") from None
        return _map(lambda i: g.cast(i, dt), ids)
    if isinstance(x, Traced):
        raise Unsupported(f"{type(x).__name__} as an operand")
    weak = _weak(x)
    a = np.asarray(x)
    if a.dtype.kind not in "fiub":
        raise Unsupported(f"operand of dtype {a.dtype}")
    if a.ndim == len(vshape) + 1:          # aligned with the fragment axis: must be size 1
        if a.shape[0] != 1:
            raise Unsupported("a concrete array along the fragment axis")
        a = a[0]
    a = np.broadcast_to(a, vshape)
    out = np.empty(vshape, object)
    src_dt = None if weak else code_of(a.dtype)
    for idx in np.ndindex(vshape):
        v = a[idx]
        if weak or a.dtype == np.bool_:
            out[idx] = g.const(v.item(), dt)
        else:
            out[idx] = g.cast(g.param(v.item(), src_dt), dt)
    return out


def elementwise(g: Graph, op: str, xs, dt: str | None = None, out_dt: str | None = None) -> Sym:
    """Broadcast ``xs``, cast them to ``dt`` (numpy's promotion by default), apply ``op`` per component."""
    if not any(isinstance(x, Sym) for x in xs):
        return _concrete(op, xs, dt, out_dt)
    vshape = result_shape(*xs)
    dt = dt or result_dtype(*xs)
    if dt == B and op not in _BOOL_OPS:
        raise Unsupported(f"arithmetic ({op}) on bool values")
    lifted = [lift(g, x, vshape, dt) for x in xs]
    out = np.empty(vshape, object)
    rdt = out_dt or dt
    for idx in np.ndindex(vshape):
        out[idx] = g.add(op, tuple(int(l[idx]) for l in lifted), rdt)
    return Sym(g, out, rdt)


_BOOL_OPS = ("and", "or", "xor", "not", "select", "eq", "ne", "lt", "le", "gt", "ge")


_NUMPY = {"add": np.add, "sub": np.subtract, "mul": np.multiply, "div": np.true_divide,
          "neg": np.negative, "abs": np.abs, "sqrt": np.sqrt, "exp": np.exp, "exp2": np.exp2,
          "log": np.log, "log2": np.log2, "sin": np.sin, "cos": np.cos, "tan": np.tan,
          "asin": np.arcsin, "acos": np.arccos, "atan": np.arctan, "atan2": np.arctan2,
          "floor": np.floor, "ceil": np.ceil, "sign": np.sign, "min": np.minimum, "max": np.maximum,
          "npow": np.power, "lt": np.less, "le": np.less_equal, "gt": np.greater,
          "ge": np.greater_equal, "eq": np.equal, "ne": np.not_equal, "and": np.logical_and,
          "or": np.logical_or, "xor": np.logical_xor, "not": np.logical_not, "trunc": np.trunc,
          "rint": np.rint, "sinh": np.sinh, "cosh": np.cosh, "tanh": np.tanh, "asinh": np.arcsinh,
          "acosh": np.arccosh, "atanh": np.arctanh}


def _concrete(op, xs, dt, out_dt):
    """An operation on concrete values only: numpy computes it, as the eager path would."""
    if dt is not None:
        xs = [np.asarray(x, _NP[dt]) if not _weak(x) else x for x in xs]
    with np.errstate(all="ignore"):
        return _NUMPY[op](*xs)


def compare(g, op, a, b) -> Sym:
    return elementwise(g, op, (a, b), dt=result_dtype(a, b), out_dt=B)


def logical(g, op, xs) -> Sym:
    if any(_dtype_of(x) not in (B, None) for x in xs):
        raise Unsupported(f"bitwise {op} on non-bool values")
    return elementwise(g, op, xs, dt=B)


def select(g, c, a, b) -> Sym:
    if not any(isinstance(x, Sym) for x in (c, a, b)):
        return np.where(c, a, b)
    dt = result_dtype(a, b)
    vshape = result_shape(c, a, b)
    cs = lift(g, c, vshape, B)
    la, lb = lift(g, a, vshape, dt), lift(g, b, vshape, dt)
    out = np.empty(vshape, object)
    for idx in np.ndindex(vshape):
        out[idx] = g.add("select", (int(cs[idx]), int(la[idx]), int(lb[idx])), dt)
    return Sym(g, out, dt)


def power(g, x, y) -> Sym:
    """numpy's ``x ** y``; a Python-number exponent takes numpy's fast paths (square, sqrt, ...)."""
    if isinstance(x, Sym) and _weak(y) and not isinstance(y, bool):
        dt = result_dtype(x, y)
        if y == 2:
            return elementwise(g, "mul", (x, x), dt=dt)
        if y == 1:
            return x.astype(_NP[dt])
        if y == 0.5:
            return elementwise(g, "sqrt", (x,), dt=dt)
        if y == -1:
            return elementwise(g, "div", (1.0, x), dt=dt)
        if y == 0:
            return _ones_sym(g, x, dt)
    return elementwise(g, "npow", (x, y))


def _ones_sym(g, x, dt):
    return Sym(g, _map(lambda i: g.const(1.0, dt), np.broadcast_to(x.ids, x.vshape)), dt)


def _sym_graph(*xs) -> Graph:
    for x in xs:
        if isinstance(x, Sym):
            return x.g
        if isinstance(x, (list, tuple)):
            for y in x:
                if isinstance(y, Sym):
                    return y.g
    raise Unsupported("no traced operand")


# ----- ufuncs and numpy functions -----

def _unary(op):
    return lambda g, x: elementwise(g, op, (x,), dt=result_dtype(x) if result_dtype(x) != B else F4)


def _binary(op):
    return lambda g, a, b: elementwise(g, op, (a, b))


def _cmp(op):
    return lambda g, a, b: compare(g, op, a, b)


_UFUNCS = {
    "add": _binary("add"), "subtract": _binary("sub"), "multiply": _binary("mul"),
    "true_divide": _binary("div"), "divide": _binary("div"), "negative": _unary("neg"),
    "absolute": _unary("abs"), "sqrt": _unary("sqrt"), "exp": _unary("exp"), "exp2": _unary("exp2"),
    "log": _unary("log"), "log2": _unary("log2"), "sin": _unary("sin"), "cos": _unary("cos"),
    "tan": _unary("tan"), "arcsin": _unary("asin"), "arccos": _unary("acos"), "arctan": _unary("atan"),
    "floor": _unary("floor"), "ceil": _unary("ceil"), "sign": _unary("sign"),
    "trunc": _unary("trunc"), "rint": _unary("rint"), "sinh": _unary("sinh"), "cosh": _unary("cosh"),
    "tanh": _unary("tanh"), "arcsinh": _unary("asinh"), "arccosh": _unary("acosh"),
    "arctanh": _unary("atanh"),
    "isnan": lambda g, x: compare(g, "ne", x, x),
    "isinf": lambda g, x: compare(g, "eq", elementwise(g, "abs", (x,)), float("inf")),
    "minimum": _binary("min"), "maximum": _binary("max"), "arctan2": _binary("atan2"),
    "power": lambda g, a, b: elementwise(g, "npow", (a, b)),
    "square": lambda g, a: elementwise(g, "mul", (a, a)),
    "less": _cmp("lt"), "less_equal": _cmp("le"), "greater": _cmp("gt"), "greater_equal": _cmp("ge"),
    "equal": _cmp("eq"), "not_equal": _cmp("ne"),
    "logical_and": lambda g, a, b: logical(g, "and", (a, b)),
    "logical_or": lambda g, a, b: logical(g, "or", (a, b)),
    "logical_not": lambda g, a: logical(g, "not", (a,)),
    "invert": lambda g, a: logical(g, "not", (a,)),
    "bitwise_and": lambda g, a, b: logical(g, "and", (a, b)),
    "bitwise_or": lambda g, a, b: logical(g, "or", (a, b)),
}


def _where(c, a=None, b=None):
    if a is None or b is None:
        raise Unsupported("np.where(mask) with one argument (indices of fragments)")
    return select(_sym_graph(c, a, b), c, a, b)


def _stack(arrays, axis=0, **kw):
    g = _sym_graph(arrays)
    if axis not in (-1, 1) or kw:
        raise Unsupported(f"np.stack(axis={axis}) other than along the component axis")
    vshape = result_shape(*arrays)
    if vshape != ():
        raise Unsupported("np.stack of vectors (a per-fragment matrix)")
    dt = result_dtype(*arrays)
    ids = [lift(g, a, (), dt)[()] for a in arrays]
    return Sym(g, np.asarray(ids + [None], object)[:-1], dt)


def _concatenate(arrays, axis=0, **kw):
    g = _sym_graph(arrays)
    if axis not in (-1, 1) or kw:
        raise Unsupported(f"np.concatenate(axis={axis}) other than along the component axis")
    dt = result_dtype(*arrays)
    parts = []
    for a in arrays:
        n = a.vshape[0] if isinstance(a, Sym) else 1 if _weak(a) else np.shape(a)[-1]
        parts.extend(lift(g, a, (n,), dt).tolist())
    return Sym(g, np.asarray(parts + [None], object)[:-1], dt)


def _full_like(a, fill_value, dtype=None, **kw):
    if not isinstance(a, Sym) or kw:
        raise Unsupported("np.full_like")
    dt = code_of(dtype) if dtype is not None else a.dt
    return Sym(a.g, lift(a.g, fill_value, a.vshape, dt), dt)


def _zeros_like(a, dtype=None, **kw):
    return _full_like(a, 0.0 if (dtype is None and a.dt != B) or (dtype is not None and code_of(dtype) != B) else False, dtype, **kw)


def _ones_like(a, dtype=None, **kw):  # noqa: F811
    return _full_like(a, 1.0 if (dtype is None and a.dt != B) or (dtype is not None and code_of(dtype) != B) else True, dtype, **kw)


def _clip(a, lo, hi, **kw):
    g = _sym_graph(a, lo, hi)
    return elementwise(g, "min", (elementwise(g, "max", (a, lo)), hi))


def _reduction(name):
    def f(a, axis=None, keepdims=False, **kw):
        if kw:
            raise Unsupported(f"np.{name} with {sorted(kw)}")
        return getattr(a, name)(axis=axis, keepdims=keepdims)
    return f


_FUNCTIONS = {"where": _where, "stack": _stack, "concatenate": _concatenate, "full_like": _full_like,
              "zeros_like": _zeros_like, "ones_like": _ones_like, "all": _reduction("all"),
              "any": _reduction("any"), "clip": _clip, "ndim": lambda a: a.ndim}
