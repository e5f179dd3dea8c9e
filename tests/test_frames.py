"""Sequences on Dask (softgl.frames): sweeps, frame patterns, skipping, failures, identical output."""
import os
import sys

import numpy as np
import pytest

from softgl.cli import main
from softgl.frames import FrameErrors, frame_options, output_paths, render_frames
from softgl.io import read_image

pytest.importorskip("distributed")


def _run(capsys, *argv):
    code = main(list(argv))
    return code, capsys.readouterr().err.strip().splitlines()


def test_ranges_include_both_ends_and_lists_give_one_value_per_frame():
    name, frames = frame_options("earth", 4, sweep={"time_of_day": "0:9", "camera_latitude": "10,20,30,40",
                                                    "day_of_year": "1:2", "cloud_offset": "0,0:0.3,0.6"},
                                 options={"width": 32})
    assert name == "earth"
    assert [f["time_of_day"] for f in frames] == [0.0, 3.0, 6.0, 9.0]
    assert [f["camera_latitude"] for f in frames] == ["10", "20", "30", "40"]
    assert [f["day_of_year"] for f in frames] == [1, 1, 2, 2]          # an int option is rounded
    assert np.allclose([f["cloud_offset"] for f in frames], [[0, 0], [0.1, 0.2], [0.2, 0.4], [0.3, 0.6]])
    assert all(f["width"] == 32 for f in frames)


def test_the_number_of_frames_comes_from_the_lists_or_a_scene_file(tmp_path):
    assert len(frame_options("envmap", sweep={"ior": [1.1, 1.2, 1.3]})[1]) == 3
    scene = tmp_path / "spin.toml"
    scene.write_text('scene = "envmap"\nwidth = 16\n[frames]\ncount = 5\ncamera_azimuth = "0:360"\n')
    name, frames = frame_options(str(scene))
    assert name == "envmap" and [f["camera_azimuth"] for f in frames] == [0, 90, 180, 270, 360]
    assert frames[0]["width"] == 16
    # the command line's constant wins over the file's sweep
    assert {f["camera_azimuth"] for f in frame_options(str(scene), options={"camera_azimuth": "7"})[1]} == {"7"}


@pytest.mark.parametrize("frames,sweep,message", [
    (None, {"ior": "1:2"}, "say how many frames"),
    (3, {"ior": "1,2"}, "2 values for 3 frames"),
    (3, {"object": "sphere,torus,sphere"}, "only numeric options"),
    (3, {"iorr": "1:2"}, "unknown scene option 'iorr'"),
    (3, {"ior": "1:x"}, "cannot read 'x' as a number"),
    (0, {}, "positive number of frames"),
    (None, {}, "say how many frames"),
])
def test_bad_sweeps_name_the_option(frames, sweep, message):
    with pytest.raises(ValueError, match=message):
        frame_options("envmap", frames, sweep=sweep)


def test_output_is_a_printf_pattern(tmp_path):
    assert output_paths(tmp_path / "f_%03d.png", 2) == [f"{tmp_path}/f_000.png", f"{tmp_path}/f_001.png"]
    for bad in ("frame.png", "f_%d_%d.png"):
        with pytest.raises(ValueError, match="frame-number pattern"):
            output_paths(tmp_path / bad, 2)
    with pytest.raises(ValueError, match="unsupported image format"):
        output_paths(tmp_path / "f_%d.gif", 2)


def test_bad_scheduler_is_named():
    with pytest.raises(ValueError, match="scheduler: expected threads, processes"):
        render_frames("envmap", 1, options={"width": 16, "height": 16}, scheduler="gpu")


def _sequential(tmp_path, capsys, scene, key, values, *extra):
    """The frames as one `softgl render` each, the way a shell loop makes them."""
    images = []
    for i, value in enumerate(values):
        out = tmp_path / f"seq_{i}.png"
        code, err = _run(capsys, "render", scene, "--set", f"{key}={value}", *extra, "-o", str(out))
        assert code == 0, err
        images.append(read_image(out))
    return images


