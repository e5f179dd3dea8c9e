"""Sequences of frames -- animations and parameter sweeps -- rendered on Dask (``softgl render --frames``).

A sequence is one scene whose numeric options change from frame to frame. ``START:STOP``
moves an option linearly from START to STOP, both included (an int option is rounded);
``a,b,c`` gives one value per frame. Options that are lists themselves (``cloud_offset``,
``ior_rgb``) write ``x0,y0:x1,y1`` for a range and ``a,b;c,d`` for one list per frame. A
TOML scene file's ``[frames]`` table says the same (``count = N`` and the swept options,
see :mod:`softgl.scene.render`). Frame i is written to ``pattern % i`` (``frame_%04d.png``).

Frames are tasks on a ``dask.distributed`` cluster: ``"processes"`` (the default) a local
cluster of one single-threaded worker process per core, ``"threads"`` one thread per core
in this process, an address (``tcp://host:8786``) an existing ``dask scheduler``, or a
``Client``. A task carries the scene's name and options, never pixels; it returns the
frame's float32 colour, which this process writes atomically (:mod:`softgl.io`), so a
frame file is either complete or absent. Workers are long-lived processes: the numba
kernels they load or compile stay in memory from frame to frame, and the Earth's textures
come memory-mapped from the derived-data cache (:mod:`softgl.caches`), loaded once per
worker process and shared by the workers of a machine through the page cache. Each task
sets numba's threads to its host's cores divided by the Dask threads on that host, so the
workers do not oversubscribe the cores.

Faults: Dask runs a frame whose worker died again on another worker; a frame that raises
is reported by number with its error while the others finish; frames whose file exists
are skipped, so running a command again finishes what an interrupted run left. A frame
is computed the same way wherever it runs, so the output is bit-identical to a
sequential run.
"""
from __future__ import annotations

import contextlib
import importlib.util
import os
import sys
import tempfile
import time
import typing
import uuid
from pathlib import Path

import numpy as np

from . import progress
from .io import check_output_path, read_image, to_uint8, write_image
from .numba_config import BACKENDS, use_backend
from .scene.render import build_scene, command_options, option_type, scene_class, scene_settings

SCHEDULERS = ("processes", "threads")
PREVIEW_FORMATS = (".gif", ".mp4")


class FrameErrors(RuntimeError):
    """Some frames failed. ``failed``: frame number -> exception; ``done``: frame number -> path or array."""

    def __init__(self, failed: dict, done: dict):
        self.failed, self.done = failed, done
        super().__init__("\n".join(f"frame {i}: {type(e).__name__}: {e}" for i, e in sorted(failed.items())))


def _numeric(cls, key: str) -> tuple[type, bool]:
    """(number type, whether the option is a list of them); ValueError if ``key`` is not numeric."""
    kind = option_type(cls, key)
    is_list = typing.get_origin(kind) is tuple
    item = typing.get_args(kind)[0] if is_list else kind
    if item not in (int, float):
        raise ValueError(f"scene option {key}: only numeric options can change from frame to frame, "
                         f"{key} is {getattr(kind, '__name__', kind)}")
    return item, is_list


def is_sweep(cls, key: str, value) -> bool:
    """Whether ``value`` of option ``key`` (a ``--set`` string) gives values frame by frame."""
    try:
        _, is_list = _numeric(cls, key)
    except ValueError:
        return False
    return isinstance(value, str) and (":" in value or (";" if is_list else ",") in value)


def _number(key: str, text: str) -> float:
    try:
        return float(text)
    except ValueError:
        raise ValueError(f"scene option {key}: cannot read {text!r} as a number in START:STOP") from None


def _sweep_values(cls, key: str, spec, count: int | None) -> list:
    """The values of option ``key`` frame by frame: from a range ``START:STOP`` over ``count`` frames, or a list."""
    item, is_list = _numeric(cls, key)
    if isinstance(spec, str) and ":" in spec:
        ends = [[_number(key, v) for v in side.split(",")] for side in spec.split(":")]
        if len(ends) != 2 or len(ends[0]) != len(ends[1]) or (len(ends[0]) != 1 and not is_list):
            raise ValueError(f"scene option {key}: expected START:STOP, got {spec!r}")
        values = np.linspace(ends[0], ends[1], count).tolist()
        if item is int:
            values = [[round(v) for v in row] for row in values]
        return values if is_list else [row[0] for row in values]
    if isinstance(spec, str):
        return [v.strip() for v in spec.split(";" if is_list else ",")]
    if isinstance(spec, (list, tuple)):
        return list(spec)
    raise TypeError(f"sweep[{key!r}]: expected 'START:STOP', 'a,b,c' or a list of values, "
                    f"got {type(spec).__name__}")


