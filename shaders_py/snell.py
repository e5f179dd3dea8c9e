"""Snell's window: looking up at the sky from under water.

Python twin of ``snell.glsl``. The camera sits ``depth`` below the surface y = 0; every
eye ray ``i`` meets the surface, whose normal towards the water is N = (0, -1, 0).
With eta = n_water / n_air, ``refract(i, N, eta)`` (GLSL 4.60 §8.5) is the ray into the
air, or exactly 0 past the critical angle asin(1 / eta) (48.6 degrees for 1.333): there
the surface is a perfect mirror (total internal reflection) showing the underwater
scene. Inside the window the exact dielectric Fresnel reflectance mixes in that mirror
image, rising to 1 at the rim. The sky is looked up only inside the window (once, or
once per colour channel with dispersion); the underwater scene is analytic.
"""
import numpy as np

import softgl as sg
from softgl.texture.masked import texture_where

EFFECTS = ("window", "reflection", "fresnel", "dispersion")
WATER_NORMAL = np.float32([0.0, -1.0, 0.0])


def fresnel_dielectric(cos_i, cos_t, eta):
    """Unpolarised reflectance of a smooth interface (Fresnel's equations), for the incidence cosine
    ``cos_i``, the transmission cosine ``cos_t`` and ``eta = n_incident / n_transmitted``."""
    rs = (eta * cos_i - cos_t) / (eta * cos_i + cos_t)
    rp = (eta * cos_t - cos_i) / (eta * cos_t + cos_i)
    return 0.5 * (rs * rs + rp * rp)


def underwater(origin, r, travelled, u):
    """Radiance ``(k, 3)`` along the downward ray ``origin + s r``: a checkered sand floor at
    y = -floor_depth seen through water that fades to ``water_colour`` over ``visibility``
    (``travelled`` is the path length before ``origin``)."""
    s = (-u.floor_depth - origin[:, 1:2]) / sg.min(r[:, 1:2], -1e-6)
    hit = origin + r * s
    checker = sg.mod(sg.floor(hit[:, 0:1]) + sg.floor(hit[:, 2:3]), 2.0)
    sand = sg.mix(np.float32([0.55, 0.48, 0.32]), np.float32([0.80, 0.72, 0.50]), checker)
    return sg.mix(u.water_colour, sand, sg.exp(-(travelled + s) / u.visibility))


def make_fragment(effects):
    """The fragment shader for a set of ``EFFECTS``."""
    effects = frozenset(effects)

    def fragment(f, u):
        i = sg.normalize(f.v_dir)
        n = np.zeros_like(i) + WATER_NORMAL
        to_surface = u.depth / sg.max(i[:, 1:2], 1e-6)
        surface = u.eye + i * to_surface
        etas = u.eta_rgb if "dispersion" in effects else (u.eta,)
        sky = np.zeros_like(i)
        reflectance = np.ones_like(i)
        for c, eta in enumerate(etas):
            t = sg.refract(i, n, np.float32(eta))
            window = ~(t == 0).all(axis=1)
            channels = slice(c, c + 1) if len(etas) == 3 else slice(0, 3)
            if "window" in effects:
                sky[:, channels] = texture_where(u.environment, t, window)[:, channels]
            inside = np.float32(0.0)
            if "fresnel" in effects:
                inside = fresnel_dielectric(-sg.dot(i, n), t[:, 1:2], np.float32(eta))
            reflectance[:, channels] = np.where(window[:, None], inside, np.float32(1.0))
        mirror = np.zeros_like(i)
        if "reflection" in effects:
            mirror = underwater(surface, sg.reflect(i, n), to_surface, u)
        transmitted = sg.mix(u.water_colour, sky, sg.exp(-to_surface / u.visibility))
        return sg.vec4(sg.mix(transmitted, mirror, reflectance), 1.0)

    return fragment
