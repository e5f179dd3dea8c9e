"""Timing method of every softgl benchmark.

The machine is small (2 cores) and noisy, so:

* a **warm-up** call runs first; its time (numba compile, or loading the compiled kernel
  from numba's ``cache=True`` cache, plus first-touch allocation) is reported on its own
  and never mixed into the steady-state numbers;
* then ``repeats`` timed calls: the **median** is the number, **min** and **max** are
  shown beside it so the spread is visible;
* comparisons are printed as **ratios** against a baseline measured in the same run.
"""
from __future__ import annotations

import statistics
import time
from dataclasses import asdict, dataclass, field


@dataclass
class Timing:
    """Seconds: ``first`` (the warm-up call), then ``median``/``min``/``max`` of ``runs``."""

    first: float
    runs: list[float] = field(default_factory=list)

    @property
    def median(self) -> float:
        return statistics.median(self.runs) if self.runs else self.first

    @property
    def min(self) -> float:
        return min(self.runs) if self.runs else self.first

    @property
    def max(self) -> float:
        return max(self.runs) if self.runs else self.first

    @property
    def warmup_overhead(self) -> float:
        """First-call time beyond a steady call: compile / cache load / first allocation."""
        return max(0.0, self.first - self.median)

    def ms(self) -> str:
        """"median [min-max] ms" for tables."""
        return f"{1e3 * self.median:.1f} [{1e3 * self.min:.1f}-{1e3 * self.max:.1f}]"

    def as_dict(self) -> dict:
        d = asdict(self)
        d.update(median=self.median, min=self.min, max=self.max, warmup_overhead=self.warmup_overhead)
        return d


def measure(fn, repeats: int = 3, warmup: bool = True):
    """Call ``fn()`` once to warm up (timed apart), then ``repeats`` times.

    Returns ``(Timing, last_result)``; ``fn``'s result of the last call is kept so that
    the caller can check what was timed.
    """
    started = time.perf_counter()
    result = fn()
    first = time.perf_counter() - started
    runs = []
    for _ in range(repeats if warmup else max(0, repeats - 1)):
        started = time.perf_counter()
        result = fn()
        runs.append(time.perf_counter() - started)
    if not warmup:
        runs.insert(0, first)
    return Timing(first, runs), result


def ratio(value: float, baseline: float) -> float:
    """value / baseline, inf when the baseline is zero."""
    return value / baseline if baseline > 0 else float("inf")


class Stopwatch:
    """Accumulates the seconds spent inside ``with watch:`` blocks (nestable calls add up)."""

    def __init__(self):
        self.seconds = 0.0
        self.calls = 0

    def __enter__(self):
        self._t = time.perf_counter()
        return self

    def __exit__(self, *exc):
        self.seconds += time.perf_counter() - self._t
        self.calls += 1
        return False

    def reset(self):
        self.seconds, self.calls = 0.0, 0
