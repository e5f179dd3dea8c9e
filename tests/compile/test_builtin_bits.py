"""Eager and compiled builtins agree bit for bit on tiny, denormal, ±0, huge, inf and NaN inputs.

Each pixel of one draw is its own quad with flat varyings: an input vec4 and the index of
the builtin that pixel evaluates (a per-fragment select, so one kernel covers all of
them). The two framebuffers are compared as uint32 bits, so -0.0 and +0.0 differ, and a
NaN must be a NaN on both paths.
"""
import warnings

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

import softgl as sg
from softgl.compile import CompileFallbackWarning

F = np.finfo(np.float32)
VALUES = np.float32([0.0, -0.0, 1e-45, -1e-45, 1e-40, -3e-39, F.tiny, -F.tiny, 1e-30, 1e-19, 1e-7,
                     0.5, -0.5, 1.0, -1.0, 1.5, 2.0, -2.5, 0.999, 20.0, 88.7, -103.0, 1e30, -1e30,
                     F.max, -F.max, np.inf, -np.inf, np.nan])


def _rows(values):
    zero = np.zeros_like(values)
    return np.concatenate([np.stack([values, zero, -zero, values], 1),
                           np.stack([values, values, values, zero + 1], 1),
                           np.stack([values, zero - 1, zero + 2, -values], 1),
                           np.stack([values, np.roll(values, 1), np.roll(values, 7), np.roll(values, 3)], 1)])


M = np.float32([[1, 2, 3, 4], [0, 1, 0, 0], [-1, 0, 0.5, 0], [0, 0, 0, 3]])

# (name, vec4 -> vec4); booleans become 0.0 / 1.0
FUNCTIONS = [
    ("exp", sg.exp), ("log", sg.log), ("exp2", sg.exp2), ("log2", sg.log2), ("sign", sg.sign),
    ("trunc", sg.trunc), ("round", sg.round), ("roundEven", sg.roundEven), ("sinh", sg.sinh),
    ("cosh", sg.cosh), ("tanh", sg.tanh), ("asinh", sg.asinh), ("acosh", sg.acosh), ("atanh", sg.atanh),
    ("sin", sg.sin), ("cos", sg.cos), ("tan", sg.tan), ("asin", sg.asin), ("acos", sg.acos), ("atan", sg.atan),
    ("atan2", lambda x: sg.atan(x, x[..., ::-1])), ("pow", lambda x: sg.pow(x, x[..., ::-1])),
    ("abs", sg.abs), ("floor", sg.floor), ("min", lambda x: sg.min(x, x[..., ::-1])),
    ("max", lambda x: sg.max(x, x[..., ::-1])), ("clamp", lambda x: sg.clamp(x, -1.0, x[..., ::-1])),
    ("smoothstep", lambda x: sg.smoothstep(x[..., ::-1], 2.0, x)), ("fract", sg.fract), ("sqrt", sg.sqrt),
    ("modf.fract", lambda x: sg.modf(x)[0]), ("modf.whole", lambda x: sg.modf(x)[1]),
    ("fma", lambda x: sg.fma(x, x[..., ::-1], x)),
    ("normalize3", lambda x: sg.vec4(sg.normalize(x[..., :3]), 0.0)), ("normalize4", sg.normalize),
    ("isnan", lambda x: np.where(sg.isnan(x), 1.0, 0.0)),
    ("isinf", lambda x: np.where(sg.isinf(x), 1.0, 0.0)),
    ("lessThan", lambda x: np.where(sg.lessThan(x, x[..., ::-1]), 1.0, 0.0)),
    ("equal", lambda x: np.where(sg.equal(x, -x), 1.0, 0.0)),
    ("mul", lambda x: sg.mul(M, x, kind="mat*vec")), ("mul.vec*mat", lambda x: sg.mul(x, M, kind="vec*mat")),
    ("mix.bool", lambda x: sg.mix(x, -x, sg.greaterThan(x, 0.0))),
    ("any/all/not", lambda x: sg.vec4(*(np.where(b, 1.0, 0.0) for b in (
        sg.any(sg.lessThanEqual(x, 0.5)), sg.all(sg.greaterThanEqual(x, 0.0)),
        sg.not_(sg.notEqual(x[..., :2], 1.0)))))),
    ("ceil", sg.ceil), ("mod", lambda x: sg.mod(x, x[..., ::-1])), ("inversesqrt", sg.inversesqrt),
    ("radians", sg.radians), ("degrees", sg.degrees), ("step", lambda x: sg.step(x[..., ::-1], x)),
    ("mix", lambda x: sg.mix(x, x[..., ::-1], x[..., 1:2])), ("mix.literal", lambda x: sg.mix(x, 2.0, 0.3)),
    ("smoothstep.literal", lambda x: sg.smoothstep(0.0, 1.0, x)), ("pow.literal", lambda x: sg.pow(x, 2.2)),
    ("dot/length/distance", lambda x: sg.vec4(sg.dot(x, x[..., ::-1]), sg.length(x), sg.distance(x, x[..., ::-1]),
                                              sg.length(x[..., :2]))),
    ("cross", lambda x: sg.vec4(sg.cross(x[..., :3], x[..., 1:]), 1.0)),
    ("faceforward", lambda x: sg.faceforward(x, x[..., ::-1], x)), ("reflect", lambda x: sg.reflect(x, x[..., ::-1])),
    ("refract", lambda x: sg.refract(x, x[..., ::-1], x[..., 3:])),
    ("refract.literal", lambda x: sg.refract(x, sg.normalize(x[..., ::-1]), 0.75)),
    ("vec2/vec3", lambda x: sg.vec4(sg.vec2(x[..., 3:], x[..., :1]), sg.vec3(x)[..., 1:2], 1.5)),
    ("equal.bool", lambda x: np.where(sg.notEqual(sg.lessThan(x, 0.0), sg.greaterThan(x, -1.0)), 1.0, 0.0)),
    ("derivatives", lambda x: sg.fwidth(x) + sg.dFdxCoarse(x) - sg.dFdyFine(x) * x),
    ("uniform matrix", lambda x: sg.mul(sg.transpose(M), sg.vec4(x[..., :3], 1.0), kind="mat*vec")),
]


