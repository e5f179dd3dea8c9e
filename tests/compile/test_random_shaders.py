"""Random small shaders from the builtin set: compiled == eager (tolerance: see test_equivalence).

Shaders are generated as Python source (so a failure prints the shader) from a typed
grammar: vec3 and float expressions over varyings, uniforms and literals, combined by
dot/normalize/mix/clamp/reflect/refract/pow/smoothstep/cross/length, arithmetic,
swizzles and constructors. Examples are derandomized, so the kernels of one run are
cached on disk for the next (each new shader costs a numba compile of a few seconds).
"""
import numpy as np
from hypothesis import Phase, assume, given, settings
from hypothesis import strategies as st

import softgl as sg

from tests.helpers.compiled import TRI_POS, TRIS, draw_both

V3_LEAVES = ["f.v_a", "f.v_b", "u.c3", "sg.vec3(0.25, -0.5, 1.0)"]
S_LEAVES = ["f.v_s[:, None]", "u.c1", "0.7", "f.v_a[:, 1:2]"]


def _v3(children_v3, children_s):
    a, b, s = children_v3, children_v3, children_s
    return st.one_of(
        st.builds(lambda x: f"sg.normalize({x})", a),
        st.builds(lambda x, y: f"sg.reflect({x}, sg.normalize({y}))", a, b),
        st.builds(lambda x, y, e: f"sg.refract(sg.normalize({x}), sg.normalize({y}), {e})", a, b,
                  st.sampled_from(["0.66", "u.c1", "1.2"])),
        st.builds(lambda x, y, w: f"sg.mix({x}, {y}, {w})", a, b, s),
        st.builds(lambda x: f"sg.clamp({x}, 0.0, 1.0)", a),
        st.builds(lambda x, y, op: f"({x} {op} {y})", a, b, st.sampled_from(["+", "-", "*"])),
        st.builds(lambda x, y: f"({x} * {y})", a, s),
        st.builds(lambda x: f"{x}[..., ::-1]", a),
        st.builds(lambda x, y: f"sg.vec3({x}, {y}[..., :2])", s, a),
        st.builds(lambda x, y: f"sg.cross({x}, {y})", a, b),
    )


def _s(children_v3, children_s):
    a, s = children_v3, children_s
    return st.one_of(
        st.builds(lambda x, y: f"sg.dot({x}, {y})", a, a),
        st.builds(lambda x: f"sg.length({x})", a),
        st.builds(lambda x, y: f"sg.smoothstep(0.1, 0.9, {x} + {y})", s, s),
        st.builds(lambda x: f"sg.pow(sg.abs({x}), 1.5)", s),
        st.builds(lambda x: f"sg.clamp({x}, -1.0, 1.0)", s),
        st.builds(lambda x, y: f"sg.max({x}, {y})", s, s),
        st.builds(lambda x: f"{x}[..., 2:3]", a),
    )


def expressions(depth):
    if depth == 0:
        return st.sampled_from(V3_LEAVES), st.sampled_from(S_LEAVES)
    v3, s = expressions(depth - 1)
    return st.one_of(v3, _v3(v3, s)), st.one_of(s, _s(v3, s))


def vs(v, u):
    return {"gl_Position": sg.vec4(v.a_pos, 0.5, 1.0), "v_a": v.a_a, "v_b": v.a_b, "v_s": v.a_s}


ATTRS = {"a_pos": TRI_POS, "a_a": np.float32([[1, 0, 0.2], [0, 1, 0], [0.3, 0, 1], [1, 1, 0]]),
         "a_b": np.float32([[0, 0, 1], [1, -0.4, 1], [0, 1, 1], [-1, 0.5, 1]]),
         "a_s": np.float32([0.0, 1.0, 0.5, 0.25])}


# no shrinking: every candidate is a new kernel (a numba compile); the failing source is printed anyway
@settings(max_examples=10, derandomize=True, deadline=None, phases=[Phase.explicit, Phase.generate])
@given(expressions(2)[0], expressions(1)[1], st.floats(0.5, 2.0, width=32))
def test_random_shader_compiled_equals_eager(v3, s, c1):
    assume("f." in v3 or "f." in s)          # the colour must depend on the fragment
    src = f"def fs(f, u):\n    return sg.vec4({v3}, {s})\n"
    scope = {"sg": sg, "np": np}
    exec(src, scope)
    uni = dict(c3=np.float32([0.2, -0.6, 0.7]), c1=np.float32(c1))
    (ce, _), (cc, _), prog = draw_both(vs, scope["fs"], ATTRS, uni, size=(24, 20))
    assert prog.compiler.failed is None, (src, prog.compiler.failed)
    np.testing.assert_allclose(cc, ce, rtol=1e-5, atol=1e-5, equal_nan=True, err_msg=src)
