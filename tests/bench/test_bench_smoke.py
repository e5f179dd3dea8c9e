"""Smoke test of ``softgl bench filters --quick`` and an exact test of the ground-truth integrator."""
from __future__ import annotations

import json
import os
from pathlib import Path

import numpy as np
import pytest

from softgl.bench import filters, ground_truth


def test_filters_quick_writes_every_mode(tmp_path):
    pytest.importorskip("matplotlib")
    out = tmp_path / "report"
    filters.run_filters(out, quick=True, size=16, repeats=1, spp=4, numpy_size=16,
                        scenes=("checker_plane", "cube_sphere"), cache_dir=tmp_path / "cache",
                        log=lambda *a: None)
    for name in ("filters.md", "filters.csv", "filters.json", "filters_pareto.png",
                 "strip_checker_plane.png", "strip_cube_sphere.png"):
        assert (out / name).is_file() and (out / name).stat().st_size > 0, name
    table = (out / "filters.md").read_text()
    for c in filters.CONFIGS:
        assert f"| {c.name} |" in table, c.name
    rows = json.loads((out / "filters.json").read_text())["results"]
    assert {r["backend"] for r in rows} == {"numba", "numpy"}
    assert all(np.isfinite(r["rmse"]) and r["ms_median"] > 0 for r in rows)
    key = sorted((tmp_path / "cache").glob("checker_plane-16x16-*.npz"))
    assert len(key) == 3                      # frame, shifted frame, second seed (noise floor)


def test_without_matplotlib_the_terminal_says_so_and_strips_are_written(tmp_path, monkeypatch):
    from softgl.bench import report

    monkeypatch.setattr(report, "_pyplot", lambda: (None, "matplotlib is missing (test)"))
    out, lines = tmp_path / "report", []
    filters.run_filters(out, quick=True, size=16, repeats=1, spp=2, numpy_size=16, scenes=("checker_plane",),
                        cache_dir=tmp_path / "cache", log=lines.append)
    assert any("matplotlib is missing" in line for line in lines)
    strip = out / "strip_checker_plane.png"
    assert strip.is_file() and not (out / "filters_pareto.png").exists()
    from softgl.io import read_image
    image = read_image(strip)
    assert image.shape[0] == 2 * 16 + 2 and image.std() > 0       # pictures over errors, 16 px crops


def _affine(px, py):
    """Window -> texture coordinates well inside a 64x32 texture (no wrap, no edge)."""
    s = 0.25 + 0.5 * px / 40.0
    t = 0.2 + 0.6 * py / 24.0
    return np.concatenate([s, t], 1), np.ones_like(px, bool)


@pytest.mark.parametrize("spp", [1, 3, 16])
def test_ground_truth_integrates_constant_and_ramps_exactly(spp):
    w, h = 64, 32
    i = np.arange(w, dtype=np.float64)[None, :].repeat(h, 0)
    j = np.arange(h, dtype=np.float64)[:, None].repeat(w, 1)
    tex = np.stack([np.full((h, w), 0.37), i, j, 2 * i - 3 * j], -1)      # constant, ramps in u, v, both
    img, cov = ground_truth.integrate(_affine, ground_truth.Bilinear2D(tex), 40, 24, spp=spp, seed=3)
    x = np.arange(40) + 0.5
    y = np.arange(24) + 0.5
    u = (0.25 + 0.5 * x / 40.0) * w - 0.5                # bilinear of a linear ramp is the ramp
    v = (0.2 + 0.6 * y / 24.0) * h - 0.5
    U, V = np.meshgrid(u, v)
    np.testing.assert_allclose(img[..., 0], 0.37, rtol=0, atol=1e-12)
    np.testing.assert_allclose(img[..., 1], U, rtol=0, atol=1e-9)
    np.testing.assert_allclose(img[..., 2], V, rtol=0, atol=1e-9)
    np.testing.assert_allclose(img[..., 3], 2 * U - 3 * V, rtol=0, atol=1e-9)
    assert np.all(cov == 1)


def test_ground_truth_box_filters_a_step_and_caches(tmp_path):
    """A step edge through a pixel integrates to its covered fraction; the cache is reused."""
    tex = np.zeros((1, 2, 4))
    tex[0, 1] = 1.0                                           # two texels: 0 | 1, CLAMP_TO_EDGE

    def mapping(px, py):   # pixel x in [0, 4) -> u in texel space: step where bilinear ramps 0.5..1.5
        return np.concatenate([px / 4.0, py * 0 + 0.5], 1), np.ones_like(px, bool)
    look = ground_truth.Bilinear2D(tex, ground_truth.CLAMP_TO_EDGE, ground_truth.CLAMP_TO_EDGE)
    img, _, info = ground_truth.ground_truth("step", {"v": 1}, mapping, look, 4, 1, spp=16, cache_dir=tmp_path)
    # value(x) = clamp(2 * x / 4 - 0.5, 0, 1): pixel means 0, 1/16 ... computed analytically
    def mean(a, b, n=200001):
        xs = np.linspace(a, b, n)
        return np.clip(xs / 2 - 0.5, 0, 1).mean()
    expect = [mean(k, k + 1) for k in range(4)]
    np.testing.assert_allclose(img[0, :, 0], expect, atol=2e-3)
    assert not info["cached"]
    again, _, info2 = ground_truth.ground_truth("step", {"v": 1}, mapping, look, 4, 1, spp=16, cache_dir=tmp_path)
    assert info2["cached"] and np.array_equal(img, again)


def test_filters_spread_over_dask_say_how_many_ran_side_by_side(tmp_path):
    pytest.importorskip("distributed")
    out = tmp_path / "report"
    report = filters.run_filters(out, quick=True, size=16, repeats=1, spp=2, numpy_size=16,
                                 scenes=("checker_plane",), cache_dir=tmp_path / "cache", log=lambda *a: None,
                                 scheduler="threads")
    assert report["meta"]["side_by_side"] == len(os.sched_getaffinity(0))
    assert "side by side" in (out / "filters.md").read_text()
    expected = [c.name for c in filters.CONFIGS if c.only_kind in (None, "2d")]
    suite = report["results"][:len(expected)]
    assert [r.config for r in suite] == expected                  # in the table's order, whatever finished first
    assert all(r.time_ratio > 0 for r in suite)


def test_only_the_filters_suite_takes_a_scheduler(capsys):
    from softgl.cli import main

    assert main(["bench", "scenes", "--scheduler", "threads"]) == 2
    assert "only the filters suite runs on Dask" in capsys.readouterr().err


@pytest.mark.parametrize("suite", ["sampling", "raster"])
def test_checkout_suites_say_they_need_a_checkout(suite, tmp_path, monkeypatch):
    from argparse import Namespace

    from softgl.bench import _script, bench_command
    monkeypatch.chdir(tmp_path)                   # an installed softgl: no benchmarks/ folder here
    with pytest.raises(ValueError, match="source checkout"):
        bench_command(Namespace(suite=suite))
    root = Path(__file__).resolve().parents[2]
    monkeypatch.chdir(root)
    assert _script(suite) == root / "benchmarks" / f"bench_{suite}.py"