def _draw(compile_mode, values=VALUES):
    rows = _rows(values)
    n_in, n_fn = len(rows), len(FUNCTIONS)
    xs, ys = np.meshgrid(np.arange(n_in), np.arange(n_fn))
    xs, ys = xs.ravel(), ys.ravel()
    corners = np.float32([[0, 0], [1, 0], [1, 1], [0, 1]])
    pix = np.stack([xs, ys], 1)[:, None, :] + corners[None]                     # (p, 4, 2)
    ndc = pix / np.float32([n_in, n_fn]) * 2 - 1
    pos = np.concatenate([ndc, np.zeros_like(ndc[..., :1]), np.ones_like(ndc[..., :1])], -1).reshape(-1, 4)
    inputs = np.repeat(rows[xs], 4, axis=0)
    sel = np.repeat(ys.astype(np.float32), 4)[:, None]
    base = 4 * np.arange(len(xs))[:, None]
    tris = np.concatenate([base + [0, 1, 2], base + [0, 2, 3]])

    def vs(v, u):
        return {"gl_Position": v.a_pos, "v_x": v.a_x, "v_sel": v.a_sel}

    def fs(f, u):
        out = FUNCTIONS[0][1](f.v_x)
        for j, (_, fn) in enumerate(FUNCTIONS[1:], 1):
            out = np.where(f.v_sel == np.float32(j), fn(f.v_x), out)
        return out

    fb = sg.Framebuffer(n_in, n_fn)
    fb.clear(color=(0.25, 0.25, 0.25, 0.25))
    prog = sg.Program(vs, fs, flat=("v_x", "v_sel"), compile=compile_mode)
    sg.draw(fb, prog, attributes={"a_pos": pos, "a_x": inputs, "a_sel": sel}, indices=tris,
            depth_test=False)
    return fb.color, rows, prog


def _assert_same_bits(values):
    eager, rows, _ = _draw(False, values)
    compiled, _, prog = _draw(True, values)
    assert prog.compiler.failed is None
    nan_e, nan_c = np.isnan(eager), np.isnan(compiled)
    same = np.where(nan_e | nan_c, nan_e == nan_c, eager.view(np.uint32) == compiled.view(np.uint32))
    bad = [(FUNCTIONS[j][0], rows[i].tolist(), eager[j, i].tolist(), compiled[j, i].tolist())
           for j, i in zip(*np.nonzero(~same.all(axis=-1)))]
    assert not bad, bad[:10]


def test_eager_and_compiled_agree_bit_for_bit():
    _assert_same_bits(VALUES)


@settings(max_examples=15)
@given(hnp.arrays(np.float32, len(VALUES), elements=st.floats(width=32, allow_nan=True, allow_subnormal=True)))
def test_eager_and_compiled_agree_on_any_float32(values):
    _assert_same_bits(values)          # one kernel: the inputs are flat varyings, not constants


def test_the_spec_cases_named_in_the_fidelity_audit():
    for path in (False, True):
        color, rows, _ = _draw(path)
        names = [n for n, _ in FUNCTIONS]
        neg_zero = np.flatnonzero((rows[:, 0] == 0) & np.signbit(rows[:, 0]))[0]
        assert color[names.index("sign"), neg_zero, 0].view(np.uint32) == 0          # sign(-0.0) == +0.0
        tiny = np.flatnonzero((rows[:, 0] == np.float32(1e-30)) & (rows[:, 1] == 0))[0]
        np.testing.assert_array_equal(color[names.index("normalize3"), tiny], [1, 0, 0, 0])
        two = np.flatnonzero(rows[:, 0] == 2.0)[0]
        assert color[names.index("exp"), two, 0] == np.float32(np.exp(2.0))           # correctly rounded


@pytest.mark.parametrize("fn", [sg.floatBitsToInt, lambda x: sg.frexp(x)[1], lambda x: sg.packHalf2x16(sg.vec2(x, x))],
                         ids=["floatBitsToInt", "frexp", "packHalf2x16"])
def test_integer_builtins_on_fragment_values_run_eagerly(fn):
    # the tracer has float and bool values only: an int or uint result means the eager path
    def vs(v, u):
        return {"gl_Position": v.a_pos, "v_x": v.a_x}

    def fs(f, u):
        bits = fn(f.v_x)
        return sg.vec4(np.where(bits[..., :1] == 0, 1.0, 0.5), 0.0, 0.0, 1.0)

    pos = np.float32([[-1, -1, 0, 1], [1, -1, 0, 1], [0, 1, 0, 1]])
    prog = sg.Program(vs, fs, flat=("v_x",))
    fb = sg.Framebuffer(4, 4)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        sg.draw(fb, prog, attributes={"a_pos": pos, "a_x": np.ones((3, 1), np.float32)})
    assert prog.compiler.failed is not None
    assert any(issubclass(w.category, CompileFallbackWarning) for w in caught)
