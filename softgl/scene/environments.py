"""Environments for the envmap scene: a procedural sky, or images in any layout.

Everything ends as GL cube faces ``(6, S, S, C)`` float32 in +X,-X,+Y,-Y,+Z,-Z order,
except the older parameterizations (lat-long, sphere map) which the scene can also
sample directly, to show their non-uniform sampling.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from .. import data
from ..caches import cached_arrays
from ..envmap import cross, cube, resample
from ..io import read_image
from . import panoramas

#: Environments by name: the procedural sky (also called "sky") and the real panoramas.
NAMED = ("procedural", "sky", *panoramas.PANORAMAS)


def procedural_sky(direction: np.ndarray) -> np.ndarray:
    """Radiance ``(..., 3)`` for unit directions: blue sky with a sun, a checkered ground, coloured pillars.

    It is a function of direction alone (an environment at infinity), with sharp edges
    (checker lines, pillar sides, the horizon) so that reflection and refraction are
    easy to read and filtering shows.
    """
    d = direction.astype(np.float32)
    x, y, z = d[..., 0], d[..., 1], d[..., 2]
    zenith, horizon = np.float32([0.10, 0.30, 0.75]), np.float32([0.75, 0.85, 0.95])
    up = np.clip(y, 0, 1)[..., None]
    sky = horizon + (zenith - horizon) * np.sqrt(up)
    sun = np.float32([0.45, 0.6, -0.66])
    sun /= np.linalg.norm(sun)
    sky = sky + np.float32([4.0, 3.6, 3.0]) * (np.tensordot(d, sun, axes=1) > 0.9985)[..., None]
    # Ground: the plane y = -1 seen from the origin, a checkerboard fading into haze.
    with np.errstate(divide="ignore", invalid="ignore"):
        t = -1.0 / np.minimum(y, -1e-6)
    gx, gz = x * t, z * t
    checker = ((np.floor(gx) + np.floor(gz)) % 2 == 0)[..., None]
    ground = np.where(checker, np.float32([0.85, 0.82, 0.75]), np.float32([0.18, 0.20, 0.22]))
    haze = np.exp(-t / 30.0)[..., None]
    ground = ground * haze + horizon * (1 - haze)
    # Pillars on the horizon, every 45 degrees of azimuth, in eight colours.
    azimuth = np.degrees(np.arctan2(x, -z)) % 360.0
    pillar = (np.abs((azimuth % 45.0) - 22.5) < 3.0) & (y > -0.05) & (y < 0.12)
    palette = np.float32([[0.9, 0.15, 0.1], [0.95, 0.7, 0.1], [0.2, 0.75, 0.2],
                          [0.1, 0.6, 0.9], [0.45, 0.2, 0.85], [0.9, 0.3, 0.6], [0.95, 0.95, 0.95], [0.55, 0.35, 0.2]])
    colors = palette[(azimuth // 45.0).astype(int) % 8]
    out = np.where((y >= 0)[..., None], sky, ground)
    return np.where(pillar[..., None], colors, out).astype(np.float32)


def procedural_cube(size: int = 256, samples: int = 4) -> np.ndarray:
    """The procedural sky as GL cube faces ``(6, size, size, 3)`` float32, each texel the mean
    of ``samples x samples`` stratified samples over its square.

    With one sample per texel (its centre) the sky's sharp edges are stair-steps one texel
    tall, which bilinear magnification shows as they are: a checker edge near the horizon
    becomes long runs, and the nearly level top of a pillar a kink where it steps down one
    texel row. The mean over the texel's area keeps where an edge crosses the texel (the
    fraction it covers), so a magnified edge is a ramp at its true position.
    """
    if isinstance(samples, bool) or not isinstance(samples, (int, np.integer)) or samples < 1:
        raise ValueError(f"samples: expected a positive int, got {samples!r}")
    st = cube.texel_st(size)
    faces = np.arange(6)[:, None, None]
    total = np.zeros((6, size, size, 3), np.float64)
    for j in range(samples):
        for i in range(samples):
            offset = (np.float32([i, j]) + np.float32(0.5)) / np.float32(samples) - np.float32(0.5)
            total += procedural_sky(cube.cube_direction(faces, st[None] + offset / np.float32(size)))
    return (total / samples ** 2).astype(np.float32)


def installed_or_procedural(source: str, notes: list) -> str:
    """``source``, or "procedural" with a line in ``notes`` where ``source`` names a panorama not installed."""
    if source in panoramas.PANORAMAS and data.panorama(source) is None:
        notes.append(f"environment {source!r} is not installed (apt-get install stellarium-data, "
                     "or set SOFTGL_PANORAMA): using the procedural sky")
        return "procedural"
    return source


def panorama_cube(name: str, size: int = 512) -> np.ndarray:
    """The real panorama ``name`` (:data:`panoramas.PANORAMAS`), its sky filled, as GL cube faces ``(6, size, size, 3)``.

    Raises :class:`softgl.data.MissingDataError` where the photograph is not installed.
    """
    path = data.panorama(name)
    if path is None:
        raise data.MissingDataError(f"panorama {name!r} not found: install Debian's stellarium-data "
                                    "or set SOFTGL_PANORAMA")
    spec = panoramas.PANORAMAS[name]

    def build():
        whole = panoramas.full_equirect(read_image(path, flip=False), spec.top, spec.sky)
        return {"faces": resample.equirect_to_cube(whole[::-1], size)}

    return cached_arrays(f"panorama-{name}-{size}", build, sources=(path,), code=(panoramas, resample))["faces"]


def load_cube(source: str, size: int = 512) -> np.ndarray:
    """Cube faces from ``source``: a name of :data:`NAMED`, one cross-layout or equirect image, or six
    comma-separated face files.

    Face files and crosses are taken as GL uploads them (no flip); an equirect panorama
    (2:1) is converted with prefiltering, its transparent sky (if it has alpha) filled
    with the colour measured at its skyline (:func:`panoramas.full_equirect`).
    """
    if source in ("procedural", "sky"):
        return cached_arrays(f"procedural-sky-{size}", lambda: {"faces": procedural_cube(size)},
                             code=(cube,))["faces"]
    if source in panoramas.PANORAMAS:
        return panorama_cube(source, size)
    paths = [p.strip() for p in source.split(",")]
    if len(paths) == 6:
        faces = [read_image(p, flip=False) for p in paths]
        return resample.check_faces(np.stack([_float(f) for f in faces]), "environment faces")
    if len(paths) != 1:
        raise ValueError(f"environment: expected one image or six face files, got {len(paths)} paths")
    image = read_image(paths[0], flip=False)
    h, w = image.shape[:2]
    if w == 2 * h:                                          # equirect: stored like a 2D texture
        if image.shape[2] in (2, 4):
            return resample.equirect_to_cube(panoramas.full_equirect(image)[::-1], size)
        return resample.equirect_to_cube(_float(image)[::-1], size)
    image = _float(image)
    return cross.cross_to_faces(image)


def _float(image: np.ndarray) -> np.ndarray:
    return image.astype(np.float32) / 255.0 if image.dtype == np.uint8 else image.astype(np.float32)


def check_source(source: str) -> None:
    """FileNotFoundError naming the first file of ``source`` that does not exist (none for a name of :data:`NAMED`)."""
    missing = [] if source in NAMED else [p.strip() for p in source.split(",") if not Path(p.strip()).is_file()]
    if missing:
        raise FileNotFoundError(f"{missing[0]}: no such image file (environment)")


def starfield_cube(size: int = 512, stars: int = 9000, seed: int = 3) -> np.ndarray:
    """Black space with point stars, as GL cube faces ``(6, size, size, 3)`` float32.

    Directions are uniform on the sphere; brightness follows a steep power law (few
    bright stars, many faint ones) with a slight colour spread from blue-white to orange.
    """
    rng = np.random.default_rng(seed)
    d = rng.normal(size=(stars, 3)).astype(np.float32)
    face, st = cube.cube_coords(d)
    i = np.minimum((st * size).astype(np.int64), size - 1)
    brightness = np.clip(0.08 / rng.uniform(0.02, 1.0, stars) ** 1.4, 0, 3.0)
    warmth = rng.uniform(-1, 1, stars)
    tint = np.stack([1 + 0.15 * warmth, np.ones(stars), 1 - 0.2 * warmth], -1)
    faces = np.zeros((6, size, size, 3), np.float32)
    np.add.at(faces, (face, i[:, 1], i[:, 0]), (brightness[:, None] * tint).astype(np.float32))
    return faces
