"""Derivative functions, GLSL 4.60 §8.14.1, and the fragment stage they live in.

GL shades fragments in 2x2 quads; a derivative is a difference between fragments of a
quad. softgl's rasterizer hands a fragment shader arrays whose first axis is quad-major:
fragments ``4q .. 4q+3`` are quad ``q``, laid out as

    index 4q+2: (x, y+1)   index 4q+3: (x+1, y+1)
    index 4q+0: (x, y)     index 4q+1: (x+1, y)

with (x, y) even window coordinates. Helper fragments (outside the primitive) are
shaded so that every quad is complete; they never write to the framebuffer.

§8.14.1 defines two precisions. *Fine* (``dFdxFine``, ``dFdyFine``): dFdx is the
difference along the fragment's own row, dFdy along its own column,

    dFdxFine = p[row, x+1] - p[row, x]        (rows: fragments 0, 1 and 2, 3)
    dFdyFine = p[y+1, column] - p[y, column]  (columns: fragments 0, 2 and 1, 3)

*Coarse* (``dFdxCoarse``, ``dFdyCoarse``): one value per quad, here from its bottom-left
fragment: ``dFdx = p[4q+1] - p[4q]``, ``dFdy = p[4q+2] - p[4q]``. ``fwidthFine`` and
``fwidthCoarse`` are ``abs(dFdx) + abs(dFdy)`` of that precision. Plain ``dFdx``,
``dFdy`` and ``fwidth`` take the precision of the draw (``Program(derivatives=...)``,
"fine" by default). Mesa llvmpipe computes every one of them fine, dFdxCoarse included
(measured: tests/raster/test_derivatives.py), so "fine" reproduces llvmpipe whichever a
shader calls, and "coarse" is the other implementation GLSL allows for plain dFdx.
:data:`DIFFERENCES` is the one table of these taps; the compiler (softgl.compile) reads it too.

The implicit level of detail of ``texture()`` is not a shader derivative: as on llvmpipe,
it is taken once per quad from the coarse differences (softgl.texture.lookup).

The rasterizer enters :func:`fragment_stage` around each fragment-shader call;
``texture()`` asks :func:`in_fragment_stage` whether it may take implicit derivatives
(outside one it samples level 0, as a vertex shader does). This module sits below both
the texture and the raster layers, so neither imports the other.
"""
from __future__ import annotations

import contextlib
import contextvars

import numpy as np

from ._args import as_float32, quiet
from .trace import Traced, traceable

#: The precisions of §8.14.1 that ``derivatives=`` names.
PRECISIONS = ("fine", "coarse")
#: (axis, precision) -> (minuend, subtrahend): fragment j of a quad gets
#: p[minuend[j]] - p[subtrahend[j]] (quad-major indices, see the module docstring).
DIFFERENCES = {("x", "fine"): ((1, 1, 3, 3), (0, 0, 2, 2)),
               ("y", "fine"): ((2, 3, 2, 3), (0, 1, 0, 1)),
               ("x", "coarse"): ((1, 1, 1, 1), (0, 0, 0, 0)),
               ("y", "coarse"): ((2, 2, 2, 2), (0, 0, 0, 0))}

_stage: contextvars.ContextVar[int | None] = contextvars.ContextVar("softgl_fragment_stage",
                                                                    default=None)
_precision: contextvars.ContextVar[str] = contextvars.ContextVar("softgl_derivatives",
                                                                 default="fine")


def check_precision(name: str, value) -> str:
    """``value`` if it is one of :data:`PRECISIONS`; else ValueError / TypeError naming ``name``."""
    if not isinstance(value, str):
        raise TypeError(f"{name}: expected 'fine' or 'coarse', got {type(value).__name__}")
    if value not in PRECISIONS:
        raise ValueError(f"{name}: expected 'fine' or 'coarse', got {value!r}")
    return value


