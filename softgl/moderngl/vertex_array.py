"""moderngl's VertexArray: attribute bindings, index buffer, render and transform.

Vertex fetch follows GL 4.6 §10.3-§10.5: vertex ``k`` of instance ``j`` reads element
``k`` of per-vertex bindings and element ``j // divisor`` of per-instance ones ("/i";
"/r" reads element 0 for the whole render); glDrawElements reads the ids from the index
buffer (1, 2 or 4-byte elements), starting ``first`` elements in, the largest value of
the element type restarting the primitive as moderngl sets it up (ctx.primitive_restart
says otherwise for softgl.gl); softgl.draw assembles
the triangles, strips and fans (``mode``) and runs the instances. ``transform`` runs only the vertex stage and writes the ``varyings``
interleaved into the buffer (transform feedback, §13.3).
"""
from __future__ import annotations

from types import SimpleNamespace

import numpy as np

from .errors import Error
from .pipeline import draw, uniform_values
from .vertex_formats import parse_format

POINTS, LINES, LINE_LOOP, LINE_STRIP = 0x0, 0x1, 0x2, 0x3
TRIANGLES, TRIANGLE_STRIP, TRIANGLE_FAN = 0x4, 0x5, 0x6
MODE_NAMES = {0x0: "POINTS", 0x1: "LINES", 0x2: "LINE_LOOP", 0x3: "LINE_STRIP", 0x4: "TRIANGLES",
              0x5: "TRIANGLE_STRIP", 0x6: "TRIANGLE_FAN", 0xA: "LINES_ADJACENCY",
              0xB: "LINE_STRIP_ADJACENCY", 0xC: "TRIANGLES_ADJACENCY",
              0xD: "TRIANGLE_STRIP_ADJACENCY", 0xE: "PATCHES"}
_INDEX = {1: np.uint8, 2: np.uint16, 4: np.uint32}
_CURRENT = {"float": np.float32, "double": np.float64, "int": np.int32, "uint": np.uint32, "bool": np.int32}


_MODES = (POINTS, LINES, LINE_LOOP, LINE_STRIP, TRIANGLES, TRIANGLE_STRIP, TRIANGLE_FAN)