def test_threads_match_a_sequential_run_skip_finished_frames_and_write_a_preview(tmp_path, capsys):
    pattern = str(tmp_path / "out" / "frame_%04d.png")
    os.mkdir(tmp_path / "out")
    argv = ["render", "envmap", "--frames", "3", "--set", "camera_azimuth=0:90", "--size", "32x32",
            "--set", "environment_size=32", "-o", pattern, "--scheduler", "threads",
            "--preview", str(tmp_path / "spin.gif")]
    code, err = _run(capsys, *argv)
    assert code == 0, err
    frames = [read_image(pattern % i) for i in range(3)]
    expected = _sequential(tmp_path, capsys, "envmap", "camera_azimuth", [0, 45, 90],
                           "--size", "32x32", "--set", "environment_size=32")
    assert all(np.array_equal(a, b) for a, b in zip(frames, expected))
    assert not np.array_equal(frames[0], frames[1])

    import imageio.v3 as iio
    assert iio.imread(tmp_path / "spin.gif", index=None).shape[:3] == (3, 32, 32)

    os.unlink(pattern % 1)
    written = {i: os.stat(pattern % i).st_mtime_ns for i in (0, 2)}
    code, err = _run(capsys, *argv)
    assert code == 0, err
    assert any("2 of 3 frames already written" in line for line in err)
    assert {i: os.stat(pattern % i).st_mtime_ns for i in (0, 2)} == written
    assert np.array_equal(read_image(pattern % 1), frames[1])


def test_a_failing_frame_is_reported_by_number_and_the_others_finish(tmp_path, capsys):
    pattern = str(tmp_path / "f_%d.png")
    code, err = _run(capsys, "render", "envmap", "--set", "ior=1.3,glass,1.5,1.6", "--size", "16x16",
                     "--set", "environment_size=16", "-o", pattern, "--scheduler", "threads")
    assert code == 1
    assert any(line.startswith("softgl render: error: frame 1: ValueError:") and "'glass'" in line for line in err)
    assert "3 of 4 frames written" in err[-1] and "1 failed" in err[-1]
    assert sorted(os.listdir(tmp_path)) == ["f_0.png", "f_2.png", "f_3.png"]


def test_render_frames_returns_arrays_in_frame_order():
    with pytest.raises(FrameErrors) as failure:
        render_frames("envmap", sweep={"ior": [1.2, "x", 1.4]}, scheduler="threads",
                      options={"width": 16, "height": 16, "environment_size": 16})
    assert sorted(failure.value.failed) == [1] and sorted(failure.value.done) == [0, 2]
    colors = render_frames("envmap", sweep={"ior": [1.2, 1.4]}, scheduler="threads",
                           options={"width": 16, "height": 16, "environment_size": 16})
    assert [c.shape for c in colors] == [(16, 16, 4)] * 2
    assert np.array_equal(colors[0], failure.value.done[0])


def test_mp4_preview_needs_imageio_ffmpeg(tmp_path, capsys, monkeypatch):
    import importlib.util

    real = importlib.util.find_spec
    monkeypatch.setattr(importlib.util, "find_spec", lambda name, *a: None if name == "imageio_ffmpeg" else real(name, *a))
    code, err = _run(capsys, "render", "envmap", "--frames", "2", "-o", str(tmp_path / "f_%d.png"),
                     "--preview", str(tmp_path / "p.mp4"))
    assert code == 2 and "pip install imageio-ffmpeg" in err[-1]
    assert os.listdir(tmp_path) == []


def test_progress_is_shown_per_frame_on_a_terminal(monkeypatch, capsys):
    from softgl import progress

    monkeypatch.setattr(progress, "DELAY_S", 0.0)
    monkeypatch.setattr(progress, "_on_terminal", lambda: True)
    monkeypatch.setitem(sys.modules, "tqdm", None)           # the plain one-line-per-step display
    render_frames("envmap", sweep={"ior": [1.2, 1.3, 1.4]}, scheduler="threads",
                  options={"width": 16, "height": 16, "environment_size": 16})
    steps = [line for line in capsys.readouterr().err.splitlines() if line.startswith("softgl: 3 frames:")]
    assert [line.split()[3] for line in steps] == ["1/3", "2/3", "3/3"]
    assert all(" frame " in line for line in steps)
