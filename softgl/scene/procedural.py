"""Procedural maps that are seamless on the sphere: they are functions of the 3D direction.

An equirectangular map made by evaluating 3D noise at each texel's direction has no
seam at longitude ±180 and no pinch at the poles, unlike 2D noise in (u, v).
"""
from __future__ import annotations

import numpy as np


def equirect_directions(width: int, height: int) -> np.ndarray:
    """Unit directions ``(height, width, 3)`` at texel centres of an equirect map, row 0 south.

    The same mapping as :func:`softgl.scene.mesh.uv_sphere`: u = 0.5 at +z, +x at u = 0.75.
    """
    u = (np.arange(width) + 0.5) / width
    v = (np.arange(height) + 0.5) / height
    lon = (u - 0.5) * 2.0 * np.pi
    lat = (v - 0.5) * np.pi
    cl = np.cos(lat)[:, None]
    return np.stack([cl * np.sin(lon)[None, :], np.broadcast_to(np.sin(lat)[:, None], (height, width)),
                     cl * np.cos(lon)[None, :]], -1)


def _lattice_hash(ix, iy, iz, seed):
    h = (ix * 73856093) ^ (iy * 19349663) ^ (iz * 83492791) ^ (seed * 2654435761)
    h = (h ^ (h >> 13)) * 1274126177
    return ((h ^ (h >> 16)) & 0xFFFF).astype(np.float32) / np.float32(65535.0)


def value_noise(p: np.ndarray, seed: int = 0) -> np.ndarray:
    """Smooth 3D value noise in [0, 1] at points ``p (..., 3)`` (trilinear over a hashed lattice, quintic fade)."""
    cell = np.floor(p)
    f = (p - cell).astype(np.float32)
    w = f * f * f * (f * (f * 6 - 15) + 10)
    i = cell.astype(np.int64)
    out = np.zeros(p.shape[:-1], np.float32)
    for corner in range(8):
        o = [(corner >> k) & 1 for k in range(3)]
        weight = np.prod([w[..., k] if o[k] else 1 - w[..., k] for k in range(3)], axis=0)
        out += weight * _lattice_hash(i[..., 0] + o[0], i[..., 1] + o[1], i[..., 2] + o[2], seed)
    return out


def cloud_cover(width: int = 1024, height: int = 512, seed: int = 7, coverage: float = 0.4) -> np.ndarray:
    """A seamless cloud-cover map ``(height, width, 1)`` float32 in [0, 1] (fBm, domain-warped).

    Coverage 0 is a clear sky, 1 overcast. Clouds are banded a little by latitude, as
    the real ones are (the ITCZ near the equator, storm tracks near 50 degrees).
    """
    d = equirect_directions(width, height).astype(np.float32)
    warp = np.stack([value_noise(d * 3.0 + k * 17.0, seed + k) for k in range(3)], -1)
    p = d * 5.0 + (warp - 0.5) * 1.2
    total, amplitude, norm = np.zeros((height, width), np.float32), 1.0, 0.0
    for octave in range(6):
        total += amplitude * value_noise(p * (2.0 ** octave), seed + 11 * octave)
        norm += amplitude
        amplitude *= 0.5
    total /= norm
    lat = np.abs(np.degrees(np.arcsin(np.clip(d[..., 1], -1, 1))))
    bands = 0.08 * np.exp(-((lat - 5) / 8) ** 2) + 0.1 * np.exp(-((lat - 55) / 12) ** 2) - 0.06 * np.exp(-((lat - 25) / 8) ** 2)
    threshold = 0.62 - 0.25 * coverage - bands
    cover = np.clip((total - threshold) / 0.22, 0.0, 1.0)
    return (cover * cover * (3 - 2 * cover))[..., None].astype(np.float32)


def relief_from_hypsometric(rgb: np.ndarray, water: np.ndarray) -> np.ndarray:
    """Estimate land elevation in [0, 1] from a hypsometric-tinted map (ETOPO1's colour ramp).

    ETOPO1 as shipped is colour, not heights: land runs green (low) -> yellow -> tan ->
    brown (high) -> grey/white (summits, ice); the sea is blue, paling to cyan in the
    shallows. Elevation is estimated from hue and saturation along that ramp; water is
    flat (0), by the mask and by the sea's own blues, because the mask's coastline and
    the map's differ by a few texels and a pale shallow-sea texel on the land side would
    otherwise read as a grey summit: a ridge along every coast. Good enough for bump
    mapping, which needs slopes where mountains are, not metres.
    """
    c = rgb.astype(np.float32) / 255.0
    mx, mn = c.max(-1), c.min(-1)
    chroma = mx - mn
    with np.errstate(invalid="ignore", divide="ignore"):
        r, g, b = c[..., 0], c[..., 1], c[..., 2]
        hue = np.where(mx == r, ((g - b) / chroma) % 6, np.where(mx == g, (b - r) / chroma + 2, (r - g) / chroma + 4)) * 60
        saturation = np.where(mx > 0, chroma / mx, 0)
    hue = np.nan_to_num(hue)
    ramp = np.clip((130.0 - hue) / 110.0, 0.0, 1.0)          # green 130 deg -> brown 20 deg
    summit = np.clip((0.35 - saturation) / 0.35, 0.0, 1.0)     # greys above the browns
    sea_tint = (hue > 150.0) & (hue < 270.0) & (saturation > 0.1)
    height = np.maximum(ramp * 0.8, summit) * (1.0 - water) * ~sea_tint
    # The ramp is read from hue, which JPEG stores at half resolution in 8x8 blocks: 16x16
    # texel cells, which grazing light near the terminator shows as squares. Three 9-texel
    # box passes (about a Gaussian of 4.5 texels) smooth them into the terrain.
    for _ in range(3):
        height = _box(_box(height, 0, 9), 1, 9)
    return height[..., None].astype(np.float32)


def _box(a: np.ndarray, axis: int, width: int) -> np.ndarray:
    """A ``width``-tap box filter (odd width) along ``axis``, edge texels repeated, by cumulative sums."""
    pad = [(0, 0)] * a.ndim
    pad[axis] = (width // 2 + 1, width // 2)
    c = np.cumsum(np.pad(a, pad, mode="edge"), axis=axis, dtype=np.float64)
    n = a.shape[axis]
    hi = np.take(c, np.arange(width, n + width), axis=axis)
    lo = np.take(c, np.arange(0, n), axis=axis)
    return ((hi - lo) / width).astype(np.float32)
