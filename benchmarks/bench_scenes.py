"""Frame time of the earth and envmap scenes per effect and stage, with llvmpipe ratios.

Thin wrapper over ``softgl.bench.scenes`` (same as ``softgl bench scenes``):
``python benchmarks/bench_scenes.py -o DIR [--quick] [--sizes 512,1024]``.
"""
from __future__ import annotations

import argparse

from softgl.bench.scenes import run_scenes


def main(argv=None) -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("-o", "--output", default="bench-report")
    p.add_argument("--quick", action="store_true", help="256x256 only, one timed run")
    p.add_argument("--sizes", default=None, help="comma-separated frame sizes, e.g. 512,1024")
    p.add_argument("--repeats", type=int, default=None)
    p.add_argument("--scenes", default="earth,envmap")
    a = p.parse_args(argv)
    run_scenes(a.output, quick=a.quick, repeats=a.repeats, scenes=tuple(a.scenes.split(",")),
               sizes=tuple(int(s) for s in a.sizes.split(",")) if a.sizes else None)


if __name__ == "__main__":
    main()