def frame_options(scene: str, frames: int | None = None, sweep: dict | None = None,
                  options: dict | None = None) -> tuple[str, list[dict]]:
    """(scene name, each frame's options) of a sequence, from a scene name or TOML file.

    ``sweep`` maps options to ranges or lists (see the module docstring) and overrides
    the file's ``[frames]`` table; ``options`` are the same in every frame. ``frames``
    (default: the table's ``count``, else the length of the lists) is the number of frames.
    """
    name, settings, table = scene_settings(scene)
    table = dict(table)
    count = table.pop("count", None) if frames is None else frames
    if count is not None and (isinstance(count, bool) or not isinstance(count, int) or count < 1):
        raise ValueError(f"frames: expected a positive number of frames, got {count!r}")
    cls = scene_class(name)
    specs = {**{k: v for k, v in table.items() if k not in (options or {})}, **(sweep or {})}
    lists = {k: _sweep_values(cls, k, v, count) for k, v in specs.items() if not (isinstance(v, str) and ":" in v)}
    if count is None:
        lengths = {len(v) for v in lists.values()}
        if len(lengths) != 1:
            raise ValueError("frames: say how many frames there are (--frames N, or count = N in [frames])")
        count = lengths.pop()
    values = {k: lists[k] if k in lists else _sweep_values(cls, k, v, count) for k, v in specs.items()}
    for key, vals in values.items():
        if len(vals) != count:
            raise ValueError(f"scene option {key}: {len(vals)} values for {count} frames")
    base = {**settings, **(options or {})}
    return name, [{**base, **{k: v[i] for k, v in values.items()}} for i in range(count)]


def output_paths(pattern, count: int) -> list[str]:
    """The file of each frame: ``pattern % i`` for i in 0..count-1 (printf-style, e.g. ``out/frame_%04d.png``)."""
    pattern = os.fspath(pattern)
    try:
        paths = [pattern % i for i in range(count)]
    except (TypeError, ValueError):
        paths = []
    if not paths or len(set(paths)) != count:
        raise ValueError(f"output: expected a frame-number pattern such as out/frame_%04d.png, got {pattern!r}")
    check_output_path(paths[0])
    return paths


def _usable_cores() -> int:
    return len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count() or 1


