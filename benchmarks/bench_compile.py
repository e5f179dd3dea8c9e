"""Fused shader compilation: a scene eager vs compiled vs Mesa llvmpipe, same run.

    python benchmarks/bench_compile.py [--scene envmap|earth] [--size 1024] [--repeats 3]

Prints frame times (medians of rounds that interleave eager, compiled and llvmpipe, so a
drift in machine speed hits all alike; in its turn each renders twice, the second timed)
and ratios to llvmpipe, the breakdown of each pass
(fragment shading vs the rest: vertex stage, setup, rasterization, depth/resolve), what sampling costs
inside the compiled shading (the same kernels with every lookup replaced by a constant),
the image difference between the paths, and the compile times: the first compile into
an empty cache folder and the cached load in a fresh process (both in subprocesses).
"""
from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

import softgl as sg
from softgl.compile import FragmentCompiler
from softgl.scene import earth, envmap_scene
from softgl.scene.frame import render_frame

SCENES = {"envmap": (envmap_scene.EnvmapScene, envmap_scene.build_frame),
          "earth": (earth.EarthScene, earth.build_frame)}


class _Timed:
    """Wraps an eager fragment shader to measure the time spent inside it."""

    def __init__(self, fn):
        self.fn, self.seconds = fn, 0.0

    def __call__(self, f, u):
        t = time.perf_counter()
        try:
            return self.fn(f, u)
        finally:
            self.seconds += time.perf_counter() - t


def make_frame(name, scene, mode):
    """The scene's frame with every pass eager, compiled, or compiled without sampling."""
    frame = SCENES[name][1](scene)
    for p in frame.passes:
        fs = p.program.fragment
        if mode == "eager":
            fs = _Timed(fs)
        p.program = sg.Program(p.program.vertex, fs, compile=mode != "eager")
        if mode == "no sampling":
            p.program._compiler = FragmentCompiler(fs, True, sampling=False)
    return frame


def time_frame(frame):
    """One timed render: the image and {"total": s, pass: (pass s, shading s)}."""
    for p in frame.passes:
        if isinstance(p.program.fragment, _Timed):
            p.program.fragment.seconds = 0.0
    t = time.perf_counter()
    img = render_frame(frame)
    row = {"total": time.perf_counter() - t}
    for p in frame.passes:
        c = p.program._compiler
        shade = (c.stats.get("shade_s") if c is not None and c.failed is None else
                 p.program.fragment.seconds if isinstance(p.program.fragment, _Timed) else float("nan"))
        row[p.name] = (frame.timings[p.name], shade)
    return img, row


