"""The filter suite: what each sampling mode and precision knob buys, against a ground truth.

For every scene of :mod:`filter_scenes` and every configuration below, softgl renders the
frame (full-screen triangle, fragment shader = the scene's mapping + ``sg.texture``), and
the suite records

* **error** against :mod:`ground_truth` over the pixels whose footprint lies in one region
  (``FilterScene.metric_mask``), on the texture's channels, in linear values:
  RMSE, PSNR = 10 log10(1 / MSE) (peak 1), max |error|;
* **aliasing** as *temporal flicker*: the scene is rendered a second time with the camera
  shifted by (0.5, 0.25) pixel, and ``flicker = RMS[(A1 - A0) - (G1 - G0)]`` over pixels
  in both masks, where A are softgl's frames and G the ground truths. A properly filtered
  image changes between the two frames only as much as the ideal one does; aliasing
  (moire, sparkle, crawling edges) changes much more. Pure blur costs RMSE but little
  flicker, so the two columns separate "too soft" from "aliased";
* **time**: the whole frame (``sg.draw`` of the full-screen pass + the box downsample for
  supersampling) as median [min-max] of repeated runs after a warm-up, its ratio to
  LINEAR_MIPMAP_LINEAR in the same scene and run, the seconds inside ``sg.texture`` alone,
  and Msamples/s = texture lookups (helper fragments included) / seconds in ``sg.texture``.

Configurations (min filter; mag filter LINEAR except for NEAREST):
NEAREST, LINEAR, the four *_MIPMAP_* modes, anisotropic 2/4/8/16x (on trilinear), and
knobs on trilinear: approximate LOD (``Sampler(approximate_lod=True)``), 8-bit texel
storage (a uint8 upload, mips re-quantised; sRGB8 for the Blue Marble), seamless off (cube
scene only), supersampling 2x2 and 4x4 (render at 2x/4x resolution, box-downsample).
float64: softgl's sampling has no float64 path (coordinates, weights and texels are
float32, GLSL highp), so that knob is reported as absent; the ground truth is float64.
8-bit *weights*: softgl's filter weights are float32 only; absent too.

The fragment shader runs eagerly (``Program(compile=False)`` where softgl.compile exists),
so the seconds inside ``sg.texture`` can be timed apart from the rest of the frame.

The numpy reference path (``softgl.use_backend("numpy")``) runs a few modes on the
checker scene only, so that the suite stays within minutes.
"""
from __future__ import annotations

import functools
import os
import time
from dataclasses import dataclass, field

import numpy as np

import softgl as sg

from . import ground_truth as gtm
from .filter_scenes import FilterScene, filter_scenes
from .timing import Stopwatch, Timing, measure, ratio

FULLSCREEN = np.float32([[-1, -1], [3, -1], [-1, 3]])
SHIFT = (0.5, 0.25)
BASELINE = "LINEAR_MIPMAP_LINEAR"
ABSENT_KNOBS = {
    "float64": "absent: softgl samples in float32 only (GLSL highp); there is no float64 path",
    "8-bit weights": "absent: filter weights are float32; only 8-bit texel storage (uint8 upload) exists",
}


@dataclass(frozen=True)
class Config:
    name: str
    min_filter: int
    mag_filter: int = sg.LINEAR
    anisotropy: float = 1.0
    approximate_lod: bool = False
    storage: str = "float"
    seamless: bool = True
    supersample: int = 1
    only_kind: str | None = None      # "cube": run on cube scenes only

    def sampler(self, scene: FilterScene) -> sg.Sampler:
        return sg.Sampler(min_filter=self.min_filter, mag_filter=self.mag_filter,
                          wrap_s=scene.wrap[0], wrap_t=scene.wrap[1], wrap_r=scene.wrap[1],
                          max_anisotropy=self.anisotropy, approximate_lod=self.approximate_lod,
                          seamless=self.seamless)


