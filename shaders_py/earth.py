"""The Earth: day colour, night lights, ocean specular, clouds with shadows, bump mapping, atmosphere.

Python twin of ``earth.glsl`` (the same algorithm, line for line). Lighting is done in
linear light: the colour textures are sRGB-decoded by the sampler and the result is
sRGB-encoded at the end. Every effect is optional; :func:`make_fragment` builds a
shader in which disabled effects do not exist, and each enabled effect samples only
the fragments it covers (``texture_where``): night lights on the dark side, the ocean
glint on the lit side, cloud shadows where the sun is up.
"""
import numpy as np

import softgl as sg
from softgl.texture.masked import texture_where

EFFECTS = ("day", "night", "specular", "clouds", "bump", "atmosphere", "stars")

SUN_COLOR = np.array([1.0, 0.97, 0.92], np.float32)
AMBIENT = np.float32(0.015)
ATMOSPHERE_COLOR = np.array([0.30, 0.55, 1.0], np.float32)
OCEAN_SHININESS = np.float32(120.0)


def vertex(v, u):
    """World-space position, normal, tangent and uv; ``u.model`` (4, 4), ``u.clip_from_world`` (4, 4)."""
    world = sg.vec4(v.a_position, 1.0) @ u.model.T
    rotate = u.model[:3, :3].T
    return {"gl_Position": world @ u.clip_from_world.T, "v_world": world[:, :3],
            "v_normal": v.a_normal @ rotate, "v_tangent": v.a_tangent @ rotate, "v_uv": v.a_uv}


def srgb_encode(c):
    """Linear light to sRGB (IEC 61966-2-1), component-wise on [0, 1]."""
    c = sg.clamp(c, 0.0, 1.0)
    return np.where(c <= 0.0031308, 12.92 * c, 1.055 * sg.pow(c, 1.0 / 2.4) - 0.055).astype(np.float32)


def bumped_normal(f, u, n, t):
    """Perturb ``n`` by the slope of the relief map (forward differences in texture space)."""
    b = sg.cross(n, t)
    h = sg.texture(u.relief, f.v_uv)[:, :1]
    h_u = sg.texture(u.relief, f.v_uv + np.float32([u.relief_texel[0], 0.0]))[:, :1]
    h_v = sg.texture(u.relief, f.v_uv + np.float32([0.0, u.relief_texel[1]]))[:, :1]
    # Slopes per unit of surface length: one texel is 2 pi cos(lat) / W across, pi / H up.
    cos_lat = sg.max(sg.length(n[:, [0, 2]]), 0.05)
    slope_u = (h_u - h) / (u.relief_texel[0] * 2.0 * np.pi * cos_lat)
    slope_v = (h_v - h) / (u.relief_texel[1] * np.pi)
    return sg.normalize(n - u.bump_strength * (slope_u * t + slope_v * b))


def make_fragment(effects):
    """The fragment shader for a set of effect names (a subset of :data:`EFFECTS`)."""
    effects = frozenset(effects)

    def fragment(f, u):
        n = sg.normalize(f.v_normal)
        t = sg.normalize(f.v_tangent - sg.dot(f.v_tangent, n) * n)
        view = sg.normalize(u.eye - f.v_world)
        light = u.sun_dir
        n_dot_l = sg.dot(n, light)
        lit = n_dot_l[:, 0] > 0.0

        surface_n = bumped_normal(f, u, n, t) if "bump" in effects else n
        diffuse = sg.max(sg.dot(surface_n, light), 0.0)
        albedo = sg.texture(u.day, f.v_uv)[:, :3] if "day" in effects else np.float32([0.5, 0.5, 0.5])
        color = albedo * (diffuse * SUN_COLOR + AMBIENT)

        if "clouds" in effects:
            # Shadows: the cloud deck seen from the ground towards the sun, a little offset.
            towards_sun = light - n_dot_l * n
            shift = np.stack([sg.dot(towards_sun, t)[:, 0], sg.dot(towards_sun, sg.cross(n, t))[:, 0]], -1)
            shadow_uv = f.v_uv + u.cloud_offset + u.cloud_shadow_length * shift
            shadow = texture_where(u.clouds, shadow_uv, lit)[:, :1]
            color = color * (1.0 - 0.6 * shadow)

        if "specular" in effects:
            water = texture_where(u.ocean, f.v_uv, lit)[:, :1]
            half = sg.normalize(light + view)
            glint = sg.pow(sg.max(sg.dot(n, half), 0.0), OCEAN_SHININESS) * np.float32(0.5)
            color = color + water * glint * SUN_COLOR * sg.step(0.0, n_dot_l)

        if "night" in effects:
            dark = n_dot_l[:, 0] < 0.25
            lights = texture_where(u.night, f.v_uv, dark)[:, :3]
            color = color + lights * u.night_intensity * (1.0 - sg.smoothstep(-0.2, 0.25, n_dot_l))

        if "clouds" in effects:
            cover = sg.texture(u.clouds, f.v_uv + u.cloud_offset)[:, :1]
            cloud_lit = sg.max(n_dot_l, 0.0) * SUN_COLOR + AMBIENT
            color = sg.mix(color, np.float32(0.95) * cloud_lit, cover)

        if "atmosphere" in effects:
            rim = sg.pow(1.0 - sg.max(sg.dot(n, view), 0.0), 3.0)
            day_side = sg.smoothstep(-0.25, 0.5, n_dot_l)
            color = color + ATMOSPHERE_COLOR * rim * day_side * np.float32(0.9)
            # Haze: the thin air in front of the surface scatters blue into the view.
            color = sg.mix(color, ATMOSPHERE_COLOR * sg.max(n_dot_l, 0.0), np.float32(0.08))

        return sg.vec4(srgb_encode(u.exposure * color), 1.0)

    return fragment


def halo_fragment(f, u):
    """The atmosphere seen beyond the limb: a shell slightly larger than the Earth, blended additively."""
    n = sg.normalize(f.v_normal)
    view = sg.normalize(u.eye - f.v_world)
    # Inside faces of the shell: -n faces the viewer; glow peaks near the limb.
    facing = sg.max(-sg.dot(n, view), 0.0)
    glow = sg.pow(1.0 - facing, 2.0) * sg.smoothstep(0.0, 0.35, facing)
    day_side = sg.smoothstep(-0.35, 0.4, sg.dot(n, u.sun_dir))
    return sg.vec4(srgb_encode(ATMOSPHERE_COLOR * glow * day_side * np.float32(1.6)), 1.0)
