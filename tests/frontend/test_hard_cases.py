"""Hard cases of translated GLSL: integer edge values, NaN conditions, runaway loops,
out-of-range indices, jumps out of nested control flow. None may crash or hang, and a
NaN in one fragment never changes another's result."""
import numpy as np
import pytest

from tests.frontend.frontend_helpers import fragment, shade


def red(body, decls="", **uniforms):
    return shade(fragment(body, decls), uniforms)[..., 0]


def test_integer_edge_values_wrap_and_never_raise():
    body = ("  int m = -2147483647 - 1;\n  int q = m / -1; int r = m % -1; int z = 7 / (m - m);\n"
            "  uint s = 1u << 31u; int t = 1 << 31;\n"
            "  color = vec4(q == m && r == 0 && z == 0 && s == 2147483648u && t == m ? 1.0 : 0.0);")
    assert (red(body) == 1).all()


def test_nan_condition_takes_the_else_branch_per_fragment():
    body = ("  float x = uv.x < 0.5 ? k : 1.0;\n"                # NaN on the left half only
            "  if (x > 0.0) color = vec4(1.0); else color = vec4(0.5);\n"
            "  if (!(x == x)) color.g = 0.25;")
    out = shade(fragment(body, "uniform float k;"), {"k": np.float32(np.nan)})
    assert (out[:, :2, 0] == 0.5).all() and (out[:, 2:, 0] == 1.0).all()
    assert (out[:, :2, 1] == 0.25).all() and (out[:, 2:, 1] == 1.0).all()


def test_a_runaway_loop_raises_naming_its_line():
    body = "  float s = 0.0;\n  while (s >= 0.0) { s += 1.0; if (uv.x < -1.0) break; }\n  color = vec4(s);"
    with pytest.raises(RuntimeError, match="loop at line 7 ran over"):
        red(body)


def test_out_of_range_dynamic_index_reads_and_writes_stay_in_bounds():
    body = ("  float a[3] = float[3](1.0, 2.0, 3.0);\n  int i = int(uv.x * 4.0) * 10 - 12;\n"
            "  a[i] = 9.0;\n  color = vec4(a[i], a[0], a[2], 1.0);")
    out = shade(fragment(body))
    assert np.isfinite(out).all() and (out[..., 0] == 9).all()


def test_return_from_a_switch_inside_a_loop_inside_a_branch():
    decls = ("float f(float x) {\n  if (x > 0.25) {\n    for (int i = 0; i < 4; i++) {\n"
             "      switch (i) { case 2: if (x > 0.5) return float(i); break; default: continue; }\n"
             "      return -1.0;\n    }\n  }\n  return 7.0;\n}")
    out = red("  color = vec4(f(uv.x));", decls)
    assert (out[0] == [7.0, -1.0, 2.0, 2.0]).all()