def set_worker_threads(threads: dict[str, int]) -> None:
    """In a Dask task: numba's threads for this task, from :func:`numba_threads` (a new host: cores / Dask threads)."""
    import numba
    from distributed import get_worker
    from distributed.comm import get_address_host

    worker = get_worker()
    host_threads = threads.get(get_address_host(worker.address), max(1, _usable_cores() // worker.state.nthreads))
    numba.set_num_threads(min(host_threads, numba.config.NUMBA_NUM_THREADS))


def _render_frame(name: str, options: dict, backend: str, threads: dict, quiet: bool) -> np.ndarray:
    """One frame, on a worker: set numba's threads for this host, build the scene, render it."""
    set_worker_threads(threads)
    progress.set_quiet(quiet)
    with progress.hidden(), use_backend(backend):
        scene, render = build_scene(name, options)
        return np.asarray(render(scene), dtype=np.float32)


def numba_threads(client) -> dict[str, int]:
    """Numba threads per task on each host: its cores divided by the Dask threads of its workers."""
    from collections import Counter

    workers = client.scheduler_info(n_workers=-1)["workers"]
    cores = client.run(_usable_cores)
    dask_threads = Counter()
    for info in workers.values():
        dask_threads[info["host"]] += info["nthreads"]
    return {info["host"]: max(1, cores.get(addr, 1) // dask_threads[info["host"]]) for addr, info in workers.items()}


@contextlib.contextmanager
def client_for(scheduler):
    """A Client for ``scheduler`` (as :func:`render_frames` takes it), closed afterwards if opened here."""
    try:
        from dask.distributed import Client, LocalCluster, default_client
    except ImportError as exc:
        raise ValueError(f"scheduler: sequences run on Dask, not installed here ({exc}); "
                         "pip install 'softgl[frames]'") from None

    if isinstance(scheduler, Client):
        yield scheduler
        return
    if scheduler is None:
        try:
            active = default_client()
        except ValueError:       # no Client in this process
            active = None
        if active is not None:
            yield active
            return
        scheduler = "processes"
    if not isinstance(scheduler, str):
        raise TypeError(f"scheduler: expected 'threads', 'processes', an address or a Client, "
                        f"got {type(scheduler).__name__}")
    if scheduler in SCHEDULERS:
        cores = _usable_cores()
        layout = (dict(n_workers=cores, threads_per_worker=1, processes=True) if scheduler == "processes"
                  else dict(n_workers=1, threads_per_worker=cores, processes=False))
        # TCP on 127.0.0.1, threads too, and the scheduler's HTTP server (no dashboard) on a free port there
        with LocalCluster(host="127.0.0.1", protocol="tcp://", dashboard_address=None,
                          scheduler_kwargs={"dashboard_address": "127.0.0.1:0"}, **layout) as cluster, \
                Client(cluster) as client:
            yield client
    elif "://" in scheduler:
        with Client(scheduler, timeout="10s") as client:
            yield client
    else:
        raise ValueError(f"scheduler: expected threads, processes or an address such as tcp://host:8786, "
                         f"got {scheduler!r}")


def workers_line(client) -> str:
    """``"2 workers, 2 threads (tcp://...)"``: what a Client runs on."""
    workers = client.scheduler_info(n_workers=-1)["workers"].values()
    return f"{len(workers)} workers, {sum(w['nthreads'] for w in workers)} threads ({client.scheduler.address})"


def render_frames(scene: str, frames: int | None = None, *, sweep: dict | None = None,
                  options: dict | None = None, output=None, scheduler=None, backend: str = "numba") -> list:
    """Render a sequence on Dask; returns each frame's path (``output`` given) or colour array.

    ``scene`` is a built-in scene name or a TOML scene file; ``frames``, ``sweep`` and
    ``options`` as :func:`frame_options` takes them, e.g.
    ``render_frames("earth", 24, sweep={"time_of_day": "0:23"}, options={"width": 256, "height": 256})``.
    ``output`` is a frame-number pattern (``out/frame_%04d.png``): frames are written
    there, and frames whose file exists are not rendered again; without it the colour
    arrays ``(height, width, 4)`` float32 come back. ``scheduler``: "processes", "threads",
    a scheduler address, a ``dask.distributed.Client``, or None (the active Client, else
    "processes"). Raises :class:`FrameErrors` after the other frames are done if any failed.
    """
    if backend not in BACKENDS:
        raise ValueError(f"backend: unknown value {backend!r}; expected one of {', '.join(BACKENDS)}")
    name, per_frame = frame_options(scene, frames, sweep, options)
    paths = None if output is None else output_paths(output, len(per_frame))
    done = {i: paths[i] for i in range(len(per_frame)) if paths is not None and os.path.exists(paths[i])}
    if done:
        progress.say(f"softgl: {len(done)} of {len(per_frame)} frames already written, skipping them")
    todo = [i for i in range(len(per_frame)) if i not in done]
    failed = {}
    if todo:
        from dask.distributed import as_completed

        with client_for(scheduler) as client:
            progress.say(f"softgl: rendering {len(todo)} frames on {workers_line(client)}")
            threads, token = numba_threads(client), uuid.uuid4().hex[:8]
            futures = {client.submit(_render_frame, name, per_frame[i], backend, threads, progress.is_quiet(),
                                     key=f"softgl-frame-{i:05d}-{token}", pure=False): i for i in todo}
            with progress.task(f"{len(todo)} frames", total=len(todo)) as task:
                for future in as_completed(futures):
                    i = futures[future]
                    if future.status != "finished":         # raised, or cancelled (the scheduler went away)
                        failed[i] = future.exception() if future.status == "error" else \
                            RuntimeError(f"the task was {future.status}")
                        task.step(f"frame {i} failed")
                    else:
                        color = future.result()
                        if paths is not None:
                            write_image(paths[i], color)
                        done[i] = color if paths is None else paths[i]
                        task.step(f"frame {i}")
                    future.release()
    if failed:
        raise FrameErrors(failed, done)
    return [done[i] for i in range(len(per_frame))]


def check_preview_path(path) -> None:
    """Fail before rendering if ``path`` cannot take a preview (.gif, or .mp4 with imageio-ffmpeg, in an existing folder)."""
    path = os.fspath(path)
    ext = Path(path).suffix.lower()
    if ext not in PREVIEW_FORMATS:
        raise ValueError(f"--preview: {path}: expected one of {', '.join(PREVIEW_FORMATS)}")
    if ext == ".mp4" and importlib.util.find_spec("imageio_ffmpeg") is None:
        raise ValueError(f"--preview: {path}: MP4 needs imageio's ffmpeg plugin: pip install imageio-ffmpeg")
    folder = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(folder):
        raise FileNotFoundError(f"--preview: {path}: folder {folder} does not exist")


def write_preview(paths: list, preview, fps: float = 24.0) -> None:
    """An animated GIF (Pillow) or MP4 (imageio-ffmpeg, H.264) of the frame files ``paths``, through imageio, atomically."""
    import imageio.v3 as iio

    check_preview_path(preview)
    preview = os.fspath(preview)
    ext = Path(preview).suffix.lower()
    images = [read_image(p, flip=False) for p in paths]
    stack = np.stack([(im if im.dtype == np.uint8 else to_uint8(im))[..., :3] for im in images])
    fd, tmp = tempfile.mkstemp(prefix=".softgl-", suffix=ext, dir=os.path.dirname(os.path.abspath(preview)))
    os.close(fd)
    try:
        if ext == ".gif":
            iio.imwrite(tmp, stack, duration=1000.0 / fps, loop=0)
        else:
            iio.imwrite(tmp, stack, fps=fps, codec="libx264", macro_block_size=1)
        os.replace(tmp, preview)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)


def is_sequence(args) -> bool:
    """Whether a ``softgl render`` command line asks for a sequence rather than one image."""
    if args.list:
        return False
    if args.frames is not None or args.preview is not None or args.scheduler is not None:
        return True
    name, _, table = scene_settings(args.scene)
    cls = scene_class(name)
    return bool(table) or any(is_sweep(cls, k, v) for k, v in command_options(args).items())


def render_command(args) -> int:
    """``softgl render`` of a sequence (see softgl.cli): render, write, report; 1 if a frame failed."""
    name, _, table = scene_settings(args.scene)
    cls = scene_class(name)
    options = command_options(args)
    sweep = {k: v for k, v in options.items() if is_sweep(cls, k, v)}
    constant = {k: v for k, v in options.items() if k not in sweep}
    output = args.output or f"{Path(args.scene).stem}_%04d.png"
    if args.preview is not None:
        check_preview_path(args.preview)
    count = len(frame_options(args.scene, args.frames, sweep, constant)[1])
    scene, _ = build_scene(args.scene, constant)      # the options every frame shares, checked here
    output_paths(output, count)
    swept = ", ".join(sorted((set(table) - {"count"}) | set(sweep))) or "nothing"
    progress.say(f"softgl render: {count} frames of {type(scene).__name__} {scene.width}x{scene.height}, "
                 f"effects {','.join(scene.effects)}, swept {swept} ({args.backend} backend)")
    for note in getattr(scene, "notes", ()):
        progress.say(f"softgl render: note: {note}")
    started = time.perf_counter()
    try:
        paths = render_frames(args.scene, args.frames, sweep=sweep, options=constant, output=output,
                              scheduler=args.scheduler, backend=args.backend)
    except FrameErrors as exc:
        for line in str(exc).splitlines():
            print(f"softgl render: error: {line}", file=sys.stderr)
        print(f"softgl render: {len(exc.done)} of {count} frames written to {output}, {len(exc.failed)} failed",
              file=sys.stderr)
        return 1
    progress.say(f"softgl render: {count} frames in {output}, {time.perf_counter() - started:.1f} s")
    if args.preview is not None:
        write_preview(paths, args.preview, args.fps)
        progress.say(f"softgl render: wrote {args.preview} ({args.fps:g} frames per second)")
    return 0
