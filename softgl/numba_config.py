"""The one place numba is configured for softgl.

Every kernel is compiled with ``cache=True`` so that the first-call compile cost is
paid once per machine, not once per process. ``NUMBA_DISABLE_JIT=1`` runs every kernel
as plain Python (for a debugger or a traceback inside a kernel); the test suite reruns
a representative subset that way in a subprocess (tests/test_numba_config.py), so the
kernels stay valid Python.
A compilation (not a load from the disk cache) is announced once per process on stderr
(:mod:`softgl.progress`), so a first draw that waits for numba says why.
"""
from __future__ import annotations

import contextlib
import contextvars

import numba

from . import progress  # noqa: F401  registers the one-time notice when numba compiles

#: Serial kernel: cached, no fast-math (GLSL float32 semantics need IEEE rounding and NaN),
#: IEEE division (x / 0 is +-inf or NaN, as in GLSL, not a ZeroDivisionError).
njit = numba.njit(cache=True, nogil=True, fastmath=False, error_model="numpy")

#: Scalar helper that divides as numpy does (x / 0 is inf or NaN, not an error), for the
#: ones softgl.compile's generated kernels (error_model="numpy") call too; inlined into
#: its callers, so a per-fragment helper costs no call.
njit_numpy_errors = numba.njit(cache=True, nogil=True, fastmath=False, error_model="numpy",
                               inline="always")

#: Serial function inlined into its callers (numba IR), so that constant arguments there
#: fold its branches away: one body serves specialised kernels.
njit_inline = numba.njit(cache=True, nogil=True, fastmath=False, inline="always")

#: Parallel kernel: the same, spread over the numba thread pool with ``numba.prange``.
njit_parallel = numba.njit(cache=True, nogil=True, fastmath=False, error_model="numpy", parallel=True)

#: Generated fragment kernels (softgl.compile): the same, with numpy's error model, so a
#: float division by zero is IEEE (inf or NaN) as in GLSL, not a ZeroDivisionError.
njit_ieee = numba.njit(cache=True, nogil=True, fastmath=False, error_model="numpy")

prange = numba.prange


def threading_summary() -> dict:
    """Return the numba threading layer and thread count, for ``softgl info``."""
    try:
        layer = numba.threading_layer()
    except ValueError:  # no parallel kernel has run yet
        layer = "not yet initialised (" + numba.config.THREADING_LAYER + " requested)"
    return {"numba": numba.__version__, "threading_layer": layer,
            "threads": numba.get_num_threads(), "jit_disabled": bool(numba.config.DISABLE_JIT)}


_POOLS: dict = {}                     # thread count -> ThreadPoolExecutor


def run_chunks(kernel, start: int, n: int, args: tuple):
    """``kernel(lo, hi, *args)`` over [start, n) in chunks, on numba.get_num_threads() threads.

    The kernel is nogil, so Python threads run it in parallel. They replace a numba
    ``prange`` kernel, whose parfor compilation costs 1.5-3.5 s per kernel; one Python
    call per chunk costs microseconds. Eight chunks per thread balance uneven work.
    """
    threads = numba.get_num_threads()
    if threads == 1 or n - start < 256:
        kernel(start, n, *args)
        return
    if threads not in _POOLS:
        from concurrent.futures import ThreadPoolExecutor
        _POOLS[threads] = ThreadPoolExecutor(threads, thread_name_prefix="softgl-shade")
    step = -(-(n - start) // (8 * threads))
    jobs = [_POOLS[threads].submit(kernel, lo, min(n, lo + step), *args) for lo in range(start, n, step)]
    for job in jobs:
        job.result()


BACKENDS = ("numba", "numpy")
_backend: contextvars.ContextVar[str] = contextvars.ContextVar("softgl_backend", default="numba")


def current_backend() -> str:
    """The backend hot operations use now: "numba" (fast path, default) or "numpy" (reference)."""
    return _backend.get()


@contextlib.contextmanager
def use_backend(name: str):
    """Run the enclosed code on the "numba" fast path or the "numpy" reference path.

    >>> with use_backend("numpy"):
    ...     current_backend()
    'numpy'
    """
    if name not in BACKENDS:
        raise ValueError(f"backend: unknown value {name!r}; expected one of {', '.join(BACKENDS)}")
    token = _backend.set(name)
    try:
        yield
    finally:
        _backend.reset(token)
