"""GLSL through the front end vs the hand-written Python shaders vs Mesa llvmpipe, same run.

    python benchmarks/bench_glsl.py [--scene envmap|earth] [--size 1024] [--repeats 3]

Prints the translation time of the scene's GLSL twins (preprocess, parse, check,
translate), the first compile of their kernels into an empty cache folder and the cached
load in a fresh process (both in subprocesses), then frame times: medians of rounds that
interleave the Python shaders (compiled), the GLSL shaders (compiled) and llvmpipe
running the same GLSL; each renders twice in its turn and the second render is timed.
Last, the images' agreement (PSNR of GLSL against Python and against llvmpipe).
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
from softgl.scene import earth, envmap_scene
from softgl.scene.frame import render_frame, with_glsl_shaders

SCENES = {"envmap": (envmap_scene.EnvmapScene, envmap_scene.build_frame),
          "earth": (earth.EarthScene, earth.build_frame)}


def compile_probe(name, size):
    """In a subprocess: translate the GLSL twins, render once, report the kernel times."""
    scene = SCENES[name][0](width=size, height=size)
    frame = SCENES[name][1](scene)
    t = time.perf_counter()
    frame = with_glsl_shaders(frame, compile=True)
    out = {"translate_s": time.perf_counter() - t}
    t = time.perf_counter()
    render_frame(frame)
    out["frame_s"] = time.perf_counter() - t
    for p in frame.passes:
        out[p.name] = p.program._compiler.stats.get("first_call_s")
    print(json.dumps(out))


def warm_time(frame) -> float:
    """Seconds of a render right after another (kernels loaded, caches warm)."""
    render_frame(frame)
    t = time.perf_counter()
    render_frame(frame)
    return time.perf_counter() - t


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--scene", choices=sorted(SCENES), default="envmap")
    ap.add_argument("--size", type=int, default=1024)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--probe", action="store_true", help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.probe:
        return compile_probe(args.scene, args.size)
    scene = SCENES[args.scene][0](width=args.size, height=args.size)
    print(f"{args.scene} scene {args.size}x{args.size}, effects {', '.join(scene.effects)}; "
          f"numba threads {sg.numba_config.threading_summary()['threads']}")

    with tempfile.TemporaryDirectory() as d:
        env = dict(os.environ, SOFTGL_CACHE=d)
        cmd = [sys.executable, __file__, "--probe", "--scene", args.scene, "--size", "64"]
        runs = [json.loads(subprocess.run(cmd, env=env, capture_output=True, text=True,
                                          check=True).stdout.splitlines()[-1]) for _ in range(2)]
    first, cached = runs
    print(f"translate the GLSL twins: {first['translate_s'] * 1e3:.0f} ms")
    for name in (k for k in first if k not in ("translate_s", "frame_s")):
        print(f"compile {name:7s}: first compile {first[name]:.2f} s, cached load {cached[name]:.3f} s "
              f"(fresh process)")

    python = SCENES[args.scene][1](scene)
    glsl = with_glsl_shaders(SCENES[args.scene][1](scene), compile=True)
    images = {"python": render_frame(python), "glsl": render_frame(glsl)}
    from softgl.testing import llvmpipe
    ok, why = llvmpipe.available()
    lf = None
    if ok:
        from softgl.testing.llvmpipe_frame import LlvmpipeFrame, psnr
        lf = LlvmpipeFrame(glsl)
        images["llvmpipe"] = lf.render()
    else:
        print(f"llvmpipe unavailable: {why}")
    times = {m: [] for m in ("python", "glsl", "llvmpipe")}
    for _ in range(args.repeats):                   # interleaved, so drift hits all alike
        times["python"].append(warm_time(python))
        times["glsl"].append(warm_time(glsl))
        if lf is not None:
            lf.render()
            t = time.perf_counter()
            lf.render()
            times["llvmpipe"].append(time.perf_counter() - t)
    med = {m: statistics.median(v) for m, v in times.items() if v}
    for m, v in med.items():
        ratio = f", {v / med['llvmpipe']:.2f}x llvmpipe" if "llvmpipe" in med else ""
        print(f"{m:9s} frame {v:.3f} s (median of {args.repeats}){ratio}")
    print(f"GLSL / Python: {med['glsl'] / med['python']:.3f}x (target 0.9-1.1x)")
    d = np.abs(images["glsl"] - images["python"])
    print(f"GLSL vs Python: max |diff| {d.max():.3g}")
    if ok:
        print(f"PSNR vs llvmpipe: GLSL {psnr(images['glsl'], images['llvmpipe']):.1f} dB, "
              f"Python {psnr(images['python'], images['llvmpipe']):.1f} dB; "
              f"GLSL vs Python {psnr(images['glsl'], images['python']):.1f} dB")


if __name__ == "__main__":
    main()
