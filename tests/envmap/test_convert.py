"""``softgl convert``: file kinds, outputs, and bad input with nothing partial written."""
import os

import numpy as np
import pytest

from softgl import envmap as env
from softgl.cli import main
from softgl.io import read_image, write_image


@pytest.fixture
def equirect(tmp_path):
    rng = np.random.default_rng(0)
    path = tmp_path / "pano.png"
    write_image(path, rng.random((32, 64, 3)).astype(np.float32))
    return path


def test_equirect_to_six_faces_and_back(tmp_path, equirect):
    assert main(["convert", str(equirect), str(tmp_path / "sky.png"), "--to", "cube"]) == 0
    names = sorted(os.listdir(tmp_path))
    assert names == sorted(["pano.png"] + [f"sky_{s}.png" for s in env.FACE_SUFFIXES])
    assert read_image(tmp_path / "sky_px.png").shape == (16, 16, 3)
    assert main(["convert", str(tmp_path / "sky.png"), str(tmp_path / "back.exr"), "--to", "equirect"]) == 0
    back = read_image(tmp_path / "back.exr")
    assert back.shape == (32, 64, 3) and back.dtype == np.float32


def test_cross_and_spheremap_outputs(tmp_path, equirect):
    assert main(["convert", str(equirect), str(tmp_path / "c.png"), "--to", "cross", "--size", "8"]) == 0
    cross = read_image(tmp_path / "c.png", flip=False)
    assert cross.shape == (24, 32, 3)
    assert main(["convert", str(tmp_path / "c.png"), str(tmp_path / "s.png"), "--to", "spheremap"]) == 0
    assert read_image(tmp_path / "s.png").shape == (16, 16, 3)
    assert main(["convert", str(tmp_path / "s.png"), str(tmp_path / "c2.png"), "--to", "cube"]) == 0


def test_faces_written_match_the_library_conversion(tmp_path, equirect):
    env.convert_file(equirect, tmp_path / "f.png", to="cube", size=8)
    faces = env.equirect_to_cube(read_image(equirect), 8)
    got = read_image(tmp_path / "f_pz.png", flip=False).astype(np.float32) / 255
    np.testing.assert_allclose(got, faces[4], atol=1 / 255 + 1e-6)


@pytest.mark.parametrize("shape, args, match", [
    ((30, 70, 3), ["--to", "cube"], "is not an environment map"),
    ((32, 64, 3), ["--to", "sphere"], "--to: unknown value 'sphere'"),
    ((32, 64, 3), ["--to", "cube", "--size", "0"], "--size: width and height must be positive"),
])
def test_bad_input_is_one_line_and_writes_nothing(tmp_path, capsys, shape, args, match):
    src = tmp_path / "in.png"
    write_image(src, np.zeros(shape, np.float32))
    assert main(["convert", str(src), str(tmp_path / "out.png")] + args) == 2
    err = capsys.readouterr().err
    assert match in err and err.count("\n") == 1
    assert os.listdir(tmp_path) == ["in.png"]


def test_non_square_face_files_are_rejected(tmp_path, capsys):
    for s in env.FACE_SUFFIXES:
        write_image(tmp_path / f"box_{s}.png", np.zeros((8, 10, 3), np.float32))
    assert main(["convert", str(tmp_path / "box.png"), str(tmp_path / "o.png"), "--to", "equirect"]) == 2
    assert "cube faces must be square" in capsys.readouterr().err
    assert not (tmp_path / "o.png").exists()


def test_failed_multi_file_write_leaves_nothing(tmp_path, equirect):
    with pytest.raises(ValueError, match="unsupported image format"):
        env.convert_file(equirect, tmp_path / "sky.xyz", to="cube", size=4)
    assert os.listdir(tmp_path) == ["pano.png"]
