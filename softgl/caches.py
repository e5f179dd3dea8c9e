"""softgl's on-disk caches: where they live, how big they are, clearing them, and derived arrays.

The root is ``$SOFTGL_CACHE``, else ``~/.cache/softgl``. It holds ``kernels/``
(generated fragment kernels, :func:`softgl.compile.cache_dir`), ``ground_truth/`` (the
filter benchmarks' reference images) and ``derived/``: arrays computed from data files (the Earth's relief, its clouds) that
take seconds to rebuild. A derived array is keyed by what it is computed from -- each
source file's path, size and modification time, the parameters, and the source of the
module that computes it -- so editing either makes a new entry, never a stale hit,
and the new entry replaces the older ones of its name. Writes are atomic (a temporary file renamed into place), so a killed process leaves
no half-written entry.
"""
from __future__ import annotations

import hashlib
import inspect
import json
import os
import re
import shutil
import tempfile
from pathlib import Path

import numpy as np


def cache_root() -> Path:
    """``$SOFTGL_CACHE``, else ``~/.cache/softgl`` (not created here)."""
    return Path(os.environ.get("SOFTGL_CACHE") or Path.home() / ".cache" / "softgl")


def cache_folders() -> dict[str, Path]:
    """Every folder softgl caches into, by what it holds."""
    from .compile import cache_dir

    from .bench.ground_truth import default_cache_dir

    return {"kernels": cache_dir(), "derived data": cache_root() / "derived", "ground truth": default_cache_dir()}


def folder_size(path: Path) -> int:
    """Bytes in the files under ``path`` (0 if it does not exist)."""
    return sum(f.stat().st_size for f in Path(path).rglob("*") if f.is_file()) if Path(path).is_dir() else 0


def clear_caches() -> dict[str, int]:
    """Empty every cache folder; returns the bytes freed per folder."""
    freed = {}
    for name, path in cache_folders().items():
        freed[name] = folder_size(path)
        if path.is_dir():
            for entry in path.iterdir():
                shutil.rmtree(entry) if entry.is_dir() and not entry.is_symlink() else entry.unlink()
    return freed


def _source_identity(path) -> list:
    st = os.stat(path)
    return [os.path.abspath(path), st.st_size, st.st_mtime_ns]


def cached_arrays(name: str, build, sources=(), code=(), **params) -> dict[str, np.ndarray]:
    """``build()`` (a dict of arrays), or the arrays a previous call with the same inputs stored.

    ``sources`` are the files ``build`` reads, ``code`` the modules it runs besides its
    own, and ``params`` the values it depends on (JSON-serialisable); they form the key
    (see the module docstring); inputs to keep side by side need different names, as
    storing replaces the entries of the same name. Stored arrays come back memory-mapped
    copy-on-write: loading costs nothing until a page is read, and writing to one changes
    only this process's copy.
    """
    modules = {inspect.getmodule(build), *code} - {None}
    code_hash = hashlib.sha256("".join(sorted(inspect.getsource(m) for m in modules)).encode()).hexdigest()
    blob = json.dumps({"name": name, "sources": [_source_identity(p) for p in sources], "params": params,
                       "code": code_hash}, sort_keys=True, default=str)
    folder = cache_root() / "derived"
    entry = folder / f"{name}-{hashlib.sha256(blob.encode()).hexdigest()[:24]}"
    if entry.is_dir():
        try:
            return {f.stem: np.asarray(np.load(f, mmap_mode="c")) for f in sorted(entry.glob("*.npy"))}
        except (OSError, ValueError):       # unreadable entry: rebuild and replace it
            shutil.rmtree(entry, ignore_errors=True)
    arrays = {k: np.asarray(v) for k, v in build().items()}
    staging = None
    try:
        folder.mkdir(parents=True, exist_ok=True)
        staging = tempfile.mkdtemp(prefix=f".{name}-", dir=folder)
        for key, array in arrays.items():
            np.save(os.path.join(staging, f"{key}.npy"), array)
        os.rename(staging, entry)           # atomic; fails if another process stored it first
    except OSError:                         # a read-only or raced cache costs time, not correctness
        if staging is not None:
            shutil.rmtree(staging, ignore_errors=True)
        return arrays
    stale = re.compile(re.escape(name) + "-[0-9a-f]{24}")
    for old in folder.iterdir():            # what this name was built from before is out of date
        if old != entry and stale.fullmatch(old.name):
            shutil.rmtree(old, ignore_errors=True)
    return arrays