LML = sg.LINEAR_MIPMAP_LINEAR
CONFIGS = [
    Config("NEAREST", sg.NEAREST, sg.NEAREST),
    Config("LINEAR", sg.LINEAR),
    Config("NEAREST_MIPMAP_NEAREST", sg.NEAREST_MIPMAP_NEAREST),
    Config("LINEAR_MIPMAP_NEAREST", sg.LINEAR_MIPMAP_NEAREST),
    Config("NEAREST_MIPMAP_LINEAR", sg.NEAREST_MIPMAP_LINEAR),
    Config(BASELINE, LML),
    Config("aniso 2x", LML, anisotropy=2),
    Config("aniso 4x", LML, anisotropy=4),
    Config("aniso 8x", LML, anisotropy=8),
    Config("aniso 16x", LML, anisotropy=16),
    Config("LML approx LOD", LML, approximate_lod=True),
    Config("LML 8-bit texels", LML, storage="uint8"),
    Config("LML seamless off", LML, seamless=False, only_kind="cube"),
    Config("LML SSAA 2x2", LML, supersample=2),
    Config("LML SSAA 4x4", LML, supersample=4),
]
NUMPY_CONFIGS = ("LINEAR", BASELINE, "aniso 16x")


@dataclass
class Result:
    scene: str
    config: str
    backend: str
    width: int
    height: int
    timing: Timing
    sample_seconds: float
    lookups: int
    rmse: float
    psnr: float
    max_error: float
    flicker: float
    time_ratio: float = float("nan")
    notes: str = ""
    images: dict = field(default_factory=dict, repr=False)

    @property
    def msamples_per_s(self) -> float:
        return self.lookups / self.sample_seconds / 1e6 if self.sample_seconds > 0 else float("nan")

    def row(self) -> dict:
        return {"scene": self.scene, "config": self.config, "backend": self.backend,
                "size": f"{self.width}x{self.height}", "ms_median": 1e3 * self.timing.median,
                "ms_min": 1e3 * self.timing.min, "ms_max": 1e3 * self.timing.max,
                "first_call_ms": 1e3 * self.timing.first, "x_LML": self.time_ratio,
                "sampling_ms": 1e3 * self.sample_seconds, "lookups": self.lookups,
                "Msamples_per_s": self.msamples_per_s, "rmse": self.rmse, "psnr_db": self.psnr,
                "max_error": self.max_error, "flicker": self.flicker, "notes": self.notes}


def _vertex(v, u):
    n = len(v.a_ndc)
    return {"gl_Position": np.concatenate([v.a_ndc, np.zeros((n, 1), np.float32),
                                           np.ones((n, 1), np.float32)], 1)}


def _program(fragment) -> sg.Program:
    """The eager fragment path (so that time inside sg.texture can be measured on its own):
    ``compile=False`` where Program has softgl.compile's fused-kernel option."""
    try:
        return sg.Program(vertex=_vertex, fragment=fragment, compile=False)
    except TypeError:
        return sg.Program(vertex=_vertex, fragment=fragment)


def render(scene: FilterScene, config: Config, width: int, height: int, shift=(0.0, 0.0),
           watch: Stopwatch | None = None):
    """softgl's frame of ``scene`` under ``config``: (image (H, W, 4) float32, lookups).

    ``watch`` accumulates the seconds spent inside ``sg.texture``.
    """
    ss = config.supersample
    tex = scene.texture(config.storage)
    bound = (sg.samplerCube if scene.kind == "cube" else sg.sampler2D)(tex, config.sampler(scene))
    watch = watch if watch is not None else Stopwatch()
    bg = np.asarray(scene.background, np.float32)
    inv = np.float32(1.0 / ss)
    sx, sy = np.float32(shift[0]), np.float32(shift[1])

    def fragment(f, u):
        px = f.gl_FragCoord[:, 0:1] * inv + sx
        py = f.gl_FragCoord[:, 1:2] * inv + sy
        coords, inside = scene.mapping(px, py, width, height)
        with watch:
            color = sg.texture(u.tex, np.ascontiguousarray(coords, np.float32))
        return color if scene.textured_background else np.where(inside, color, bg)

    fb = sg.Framebuffer(width * ss, height * ss)
    fb.clear(color=tuple(scene.background))
    sg.draw(fb, _program(fragment), attributes={"a_ndc": FULLSCREEN},
            uniforms={"tex": bound}, depth_test=False)
    image = fb.color
    if ss > 1:
        image = image.reshape(height, ss, width, ss, 4).mean(axis=(1, 3), dtype=np.float64).astype(np.float32)
    return image, bound.lookups


