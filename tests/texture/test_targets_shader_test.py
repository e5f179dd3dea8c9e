"""The shader_test texture commands of the further targets (piglit's shader_runner
textures: `texture rgbw 1D / 3D / 2DArray`, `texture shadow2DArray`), each in a small
.shader_test whose probes follow from piglit's texel definitions."""
from softgl.testing.shader_test import run_file

_HEAD = """[require]
GLSL >= 1.30

[vertex shader passthrough]

[fragment shader]
#version 130
uniform {kind} tex;
void main() {{ vec2 uv = gl_FragCoord.xy / 250.0; gl_FragColor = {expr}; }}

[test]
uniform int tex 0
{texture}
draw rect -1 -1 2 2
"""


def _run(tmp_path, kind, expr, texture, probes):
    path = tmp_path / "t.shader_test"
    path.write_text(_HEAD.format(kind=kind, expr=expr, texture=texture) + "\n".join(probes) + "\n")
    return run_file(path)


def test_array_layers_are_the_colour_wheel(tmp_path):
    # layer k is red, green, blue, white for k mod 4; the layer is uv.x * 6 rounded
    r = _run(tmp_path, "sampler2DArray", "texture(tex, vec3(uv, floor(uv.x * 6.0)))",
             "texture rgbw 2DArray 0 (4, 4, 6)",
             ["relative probe rgb (0.05, 0.5) (1.0, 0.0, 0.0)", "relative probe rgb (0.25, 0.5) (0.0, 1.0, 0.0)",
              "relative probe rgb (0.4, 0.5) (0.0, 0.0, 1.0)", "relative probe rgb (0.55, 0.5) (1.0, 1.0, 1.0)",
              "relative probe rgb (0.7, 0.5) (1.0, 0.0, 0.0)", "relative probe rgb (0.95, 0.5) (0.0, 1.0, 0.0)"])
    assert r.status == "pass", r.reason


def test_array_shadow_is_the_depth_ramp_in_every_layer(tmp_path):
    # depth x / (w - 1) in every layer, compare GREATER: 1 where the reference exceeds the ramp
    r = _run(tmp_path, "sampler2DArrayShadow", "vec4(texture(tex, vec4(uv, 2.0, uv.y)))",
             "texture shadow2DArray 0 (32, 32, 3)",
             ["relative probe rgb (0.1, 0.9) (1.0, 1.0, 1.0)", "relative probe rgb (0.9, 0.1) (0.0, 0.0, 0.0)"])
    assert r.status == "pass", r.reason


def test_1d_and_3d_rgbw(tmp_path):
    r = _run(tmp_path, "sampler1D", "texture(tex, uv.x)", "texture rgbw 1D 0",
             ["relative probe rgb (0.1, 0.5) (1.0, 0.0, 0.0)", "relative probe rgb (0.4, 0.5) (0.0, 1.0, 0.0)",
              "relative probe rgb (0.6, 0.5) (0.0, 0.0, 1.0)", "relative probe rgb (0.9, 0.5) (1.0, 1.0, 1.0)"])
    assert r.status == "pass", r.reason
    r = _run(tmp_path, "sampler3D", "texture(tex, vec3(uv, 0.75))", "texture rgbw 3D 0",
             ["relative probe rgb (0.25, 0.25) (1.0, 1.0, 0.0)", "relative probe rgb (0.75, 0.75) (0.0, 0.0, 0.0)"])
    assert r.status == "pass", r.reason
