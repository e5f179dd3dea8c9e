"""Trace a fragment shader, generate its kernel, cache it on disk, run it on quad records.

Why tracing: the user's shader is ordinary Python over numpy arrays with build-time
Python control flow (effect sets, ``if u.schlick``); running it once on symbolic values
executes all of that Python and records only the per-fragment arithmetic, so one
mechanism handles closures, helper functions, loops over channels and imported
helpers, with no parser for Python's grammar. What cannot be traced (a Python ``if``
on a per-fragment value, fancy indexing of the fragment axis, an unknown numpy
function) raises :class:`Unsupported` at the exact line, and the shader runs eagerly.

Per draw the shader is traced again (milliseconds) with the draw's uniforms: concrete
values become kernel parameters, so the generated source -- hence the kernel -- is the
same from draw to draw unless the specialisation changes (varying layout, sampler
kinds, build-time branches). The source is hashed (with the sources of the softgl
code it calls, whose changes numba's cache would not see) and written to
``$SOFTGL_CACHE/kernels`` (default ``~/.cache/softgl/kernels``); numba caches the machine
code beside it.
"""
from __future__ import annotations

import hashlib
import inspect
import sys
import time
import traceback
import warnings
from pathlib import Path

import numpy as np

from ..caches import cache_root
from ..glsl.trace import Unsupported, traceable, tracing
from ..glsl.derivatives import check_precision, derivative_precision
from ..numba_config import run_chunks
from ..texture import specialize
from . import codegen, lookups
from .sym import B, F4, F8, Graph, Sym


class CompileFallbackWarning(UserWarning):
    """A fragment shader could not be compiled and runs eagerly."""


def cache_dir() -> Path:
    """The generated kernels' folder, ``kernels/`` under softgl's cache root (created)."""
    p = cache_root() / "kernels"
    p.mkdir(parents=True, exist_ok=True)
    return p


class _TracedFragments:
    """``f`` while tracing: varyings, gl_FragCoord, gl_FrontFacing as Syms."""

    def __init__(self, g: Graph, smooth_layout, flat_layout):
        self._g = g
        self._layout = {v.name: ("smooth", v) for v in smooth_layout}
        self._layout.update({v.name: ("flat", v) for v in flat_layout})

    def __getattr__(self, name):
        g = self.__dict__["_g"]
        if name == "gl_FragCoord":
            ids = [g.add("in", (("fc", c),), F4) for c in range(4)]
        elif name == "gl_FrontFacing":
            return Sym(g, np.asarray(g.add("in", (("front",),), B), object).reshape(()), B)
        elif name == "discard":
            raise Unsupported("discard")
        elif name in self._layout:
            which, v = self._layout[name]
            if len(v.shape) > 1:
                raise Unsupported(f"varying {name} of shape {v.shape} per vertex")
            n = v.shape[0] if v.shape else 1
            ids = [g.add("in", ((which, v.start + c),), F4) for c in range(n)]
            if not v.shape:
                return Sym(g, np.asarray(ids[0], object).reshape(()), F4)
        else:
            raise AttributeError(f"fragment shader input {name!r}: no such varying")
        return Sym(g, np.asarray(ids + [None], object)[:-1], F4)


def _where(exc: BaseException, fn) -> str:
    """file:line: code of the innermost frame of user code (outside softgl and numpy)."""
    pkg = str(Path(__file__).resolve().parents[1])
    best = None
    for frame, lineno in traceback.walk_tb(exc.__traceback__):
        f = frame.f_code.co_filename
        if f.startswith(pkg) or "/numpy/" in f or f.startswith("<"):
            continue
        best = (f, lineno)
    if best is None:
        try:
            best = (inspect.getsourcefile(fn), inspect.getsourcelines(fn)[1])
        except (OSError, TypeError):
            return "?"
    f, lineno = best
    import linecache
    return f"{f}:{lineno}: {linecache.getline(f, lineno).strip()}"


def _digest() -> str:
    """Hash of what a generated fragment kernel runs besides its own source.

    numba's cache sees only the generated file, not the softgl code it calls, so that
    code's source is part of the key (the lookups it calls have their own key, see
    lookups.dependencies_digest).
    """
    if not _DIGESTS:
        h = hashlib.sha256(lookups.dependencies_digest().encode())
        h.update(Path(sys.modules[codegen.__name__].__file__).read_bytes())
        _DIGESTS.append(h.hexdigest())
    return _DIGESTS[0]


_DIGESTS: list[str] = []


def load_module(src: str, prefix: str):
    """Write ``src`` to the cache folder (keyed by its hash) and import it, once per process."""
    return specialize.load_source(src, prefix, _digest())


