"""Type-check a GLSL syntax tree and translate it into one Python module (GLSL 4.60 §4-§8).

The module defines ``main(G, _m)``: ``G`` holds the shader's globals (inputs, outputs,
uniforms) as arrays over all invocations, ``_m`` the mask of invocations that run
(runtime.py). Every expression is typed here, so the Python emitted is the one operation
each GLSL operator means for those types (integer division, matrix products, swizzles,
conversions); builtins are the softgl functions of the same name. Control flow that
depends on per-invocation values runs under masks; an untaken branch is skipped.
"""
from __future__ import annotations

import contextlib
import difflib
import re

import numpy as np

from .. import glsl as _glsl
from . import ast as A
from . import builtin_variables as BV
from .errors import GLSLError
from .scope import Scopes, UserFunction, Variable
from .signatures import BUILTINS
from .types import BOOL, FLOAT, INT, UINT, VOID, GType, builtin_type, converts, vec


class Unsupported(GLSLError):
    """Valid GLSL that uses a feature softgl does not implement (named in the message)."""


#: GLSL texture functions -> (softgl lookup, projective, has a constant offset) (§8.9;
#: compatibility names §8.9.4). Projective lookups divide here, then look up as usual.
_TEXTURE = {
    "texture": ("texture", False, False), "texture2D": ("texture", False, False),
    "textureCube": ("texture", False, False), "textureLod": ("textureLod", False, False),
    "texture2DLod": ("textureLod", False, False), "textureCubeLod": ("textureLod", False, False),
    "textureGrad": ("textureGrad", False, False), "textureProj": ("texture", True, False),
    "texture2DProj": ("texture", True, False), "texture2DProjLod": ("textureLod", True, False),
    "textureProjLod": ("textureLod", True, False), "textureProjGrad": ("textureGrad", True, False),
    "texelFetch": ("texelFetch", False, False), "texelFetchOffset": ("texelFetchOffset", False, True),
    "textureOffset": ("textureOffset", False, True), "textureLodOffset": ("textureLodOffset", False, True),
    "textureGradOffset": ("textureGradOffset", False, True),
    "shadow2D": ("texture", False, False), "shadow2DProj": ("texture", True, False),
    "texture1D": ("texture", False, False), "texture1DLod": ("textureLod", False, False),
    "texture1DProj": ("texture", True, False), "shadow1D": ("texture", False, False),
    "shadow1DProj": ("texture", True, False), "shadow1DLod": ("textureLod", False, False),
    "shadow2DLod": ("textureLod", False, False), "shadow2DProjLod": ("textureLod", True, False),
    "texture3D": ("texture", False, False), "texture3DLod": ("textureLod", False, False),
    "texture3DProj": ("texture", True, False), "texture3DProjLod": ("textureLod", True, False),
    "textureGather": ("textureGather", False, False), "textureGatherOffset": ("textureGatherOffset", False, True),
}
#: the coordinate texture() takes on each sampler type (an integer sampler's is its float twin's)
_COORDINATES = {"sampler2D": "vec2", "samplerCube": "vec3", "sampler2DShadow": "vec3",
                "sampler1D": "float", "sampler1DShadow": "vec3", "sampler3D": "vec3",
                "sampler2DArray": "vec3", "samplerCubeArray": "vec4", "samplerCubeShadow": "vec4",
                "sampler2DArrayShadow": "vec4"}
#: the texel-space width a projective lookup divides down to
_PROJECTED = {"sampler3D": 3}
_DERIVATIVES = {"dFdx", "dFdy", "fwidth", "dFdxFine", "dFdyFine", "dFdxCoarse", "dFdyCoarse",
                "fwidthFine", "fwidthCoarse"}
_PYTHON_NAMES = {"not": "not_"}
_SWIZZLE_SETS = ("xyzw", "rgba", "stpq")
_MAX_ITERATIONS = 1 << 20


def _jumps(node, loops=True) -> set:
    """The jumps a statement may take out of itself: "return", "discard", and "break" /
    "continue" unless inside a nested loop (or a switch, for break)."""
    out = set()
    if isinstance(node, A.Jump):
        out.add(node.kind)
    elif isinstance(node, A.Block):
        for s in node.body:
            out |= _jumps(s, loops)
    elif isinstance(node, A.If):
        out |= _jumps(node.then, loops) | (_jumps(node.other, loops) if node.other else set())
    elif isinstance(node, (A.For, A.While)):
        out |= _jumps(node.body) - {"break", "continue"}
    elif isinstance(node, A.Switch):
        for s in node.body:
            out |= _jumps(s) - {"break"}
    return out


def _effects(node) -> bool:
    """True if evaluating an expression writes a variable, calls a user function or samples
    a texture (such expressions run under a mask where GLSL evaluates them conditionally)."""
    if isinstance(node, (A.Assign, A.Postfix)) or (isinstance(node, A.Unary) and node.op in ("++", "--")):
        return True
    if isinstance(node, A.Call) and isinstance(node.callee, str) and node.callee not in BUILTINS:
        return True
    if isinstance(node, A.Call) and node.callee in _TEXTURE:
        return True
    for v in vars(node).values():
        items = v if isinstance(v, list) else [v]
        if any(isinstance(i, A.Expr) and _effects(i) for i in items):
            return True
    return False


def _implicit_size(roots, name: str) -> int | None:
    """The size of an array declared without one (GLSL 1.20 §4.1.9): one more than the
    largest integral constant index used on ``name`` in ``roots``; None if none is."""
    sizes = [int(n.index.value) + 1 for root in roots for n in A.walk(root)
             if isinstance(n, A.Index) and isinstance(n.base, A.Ident) and n.base.name == name
             and isinstance(n.index, A.Literal) and n.index.kind in ("int", "uint")]
    return max(sizes, default=None)


class _Loop:
    def __init__(self, brk, cnt):
        self.brk, self.cnt = brk, cnt


