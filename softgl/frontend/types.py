"""GLSL types (GLSL 4.60 §4.1) and the implicit conversions between them (§4.1.10).

A value of type T lives in the translated shader as a numpy array of shape
``(N,) + T.value_shape``: N invocations (1 for uniforms and constants, which broadcast),
then array dimensions, then the components -- ``(1,)`` for a scalar (softgl's per-element
float), ``(n,)`` for a vector, ``(C, R)`` for a matrix (``m[:, i]`` is column i). A struct
is a dict of its members; an array of structs is a list.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

_PREFIX = {"float": "", "int": "i", "uint": "u", "bool": "b", "double": "d"}
_BY_PREFIX = {v: k for k, v in _PREFIX.items()}
NUMPY_DTYPE = {"float": np.float32, "int": np.int32, "uint": np.uint32, "bool": np.bool_,
               "double": np.float64}


@dataclass(frozen=True)
class GType:
    """base: "float", "int", "uint", "bool", "double", "void", "struct" or "sampler";
    shape: () scalar, (n,) vector, (C, R) matrix; dims: array sizes, outermost first;
    name: the struct or sampler type's name; fields: a struct's ((name, GType), ...)."""
    base: str
    shape: tuple = ()
    dims: tuple = ()
    name: str = ""
    fields: tuple = ()

    # ----- classification -----
    @property
    def is_array(self) -> bool:
        return bool(self.dims)

    @property
    def is_scalar(self) -> bool:
        return not self.dims and self.shape == () and self.base in NUMPY_DTYPE

    @property
    def is_vector(self) -> bool:
        return not self.dims and len(self.shape) == 1

    @property
    def is_matrix(self) -> bool:
        return not self.dims and len(self.shape) == 2

    @property
    def is_numeric(self) -> bool:
        return not self.dims and self.base in ("float", "int", "uint", "double")

    @property
    def is_struct(self) -> bool:
        return self.base == "struct"

    @property
    def is_sampler(self) -> bool:
        return self.base == "sampler"

    @property
    def is_opaque_or_struct(self) -> bool:
        """Values that are not one numpy array (structs, samplers, arrays of them)."""
        return self.base in ("struct", "sampler")

    @property
    def size(self) -> int:
        """Components of a scalar, vector or matrix."""
        return int(np.prod(self.shape)) if self.shape else 1

    @property
    def element(self) -> "GType":
        """The type of ``x[i]``: an array's element, a vector's scalar, a matrix's column."""
        if self.dims:
            return GType(self.base, self.shape, self.dims[1:], self.name, self.fields)
        if len(self.shape) == 2:
            return GType(self.base, (self.shape[1],))
        return GType(self.base)

    @property
    def scalar(self) -> "GType":
        return GType(self.base)

    def with_base(self, base: str) -> "GType":
        return GType(base, self.shape, self.dims)

    def array_of(self, n) -> "GType":
        return GType(self.base, self.shape, (n,) + self.dims, self.name, self.fields)

    @property
    def value_shape(self) -> tuple:
        """The numpy shape of one value after the invocation axis."""
        return tuple(self.dims) + (self.shape or (1,))

    @property
    def dtype(self):
        return NUMPY_DTYPE[self.base]

    def __str__(self) -> str:
        if self.base in ("struct", "sampler"):
            core = self.name
        elif not self.shape:
            core = self.base
        elif len(self.shape) == 1:
            core = f"{_PREFIX[self.base]}vec{self.shape[0]}"
        else:
            c, r = self.shape
            core = f"{_PREFIX[self.base]}mat{c}" + ("" if c == r else f"x{r}")
        return core + "".join(f"[{d if d is not None else ''}]" for d in self.dims)


VOID = GType("void")
FLOAT, INT, UINT, BOOL = GType("float"), GType("int"), GType("uint"), GType("bool")


def vec(base: str, n: int) -> GType:
    return GType(base) if n == 1 else GType(base, (n,))


def builtin_type(name: str) -> GType | None:
    """The GType of a type keyword (``vec3``, ``mat2x4``, ``sampler2D``, ...), else None."""
    if name in _PREFIX or name == "void":
        return GType(name)
    if "sampler" in name:
        return GType("sampler", name=name)
    for prefix, base in _BY_PREFIX.items():
        rest = name[len(prefix):] if name.startswith(prefix) else None
        if rest is None:
            continue
        if rest[:3] == "vec" and rest[3:] in ("2", "3", "4"):
            return GType(base, (int(rest[3]),))
        if rest[:3] == "mat" and base in ("float", "double"):
            dims = rest[3:].split("x")
            if len(dims) == 1 and dims[0] in ("2", "3", "4"):
                return GType(base, (int(dims[0]),) * 2)
            if len(dims) == 2 and all(d in ("2", "3", "4") for d in dims):
                return GType(base, (int(dims[0]), int(dims[1])))
    return None


#: Implicit conversions (§4.1.10): from -> the bases it may become.
_IMPLICIT = {"int": ("uint", "float", "double"), "uint": ("float", "double"),
             "float": ("double",)}


def converts(src: GType, dst: GType, version: int) -> bool:
    """True if ``src`` converts implicitly to ``dst`` (none before GLSL 1.20)."""
    if src == dst:
        return True
    if version < 120 or src.dims != dst.dims or src.shape != dst.shape:
        return False
    if src.base == "int" and dst.base == "uint" and version < 400:
        return False
    return dst.base in _IMPLICIT.get(src.base, ())

