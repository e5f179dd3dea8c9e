"""``softgl warmup``: compile the numba kernels ahead of time, so the first real run is fast.

numba compiles a kernel on its first call and caches the machine code on disk;
``warmup`` makes those first calls on tiny frames: each built-in scene with its default
effects (the same shaders and sampler states as a full-size render), and every
env-map conversion. It also fills the derived-data cache (the Earth's relief and
clouds). Run it after installing, or when building a CI or container image.
"""
from __future__ import annotations

import os
import tempfile
import time

import numpy as np

from . import progress

TARGETS = ("earth", "envmap", "orbit", "convert")
_TINY = {"width": 48, "height": 48}


def _convert() -> None:
    from .envmap.convert import TARGETS as LAYOUTS
    from .envmap.convert import convert_file
    from .io import write_image

    with tempfile.TemporaryDirectory(prefix="softgl-warmup-") as folder:
        source = os.path.join(folder, "sky.png")
        write_image(source, np.random.default_rng(0).random((32, 64, 3), np.float32))
        for layout in LAYOUTS:
            convert_file(source, os.path.join(folder, f"{layout}.png"), to=layout, size=16)


def _scene(name: str) -> None:
    from .scene.render import build_scene

    options = dict(_TINY, cube_size=16) if name == "orbit" else dict(_TINY)
    scene, render = build_scene(name, options)
    render(scene)


def warm_up(targets=None) -> None:
    """Run each of ``targets`` (default :data:`TARGETS`) once, printing how long each took."""
    targets = list(TARGETS if targets is None else targets)
    unknown = [t for t in targets if t not in TARGETS]
    if unknown:
        raise ValueError(f"--scenes: unknown {', '.join(map(repr, unknown))}; expected some of {', '.join(TARGETS)}")
    for target in targets:
        started = time.perf_counter()
        with progress.working_on(f"warmup {target}"):
            _convert() if target == "convert" else _scene(target)
        print(f"softgl warmup: {target} ready in {time.perf_counter() - started:.1f} s")
