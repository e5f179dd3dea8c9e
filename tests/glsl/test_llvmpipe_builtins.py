"""Differential test: softgl's builtins against Mesa llvmpipe on random batches.

llvmpipe evaluates each expression in a vertex shader; transform feedback returns its
float32 results bit for bit. Where llvmpipe is exact (IEEE +,-,*,/, sqrt, floor,
comparisons) softgl must match it exactly. Elsewhere the tolerance below is what was
measured, with the reason: llvmpipe contracts multiply-adds into FMAs and reorders
sums (dot, reflect, mix), and evaluates transcendental functions with polynomial
approximations within GLSL's precision rules (§4.7.1), while softgl uses correctly
rounded libm results. Integer, bit, packing and relational functions are exact on both.
llvmpipe's normalize does not rescale a vector whose squared length under- or overflows
(it returns inf or 0 there); softgl's does (GLSL leaves the precision to the
implementation), so those inputs are compared with the spec, in tests/compile.
"""
import numpy as np
import pytest

import softgl as sg
from softgl.testing.llvmpipe import evaluate

N = 20000
_rng = np.random.default_rng(20261211)
A = _rng.uniform(-4, 4, (N, 3)).astype(np.float32)
B = _rng.uniform(-4, 4, (N, 3)).astype(np.float32)
E = _rng.uniform(0.2, 3.0, (N, 1)).astype(np.float32)
UA = (A / np.linalg.norm(A, axis=1, keepdims=True)).astype(np.float32)
UB = (B / np.linalg.norm(B, axis=1, keepdims=True)).astype(np.float32)
RAW, UNIT = (A, B), (UA, UB)