@contextlib.contextmanager
def derivative_precision(derivatives: str):
    """Make plain dFdx / dFdy / fwidth use ``derivatives`` ("fine" or "coarse") within."""
    token = _precision.set(check_precision("derivatives", derivatives))
    try:
        yield
    finally:
        _precision.reset(token)


def current_precision() -> str:
    """The precision plain dFdx / dFdy / fwidth use here ("fine" unless set)."""
    return _precision.get()


@contextlib.contextmanager
def fragment_stage(n_fragments: int, derivatives: str = "fine"):
    """Mark a fragment-shader call over ``n_fragments`` quad-major fragments (a multiple of 4)
    whose plain derivatives are ``derivatives`` ("fine", as llvmpipe, or "coarse")."""
    if n_fragments % 4:
        raise ValueError(f"n_fragments: expected a multiple of 4 (whole 2x2 quads), got {n_fragments}")
    with derivative_precision(derivatives):
        token = _stage.set(n_fragments)
        try:
            yield
        finally:
            _stage.reset(token)


def in_fragment_stage() -> bool:
    """True inside a fragment-shader call made by the rasterizer."""
    return _stage.get() is not None


def _difference(name: str, p, axis: str, precision: str) -> np.ndarray:
    """p[minuend] - p[subtrahend] per quad (:data:`DIFFERENCES`), same shape as ``p``.

    Traced (softgl.compile), the difference is a node of the kernel, which reads the same
    taps from :data:`DIFFERENCES`.
    """
    if isinstance(p, Traced):
        return as_float32("p", p).quad_difference(axis, precision)
    n = _stage.get()
    if n is None:
        raise ValueError(f"{name}: derivatives exist only inside a fragment shader (GLSL §8.14.1)")
    a = as_float32("p", p)
    if a.ndim == 0 or a.shape[0] != n:
        shape = a.shape if a.ndim else "a scalar"
        raise ValueError(f"{name}: p must be a per-fragment array of first axis {n}, got {shape}")
    q = a.reshape((n // 4, 4) + a.shape[1:])
    minuend, subtrahend = DIFFERENCES[axis, precision]
    with quiet():
        d = q[:, list(minuend)] - q[:, list(subtrahend)]
    return d.reshape(a.shape)


@traceable
def dFdx(p):
    """Derivative of a per-fragment value along window x (§8.14.1) at the draw's precision."""
    return _difference("dFdx", p, "x", current_precision())


@traceable
def dFdy(p):
    """Derivative of a per-fragment value along window y (§8.14.1) at the draw's precision."""
    return _difference("dFdy", p, "y", current_precision())


@traceable
def dFdxFine(p):
    """Fine derivative along x: the difference along the fragment's own quad row (§8.14.1)."""
    return _difference("dFdxFine", p, "x", "fine")


@traceable
def dFdyFine(p):
    """Fine derivative along y: the difference along the fragment's own quad column (§8.14.1)."""
    return _difference("dFdyFine", p, "y", "fine")


@traceable
def dFdxCoarse(p):
    """Coarse derivative along x: one value per quad, from its bottom row (§8.14.1)."""
    return _difference("dFdxCoarse", p, "x", "coarse")


@traceable
def dFdyCoarse(p):
    """Coarse derivative along y: one value per quad, from its left column (§8.14.1)."""
    return _difference("dFdyCoarse", p, "y", "coarse")


def _width(p, dx, dy):
    with quiet():
        return np.abs(dx(p)) + np.abs(dy(p))


@traceable
def fwidth(p):
    """``abs(dFdx(p)) + abs(dFdy(p))`` (§8.14.1)."""
    return _width(p, dFdx, dFdy)


@traceable
def fwidthFine(p):
    """``abs(dFdxFine(p)) + abs(dFdyFine(p))`` (§8.14.1)."""
    return _width(p, dFdxFine, dFdyFine)


@traceable
def fwidthCoarse(p):
    """``abs(dFdxCoarse(p)) + abs(dFdyCoarse(p))`` (§8.14.1)."""
    return _width(p, dFdxCoarse, dFdyCoarse)
