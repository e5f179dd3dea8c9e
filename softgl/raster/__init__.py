"""The rasterization pipeline (GL 4.6 §10-§17): Framebuffer, Program, draw.

See draw.py for the stages and the files that implement them.
"""
from .blend import BLEND_MODES
from .depth import ALWAYS, DEPTH_FUNCS, EQUAL, GEQUAL, GREATER, LEQUAL, LESS, NEVER, NOTEQUAL
from .draw import draw
from .framebuffer import RGBA8, RGBA16F, RGBA32F, Framebuffer
from .program import Program
from .state import (CCW, CONSTANT_ALPHA, CONSTANT_COLOR, CW, DST_ALPHA, DST_COLOR,
                    FIRST_VERTEX_CONVENTION, FUNC_ADD, FUNC_REVERSE_SUBTRACT, FUNC_SUBTRACT,
                    LAST_VERTEX_CONVENTION, LINE_LOOP, LINE_STRIP, LINES, MAX, MIN, ONE,
                    ONE_MINUS_CONSTANT_ALPHA, ONE_MINUS_CONSTANT_COLOR, ONE_MINUS_DST_ALPHA,
                    ONE_MINUS_DST_COLOR, ONE_MINUS_SRC_ALPHA, ONE_MINUS_SRC_COLOR, POINTS,
                    SRC_ALPHA, SRC_ALPHA_SATURATE, SRC_COLOR, TRIANGLE_FAN, TRIANGLE_STRIP,
                    TRIANGLES, ZERO)

__all__ = ["Framebuffer", "Program", "draw", "BLEND_MODES", "DEPTH_FUNCS",
           "NEVER", "LESS", "EQUAL", "LEQUAL", "GREATER", "NOTEQUAL", "GEQUAL", "ALWAYS",
           "RGBA8", "RGBA16F", "RGBA32F",
           "POINTS", "LINES", "LINE_LOOP", "LINE_STRIP", "TRIANGLES", "TRIANGLE_STRIP",
           "TRIANGLE_FAN", "FIRST_VERTEX_CONVENTION", "LAST_VERTEX_CONVENTION", "CW", "CCW",
           "ZERO", "ONE", "SRC_COLOR", "ONE_MINUS_SRC_COLOR", "SRC_ALPHA", "ONE_MINUS_SRC_ALPHA",
           "DST_ALPHA", "ONE_MINUS_DST_ALPHA", "DST_COLOR", "ONE_MINUS_DST_COLOR",
           "SRC_ALPHA_SATURATE", "CONSTANT_COLOR", "ONE_MINUS_CONSTANT_COLOR", "CONSTANT_ALPHA",
           "ONE_MINUS_CONSTANT_ALPHA", "FUNC_ADD", "FUNC_SUBTRACT", "FUNC_REVERSE_SUBTRACT",
           "MIN", "MAX"]
