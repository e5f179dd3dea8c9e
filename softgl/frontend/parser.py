"""A recursive-descent parser for GLSL 4.60 (grammar of §9), from preprocessed tokens.

Expressions use precedence climbing over the operator table of §5.1. Declarations and
expression statements are told apart as the grammar does: a statement that starts with a
qualifier, or with a type name not followed by ``(`` (a constructor), declares.
"""
from __future__ import annotations

from . import ast as A
from .errors import GLSLError
from .lexer import Token

_SCALARS = ("float", "int", "uint", "bool", "double")
_VECTORS = tuple(f"{p}vec{n}" for p in ("", "i", "u", "b", "d") for n in (2, 3, 4))
_MATRICES = tuple(f"{p}mat{c}" for p in ("", "d") for c in (2, 3, 4)) + tuple(
    f"{p}mat{c}x{r}" for p in ("", "d") for c in (2, 3, 4) for r in (2, 3, 4))
_SAMPLER_SHAPES = ("1D", "2D", "3D", "Cube", "2DRect", "1DArray", "2DArray", "CubeArray",
                   "Buffer", "2DMS", "2DMSArray")
SAMPLERS = tuple(f"{p}sampler{s}" for p in ("", "i", "u") for s in _SAMPLER_SHAPES) + (
    "sampler1DShadow", "sampler2DShadow", "samplerCubeShadow", "sampler2DRectShadow",
    "sampler1DArrayShadow", "sampler2DArrayShadow", "samplerCubeArrayShadow")
TYPE_NAMES = frozenset(("void",) + _SCALARS + _VECTORS + _MATRICES + SAMPLERS)
#: Struct types that compatibility-profile shaders may name (GLSL 1.20 §7.5).
BUILTIN_STRUCTS = ("gl_DepthRangeParameters", "gl_PointParameters", "gl_MaterialParameters",
                   "gl_LightSourceParameters", "gl_LightModelParameters",
                   "gl_LightModelProducts", "gl_LightProducts", "gl_FogParameters")


def type_names(version: int) -> frozenset:
    """The type keywords of GLSL ``version``: later versions reserve more (§3.6)."""
    names = set(TYPE_NAMES)
    if version < 120:
        names -= {m for m in _MATRICES if "x" in m}
    if version < 130:
        names -= {n for n in names if n.startswith(("u", "isampler")) or "Array" in n
                  or n in ("samplerCubeShadow", "samplerBuffer", "sampler2DRect")}
    if version < 400:
        names -= {n for n in names if n.startswith("d") or "CubeArray" in n}
    return frozenset(names)

_STORAGE = {"const", "in", "out", "inout", "attribute", "varying", "uniform", "buffer",
            "shared", "centroid", "sample", "patch", "flat", "smooth", "noperspective",
            "invariant", "precise", "highp", "mediump", "lowp", "coherent", "volatile",
            "restrict", "readonly", "writeonly"}

_BINARY = [("||",), ("^^",), ("&&",), ("|",), ("^",), ("&",), ("==", "!="),
           ("<", ">", "<=", ">="), ("<<", ">>"), ("+", "-"), ("*", "/", "%")]
_PRECEDENCE = {op: i for i, ops in enumerate(_BINARY) for op in ops}
_ASSIGN = {"=", "+=", "-=", "*=", "/=", "%=", "<<=", ">>=", "&=", "|=", "^="}