# (GLSL expression, inputs, softgl function, max abs error allowed; 0 means bit-exact)
CASES = [
    ("cross(a, b)", RAW, lambda a, b, e: sg.cross(a, b), 0),
    ("mod(a, b)", RAW, lambda a, b, e: sg.mod(a, b), 0),
    ("fract(a)", RAW, lambda a, b, e: sg.fract(a), 0),
    ("sqrt(abs(a))", RAW, lambda a, b, e: sg.sqrt(sg.abs(a)), 0),
    ("inversesqrt(abs(a))", RAW, lambda a, b, e: sg.inversesqrt(sg.abs(a)), 0),
    ("clamp(a, -1.0, 1.0)", RAW, lambda a, b, e: sg.clamp(a, -1.0, 1.0), 0),
    ("step(b, a)", RAW, lambda a, b, e: sg.step(b, a), 0),
    ("sign(a)", RAW, lambda a, b, e: sg.sign(a), 0),
    ("faceforward(a, b, a)", RAW, lambda a, b, e: sg.faceforward(a, b, a), 0),
    ("radians(a)", RAW, lambda a, b, e: sg.radians(a), 0),
    ("degrees(a)", RAW, lambda a, b, e: sg.degrees(a), 0),
    ("min(a, b)", RAW, lambda a, b, e: sg.min(a, b), 0),
    ("max(a, b)", RAW, lambda a, b, e: sg.max(a, b), 0),
    ("abs(a)", RAW, lambda a, b, e: sg.abs(a), 0),
    ("vec3(dot(a, b))", RAW, lambda a, b, e: np.repeat(sg.dot(a, b), 3, -1), 4e-6),
    ("vec3(length(a))", RAW, lambda a, b, e: np.repeat(sg.length(a), 3, -1), 1e-6),
    ("vec3(distance(a, b))", RAW, lambda a, b, e: np.repeat(sg.distance(a, b), 3, -1), 1e-6),
    ("normalize(a)", RAW, lambda a, b, e: sg.normalize(a), 2e-7),
    ("reflect(a, b)", UNIT, lambda a, b, e: sg.reflect(a, b), 4e-7),
    ("refract(a, b, e)", UNIT, lambda a, b, e: sg.refract(a, b, e), 5e-6),
    ("mix(a, b, e)", RAW, lambda a, b, e: sg.mix(a, b, e), 4e-6),
    ("smoothstep(-1.0, 2.0, a)", RAW, lambda a, b, e: sg.smoothstep(-1.0, 2.0, a), 2e-7),
    ("sin(a)", RAW, lambda a, b, e: sg.sin(a), 1e-7),
    ("cos(a)", RAW, lambda a, b, e: sg.cos(a), 1e-7),
    ("atan(a, b)", RAW, lambda a, b, e: sg.atan(a, b), 4e-6),
    ("atan(a)", RAW, lambda a, b, e: sg.atan(a), 4e-6),
    ("asin(a)", UNIT, lambda a, b, e: sg.asin(a), 5e-4),
    ("acos(a)", UNIT, lambda a, b, e: sg.acos(a), 2e-4),
    ("exp2(a)", RAW, lambda a, b, e: sg.exp2(a), 4e-6),
    ("log2(abs(a))", RAW, lambda a, b, e: sg.log2(sg.abs(a)), 2e-6),
    ("log(abs(a))", RAW, lambda a, b, e: sg.log(sg.abs(a)), 2e-6),
    ("sinh(a)", RAW, lambda a, b, e: sg.sinh(a), 2e-5),
    ("cosh(a)", RAW, lambda a, b, e: sg.cosh(a), 2e-5),
    ("tanh(a)", RAW, lambda a, b, e: sg.tanh(a), 3e-7),
    ("asinh(a)", RAW, lambda a, b, e: sg.asinh(a), 5e-7),
    ("acosh(abs(a) + 1.0)", RAW, lambda a, b, e: sg.acosh(sg.abs(a) + np.float32(1)), 3e-6),
    ("atanh(a * 0.99)", UNIT, lambda a, b, e: sg.atanh(a * np.float32(0.99)), 5e-7),
    ("trunc(a)", RAW, lambda a, b, e: sg.trunc(a), 0),
    ("round(a)", RAW, lambda a, b, e: sg.round(a), 0),
    ("roundEven(floor(a * 2.0) * 0.5)", RAW, lambda a, b, e: sg.roundEven(sg.floor(a * np.float32(2)) * np.float32(0.5)), 0),
    ("round(floor(a * 2.0) * 0.5)", RAW, lambda a, b, e: sg.round(sg.floor(a * np.float32(2)) * np.float32(0.5)), 0),
    ("modf(a, t)", RAW, lambda a, b, e: sg.modf(a)[0], 0),
    ("outerProduct(a, b)[2]", RAW, lambda a, b, e: sg.outerProduct(a, b)[:, 2], 0),
    ("transpose(mat3(a, b, a + b))[1]", RAW, lambda a, b, e: sg.transpose(np.stack([a, b, a + b], 1))[:, 1], 0),
    ("matrixCompMult(mat3(a, b, a), mat3(b, b, a))[2]", RAW,
     lambda a, b, e: sg.matrixCompMult(np.stack([a, b, a], 1), np.stack([b, b, a], 1))[:, 2], 0),
    ("mat3(a, b, a - b) * vec3(1.5, -2.0, 0.25)", RAW,
     lambda a, b, e: sg.mul(np.stack([a, b, a - b], 1), np.float32([1.5, -2.0, 0.25])), 0),
    ("a * mat3(a, b, a - b)", RAW, lambda a, b, e: sg.mul(a, np.stack([a, b, a - b], 1), kind="vec*mat"), 8e-6),
    ("(mat3(a, b, a - b) * mat3(b, a, b))[1]", RAW,
     lambda a, b, e: sg.mul(np.stack([a, b, a - b], 1), np.stack([b, a, b], 1), kind="mat*mat")[:, 1], 8e-6),
    ("vec3(determinant(mat3(a, b, vec3(1.0, -2.0, 0.5))))", RAW,
     lambda a, b, e: np.repeat(sg.determinant(np.stack([a, b, np.broadcast_to(np.float32([1, -2, 0.5]), a.shape)], 1)), 3, -1),
     6e-5),
    ("inverse(mat3(a, b, vec3(e)) + mat3(10.0))[0]", RAW,
     lambda a, b, e: sg.inverse(np.stack([a, b, np.repeat(e, 3, -1)], 1) + np.float32(10) * np.eye(3, dtype=np.float32))[:, 0],
     1e-6),
    ("vec3(lessThan(a, b))", RAW, lambda a, b, e: sg.lessThan(a, b).astype(np.float32), 0),
    ("vec3(greaterThanEqual(a, b))", RAW, lambda a, b, e: sg.greaterThanEqual(a, b).astype(np.float32), 0),
    ("vec3(notEqual(floor(a), floor(b)))", RAW, lambda a, b, e: sg.notEqual(sg.floor(a), sg.floor(b)).astype(np.float32), 0),
    ("vec3(any(lessThan(a, b)), all(lessThan(a, b)), not(lessThan(a, b)).x)", RAW,
     lambda a, b, e: np.concatenate([sg.any(sg.lessThan(a, b)), sg.all(sg.lessThan(a, b)),
                                     sg.not_(sg.lessThan(a, b))[:, :1]], -1).astype(np.float32), 0),
]


@pytest.mark.parametrize("expr,inputs,fn,tol", CASES, ids=[c[0] for c in CASES])
def test_builtin_matches_llvmpipe(gl, expr, inputs, fn, tol):
    a, b = inputs
    expected = evaluate(expr, {"a": a, "b": b, "e": E}, components=3, prelude="vec3 t;")
    got = fn(a, b, E)
    assert got.dtype == np.float32
    if tol == 0:
        np.testing.assert_array_equal(got, expected)
    else:
        np.testing.assert_allclose(got, expected, rtol=0, atol=tol)


