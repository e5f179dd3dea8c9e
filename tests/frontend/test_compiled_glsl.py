"""GLSL programs through the fused-kernel compiler: the same pixels as the eager path."""
import warnings

import numpy as np
import pytest

import softgl as sg
from softgl.compile import CompileFallbackWarning
from tests.frontend.frontend_helpers import fragment, shade

TEX = sg.sampler2D(sg.Texture2D(np.random.default_rng(1).random((16, 16, 4)).astype(np.float32), mipmaps=True))

SHADERS = {
    "arithmetic": ("  vec3 n = normalize(vec3(uv - 0.5, 0.25));\n"
                   "  color = vec4(reflect(-n, vec3(0.0, 0.0, 1.0)) * 0.5 + 0.5, dot(n, n));", ""),
    "branches": ("  vec4 c = vec4(0.0);\n  if (uv.x > 0.5) c.rg = uv; else c.b = 1.0 - uv.y;\n"
                 "  color = uv.y < 0.25 ? c.bgra : c;", ""),
    "uniform loop and swizzle writes": ("  vec3 w = vec3(0.0);\n  for (int i = 0; i < 3; i++) w[i] = k[i] * uv.x;\n"
                                        "  color = vec4(w.zyx, 1.0);", "uniform vec3 k;"),
    "masked lookups": ("  color = vec4(0.0);\n  if (uv.x > 0.5) color = texture(t, uv * 3.0);\n"
                       "  else color.a = texture(t, uv).r;", "uniform sampler2D t;"),
    "matrices and functions": ("  color = vec4(m * vec3(uv, 1.0), f(uv.x));",
                               "uniform mat3 m;\nfloat f(float x) { if (x < 0.3) return -x; return x * x; }"),
}
UNIFORMS = {"k": np.float32([1, 2, 3]), "t": TEX, "m": np.arange(9, dtype=np.float32).reshape(3, 3)}


@pytest.mark.parametrize("name", list(SHADERS))
def test_compiled_equals_eager(name):
    body, decls = SHADERS[name]
    src = fragment(body, decls)
    eager = shade(src, UNIFORMS, size=8)
    with warnings.catch_warnings():
        warnings.simplefilter("error", CompileFallbackWarning)
        compiled = shade(src, UNIFORMS, size=8, compile=True)
    np.testing.assert_allclose(compiled, eager, rtol=0, atol=2e-6)


def test_a_per_fragment_loop_falls_back_to_eager_with_a_warning():
    src = fragment("  float s = 0.0;\n  for (float x = 0.0; x < uv.x; x += 0.25) s += 0.25;\n  color = vec4(s);")
    with pytest.warns(CompileFallbackWarning, match=r"a loop whose trip count depends on the fragment \(fragment shader line 7\)"):
        out = shade(src, size=4, compile="auto")
    assert np.allclose(out[0, :, 0], [0.25, 0.5, 0.75, 1.0])
