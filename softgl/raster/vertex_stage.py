"""The vertex stage (GL 4.6 §11.1): one vertex-shader call over all vertices as arrays.

The shader's outputs are checked here, at the public boundary, and packed for the rest
of the pipeline: positions as float64 clip coordinates, the interpolated varyings as
columns of one float32 matrix, the ``flat`` ones kept aside (they are never interpolated).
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
    """
    n: int
    position: np.ndarray
    smooth: np.ndarray
    smooth_layout: list
    flat: np.ndarray
    flat_layout: list
    clip_distance: np.ndarray


def _attributes(attributes) -> tuple[SimpleNamespace, int]:
    if not isinstance(attributes, dict) or not attributes:
        raise ValueError("attributes: expected a non-empty dict of name -> (n, ...) array")
    arrays, n = {}, None
    for name, value in attributes.items():
        a = np.asarray(value)
        if a.dtype.kind not in "fiub" or a.ndim == 0:
            raise TypeError(f"attributes[{name!r}]: expected a numeric (n, ...) array, "
                            f"got dtype {a.dtype} shape {a.shape}")
        if n is not None and len(a) != n:
            raise ValueError(f"attributes[{name!r}]: has {len(a)} vertices, other attributes {n}")
        arrays[name], n = a, len(a)
    return SimpleNamespace(**arrays), n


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


def run_vertex_stage(program, attributes, uniforms) -> VertexOutput:
    """Call ``program.vertex(v, u)`` once and check and pack what it returns."""
    v, n = _attributes(attributes)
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
    varyings = [k for k in outputs if k not in ("gl_Position", "gl_ClipDistance")]
    for name in varyings:
        if name.startswith("gl_") or name == "discard" or not name.isidentifier():
            raise ValueError(f"vertex shader output {name!r}: not a valid varying name")
    missing = [k for k in program.flat if k not in outputs]
    if missing:
        raise ValueError(f"Program flat: varyings {missing} are not vertex shader outputs")
    smooth, smooth_layout = _pack(outputs, [k for k in varyings if k not in program.flat], n)
    flat, flat_layout = _pack(outputs, list(program.flat), n)
    return VertexOutput(n, position.astype(np.float64), smooth, smooth_layout, flat, flat_layout, clip)
