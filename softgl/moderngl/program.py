"""moderngl's Program and its members: Uniform, Attribute, Varying (GL 4.6 §7.3-§7.6).

``ctx.program(vertex_shader=, fragment_shader=, varyings=)`` compiles GLSL with softgl's
front end. A uniform keeps its value as moderngl's ``write`` bytes carry it: the flat
components of every element, matrices column-major (§7.6.1); ``.value`` reads and sets
it as moderngl's Python values (a number, or a tuple of components; a list per array
element). A program without a fragment shader is for transform feedback only.
"""
from __future__ import annotations

import re

import numpy as np

from ..frontend import GLSLError, GLSLProgram, Unsupported
from .errors import Error

_SHAPE = {"float": "f", "int": "i", "uint": "I", "bool": "i", "double": "d"}
_STORE = {"float": np.float32, "int": np.int32, "uint": np.uint32, "bool": np.int32,
          "double": np.float64, "sampler": np.int32}


class Uniform:
    """One uniform (a struct member or array of structs' element is its own Uniform)."""

    def __init__(self, name: str, gtype, location: int):
        self.name, self.location = name, location
        self.array_length = gtype.dims[0] if gtype.dims else 1
        self.element = gtype.element if gtype.dims else gtype
        self.gtype = gtype
        self.dimension = 1 if self.element.is_sampler else self.element.size
        self.is_sampler = self.element.is_sampler
        self._data = np.zeros(self.array_length * self.dimension, _STORE[self.element.base])
        self.extra = None

    @property
    def value(self):
        v = self._data.tolist()
        if self.element.base == "bool":
            v = [bool(x) for x in v]
        d = self.dimension
        items = [v[i] if d == 1 else tuple(v[i:i + d]) for i in range(0, len(v), d)]
        return items if self.gtype.dims else items[0]

    @value.setter
    def value(self, value) -> None:
        a = np.asarray(value, dtype=np.float64 if self.element.base in ("float", "double") else None)
        if a.dtype.kind not in "fiub":
            raise TypeError(f"uniform {self.name!r}: expected numbers, got {value!r}")
        if a.size != self._data.size:
            raise Error(f"uniform {self.name!r}: expected {self._data.size} values, got {a.size}")
        self._data[...] = a.reshape(-1)

    def write(self, data) -> None:
        """The bytes of every component, as moderngl's Uniform.write takes them."""
        b = bytes(memoryview(data))
        if len(b) != self._data.nbytes:
            raise Error(f"uniform {self.name!r}: expected {self._data.nbytes} bytes, got {len(b)}")
        self._data[...] = np.frombuffer(b, self._data.dtype)

    def read(self) -> bytes:
        return self._data.tobytes()

    @property
    def components(self) -> int:
        """Every component of every element: what ``write`` and ``set_components`` fill."""
        return self._data.size

    def set_components(self, start: int, values: np.ndarray) -> None:
        """Components ``start:start + len(values)`` (glUniform* at an array element, §7.6.1)."""
        self._data[start:start + len(values)] = values

    def draw_value(self):
        """The value for softgl.draw's ``uniforms`` (flat, so matrices are column-major)."""
        return self._data.astype(bool) if self.element.base == "bool" else self._data


class Attribute:
    """A vertex shader input (``in``), located in declaration order."""

    def __init__(self, name: str, gtype, location: int):
        self.name, self.location, self.gtype = name, location, gtype
        self.array_length = gtype.dims[0] if gtype.dims else 1
        self.dimension = gtype.element.size if gtype.dims else gtype.size
        self.shape = _SHAPE[gtype.base]
        self.extra = None


class Varying:
    """A vertex output captured by transform feedback, in the order ``varyings`` names them."""

    def __init__(self, name: str, number: int):
        self.name, self.number, self.extra = name, number, None


def _uniform_parts(name: str, t):
    """moderngl's uniform names: struct members "s.m", arrays of structs "s[0].m"."""
    if t.is_struct and not t.dims:
        for f, ft in t.fields:
            yield from _uniform_parts(f"{name}.{f}", ft)
    elif t.dims and t.element.is_struct:
        for i in range(t.dims[0]):
            yield from _uniform_parts(f"{name}[{i}]", t.element)
    else:
        yield name, t


class Program:
    """ctx.program(vertex_shader, fragment_shader=None, ..., varyings=())."""

    def __init__(self, ctx, vertex_shader, fragment_shader=None, varyings=()):
        if not isinstance(vertex_shader, str):
            raise TypeError(f"vertex_shader: expected GLSL source (str), got {type(vertex_shader).__name__}")
        self.ctx, self.extra = ctx, None
        self.is_transform = fragment_shader is None
        if self.is_transform:
            version = re.search(r"#\s*version\s+(\d+)", vertex_shader)
            fragment_shader = f"#version {version.group(1) if version else 110}\nvoid main() {{}}\n"
        try:
            self.glsl = GLSLProgram(vertex_shader.strip(), fragment_shader.strip())
        except Unsupported as err:
            raise NotImplementedError(f"softgl.moderngl: {err}") from err
        except GLSLError as err:
            raise Error(f"GLSL Compiler failed\n{err}") from err
        self.program = self.glsl.program()
        self.varyings = tuple([varyings] if isinstance(varyings, str) else varyings)
        self._members = {}
        types = dict(self.glsl.vertex.uniforms(), **self.glsl.fragment.uniforms())
        for name, t in types.items():
            for part, pt in _uniform_parts(name, t):
                self._members[part] = Uniform(part, pt, len(self._members))
        for i, (name, var) in enumerate(self.glsl.vertex.inputs().items()):
            self._members[name] = Attribute(name, var.type, i)
        outputs = self.glsl.vertex.outputs()
        for i, name in enumerate(self.varyings):
            if name not in outputs and name != "gl_Position":
                raise Error(f"varyings: {name!r} is not an output of the vertex shader")
            self._members[name] = Varying(name, i)

    def __getitem__(self, key):
        return self._members[key]

    def __setitem__(self, key, value):
        self._members[key].value = value

    def __iter__(self):
        return iter(self._members)

    def __contains__(self, key) -> bool:
        return key in self._members

    def get(self, key, default):
        return self._members.get(key, default)

    def uniforms(self) -> list[Uniform]:
        return [m for m in self._members.values() if isinstance(m, Uniform)]

    def attributes(self) -> dict:
        return {n: m for n, m in self._members.items() if isinstance(m, Attribute)}

    def output_type(self, name: str):
        """The GLSL type of a captured varying (gl_Position: vec4)."""
        outs = self.glsl.vertex.outputs()
        return outs[name].type if name in outs else self.glsl.vertex.types["gl_Position"]

    def release(self) -> None:
        pass