def compile_probe(name, size):
    """In a subprocess: build the compiled frame once and report the first-call kernel times."""
    scene = SCENES[name][0](width=size, height=size)
    frame = make_frame(name, scene, "compiled")
    t = time.perf_counter()
    render_frame(frame)
    out = {"frame_s": time.perf_counter() - t}
    for p in frame.passes:
        st = p.program._compiler.stats
        out[p.name] = {"first_call_s": st.get("first_call_s"), "nodes": st.get("nodes"),
                       "lookups": st.get("lookups"), "trace_s": st.get("trace_s")}
    print(json.dumps(out))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--scene", choices=sorted(SCENES), default="envmap")
    ap.add_argument("--size", type=int, default=1024)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--probe", action="store_true", help=argparse.SUPPRESS)
    ap.add_argument("--no-compile-times", action="store_true")
    args = ap.parse_args()
    if args.probe:
        return compile_probe(args.scene, args.size)

    scene = SCENES[args.scene][0](width=args.size, height=args.size)
    print(f"{args.scene} scene {args.size}x{args.size}, effects {', '.join(scene.effects)}; "
          f"numba threads {sg.numba_config.threading_summary()['threads']}")

    if not args.no_compile_times:
        with tempfile.TemporaryDirectory() as d:
            env = dict(os.environ, SOFTGL_CACHE=d)
            cmd = [sys.executable, __file__, "--probe", "--scene", args.scene, "--size", "64"]
            first = json.loads(subprocess.run(cmd, env=env, capture_output=True, text=True, check=True).stdout.splitlines()[-1])
            cached = json.loads(subprocess.run(cmd, env=env, capture_output=True, text=True, check=True).stdout.splitlines()[-1])
        for name in (k for k in first if k != "frame_s"):
            print(f"compile {name:7s}: first compile {first[name]['first_call_s']:.2f} s, cached load "
                  f"{cached[name]['first_call_s']:.3f} s (fresh process), {first[name]['nodes']} nodes, "
                  f"{first[name]['lookups']} lookups, trace {first[name]['trace_s'] * 1e3:.1f} ms")

    frames = {m: make_frame(args.scene, scene, m) for m in ("eager", "compiled", "no sampling")}
    from softgl.testing import llvmpipe
    ok, why = llvmpipe.available()
    lf = None
    if ok:
        from softgl.testing.llvmpipe_frame import LlvmpipeFrame, psnr
        lf = LlvmpipeFrame(frames["compiled"])
        gl_img = lf.render()
    else:
        print(f"llvmpipe unavailable: {why}")
    for f in frames.values():
        render_frame(f)                      # warm-up: compiles / loads kernels
    # rounds interleave the paths and llvmpipe, so a drift in machine speed hits them alike;
    # each renders twice in its turn and the second render is timed, so each runs warm
    runs = {m: [] for m in frames}
    gl_runs = []
    for _ in range(args.repeats):
        for m, f in frames.items():
            render_frame(f)
            runs[m].append(time_frame(f))
        if lf is not None:
            lf.render()
            t = time.perf_counter()
            lf.render()
            gl_runs.append(time.perf_counter() - t)
    results = {}
    for m, rs in runs.items():
        img, best = min(rs, key=lambda r: r[1]["total"])
        best["median"] = statistics.median(r[1]["total"] for r in rs)
        results[m] = (img, best)
    gl_time = statistics.median(gl_runs) if gl_runs else None
    if gl_time:
        print(f"llvmpipe   frame {gl_time:.3f} s (median of {len(gl_runs)}, min {min(gl_runs):.3f})")
    for m, (img, r) in results.items():
        if m == "no sampling":
            continue
        ratio = f"  {r['median'] / gl_time:.2f}x llvmpipe (medians)" if gl_time else ""
        parts = "; ".join(f"{k} {v[0]:.3f} s (shading {v[1]:.3f} s, rest {v[0] - v[1]:.3f} s)"
                          for k, v in r.items() if isinstance(v, tuple))
        print(f"{m:9s}  frame {r['total']:.3f} s (best of {args.repeats}, median {r['median']:.3f}){ratio}\n"
              f"           {parts}")
    sampled, unsampled = results["compiled"][1], results["no sampling"][1]
    for k, v in sampled.items():
        if isinstance(v, tuple):
            print(f"sampling in {k}: {v[1] - unsampled[k][1]:.3f} s of {v[1]:.3f} s shading "
                  f"(the same kernel without lookups shades in {unsampled[k][1]:.3f} s)")
    a, b = results["eager"][0], results["compiled"][0]
    d = np.abs(a - b)
    print(f"compiled vs eager: max |diff| {d.max():.3g}, {np.count_nonzero(d)} of {d.size} values differ")
    if ok:
        print(f"PSNR vs llvmpipe: eager {psnr(a, gl_img):.1f} dB, compiled {psnr(b, gl_img):.1f} dB")
    if gl_time:
        e, c = results["eager"][1]["median"], results["compiled"][1]["median"]
        print(f"speed-up compiled over eager {e / c:.2f}x; compiled/llvmpipe {c / gl_time:.2f}x "
              f"(target <= 1.0x)")


if __name__ == "__main__":
    main()
