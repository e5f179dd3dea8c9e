"""Environment mapping: skybox, reflection, refraction, Fresnel and chromatic dispersion.

Python twin of ``envmap.glsl``. The environment is a ``samplerCube``; all directions
are in world space. Lookups happen only where they contribute: a refraction that
returns zero (total internal reflection) samples nothing, and the reflection is
sampled only where the Fresnel weight (or total internal reflection) asks for it.
"""
import numpy as np

import softgl as sg
from softgl.texture.masked import texture_where

EFFECTS = ("skybox", "reflect", "refract", "fresnel", "dispersion")


def skybox_vertex(v, u):
    """A full-screen triangle at the far plane; ``v_dir`` is the world direction through each corner."""
    ndc = v.a_ndc
    world = sg.vec4(ndc, 1.0, 1.0) @ u.world_from_clip.T
    return {"gl_Position": sg.vec4(ndc, 0.999999, 1.0), "v_dir": world[:, :3] / world[:, 3:4] - u.eye}


def skybox_fragment(f, u):
    """``fColor = texture(uCubeTex, dir)``."""
    return sg.vec4(sg.texture(u.environment, f.v_dir)[:, :3], 1.0)


def object_vertex(v, u):
    world = sg.vec4(v.a_position, 1.0) @ u.model.T
    return {"gl_Position": world @ u.clip_from_world.T, "v_world": world[:, :3],
            "v_normal": v.a_normal @ u.model[:3, :3].T}


def fresnel_weight(i, n, u):
    """Reflectance in [0, 1]: the empirical ``offset + scale (1 + I.N)^power`` or Schlick's approximation.

    ``1 + I.N`` is clamped at 0: for unit vectors it is >= 0 in exact arithmetic, but
    float32 can give I.N a hair below -1, and a negative base with a fractional
    power is NaN.
    """
    cos_i = sg.clamp(-sg.dot(i, n), 0.0, 1.0)
    if u.schlick:
        f0 = ((u.ior - 1.0) / (u.ior + 1.0)) ** 2
        return f0 + (1.0 - f0) * sg.pow(1.0 - cos_i, 5.0)
    base = sg.max(1.0 - cos_i, 0.0)
    return sg.clamp(u.fresnel_offset + u.fresnel_scale * sg.pow(base, u.fresnel_power), 0.0, 1.0)


def make_object_fragment(effects):
    """The object's fragment shader for a set of effects (reflect, refract, fresnel, dispersion)."""
    effects = frozenset(effects)
    refracts = bool(effects & {"refract", "dispersion"})

    def fragment(f, u):
        n = sg.normalize(f.v_normal)
        i = sg.normalize(f.v_world - u.eye)
        if not refracts:
            return sg.vec4(sg.texture(u.environment, sg.reflect(i, n))[:, :3], 1.0)

        if "fresnel" in effects:
            weight = fresnel_weight(i, n, u)
        else:
            weight = np.full_like(n[:, :1], u.reflectivity if "reflect" in effects else 0.0)

        # One refractive index per colour channel with dispersion, one for all without.
        iors = u.ior_rgb if "dispersion" in effects else (u.ior,)
        rgb = np.zeros_like(n)
        tir = np.zeros_like(n, dtype=bool)
        for c, ior in enumerate(iors):
            t = sg.refract(i, n, np.float32(1.0 / ior))
            inside = ~(t == 0).all(axis=1)
            channels = slice(c, c + 1) if len(iors) == 3 else slice(0, 3)
            rgb[:, channels] = texture_where(u.environment, t, inside)[:, channels]
            tir[:, channels] = ~inside[:, None]
        # Total internal reflection sends all the light of a channel into the reflected ray.
        weight = np.where(tir, np.float32(1.0), weight)
        reflected = texture_where(u.environment, sg.reflect(i, n), (weight > 0).any(axis=1))[:, :3]
        return sg.vec4(sg.mix(rgb, reflected, weight), 1.0)

    return fragment