def _errors(img, gt, mask, channels):
    e = (img[..., :channels].astype(np.float64) - gt[..., :channels])[mask]
    mse = float(np.mean(e * e)) if e.size else float("nan")
    psnr = float("inf") if mse == 0 else 10 * np.log10(1.0 / mse)
    return float(np.sqrt(mse)), float(psnr), float(np.max(np.abs(e))) if e.size else float("nan")


class SceneTruth:
    """Ground truths of one scene at one size: the frame, the shifted frame, and the noise floor."""

    def __init__(self, scene: FilterScene, width: int, height: int, spp: int, cache_dir, log=print):
        lv = scene.level0()
        lookup = gtm.BilinearCube(lv) if scene.kind == "cube" else gtm.Bilinear2D(lv, *scene.wrap)
        mapping = lambda px, py: scene.mapping(px, py, width, height)  # noqa: E731
        kw = dict(background=tuple(scene.background), textured_background=scene.textured_background)
        self.image, cov, info0 = gtm.ground_truth(scene.name, scene.params, mapping, lookup, width, height,
                                                  spp, 0, (0.0, 0.0), cache_dir, **kw)
        self.shifted, cov1, info1 = gtm.ground_truth(scene.name, scene.params, mapping, lookup, width, height,
                                                     spp, 0, SHIFT, cache_dir, **kw)
        every = range(0, height, 4)       # the noise floor is estimated on every 4th row
        second, _, info2 = gtm.ground_truth(scene.name, scene.params, mapping, lookup, width, height,
                                            spp, 1, (0.0, 0.0), cache_dir, rows=every, **kw)
        self.mask = scene.metric_mask(cov)
        self.both = self.mask & scene.metric_mask(cov1)
        # two independent estimates a, b of the same truth: RMS(a - b) / sqrt(2) is each one's noise
        self.noise_floor = _errors(self.image[::4], second, self.mask[::4], scene.channels)[0] / np.sqrt(2)
        self.seconds = sum(i["seconds"] for i in (info0, info1, info2))
        self.cached = all(i["cached"] for i in (info0, info1, info2))
        log(f"  ground truth {scene.name} {width}x{height} ({spp}x{spp} spp, float64): "
            + ("cached" if self.cached else f"{self.seconds:.1f} s") + f", {self.mask.mean():.0%} of pixels "
            f"measured, noise floor RMSE {self.noise_floor:.2e}  [{info0['path']}]")


def run_config(scene, config, truth, width, height, repeats, backend="numba") -> Result:
    watch, sample_runs = Stopwatch(), []

    def frame():
        watch.reset()
        out = render(scene, config, width, height, watch=watch)
        sample_runs.append(watch.seconds)
        return out

    with sg.use_backend(backend):
        timing, (img, lookups) = measure(frame, repeats)
        sample_s = float(np.median(sample_runs[1:] or sample_runs))   # warm-up call left out
        shifted, _ = render(scene, config, width, height, shift=SHIFT)
    rmse, psnr, max_err = _errors(img, truth.image, truth.mask, scene.channels)
    ch = scene.channels
    diff = (shifted[..., :ch].astype(np.float64) - img[..., :ch]) - (truth.shifted[..., :ch] - truth.image[..., :ch])
    flicker = float(np.sqrt(np.mean(diff[truth.both] ** 2)))
    return Result(scene.name, config.name, backend, width, height, timing, sample_s, lookups,
                  rmse, psnr, max_err, flicker, images={"image": img})


