"""Snell's window: a camera under water looks straight up through the surface at the sky.

Refraction from water (n = 1.333) into air bends the whole sky hemisphere into a cone
of half-angle asin(1 / 1.333) = 48.6 degrees about the vertical: a bright disc. Past
it ``refract`` returns 0 (GLSL 4.60 §8.5) and the surface mirrors the underwater scene
(total internal reflection). For a pinhole camera looking up with vertical field of
view ``fov`` on an image ``height`` pixels tall, the disc's radius in pixels is

    r = (height / 2) tan(critical angle) / tan(fov / 2)

whatever the depth: the window on the surface (radius depth * tan(critical angle)) and
its distance grow together (:meth:`SnellScene.window_radius_pixels`).
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

import softgl as sg
from shaders_py import fullscreen, snell as shader

from . import environments, transforms
from .envmap_scene import FULLSCREEN, TRILINEAR
from .frame import Frame, Pass, check_effects, render_frame


@dataclass
class SnellScene:
    """Options of the snell scene (lengths in metres, angles in degrees).

    ``environment`` is as the envmap scene's (a real panorama falls back to the
    procedural sky, with a note, where it is not installed); ``ior_rgb`` are water's
    indices for red, green and blue, used with the ``dispersion`` effect.
    """

    width: int = 768
    height: int = 768
    effects: tuple[str, ...] = ("window", "reflection", "fresnel")
    environment: str = "grossmugl"
    environment_size: int = 512
    depth: float = 2.0
    fov: float = 120.0
    ior: float = 1.333
    ior_rgb: tuple[float, ...] = (1.329, 1.333, 1.343)
    floor_depth: float = 8.0
    visibility: float = 8.0
    water_colour: tuple[float, ...] = (0.02, 0.16, 0.22)
    stats: dict = field(default_factory=dict, repr=False)
    notes: list = field(default_factory=list, repr=False)

    def __post_init__(self):
        self.environment = environments.installed_or_procedural(self.environment, self.notes)

    def validate(self) -> None:
        check_effects("snell", self.effects, shader.EFFECTS)
        environments.check_source(self.environment)
        if not 0 < self.fov < 170:
            raise ValueError(f"fov: expected 0 < fov < 170 degrees, got {self.fov}")
        if not 0 < self.depth < self.floor_depth:
            raise ValueError(f"depth: expected 0 < depth < floor_depth ({self.floor_depth}), got {self.depth}")
        if self.ior <= 1 or len(self.ior_rgb) != 3 or min(self.ior_rgb) <= 1:
            raise ValueError(f"ior, ior_rgb: expected indices > 1 (ior_rgb three of them), "
                             f"got {self.ior}, {self.ior_rgb}")
        if len(self.water_colour) != 3:
            raise ValueError(f"water_colour: expected three values (red, green, blue), got {self.water_colour}")

    def critical_angle(self) -> float:
        """asin(1 / ior), degrees."""
        return float(np.degrees(np.arcsin(1.0 / self.ior)))

    def window_radius_pixels(self) -> float:
        """The disc's radius in the image, pixels (module docstring)."""
        return float(self.height / 2 * np.tan(np.radians(self.critical_angle())) / np.tan(np.radians(self.fov / 2)))


def build_frame(scene: SnellScene) -> Frame:
    """One full-screen pass: every pixel's ray meets the surface."""
    scene.validate()
    environment = sg.samplerCube(sg.TextureCube(environments.load_cube(scene.environment, scene.environment_size),
                                                mipmaps=True), TRILINEAR)
    eye = np.float32([0.0, -scene.depth, 0.0])
    clip_from_world = (transforms.clip_from_view(scene.fov, scene.width / scene.height, 0.1, 50.0)
                       @ transforms.view_from_world(eye, eye + np.float32([0, 1, 0]), up=(0.0, 0.0, -1.0)))
    uniforms = dict(environment=environment, eye=eye, world_from_clip=np.linalg.inv(clip_from_world).astype(np.float32),
                    depth=np.float32(scene.depth), eta=np.float32(scene.ior), eta_rgb=np.float32(scene.ior_rgb),
                    floor_depth=np.float32(scene.floor_depth), visibility=np.float32(scene.visibility),
                    water_colour=np.float32(scene.water_colour))
    effects = sorted(scene.effects)
    program = sg.Program(vertex=fullscreen.vertex, fragment=shader.make_fragment(effects))
    return Frame(scene.width, scene.height, uniforms,
                 [Pass("surface", program, "snell", ("VERTEX_SNELL", "FRAGMENT_SNELL"), {"a_ndc": FULLSCREEN},
                       depth_test=False, effect_defines=tuple(f"EFFECT_{e.upper()}" for e in effects))])


def render(scene: SnellScene) -> np.ndarray:
    """Render the scene; returns the colour ``(height, width, 4)`` float32, row 0 at the bottom."""
    return render_frame(build_frame(scene), scene.stats)
