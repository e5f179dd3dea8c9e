"""Real 360-degree photographs as environments: Stellarium's spherical landscapes made whole.

A Stellarium "spherical" landscape is an equirectangular photograph whose sky is
transparent (alpha 0), and which may be cropped: ``top`` is the latitude of its first
row (Grossmugl's is cut at 11.25 degrees above the horizon and squeezed to 2048x512).
:func:`full_equirect` restores the 2:1 layout (the crop stretched back to its
latitudes, rows above it transparent) and composites the photograph over a sky:

* ``"black"``: the airless Moon's sky;
* ``"measured"``: a colour measured in the photograph, the mean of the topmost opaque
  pixels of every column (the skyline's haze on Mars, the sky itself at the crop's edge
  at Grossmugl), at the horizon, darkening by ``ZENITH_DARKENING`` towards the zenith
  as a clear sky does.

Images are in file order (row 0 at the top), float32 RGB in [0, 1].
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

SKIES = ("black", "measured")
#: Fraction by which the measured sky darkens from the horizon to the zenith.
ZENITH_DARKENING = 0.45
#: Rows below the skyline averaged in each column to measure the sky colour.
SKYLINE_ROWS = 4


@dataclass(frozen=True)
class Panorama:
    """A named photograph: the latitude of its top row, how its sky is filled, and its credit."""

    top: float
    sky: str
    credit: str


PANORAMAS = {
    "mars": Panorama(90.0, "measured", "NASA/JPL-Caltech/Cornell: Spirit rover's 'Husband Hill Summit' "
                     "panorama, Gusev Crater, sols 583-586 (2005); Stellarium landscape by Michael Smith"),
    "moon": Panorama(90.0, "black", "NASA: Apollo 17 landing site (Stellarium landscape)"),
    "grossmugl": Panorama(11.25, "measured", "Guenther Wuchterl, Kuffner-Sternwarte.at: field near Leeberg, "
                          "Grossmugl, Austria (Stellarium landscape)"),
}


def _rgb_alpha(image: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Float RGB ``(H, W, 3)`` and alpha ``(H, W)`` of a grey, grey+alpha, RGB or RGBA image."""
    if image.ndim != 3 or image.shape[2] not in (1, 2, 3, 4):
        raise ValueError(f"image: expected (H, W, C) with C in 1..4, got shape {image.shape}")
    pixels = image.astype(np.float32) / np.float32(255.0) if image.dtype == np.uint8 else image.astype(np.float32)
    has_alpha = pixels.shape[2] in (2, 4)
    colour = pixels[..., :-1] if has_alpha else pixels
    alpha = pixels[..., -1] if has_alpha else np.ones(pixels.shape[:2], np.float32)
    return np.repeat(colour, 3, axis=2) if colour.shape[2] == 1 else colour, alpha


def _stretch_rows(image: np.ndarray, rows: int) -> np.ndarray:
    """``image`` resampled linearly along its rows to ``rows`` rows (texel centres aligned)."""
    src = (np.arange(rows) + 0.5) * image.shape[0] / rows - 0.5
    lo = np.clip(np.floor(src).astype(int), 0, image.shape[0] - 1)
    hi = np.minimum(lo + 1, image.shape[0] - 1)
    w = np.clip(src - lo, 0.0, 1.0).astype(np.float32).reshape((-1,) + (1,) * (image.ndim - 1))
    return image[lo] * (1 - w) + image[hi] * w


def measured_sky_colour(colour: np.ndarray, alpha: np.ndarray) -> np.ndarray:
    """Mean RGB ``(3,)`` of the ``SKYLINE_ROWS`` topmost opaque pixels (alpha > 1/2) of every column that has one."""
    opaque = alpha > 0.5
    first = np.argmax(opaque, axis=0)
    columns = np.flatnonzero(opaque.any(axis=0))
    if columns.size == 0:
        raise ValueError("image: no opaque pixel to measure a sky colour from")
    rows = np.minimum(first[columns, None] + np.arange(SKYLINE_ROWS), colour.shape[0] - 1)
    return colour[rows, columns[:, None]].reshape(-1, 3).mean(axis=0).astype(np.float32)


def full_equirect(image, top: float = 90.0, sky: str = "measured") -> np.ndarray:
    """The photograph ``image`` (file order; its top row at latitude ``top`` degrees, its bottom at -90)
    as a whole 2:1 equirect ``(W/2, W, 3)`` float32 with its transparent sky filled (see the module docstring)."""
    image = np.asarray(image)
    if sky not in SKIES:
        raise ValueError(f"sky: unknown value {sky!r}; expected one of {', '.join(SKIES)}")
    if not -90.0 < top <= 90.0:
        raise ValueError(f"top: expected a latitude in (-90, 90] degrees, got {top}")
    colour, alpha = _rgb_alpha(image)
    height = colour.shape[1] // 2
    if height < 1:
        raise ValueError(f"image: expected a panorama at least 2 pixels wide, got shape {image.shape}")
    crop_rows = max(1, round(height * (90.0 + top) / 180.0))
    if colour.shape[0] != crop_rows:
        colour, alpha = _stretch_rows(colour, crop_rows), _stretch_rows(alpha, crop_rows)
    if crop_rows < height:
        colour = np.concatenate([np.zeros((height - crop_rows,) + colour.shape[1:], np.float32), colour])
        alpha = np.concatenate([np.zeros((height - crop_rows, alpha.shape[1]), np.float32), alpha])
    latitude = np.radians(90.0 - (np.arange(height) + 0.5) * 180.0 / height)
    if sky == "black":
        sky_rows = np.zeros((height, 1, 3), np.float32)
    else:
        darkening = 1.0 - ZENITH_DARKENING * np.sin(np.maximum(latitude, 0.0))
        sky_rows = (measured_sky_colour(colour, alpha) * darkening[:, None])[:, None, :]
    a = alpha[..., None]
    return (colour * a + sky_rows * (1 - a)).astype(np.float32)