class Parser:
    def __init__(self, tokens: list[Token], version: int = 460):
        self.toks, self.i = tokens, 0
        self.types = type_names(version)
        self.structs: set[str] = set(BUILTIN_STRUCTS)

    # ----- token helpers -----
    @property
    def tok(self) -> Token:
        return self.toks[self.i]

    def peek(self, k=1) -> Token:
        return self.toks[min(self.i + k, len(self.toks) - 1)]

    def next(self) -> Token:
        t = self.toks[self.i]
        self.i = min(self.i + 1, len(self.toks) - 1)
        return t

    def error(self, msg, t: Token | None = None):
        t = t or self.tok
        raise GLSLError(msg, t.line, t.col)

    def at(self, text) -> bool:
        return self.tok.text == text and self.tok.kind in ("op", "id")

    def accept(self, text) -> bool:
        if self.at(text):
            self.next()
            return True
        return False

    def expect(self, text) -> Token:
        if not self.at(text):
            got = "end of input" if self.tok.kind == "eof" else f"'{self.tok.text}'"
            self.error(f"syntax error: expected '{text}', got {got}")
        return self.next()

    def ident(self) -> Token:
        if self.tok.kind != "id" or self.is_type_name(self.tok.text):
            got = "end of input" if self.tok.kind == "eof" else f"'{self.tok.text}'"
            self.error(f"syntax error: expected an identifier, got {got}")
        return self.next()

    def is_type_name(self, text) -> bool:
        return text in self.types or text in self.structs

    # ----- types -----
    def starts_declaration(self) -> bool:
        t = self.tok
        if t.kind != "id":
            return False
        if t.text in _STORAGE or t.text in ("layout", "struct", "precision"):
            return True
        if not self.is_type_name(t.text):
            return False
        k = 1
        if self.peek(k).text == "[":                   # float[2] a  vs  float[2](...)
            depth = 0
            while True:
                tk = self.peek(k)
                if tk.kind == "eof":
                    return False
                depth += {"[": 1, "]": -1}.get(tk.text, 0) if tk.kind == "op" else 0
                k += 1
                if depth == 0 and self.peek(k).text != "[":
                    break
        return self.peek(k).text != "(" and self.peek(k).text != "."

    def qualifiers(self) -> tuple[tuple, dict]:
        quals, layout = [], {}
        while self.tok.kind == "id" and (self.tok.text in _STORAGE or self.tok.text == "layout"):
            if self.accept("layout"):
                self.expect("(")
                while True:
                    key = self.next().text
                    layout[key] = self.next().value if self.accept("=") else True
                    if not self.accept(","):
                        break
                self.expect(")")
            else:
                quals.append(self.next().text)
        return tuple(quals), layout

    def type_spec(self, quals=(), layout=None) -> A.TypeSpec:
        t = self.tok
        if self.at("struct"):
            s = self.struct_def()
            spec = A.TypeSpec(t.line, t.col, s.name, quals, [], s, layout or {})
        else:
            if t.kind != "id" or not self.is_type_name(t.text):
                self.error(f"syntax error: expected a type, got '{t.text}'" if t.kind != "eof"
                           else "syntax error: unexpected end of input")
            self.next()
            spec = A.TypeSpec(t.line, t.col, t.text, quals, [], None, layout or {})
        spec.dims = self.array_dims()
        return spec

    def array_dims(self) -> list:
        dims = []
        while self.accept("["):
            dims.append(None if self.at("]") else self.conditional())
            self.expect("]")
        return dims

    def struct_def(self) -> A.StructDef:
        t = self.expect("struct")
        name = self.ident().text if self.tok.kind == "id" and not self.at("{") else f"struct@{t.line}:{t.col}"
        self.structs.add(name)
        members = self.members()
        if not members:
            self.error(f"struct '{name}' has no members", t)
        return A.StructDef(t.line, t.col, name, members)

    def members(self) -> list:
        """``{ type name[dims], ...; ... }`` of a struct or an interface block."""
        self.expect("{")
        members = []
        while not self.accept("}"):
            quals, layout = self.qualifiers()
            spec = self.type_spec(quals, layout)
            while True:
                n = self.ident()
                members.append((spec, n.text, self.array_dims(), n))
                if not self.accept(","):
                    break
            self.expect(";")
        return members

    # ----- expressions -----
    def expression(self) -> A.Expr:
        t = self.tok
        e = self.assignment()
        if self.at(","):
            items = [e]
            while self.accept(","):
                items.append(self.assignment())
            return A.Sequence(t.line, t.col, items)
        return e

    def assignment(self) -> A.Expr:
        t = self.tok
        left = self.conditional()
        if self.tok.kind == "op" and self.tok.text in _ASSIGN:
            op = self.next().text
            return A.Assign(t.line, t.col, op, left, self.assignment())
        return left

    def conditional(self) -> A.Expr:
        t = self.tok
        c = self.binary(0)
        if self.accept("?"):
            a = self.expression()
            self.expect(":")
            b = self.assignment()
            return A.Ternary(t.line, t.col, c, a, b)
        return c

    def binary(self, level: int) -> A.Expr:
        if level == len(_BINARY):
            return self.unary()
        left = self.binary(level + 1)
        while self.tok.kind == "op" and _PRECEDENCE.get(self.tok.text) == level:
            op = self.next()
            left = A.Binary(op.line, op.col, op.text, left, self.binary(level + 1))
        return left

    def unary(self) -> A.Expr:
        t = self.tok
        if t.kind == "op" and t.text in ("-", "+", "!", "~", "++", "--"):
            self.next()
            return A.Unary(t.line, t.col, t.text, self.unary())
        return self.postfix(self.primary())

    def postfix(self, e: A.Expr) -> A.Expr:
        while True:
            t = self.tok
            if self.accept("["):
                e = A.Index(t.line, t.col, e, self.expression())
                self.expect("]")
            elif self.accept("."):
                name = self.next()
                if name.kind != "id":
                    self.error("syntax error: expected a field name after '.'", name)
                if self.at("(") and name.text == "length":
                    self.next()
                    self.expect(")")
                    e = A.Length(t.line, t.col, e)
                else:
                    e = A.Field(name.line, name.col, e, name.text)
            elif t.kind == "op" and t.text in ("++", "--"):
                self.next()
                e = A.Postfix(t.line, t.col, t.text, e)
            else:
                return e

    def primary(self) -> A.Expr:
        t = self.tok
        if t.kind in ("int", "uint", "float"):
            self.next()
            return A.Literal(t.line, t.col, t.kind, t.value)
        if t.kind == "id" and t.text in ("true", "false"):
            self.next()
            return A.Literal(t.line, t.col, "bool", t.text == "true")
        if self.accept("("):
            e = self.expression()
            self.expect(")")
            return e
        if t.kind == "id" and self.is_type_name(t.text):
            spec = self.type_spec()
            return A.Call(t.line, t.col, spec, self.call_args())
        if t.kind == "id":
            self.next()
            if self.at("("):
                return A.Call(t.line, t.col, t.text, self.call_args())
            return A.Ident(t.line, t.col, t.text)
        got = "end of input" if t.kind == "eof" else f"'{t.text}'"
        self.error(f"syntax error: unexpected {got}")

    def call_args(self) -> list:
        self.expect("(")
        args = []
        if self.accept(")"):
            return args
        if self.at("void") and self.peek().text == ")":
            self.next()
            self.next()
            return args
        while True:
            args.append(self.assignment())
            if self.accept(")"):
                return args
            self.expect(",")

    # ----- statements -----
    def statement(self) -> A.Stmt:
        t = self.tok
        if self.at("{"):
            return self.block()
        if self.at(";"):
            self.next()
            return A.ExprStmt(t.line, t.col, None)
        if self.accept("if"):
            self.expect("(")
            c = self.expression()
            self.expect(")")
            then = self.statement()
            other = self.statement() if self.accept("else") else None
            return A.If(t.line, t.col, c, then, other)
        if self.accept("for"):
            self.expect("(")
            init = None if self.accept(";") else self.simple_statement()
            cond = None if self.at(";") else self.condition()
            self.expect(";")
            step = None if self.at(")") else self.expression()
            self.expect(")")
            return A.For(t.line, t.col, init, cond, step, self.statement())
        if self.accept("while"):
            self.expect("(")
            c = self.condition()
            self.expect(")")
            return A.While(t.line, t.col, c, self.statement())
        if self.accept("do"):
            body = self.statement()
            self.expect("while")
            self.expect("(")
            c = self.expression()
            self.expect(")")
            self.expect(";")
            return A.While(t.line, t.col, c, body, do=True)
        if self.accept("switch"):
            self.expect("(")
            e = self.expression()
            self.expect(")")
            self.expect("{")
            body = []
            while not self.accept("}"):
                c = self.tok
                if self.accept("case"):
                    v = self.expression()
                    self.expect(":")
                    body.append(A.Case(c.line, c.col, v))
                elif self.accept("default"):
                    self.expect(":")
                    body.append(A.Case(c.line, c.col, None))
                else:
                    body.append(self.statement())
            return A.Switch(t.line, t.col, e, body)
        if t.text in ("break", "continue", "discard") and t.kind == "id":
            self.next()
            self.expect(";")
            return A.Jump(t.line, t.col, t.text)
        if self.accept("return"):
            value = None if self.at(";") else self.expression()
            self.expect(";")
            return A.Jump(t.line, t.col, "return", value)
        return self.simple_statement()

    def condition(self) -> A.Expr:
        """A loop condition: an expression, or ``type name = init`` (§6.3)."""
        if self.starts_declaration():
            d = self.declaration()
            return d
        return self.expression()

    def simple_statement(self) -> A.Stmt:
        t = self.tok
        if self.starts_declaration():
            d = self.declaration()
            self.expect(";")
            return d
        e = self.expression()
        self.expect(";")
        return A.ExprStmt(t.line, t.col, e)

    def block(self) -> A.Block:
        t = self.expect("{")
        body = []
        while not self.accept("}"):
            if self.tok.kind == "eof":
                self.error("syntax error: missing '}'")
            body.append(self.statement())
        return A.Block(t.line, t.col, body)

    def declaration(self) -> A.Decl:
        t = self.tok
        if self.accept("precision"):
            self.next()
            self.type_spec()
            return A.Decl(t.line, t.col, A.TypeSpec(t.line, t.col, "precision"), [])
        quals, layout = self.qualifiers()
        if self.at(";") or self.at(","):         # 'invariant gl_Position;'-style redeclaration
            return A.Decl(t.line, t.col, A.TypeSpec(t.line, t.col, "qualifier", quals), [])
        if not self.is_type_name(self.tok.text) and not self.at("struct") and quals:
            if self.peek().text == "{":
                return self.interface_block(t, quals)
            if self.peek().text in (";", ","):     # invariant gl_Position;
                while True:
                    self.ident()
                    if not self.accept(","):
                        break
                return A.Decl(t.line, t.col, A.TypeSpec(t.line, t.col, "qualifier", quals), [])
        spec = self.type_spec(quals, layout)
        return A.Decl(t.line, t.col, spec, [] if self.at(";") else self.declarators())

    def declarators(self) -> list:
        """``name[dims] = init, ...`` after a declaration's type."""
        decls = []
        while True:
            n = self.ident()
            dims = self.array_dims()
            init = self.initializer() if self.accept("=") else None
            decls.append(A.Declarator(n.line, n.col, n.text, dims, init))
            if not self.accept(","):
                return decls

    def initializer(self) -> A.Expr:
        t = self.tok
        if self.accept("{"):                      # initializer list (GLSL 4.20, §4.1.11)
            items = [self.initializer()]
            while self.accept(","):
                if self.at("}"):
                    break
                items.append(self.initializer())
            self.expect("}")
            return A.Call(t.line, t.col, None, items)
        return self.assignment()

    def interface_block(self, t, quals) -> A.InterfaceBlock:
        name = self.ident().text
        members = self.members()
        inst, dims = None, []
        if self.tok.kind == "id":
            inst = self.ident().text
            dims = self.array_dims()
        return A.InterfaceBlock(t.line, t.col, quals[-1], name, members, inst, dims)

    # ----- external declarations -----
    def external(self):
        t, start = self.tok, self.i
        quals, layout = self.qualifiers()
        if self.at("precision") or (quals and self.tok.kind == "id" and not self.at("struct")
                                    and not self.is_type_name(self.tok.text)):
            self.i = start                 # an interface block or a qualifier-only declaration
            d = self.declaration()
            self.expect(";")
            return d
        spec = self.type_spec(quals, layout)
        if self.tok.kind == "id" and self.peek().text == "(" and not self.is_type_name(self.tok.text):
            name = self.next()
            self.expect("(")
            params = []
            if not self.accept(")"):
                if self.at("void") and self.peek().text == ")":
                    self.next()
                    self.next()
                else:
                    while True:
                        params.append(self.param())
                        if self.accept(")"):
                            break
                        self.expect(",")
            body = None if self.accept(";") else self.block()
            return A.Function(t.line, t.col, spec, name.text, params, body)
        decls = [] if self.at(";") else self.declarators()
        self.expect(";")
        return A.Decl(t.line, t.col, spec, decls)

    def param(self) -> A.Param:
        t = self.tok
        quals, _ = self.qualifiers()
        direction = next((q for q in quals if q in ("in", "out", "inout")), "in")
        spec = self.type_spec(tuple(q for q in quals if q not in ("in", "out", "inout")))
        name = None
        if self.tok.kind == "id" and not self.is_type_name(self.tok.text):
            name = self.next().text
            spec.dims = spec.dims + self.array_dims()
        return A.Param(t.line, t.col, spec, name, direction)

    def unit(self) -> list:
        decls = []
        while self.tok.kind != "eof":
            if self.accept(";"):
                continue
            decls.append(self.external())
        return decls


