"""The README's Python snippets and shell commands, and the examples in ``--help``, run as written.

Commands run in a temporary folder holding the files they name (a panorama, an OBJ, a
scene file), at tiny sizes: ``--size`` becomes 64x64 (16 for conversions), the orbit's
cube map 16 texels, and a sequence 3 frames. ``softgl bench`` commands are only parsed here (each takes minutes;
tests/bench runs the suite on tiny frames); ``pip``, ``pytest`` and the benchmark scripts
are not run.
"""
import re
import shlex
from pathlib import Path

import numpy as np
import pytest

from softgl.cli import RENDER_EXAMPLES, build_parser, main
from softgl.io import write_image

ROOT = Path(__file__).resolve().parents[1]
README = (ROOT / "README.md").read_text()
BLOCKS = re.findall(r"```python\n(.*?)```", README, re.S)
SHELL = "\n".join(re.findall(r"```bash\n(.*?)```", README, re.S))


def _commands(text: str) -> list[str]:
    """Every ``softgl ...`` command of ``text``, comments dropped, ``a && softgl b`` split."""
    found = []
    for line in text.splitlines():
        for part in line.split("#")[0].split("&&"):
            if part.strip().startswith("softgl "):
                found.append(part.strip())
    return found


README_COMMANDS = _commands(SHELL)
HELP_COMMANDS = _commands(RENDER_EXAMPLES)


def _tiny(argv: list[str]) -> list[str]:
    if "--size" in argv:
        argv = argv[:argv.index("--size")] + argv[argv.index("--size") + 2:]
    if argv[0] == "render" and "--list" not in argv:
        argv += ["--size", "64x64"] + (["--set", "cube_size=16"] if argv[1] == "orbit" else [])
    if argv[0] == "convert":
        argv += ["--size", "16"]
    if "--frames" in argv:
        argv[argv.index("--frames") + 1] = "3"
    return argv


@pytest.fixture()
def workdir(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    write_image("panorama.jpg", np.random.default_rng(1).random((32, 64, 3), np.float32))
    Path("my_model.obj").write_text("v 0 0 0.8\nv 0.8 0 -0.4\nv -0.8 0 -0.4\nv 0 0.9 0\n"
                                    "f 1 2 4\nf 2 3 4\nf 3 1 4\nf 1 3 2\n")
    Path("my_scene.toml").write_text('scene = "earth"\neffects = ["day", "clouds"]\ntime_of_day = 18.0\n')
    return tmp_path


def test_the_readme_has_the_commands_this_test_expects():
    assert len(README_COMMANDS) >= 15 and len(HELP_COMMANDS) == 4
    assert any(c.startswith("softgl convert") for c in README_COMMANDS)


@pytest.mark.parametrize("command", README_COMMANDS + HELP_COMMANDS)
def test_command_runs_as_written(workdir, command, capsys):
    argv = shlex.split(command)[1:]
    if argv[0] == "bench":
        assert build_parser().parse_args(argv).suite in ("filters", "scenes")
        return
    if argv[0] == "convert" and argv[1] in ("cube.png", "cross.png"):     # reads a previous command's output
        assert main(["convert", "panorama.jpg", argv[1], "--to", argv[1][:-4], "--size", "8"]) == 0
    if argv[0] == "convert" and argv[1] == "ball.png":                    # the mirror ball the README renders
        assert main(["render", "mirrorball", "--environment", "sky", "--size", "16", "-o", "ball.png"]) == 0
    code = main(_tiny(argv))
    err = capsys.readouterr().err
    assert code == 0, err
    outputs = [argv[argv.index(flag) + 1] for flag in ("-o",) if flag in argv]
    if argv[0] == "convert":
        outputs = [argv[2]] if "--to cube" not in command else [argv[2].replace(".png", "_px.png")]
    elif argv[0] == "render" and "--list" not in argv and not outputs:
        outputs = [Path(argv[1]).stem + ".png"]
    for path in outputs:
        assert Path(path % 0 if "--frames" in argv else path).is_file(), (command, path)


def test_tour_runs():
    namespace = {}
    exec(compile(BLOCKS[0], "README tour", "exec"), namespace)
    assert namespace["fb"].color.shape == (256, 256, 4)


def test_user_property_test_passes():
    namespace = {}
    exec(compile(BLOCKS[1], "README property test", "exec"), namespace)
    namespace["test_my_glass_always_returns_a_unit_direction"]()


def test_glsl_snippet_runs():
    namespace = {}
    exec(compile(next(b for b in BLOCKS if "from_glsl" in b), "README GLSL", "exec"), namespace)
    color = namespace["fb"].color
    assert color[0, 0, 3] == 0 and color[32, 32, 3] == 1          # outside / inside the disc
    assert "def " in namespace["python_source"]
