"""GLSL source -> softgl Program: compile each stage, link them, run them over arrays.

``glsl_program(vertex=..., fragment=...)`` returns the same ``softgl.Program`` a Python
shader makes: its vertex and fragment callables set up the translated shader's globals
from the draw's attributes, varyings and uniforms (by GLSL name), run ``main`` over all
invocations at once, and hand back ``gl_Position`` and the varyings, or the colour.
"""
from __future__ import annotations

import importlib
import re
import traceback
from dataclasses import dataclass, field
from types import SimpleNamespace

import numpy as np

from ..glsl.trace import Traced, Unsupported
from ..raster.program import Program
from . import builtin_variables as BV
from .errors import GLSLError
from .parser import parse
from .preprocess import preprocess
from .runtime import convert, store, vector
from .translate import Translator
from .types import GType

_COMPAT_PREFIX = "compat_"


@dataclass
class Stage:
    """One translated shader stage: its Python source, entry point and interface."""
    kind: str
    python: str
    main: object
    init: object
    variables: dict                  # GLSL name -> Variable (declared globals)
    builtins_used: set
    discards: bool
    version: int
    types: dict = field(default_factory=dict)

    def run(self, G) -> None:
        """``main`` over the invocations in ``G``; a feature the compiler's tracer cannot
        express is reported with the GLSL line it comes from."""
        try:
            self.main(G, True)
        except Unsupported as exc:
            line = _glsl_line(exc, self)
            raise Unsupported(f"{exc.operation} ({self.kind} shader line {line})" if line
                                     else exc.operation) from None

    def uniforms(self) -> dict:
        return {n: v.type for n, v in self.variables.items() if v.storage == "uniform"}

    def inputs(self) -> dict:
        return {n: v for n, v in self.variables.items() if v.storage == "in"}

    def outputs(self) -> dict:
        return {n: v for n, v in self.variables.items() if v.storage == "out"}


def _glsl_line(exc, stage: Stage) -> int | None:
    """The GLSL line of the innermost translated frame of ``exc`` (its ``# line N`` mark)."""
    lines, found = stage.python.splitlines(), None
    for frame, lineno in traceback.walk_tb(exc.__traceback__):
        if frame.f_code.co_filename == f"<glsl {stage.kind} shader>" and 0 < lineno <= len(lines):
            m = re.search(r"# line (\d+)$", lines[lineno - 1])
            found = int(m.group(1)) if m else found
    return found


def compile_stage(source, kind: str) -> Stage:
    """Preprocess, parse, check and translate one stage; raise GLSLError naming the stage.

    ``source`` is one GLSL string, or a list of them: shaders of one stage linked together
    (GL 4.6 §7.3), where globals declared alike in several are one variable.
    """
    try:
        units, version = [], 110
        for src in [source] if isinstance(source, str) else list(source):
            pre = preprocess(src)
            units.append(parse(pre.tokens, pre.version))
            version = max(version, pre.version)
        tr = Translator(units, kind, version)
        python = tr.translate()
        namespace = tr.namespace
        exec(compile(python, f"<glsl {kind} shader>", "exec"), namespace)
    except GLSLError as err:
        raise type(err)(err.message, err.line, err.column, kind) from None
    main = namespace[tr.functions["main"][0].py]
    types = {n: tr.scopes.lookup(n).type for n in BV.stage_variables(kind)}    # as redeclared
    return Stage(kind, python, main, namespace["_init"], tr.globals, tr.builtins_used,
                 tr.discards, version, types)


