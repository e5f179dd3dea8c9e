"""Mipmap chains (GL 4.6 §8.14.4, glGenerateMipmap) and their completeness (§8.17).

Level d+1 has size max(1, floor(size_d / 2)) per axis. GL 4.6 §8.14.4 leaves the filter
that glGenerateMipmap uses to the implementation; softgl offers two (``mipmap_filter`` of
Texture2D / TextureCube), which agree for even sizes (the 2x2 box) and differ for odd ones:

* ``"area"`` (:func:`downsample`, the default): each texel of level d+1 is the area average
  of the level-d texels its footprint covers. For an odd size 2n+1 each destination texel
  covers 2 + 1/n source texels (weights by covered area), so no texel is dropped and the
  mean is kept: the row (0, 3, 9) becomes 4. A footprint is at most 3 texels wide, so the
  filter is separable with 3 taps per axis: O(texels), in float64, rounded once to float32
  (tests/texture/test_mipmaps.py checks it against the dense definition).
* ``"bilinear"`` (:func:`downsample_bilinear`): what Mesa's glGenerateMipmap does (a blit
  of level d into level d+1 with LINEAR filtering): each texel of level d+1 is a LINEAR,
  CLAMP_TO_EDGE lookup of level d at the texel's centre (§8.14.2, eq. 8.11). For an odd
  size the taps fall between texel centres and part of the image is not read: the row
  (0, 3, 9) becomes 3, as on llvmpipe (tests/texture/test_mipmap_filter.py).
"""
from __future__ import annotations

import numpy as np

from ..enums import CLAMP_TO_EDGE, LINEAR
from ..numba_config import njit_parallel, prange


def level_size(size: int, d: int) -> int:
    """max(1, floor(size / 2**d)) (GL 4.6 §8.14.4, eq. 8.26)."""
    return max(1, size >> d)


def full_chain_length(width: int, height: int) -> int:
    """Number of levels from width x height down to 1x1: floor(log2(max(w, h))) + 1."""
    return int(max(width, height)).bit_length()


def tap_weights(n_src: int) -> tuple[np.ndarray, np.ndarray, int]:
    """(first (n_dst,) int64, numerators (n_dst, 3) int64, denominator) for one axis.

    Destination cell k averages source cells first[k] + 0..2 with weights
    numerators[k] / denominator, the fraction of its footprint each covers. Measured in
    units of 1/n_dst source cells, cell c spans [c n_dst, (c+1) n_dst) and destination
    cell k spans [k n_src, (k+1) n_src), so the overlaps are integers: (1, 1, 0) / 2 for
    even sizes, integers up to n over 2n + 1 for an odd size 2n + 1, (1, 0, 0) / 1 for 1.
    """
    n_dst = max(1, n_src // 2)
    lo = np.arange(n_dst, dtype=np.int64)[:, None] * n_src
    first = lo[:, 0] // n_dst
    cells = first[:, None] + np.arange(3)[None, :]
    overlap = np.clip(np.minimum(lo + n_src, (cells + 1) * n_dst) - np.maximum(lo, cells * n_dst), 0, None)
    overlap[cells >= n_src] = 0
    g = int(np.gcd(n_src, n_dst))
    return first, overlap // g, n_src // g


@njit_parallel
def _separable_3tap(src, fy, ny, fx, nx, denominator, out):
    """out[y, x] = (sum_a sum_b ny[y, a] nx[x, b] src[fy[y] + a, fx[x] + b]) / denominator.

    Summed in float64, which is exact for integer weights below 2**12 and texels of
    similar magnitude, then divided once and rounded once to float32. Zero taps are
    skipped, so an infinite texel does not turn its zero-weight neighbours into NaN.
    """
    channels = src.shape[2]
    for y in prange(out.shape[0]):
        acc = np.zeros((out.shape[1], channels))
        for a in range(3):
            if ny[y, a] == 0:
                continue
            line = src[fy[y] + a]
            for x in range(out.shape[1]):
                for b in range(3):
                    w = np.float64(ny[y, a] * nx[x, b])
                    if w != 0:
                        for c in range(channels):
                            acc[x, c] += w * line[fx[x] + b, c]
        for x in range(out.shape[1]):
            for c in range(channels):
                out[y, x, c] = np.float32(acc[x, c] / denominator)


def downsample(level: np.ndarray) -> np.ndarray:
    """(h, w, C) float32 -> (max(1, h//2), max(1, w//2), C) float32: the area average,
    correctly rounded to float32 (ties to even)."""
    (fy, ny, dy), (fx, nx, dx) = tap_weights(level.shape[0]), tap_weights(level.shape[1])
    out = np.empty((len(fy), len(fx), level.shape[2]), np.float32)
    _separable_3tap(np.ascontiguousarray(level, np.float32), fy, ny, fx, nx, np.float64(dy * dx), out)
    return out


def downsample_bilinear(level: np.ndarray) -> np.ndarray:
    """(h, w, C) float32 -> (max(1, h//2), max(1, w//2), C) float32: at texel (i, j) of the
    smaller level, the LINEAR CLAMP_TO_EDGE lookup of ``level`` at s = (i + 1/2) / w',
    t = (j + 1/2) / h' (float32), on the current backend's sampling path."""
    from .binding import sampler2D                 # binding and lookup import this module
    from .lookup import textureLod
    from .sampler import Sampler
    from .textures import Texture2D

    h, w = level.shape[:2]
    dh, dw = max(1, h // 2), max(1, w // 2)
    s = (np.arange(dw, dtype=np.float32) + np.float32(0.5)) / np.float32(dw)
    t = (np.arange(dh, dtype=np.float32) + np.float32(0.5)) / np.float32(dh)
    smp = Sampler(min_filter=LINEAR, mag_filter=LINEAR, wrap_s=CLAMP_TO_EDGE, wrap_t=CLAMP_TO_EDGE)
    out = textureLod(sampler2D(Texture2D(level), smp), np.stack(np.meshgrid(s, t), -1), 0.0)
    return out[..., : level.shape[2]]


#: mipmap_filter -> the function that makes level d + 1 from level d (module docstring)
REDUCTIONS = {"area": downsample, "bilinear": downsample_bilinear}


def reduction(mipmap_filter: str):
    """The downsampling function of a ``mipmap_filter`` name; ValueError naming it otherwise."""
    if not isinstance(mipmap_filter, str):
        raise TypeError(f"mipmap_filter: expected a string, got {type(mipmap_filter).__name__}")
    if mipmap_filter not in REDUCTIONS:
        raise ValueError(f"mipmap_filter: expected one of {sorted(REDUCTIONS)}, got {mipmap_filter!r}")
    return REDUCTIONS[mipmap_filter]


def check_chain(name: str, sizes: list[tuple[int, int]]) -> None:
    """Raise ValueError unless each given level is the GL-sized half of the previous one."""
    w0, h0 = sizes[0]
    for d, (w, h) in enumerate(sizes):
        if (w, h) != (level_size(w0, d), level_size(h0, d)):
            raise ValueError(f"{name}: level {d} is {w}x{h}, expected "
                             f"{level_size(w0, d)}x{level_size(h0, d)} (halves of level 0)")
    if len(sizes) > full_chain_length(w0, h0):
        raise ValueError(f"{name}: {len(sizes)} levels given, a {w0}x{h0} chain has "
                         f"{full_chain_length(w0, h0)}")
