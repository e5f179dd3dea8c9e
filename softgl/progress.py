"""What softgl tells the user while it works: when numba compiles, and how far long work is.

Both go to stderr and both stop under :func:`set_quiet` (the command line's ``--quiet``).

- The first numba compilation of a process prints one line saying so, for what and
  roughly how long it takes; :func:`compile_summary` then gives the count and seconds,
  which the command line prints when it finishes. Loading a kernel from numba's disk
  cache is not a compilation and prints nothing.
- :func:`task` reports the steps of work that runs longer than :data:`DELAY_S`, only
  on a terminal: a tqdm bar where tqdm is installed, otherwise one plain line per step.
  Tasks nest; only the outermost one reports, so a scene that renders seven frames
  shows seven steps, not the passes inside each frame.
"""
from __future__ import annotations

import contextlib
import contextvars
import sys
import threading
import time

from numba.core import event

#: Seconds of work before a progress display appears.
DELAY_S = 2.0

_quiet = False
_active: contextvars.ContextVar["_Task | None"] = contextvars.ContextVar("softgl_task", default=None)
_subject: contextvars.ContextVar[str | None] = contextvars.ContextVar("softgl_subject", default=None)


def set_quiet(quiet: bool) -> None:
    """Silence (True) or restore (False) the compile notice and progress displays."""
    global _quiet
    _quiet = bool(quiet)


def is_quiet() -> bool:
    """Whether :func:`set_quiet` silenced the notices and progress displays."""
    return _quiet


def say(message: str) -> None:
    """Print one line to stderr, unless quiet."""
    if not _quiet:
        print(message, file=sys.stderr, flush=True)


def _on_terminal() -> bool:
    return not _quiet and getattr(sys.stderr, "isatty", lambda: False)()


class _Task:
    """Steps of one piece of work, shown once it has run for DELAY_S (see the module docstring)."""

    def __init__(self, description: str, total: int | None, shown: bool):
        self.description, self.total, self.done = description, total, 0
        self.started = time.perf_counter()
        self.shown = shown
        self._bar = None

    def step(self, label: str = "") -> None:
        """One step finished; ``label`` says which."""
        self.done += 1
        if not self.shown or time.perf_counter() - self.started < DELAY_S:
            return
        try:
            from tqdm import tqdm
        except ImportError:
            of = f"/{self.total}" if self.total else ""
            say(f"softgl: {self.description}: {self.done}{of} {label} "
                f"({time.perf_counter() - self.started:.1f} s)".replace("  ", " "))
            return
        if self._bar is None:
            self._bar = tqdm(total=self.total, desc=f"softgl: {self.description}", file=sys.stderr, leave=False,
                             mininterval=0, initial=self.done - 1,
                             bar_format="{l_bar}{bar}| {n_fmt}/{total_fmt} [{elapsed}] {postfix}")
            self._bar.start_t -= time.perf_counter() - self.started     # elapsed from the task's start
        self._bar.set_postfix_str(label, refresh=False)
        self._bar.update(1)

    def close(self) -> None:
        if self._bar is not None:
            self._bar.close()


@contextlib.contextmanager
def task(description: str, total: int | None = None):
    """A piece of work of ``total`` steps; call ``.step(label)`` after each (see the module docstring)."""
    outer = _active.get()
    t = _Task(description, total, shown=outer is None and _on_terminal())
    token = _active.set(outer or t)
    try:
        yield t
    finally:
        _active.reset(token)
        t.close()


@contextlib.contextmanager
def hidden():
    """No progress display from the enclosed code (this thread or task), e.g. one frame of a sequence a caller reports."""
    token = _active.set(_Task("", None, shown=False))
    try:
        yield
    finally:
        _active.reset(token)


@contextlib.contextmanager
def working_on(subject: str):
    """Name what the enclosed code works on ("the earth scene"), for the compile notice."""
    token = _subject.set(subject)
    try:
        yield
    finally:
        _subject.reset(token)


def _current_subject() -> str | None:
    t = _active.get()
    return _subject.get() or (t.description if t is not None else None)


def _kernel_kind(dispatcher) -> str:
    """What a numba dispatcher compiles, in a user's words."""
    func = getattr(dispatcher, "py_func", None)
    module, name = getattr(func, "__module__", "") or "", getattr(func, "__name__", "a kernel")
    if module.startswith("softgl_kernels.fs"):
        return "a new fragment shader"
    if module.startswith("softgl_kernels."):
        return "a new sampler state"
    return f"{module}.{name}" if module else name


class _CompileNotice(event.Listener):
    """Counts numba compilations (cache misses) and announces the first of the process."""

    def __init__(self):
        self.lock = threading.Lock()
        self.depth, self.count, self.seconds, self.told, self.started = 0, 0, 0.0, False, 0.0

    def on_start(self, ev):
        with self.lock:
            self.depth += 1
            if self.depth > 1:          # a kernel compiled while compiling its caller
                return
            self.started = time.perf_counter()
            self.count += 1
            if self.told:
                return
            self.told = True
        from .caches import cache_root

        what = _current_subject() or _kernel_kind(ev.data.get("dispatcher") if ev.data else None)
        say(f"softgl: compiling numba kernels for {what}: first run on this machine only, "
            f"about 10-60 s; cached in {cache_root()} and softgl's __pycache__ "
            "(`softgl warmup` compiles ahead of time)")

    def on_end(self, ev):
        with self.lock:
            self.depth -= 1
            if self.depth == 0:
                self.seconds += time.perf_counter() - self.started


_NOTICE = _CompileNotice()
event.register("numba:compile", _NOTICE)


def compile_summary() -> tuple[int, float]:
    """(outermost numba compilations, seconds they took) in this process so far."""
    return _NOTICE.count, _NOTICE.seconds
