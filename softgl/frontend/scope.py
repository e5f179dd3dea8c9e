"""Names in scope while translating (GLSL 4.60 §4.2): variables, functions, struct types."""
from __future__ import annotations

from dataclasses import dataclass, field

from .types import GType


@dataclass
class Variable:
    """A declared variable: its GLSL name and type, the Python expression that holds it,
    its storage ("local", "param", "global", "uniform", "in", "out", "const"), the mask
    scope it was declared in (assignments from an inner scope merge under their mask), and
    its value when it is a compile-time constant (array sizes need those)."""
    name: str
    type: GType
    py: str
    storage: str
    mask_scope: int
    const: object = None
    interpolation: str = "smooth"
    has_initializer: bool = False      # a uniform declared with an initial value
    implicit_size: bool = False        # declared ``a[]``: a later declaration may size it
    location: int | None = None        # layout(location = N) of an in / out


@dataclass
class UserFunction:
    name: str
    params: tuple            # GTypes
    directions: tuple        # "in" / "out" / "inout"
    ret: GType
    py: str
    node: object = None      # the definition (ast.Function), None while only declared
    discards: bool = False


@dataclass
class Scope:
    names: dict = field(default_factory=dict)
    structs: dict = field(default_factory=dict)


class Scopes:
    def __init__(self):
        self.stack = [Scope()]

    def push(self):
        self.stack.append(Scope())

    def pop(self):
        self.stack.pop()

    def declare(self, var: Variable):
        self.stack[-1].names[var.name] = var

    def declared_here(self, name: str):
        """The variable ``name`` declared in the innermost scope, or None."""
        return self.stack[-1].names.get(name)

    def lookup(self, name: str):
        for s in reversed(self.stack):
            if name in s.names:
                return s.names[name]
        return None

    def declare_struct(self, name: str, t: GType):
        self.stack[-1].structs[name] = t

    def struct(self, name: str):
        for s in reversed(self.stack):
            if name in s.structs:
                return s.structs[name]
        return None