class VertexArray:
    """ctx.vertex_array(program, [(buffer, "3f 2f/i", "in_a", "in_b"), ...], index_buffer=None,
    index_element_size=4, mode=None)."""

    def __init__(self, ctx, program, content, index_buffer=None, index_element_size=4, mode=None):
        if index_element_size not in _INDEX:
            raise ValueError(f"index_element_size: expected 1, 2 or 4, got {index_element_size!r}")
        self.ctx, self.program, self.extra, self.scope = ctx, program, None, None
        self.index_buffer, self.index_element_size = index_buffer, index_element_size
        self.mode = mode if mode is not None else (POINTS if program.is_transform else TRIANGLES)
        attrs = program.attributes()
        self._bindings = []
        for buffer, fmt, *names in content:
            layout = parse_format(fmt)
            if len(names) != len(layout.fields):
                raise Error(f"content: format {fmt!r} has {len(layout.fields)} attributes, "
                            f"{len(names)} names were given")
            for name in names:
                if name not in attrs:
                    raise Error(f"content: {name!r} is not an input of the vertex shader")
            self._bindings.append((buffer, layout, names))
        self.instances = 1
        self.vertices = self._default_vertices()

    def _default_vertices(self) -> int:
        if self.index_buffer is not None:
            return self.index_buffer.size // self.index_element_size
        counts = [buf.size // lay.stride for buf, lay, _ in self._bindings if lay.divisor == "v"]
        return min(counts) if counts else 0

    def _fetch(self, instances: int, vertex_count: int):
        """The attribute arrays of one instance (nv, k), per-instance ones (instances, k)
        with their divisors, and nv."""
        per_vertex = [buf.size // lay.stride for buf, lay, _ in self._bindings if lay.divisor == "v"]
        nv = min(per_vertex) if per_vertex else vertex_count
        arrays, divisors = {}, {}
        for buf, lay, names in self._bindings:
            data = buf.read()
            if lay.divisor == "v":
                arrays.update(zip(names, lay.read(data, nv)))
                continue
            for name, a in zip(names, lay.read(data)):
                if lay.divisor == "r":                 # one value for the whole render
                    a = np.repeat(a[:1], max(instances, 1), axis=0)
                if len(a) < instances:
                    raise Error(f"{name!r}: the per-instance buffer holds {len(a)} values "
                                f"for {instances} instances")
                arrays[name], divisors[name] = a, 1
        for name, attr in self.program.attributes().items():
            if name not in arrays:      # GL's current generic attribute, (0, 0, 0, 1) (§10.2)
                width = 1 if attr.gtype.is_vector or attr.gtype.is_scalar else attr.dimension
                arrays[name] = np.zeros((nv, width), _CURRENT[attr.gtype.base])
        arrays["divisors"] = divisors
        return arrays, nv

    def _ids(self, vertices: int, first: int) -> np.ndarray:
        vertices = self.vertices if vertices < 0 else vertices
        if self.index_buffer is None:
            return np.arange(first, first + vertices)
        idx = np.frombuffer(self.index_buffer.read(), _INDEX[self.index_element_size])
        if first + vertices > len(idx):
            raise Error(f"vertices: {first} + {vertices} indices, the index buffer holds {len(idx)}")
        return idx[first:first + vertices].astype(np.int64)

    def render(self, mode=None, vertices=-1, first=0, instances=-1) -> None:
        """glDrawArraysInstanced / glDrawElementsInstanced into ctx.fbo."""
        mode = self.mode if mode is None else mode
        if mode not in _MODES:
            raise NotImplementedError(f"softgl.moderngl: primitive mode {MODE_NAMES.get(mode, hex(mode))} "
                                      f"(softgl rasterizes points, lines and triangles, no adjacency or patches)")
        instances = self.instances if instances < 0 else instances
        ids = self._ids(vertices, first)
        if self.program.is_transform:
            raise Error("the program has no fragment shader: use transform()")
        restart = self.ctx.primitive_restart
        if restart == "fixed":           # the largest value of the index type (§10.3.6)
            restart = (1 << 8 * self.index_element_size) - 1
        if self.index_buffer is None:
            restart = None
        used = ids if restart is None else ids[ids != restart]
        if len(used) < {POINTS: 1, LINES: 2, LINE_LOOP: 2, LINE_STRIP: 2}.get(mode, 3) or instances == 0:
            return
        arrays, nv = self._fetch(instances, int(used.max()) + 1)
        if used.max() >= nv:
            raise Error(f"vertex {int(used.max())} is past the end of the vertex buffers ({nv} vertices)")
        draw(self.ctx, self.program, arrays, ids, mode, instances, nv, restart)

    def transform(self, buffer, mode=None, vertices=-1, first=0, instances=-1, buffer_offset=0) -> None:
        """The vertex shader's ``varyings`` of each vertex, interleaved, into ``buffer``."""
        mode = self.mode if mode is None else mode
        if isinstance(buffer, (list, tuple)):
            raise NotImplementedError("softgl.moderngl: transform into several buffers (separate capture)")
        if mode not in (POINTS, TRIANGLES):
            raise NotImplementedError(f"softgl.moderngl: transform feedback of "
                                      f"{MODE_NAMES.get(mode, hex(mode))} (POINTS and TRIANGLES only)")
        prog = self.program
        if not prog.varyings:
            raise Error("the program captures no varyings")
        instances = self.instances if instances < 0 else instances
        ids = self._ids(vertices, first)
        if mode == TRIANGLES:
            ids = ids[:3 * (len(ids) // 3)]
        if not len(ids) or instances == 0:
            return
        arrays, _ = self._fetch(instances, int(ids.max()) + 1)
        divisors = arrays.pop("divisors")
        instance = np.repeat(np.arange(instances), len(ids))
        vertex = np.tile(ids, instances)
        v = SimpleNamespace(**{k: a[instance] if k in divisors else a[vertex] for k, a in arrays.items()},
                            gl_VertexID=vertex.astype(np.int32), gl_InstanceID=instance.astype(np.int32))
        out = prog.glsl.run_vertex(v, SimpleNamespace(**uniform_values(self.ctx, prog)),
                                   capture=prog.varyings)
        columns = [np.ascontiguousarray(out[name].reshape(len(vertex), -1)).view(np.uint8)
                   for name in prog.varyings]
        buffer.write(np.concatenate(columns, axis=1).tobytes(), buffer_offset)

    def bind(self, *args, **kwargs):
        raise NotImplementedError("softgl.moderngl: VertexArray.bind (give the content to vertex_array)")

    def render_indirect(self, *args, **kwargs):
        raise NotImplementedError("softgl.moderngl: render_indirect")

    def release(self) -> None:
        """Nothing to free: the buffers own their bytes."""