@functools.lru_cache(maxsize=8)
def _scene_and_truth(name: str, quick: bool, size: int, spp: int, cache_dir: str):
    """A scene and its ground truth (from the disk cache), kept by each Dask worker process."""
    scene = filter_scenes(quick=quick, only=(name,))[0]
    return scene, SceneTruth(scene, size, size, spp, cache_dir, log=lambda *a: None)


def _dask_job(name: str, config_name: str, quick: bool, size: int, spp: int, cache_dir: str, repeats: int,
              threads: dict) -> Result:
    """One (scene, configuration) timing run on a Dask worker."""
    from ..frames import set_worker_threads

    set_worker_threads(threads)
    scene, truth = _scene_and_truth(name, quick, size, spp, cache_dir)
    return run_config(scene, next(c for c in CONFIGS if c.name == config_name), truth, size, size, repeats)


def _results(jobs, truths, size, repeats, spp, quick, cache_dir, scheduler, meta):
    """Yield (scene name, Result) of every job, in this process or over Dask workers (``meta`` says how many)."""
    if scheduler is None:
        meta["side_by_side"] = 1
        for scene, config in jobs:
            yield scene.name, run_config(scene, config, truths[scene.name][1], size, size, repeats)
        return
    from dask.distributed import as_completed

    from ..frames import client_for, numba_threads, workers_line

    with client_for(scheduler) as client:
        workers = client.scheduler_info(n_workers=-1)["workers"].values()
        meta["side_by_side"] = sum(w["nthreads"] for w in workers)
        meta["workers"] = workers_line(client)
        threads = numba_threads(client)
        futures = {client.submit(_dask_job, scene.name, config.name, quick, size, spp, str(cache_dir), repeats,
                                 threads, pure=False): scene.name for scene, config in jobs}
        for future in as_completed(futures):
            yield futures[future], future.result()