def _value(t: GType, raw, name: str):
    """A uniform value as the translated shader holds it (1 invocation).

    A matrix uniform is given as it is written in mathematics, an (R, C) array whose
    ``M @ v`` is GLSL's ``M * v`` (what glUniformMatrix with transpose=GL_TRUE takes);
    flat sequences of C*R numbers are column-major, as glUniformMatrix takes by default.
    """
    if t.is_sampler and not t.dims:
        _check_target(name, t.name, raw)
        return raw
    if t.is_struct and not t.dims:
        if not isinstance(raw, dict):
            raise TypeError(f"uniform {name!r}: expected a dict of members for struct {t.name}")
        return {f: _value(ft, raw[f], f"{name}.{f}") for f, ft in t.fields if f in raw}
    if t.dims and (t.is_struct or t.is_sampler):
        return [_value(t.element, r, f"{name}[{i}]") for i, r in enumerate(raw)]
    a = np.asarray(raw)
    if a.dtype.kind not in "fiub":
        raise TypeError(f"uniform {name!r}: expected numbers for '{t}', got dtype {a.dtype}")
    mat = t.shape if t.is_matrix or t.element.is_matrix else None
    if mat is not None and a.shape[-2:] == (mat[1], mat[0]):
        a = np.swapaxes(a, -1, -2)          # a matrix as written, rows x columns -> (C, R)
    if t.dims and a.size < int(np.prod(t.value_shape)) and a.size % int(np.prod(t.element.value_shape)) == 0:
        full = np.zeros(int(np.prod(t.value_shape)), a.dtype)     # the leading elements (§7.6.1)
        full[:a.size] = a.reshape(-1)
        a = full
    if a.size != int(np.prod(t.value_shape)):
        raise ValueError(f"uniform {name!r}: '{t}' has {int(np.prod(t.value_shape))} "
                         f"components, got shape {a.shape}")
    return convert(a.reshape((1,) + t.value_shape), t.dtype)


def _check_target(name: str, glsl_type: str, raw) -> None:
    """A sampler uniform of one of the further targets (3D, arrays, cube shadow, integer)
    takes that softgl sampler, and such a sampler no uniform of another type: TypeError."""
    samplers = importlib.import_module("softgl.texture")   # the package, whatever softgl.texture is bound to now
    further = (samplers.targets.TargetSampler, samplers.samplerCubeShadow)
    expected = getattr(samplers, glsl_type, None)
    if raw is None or not isinstance(expected, type) or not (isinstance(raw, further)
                                                             or issubclass(expected, further)):
        return
    if type(raw) is not expected:
        raise TypeError(f"uniform {name!r}: a {glsl_type} takes an sg.{glsl_type}, got {type(raw).__name__}")


_PATH = re.compile(r"\.(\w+)|\[(\d+)\]")


def uniform_type(types: dict, key: str) -> GType | None:
    """The type of the uniform part named ``key`` ("s.m", "a[2]", ...), or None."""
    root = re.match(r"\w+", key)
    t = types.get(root.group()) if root else None
    for m in _PATH.finditer(key, root.end() if root else 0):
        if t is None:
            return None
        if m.group(1):
            t = dict(t.fields).get(m.group(1)) if t.is_struct and not t.dims else None
        else:
            t = t.element if t.dims else None
    return t


def sampler_names(name: str, t: GType):
    """The names of every sampler inside a uniform of type ``t`` (GL 4.6 §7.3.1)."""
    if t.is_sampler and not t.dims:
        yield name
    elif t.dims:
        for i in range(t.dims[0]):
            yield from sampler_names(f"{name}[{i}]", t.element)
    elif t.is_struct:
        for f, ft in t.fields:
            yield from sampler_names(f"{name}.{f}", ft)


def _set_uniforms(G, stage: Stage, uniforms) -> None:
    """Uniform values by GLSL name; ``"s.m"`` and ``"a[2]"`` name parts (GL 4.6 §7.6)."""
    types = dict(stage.uniforms(), **{n: stage.types[n] for n in stage.builtins_used
                                      if n in BV.UNIFORMS})
    given = vars(uniforms) if isinstance(uniforms, SimpleNamespace) else dict(uniforms or {})
    G._given = {re.match(r"\w*", k).group() for k in given}
    for name, t in types.items():
        if name in given:
            setattr(G, name, _value(t, given[name], name))
        elif not hasattr(G, name):
            setattr(G, name, _default_uniform(name, t))
    for key, raw in given.items():
        root = re.match(r"\w+", key)
        t = uniform_type(types, key)
        if root.group() == key or t is None:
            continue
        path = [("f", m.group(1)) if m.group(1) else ("i", int(m.group(2)))
                for m in _PATH.finditer(key, root.end())]
        setattr(G, root.group(), store(getattr(G, root.group()), path, _value(t, raw, key)))


