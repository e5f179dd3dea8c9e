"""GLSL 4.60 builtins as vectorized float32 numpy functions, one module per spec chapter."""
from .angle_trig import acos, asin, atan, cos, degrees, radians, sin, tan
from .common import abs, ceil, clamp, floor, fract, max, min, mix, mod, sign, smoothstep, step
from .constructors import vec2, vec3, vec4
from .derivatives import (dFdx, dFdxCoarse, dFdxFine, dFdy, dFdyCoarse, dFdyFine, fragment_stage, fwidth,
                          fwidthCoarse, fwidthFine, in_fragment_stage)
from .exponential import exp, exp2, inversesqrt, log, log2, pow, sqrt
from .geometric import cross, distance, dot, faceforward, length, normalize, reflect, refract

__all__ = [
    "acos", "asin", "atan", "cos", "degrees", "radians", "sin", "tan",
    "abs", "ceil", "clamp", "floor", "fract", "max", "min", "mix", "mod", "sign", "smoothstep", "step",
    "vec2", "vec3", "vec4", "dFdx", "dFdy", "fwidth", "dFdxFine", "dFdyFine", "dFdxCoarse",
    "dFdyCoarse", "fwidthFine", "fwidthCoarse", "fragment_stage", "in_fragment_stage",
    "exp", "exp2", "inversesqrt", "log", "log2", "pow", "sqrt",
    "cross", "distance", "dot", "faceforward", "length", "normalize", "reflect", "refract",
]