def parse(tokens: list[Token], version: int = 460) -> list:
    """The external declarations of a translation unit (§9), from preprocessed tokens."""
    return Parser(tokens, version).unit()


def parse_constant_int(tokens: list[Token]) -> int:
    """Evaluate a preprocessor ``#if`` expression (integers only, C rules, §3.3)."""
    p = Parser(tokens)
    e = p.expression()
    if p.tok.kind != "eof":
        p.error(f"syntax error in #if expression at '{p.tok.text}'")
    return _eval_int(e)


def _eval_int(e) -> int:
    if isinstance(e, A.Literal):
        return int(e.value)
    if isinstance(e, A.Unary):
        v = _eval_int(e.operand)
        return {"-": -v, "+": v, "!": int(not v), "~": ~v}[e.op]
    if isinstance(e, A.Ternary):
        return _eval_int(e.then) if _eval_int(e.cond) else _eval_int(e.other)
    if isinstance(e, A.Binary):
        a = _eval_int(e.left)
        if e.op == "&&":
            return int(bool(a) and bool(_eval_int(e.right)))
        if e.op == "||":
            return int(bool(a) or bool(_eval_int(e.right)))
        b = _eval_int(e.right)
        if e.op in ("/", "%") and b == 0:
            raise GLSLError("division by zero in #if", e.line, e.col)
        ops = {"+": a + b, "-": a - b, "*": a * b, "<<": a << b if b >= 0 else 0,
               ">>": a >> b if b >= 0 else 0, "<": int(a < b), ">": int(a > b),
               "<=": int(a <= b), ">=": int(a >= b), "==": int(a == b), "!=": int(a != b),
               "&": a & b, "|": a | b, "^": a ^ b, "^^": int(bool(a) != bool(b))}
        if e.op == "/":
            return int(a / b)
        if e.op == "%":
            return a - b * int(a / b)
        return ops[e.op]
    raise GLSLError("invalid #if expression", e.line, e.col)
