"""The fixed-function state of a draw, under GL's enum names and values (moderngl's too).

Each keyword of ``softgl.draw`` that names GL state is checked and packed here into the
small integer / float arrays the rasterizer kernels take:

- primitive modes (GL 4.6 §10.1): POINTS .. TRIANGLE_FAN;
- provoking vertex (§13.6, glProvokingVertex): FIRST_VERTEX_CONVENTION, LAST_VERTEX_CONVENTION;
- front face (§14.6.1, glFrontFace): CCW, CW;
- viewport, depth range (§13.8.1) and scissor box (§14.9.2) as integer rectangles;
- colour write mask (§17.4.2, glColorMask);
- blending (§17.3.6): glBlendFuncSeparate factors (Table 17.2), glBlendEquationSeparate
  (FUNC_ADD, FUNC_SUBTRACT, FUNC_REVERSE_SUBTRACT, MIN, MAX) and the blend colour.

Every value is accepted as its GL enum (an int) or its lower-case name ("triangle_strip",
"one_minus_src_alpha", "cw").
"""
from __future__ import annotations

import numpy as np

POINTS, LINES, LINE_LOOP, LINE_STRIP = 0x0000, 0x0001, 0x0002, 0x0003
TRIANGLES, TRIANGLE_STRIP, TRIANGLE_FAN = 0x0004, 0x0005, 0x0006
FIRST_VERTEX_CONVENTION, LAST_VERTEX_CONVENTION = 0x8E4D, 0x8E4E
CW, CCW = 0x0900, 0x0901

ZERO, ONE = 0x0000, 0x0001
SRC_COLOR, ONE_MINUS_SRC_COLOR, SRC_ALPHA, ONE_MINUS_SRC_ALPHA = 0x0300, 0x0301, 0x0302, 0x0303
DST_ALPHA, ONE_MINUS_DST_ALPHA, DST_COLOR, ONE_MINUS_DST_COLOR = 0x0304, 0x0305, 0x0306, 0x0307
SRC_ALPHA_SATURATE = 0x0308
CONSTANT_COLOR, ONE_MINUS_CONSTANT_COLOR = 0x8001, 0x8002
CONSTANT_ALPHA, ONE_MINUS_CONSTANT_ALPHA = 0x8003, 0x8004
FUNC_ADD, MIN, MAX, FUNC_SUBTRACT, FUNC_REVERSE_SUBTRACT = 0x8006, 0x8007, 0x8008, 0x800A, 0x800B

MODES = {POINTS: "points", LINES: "lines", LINE_LOOP: "line_loop", LINE_STRIP: "line_strip",
         TRIANGLES: "triangles", TRIANGLE_STRIP: "triangle_strip", TRIANGLE_FAN: "triangle_fan"}
PROVOKING = {FIRST_VERTEX_CONVENTION: "first_vertex_convention",
             LAST_VERTEX_CONVENTION: "last_vertex_convention"}
FRONT_FACES = {CCW: "ccw", CW: "cw"}
#: blend factors (Table 17.2) in the order of their kernel codes 0, 1, ...
BLEND_FACTORS = {ZERO: "zero", ONE: "one", SRC_COLOR: "src_color",
                 ONE_MINUS_SRC_COLOR: "one_minus_src_color", SRC_ALPHA: "src_alpha",
                 ONE_MINUS_SRC_ALPHA: "one_minus_src_alpha", DST_ALPHA: "dst_alpha",
                 ONE_MINUS_DST_ALPHA: "one_minus_dst_alpha", DST_COLOR: "dst_color",
                 ONE_MINUS_DST_COLOR: "one_minus_dst_color", SRC_ALPHA_SATURATE: "src_alpha_saturate",
                 CONSTANT_COLOR: "constant_color", ONE_MINUS_CONSTANT_COLOR: "one_minus_constant_color",
                 CONSTANT_ALPHA: "constant_alpha", ONE_MINUS_CONSTANT_ALPHA: "one_minus_constant_alpha"}
BLEND_EQUATIONS = {FUNC_ADD: "func_add", FUNC_SUBTRACT: "func_subtract",
                   FUNC_REVERSE_SUBTRACT: "func_reverse_subtract", MIN: "min", MAX: "max"}
#: blend= shorthands: glBlendFunc pairs
BLEND_SHORTHANDS = {"alpha": (SRC_ALPHA, ONE_MINUS_SRC_ALPHA), "additive": (ONE, ONE)}


