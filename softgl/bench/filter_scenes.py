"""Scenes that stress texture filtering, each an analytic *mapping* from window coordinates.

A scene here is not a mesh but a closed-form function ``mapping(px, py)`` from window
coordinates to texture coordinates (2D) or lookup directions (cube), plus the texture.
softgl renders it with a full-screen triangle whose fragment shader evaluates the
mapping at ``gl_FragCoord`` in float32 (as GLSL would) and calls ``sg.texture``, so the
LOD comes from 2x2 quad derivatives as in any GL fragment shader; the ground truth
evaluates *the same function* in float64 at 256 jittered points per pixel. No
tessellation or rasterization error separates the two: what differs is the filtering.

* ``checker_plane``: a 256^2 checkerboard (16-texel checks) on the plane y = 0, seen from
  height 1 looking 12 degrees down, receding to 400 units (the classic moire case).
* ``text_plane``: a 512^2 "page" of random 5x7 glyphs with 1-texel strokes, same plane.
* ``earth_sphere``: NASA's Blue Marble (resampled to 2048x1024, sRGB) on a unit sphere
  seen from 3.2 radii: 4-10x minified, more towards the limb and the poles.
* ``cube_sphere``: a mirror sphere reflecting the procedural sky cube (128^2 faces, LDR),
  with the skybox behind it: face edges and seams show, magnified on the skybox.

Every mapping is written once with numpy and keeps the dtype it is given (float32 in the
shader, float64 in the ground truth). Pixels whose footprint crosses an object's
silhouette are *geometry* aliasing, not filtering, and are left out of the error
(see ``metric_mask``).
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

import softgl as sg

from .. import data


def _camera(eye, target, fov_y, width, height):
    eye = np.asarray(eye, np.float64)
    f = np.asarray(target, np.float64) - eye
    f /= np.linalg.norm(f)
    r = np.cross(f, [0.0, 1.0, 0.0])
    r /= np.linalg.norm(r)
    u = np.cross(r, f)
    return eye, r, u, f, np.tan(np.radians(fov_y) / 2), width / height


def _rays(cam, px, py, width, height):
    """World-space ray directions (not normalised) through window points (px, py)."""
    eye, r, u, f, tan, aspect = cam
    dt = px.dtype
    x = (px * dt.type(2.0 / width) - dt.type(1)) * dt.type(tan * aspect)
    y = (py * dt.type(2.0 / height) - dt.type(1)) * dt.type(tan)
    return x * r.astype(dt) + y * u.astype(dt) + f.astype(dt)


@dataclass
class FilterScene:
    name: str
    kind: str                          # "2d" or "cube"
    params: dict                       # everything the mapping depends on (hashed for the cache)
    wrap: tuple                        # (wrap_s, wrap_t)
    background: tuple = (0.0, 0.0, 0.0, 1.0)
    textured_background: bool = False  # the cube scene's skybox is textured too
    display_gamma: bool = False        # encode linear values as sRGB for pictures
    crop: tuple = (0.5, 0.5)           # centre of the picture crop, as fractions of (w, h)
    channels: int = 3                  # channels the texture has (errors are taken over these)
    source: object = field(default=None, repr=False)   # callable -> (image levels, uint8?)
    _images: dict = field(default_factory=dict, repr=False)

    # -- the mapping -----------------------------------------------------------------
    def mapping(self, px, py, width, height):
        """(coords (n, 2|3), inside (n, 1) bool) for window points; dtype follows px."""
        p = self.params
        if self.name.endswith("_plane"):
            cam = _camera((0.0, p["height"], 0.0), (0.0, p["height"] - np.tan(np.radians(p["pitch"])), -1.0),
                          p["fov"], width, height)
            d = _rays(cam, px, py, width, height)
            dt = px.dtype.type
            dy = np.minimum(d[:, 1:2], dt(-1e-6))       # helpers above the horizon extrapolate
            t = dt(p["height"]) / -dy
            inside = (d[:, 1:2] < 0) & (t * np.sqrt(np.sum(d * d, 1, keepdims=True)) < dt(p["far"]))
            scale = dt(1.0 / p["period"])
            uv = np.concatenate([t * d[:, 0:1] * scale + dt(0.5), -t * d[:, 2:3] * scale], 1)
            return uv, inside
        cam = _camera(p["eye"], (0.0, 0.0, 0.0), p["fov"], width, height)
        d = _rays(cam, px, py, width, height)
        dt = px.dtype.type
        d = d / np.sqrt(np.sum(d * d, 1, keepdims=True))
        o = cam[0].astype(px.dtype)
        b = d @ o[:, None]                                  # (n, 1)
        disc = b * b - (o @ o - dt(1))
        inside = disc >= 0
        t = -b - np.sqrt(np.maximum(disc, dt(0)))
        n = o + t * d
        n = n / np.sqrt(np.sum(n * n, 1, keepdims=True))
        if self.kind == "cube":
            r = d - dt(2) * np.sum(d * n, 1, keepdims=True) * n
            return np.where(inside, r, d), inside
        lon = np.arctan2(n[:, 0:1], n[:, 2:3])
        lat = np.arcsin(np.clip(n[:, 1:2], dt(-1), dt(1)))
        return np.concatenate([lon * dt(0.5 / np.pi) + dt(0.5), lat * dt(1 / np.pi) + dt(0.5)], 1), inside

    # -- the texture -----------------------------------------------------------------
    def image(self, storage: str = "float"):
        """Level-0 texels: ``"float"`` float32 linear RGBA, ``"uint8"`` what a uint8 upload holds."""
        if storage not in self._images:
            self._images[storage] = self.source(storage)
        return self._images[storage]

    def texture(self, storage: str = "float"):
        key = "tex-" + storage
        if key not in self._images:
            img = self.image(storage)
            srgb = storage == "uint8" and self.display_gamma and self.kind == "2d"
            if self.kind == "cube":
                self._images[key] = sg.TextureCube(img, mipmaps=True)
            else:
                self._images[key] = sg.Texture2D(img, mipmaps=True, srgb=srgb)
        return self._images[key]

    def level0(self) -> np.ndarray:
        """The float level 0 the ground truth integrates ((h, w, 4) or (6, S, S, 4))."""
        tex = self.texture("float")
        if self.kind == "cube":
            return np.stack([tex.level(0, f) for f in range(6)])
        return tex.level(0)

    def metric_mask(self, coverage: np.ndarray) -> np.ndarray:
        """Pixels whose whole footprint is one region: inside (2D), or inside or outside (cube)."""
        if self.textured_background:
            return (coverage == 0) | (coverage == 1)
        return coverage == 1


# -- textures -------------------------------------------------------------------------

def checkerboard(size: int = 256, checks: int = 16) -> np.ndarray:
    """(size, size, 1) float32 0/1 checkerboard of ``checks`` x ``checks`` squares."""
    i = np.arange(size) * checks // size
    return ((i[:, None] + i[None, :]) % 2).astype(np.float32)[..., None]


def glyph_page(size: int = 512, seed: int = 7) -> np.ndarray:
    """(size, size, 1) float32 'text': random 5x7 glyphs, 1-texel strokes, 6x9 cells, dark on light."""
    rng = np.random.default_rng(seed)
    cells_x, cells_y = size // 6, size // 9
    glyphs = rng.random((cells_y, cells_x, 7, 5)) < 0.42
    glyphs[rng.random((cells_y, cells_x)) < 0.18] = False       # spaces between words
    page = np.zeros((cells_y, 9, cells_x, 6), bool)
    page[:, 1:8, :, 0:5] = glyphs.transpose(0, 2, 1, 3)
    page = page.reshape(cells_y * 9, cells_x * 6)
    out = np.ones((size, size), np.float32)
    out[: page.shape[0], : page.shape[1]] = np.where(page, 0.05, 0.95)
    return out[..., None]


def _area_resize(image: np.ndarray, height: int, width: int) -> np.ndarray:
    """Area-average resample (H, W, C) -> (height, width, C) float64 via integral images."""
    def along(a, n, axis):
        m = a.shape[axis]
        c = np.concatenate([np.zeros_like(np.take(a, [0], axis)), np.cumsum(a, axis)], axis)
        edges = np.linspace(0, m, n + 1)
        lo = np.floor(edges).astype(int)
        frac = edges - lo
        take = lambda idx: np.take(c, np.minimum(idx, m), axis)  # noqa: E731
        shape = [1] * a.ndim
        shape[axis] = n + 1
        frac = frac.reshape(shape)
        cum = take(lo) + frac * (take(lo + 1) - take(lo))
        return np.diff(cum, axis=axis) / (m / n)
    return along(along(image.astype(np.float64), height, 0), width, 1)


def _blue_marble(width: int):
    from ..io import read_image
    from ..texture.formats import srgb_to_linear

    encoded = _area_resize(read_image(data.blue_marble()), width // 2, width)   # sRGB-encoded values
    as_uint8 = np.clip(np.round(encoded), 0, 255).astype(np.uint8)

    def source(storage):
        if storage == "uint8":
            return as_uint8
        return srgb_to_linear(as_uint8.astype(np.float32) / 255)
    return source


def _cube_faces(size: int):
    from ..scene.environments import procedural_cube

    faces = np.clip(procedural_cube(size, samples=1), 0.0, 1.0)   # the texture the reported figures used

    def source(storage):
        if storage == "uint8":
            return np.round(faces * 255).astype(np.uint8)
        return faces.astype(np.float32)
    return source


def _mono(image):
    def source(storage):
        return np.round(image * 255).astype(np.uint8) if storage == "uint8" else image
    return source


def filter_scenes(quick: bool = False, only=None) -> list[FilterScene]:
    """The benchmark scenes (``quick``: smaller textures). ``only``: names to keep."""
    plane = dict(height=1.0, pitch=12.0, fov=60.0, far=400.0)
    bm_width = 1024 if quick else 2048
    cube_size = 64 if quick else 128
    scenes = [
        FilterScene("checker_plane", "2d", dict(plane, period=4.0, tex="checker256x16"),
                    (sg.REPEAT, sg.REPEAT), background=(0.5, 0.5, 0.5, 1.0), crop=(0.5, 0.6), channels=1,
                    source=_mono(checkerboard(256, 16))),
        FilterScene("text_plane", "2d", dict(plane, period=2.0, tex="glyphs512"),
                    (sg.REPEAT, sg.REPEAT), background=(0.9, 0.9, 0.9, 1.0), crop=(0.5, 0.45), channels=1,
                    source=_mono(glyph_page(512))),
        FilterScene("earth_sphere", "2d", dict(eye=(1.0, 1.25, 2.8), fov=40.0, tex=f"bmng{bm_width}"),
                    (sg.REPEAT, sg.CLAMP_TO_EDGE), background=(0.0, 0.0, 0.0, 1.0), display_gamma=True,
                    crop=(0.62, 0.62), source=None),
        FilterScene("cube_sphere", "cube", dict(eye=(1.3, 0.5, 3.2), fov=50.0, tex=f"sky{cube_size}"),
                    (sg.CLAMP_TO_EDGE, sg.CLAMP_TO_EDGE), textured_background=True, display_gamma=True,
                    crop=(0.5, 0.5), source=_cube_faces(cube_size)),
    ]
    if only:
        scenes = [s for s in scenes if s.name in only]
    for s in scenes:
        if s.name == "earth_sphere":
            s.source = _LazyBlueMarble(bm_width)
    return scenes


class _LazyBlueMarble:
    """Loads the Blue Marble on first use (raises data.MissingDataError if not installed)."""

    def __init__(self, width):
        self.width, self._fn = width, None

    def __call__(self, storage):
        if self._fn is None:
            self._fn = _blue_marble(self.width)
        return self._fn(storage)