def _default_uniform(name: str, t: GType):
    """GL's initial uniform values: zero; identity for the compatibility matrices."""
    if name == "gl_DepthRange":
        one = np.ones((1, 1), np.float32)
        return {"near": 0 * one, "far": one, "diff": one}
    if name.startswith("gl_") and t.base == "float" and (t.is_matrix or t.element.is_matrix):
        eye = np.eye(t.shape[0] if t.shape else t.element.shape[0], dtype=np.float32)
        return np.broadcast_to(eye, (1,) + t.value_shape).copy()
    return _zero(t)


def _zero(t: GType, n: int = 1):
    if t.is_struct and not t.dims:
        return {f: _zero(ft, n) for f, ft in t.fields}
    if t.dims and (t.is_struct or t.is_sampler):
        return [_zero(t.element, n) for _ in range(t.dims[0])]
    if t.is_sampler:
        return None
    return np.zeros((n,) + t.value_shape, t.dtype)


def _attribute(t: GType, a, n: int, name: str):
    """An attribute array (n, k) as a value of type t; missing components as GL fills
    them, (0, 0, 0, 1) (GL 4.6 §10.2)."""
    a = np.asarray(a)
    a = a.reshape(n, -1)
    want = int(np.prod(t.value_shape))
    if a.shape[1] < want and t.is_vector:
        fill = np.array([0, 0, 0, 1], a.dtype if a.dtype.kind != "b" else np.float32)[a.shape[1]:want]
        a = np.concatenate([a, np.broadcast_to(fill, (n, len(fill)))], axis=1)
    if a.shape[1] != want:
        raise ValueError(f"attribute {name!r}: '{t}' needs {want} components, got {a.shape[1]}")
    return convert(a.reshape((n,) + t.value_shape), t.dtype)


def _stage_globals(stage: Stage, n: int, uniforms) -> SimpleNamespace:
    """A stage's globals: outputs and other globals zero, uniforms from ``uniforms``."""
    G = SimpleNamespace(_n=n, _discard=False)
    for name, var in stage.variables.items():
        if var.storage != "uniform":
            setattr(G, name, _zero(var.type))
    for name in stage.builtins_used:
        if name not in BV.UNIFORMS:
            setattr(G, name, _zero(stage.types[name]))
    _set_uniforms(G, stage, uniforms)
    return G


def _output_name(name: str) -> str:
    return _COMPAT_PREFIX + name[3:] if name.startswith("gl_") else name


