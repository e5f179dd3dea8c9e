"""What softgl says while it works: the compile notice and progress on long work."""
import os
import sys

import numba
import pytest

from softgl import progress


def _terminal(monkeypatch, delay=0.0, tqdm=False):
    """stderr as a terminal (pytest swaps sys.stderr only when the test starts), no delay;
    without tqdm (the plain lines) unless ``tqdm``."""
    monkeypatch.setattr(sys.stderr, "isatty", lambda: True)
    monkeypatch.setattr(progress, "DELAY_S", delay)
    if not tqdm:
        monkeypatch.setitem(sys.modules, "tqdm", None)      # import tqdm raises ImportError


def test_progress_shows_each_step_of_the_outermost_task(monkeypatch, capsys):
    _terminal(monkeypatch)
    with progress.task("render 8x8", total=2) as task:
        with progress.task("inner", total=5) as inner:
            inner.step("ignored")
        task.step("surface")
        task.step("halo")
    lines = capsys.readouterr().err.splitlines()
    assert len(lines) == 2
    assert lines[0].startswith("softgl: render 8x8: 1/2 surface") and "2/2 halo" in lines[1]


def test_with_tqdm_installed_a_bar_shows_the_steps(monkeypatch, capsys):
    pytest.importorskip("tqdm")
    _terminal(monkeypatch, tqdm=True)
    with progress.task("render 8x8", total=2) as task:
        task.step("surface")
        task.step("halo")
    err = capsys.readouterr().err
    assert "softgl: render 8x8" in err and "2/2" in err and "halo" in err


def test_no_progress_when_quiet_or_not_a_terminal(monkeypatch, capsys):
    _terminal(monkeypatch)
    progress.set_quiet(True)
    try:
        with progress.task("work", total=1) as task:
            task.step("a")
    finally:
        progress.set_quiet(False)
    monkeypatch.setattr(sys.stderr, "isatty", lambda: False)
    with progress.task("work", total=1) as task:
        task.step("a")
    assert capsys.readouterr().err == ""


def test_no_progress_for_short_work(monkeypatch, capsys):
    _terminal(monkeypatch, delay=60.0)
    with progress.task("work", total=1) as task:
        task.step("a")
    assert capsys.readouterr().err == ""


def test_the_first_compilation_is_announced_once_and_counted(capsys, monkeypatch):
    monkeypatch.setattr(progress._NOTICE, "told", False)
    before, _ = progress.compile_summary()

    @numba.njit(cache=False)
    def add_one(x):
        return x + 1

    @numba.njit(cache=False)
    def add_two(x):
        return add_one(x) + 1

    with progress.working_on("the test scene"):
        assert add_two(1) == 3
        assert add_two(1.5) == 3.5
    err = capsys.readouterr().err.splitlines()
    assert len(err) == 1 and err[0].startswith("softgl: compiling numba kernels for the test scene")
    assert progress.compile_summary()[0] - before == 2     # the outer compilations; add_one is nested


def test_without_a_subject_the_notice_names_the_kernel(capsys, monkeypatch):
    monkeypatch.setattr(progress._NOTICE, "told", False)

    @numba.njit(cache=False)
    def add_three(x):
        return x + 3

    assert add_three(1) == 4
    (line,) = capsys.readouterr().err.splitlines()
    assert "compiling numba kernels for " in line and line.split(" for ")[1].split(":")[0].endswith(".add_three")


def test_a_first_draw_of_a_new_shader_says_it_compiles(tmp_path):
    """The library, not only the command line: a fresh kernel cache, one sg.draw, one notice."""
    import subprocess

    script = """
import numpy as np
import softgl as sg
fb = sg.Framebuffer(8, 8)
tri = np.float32([[-1, -1], [3, -1], [-1, 3]])
vs = lambda v, u: {"gl_Position": sg.vec4(v.a_pos, 0.0, 1.0), "v_p": v.a_pos}
fs = lambda f, u: sg.vec4(f.v_p * 0.25 + 0.5, 0.125, 1.0)
sg.draw(fb, sg.Program(vertex=vs, fragment=fs), attributes={"a_pos": tri})
"""
    env = dict(os.environ, SOFTGL_CACHE=str(tmp_path))
    done = subprocess.run([sys.executable, "-c", script], env=env, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    notices = [line for line in done.stderr.splitlines() if "compiling numba kernels" in line]
    assert len(notices) == 1 and "for a new fragment shader" in notices[0], done.stderr