def test_refract_total_internal_reflection_is_zero_on_llvmpipe_too(gl):
    # Where k < 0 both give exactly zero: the shared, spec-defined part of refract.
    got = sg.refract(UA, UB, E)
    expected = evaluate("refract(a, b, e)", {"a": UA, "b": UB, "e": E}, components=3)
    tir = (expected == 0).all(axis=1)
    assert tir.sum() > 1000
    assert (got[tir] == 0).all()


def test_fma_matches_llvmpipe(gl):
    c = _rng.uniform(-4, 4, (N, 3)).astype(np.float32)
    expected = evaluate("fma(a, b, c)", {"a": A, "b": B, "c": c}, components=3, version=400)
    # one ulp of the largest results: llvmpipe may round the product before the add
    np.testing.assert_allclose(sg.fma(A, B, c), expected, rtol=0, atol=4e-6)


I32 = _rng.integers(-2**31, 2**31, (N, 3)).astype(np.int32)
J32 = _rng.integers(-2**31, 2**31, (N, 3)).astype(np.int32)
SMALL = _rng.integers(-40, 40, (N, 3)).astype(np.int32)
U32, V32 = I32.view(np.uint32), J32.view(np.uint32)
OFFSET, BITS = _rng.integers(0, 17, (N, 1)).astype(np.int32), _rng.integers(0, 16, (N, 1)).astype(np.int32)
CARRY = """uvec3 carry(uvec3 x, uvec3 y) { uvec3 c; uaddCarry(x, y, c); return c; }
uvec3 borrow(uvec3 x, uvec3 y) { uvec3 b; usubBorrow(x, y, b); return b; }
uvec3 umsb(uvec3 x, uvec3 y) { uvec3 m, l; umulExtended(x, y, m, l); return m; }
ivec3 imsb(ivec3 x, ivec3 y) { ivec3 m, l; imulExtended(x, y, m, l); return m; }
ivec3 iexp(vec3 x) { ivec3 e; frexp(x, e); return e; }"""

# (GLSL expression, inputs, softgl result, dtype of the result): all exact
INTEGER_CASES = [
    ("abs(a)", {"a": I32}, lambda: sg.abs(I32), "int32"),
    ("sign(a)", {"a": I32}, lambda: sg.sign(I32), "int32"),
    ("min(a, b)", {"a": I32, "b": J32}, lambda: sg.min(I32, J32), "int32"),
    ("max(a, b)", {"a": U32, "b": V32}, lambda: sg.max(U32, V32), "uint32"),
    ("clamp(a, -20, 20)", {"a": SMALL}, lambda: sg.clamp(SMALL, -20, 20), "int32"),
    ("clamp(a, 5u, 0x80000000u)", {"a": U32}, lambda: sg.clamp(U32, np.uint32(5), np.uint32(2**31)), "uint32"),
    ("mix(a, b, lessThan(a, b))", {"a": I32, "b": J32}, lambda: sg.mix(I32, J32, sg.lessThan(I32, J32)), "int32"),
    ("ivec3(equal(a, b + 1)) + ivec3(lessThanEqual(a, b)) * 2", {"a": SMALL, "b": SMALL[::-1]},
     lambda: sg.equal(SMALL, SMALL[::-1] + 1).astype(np.int32) + sg.lessThanEqual(SMALL, SMALL[::-1]).astype(np.int32) * 2,
     "int32"),
    ("uaddCarry(a, b, t)", {"a": U32, "b": V32}, lambda: sg.uaddCarry(U32, V32)[0], "uint32"),
    ("carry(a, b)", {"a": U32, "b": V32}, lambda: sg.uaddCarry(U32, V32)[1], "uint32"),
    ("usubBorrow(a, b, t)", {"a": U32, "b": V32}, lambda: sg.usubBorrow(U32, V32)[0], "uint32"),
    ("borrow(a, b)", {"a": U32, "b": V32}, lambda: sg.usubBorrow(U32, V32)[1], "uint32"),
    ("umsb(a, b)", {"a": U32, "b": V32}, lambda: sg.umulExtended(U32, V32)[0], "uint32"),
    ("imsb(a, b)", {"a": I32, "b": J32}, lambda: sg.imulExtended(I32, J32)[0], "int32"),
    ("bitfieldExtract(a, o, n)", {"a": I32, "o": OFFSET, "n": BITS}, lambda: sg.bitfieldExtract(I32, OFFSET, BITS), "int32"),
    ("bitfieldExtract(a, o, n)", {"a": U32, "o": OFFSET, "n": BITS}, lambda: sg.bitfieldExtract(U32, OFFSET, BITS), "uint32"),
    ("bitfieldInsert(a, b, o, n)", {"a": I32, "b": J32, "o": OFFSET, "n": BITS},
     lambda: sg.bitfieldInsert(I32, J32, OFFSET, BITS), "int32"),
    ("bitfieldReverse(a)", {"a": U32}, lambda: sg.bitfieldReverse(U32), "uint32"),
    ("bitCount(a)", {"a": I32}, lambda: sg.bitCount(I32), "int32"),
    ("findLSB(a)", {"a": U32}, lambda: sg.findLSB(U32), "int32"),
    ("findMSB(a)", {"a": I32}, lambda: sg.findMSB(I32), "int32"),
    ("findMSB(a)", {"a": U32}, lambda: sg.findMSB(U32), "int32"),
    ("floatBitsToInt(x)", {"x": A}, lambda: sg.floatBitsToInt(A), "int32"),
    ("floatBitsToUint(x)", {"x": A}, lambda: sg.floatBitsToUint(A), "uint32"),
    ("iexp(x)", {"x": A}, lambda: sg.frexp(A)[1], "int32"),
    ("uvec3(packUnorm2x16(x.xy), packSnorm2x16(x.yz * 0.3), packHalf2x16(x.zx * 1000.0))", {"x": A},
     lambda: np.concatenate([sg.packUnorm2x16(A[:, :2]), sg.packSnorm2x16(A[:, 1:] * np.float32(0.3)),
                             sg.packHalf2x16(A[:, ::-2] * np.float32(1000))], -1), "uint32"),
    ("uvec3(packUnorm4x8(vec4(x, 0.5)), packSnorm4x8(vec4(x * 0.25, -0.7)), 0u)", {"x": A},
     lambda: np.concatenate([sg.packUnorm4x8(sg.vec4(A, 0.5)), sg.packSnorm4x8(sg.vec4(A * np.float32(0.25), -0.7)),
                             np.zeros((N, 1), np.uint32)], -1), "uint32"),
]