class GLSLProgram:
    """A linked pair of translated stages (GL 4.6 §7.3, link-time interface matching)."""

    def __init__(self, vertex: str, fragment: str):
        self.vertex = compile_stage(vertex, "vertex")
        self.fragment = compile_stage(fragment, "fragment")
        self.varyings = self._link()
        self.uniform_defaults = self._uniform_initializers()
        self.output_slots = self._output_slots(fragment)

    def _output_slots(self, source: str) -> list:
        """Per colour output location 0..N-1 (GL 4.6 §17.4.1): (name, array element or None)
        of what the fragment stage writes there, or None. ``gl_FragColor`` is location 0;
        ``gl_FragData[i]`` location i (as many as its constant indices reach, else
        MAX_DRAW_BUFFERS); user outputs take their layout(location), the others the free
        locations in declaration order (GL leaves those to the linker), arrays one per element."""
        st = self.fragment
        if "gl_FragColor" in st.builtins_used:
            return [("gl_FragColor", None)]
        if "gl_FragData" in st.builtins_used:
            text = source if isinstance(source, str) else "\n".join(source)
            used = re.findall(r"gl_FragData\s*\[\s*([^\]]*?)\s*\]", text)
            count = max(int(i) for i in used) + 1 if all(i.isdigit() for i in used) else 8
            return [("gl_FragData", i) for i in range(count)]
        slots: dict[int, tuple] = {}
        outs = list(st.outputs().items())
        for explicit in (True, False):
            for name, var in outs:
                if (var.location is not None) != explicit:
                    continue
                size = var.type.dims[0] if var.type.dims else 1
                loc = var.location if explicit else next(i for i in range(8) if all(
                    i + k not in slots for k in range(size)))
                for k in range(size):
                    if loc + k in slots:
                        raise GLSLError(f"fragment outputs '{slots[loc + k][0]}' and '{name}' share "
                                        f"location {loc + k}", stage="link")
                    slots[loc + k] = (name, k if var.type.dims else None)
        return [slots.get(i) for i in range(max(slots, default=-1) + 1)] or [None]

    def _uniform_initializers(self) -> dict:
        """Initial values of uniforms with initializers (GLSL 1.20 §4.3.5): one uniform
        per program, so a value given in either stage's declaration holds in both."""
        out = {}
        for stage in (self.vertex, self.fragment):
            G = _stage_globals(stage, 1, {})
            with np.errstate(all="ignore"):
                stage.init(G)
            out.update({n: getattr(G, n) for n, v in stage.variables.items()
                        if v.storage == "uniform" and v.has_initializer})
        return out

    def _link(self) -> dict:
        """Fragment input -> (vertex output name, type, interpolation)."""
        outs = self.vertex.outputs()
        links = {}
        for name, var in self.fragment.inputs().items():
            if name not in outs:
                raise GLSLError(f"fragment shader input '{name}' is not written by the "
                                f"vertex shader (no 'out {var.type} {name}')", stage="link")
            if outs[name].type != var.type:
                raise GLSLError(f"'{name}' is '{outs[name].type}' in the vertex shader but "
                                f"'{var.type}' in the fragment shader", stage="link")
            interp = var.interpolation if var.interpolation != "smooth" else outs[name].interpolation
            if var.type.base in ("int", "uint") and interp != "flat":
                raise GLSLError(f"integer fragment input '{name}' must be declared flat",
                                stage="link")
            links[name] = (name, var.type, interp)
        for name in self.fragment.builtins_used:
            if name in BV.COMPAT_VARYINGS:
                src = BV.COMPAT_VARYINGS[name]
                links[name] = (_output_name(src), self.fragment.types[name], "smooth")
        return links

    def program(self, compile="auto") -> Program:
        flat = tuple(src for src, t, interp in self.varyings.values() if interp == "flat")
        linear = tuple(src for src, t, interp in self.varyings.values() if interp == "noperspective")
        p = Program(vertex=self.run_vertex, fragment=self.run_fragment, flat=flat, noperspective=linear,
                    discard=self.fragment.discards, compile=compile, outputs=len(self.output_slots),
                    writes_depth="gl_FragDepth" in self.fragment.builtins_used)
        p.glsl = self
        return p

    # ----- running -----
    def _globals(self, stage: Stage, n: int, uniforms):
        """The stage's globals for n invocations, uniforms from the draw or else from the
        program's initializers."""
        G = _stage_globals(stage, n, uniforms)
        for name, value in self.uniform_defaults.items():
            if name not in G._given and name in stage.variables:
                setattr(G, name, value)
                G._given.add(name)
        return G

    def run_vertex(self, v, u, capture=()) -> dict:
        """Run the vertex shader over the attributes ``v`` (and ``gl_VertexID`` /
        ``gl_InstanceID`` (n,) ints, when the caller gives them; else 0..n-1 and 0).

        Returns ``gl_Position`` and the varyings the fragment stage reads, plus the outputs
        named in ``capture`` in their GLSL types (transform feedback, GL 4.6 §13.3).
        """
        st = self.vertex
        given = vars(v)
        n = len(next(iter(given.values())))
        G = self._globals(st, n, u)
        for name, var in st.inputs().items():
            if name not in given:
                raise ValueError(f"attributes: the vertex shader's input '{name}' ({var.type}) is missing")
            setattr(G, name, _attribute(var.type, given[name], n, name))
        for name in st.builtins_used:
            if BV.VERTEX.get(name, (None, ""))[1] == "in":
                if name in given:
                    setattr(G, name, _attribute(st.types[name], given[name], n, name))
                elif name == "gl_VertexID":
                    G.gl_VertexID = np.arange(n, dtype=np.int32)[:, None]
                elif name == "gl_InstanceID":
                    G.gl_InstanceID = np.zeros((1, 1), np.int32)
        with np.errstate(all="ignore"):
            st.init(G)
            st.run(G)
        position = getattr(G, "gl_Position", np.zeros((1, 4), np.float32))   # unwritten: undefined
        out = {"gl_Position": np.broadcast_to(position, (n, 4)).astype(np.float64)}
        wanted = {src for src, _, _ in self.varyings.values()}
        for name, var in st.outputs().items():
            if name in wanted:
                out[name] = self._varying(getattr(G, name), n, var.type)
        for name in st.builtins_used:
            if _output_name(name) in wanted and BV.VERTEX.get(name, (None, ""))[1] == "out":
                value = self._varying(getattr(G, name), n, st.types[name])
                if name in BV.CLAMPED_COLORS:       # GL_CLAMP_VERTEX_COLOR, TRUE by default
                    value = np.clip(value, 0.0, 1.0)
                out[_output_name(name)] = value
        for name in capture:
            t = st.outputs()[name].type if name in st.outputs() else st.types.get(name)
            if t is None or (name.startswith("gl_") and name not in st.builtins_used | {"gl_Position"}):
                raise ValueError(f"capture: {name!r} is not an output of the vertex shader")
            value = out["gl_Position"] if name == "gl_Position" else getattr(G, name)
            out[name] = np.broadcast_to(np.asarray(value), (n,) + t.value_shape).astype(t.dtype)
        for src in wanted - set(out):
            t = next(t for s, t, _ in self.varyings.values() if s == src)
            out[src] = np.zeros((n,) + t.value_shape, np.float32)
        out["gl_ClipDistance"] = self._clip_distances(G, n, u)
        if "gl_PointSize" in st.builtins_used:
            out["gl_PointSize"] = np.broadcast_to(np.asarray(G.gl_PointSize, np.float64).reshape(-1, 1), (n, 1))
        return out

    def _clip_distances(self, G, n, u) -> np.ndarray:
        """The user clip distances (n, P) float64 (GL 4.6 §13.7.1): gl_ClipDistance as
        written; in the compatibility profile, else gl_ClipPlane[i] . gl_ClipVertex, with
        gl_Position standing in for an unwritten gl_ClipVertex (as Mesa does)."""
        st = self.vertex
        if "gl_ClipDistance" in st.builtins_used:
            size = st.types["gl_ClipDistance"].dims[0]
            return np.broadcast_to(G.gl_ClipDistance, (n, size, 1)).reshape(n, size).astype(np.float64)
        given = vars(u) if isinstance(u, SimpleNamespace) else dict(u or {})
        if not any(k.startswith("gl_ClipPlane") for k in given):
            return np.zeros((n, 0))
        planes = np.zeros((8, 4))
        if "gl_ClipPlane" in given:
            planes[:] = np.asarray(given["gl_ClipPlane"], np.float64).reshape(8, 4)
        for i in range(8):
            if f"gl_ClipPlane[{i}]" in given:
                planes[i] = np.asarray(given[f"gl_ClipPlane[{i}]"], np.float64).reshape(4)
        vertex = G.gl_ClipVertex if "gl_ClipVertex" in st.builtins_used else G.gl_Position
        return np.broadcast_to(np.asarray(vertex, np.float64), (n, 4)) @ planes.T

    @staticmethod
    def _varying(value, n, t):
        """A vertex output packed as float32; ints travel as their bits (they are flat)."""
        value = np.broadcast_to(np.asarray(value), (n,) + t.value_shape)
        return value.astype(t.dtype).view(np.float32) if t.base in ("int", "uint") else value.astype(np.float32)

    def run_fragment(self, f, u):
        """The fragment stage over ``f``'s fragments; also traced by softgl.compile, where
        ``f``'s values are symbolic and have no fragment axis."""
        st = self.fragment
        traced = isinstance(f.gl_FragCoord, Traced)
        n = None if traced else len(f.gl_FragCoord)
        G = self._globals(st, n or 1, u)
        G._n = n
        for name, (src, t, _) in self.varyings.items():
            value = getattr(f, src)
            if not traced:
                value = np.asarray(value, np.float32).reshape((n,) + t.value_shape)
                if t.base in ("int", "uint"):
                    value = value.view(t.dtype)
            setattr(G, name, convert(value, t.dtype))
        G.gl_FragCoord = f.gl_FragCoord if traced else np.asarray(f.gl_FragCoord, np.float32)
        G.gl_FrontFacing = f.gl_FrontFacing[..., None] if traced else np.asarray(f.gl_FrontFacing).reshape(n, 1)
        if "gl_PointCoord" in st.builtins_used:      # drawing points; (0, 0) otherwise
            pc = getattr(f, "gl_PointCoord", None)
            G.gl_PointCoord = (np.zeros((1, 2), np.float32) if pc is None else
                               pc if traced else np.asarray(pc, np.float32).reshape(n, 2))
        if "gl_PrimitiveID" in st.builtins_used:
            G.gl_PrimitiveID = f.gl_PrimitiveID if traced else np.asarray(f.gl_PrimitiveID, np.int32).reshape(n, 1)
        with np.errstate(all="ignore"):
            st.init(G)
            st.run(G)
        if st.discards and G._discard is not False:
            f.discard(np.broadcast_to(np.asarray(G._discard), (n,)).copy())
        if "gl_FragDepth" in st.builtins_used and not traced:
            f.gl_FragDepth = np.broadcast_to(np.asarray(G.gl_FragDepth, np.float32).reshape(-1), (n,))
        colours = [self._colour(G, n, slot) for slot in self.output_slots]
        return colours[0] if len(colours) == 1 else tuple(colours)

    def _colour(self, G, n, slot):
        """The colour at one output location (None: nothing written there)."""
        if slot is None:
            return np.zeros((n, 4), np.float32) if len(self.output_slots) == 1 else None
        name, element = slot
        c = getattr(G, name)
        if element is not None:
            c = c[:, element]
        size = 4 if name.startswith("gl_") else self.fragment.outputs()[name].type.element.size
        if size < 4:                   # a float / vec2 / vec3 output: (x, y, 0, 1) as GL writes it
            c = vector(np.float32, 4, c, *[np.array([[v]], np.float32) for v in (0, 0, 1)[size - 1:]])
        if n is None:                  # traced: the colour's per-fragment value itself
            return convert(c, np.float32)
        return np.ascontiguousarray(np.broadcast_to(convert(c, np.float32), (n, 4)))


def glsl_program(vertex: str, fragment: str, compile="auto") -> Program:
    """A softgl Program from GLSL source (GLSL 1.10-4.60, vertex and fragment stages).

    Uniforms are set by GLSL name in ``draw(..., uniforms=...)`` (struct members and array
    elements also as ``"light.color"`` / ``"weights[2]"``), attributes by their ``in`` names.
    Raises GLSLError (``"<stage> line:column: message"``) for compile and link errors.
    """
    return GLSLProgram(vertex, fragment).program(compile)
