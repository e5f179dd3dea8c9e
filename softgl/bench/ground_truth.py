"""Ground truth of the filter benchmarks: the texture integrated over each pixel's footprint.

For a scene given as a *mapping* from window coordinates (px, py) (pixel centres at
x + 0.5, GL convention) to texture coordinates (or cube directions), the ideal value of
pixel (x, y) is the mean of the level-0 texture, reconstructed bilinearly in float64,
over the pixel square [x, x+1] x [y, y+1] pushed through the mapping. It is estimated by
``spp x spp`` stratified jittered samples per pixel (default 16 x 16 = 256) in float64,
**antithetic**: stratum (i, j) with offset r is paired with stratum (n-1-i, n-1-j) with
offset 1 - r, so the samples' mean position is exactly the pixel centre. A mapping and a
texture that are both linear therefore integrate exactly (the unit test checks it), and
the estimator's variance on smooth content drops.

The work is vectorised over chunks of rows (about 2^20 samples each); nothing loops
per pixel in Python. Results are cached as ``.npz`` under a cache folder, keyed by a
SHA-256 of the scene's parameters, the frame size, the sub-pixel shift, ``spp``, the seed
and the texture's bytes.

Limits (documented in the report): where one pixel covers far more than 256 texels
(near the horizon of the plane scenes) the estimate is itself noisy; ``noise_floor``
measures that by integrating twice with independent seeds.
"""
from __future__ import annotations

import hashlib
import json
import os
from pathlib import Path

import numpy as np

from .. import progress
from ..caches import cache_root
from ..enums import CLAMP_TO_EDGE, MIRRORED_REPEAT, REPEAT
from ..numba_config import njit, njit_parallel, prange
from ..texture.cube_faces import MA_AXIS, MA_SIGN, SC_AXIS, SC_SIGN, TC_AXIS, TC_SIGN

VERSION = 2   # bump when the integrator changes: invalidates cached images
CHUNK_SAMPLES = 1 << 20


def default_cache_dir() -> Path:
    """``ground_truth/`` under softgl's cache root ($SOFTGL_CACHE, else ~/.cache/softgl)."""
    return cache_root() / "ground_truth"


@njit
def _wrap1(i, size, mode):
    if mode == 0:                                    # REPEAT
        return i % size
    if mode == 1:                                    # MIRRORED_REPEAT
        m = i % (2 * size)
        return m if m < size else 2 * size - 1 - m
    return min(max(i, 0), size - 1)                  # CLAMP_TO_EDGE


@njit_parallel
def _bilinear_kernel(flat, base, w, h, mode_s, mode_t, s, t, out):
    """out[k] = bilinear level-0 value at (s[k], t[k]) of the image starting at row base[k]."""
    for k in prange(len(s)):
        u = s[k] * w - 0.5
        v = t[k] * h - 0.5
        fu, fv = np.floor(u), np.floor(v)
        a, b = u - fu, v - fv
        i0, j0 = np.int64(fu), np.int64(fv)
        i1, j1 = _wrap1(i0 + 1, w, mode_s), _wrap1(j0 + 1, h, mode_t)
        i0, j0 = _wrap1(i0, w, mode_s), _wrap1(j0, h, mode_t)
        r00, r01 = base[k] + j0 * w + i0, base[k] + j0 * w + i1
        r10, r11 = base[k] + j1 * w + i0, base[k] + j1 * w + i1
        for c in range(flat.shape[1]):
            out[k, c] = ((1 - a) * (1 - b) * flat[r00, c] + a * (1 - b) * flat[r01, c]
                         + (1 - a) * b * flat[r10, c] + a * b * flat[r11, c])


_MODE = {REPEAT: 0, MIRRORED_REPEAT: 1, CLAMP_TO_EDGE: 2}


