"""A photograph of a mirror ball as an environment map, and how unevenly it samples directions.

A mirror ball photographed from far away (orthographic, the camera looking down -Z)
and cropped to the ball is GL's sphere map (:mod:`softgl.envmap.spheremap`): the pixel
at ball normal ``n = (a, b, nz)`` shows ``reflect((0, 0, -1), n)``. With the normal at
angle ``alpha`` from the eye, the reflected direction lies at ``theta = 2 alpha`` from
+Z (the direction behind the camera), so ``d omega = sin(theta) d theta d phi =
4 sin(alpha) cos(alpha) d alpha d phi = 4 dA``: every pixel of the ball holds the same
solid angle (16 / S^2 sr for an S x S photograph), except the rim's slivers. What is
not uniform is the resolution: radially a pixel spans ``d theta = 2 d rho / cos(alpha)``,
without bound at the rim, where the one direction -Z behind the ball is smeared round
the whole circle.

:func:`texels_in_ball_pixels` measures that sampling in any output layout: the solid
angle of each output texel in units of the ball pixel its direction falls in.
"""
from __future__ import annotations

import numpy as np

from .cube import cube_direction, texel_st
from .latlong import latlong_direction, latlong_texel_uv
from .solid_angle import cube_texel_solid_angle, latlong_texel_solid_angle, spheremap_texel_solid_angle
from .spheremap import spheremap_coords

LAYOUTS = ("equirect", "cube")


def texels_in_ball_pixels(ball_size: int, layout: str, size: int, up: str = "y") -> np.ndarray:
    """Solid angle of every texel of an output ``layout`` ("equirect" of height ``size``: ``(size, 2 size)``;
    "cube" of face ``size``: ``(6, size, size)``) divided by that of the ``ball_size``-pixel photograph's pixel
    it reads, float64: above 1 the output averages several ball pixels, below 1 it magnifies one."""
    if layout not in LAYOUTS:
        raise ValueError(f"layout: unknown value {layout!r}; expected one of {', '.join(LAYOUTS)}")
    for name, value in (("ball_size", ball_size), ("size", size)):
        if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < 1:
            raise ValueError(f"{name}: expected a positive integer, got {value!r}")
    if layout == "equirect":
        directions = latlong_direction(latlong_texel_uv(size), up)
        omega = latlong_texel_solid_angle(size)
    else:
        directions = cube_direction(np.arange(6)[:, None, None], texel_st(size)[None])
        omega = np.broadcast_to(cube_texel_solid_angle(size), (6, size, size))
    pixel = np.minimum((spheremap_coords(directions) * ball_size).astype(np.int64), ball_size - 1)
    ball = spheremap_texel_solid_angle(ball_size)[pixel[..., 1], pixel[..., 0]]
    with np.errstate(divide="ignore"):
        return np.where(ball > 0, omega / ball, np.inf)
