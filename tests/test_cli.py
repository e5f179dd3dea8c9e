"""The softgl command line: flags, help text, and one-line errors that leave no file behind."""
import os
from pathlib import Path

import numpy as np
import pytest

from softgl import data
from softgl.cli import main
from softgl.io import read_image, write_image


def _run(capsys, *argv):
    code = main(list(argv))
    captured = capsys.readouterr()
    return code, captured.out, captured.err.strip().splitlines()


def _one_line_error(code, err, message):
    assert code == 2, err
    assert len(err) == 1 and message in err[0], err
    assert "Traceback" not in err[0]


def test_version(capsys):
    code, out, _ = _run(capsys, "--version")
    assert code == 0 and out.startswith("softgl 0.")


def test_top_level_help_is_plain_text(capsys):
    code, out, _ = _run(capsys, "--help")
    assert code == 0 and "`" not in out
    for name in ("render", "bench", "convert", "warmup", "info", "cache"):
        assert name in out


def test_render_help_lists_every_scene_with_its_effects(capsys):
    code, out, _ = _run(capsys, "render", "--help")
    assert code == 0
    for scene, effect, option in [("earth", "bump", "time_of_day"), ("envmap", "dispersion", "ior"),
                                  ("orbit", "mirror", "orbit_angle")]:
        line = next(x for x in out.splitlines() if x.strip().startswith(f"{scene}: effects"))
        assert effect in line
        assert option in out
    assert "sun_longitude" not in out


def test_render_list_prints_options_with_defaults(capsys):
    code, out, _ = _run(capsys, "render", "envmap", "--list")
    assert code == 0
    assert "effects skybox, reflect, refract, fresnel, dispersion" in out
    assert "    ior = 1.5" in out and "    ior_rgb = 1.47,1.5,1.55" in out


@pytest.mark.parametrize("size", ["-5x10", "=-5x10", "0x4", "axb"])
def test_bad_size_is_one_line(tmp_path, capsys, monkeypatch, size):
    monkeypatch.chdir(tmp_path)
    argv = ["render", "envmap", f"--size{size}"] if size.startswith("=") else ["render", "envmap", "--size", size]
    code, _, err = _run(capsys, *argv)
    _one_line_error(code, err, "--size")
    assert os.listdir(tmp_path) == []


def test_single_size_is_square(tmp_path, capsys):
    out = tmp_path / "sq.png"
    code, _, err = _run(capsys, "render", "envmap", "--effects", "skybox", "--size", "24", "-o", str(out),
                        "--set", "environment_size=16")
    assert code == 0, err
    assert read_image(out).shape == (24, 24, 4)


def test_unwritable_output_fails_before_rendering(tmp_path, capsys, monkeypatch):
    from softgl.scene import envmap_scene

    def must_not_render(scene):
        raise AssertionError("rendered although the output cannot be written")

    monkeypatch.setattr(envmap_scene, "render", must_not_render)
    code, _, err = _run(capsys, "render", "envmap", "-o", "/proc/x.png", "--size", "16x16")
    _one_line_error(code, err, "/proc/x.png")
    assert ".softgl-" not in err[0]


