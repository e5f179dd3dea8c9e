"""Compiled (softgl.compile) and eager fragment shaders give the same images.

Tolerance. +, -, *, /, sqrt, comparisons and selects are IEEE float32 in both paths and
numba runs without fast-math (no FMA contraction, no reassociation), and the kernel
interpolates varyings with fragments._interpolate's float64 expressions, so shaders made
of those are bit-identical (asserted below). The transcendental builtins (pow, exp, log,
sin, ...) are evaluated in float64 and rounded once on both paths, so shaders using them
are bit-identical too (test_builtin_bits.py checks each builtin). The scenes, whose texture
lookups run in other code on the two paths, are compared with atol 1e-5 (about 1/6000 of
an 8-bit step) and rtol 1e-5.
"""
import warnings

import numpy as np
import pytest

import softgl as sg
from softgl.compile import CompileFallbackWarning
from softgl.testing import assert_bits_equal

from tests.helpers.compiled import TRI_POS, TRIS, draw_both



def vs(v, u):
    return {"gl_Position": sg.vec4(v.a_pos, 0.5, 1.0), "v_col": v.a_col, "v_n": v.a_n, "v_s": v.a_s}


ATTRS = {"a_pos": TRI_POS, "a_col": np.float32([[1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 0]]),
         "a_n": np.float32([[0, 0, 1], [1, 0, 1], [0, 1, 1], [-1, 0.5, 1]]),
         "a_s": np.float32([0.0, 1.0, 0.5, 0.25])}
UNI = dict(light=np.float32([0.3, 0.4, 0.8]), tint=np.float32([0.5, 0.5, 0.1]), k=np.float32(1.33))


def fs_arith(f, u):
    n = sg.normalize(f.v_n)
    d = sg.max(sg.dot(n, u.light), 0.0)
    r = sg.refract(-n, sg.normalize(u.light), 1.0 / u.k)
    c = sg.mix(f.v_col, u.tint, sg.clamp(d * d, 0.0, 1.0)) * d + sg.dFdx(f.v_col) * 10.0 - sg.dFdy(r) * 3.0
    c = np.where(c[:, 0:1] > 0.5, c[:, ::-1], c) + f.gl_FragCoord[:, :3] * 0.001
    return sg.vec4(sg.clamp(c, 0.0, 1.0), f.v_s[:, None])


def test_arithmetic_shader_is_bit_identical():
    (ce, ze), (cc, zc), prog = draw_both(vs, fs_arith, ATTRS, UNI)
    assert prog.compiler.failed is None and prog.compiler.stats["levels"] == 2
    assert_bits_equal(cc, ce)
    assert_bits_equal(zc, ze)


def fs_copy(f, u):
    c = f.v_col.copy()
    c[:, 0] = 0.25                      # writes the copy only
    return sg.vec4(c * f.v_col[:, 0:1], 1.0)


def test_copy_is_a_new_array_when_compiled():
    (ce, _), (cc, _), prog = draw_both(vs, fs_copy, ATTRS, UNI)
    assert prog.compiler.failed is None
    assert_bits_equal(cc, ce)


def fs_transcendental(f, u):
    n = sg.normalize(f.v_n)
    e = sg.pow(sg.abs(n), 2.5) + sg.exp(-f.v_col) * sg.sin(f.v_col * 3.0) + sg.smoothstep(0.1, 0.9, f.v_col)
    return sg.vec4(sg.fract(e), sg.length(e) / 4.0)


def test_transcendental_shader_is_bit_identical():
    (ce, _), (cc, _), prog = draw_both(vs, fs_transcendental, ATTRS, UNI)
    assert prog.compiler.failed is None
    assert_bits_equal(cc, ce)


def test_flat_varyings_and_front_facing():
    def vsf(v, u):
        return {"gl_Position": sg.vec4(v.a_pos, 0.5, 1.0), "v_col": v.a_col}

    def fsf(f, u):
        return sg.vec4(np.where(f.gl_FrontFacing[:, None], f.v_col, 1.0 - f.v_col), 1.0)

    (ce, _), (cc, _), prog = draw_both(vsf, fsf, ATTRS, UNI, flat=("v_col",))
    assert prog.compiler.failed is None
    assert_bits_equal(cc, ce)


@pytest.fixture(scope="module")
def envmap_frames():
    from softgl.scene.envmap_scene import EnvmapScene, build_frame
    scene = EnvmapScene(width=64, height=64, environment_size=32)
    frames = []
    for mode in (False, True):
        frame = build_frame(scene)
        for p in frame.passes:
            p.program = sg.Program(p.program.vertex, p.program.fragment, compile=mode)
        frames.append(frame)
    return frames


def test_envmap_scene_compiled_matches_eager(envmap_frames):
    from softgl.scene.frame import render_frame
    eager, compiled = envmap_frames
    a, b = render_frame(eager), render_frame(compiled)
    for p in compiled.passes:
        assert p.program.compiler.failed is None, p.program.compiler.failed
    obj = next(p for p in compiled.passes if p.name == "object").program.compiler.stats
    assert obj["lookups"] == 4 and obj["masked_lookups"] == 4     # 3 refractions + the reflection, all branched
    np.testing.assert_allclose(b, a, rtol=1e-5, atol=1e-5)
    # the compiled kernel samples exactly where the eager shader does
    assert compiled.samplers()["environment"].lookups == eager.samplers()["environment"].lookups


