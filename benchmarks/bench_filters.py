"""Accuracy vs time of every texture filter mode and precision knob.

Thin wrapper over ``softgl.bench.filters`` (same as ``softgl bench filters``), for
people running from a checkout: ``python benchmarks/bench_filters.py -o DIR [--quick]
[--size N] [--scenes a,b]``. Writes filters.md/.csv/.json, filters_pareto.png and
strip_<scene>.png into DIR.
"""
from __future__ import annotations

import argparse

from softgl.bench.filters import run_filters


def main(argv=None) -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("-o", "--output", default="bench-report")
    p.add_argument("--quick", action="store_true", help="smaller frames and textures, fewer repeats")
    p.add_argument("--size", type=int, default=None, help="frame size N (N x N)")
    p.add_argument("--scenes", default=None, help="comma-separated subset of the scenes")
    p.add_argument("--repeats", type=int, default=None)
    a = p.parse_args(argv)
    run_filters(a.output, quick=a.quick, size=a.size, repeats=a.repeats,
                scenes=a.scenes.split(",") if a.scenes else None)


if __name__ == "__main__":
    main()