def run_filters(out_dir, quick: bool = False, size: int | None = None, scenes=None, repeats=None,
                spp=None, cache_dir=None, numpy_size=None, log=print, scheduler=None) -> dict:
    """Run the suite and write the report into ``out_dir``; returns the report dict.

    ``scheduler`` (as :func:`softgl.frames.render_frames` takes it) spreads the scenes x
    configurations over Dask workers, one timing run per worker thread at a time; the
    report says how many ran side by side. The backend comparison runs in this process.
    """
    from pathlib import Path

    from . import report

    out_dir = Path(out_dir)
    size = size or (96 if quick else 256)
    repeats = repeats or (2 if quick else 3)
    spp = spp or (8 if quick else 16)
    numpy_size = numpy_size or (min(size, 64) if quick else 128)
    cache_dir = cache_dir or out_dir / "cache"
    log(f"softgl bench filters: {size}x{size} frames, {repeats} timed runs after a warm-up, "
        f"ground truth {spp}x{spp} jittered samples/pixel; cache {cache_dir}")
    for knob, why in ABSENT_KNOBS.items():
        log(f"  knob {knob}: {why}")
    started = time.perf_counter()
    results, truths, skipped, meta = [], {}, [], {}
    warm = _warm_up(log)
    for scene in filter_scenes(quick=quick, only=scenes):
        try:
            truths[scene.name] = (scene, SceneTruth(scene, size, size, spp, cache_dir, log))
        except FileNotFoundError as exc:       # data.MissingDataError (Blue Marble not installed)
            skipped.append((scene.name, str(exc)))
            log(f"  skipped {scene.name}: {exc}")
    jobs = [(scene, config) for scene, _ in truths.values() for config in CONFIGS
            if not config.only_kind or config.only_kind == scene.kind]
    by_scene = {name: [] for name in truths}
    for name, r in _results(jobs, truths, size, repeats, spp, quick, cache_dir, scheduler, meta):
        by_scene[name].append(r)
        log(f"  {name:13s} {r.config:24s} {r.timing.ms():>24s} ms  RMSE {r.rmse:.4f}  "
            f"PSNR {r.psnr:5.1f}  flicker {r.flicker:.4f}")
    if meta["side_by_side"] > 1:
        log(f"  {meta['side_by_side']} timing runs side by side on {meta['workers']}")
    order = {c.name: k for k, c in enumerate(CONFIGS)}
    for scene_results in by_scene.values():
        scene_results.sort(key=lambda r: order[r.config])
        base = next(r for r in scene_results if r.config == BASELINE)
        for r in scene_results:
            r.time_ratio = ratio(r.timing.median, base.timing.median)
        results += scene_results
    if "checker_plane" in truths:
        scene, _ = truths["checker_plane"]
        ntruth = SceneTruth(scene, numpy_size, numpy_size, spp, cache_dir, log)
        by_name = {c.name: c for c in CONFIGS}
        pair = []
        for backend in ("numba", "numpy"):
            for name in NUMPY_CONFIGS:
                r = run_config(scene, by_name[name], ntruth, numpy_size, numpy_size, 1 if quick else 2, backend)
                r.notes = "backend comparison"
                pair.append(r)
                log(f"  {scene.name:13s} {name:24s} [{backend} {numpy_size}^2] {r.timing.ms():>18s} ms  "
                    f"RMSE {r.rmse:.4f}")
        base = {r.config: r for r in pair if r.backend == "numba"}
        for r in pair:
            r.time_ratio = ratio(r.timing.median, base[r.config].timing.median)
            if r.backend == "numpy":
                r.notes = f"numpy/numba time x{r.time_ratio:.1f}; RMSE diff {abs(r.rmse - base[r.config].rmse):.1e}"
            else:
                r.notes = "backend comparison (x = 1, own baseline)"
        results += pair
    meta = {**meta, "loadavg": tuple(round(x, 1) for x in os.getloadavg()), "size": size, "repeats": repeats, "spp": spp, "quick": quick, "shift": SHIFT,
            "numba_warmup_s": warm, "absent_knobs": ABSENT_KNOBS, "skipped": skipped,
            "noise_floor": {k: t.noise_floor for k, (_, t) in truths.items()},
            "seconds": time.perf_counter() - started}
    paths = report.write_filters_report(out_dir, results, truths, meta, log)
    log(f"wrote {', '.join(str(p) for p in paths)} in {time.perf_counter() - started:.0f} s")
    return {"results": results, "meta": meta, "paths": paths}


def _warm_up(log) -> float:
    """Compile (or load from numba's cache) every sampling and raster kernel once, timed apart."""
    started = time.perf_counter()
    tex = sg.Texture2D(np.zeros((8, 8, 4), np.float32), mipmaps=True)
    cube = sg.TextureCube(np.zeros((6, 8, 8, 4), np.float32), mipmaps=True)
    tiny = FilterScene("warmup_plane", "2d", dict(height=1.0, pitch=12.0, fov=60.0, far=400.0, period=4.0),
                       (sg.REPEAT, sg.REPEAT))
    tiny._images["tex-float"] = tex
    tiny_cube = FilterScene("warmup_cube", "cube", dict(eye=(1.3, 0.5, 3.2), fov=50.0),
                            (sg.CLAMP_TO_EDGE, sg.CLAMP_TO_EDGE), textured_background=True)
    tiny_cube._images["tex-float"] = cube
    for c in CONFIGS:
        if c.storage == "float" and c.supersample == 1:
            render(tiny, c, 8, 8)
            render(tiny_cube, c, 8, 8)
    seconds = time.perf_counter() - started
    log(f"  numba warm-up (compile or cache load of the sampling and raster kernels): {seconds:.2f} s")
    return seconds