def gl_enum(argument: str, value, table: dict) -> int:
    """The GL value of ``value`` (a GL enum of ``table`` or its lower-case name);
    ValueError naming ``argument`` and the accepted names otherwise."""
    if isinstance(value, str):
        for code, name in table.items():
            if name == value.lower():
                return code
    elif isinstance(value, (int, np.integer)) and not isinstance(value, bool) and int(value) in table:
        return int(value)
    raise ValueError(f"{argument}: expected one of {', '.join(table.values())} (or their GL "
                     f"enums), got {value!r}")


def rectangle(argument: str, value) -> tuple[int, int, int, int]:
    """(x, y, width, height) ints with width, height >= 0 (glViewport / glScissor)."""
    try:
        r = tuple(value)
    except TypeError:
        raise TypeError(f"{argument}: expected (x, y, width, height), got {value!r}") from None
    if len(r) != 4 or any(isinstance(v, bool) or not isinstance(v, (int, np.integer)) for v in r):
        raise TypeError(f"{argument}: expected 4 ints (x, y, width, height), got {value!r}")
    if r[2] < 0 or r[3] < 0:
        raise ValueError(f"{argument}: width and height must be >= 0, got {value!r}")
    return tuple(int(v) for v in r)


def depth_range(value) -> tuple[float, float]:
    """glDepthRange(n, f): both clamped to [0, 1] as GL clamps them (§13.8.1)."""
    try:
        n, f = (float(v) for v in value)
    except (TypeError, ValueError):
        raise TypeError(f"depth_range: expected (near, far) floats, got {value!r}") from None
    return min(max(n, 0.0), 1.0), min(max(f, 0.0), 1.0)


def color_mask(value) -> np.ndarray:
    """glColorMask(r, g, b, a) -> (4,) bool."""
    m = np.asarray(value)
    if m.shape != (4,) or m.dtype.kind not in "biu":
        raise ValueError(f"color_mask: expected 4 booleans (r, g, b, a), got {value!r}")
    return m.astype(bool)


def blend_state(blend, equation, color) -> tuple[np.ndarray, np.ndarray]:
    """The packed blend state: (7,) int64 ``(on, src_rgb, dst_rgb, src_a, dst_a, eq_rgb,
    eq_a)`` as kernel codes (indices into BLEND_FACTORS / BLEND_EQUATIONS), and the
    blend colour (4,) float32.

    ``blend``: None / False (off), "alpha", "additive", or glBlendFunc's (src, dst) /
    glBlendFuncSeparate's (src_rgb, dst_rgb, src_alpha, dst_alpha) factors.
    ``equation``: one glBlendEquation or an (rgb, alpha) pair.
    """
    c = np.asarray(color, np.float32)
    if c.shape != (4,):
        raise ValueError(f"blend_color: expected 4 floats (RGBA), got {color!r}")
    if isinstance(equation, (str, int, np.integer)):
        equation = (equation, equation)
    try:
        eq = [gl_enum("blend_equation", e, BLEND_EQUATIONS) for e in equation]
    except TypeError:
        raise TypeError(f"blend_equation: expected an equation or an (rgb, alpha) pair, "
                        f"got {equation!r}") from None
    if len(eq) != 2:
        raise ValueError(f"blend_equation: expected an equation or an (rgb, alpha) pair, got {equation!r}")
    if blend is None or blend is False:
        return np.zeros(7, np.int64), c
    if isinstance(blend, str):
        if blend not in BLEND_SHORTHANDS:
            raise ValueError(f"blend: expected None, 'alpha', 'additive' or GL blend factors, got {blend!r}")
        blend = BLEND_SHORTHANDS[blend]
    try:
        factors = [gl_enum("blend", f, BLEND_FACTORS) for f in blend]
    except TypeError:
        raise TypeError(f"blend: expected None, 'alpha', 'additive' or GL blend factors, got {blend!r}") from None
    if len(factors) == 2:
        factors *= 2
    if len(factors) != 4:
        raise ValueError(f"blend: expected 2 or 4 GL blend factors, got {blend!r}")
    codes = [list(BLEND_FACTORS).index(f) for f in factors]
    codes += [list(BLEND_EQUATIONS).index(e) for e in eq]
    return np.array([1] + codes, np.int64), c
