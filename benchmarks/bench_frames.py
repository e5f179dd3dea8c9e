"""Frames per second of an Earth sequence: one process, a local Dask cluster, Dask threads (issue 20).

    python benchmarks/bench_frames.py [--frames 64] [--size 512]

Every run renders the same frames (``time_of_day`` from 0 to 23.5) and writes them as PNG
files, as ``softgl render --frames`` does. "1 process" is a plain loop in this process
with numba on every core; "processes" is ``--scheduler processes`` (one single-threaded
worker process per core, started by the run and counted in its time); "threads" is
``--scheduler threads``. Kernels and the Earth's textures are cached on disk before the
first timed run (a warm-up frame), so each run pays what a user's second command pays.
The closing note turns the figures into what N machines would do.
"""
from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from softgl import progress  # noqa: E402
from softgl.frames import render_frames  # noqa: E402
from softgl.io import write_image  # noqa: E402
from softgl.scene.render import build_scene  # noqa: E402


def _sequential(frames: int, options: dict, folder: str) -> None:
    for i in range(frames):
        scene, render = build_scene("earth", {**options, "time_of_day": 23.5 * i / max(frames - 1, 1)})
        write_image(os.path.join(folder, f"frame_{i:04d}.png"), render(scene))


def _cluster_start(scheduler: str) -> float:
    """Seconds to start and stop an idle local cluster of this kind (part of each run's time)."""
    from softgl.frames import client_for

    started = time.perf_counter()
    with client_for(scheduler):
        return time.perf_counter() - started


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--frames", type=int, default=64)
    parser.add_argument("--size", type=int, default=512)
    args = parser.parse_args()
    options = {"width": args.size, "height": args.size}
    progress.set_quiet(True)
    with tempfile.TemporaryDirectory() as warm:
        _sequential(1, options, warm)
    cores = len(os.sched_getaffinity(0))
    rows = []
    for label, scheduler in (("1 process", None), ("processes", "processes"), ("threads", "threads")):
        with tempfile.TemporaryDirectory() as folder:
            started = time.perf_counter()
            if scheduler is None:
                _sequential(args.frames, options, folder)
            else:
                render_frames("earth", args.frames, sweep={"time_of_day": "0:23.5"}, options=options,
                              output=os.path.join(folder, "frame_%04d.png"), scheduler=scheduler)
            seconds = time.perf_counter() - started
        startup = 0.0 if scheduler is None else _cluster_start(scheduler)
        rows.append((label, seconds, args.frames / seconds, startup))
        print(f"{label:>10}: {args.frames} frames {args.size}x{args.size} in {seconds:6.1f} s = "
              f"{args.frames / seconds:5.2f} frames/s (cluster start-up {startup:.1f} s)", flush=True)
    base = rows[0][2]
    print(f"\n| run | frames/s | speed-up |\n|---|---|---|")
    for label, _, fps, _ in rows:
        print(f"| {label} | {fps:.2f} | {fps / base:.2f}x |")
    best = max(rows[1:], key=lambda r: r[2])
    per_frame = 1.0 / best[2]
    print(f"\nOn this machine ({cores} cores) the best Dask run ({best[0]}) gives {best[2] / base:.2f}x one process. "
          f"Frames are independent, so N such machines give up to N x {best[2]:.2f} frames/s: "
          f"{args.frames} frames take about {best[3]:.0f} s of start-up plus {args.frames * per_frame:.0f} s / N, "
          "as long as frames outnumber workers. Its limits: each new worker pays its first frame's kernel "
          "load (seconds, or a minute of numba compiling on a machine without softgl's caches: run "
          "`softgl warmup` there), each machine decodes or maps the Earth's textures once, and every frame's "
          f"colour ({args.size * args.size * 16 / 1e6:.0f} MB of float32) comes back to the client, which "
          "writes the files.")


if __name__ == "__main__":
    main()
