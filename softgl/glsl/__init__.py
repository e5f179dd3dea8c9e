"""GLSL 4.60 builtins as vectorized numpy functions, one module per spec section.

GLSL's ``not`` is a Python keyword: it is ``not_`` here.
"""
from .angle_trig import acos, acosh, asin, asinh, atan, atanh, cos, cosh, degrees, radians, sin, sinh, tan, tanh
from .common import (abs, ceil, clamp, floatBitsToInt, floatBitsToUint, floor, fma, fract, frexp,
                     intBitsToFloat, isinf, isnan, ldexp, max, min, mix, mod, modf, round, roundEven,
                     sign, smoothstep, step, trunc, uintBitsToFloat)
from .constructors import vec2, vec3, vec4
from .derivatives import (dFdx, dFdxCoarse, dFdxFine, dFdy, dFdyCoarse, dFdyFine, fragment_stage, fwidth,
                          fwidthCoarse, fwidthFine, in_fragment_stage)
from .exponential import exp, exp2, inversesqrt, log, log2, pow, sqrt
from .geometric import cross, distance, dot, faceforward, length, normalize, reflect, refract
from .integer import (bitCount, bitfieldExtract, bitfieldInsert, bitfieldReverse, findLSB, findMSB,
                      imulExtended, uaddCarry, umulExtended, usubBorrow)
from .matrix import determinant, inverse, matrixCompMult, mul, outerProduct, transpose
from .packing import (packHalf2x16, packSnorm2x16, packSnorm4x8, packUnorm2x16, packUnorm4x8,
                      unpackHalf2x16, unpackSnorm2x16, unpackSnorm4x8, unpackUnorm2x16, unpackUnorm4x8)
from .vector_relational import (all, any, equal, greaterThan, greaterThanEqual, lessThan, lessThanEqual,
                                not_, notEqual)

__all__ = [
    "acos", "acosh", "asin", "asinh", "atan", "atanh", "cos", "cosh", "degrees", "radians", "sin", "sinh",
    "tan", "tanh",
    "abs", "ceil", "clamp", "floatBitsToInt", "floatBitsToUint", "floor", "fma", "fract", "frexp",
    "intBitsToFloat", "isinf", "isnan", "ldexp", "max", "min", "mix", "mod", "modf", "round", "roundEven",
    "sign", "smoothstep", "step", "trunc", "uintBitsToFloat",
    "vec2", "vec3", "vec4", "dFdx", "dFdy", "fwidth", "dFdxFine", "dFdyFine", "dFdxCoarse",
    "dFdyCoarse", "fwidthFine", "fwidthCoarse", "fragment_stage", "in_fragment_stage",
    "exp", "exp2", "inversesqrt", "log", "log2", "pow", "sqrt",
    "cross", "distance", "dot", "faceforward", "length", "normalize", "reflect", "refract",
    "bitCount", "bitfieldExtract", "bitfieldInsert", "bitfieldReverse", "findLSB", "findMSB",
    "imulExtended", "uaddCarry", "umulExtended", "usubBorrow",
    "determinant", "inverse", "matrixCompMult", "mul", "outerProduct", "transpose",
    "packHalf2x16", "packSnorm2x16", "packSnorm4x8", "packUnorm2x16", "packUnorm4x8",
    "unpackHalf2x16", "unpackSnorm2x16", "unpackSnorm4x8", "unpackUnorm2x16", "unpackUnorm4x8",
    "all", "any", "equal", "greaterThan", "greaterThanEqual", "lessThan", "lessThanEqual", "not_", "notEqual",
]