class Translator:
    """Translate the external declarations of one shader stage into Python source."""

    def __init__(self, units, stage: str, version: int):
        """``units``: the external declarations of each shader of the stage (GL 4.6 §7.3)."""
        self.units, self.stage, self.version = units, stage, version
        self.decls = [d for unit in units for d in unit]
        # the functions each shader declares: they hide same-named built-ins there only
        self.unit_functions = [{d.name for d in unit if isinstance(d, A.Function)} for unit in units]
        self.unit = 0
        self.scopes = Scopes()
        self.lines: list[str] = []
        self.functions: dict[str, list[UserFunction]] = {}
        self.namespace: dict = {"np": np}
        self.counter = 0
        self.mask = "_m"
        self.mask_scope = 0
        self.fn: UserFunction | None = None
        self.loops: list[_Loop] = []
        self.globals: dict[str, Variable] = {}      # declared interface and global variables
        self.builtins_used: set[str] = set()
        self.init_lines: list[str] = []
        self.glsl_line = 0                             # the statement being translated
        self.discards = False
        from . import runtime
        self.namespace["_rt"] = runtime
        self.namespace["_max_iterations"] = _MAX_ITERATIONS

    # ----- output -----
    def emit(self, line: str):
        """One line of Python, marked with the GLSL line it comes from (``# line N``)."""
        mark = f"  # line {self.glsl_line}" if self.glsl_line else ""
        self.lines.append("    " * self.depth + line + mark)

    @contextlib.contextmanager
    def indented(self):
        self.depth += 1
        try:
            yield
        finally:
            self.depth -= 1

    def tmp(self, prefix="_t") -> str:
        self.counter += 1
        return f"{prefix}{self.counter}"

    def constant(self, value) -> str:
        name = self.tmp("_k")
        self.namespace[name] = value
        return name

    def error(self, msg, node):
        raise GLSLError(msg, node.line, node.col)

    def unsupported(self, what, node):
        raise Unsupported(f"unsupported: {what}", node.line, node.col)

    # ----- types -----
    def const_int(self, node) -> int:
        v = self.fold(node)
        if not isinstance(v, (int, np.integer)) or isinstance(v, bool):
            self.error("array size must be a constant integer expression", node)
        if v <= 0:
            self.error(f"array size must be positive, got {v}", node)
        return int(v)

    def fold(self, node):
        """The value of a constant expression (ints, floats, bools), or None."""
        if isinstance(node, A.Literal):
            return node.value
        if isinstance(node, A.Ident):
            var = self.scopes.lookup(node.name)
            if var is None and node.name in BV.CONSTANTS:
                return BV.CONSTANTS[node.name]
            return var.const if var is not None else None
        if isinstance(node, A.Length) and isinstance(node.base, A.Ident):
            var = self.scopes.lookup(node.base.name)      # folding emits no code
            return self.length_of(var.type, node) if var is not None else None
        if isinstance(node, A.Unary) and node.op in "-+!~":
            v = self.fold(node.operand)
            if v is None:
                return None
            return {"-": lambda: -v, "+": lambda: v, "!": lambda: not v, "~": lambda: ~v}[node.op]()
        if isinstance(node, A.Binary):
            a, b = self.fold(node.left), self.fold(node.right)
            if a is None or b is None:
                return None
            ints = isinstance(a, int) and isinstance(b, int)
            try:
                if node.op == "/":
                    return int(a / b) if ints else a / b
                ops = {"+": a + b, "-": a - b, "*": a * b, "<": a < b, ">": a > b,
                       "<=": a <= b, ">=": a >= b, "==": a == b, "!=": a != b}
                if ints:
                    ops.update({"%": a - b * int(a / b) if b else 0, "<<": a << b, ">>": a >> b,
                                "&": a & b, "|": a | b, "^": a ^ b})
                return ops.get(node.op)
            except (ZeroDivisionError, TypeError, ValueError):
                return None
        if isinstance(node, A.Call) and isinstance(node.callee, A.TypeSpec) and len(node.args) == 1:
            v = self.fold(node.args[0])
            if v is None:
                return None
            cast = {"int": int, "uint": int, "float": float, "bool": bool}.get(node.callee.name)
            return cast(v) if cast else None
        return None

    def resolve(self, spec: A.TypeSpec, dims=()) -> GType:
        if spec.struct is not None:
            t = self.struct_type(spec.struct)
        else:
            t = builtin_type(spec.name) or self.scopes.struct(spec.name)
            if t is None and spec.name.startswith("gl_"):
                self.unsupported(f"built-in struct type {spec.name}", spec)
            if t is None:
                self.error(f"unknown type '{spec.name}'", spec)
        for d in reversed(list(spec.dims) + list(dims)):
            t = t.array_of(None if d is None else self.const_int(d))
        return t

    def struct_type(self, s: A.StructDef) -> GType:
        known = self.scopes.struct(s.name)
        if known is not None and s.name.startswith("gl_"):
            return known
        fields = []
        for spec, name, dims, tok in s.members:
            if any(name == f for f, _ in fields):
                self.error(f"struct '{s.name}' has two members named '{name}'", spec)
            fields.append((name, self.resolve(spec, dims)))
        t = GType("struct", name=s.name, fields=tuple(fields))
        self.scopes.declare_struct(s.name, t)
        return t

    def zero(self, t: GType) -> str:
        """Python expression of a zero value of type ``t``."""
        if t.is_struct and not t.dims:
            return "{" + ", ".join(f"{f!r}: {self.zero(ft)}" for f, ft in t.fields) + "}"
        if t.dims and (t.is_struct or t.is_sampler):
            return "[" + ", ".join(self.zero(t.element) for _ in range(t.dims[0])) + "]"
        if t.is_sampler or t == VOID:
            return "None"
        return self.constant(np.zeros((1,) + t.value_shape, t.dtype))

    # ----- conversions -----
    def coerce(self, code: str, src: GType, dst: GType, node, what="value") -> str:
        if src == dst:
            return code
        if src.dims and dst.dims and src.dims[0] is not None and dst.dims[0] is None \
                and src.element == dst.element:
            return code
        if not converts(src, dst, self.version):
            self.error(f"cannot convert {what} from '{src}' to '{dst}'", node)
        return f"_rt.convert({code}, np.{np.dtype(dst.dtype).name})"

    # ----- top level -----
    def translate(self) -> str:
        self.depth = 0
        for name, (t, storage) in BV.stage_variables(self.stage).items():
            self.declare_global(name, t, storage, builtin=True)
        for name, value in BV.CONSTANTS.items():
            self.scopes.declare(Variable(name, INT, self.constant(np.array([[value]], np.int32)),
                                         "const", 0, value))
        for self.unit, unit in enumerate(self.units):
            for d in unit:
                self.external(d)
        main = self.functions.get("main")
        if not main or main[0].node is None:
            raise GLSLError(f"{self.stage} shader has no main() function")
        body, self.lines = self.lines, []
        self.emit("def _init(G):")
        with self.indented():
            self.lines.extend("    " + line for line in self.init_lines)
            self.emit("pass")
        self.lines = body + self.lines
        return "\n".join(self.lines) + "\n"

    def declare_global(self, name, t, storage, builtin=False, interpolation="smooth"):
        var = Variable(name, t, f"G.{name}", storage, -1, interpolation=interpolation)
        if not builtin:
            self.globals[name] = var
        self.scopes.declare(var)
        return var

    def external(self, d):
        self.glsl_line = d.line
        if isinstance(d, A.Function):
            return self.function(d)
        if isinstance(d, A.InterfaceBlock):
            self.unsupported(f"interface block '{d.name}'", d)
        if isinstance(d, A.Decl):
            return self.global_decl(d)
        self.error("unexpected declaration", d)

    def declares_variables(self, d: A.Decl) -> bool:
        """Declare the struct type a declaration defines; False for one that declares no
        variables (a precision or qualifier-only statement)."""
        if d.type.name in ("precision", "qualifier"):
            return False
        if d.type.struct is not None:
            self.struct_type(d.type.struct)
        return True

    def global_decl(self, d: A.Decl):
        spec = d.type
        if not self.declares_variables(d):
            return
        quals = set(spec.qualifiers)
        storage = "global"
        for q, s in (("uniform", "uniform"), ("attribute", "in"), ("varying", "in" if self.stage == "fragment" else "out"),
                     ("in", "in"), ("out", "out"), ("const", "const"), ("buffer", "buffer")):
            if q in quals:
                storage = s
        if storage == "buffer":
            self.unsupported("shader storage buffers", d)
        interpolation = next((q for q in ("flat", "noperspective", "smooth") if q in quals), "smooth")
        for dec in d.declarators:
            t = self.resolve(spec, dec.dims)
            if t.dims and t.dims[0] is None and dec.init is None:
                t = self.sized_by_uses(t, dec, self.decls)
            prior = self.globals.get(dec.name)
            if prior is not None and prior.type == t and prior.storage == storage:
                continue                      # declared alike in another shader of the stage
            if self.scopes.declared_here(dec.name) and not dec.name.startswith("gl_"):
                self.error(f"'{dec.name}' is already declared", dec)
            if dec.name.startswith("gl_"):
                var = self.scopes.lookup(dec.name)      # a redeclaration of a built-in
                if var is None:
                    self.error(f"identifier '{dec.name}' is reserved (names starting with 'gl_')", dec)
                if t.dims and t.dims[0] is not None and var.type.dims and t.element == var.type.element:
                    var.type = t                        # e.g. out float gl_ClipDistance[3];
                continue
            if t.is_sampler and storage != "uniform":
                self.error(f"sampler '{dec.name}' must be a uniform", dec)
            if storage == "in" and (t.base == "bool" or t.is_struct):
                self.error(f"'{t}' cannot be a shader input", dec)
            if storage == "const":
                self.const_decl(dec, t, global_=True)
                continue
            var = self.declare_global(dec.name, t, storage, interpolation=interpolation)
            if "location" in spec.layout:
                var.location = int(spec.layout["location"])
            if dec.init is not None and storage in ("uniform", "global"):
                lines, self.lines = self.lines, []
                saved_depth, self.depth = self.depth, 0
                code, it = self.expr(dec.init)
                if t.dims and t.dims[0] is None:
                    var.type = t = it
                value = self.coerce(code, it, t, dec.init, 'initializer')
                if storage == "uniform":          # the initial value, unless the draw sets one
                    self.emit(f"if {dec.name!r} not in G._given:")
                    self.emit(f"    G.{dec.name} = {value}")
                else:
                    self.emit(f"G.{dec.name} = {value}")
                self.init_lines.extend(self.lines)
                self.lines, self.depth = lines, saved_depth
                if storage == "uniform":
                    var.has_initializer = True
            elif storage == "global":
                self.init_lines.append(f"G.{dec.name} = {self.zero(t)}")

    def sized_by_uses(self, t: GType, dec, roots) -> GType:
        """``t`` with the size its constant indices give it (an array declared ``a[]``)."""
        size = _implicit_size(roots, dec.name)
        if size is None:
            self.error(f"array '{dec.name}' has no size and no constant index gives it one", dec)
        return t.element.array_of(size)

    def const_decl(self, dec, t, global_=False):
        if dec.init is None:
            self.error(f"const '{dec.name}' needs an initializer", dec)
        if global_:
            lines, self.lines = self.lines, []
            saved_depth, self.depth = self.depth, 0
        code, it = self.expr(dec.init)
        if t.dims and t.dims[0] is None:
            t = it
        code = self.coerce(code, it, t, dec.init, "initializer")
        py = f"G.{dec.name}" if global_ else self.local_name(dec.name)
        self.emit(f"{py} = {code}")
        if global_:
            self.init_lines.extend(self.lines)
            self.lines, self.depth = lines, saved_depth
        v = self.fold(dec.init)
        self.scopes.declare(Variable(dec.name, t, py, "const", self.mask_scope,
                                     v if t.is_scalar else None))

    def local_name(self, name):
        self.counter += 1
        return f"v_{name}_{self.counter}"

    # ----- functions -----
    def signature(self, f: A.Function):
        params, dirs = [], []
        for p in f.params:
            t = self.resolve(p.type)
            if t == VOID:
                self.error("a parameter cannot be void", p)
            params.append(t)
            dirs.append(p.qualifier)
        return tuple(params), tuple(dirs), self.resolve(f.ret)

    def function(self, f: A.Function):
        params, dirs, ret = self.signature(f)
        overloads = self.functions.setdefault(f.name, [])
        uf = next((o for o in overloads if o.params == params), None)
        if uf is None:
            uf = UserFunction(f.name, params, dirs, ret, self.tmp(f"f_{f.name}_"))
            overloads.append(uf)
        elif uf.ret != ret:
            self.error(f"function '{f.name}' redeclared with another return type", f)
        if f.body is None:
            return
        if uf.node is not None:
            self.error(f"function '{f.name}' is defined twice", f)
        if f.name == "main" and (params or ret != VOID):
            self.error("main() must be 'void main()'", f)
        uf.node = f
        uf.discards = "discard" in _jumps(f.body) or self.calls_discarding(f.body)
        self.discards |= uf.discards
        self.fn, self.mask, self.mask_scope, self.depth = uf, "_m", 1, 0
        names = []
        self.scopes.push()
        for p, t, d in zip(f.params, params, dirs):
            if p.name is None:
                continue
            py = self.local_name(p.name)
            names.append(py)
            scope = -1 if d != "in" else 1     # out params must keep returned lanes' values
            self.scopes.declare(Variable(p.name, t, py, "param", scope))
        out_names = [n for n, d in zip(names, dirs) if d != "in"]
        self.emit(f"def {uf.py}(G, _m, {', '.join(names)}):")
        with self.indented():
            self.emit("_r = False")
            if ret != VOID:
                self.emit(f"_rv = {self.zero(ret)}")
            for d, n in zip(dirs, names):
                if d == "out":
                    t = params[names.index(n)]
                    self.emit(f"{n} = {self.zero(t)}")
            self.block(f.body.body)
            results = (["_rv"] if ret != VOID else []) + out_names
            self.emit(f"return {results[0]}" if len(results) == 1 and ret != VOID and not out_names
                      else f"return ({', '.join(results)},)" if results else "return None")
        self.scopes.pop()
        self.fn = None

    def calls_discarding(self, node) -> bool:
        """True if ``node`` calls a user function that may discard."""
        return any(uf.discards for n in A.walk(node) if isinstance(n, A.Call) and isinstance(n.callee, str)
                   for uf in self.functions.get(n.callee, []))

    # ----- statements -----
    def exit_masks(self, jumps) -> list[str]:
        out = []
        if "return" in jumps:
            out.append("_r")
        if "discard" in jumps:
            out.append("G._discard")
        if "break" in jumps and self.loops:
            out.append(self.loops[-1].brk)
        if "continue" in jumps and self.loops:
            cnt = next((lp.cnt for lp in reversed(self.loops) if lp.cnt), None)
            if cnt:
                out.append(cnt)
        return out

    def block(self, stmts):
        for s in stmts:
            self.stmt(s)
            jumps = _jumps(s) | ({"discard"} if self.calls_discarding(s) else set())
            exits = self.exit_masks(jumps)
            if exits:
                self.emit(f"{self.mask} = _rt.andnot({self.mask}, {', '.join(exits)})")

    @contextlib.contextmanager
    def masked(self, mask_var):
        saved = self.mask, self.mask_scope
        self.counter += 1
        self.mask, self.mask_scope = mask_var, self.counter
        self.scopes.push()
        try:
            yield
        finally:
            self.scopes.pop()
            self.mask, self.mask_scope = saved

    def stmt(self, s):
        self.glsl_line = s.line
        if isinstance(s, A.Block):
            self.scopes.push()
            self.block(s.body)
            self.scopes.pop()
        elif isinstance(s, A.Decl):
            self.local_decl(s)
        elif isinstance(s, A.ExprStmt):
            if s.expr is not None:
                code, _ = self.expr(s.expr)
        elif isinstance(s, A.If):
            self.if_stmt(s)
        elif isinstance(s, (A.For, A.While)):
            self.loop(s)
        elif isinstance(s, A.Switch):
            self.switch(s)
        elif isinstance(s, A.Jump):
            self.jump(s)
        elif isinstance(s, A.Case):
            self.error("case label outside a switch", s)
        else:
            self.error("unexpected statement", s)

    def local_decl(self, d: A.Decl):
        spec = d.type
        if not self.declares_variables(d):
            return
        if "uniform" in spec.qualifiers or "in" in spec.qualifiers or "out" in spec.qualifiers:
            self.error("storage qualifiers are not allowed on local variables", d)
        for dec in d.declarators:
            t = self.resolve(spec, dec.dims)
            prior = self.scopes.declared_here(dec.name)
            if prior is not None and not (prior.implicit_size and t.element == prior.type.element):
                self.error(f"'{dec.name}' is already declared in this scope", dec)
            if dec.name.startswith("gl_"):
                self.error(f"identifier '{dec.name}' is reserved (names starting with 'gl_')", dec)
            if "const" in spec.qualifiers:
                self.const_decl(dec, t)
                continue
            implicit = False
            if dec.init is not None:
                code, it = self.expr(dec.init)
                if t.dims and t.dims[0] is None:
                    t = it
                code = self.coerce(code, it, t, dec.init, "initializer")
            else:
                implicit = bool(t.dims) and t.dims[0] is None
                if implicit:
                    t = self.sized_by_uses(t, dec, [self.fn.node.body])
                code = self.zero(t)
            py = self.local_name(dec.name)
            self.emit(f"{py} = {code}")
            self.scopes.declare(Variable(dec.name, t, py, "local", self.mask_scope,
                                         implicit_size=implicit))

    def condition(self, node) -> str:
        code, t = self.expr(node)
        if t != BOOL:
            self.error(f"a condition must be a scalar bool, got '{t}'", node)
        return code

    def if_stmt(self, s: A.If):
        c = self.condition(s.cond)
        then_mask = self.tmp("_m")
        self.emit(f"{then_mask} = _rt.land({self.mask}, {c})")
        if s.other is not None:
            else_mask = self.tmp("_m")
            self.emit(f"{else_mask} = _rt.land({self.mask}, _rt.lnot(_rt.cond({c})))")
        self.emit(f"if {then_mask} is not False:")
        with self.indented(), self.masked(then_mask):
            self.stmt(s.then)
            self.after_jumps(s.then)
            self.emit("pass")
        if s.other is not None:
            self.emit(f"if {else_mask} is not False:")
            with self.indented(), self.masked(else_mask):
                self.stmt(s.other)
                self.after_jumps(s.other)
                self.emit("pass")

    def after_jumps(self, s):
        """A single statement (not a block) that jumps narrows its own mask too."""
        if not isinstance(s, A.Block):
            exits = self.exit_masks(_jumps(s))
            if exits:
                self.emit(f"{self.mask} = _rt.andnot({self.mask}, {', '.join(exits)})")

    def loop(self, s):
        active, brk, cnt, it = self.tmp("_a"), self.tmp("_b"), self.tmp("_c"), self.tmp("_i")
        self.scopes.push()
        outer_scope = self.mask_scope
        if isinstance(s, A.For) and s.init is not None:
            self.stmt(s.init)
        self.emit(f"{active} = {self.mask}")
        self.emit(f"{it} = 0")
        self.emit("while True:")
        with self.indented():
            exits = ["_r"] + (["G._discard"] if self.discards else [])
            self.emit(f"{active} = _rt.andnot({active}, {', '.join(exits)})")
            self.emit(f"{it} += 1")
            self.emit(f"if {it} > _max_iterations:")
            self.emit(f"    raise RuntimeError('loop at line {s.line} ran over {_MAX_ITERATIONS} iterations')")
            cond = None if isinstance(s, A.For) and s.cond is None else s.cond
            with self.masked(active):
                self.mask_scope = outer_scope + 0.5      # the loop variable's scope differs
                if cond is not None and not (isinstance(s, A.While) and s.do):
                    c = self.loop_condition(cond)
                    self.emit(f"{active} = _rt.loop_mask(_rt.land({active}, {c}))")
            self.emit(f"if {active} is False:")
            self.emit("    break")
            body = self.tmp("_m")
            self.emit(f"{brk} = False")
            self.emit(f"{cnt} = False")
            self.emit(f"{body} = {active}")
            self.loops.append(_Loop(brk, cnt))
            with self.masked(body):
                self.stmt(s.body)
                self.after_jumps(s.body)
            self.loops.pop()
            self.emit(f"{active} = _rt.andnot({active}, {brk})")
            with self.masked(active):
                self.mask_scope = outer_scope + 0.5
                if isinstance(s, A.For) and s.step is not None:
                    self.expr(s.step)
                if isinstance(s, A.While) and s.do:
                    self.emit(f"{active} = _rt.andnot({active}, _r)")
                    c = self.loop_condition(cond)
                    self.emit(f"{active} = _rt.loop_mask(_rt.land({active}, {c}))")
                    self.emit(f"if {active} is False:")
                    self.emit("    break")
        self.scopes.pop()

    def loop_condition(self, cond) -> str:
        if isinstance(cond, A.Decl):        # while (bool b = ...)
            self.local_decl(cond)
            dec = cond.declarators[0]
            return self.scopes.lookup(dec.name).py
        return self.condition(cond)

    def switch(self, s: A.Switch):
        sel, t = self.expr(s.expr)
        if t not in (INT, UINT):
            self.error(f"switch needs an int or uint expression, got '{t}'", s.expr)
        sel_var, matched, brk, mask = self.tmp("_s"), self.tmp("_sm"), self.tmp("_b"), self.tmp("_m")
        self.emit(f"{sel_var} = {sel}")
        values = []
        for c in s.body:
            if isinstance(c, A.Case) and c.value is not None:
                v = self.fold(c.value)
                if v is None:
                    self.error("case label must be a constant integer expression", c)
                if v in values:
                    self.error(f"duplicate case label {v}", c)
                values.append(v)
        none_code = " & ".join(f"({sel_var} != {int(v)})" for v in values) or "True"
        self.emit(f"{matched} = False")
        self.emit(f"{brk} = False")
        self.emit(f"{mask} = False")
        self.loops.append(_Loop(brk, None))
        outer = self.mask
        with self.masked(mask):
            for c in s.body:
                if isinstance(c, A.Case):
                    hit = f"({sel_var} == {int(self.fold(c.value))})" if c.value is not None else none_code
                    self.emit(f"{matched} = _rt.lor({matched}, _rt.land({outer}, {hit}))")
                    exited = [brk] + self.exit_masks({"return", "discard", "continue"})
                    self.emit(f"{mask} = _rt.andnot({matched}, {', '.join(exited)})")
                    continue
                self.stmt(c)
                exits = self.exit_masks(_jumps(c) | ({"discard"} if self.calls_discarding(c) else set()))
                if exits:
                    self.emit(f"{mask} = _rt.andnot({mask}, {', '.join(exits)})")
        self.loops.pop()

    def jump(self, s: A.Jump):
        m = self.mask
        if s.kind == "return":
            if self.fn is None:
                self.error("return outside a function", s)
            if s.value is not None:
                if self.fn.ret == VOID:
                    self.error("a void function cannot return a value", s)
                code, t = self.expr(s.value)
                code = self.coerce(code, t, self.fn.ret, s.value, "return value")
                self.emit(f"_rv = _rt.merge({m}, {code}, _rv)")
            elif self.fn.ret != VOID:
                self.error(f"function '{self.fn.name}' must return a value", s)
            self.emit(f"_r = _rt.lor(_r, {m})")
        elif s.kind == "discard":
            if self.stage != "fragment":
                self.error("discard is only allowed in fragment shaders", s)
            self.emit(f"G._discard = _rt.lor(G._discard, {m})")
        elif s.kind in ("break", "continue"):
            if not self.loops:
                self.error(f"'{s.kind}' outside a loop", s)
            if s.kind == "break":
                self.emit(f"{self.loops[-1].brk} = _rt.lor({self.loops[-1].brk}, {m})")
            else:
                lp = next((lp for lp in reversed(self.loops) if lp.cnt), None)
                if lp is None:
                    self.error("'continue' outside a loop", s)
                self.emit(f"{lp.cnt} = _rt.lor({lp.cnt}, {m})")

    # ----- expressions: each returns (Python code, GType) -----
    def expr(self, e) -> tuple[str, GType]:
        method = getattr(self, "expr_" + type(e).__name__, None)
        if method is None:
            self.error("unexpected expression", e)
        return method(e)

    def expr_Literal(self, e):
        t = {"float": FLOAT, "int": INT, "uint": UINT, "bool": BOOL}[e.kind]
        value = np.array([[e.value]]).astype(t.dtype) if e.kind != "int" else \
            np.array([[e.value]], np.int64).astype(np.int32)
        return self.constant(value), t

    def expr_Ident(self, e):
        var = self.scopes.lookup(e.name)
        if var is None:
            if e.name in self.functions or e.name in BUILTINS:
                self.error(f"'{e.name}' is a function, not a variable", e)
            known = [n for s in self.scopes.stack for n in s.names if not n.startswith("gl_Max")]
            hint = difflib.get_close_matches(e.name, known, 1)
            self.error(f"undeclared identifier '{e.name}'" +
                       (f" (did you mean '{hint[0]}'?)" if hint else ""), e)
        if var.name.startswith("gl_") and var.storage != "const":
            self.builtins_used.add(var.name)
        return var.py, var.type

    def expr_Sequence(self, e):
        code, t = None, VOID
        for item in e.exprs:
            code, t = self.expr(item)
        return code, t

    def swizzle(self, name, t: GType, node) -> tuple:
        n = t.shape[0] if t.is_vector else 1
        for letters in _SWIZZLE_SETS:
            if all(ch in letters for ch in name):
                idx = tuple(letters.index(ch) for ch in name)
                break
        else:
            self.error(f"invalid swizzle '.{name}' (mixes component sets or unknown letters)", node)
        if len(idx) > 4 or max(idx) >= n:
            self.error(f"swizzle '.{name}' selects components a '{t}' does not have", node)
        return idx

    @staticmethod
    def component_code(code: str, idx: tuple) -> str:
        if len(idx) == 1:
            return f"{code}[:, {idx[0]}:{idx[0] + 1}]"
        if list(idx) == list(range(idx[0], idx[0] + len(idx))):
            return f"{code}[:, {idx[0]}:{idx[0] + len(idx)}]"
        return f"{code}[:, {list(idx)}]"

    def expr_Field(self, e):
        code, t = self.expr(e.base)
        if t.is_struct and not t.dims:
            for name, ft in t.fields:
                if name == e.name:
                    return f"{code}[{name!r}]", ft
            self.error(f"'{t}' has no member '{e.name}'", e)
        if (t.is_vector or t.is_scalar) and t.base != "void":
            if t.is_scalar and self.version < 420:
                self.error(f"cannot swizzle a scalar '{t}' before GLSL 4.20", e)
            idx = self.swizzle(e.name, t, e)
            return self.component_code(code, idx), vec(t.base, len(idx))
        self.error(f"'{t}' has no member or swizzle '.{e.name}'", e)

    def index_value(self, e) -> tuple[object, str]:
        """(constant int or None, code) of an array index."""
        code, t = self.expr(e.index)
        if t not in (INT, UINT):
            self.error(f"an index must be a scalar int or uint, got '{t}'", e.index)
        k = self.fold(e.index)
        return (int(k) if isinstance(k, (int, np.integer)) and not isinstance(k, bool) else None), code

    def checked_index(self, e, t: GType):
        """index_value() of ``e`` into a value of type ``t``, a constant one range-checked."""
        if not (t.dims or t.is_vector or t.is_matrix):
            self.error(f"'{t}' cannot be indexed", e)
        k, icode = self.index_value(e)
        size = t.dims[0] if t.dims else t.shape[0]
        if k is not None and size is not None and not 0 <= k < size:
            self.error(f"index {k} is out of range for '{t}' (size {size})", e.index)
        return k, icode

    def expr_Index(self, e):
        code, t = self.expr(e.base)
        k, icode = self.checked_index(e, t)
        et = t.element
        if k is None:
            if et.is_sampler:
                self.unsupported("indexing a sampler array with a non-constant index", e)
            return f"_rt.index({code}, {icode})", et
        if t.dims and (t.is_struct or t.is_sampler):
            return f"{code}[{k}]", et
        if t.is_vector:
            return f"{code}[:, {k}:{k + 1}]", et
        return f"{code}[:, {k}]", et

    def length_of(self, t: GType, node) -> int:
        """``.length()`` of a value of type ``t`` (§5.7): an array's size, a vector's
        components, a matrix's columns."""
        if t.dims:
            return t.dims[0]
        if t.is_vector or t.is_matrix:
            return t.shape[0]
        self.error(f"'.length()' needs an array, vector or matrix, got '{t}'", node)

    def expr_Length(self, e):
        _, t = self.expr(e.base)
        return self.constant(np.array([[self.length_of(t, e)]], np.int32)), INT

    # ----- operators -----
    def common_base(self, a, at, b, bt, node, op):
        if at.base == bt.base:
            return a, at, b, bt
        if converts(at.scalar, bt.scalar, self.version):
            return self.coerce(a, at, at.with_base(bt.base), node), at.with_base(bt.base), b, bt
        if converts(bt.scalar, at.scalar, self.version):
            return a, at, self.coerce(b, bt, bt.with_base(at.base), node), bt.with_base(at.base)
        self.error(f"operator '{op}' cannot combine '{at}' and '{bt}'", node)

    def binary(self, op, a, at, b, bt, node):
        bad = f"operator '{op}' cannot combine '{at}' and '{bt}'"
        if at.is_opaque_or_struct or bt.is_opaque_or_struct or at.dims or bt.dims:
            if op in ("==", "!=") and at == bt and not at.is_sampler:
                code = f"_rt.equal({a}, {b})"
                return (code if op == "==" else f"(~{code})"), BOOL
            self.error(bad, node)
        if op in ("&&", "||", "^^"):
            if at != BOOL or bt != BOOL:
                self.error(f"operator '{op}' needs scalar bool operands, got '{at}' and '{bt}'", node)
            return f"({a} {dict(zip(('&&', '||', '^^'), '&|^'))[op]} {b})", BOOL
        if at.base == "bool" or bt.base == "bool":
            if op in ("==", "!=") and at == bt:
                code = f"_rt.equal({a}, {b})"
                return (code if op == "==" else f"(~{code})"), BOOL
            self.error(bad, node)
        if op in ("<<", ">>"):            # the operands' base types may differ (§5.9)
            if at.base not in ("int", "uint") or bt.base not in ("int", "uint") or at.is_matrix \
                    or not (bt.is_scalar or bt.shape == at.shape):
                self.error(bad, node)
            return f"_rt.{'shift_left' if op == '<<' else 'shift_right'}({a}, {b})", at
        a, at, b, bt = self.common_base(a, at, b, bt, node, op)
        if op in ("==", "!="):
            if at != bt:
                self.error(bad, node)
            code = f"_rt.equal({a}, {b})"
            return (code if op == "==" else f"(~{code})"), BOOL
        if op in ("<", ">", "<=", ">="):
            if not (at.is_scalar and bt.is_scalar):
                self.error(f"operator '{op}' needs scalar operands, got '{at}' and '{bt}' "
                           f"(use lessThan() and friends for vectors)", node)
            return f"({a} {op} {b})", BOOL
        integer = at.base in ("int", "uint")
        if op in ("%", "<<", ">>", "&", "|", "^") and not integer:
            self.error(f"operator '{op}' needs integer operands, got '{at}' and '{bt}'", node)
        # result shape (§5.9)
        if at.is_matrix or bt.is_matrix:
            if op == "*" and at.is_matrix and bt.is_matrix:
                if at.shape[0] != bt.shape[1]:
                    self.error(bad, node)
                return f"{self.builtin_function('mul', node)}({a}, {b}, kind='mat*mat')", GType(at.base, (bt.shape[0], at.shape[1]))
            if op == "*" and at.is_matrix and bt.is_vector:
                if bt.shape[0] != at.shape[0]:
                    self.error(bad, node)
                return f"{self.builtin_function('mul', node)}({a}, {b}, kind='mat*vec')", vec(at.base, at.shape[1])
            if op == "*" and at.is_vector and bt.is_matrix:
                if at.shape[0] != bt.shape[1]:
                    self.error(bad, node)
                return f"{self.builtin_function('mul', node)}({a}, {b}, kind='vec*mat')", vec(at.base, bt.shape[0])
            if at.is_scalar:
                a, t = f"_rt.scalar_to_matrix({a})", bt
            elif bt.is_scalar:
                b, t = f"_rt.scalar_to_matrix({b})", at
            elif at == bt and op in "+-/":
                t = at
            else:
                self.error(bad, node)
        elif at.is_scalar or bt.is_scalar or at == bt:
            t = bt if at.is_scalar else at
        else:
            self.error(bad, node)
        if integer and op == "/":
            return f"_rt.idiv({a}, {b})", t
        if op == "%":
            return f"_rt.imod({a}, {b})", t
        return f"({a} {op} {b})", t

    def expr_Binary(self, e):
        if e.op in ("&&", "||") and _effects(e.right):
            a, at = self.expr(e.left)
            if at != BOOL:
                self.error(f"operator '{e.op}' needs scalar bool operands, got '{at}'", e.left)
            out, m = self.tmp(), self.tmp("_m")
            self.emit(f"{out} = {a}")
            test = f"_rt.cond({out})" if e.op == "&&" else f"_rt.lnot(_rt.cond({out}))"
            self.emit(f"{m} = _rt.land({self.mask}, {test})")
            self.emit(f"if {m} is not False:")
            with self.indented(), self.masked(m):
                b, bt = self.expr(e.right)
                if bt != BOOL:
                    self.error(f"operator '{e.op}' needs scalar bool operands, got '{bt}'", e.right)
                self.emit(f"{out} = _rt.merge({m}, {b}, {out})")
            return out, BOOL
        a, at = self.expr(e.left)
        b, bt = self.expr(e.right)
        return self.binary(e.op, a, at, b, bt, e)

    def expr_Unary(self, e):
        if e.op in ("++", "--"):
            code, t = self.expr(e.operand)
            new = self.step(code, t, e.op, e)
            self.store(e.operand, new, t, e)
            return self.expr(e.operand)
        code, t = self.expr(e.operand)
        if e.op == "!":
            if t != BOOL:
                self.error(f"operator '!' needs a scalar bool, got '{t}'", e)
            return f"(~{code})", t
        if e.op == "~":
            if t.base not in ("int", "uint") or t.is_matrix:
                self.error(f"operator '~' needs an integer operand, got '{t}'", e)
            return f"(~{code})", t
        if not t.is_numeric:
            self.error(f"operator '{e.op}' needs a numeric operand, got '{t}'", e)
        return (f"(-{code})" if e.op == "-" else code), t

    def step(self, code, t, op, node):
        if not t.is_numeric:
            self.error(f"operator '{op}' needs a numeric operand, got '{t}'", node)
        one = self.constant(np.ones((1,) + ((1,) * len(t.shape) if t.shape else (1,)), t.dtype))
        return f"({code} {'+' if op == '++' else '-'} {one})"

    def expr_Postfix(self, e):
        code, t = self.expr(e.operand)
        old = self.tmp()
        self.emit(f"{old} = {code}")
        self.store(e.operand, self.step(old, t, e.op, e), t, e)
        return old, t

    def expr_Assign(self, e):
        value, vt = self.expr(e.value)
        if e.op != "=":
            cur, ct = self.expr(e.target)
            value, vt = self.binary(e.op[:-1], cur, ct, value, vt, e)
        tmp = self.tmp()
        self.emit(f"{tmp} = {value}")
        t = self.store(e.target, tmp, vt, e)
        return self.coerce(tmp, vt, t, e), t

    def expr_Ternary(self, e):
        c = self.condition(e.cond)
        if not (_effects(e.then) or _effects(e.other)):
            a, at = self.expr(e.then)
            b, bt = self.expr(e.other)
            a, at, b, bt = self.unify(a, at, b, bt, e)
            return f"_rt.merge(_rt.cond({c}), {a}, {b})", at
        # evaluate each side only where it is selected
        out = self.tmp()
        results = []
        for side, test in ((e.then, f"_rt.cond({c})"), (e.other, f"_rt.lnot(_rt.cond({c}))")):
            m = self.tmp("_m")
            self.emit(f"{m} = _rt.land({self.mask}, {test})")
            lines, self.lines = self.lines, []
            with self.indented(), self.masked(m):
                code, t = self.expr(side)
                results.append((m, code, t, self.lines))
            self.lines = lines
        (m1, a, at, l1), (m2, b, bt, l2) = results
        if at != bt:
            self.error(f"the two sides of '?:' have types '{at}' and '{bt}'", e)
        self.emit(f"{out} = {self.zero(at)}")
        for m, code, lines in ((m1, a, l1), (m2, b, l2)):
            self.emit(f"if {m} is not False:")
            self.lines.extend(lines)
            self.emit(f"    {out} = _rt.merge({m}, {code}, {out})")
        return out, at

    def unify(self, a, at, b, bt, node):
        if at == bt:
            return a, at, b, bt
        if converts(bt, at, self.version):
            return a, at, self.coerce(b, bt, at, node), at
        if converts(at, bt, self.version):
            return self.coerce(a, at, bt, node), bt, b, bt
        self.error(f"the two sides of '?:' have types '{at}' and '{bt}'", node)

    # ----- l-values -----
    def lvalue(self, e):
        """(root Variable, path code, type) of an assignable expression."""
        if isinstance(e, A.Ident):
            var = self.scopes.lookup(e.name)
            if var is None:
                self.expr_Ident(e)
            if var.storage in ("uniform", "const", "in"):
                self.error(f"cannot assign to '{e.name}' ({'a ' + var.storage if var.storage != 'in' else 'a shader input'})", e)
            if var.name.startswith("gl_"):
                self.builtins_used.add(var.name)
            return var, [], var.type
        if isinstance(e, A.Field):
            var, path, t = self.lvalue(e.base)
            if t.is_struct and not t.dims:
                for name, ft in t.fields:
                    if name == e.name:
                        return var, path + [f"('f', {name!r})"], ft
                self.error(f"'{t}' has no member '{e.name}'", e)
            idx = self.swizzle(e.name, t, e)
            if len(set(idx)) != len(idx):
                self.error(f"swizzle '.{e.name}' repeats a component and cannot be assigned to", e)
            return var, path + [f"('s', {idx})"], vec(t.base, len(idx))
        if isinstance(e, A.Index):
            var, path, t = self.lvalue(e.base)
            k, icode = self.checked_index(e, t)
            key = str(k) if k is not None else icode
            if k is None:
                tmp = self.tmp()
                self.emit(f"{tmp} = {icode}")
                key = tmp
            return var, path + [f"('i', {key})"], t.element
        self.error("this expression cannot be assigned to", e)

    def store(self, target, value, vt, node, place=None):
        var, path, t = place or self.lvalue(target)
        value = self.coerce(value, vt, t, node)
        merge = var.mask_scope != self.mask_scope
        mask = self.mask if merge else "True"
        if not path:
            code = f"_rt.merge({mask}, {value}, {var.py})" if merge else value
        else:
            code = f"_rt.store({var.py}, [{', '.join(path)}], {value}, {mask})"
        self.emit(f"{var.py} = {code}")
        return t

    # ----- calls -----
    def expr_Call(self, e):
        if e.callee is None:
            self.unsupported("initializer lists '{...}'", e)
        if isinstance(e.callee, A.TypeSpec):
            return self.construct(e)
        args = [self.expr(a) for a in e.args]
        if e.callee in BUILTINS and e.callee not in self.unit_functions[self.unit]:
            return self.call_builtin(e, args)
        if e.callee in self.functions:
            return self.call_user(e, args)
        if re.match(r"(shadow[12]D|texture(1D|3D|2DRect|Shadow)|textureQuery|textureGather|"
                    r"texelFetchOffset|texture\w*Offset|textureProjGrad|textureProjLod|imageLoad)", e.callee):
            self.unsupported(f"built-in function {e.callee}()", e)
        hint = difflib.get_close_matches(e.callee, list(self.functions) + list(BUILTINS), 1)
        self.error(f"no function named '{e.callee}'" + (f" (did you mean '{hint[0]}'?)" if hint else ""), e)

    def overload(self, e, candidates, types, describe):
        exact = [c for c in candidates if c.params == tuple(types)]
        if exact:
            return exact[0]

        def fits(c):
            dirs = c.directions
            return len(c.params) == len(types) and all(
                (d == "in" or converts(p, a, self.version)) and (d == "out" or converts(a, p, self.version))
                for a, p, d in zip(types, c.params, dirs))
        ok = [c for c in candidates if fits(c)]
        if len(ok) >= 1:
            # prefer the overload needing the fewest conversions (§6.1)
            ok.sort(key=lambda c: sum(a != p for a, p in zip(types, c.params)))
            return ok[0]
        shown = "\n  ".join(describe(c) for c in candidates[:12])
        self.error(f"no matching overload for {e.callee}({', '.join(map(str, types))}); "
                   f"candidates are:\n  {shown}", e)

    def call_user(self, e, args):
        types = [t for _, t in args]
        uf = self.overload(e, self.functions[e.callee], types,
                           lambda c: f"{c.ret} {c.name}({', '.join(map(str, c.params))})")
        codes = [self.coerce(c, t, p, a, "argument") if d != "out" else self.zero(p)
                 for (c, t), p, d, a in zip(args, uf.params, uf.directions, e.args)]
        # out arguments: the l-value is located before the call, written after (§6.1.1)
        outs = [(a, p, self.lvalue(a)) for a, p, d in zip(e.args, uf.params, uf.directions) if d != "in"]
        call = f"{uf.py}(G, {self.mask}, {', '.join(codes)})"
        if not outs:
            if uf.ret == VOID:
                self.emit(call)
                return "None", VOID
            tmp = self.tmp()
            self.emit(f"{tmp} = {call}")
            return tmp, uf.ret
        tmp = self.tmp()
        self.emit(f"{tmp} = {call}")
        first = 1 if uf.ret != VOID else 0
        for k, (a, p, place) in enumerate(outs):
            self.store(a, f"{tmp}[{first + k}]", p, a, place)
        return (f"{tmp}[0]", uf.ret) if uf.ret != VOID else ("None", VOID)

    def builtin_function(self, name, node):
        py = _PYTHON_NAMES.get(name, name)
        fn = getattr(_glsl, py, None)
        if fn is None:
            self.unsupported(f"built-in function {name}()", node)
        key = f"_b_{py}"
        self.namespace[key] = fn
        return key

    def call_builtin(self, e, args):
        name = e.callee
        types = [t for _, t in args]
        if name in _TEXTURE or name in ("textureSize", "textureQueryLevels", "textureQueryLod"):
            return self.call_texture(e, args)
        sig = self.overload(e, BUILTINS[name], types, repr)
        codes = [self.coerce(c, t, p, a, "argument") if not o else c
                 for (c, t), p, o, a in zip(args, sig.params, sig.outs, e.args)]
        ins = [c for c, o in zip(codes, sig.outs) if not o]
        if name in _DERIVATIVES:
            if self.stage != "fragment":
                self.error(f"{name}() is only available in fragment shaders", e)
            self.builtin_function(name, e)
            return f"_rt.derivative({name!r}, {ins[0]}, G._n)", sig.ret
        if name.startswith("noise"):
            return self.zero(sig.ret), sig.ret
        if name == "ftransform":
            if self.stage != "vertex":
                self.error("ftransform() is only available in vertex shaders", e)
            self.builtins_used.update(("gl_ModelViewProjectionMatrix", "gl_Vertex"))
            mul = self.builtin_function("mul", e)
            return f"{mul}(G.gl_ModelViewProjectionMatrix, G.gl_Vertex, kind='mat*vec')", sig.ret
        fn = self.builtin_function(name, e)
        call = f"{fn}({', '.join(ins)})"
        if not any(sig.outs):
            return self.typed(call, sig.ret), sig.ret
        tmp = self.tmp()
        self.emit(f"{tmp} = {call}")
        results = [(f"{tmp}[{k}]", t) for k, (t, o) in enumerate(
            [(sig.ret, False)] * (sig.ret != VOID) + [(p, True) for p, o in zip(sig.params, sig.outs) if o])]
        k = 1 if sig.ret != VOID else 0
        for a, p, o in zip(e.args, sig.params, sig.outs):
            if o:
                self.store(a, self.typed(results[k][0], p), p, a)
                k += 1
        return (self.typed(results[0][0], sig.ret), sig.ret) if sig.ret != VOID else ("None", VOID)

    @staticmethod
    def typed(code, t: GType) -> str:
        """A builtin's result in GLSL's dtype for ``t`` (int and bool results keep theirs)."""
        if t == VOID or t.base == "float":
            return code
        return f"_rt.convert({code}, np.{np.dtype(t.dtype).name})"

    def call_texture(self, e, args):
        name = e.callee
        if not args or not args[0][1].is_sampler:
            self.error(f"{name}() needs a sampler as its first argument", e)
        st = args[0][1]
        wants = _COORDINATES.get(st.name[1:] if st.name[0] in "iu" else st.name)
        if wants is None:
            self.unsupported(f"texture lookups on {st.name}", e)
        types = [t for _, t in args]
        if name in ("texture", "textureLod", "textureGrad") and len(types) > 1 and str(types[1]) != wants:
            self.error(f"{name}({st.name}, ...) takes a {wants} coordinate, got '{types[1]}'", e.args[1])
        sig = self.overload(e, BUILTINS[name], types, repr)
        codes = [self.coerce(c, t, p, a, "argument") for (c, t), p, a in zip(args, sig.params, e.args)]
        if name == "textureSize":           # a 1D texture's is its width (a 2D texture one texel high)
            width = "[:, 0:1]" if st.name.startswith("sampler1D") else ""
            return f"_rt.texture_size({codes[0]}, {codes[1]}){width}", sig.ret
        if name == "textureQueryLevels":
            return f"_rt.texture_levels({codes[0]})", sig.ret
        if name == "textureQueryLod":
            if self.stage != "fragment":
                self.error("textureQueryLod() is only available in fragment shaders", e)
            return f"_rt.texture_query_lod({self.mask}, G._n, {codes[0]}, {codes[1]})", sig.ret
        lookup, projective, offset = _TEXTURE[name]
        coords, extra, keywords = codes[1], codes[2:], ""
        if st.name == "sampler1D" and lookup == "texelFetch":       # texel (i, 0) of the 2D texture
            coords = f"_rt.vector(np.int32, 2, {coords}, {self.constant(np.int32([[0]]))})"
        elif st.name.startswith("sampler1D"):     # a 1D texture is 2D one texel high: (s, 0.5)
            half = self.constant(np.float32([[0.5]]))
            n = sig.params[1].size
            if projective:
                q = f"{coords}[:, {n - 1}:{n}]"
                coords = f"({coords} / {q})"
            s_, ref = (coords, None) if n == 1 else (f"{coords}[:, 0:1]", f"{coords}[:, 2:3]")
            coords = f"_rt.vector(np.float32, {2 if ref is None else 3}, {s_}, {half}{', ' + ref if ref else ''})"
            projective = False
        if offset:                          # a constant expression (§8.9.2): a Python tuple
            k = next(i for i in range(2, len(sig.params)) if sig.params[i].base == "int" and sig.params[i].shape)
            size = sig.params[k].size
            value = [self.fold(c) for c in getattr(e.args[k], "args", [])]
            if len(value) != size or any(not isinstance(v, int) for v in value):
                self.error(f"the offset of {name}() must be a constant ivec{size} expression", e.args[k])
            keywords += f", offset={tuple(value)}"
            extra = extra[:k - 2] + extra[k - 1:]
        if st.name.endswith("Shadow") and lookup.startswith("textureGather"):    # refZ: the third argument
            return (f"_rt.texture({self.mask}, G._n, {lookup!r}, {codes[0]}, {coords}, (){keywords}, "
                    f"comp={extra[0]})"), sig.ret
        if st.name.endswith("Shadow"):     # depth comparison (§8.9.2); shadow*D* give a vec4
            if projective:
                coords = f"({coords}[:, 0:3] / {coords}[:, 3:4])"
            if lookup.startswith("textureGrad"):
                keywords += f", grads=({extra[0]}, {extra[1]})"
            elif extra:
                keywords += f", {'lod' if lookup.startswith('textureLod') else 'bias'}={extra[0]}"
            return (f"_rt.shadow({self.mask}, G._n, {codes[0]}, {coords}{keywords}, "
                    f"legacy={name.startswith('shadow')})"), sig.ret
        if projective:                      # divide by the last component (§8.9.2)
            w, q = _PROJECTED.get(st.name[1:] if st.name[0] in "iu" else st.name, 2), sig.params[1].size - 1
            coords = f"({coords}[:, 0:{w}] / {coords}[:, {q}:{q + 1}])"
        if lookup in ("textureGather", "textureGatherOffset") and extra:     # a constant comp (§8.9.4)
            comp = self.fold(e.args[-1])
            if isinstance(comp, bool) or not isinstance(comp, int) or not 0 <= comp <= 3:
                self.error(f"the comp argument of {name}() must be a constant int 0..3", e.args[-1])
            keywords += f", comp={comp}"
            extra = []
        if lookup in ("texture", "textureOffset") and extra:
            keywords += f", bias={extra.pop()}"
        return (f"_rt.texture({self.mask}, G._n, {lookup!r}, {codes[0]}, {coords}, "
                f"({''.join(x + ', ' for x in extra)}){keywords})"), sig.ret

    def construct(self, e):
        t = self.resolve(e.callee)
        args = [self.expr(a) for a in e.args]
        if t.dims:
            et = t.element
            if t.dims[0] is not None and len(args) != t.dims[0]:
                self.error(f"array constructor '{t}' needs {t.dims[0]} arguments, got {len(args)}", e)
            if t.dims[0] is None:
                t = et.array_of(len(args))
            codes = [self.coerce(c, at, et, a, "array element") for (c, at), a in zip(args, e.args)]
            return f"_rt.array({', '.join(codes)})", t
        if t.is_struct:
            if len(args) != len(t.fields):
                self.error(f"constructor of struct '{t.name}' needs {len(t.fields)} arguments, got {len(args)}", e)
            items = [f"{f!r}: {self.coerce(c, at, ft, a, 'member ' + f)}"
                     for (f, ft), (c, at), a in zip(t.fields, args, e.args)]
            return "{" + ", ".join(items) + "}", t
        if t.is_sampler or t == VOID:
            self.error(f"'{t}' has no constructor", e)
        if not args:
            self.error(f"constructor '{t}' needs arguments", e)
        for (c, at), a in zip(args, e.args):
            if at.is_opaque_or_struct or at.dims or at == VOID:
                self.error(f"cannot construct '{t}' from '{at}'", a)
        need = t.size
        if t.is_matrix and len(args) == 1 and (args[0][1].is_matrix or args[0][1].is_scalar):
            return f"_rt.matrix({t.shape[0]}, {t.shape[1]}, {args[0][0]})", t
        have = 0
        for k, ((c, at), a) in enumerate(zip(args, e.args)):
            if have >= need and not (len(args) == 1):
                self.error(f"too many arguments to constructor '{t}'", a)
            have += at.size
        if len(args) == 1 and args[0][1].is_scalar:
            have = need
        if have < need:
            self.error(f"not enough components for constructor '{t}': {need} needed, {have} given", e)
        if t.is_matrix and any(at.is_matrix for _, at in args):
            self.error("a matrix constructor from a matrix takes exactly one argument", e)
        codes = ", ".join(c for c, _ in args)
        if t.is_matrix:
            return f"_rt.matrix({t.shape[0]}, {t.shape[1]}, {codes})", t
        return f"_rt.vector(np.{np.dtype(t.dtype).name}, {t.size}, {codes})", t