class FragmentCompiler:
    """The compiled form of one fragment shader: ``run`` shades quad records, or returns None (eager)."""

    def __init__(self, fragment, mode="auto", *, sampling: bool = True, derivatives: str = "fine"):
        """``sampling=False``: every lookup returns (0.5, 0.5, 0.5, 1), to profile the rest.
        ``derivatives``: the precision of plain dFdx / dFdy / fwidth (Program's option)."""
        if mode not in (True, "auto"):
            raise ValueError(f"compile: expected True, False or 'auto', got {mode!r}")
        self.fragment = fragment
        self.derivatives = check_precision("derivatives", derivatives)
        self.mode = mode
        self.sampling = sampling
        self.failed: str | None = None
        self.stats: dict = {}

    def trace(self, smooth_layout, flat_layout, uniforms):
        g = Graph()
        f = _TracedFragments(g, smooth_layout, flat_layout)
        with tracing(), derivative_precision(self.derivatives), np.errstate(all="ignore"):
            out = self.fragment(f, uniforms)
        if not isinstance(out, Sym):
            raise Unsupported("a fragment shader whose colour does not depend on the fragment")
        if out.vshape != (4,):
            raise ValueError(f"fragment shader: expected a (k, 4) colour array, got (k, {out.vshape})")
        if out.dt == B:
            raise TypeError("fragment shader: expected a float32 colour array, got dtype bool")
        outs = [g.cast(int(i), F4) for i in out.ids]
        return g, outs

    def _fail(self, exc, what):
        self.failed = f"{what}"
        if self.mode is True:
            raise exc
        warnings.warn(f"softgl.compile: fragment shader {getattr(self.fragment, '__qualname__', self.fragment)!r} "
                      f"runs eagerly: {what}", CompileFallbackWarning, stacklevel=5)
        return None

    def prepare(self, vout, uniforms):
        """(kernel, graph, outputs) for this draw, or None if the shader must run eagerly."""
        if self.failed is not None:
            return None
        started = time.perf_counter()
        try:
            g, outs = self.trace(vout.smooth_layout, vout.flat_layout, uniforms)
        except Exception as exc:                      # noqa: BLE001  any trace failure means eager
            op = exc.operation if isinstance(exc, Unsupported) else f"{type(exc).__name__}: {exc}"
            return self._fail(exc, f"{op} (at {_where(exc, self.fragment)})")
        traced = time.perf_counter()
        src, summary = codegen.generate(g.nodes, outs, g.sampler_states(),
                                       (len(g.params[F4]), len(g.params[F8])), self.sampling)
        try:
            module = load_module(src, "fs")
            kernel, key = module.kernel, module.__name__.rsplit(".", 1)[1]
        except Exception as exc:                      # noqa: BLE001
            return self._fail(exc, f"internal error generating the kernel: {type(exc).__name__}: {exc}")
        self.stats.update(summary, key=key, trace_s=traced - started)
        return kernel, g, outs

    def run(self, prepared, tri, quads, vout, orig_tris, smooth):
        kernel, g, outs = prepared
        r = len(quads)
        color = np.empty((4 * r, 4), np.float32)
        z = np.empty(4 * r, np.float32)
        ns = max(len(g.samplers), 1)
        counts = np.zeros((r, ns), np.int64)
        if vout.flat_layout:
            prov = np.ascontiguousarray(orig_tris[tri.prim, 2], np.int64)
            flat = np.ascontiguousarray(vout.flat, np.float32)
        else:
            prov = np.zeros(len(tri), np.int64)
            flat = np.zeros((1, 1), np.float32)
        samp = [lookups.sampler_pointers(s) for s in g.samplers]
        p4 = np.asarray(g.params[F4], np.float32)
        p8 = np.asarray(g.params[F8], np.float64)
        started = time.perf_counter()
        first = not getattr(kernel, "signatures", None)
        args = (quads.qx, quads.qy, quads.tri, tri.vert, tri.edge, tri.area2, tri.zs, tri.inv_w, tri.front,
                np.ascontiguousarray(smooth, np.float32), flat, prov, p4, p8, *samp, color, z, counts)
        try:
            done = 0
            if first:                      # compile once, on one quad, before the threads start
                done = min(r, 1)
                kernel(0, done, *args)
            run_chunks(kernel, done, r, args)
        except Exception as exc:                      # noqa: BLE001
            if self.mode is True:
                raise
            self._fail(exc, f"internal error compiling the kernel: {type(exc).__name__}: {exc}")
            return None
        elapsed = time.perf_counter() - started
        if first:
            self.stats["first_call_s"] = elapsed
        else:
            self.stats["shade_s"] = elapsed
        total = counts.sum(axis=0)
        for k, s in enumerate(g.samplers):
            s.lookups += int(total[k])
        return color, z, np.ones(4 * r, bool)
