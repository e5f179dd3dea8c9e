"""softgl shader-test: piglit's .shader_test format, one line per file and a closing count."""
import os
from pathlib import Path

import pytest

from softgl.cli import main
from softgl.testing.shader_test import run_file

HERE = Path(__file__).with_name("shader_tests")


def test_own_shader_tests_pass(capsys):
    assert main(["shader-test", str(HERE)]) == 0
    out = capsys.readouterr().out.splitlines()
    assert out[-1] == "3 passed, 0 failed, 0 skipped"
    assert all(line.startswith("pass: ") for line in out[:-1])


def test_a_wrong_expectation_fails_with_the_probe(tmp_path, capsys):
    text = (HERE / "loop-break-per-fragment.shader_test").read_text()
    bad = tmp_path / "bad.shader_test"
    bad.write_text(text.replace("(0.0, 1.0, 0.0)", "(0.0, 0.5, 0.0)"))
    assert main(["shader-test", str(bad), "--json", str(tmp_path / "r.json")]) == 1
    out = capsys.readouterr().out
    assert "fail: " in out and "expected (0.0000, 0.5000, 0.0000), got (0.0000, 1.0000, 0.0000)" in out
    assert (tmp_path / "r.json").exists() and not (tmp_path / "r.json.partial").exists()


def test_unsupported_features_skip_with_their_name(tmp_path):
    src = (HERE / "texture-rgbw-nearest.shader_test").read_text()
    (tmp_path / "s.shader_test").write_text(src.replace("texture2D(tex, uv)", "shadow2DRect(tex, vec3(uv, 0.0))"))
    r = run_file(tmp_path / "s.shader_test")
    assert (r.status, r.reason) == ("skip", "fragment 3:30: unsupported: built-in function shadow2DRect()")


def test_a_sampler_of_another_target_than_its_unit_skips(tmp_path):
    src = (HERE / "texture-rgbw-nearest.shader_test").read_text().replace("sampler2D", "sampler3D")
    (tmp_path / "s.shader_test").write_text(src.replace("texture2D(tex, uv)", "texture3D(tex, vec3(uv, 0.0))"))
    r = run_file(tmp_path / "s.shader_test")
    assert r.status == "skip" and r.reason.startswith("sampler3D reading a Texture2D")


def test_a_compile_error_is_a_failure_not_a_crash(tmp_path):
    src = (HERE / "texture-rgbw-nearest.shader_test").read_text().replace("texture2D(tex, uv)", "texture2D(tex, uv, )")
    (tmp_path / "e.shader_test").write_text(src)
    r = run_file(tmp_path / "e.shader_test")
    assert r.status == "fail" and r.reason.startswith("compile error: fragment 3:")


@pytest.mark.skipif(not os.environ.get("SOFTGL_PIGLIT"), reason="set SOFTGL_PIGLIT to a piglit checkout")
def test_piglit_glsl_110_execution_mostly_passes():
    from softgl.testing.shader_test import collect

    files = collect([Path(os.environ["SOFTGL_PIGLIT"]) / "tests/spec/glsl-1.10/execution"])
    results = [run_file(f) for f in files]
    assert not [r for r in results if r.reason.startswith("crash")]
    assert sum(r.status == "pass" for r in results) >= 0.8 * len(results)


def test_a_uniform_line_with_fewer_numbers_than_its_type_sets_the_rest_to_zero(tmp_path):
    src = (HERE / "uniform-struct-array.shader_test").read_text()
    src = src.replace("uniform vec3 s[1].c 0.0 1.0 0.0", "uniform vec3 s[1].c 0.0 1.0")
    (tmp_path / "u.shader_test").write_text(src)
    assert run_file(tmp_path / "u.shader_test").status == "pass"
    (tmp_path / "u.shader_test").write_text(src.replace("(0.0, 1.0, 0.0)", "(0.0, 1.0, 1.0)"))
    assert run_file(tmp_path / "u.shader_test").status == "fail"


def test_a_missed_probe_warn_is_a_warning_not_a_failure(tmp_path, capsys):
    src = (HERE / "uniform-struct-array.shader_test").read_text()
    (tmp_path / "w.shader_test").write_text(src + "probe warn all rgba 0.0 0.0 1.0 1.0\n")
    assert main(["shader-test", str(tmp_path / "w.shader_test")]) == 0
    out = capsys.readouterr().out.splitlines()
    assert out[0].startswith("warn: ") and "expected (0.0000, 0.0000, 1.0000, 1.0000)" in out[0]
    assert out[-1] == "0 passed, 1 warned, 0 failed, 0 skipped"
