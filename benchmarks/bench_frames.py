"""Frames per second of an Earth sequence: one process, a local Dask cluster, Dask threads.

    python benchmarks/bench_frames.py [--frames 64] [--size 512]

Every run renders the same frames (``time_of_day`` from 0 to 23.5) and writes them as PNG
files, as ``softgl render --frames`` does. "1 process" is a plain loop in this process
with numba on every core; "processes" is ``--scheduler processes`` (one single-threaded
worker process per core); "threads" is ``--scheduler threads``. Each Dask kind runs twice
on one cluster: cold (the cluster's start and each worker's first kernel loads counted)
and warm (what the next hundred frames cost). Kernels and the Earth's textures are in
softgl's disk caches before the first timed run (a warm-up frame). The closing note turns
the figures into what N machines would do.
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
from softgl.frames import client_for, render_frames  # noqa: E402
from softgl.io import write_image  # noqa: E402
from softgl.scene.render import build_scene  # noqa: E402


def _sequential(frames: int, options: dict, folder: str) -> None:
    for i in range(frames):
        scene, render = build_scene("earth", {**options, "time_of_day": 23.5 * i / max(frames - 1, 1)})
        write_image(os.path.join(folder, f"frame_{i:04d}.png"), render(scene))


def _timed_run(frames: int, options: dict, scheduler) -> float:
    """Seconds to render and write the frames: in this process (``scheduler`` None) or through Dask."""
    with tempfile.TemporaryDirectory() as folder:
        started = time.perf_counter()
        if scheduler is None:
            _sequential(frames, options, folder)
        else:
            render_frames("earth", frames, sweep={"time_of_day": "0:23.5"}, options=options,
                          output=os.path.join(folder, "frame_%04d.png"), scheduler=scheduler)
        return time.perf_counter() - started


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--frames", type=int, default=64)
    parser.add_argument("--size", type=int, default=512)
    args = parser.parse_args()
    options = {"width": args.size, "height": args.size}
    progress.set_quiet(True)
    _timed_run(1, options, None)         # kernels and textures into softgl's disk caches
    cores = len(os.sched_getaffinity(0))
    print(f"{args.frames} Earth frames {args.size}x{args.size}, {cores} cores, load average before "
          f"{os.getloadavg()[0]:.1f}")
    rows = [("1 process", None, _timed_run(args.frames, options, None))]
    print(f"{rows[0][0]:>10}: {rows[0][2]:6.1f} s = {args.frames / rows[0][2]:5.2f} frames/s", flush=True)
    for scheduler in ("processes", "threads"):
        started = time.perf_counter()
        with client_for(scheduler) as client:
            startup = time.perf_counter() - started
            cold = _timed_run(args.frames, options, client)
            warm = _timed_run(args.frames, options, client)
        rows.append((scheduler, startup + cold, warm))
        print(f"{scheduler:>10}: {startup + cold:6.1f} s = {args.frames / (startup + cold):5.2f} frames/s "
              f"from a cold start (cluster {startup:.1f} s, each worker's first frame loads the kernels); "
              f"warm workers {warm:6.1f} s = {args.frames / warm:5.2f} frames/s", flush=True)
    base = args.frames / rows[0][2]
    print("\n| run | frames/s, cold | frames/s, warm | speed-up, warm |\n|---|---|---|---|")
    print(f"| 1 process | | {base:.2f} | 1.00x |")
    for label, cold, warm in rows[1:]:
        print(f"| {label} | {args.frames / cold:.2f} | {args.frames / warm:.2f} | {args.frames / warm / base:.2f}x |")
    label, cold, warm = max(rows[1:], key=lambda r: -r[2])
    fps = args.frames / warm
    print(f"\nOn this machine ({cores} cores) warm {label} workers give {fps / base:.2f}x one process. Frames are "
          f"independent, so N such machines give up to N x {fps:.2f} frames/s once their workers are warm: "
          f"{args.frames} frames take about {max(cold - warm, 0.0):.0f} s of start-up (the cluster, each worker's "
          f"first kernel loads) plus {warm:.0f} s / N, while frames "
          "outnumber workers. The limits: each new worker pays its first frame's kernel load (seconds; a minute "
          "of numba compiling on a machine without softgl's caches: run `softgl warmup` there first), each "
          "machine decodes or maps the Earth's textures once, and every frame's colour "
          f"({args.size * args.size * 16 / 1e6:.0f} MB of float32) comes back to the client, which writes the files.")


if __name__ == "__main__":
    main()