class Bilinear2D:
    """Level 0 of a 2D texture, ``image`` (h, w, 4), reconstructed bilinearly in float64
    with the given wrap modes (GL 4.6 §8.14.2 eq. 8.10-8.11 with real-valued weights)."""

    def __init__(self, image: np.ndarray, wrap_s: int = REPEAT, wrap_t: int = REPEAT):
        if wrap_s not in _MODE or wrap_t not in _MODE:
            raise ValueError("wrap: ground truth supports REPEAT, MIRRORED_REPEAT, CLAMP_TO_EDGE")
        self.image = np.ascontiguousarray(image, np.float64)
        self.h, self.w = self.image.shape[:2]
        self.flat = self.image.reshape(-1, self.image.shape[-1])
        self.wrap_s, self.wrap_t = wrap_s, wrap_t

    def key(self) -> str:
        return hashlib.sha256(self.image.tobytes()).hexdigest()[:16] + f"-{self.wrap_s}-{self.wrap_t}"

    def __call__(self, coords: np.ndarray) -> np.ndarray:
        out = np.empty((len(coords), self.flat.shape[1]), np.float64)
        _bilinear_kernel(self.flat, np.zeros(len(coords), np.int64), self.w, self.h, _MODE[self.wrap_s],
                         _MODE[self.wrap_t], np.ascontiguousarray(coords[:, 0], np.float64),
                         np.ascontiguousarray(coords[:, 1], np.float64), out)
        return out


class BilinearCube:
    """Level 0 of a cube map, ``faces`` (6, S, S, 4): face by Table 8.19 (largest |component|,
    ties to Z over Y over X as softgl does), bilinear within the face, clamped to its edge.

    Not seamless: a pixel's 256 samples straddling an edge each read their own face, so
    the seam only enters through the half-texel clamp band, far below a footprint.
    """

    def __init__(self, faces: np.ndarray):
        self.faces = np.ascontiguousarray(faces, np.float64)
        self.size = self.faces.shape[1]
        self.flat = self.faces.reshape(-1, self.faces.shape[-1])

    def key(self) -> str:
        return "cube-" + hashlib.sha256(self.faces.tobytes()).hexdigest()[:16]

    def __call__(self, r: np.ndarray) -> np.ndarray:
        a = np.abs(r)
        axis = np.where((a[:, 0] > a[:, 1]) & (a[:, 0] > a[:, 2]), 0, np.where(a[:, 1] > a[:, 2], 1, 2))
        rows = np.arange(len(r))
        face = 2 * axis + np.signbit(r[rows, axis])
        sc = r[rows, SC_AXIS[face]] * SC_SIGN[face]
        tc = r[rows, TC_AXIS[face]] * TC_SIGN[face]
        ma = np.abs(r[rows, MA_AXIS[face]] * MA_SIGN[face])
        with np.errstate(all="ignore"):
            s = np.nan_to_num((sc / ma + 1) * 0.5, nan=0.5)
            t = np.nan_to_num((tc / ma + 1) * 0.5, nan=0.5)
        n = self.size
        out = np.empty((len(r), self.flat.shape[1]), np.float64)
        _bilinear_kernel(self.flat, face * n * n, n, n, 2, 2, np.ascontiguousarray(s, np.float64),
                         np.ascontiguousarray(t, np.float64), out)
        return out


def jitter_offsets(spp: int, count: int, rng: np.random.Generator) -> np.ndarray:
    """(count, spp*spp, 2) float64 sample positions in [0, 1)^2 for ``count`` pixels:
    stratified jitter with antithetic pairs (see the module docstring); mean exactly 0.5."""
    n = spp * spp
    half = (n + 1) // 2
    j, i = np.divmod(np.arange(n), spp)
    r = rng.random((count, half, 2))
    if n % 2:                                 # odd: the centre stratum's partner is itself
        r[:, half - 1] = 0.5
    r = np.concatenate([r, 1.0 - r[:, : n - half][:, ::-1]], axis=1)
    return (np.stack([i, j], -1)[None] + r) / spp


