"""The vertex stage (GL 4.6 §11.1): one vertex-shader call over all vertices as arrays.

The shader's outputs are checked here, at the public boundary, and packed for the rest
of the pipeline: positions as float64 clip coordinates, the interpolated varyings as
columns of one float32 matrix (``noperspective`` ones premultiplied by the vertex's clip w,
see program._WindowLinear), the ``flat`` ones kept aside (they are never interpolated).
"""
from __future__ import annotations

from dataclasses import dataclass
from types import SimpleNamespace

import numpy as np


@dataclass
class Varying:
    """Where one varying lives: columns ``start:start + size`` of its matrix, its shape per vertex."""
    name: str
    start: int
    shape: tuple


@dataclass
class VertexOutput:
    """The vertex stage's result for ``n`` vertices.

    position: (n, 4) float64 clip coordinates.
    smooth: (n, C) float32, the interpolated varyings side by side (layout ``smooth_layout``).
    flat: (n, F) float32, the flat varyings (layout ``flat_layout``).
    clip_distance: (n, P) float64, ``gl_ClipDistance`` as written (P = 0 when not written).
    point_size: (n,) float64 ``gl_PointSize`` as written, or None.
    """
    n: int
    position: np.ndarray
    smooth: np.ndarray
    smooth_layout: list
    flat: np.ndarray
    flat_layout: list
    clip_distance: np.ndarray
    point_size: np.ndarray | None = None


def _count(name: str, value, low: int) -> int:
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < low:
        raise ValueError(f"{name}: expected an int >= {low}, got {value!r}")
    return int(value)


def _attributes(attributes, instances: int, divisors, vertices) -> tuple[SimpleNamespace, int, int]:
    """The vertex shader's ``v`` for every vertex of every instance (§10.3.5, §11.1.3.9):
    vertex k of instance j reads element k of a per-vertex attribute and element
    j // divisor of a per-instance one. Returns (v, vertices per instance, all vertices)."""
    if not isinstance(attributes, dict) or not (attributes or vertices is not None):
        raise ValueError("attributes: expected a non-empty dict of name -> (n, ...) array "
                         "(or give vertices= for a draw without attributes)")
    divisors = dict(divisors or {})
    unknown = [k for k in divisors if k not in attributes]
    if unknown:
        raise ValueError(f"divisors: {unknown} are not attributes")
    arrays, n = {}, None if vertices is None else _count("vertices", vertices, 0)
    per_instance = {}
    for name, value in attributes.items():
        a = np.asarray(value)
        if a.dtype.kind not in "fiub" or a.ndim == 0:
            raise TypeError(f"attributes[{name!r}]: expected a numeric (n, ...) array, "
                            f"got dtype {a.dtype} shape {a.shape}")
        if name in divisors:
            d = _count(f"divisors[{name!r}]", divisors[name], 1)
            if len(a) < -(-instances // d):
                raise ValueError(f"attributes[{name!r}]: {len(a)} values for {instances} "
                                 f"instances with divisor {d}")
            per_instance[name] = a[np.arange(instances) // d]
            continue
        if n is not None and len(a) != n:
            raise ValueError(f"attributes[{name!r}]: has {len(a)} vertices, other attributes "
                             f"(or vertices=) {n}")
        arrays[name], n = a, len(a)
    if n is None:
        raise ValueError("attributes: every attribute is per instance; give vertices= (the count per instance)")
    if instances != 1:
        arrays = {k: np.tile(a, (instances,) + (1,) * (a.ndim - 1)) for k, a in arrays.items()}
    arrays.update({k: np.repeat(a, n, axis=0) for k, a in per_instance.items()})
    arrays["gl_VertexID"] = np.tile(np.arange(n, dtype=np.int32), instances)
    arrays["gl_InstanceID"] = np.repeat(np.arange(instances, dtype=np.int32), n)
    return SimpleNamespace(**arrays), n, n * instances


def _pack(outputs: dict, names, n: int) -> tuple[np.ndarray, list]:
    columns, layout, start = [], [], 0
    for name in names:
        a = np.asarray(outputs[name])
        if a.dtype.kind not in "fiub" or a.ndim == 0 or len(a) != n:
            raise ValueError(f"vertex shader output {name!r}: expected a numeric (n, ...) array "
                             f"with n = {n} vertices, got dtype {a.dtype} shape {a.shape}")
        flat = a.reshape(n, -1).astype(np.float32)
        columns.append(flat)
        layout.append(Varying(name, start, a.shape[1:]))
        start += flat.shape[1]
    matrix = np.concatenate(columns, axis=1) if columns else np.zeros((n, 0), np.float32)
    return np.ascontiguousarray(matrix), layout


def run_vertex_stage(program, attributes, uniforms, instances: int = 1, divisors=None,
                     vertices=None) -> tuple[VertexOutput, int]:
    """Call ``program.vertex(v, u)`` once over every vertex of every instance and check
    and pack what it returns; also return the vertex count per instance.

    ``v`` holds the attributes and ``gl_VertexID``, ``gl_InstanceID`` (n,) int32
    (§11.1.3.9: the vertex's element index and its instance)."""
    v, per_instance, n = _attributes(attributes, _count("instances", instances, 0), divisors, vertices)
    outputs = program.vertex(v, uniforms)
    if not isinstance(outputs, dict) or "gl_Position" not in outputs:
        raise ValueError("vertex shader: must return a dict with 'gl_Position' (n, 4)")
    position = np.asarray(outputs["gl_Position"])
    if position.shape != (n, 4) or position.dtype.kind not in "fiu":
        raise ValueError(f"vertex shader gl_Position: expected a numeric ({n}, 4) array, "
                         f"got dtype {position.dtype} shape {position.shape}")
    clip = np.asarray(outputs.get("gl_ClipDistance", np.zeros((n, 0))), np.float64)
    if clip.ndim != 2 or len(clip) != n:
        raise ValueError(f"vertex shader gl_ClipDistance: expected an ({n}, P) array, got shape {clip.shape}")
    point_size = None
    if "gl_PointSize" in outputs:
        point_size = np.asarray(outputs["gl_PointSize"], np.float64)
        if point_size.size != n:
            raise ValueError(f"vertex shader gl_PointSize: expected ({n},) or ({n}, 1), got shape {point_size.shape}")
        point_size = point_size.reshape(n)
    varyings = [k for k in outputs if k not in ("gl_Position", "gl_ClipDistance", "gl_PointSize")]
    for name in varyings:
        if name.startswith("gl_") or name == "discard" or not name.isidentifier():
            raise ValueError(f"vertex shader output {name!r}: not a valid varying name")
    missing = [k for k in program.flat if k not in outputs]
    if missing:
        raise ValueError(f"Program flat: varyings {missing} are not vertex shader outputs")
    missing = [k for k in program.noperspective if k not in outputs]
    if missing:
        raise ValueError(f"Program noperspective: varyings {missing} are not vertex shader outputs")
    w = position[:, 3].astype(np.float64)
    for k in program.noperspective:        # premultiplied by w (program._WindowLinear)
        a = np.asarray(outputs[k])
        outputs = dict(outputs, **{k: a * w.reshape((-1,) + (1,) * (a.ndim - 1)) if len(a) == n else a})
    smooth, smooth_layout = _pack(outputs, [k for k in varyings if k not in program.flat], n)
    flat, flat_layout = _pack(outputs, list(program.flat), n)
    return (VertexOutput(n, position.astype(np.float64), smooth, smooth_layout, flat, flat_layout, clip,
                         point_size), per_instance)
