"""softgl's benchmarks: what accuracy costs in time.

``softgl bench filters -o DIR``: every filter mode and precision knob against a float64
ground truth (:mod:`.filters`); ``softgl bench scenes -o DIR``: frame time of the earth
and envmap scenes per effect, split by pipeline stage, with Mesa llvmpipe's time for the
same GLSL scene as a ratio (:mod:`.scenes`). ``sampling`` and ``raster`` run the
throughput scripts ``benchmarks/bench_sampling.py`` / ``bench_raster.py`` of a source
checkout (they are not installed with the package), from the current directory.
Timing method: :mod:`.timing`.
"""
from __future__ import annotations

import runpy
import sys
from pathlib import Path

SUITES = ("filters", "scenes", "sampling", "raster")


def _script(suite: str) -> Path:
    """benchmarks/bench_SUITE.py under the current directory, a softgl source checkout."""
    path = Path.cwd() / "benchmarks" / f"bench_{suite}.py"
    if not path.is_file():
        raise ValueError(f"suite {suite!r}: runs benchmarks/bench_{suite}.py of a softgl source checkout "
                         f"(not part of an installed softgl); run it from the checkout's root folder "
                         f"(not found: {path})")
    return path


def bench_command(args) -> None:
    """Entry of ``softgl bench``: ``args.suite``, ``args.output`` (folder), ``args.quick``, ``args.scheduler``."""
    suite = getattr(args, "suite", "filters") or "filters"
    out = getattr(args, "output", None) or "bench-report"
    quick = bool(getattr(args, "quick", False))
    scheduler = getattr(args, "scheduler", None)
    if scheduler is not None and suite != "filters":
        raise ValueError(f"--scheduler: only the filters suite runs on Dask, not {suite!r}")
    if suite == "filters":
        from .filters import run_filters
        run_filters(out, quick=quick, scheduler=scheduler)
    elif suite == "scenes":
        from .scenes import run_scenes
        run_scenes(out, quick=quick)
    elif suite in ("sampling", "raster"):
        path = _script(suite)
        saved = sys.argv
        sys.argv = [str(path)]
        try:
            runpy.run_path(str(path), run_name="__main__")
        finally:
            sys.argv = saved
    else:
        raise ValueError(f"suite: unknown value {suite!r}; expected one of {', '.join(SUITES)}")


__all__ = ["bench_command", "SUITES"]
