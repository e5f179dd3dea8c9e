"""The GLSL syntax tree (GLSL 4.60 §9 grammar), one small node class per construct.

Every node keeps the ``line`` and ``col`` of its first token for error messages; the
translator (translate.py) checks types as it goes and stores none in the tree.
"""
from __future__ import annotations

from dataclasses import dataclass, field


@dataclass(eq=False)
class Node:
    line: int
    col: int


def walk(node: Node):
    """``node`` and every node below it, depth first."""
    yield node
    for v in vars(node).values():
        for item in (v if isinstance(v, list) else [v]):
            if isinstance(item, Node):
                yield from walk(item)


# ----- types as written -----
@dataclass(eq=False)
class TypeSpec(Node):
    """A type as written: ``qualifiers name [dims]``; ``struct`` for an inline struct."""
    name: str
    qualifiers: tuple = ()
    dims: list = field(default_factory=list)       # array sizes (expressions or None)
    struct: "StructDef | None" = None
    layout: dict = field(default_factory=dict)


@dataclass(eq=False)
class StructDef(Node):
    name: str
    members: list                                  # [(TypeSpec, name, dims)]


# ----- expressions -----
@dataclass(eq=False)
class Expr(Node):
    pass


@dataclass(eq=False)
class Literal(Expr):
    kind: str           # "float", "int", "uint", "bool"
    value: object


@dataclass(eq=False)
class Ident(Expr):
    name: str


@dataclass(eq=False)
class Unary(Expr):
    op: str             # "-", "+", "!", "~", "++", "--" (prefix)
    operand: Expr


@dataclass(eq=False)
class Postfix(Expr):
    op: str             # "++", "--"
    operand: Expr


@dataclass(eq=False)
class Binary(Expr):
    op: str
    left: Expr
    right: Expr


@dataclass(eq=False)
class Assign(Expr):
    op: str             # "=", "+=", ...
    target: Expr
    value: Expr


@dataclass(eq=False)
class Ternary(Expr):
    cond: Expr
    then: Expr
    other: Expr


@dataclass(eq=False)
class Call(Expr):
    """A function call or a constructor (``callee`` is a TypeSpec for constructors)."""
    callee: object      # str (function name) or TypeSpec
    args: list


@dataclass(eq=False)
class Index(Expr):
    base: Expr
    index: Expr


@dataclass(eq=False)
class Field(Expr):
    """``base.name``: a struct member or a swizzle."""
    base: Expr
    name: str


@dataclass(eq=False)
class Length(Expr):
    """``base.length()`` of an array, vector or matrix (§5.7)."""
    base: Expr


@dataclass(eq=False)
class Sequence(Expr):
    """The comma operator."""
    exprs: list


# ----- statements -----
@dataclass(eq=False)
class Stmt(Node):
    pass


@dataclass(eq=False)
class Declarator(Node):
    name: str
    dims: list
    init: Expr | None


@dataclass(eq=False)
class Decl(Stmt):
    type: TypeSpec
    declarators: list       # [Declarator]; empty for a bare struct or a precision statement


@dataclass(eq=False)
class ExprStmt(Stmt):
    expr: Expr | None


@dataclass(eq=False)
class Block(Stmt):
    body: list
    scope: bool = True


@dataclass(eq=False)
class If(Stmt):
    cond: Expr
    then: Stmt
    other: Stmt | None


@dataclass(eq=False)
class For(Stmt):
    init: Stmt | None
    cond: Expr | None
    step: Expr | None
    body: Stmt


@dataclass(eq=False)
class While(Stmt):
    cond: Expr
    body: Stmt
    do: bool = False        # do { } while (cond);


@dataclass(eq=False)
class Switch(Stmt):
    expr: Expr
    body: list              # statements and Case labels


@dataclass(eq=False)
class Case(Stmt):
    value: Expr | None      # None: default


@dataclass(eq=False)
class Jump(Stmt):
    kind: str               # "break", "continue", "discard", "return"
    value: Expr | None = None


# ----- external declarations -----
@dataclass(eq=False)
class Param(Node):
    type: TypeSpec
    name: str | None
    qualifier: str          # "in", "out", "inout"


@dataclass(eq=False)
class Function(Node):
    ret: TypeSpec
    name: str
    params: list
    body: Block | None      # None: a prototype


@dataclass(eq=False)
class InterfaceBlock(Node):
    qualifier: str          # "uniform", "in", "out"
    name: str
    members: list           # [(TypeSpec, name, dims)]
    instance: str | None
    dims: list


@dataclass(eq=False)
class TranslationUnit(Node):
    decls: list
    version: int = 110
    profile: str = "compatibility"