def integrate(mapping, lookup, width: int, height: int, spp: int = 16, seed: int = 0,
              shift=(0.0, 0.0), background=(0.0, 0.0, 0.0, 1.0), textured_background=False, rows=None):
    """Supersample ``mapping`` over every pixel: returns (image (H, W, 4) float64, coverage (H, W)).

    ``mapping(px, py)`` takes float64 (n, 1) window coordinates and returns ``(coords
    (n, 2|3), inside (n, 1) bool)``; pixels are offset by ``shift`` (the same shift the
    rendered frame uses). Samples outside read ``background`` unless
    ``textured_background`` (then the texture is read there too). ``coverage`` is the
    fraction of a pixel's samples that were inside. ``rows``: only these rows (in order).
    """
    rng = np.random.default_rng(seed)
    n = spp * spp
    row_ids = np.arange(height) if rows is None else np.asarray(list(rows), np.int64)
    step = max(1, CHUNK_SAMPLES // max(1, width * n))
    image = np.empty((len(row_ids), width, 4), np.float64)
    coverage = np.empty((len(row_ids), width), np.float64)
    bg = np.asarray(background, np.float64)
    xs = np.arange(width, dtype=np.float64)
    with progress.task(f"ground truth {width}x{height}, {spp}x{spp} samples/pixel",
                       total=-(-len(row_ids) // step)) as task:
        for y0 in range(0, len(row_ids), step):
            _integrate_rows(mapping, lookup, row_ids, y0, min(len(row_ids), y0 + step), xs, spp, rng, shift,
                            bg, textured_background, image, coverage)
            task.step("rows")
    return image, coverage


def _integrate_rows(mapping, lookup, row_ids, y0, y1, xs, spp, rng, shift, bg, textured_background,
                    image, coverage) -> None:
    """Rows ``row_ids[y0:y1]`` of :func:`integrate` into ``image`` and ``coverage``."""
    width, n = len(xs), spp * spp
    ys = row_ids[y0:y1].astype(np.float64)
    count = (y1 - y0) * width
    off = jitter_offsets(spp, count, rng)                         # (count, n, 2)
    px = (np.tile(xs, y1 - y0)[:, None] + off[..., 0] + shift[0]).reshape(-1, 1)
    py = (np.repeat(ys, width)[:, None] + off[..., 1] + shift[1]).reshape(-1, 1)
    coords, inside = mapping(px, py)
    values = lookup(np.asarray(coords, np.float64))
    inside = np.asarray(inside, bool).reshape(-1)
    if not textured_background:
        values = np.where(inside[:, None], values, bg)
    image[y0:y1] = values.reshape(y1 - y0, width, n, -1).mean(axis=2)
    coverage[y0:y1] = inside.reshape(y1 - y0, width, n).mean(axis=2)


def cache_key(params: dict, lookup) -> str:
    blob = json.dumps({**params, "texture": lookup.key(), "version": VERSION}, sort_keys=True, default=str)
    return hashlib.sha256(blob.encode()).hexdigest()[:24]


def ground_truth(name: str, params: dict, mapping, lookup, width: int, height: int, spp: int = 16,
                 seed: int = 0, shift=(0.0, 0.0), cache_dir=None, **kw):
    """:func:`integrate`, cached on disk: returns (image, coverage, info dict).

    ``params`` must describe the mapping completely (camera, texture scale, ...): it is
    hashed with the frame size, shift, spp, seed and the texture bytes into the file name.
    ``info`` says whether the cache was hit, the file, and the seconds spent.
    """
    import time

    cache_dir = Path(cache_dir) if cache_dir is not None else default_cache_dir()
    key = cache_key(dict(params, name=name, width=width, height=height, spp=spp, seed=seed,
                         shift=list(map(float, shift)), **{k: str(v) for k, v in kw.items()}), lookup)
    path = cache_dir / f"{name}-{width}x{height}-{key}.npz"
    if path.is_file():
        with np.load(path) as z:
            return z["image"], z["coverage"], {"cached": True, "path": str(path), "seconds": 0.0}
    started = time.perf_counter()
    image, coverage = integrate(mapping, lookup, width, height, spp, seed, shift, **kw)
    seconds = time.perf_counter() - started
    cache_dir.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.name + f".tmp{os.getpid()}.npz")
    np.savez_compressed(tmp, image=image, coverage=coverage)
    os.replace(tmp, path)
    return image, coverage, {"cached": False, "path": str(path), "seconds": seconds}