def test_truncated_jpeg_is_rejected(tmp_path, capsys):
    full = tmp_path / "full.jpg"
    write_image(full, np.random.default_rng(0).random((32, 64, 3), np.float32))
    cut = tmp_path / "cut.jpg"
    cut.write_bytes(full.read_bytes()[: full.stat().st_size // 2])
    full.unlink()
    code, _, err = _run(capsys, "convert", str(cut), str(tmp_path / "cross.png"), "--to", "cross")
    _one_line_error(code, err, "cut.jpg: corrupt or incomplete image")
    assert os.listdir(tmp_path) == ["cut.jpg"]


def test_toml_typo_names_the_file_and_the_option(tmp_path, capsys):
    scene = tmp_path / "dusk.toml"
    scene.write_text('scene = "earth"\ntime_of_dya = 18\n')
    code, _, err = _run(capsys, "render", str(scene), "-o", str(tmp_path / "x.png"))
    _one_line_error(code, err, "dusk.toml: unknown scene option 'time_of_dya'; did you mean 'time_of_day'?")
    assert os.listdir(tmp_path) == ["dusk.toml"]


@pytest.mark.parametrize("size, shape", [("16x8", (8, 16, 3)), ("8", (8, 16, 3))])
def test_convert_takes_wxh_or_n(tmp_path, capsys, size, shape):
    src = tmp_path / "pano.png"
    write_image(src, np.random.default_rng(0).random((16, 32, 3), np.float32))
    code, _, err = _run(capsys, "convert", str(src), str(tmp_path / "e.png"), "--to", "equirect", "--size", size)
    assert code == 0, err
    assert err[-1].startswith(f"softgl convert: wrote {tmp_path / 'e.png'} in ")
    assert read_image(tmp_path / "e.png").shape == shape


def test_convert_rejects_a_size_of_the_wrong_shape(tmp_path, capsys):
    src = tmp_path / "pano.png"
    write_image(src, np.zeros((16, 32, 3), np.float32))
    code, _, err = _run(capsys, "convert", str(src), str(tmp_path / "c.png"), "--to", "cross", "--size", "16x8")
    _one_line_error(code, err, "--size: a cube face is square, got 16x8")
    assert os.listdir(tmp_path) == ["pano.png"]


def test_info_reports_data_and_caches(capsys, monkeypatch, tmp_path):
    monkeypatch.setenv("SOFTGL_CACHE", str(tmp_path))
    (tmp_path / "derived").mkdir()
    (tmp_path / "derived" / "x.npy").write_bytes(b"0" * 2_000_000)
    code, out, _ = _run(capsys, "info")
    assert code == 0
    assert "Blue Marble (day):" in out and "city lights (night):" in out and "panorama mars:" in out
    assert f"derived data: {tmp_path / 'derived'} (2.0 MB)" in out


def test_cache_clear_empties_every_cache_folder(capsys, monkeypatch, tmp_path):
    monkeypatch.setenv("SOFTGL_CACHE", str(tmp_path))
    for sub in ("kernels", "derived", "ground_truth"):
        (tmp_path / sub / "deep").mkdir(parents=True)
        (tmp_path / sub / "deep" / "f.bin").write_bytes(b"1" * 1000)
        (tmp_path / sub / "g.bin").write_bytes(b"1" * 1000)
    code, out, _ = _run(capsys, "cache", "clear")
    assert code == 0 and out.startswith("softgl cache: cleared")
    for sub in ("kernels", "derived", "ground_truth"):
        assert list((tmp_path / sub).iterdir()) == []


def test_warmup_rejects_an_unknown_target(capsys):
    code, _, err = _run(capsys, "warmup", "--scenes", "earth,moon")
    _one_line_error(code, err, "--scenes: unknown 'moon'")


def _no_night_lights(monkeypatch):
    monkeypatch.delenv("SOFTGL_NIGHT_LIGHTS", raising=False)
    monkeypatch.setattr(data, "_NIGHT_LIGHT_CANDIDATES", ())


def test_orbit_leaves_out_night_without_data_and_says_so(monkeypatch):
    from softgl.scene.orbit import OrbitScene

    _no_night_lights(monkeypatch)
    scene = OrbitScene()
    scene.validate()
    assert "night" not in scene.effects and "mirror" in scene.effects
    assert any("'night' left out" in note for note in scene.notes)


def test_orbit_keeps_night_when_the_data_exists(monkeypatch, tmp_path):
    from softgl.scene.orbit import OrbitScene

    lights = tmp_path / "lights.jpg"
    write_image(lights, np.zeros((8, 16, 3), np.float32))
    monkeypatch.setenv("SOFTGL_NIGHT_LIGHTS", str(lights))
    assert "night" in OrbitScene().effects and OrbitScene().notes == []


def test_render_orbit_as_the_readme_writes_it_notes_what_it_left_out(monkeypatch, capsys, tmp_path):
    _no_night_lights(monkeypatch)
    out = tmp_path / "orbit.png"
    code, _, err = _run(capsys, "render", "orbit", "-o", str(out), "--size", "32x24", "--set", "cube_size=8")
    assert code == 0, err
    assert any("note: effect 'night' left out" in line for line in err)
    assert read_image(out).shape == (24, 32, 4)
    code, _, err = _run(capsys, "render", "orbit", "-o", str(out), "--size", "32x24", "--set", "cube_size=8", "-q")
    assert code == 0 and err == []


def test_night_asked_for_without_data_is_an_error(monkeypatch, capsys, tmp_path):
    _no_night_lights(monkeypatch)
    code, _, err = _run(capsys, "render", "orbit", "--effects", "day,night", "-o", str(tmp_path / "o.png"))
    _one_line_error(code, err, "effect 'night' has no data")
    assert not Path(tmp_path / "o.png").exists()


def test_a_failed_rename_names_the_target_not_the_temporary(tmp_path, monkeypatch):
    import softgl.io as sio

    def refuse(src, dst):
        raise PermissionError(13, "Permission denied", src, None, dst)

    monkeypatch.setattr(sio.os, "replace", refuse)
    with pytest.raises(PermissionError) as caught:
        write_image(tmp_path / "x.png", np.zeros((2, 2, 3), np.float32))
    assert str(caught.value) == f"{tmp_path / 'x.png'}: cannot write image (Permission denied)"
    assert os.listdir(tmp_path) == []


def test_convert_errors_name_the_target_not_the_temporary(tmp_path, capsys, monkeypatch):
    from softgl.envmap import convert

    def disk_full(path, image, flip=True):
        raise OSError(f"{path}: writing failed (No space left on device)")

    src = tmp_path / "pano.png"
    write_image(src, np.zeros((8, 16, 3), np.float32))
    monkeypatch.setattr(convert, "write_image", disk_full)
    code, _, err = _run(capsys, "convert", str(src), str(tmp_path / "c.png"), "--to", "cross")
    _one_line_error(code, err, f"{tmp_path / 'c.png'}: writing failed")
    assert ".softgl-" not in err[0] and os.listdir(tmp_path) == ["pano.png"]