def test_fallback_warns_once_naming_operation_and_line():
    def fs_branchy(f, u):
        c = f.v_col
        if c[:, 0] > 0.5:          # a Python `if` on a per-fragment value cannot be compiled
            c = c * 2.0
        return sg.vec4(c, 1.0)

    fb = sg.Framebuffer(16, 16)
    prog = sg.Program(vs, fs_branchy, compile="auto")
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        with pytest.raises(ValueError):                     # the eager path has the same problem
            sg.draw(fb, prog, attributes=ATTRS, indices=TRIS, uniforms=UNI)
    msgs = [str(w.message) for w in caught if issubclass(w.category, CompileFallbackWarning)]
    assert len(msgs) == 1
    assert "truth value" in msgs[0] and "test_equivalence.py" in msgs[0] and "if c[:, 0] > 0.5" in msgs[0]


def test_fallback_runs_eagerly_with_one_warning():
    def fs_len(f, u):
        k = len(f.v_col)
        return sg.vec4(f.v_col + np.zeros((k, 3), np.float32), 1.0)

    prog = sg.Program(vs, fs_len, compile="auto")
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        for _ in range(2):
            fb = sg.Framebuffer(16, 16)
            sg.draw(fb, prog, attributes=ATTRS, indices=TRIS, uniforms=UNI)
    msgs = [str(w.message) for w in caught if issubclass(w.category, CompileFallbackWarning)]
    assert len(msgs) == 1 and "len()" in msgs[0] and "k = len(f.v_col)" in msgs[0]
    ref = sg.Framebuffer(16, 16)
    sg.draw(ref, sg.Program(vs, fs_len, compile=False), attributes=ATTRS, indices=TRIS, uniforms=UNI)
    assert_bits_equal(fb.color, ref.color)
    with pytest.raises(sg.compile.Unsupported):
        sg.draw(sg.Framebuffer(16, 16), sg.Program(vs, fs_len, compile=True), attributes=ATTRS,
                indices=TRIS, uniforms=UNI)


def test_shipped_scenes_render_through_the_compiled_path_by_default():
    from softgl.scene import earth
    from softgl.scene.envmap_scene import EnvmapScene, build_frame
    from softgl.scene.frame import render_frame
    frames = [build_frame(EnvmapScene(width=16, height=16, environment_size=16)),
              earth.build_frame(earth.EarthScene(width=16, height=16))]
    for frame in frames:
        with warnings.catch_warnings():
            warnings.simplefilter("error", CompileFallbackWarning)
            render_frame(frame)
        for p in frame.passes:
            assert p.program.compile == "auto" and p.program.compiler.failed is None, p.name
            assert {"first_call_s", "shade_s"} & set(p.program.compiler.stats), p.name   # the kernel ran


def test_compile_false_never_traces():
    prog = sg.Program(vs, fs_arith, compile=False)
    assert prog.compiler is None
    with pytest.raises(ValueError):
        sg.Program(vs, fs_arith, compile="yes")


def test_earth_scene_compiled_matches_eager():
    from softgl.scene import earth
    from softgl.scene.frame import render_frame
    scene = earth.EarthScene(width=48, height=48, mesh_rings=16, mesh_segments=32)
    try:
        samplers = earth.load_samplers(scene)
    except Exception as exc:          # noqa: BLE001  data sets not installed
        pytest.skip(f"earth data unavailable: {exc}")
    images, counts = [], []
    for mode in (False, True):
        frame = earth.build_frame(scene, samplers)
        for p in frame.passes:
            p.program = sg.Program(p.program.vertex, p.program.fragment, compile=mode)
        for s in samplers.values():
            s.lookups = 0
        images.append(render_frame(frame))
        counts.append({k: s.lookups for k, s in samplers.items()})
        if mode:
            for p in frame.passes:
                assert p.program.compiler.failed is None, p.program.compiler.failed
    np.testing.assert_allclose(images[1], images[0], rtol=1e-5, atol=1e-5)
    assert counts[0] == counts[1]


def test_an_unwritable_kernel_cache_falls_back_to_eager(tmp_path, monkeypatch):
    """A cache folder that cannot be made: the draw completes eagerly, with one warning."""
    blocker = tmp_path / "not_a_folder"
    blocker.write_text("")
    monkeypatch.setenv("SOFTGL_CACHE", str(blocker / "kernels"))

    def fs_cache(f, u):                   # a shader no other test compiles, so nothing is loaded yet
        return sg.vec4(f.v_col * 0.375 + 0.0625, 1.0)

    ref = sg.Framebuffer(16, 16)
    sg.draw(ref, sg.Program(vs, fs_cache, compile=False), attributes=ATTRS, indices=TRIS, uniforms=UNI)
    prog = sg.Program(vs, fs_cache)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        fb = sg.Framebuffer(16, 16)
        sg.draw(fb, prog, attributes=ATTRS, indices=TRIS, uniforms=UNI)
    msgs = [str(w.message) for w in caught if issubclass(w.category, CompileFallbackWarning)]
    assert len(msgs) == 1 and "internal error generating the kernel" in msgs[0]
    assert_bits_equal(fb.color, ref.color)