@pytest.mark.parametrize("expr,inputs,fn,dtype", INTEGER_CASES, ids=[c[0] for c in INTEGER_CASES])
def test_integer_and_bit_builtins_match_llvmpipe_exactly(gl, expr, inputs, fn, dtype):
    expected = evaluate(expr, inputs, components=3, result=dtype, version=450,
                        prelude=CARRY + "\nuvec3 t;")
    got = fn()
    assert got.dtype == np.dtype(dtype)
    np.testing.assert_array_equal(got, expected)


def test_unpack_and_bit_casts_match_llvmpipe(gl):
    words = U32[:, :1]
    for expr, got in [("vec3(unpackUnorm2x16(w), 0.0)", sg.unpackUnorm2x16(words)),
                      ("vec3(unpackSnorm2x16(w), 0.0)", sg.unpackSnorm2x16(words)),
                      ("vec3(unpackHalf2x16(w & 0x7bff7bffu), 0.0)", sg.unpackHalf2x16(words & np.uint32(0x7BFF7BFF))),
                      ("unpackUnorm4x8(w).xyz", sg.unpackUnorm4x8(words)[:, :3]),
                      ("unpackSnorm4x8(w).yzw", sg.unpackSnorm4x8(words)[:, 1:]),
                      ("vec3(uintBitsToFloat(w & 0x7f7fffffu))", np.repeat(sg.uintBitsToFloat(words & np.uint32(0x7F7FFFFF)), 3, -1))]:
        expected = evaluate(expr, {"w": words}, components=3, version=420)
        if got.shape[-1] == 2:
            got = np.concatenate([got, np.zeros_like(got[:, :1])], -1)
        np.testing.assert_allclose(got, expected, rtol=0, atol=0 if "Half" in expr or "Bits" in expr else 1e-7,
                                   err_msg=expr)


def test_min_max_clamp_smoothstep_return_the_number_beside_a_nan_as_llvmpipe(gl):
    specials = np.float32([np.nan, -np.inf, np.inf, -0.0, 0.0, 0.5, -42.0])
    a, b = (np.stack(np.meshgrid(specials, specials), -1).reshape(-1, 2)[:, k:k + 1].repeat(3, 1) for k in (0, 1))
    for expr, got in [("min(a, b)", sg.min(a, b)), ("max(a, b)", sg.max(a, b)),
                      ("clamp(a, vec3(-1.0), b)", sg.clamp(a, -1.0, b)), ("clamp(vec3(0.25), a, b)", sg.clamp(0.25, a, b)),
                      ("smoothstep(0.0, 1.0, a)", sg.smoothstep(0.0, 1.0, a))]:
        expected = evaluate(expr, {"a": a, "b": b}, components=3)
        np.testing.assert_array_equal(got, expected, err_msg=expr)
