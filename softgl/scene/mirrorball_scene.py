"""The lecture's sphere map made as it is defined: a mirror ball photographed from infinity.

One full-screen pass over a square image draws a perfect mirror ball, orthographic,
looking down -Z (:mod:`shaders_py.mirrorball`). Pixel (x, y) shows the direction GL's
sphere map stores at (s, t) = ((x + 1/2) / size, (y + 1/2) / size), so the picture *is*
that sphere map (compare ``softgl.envmap.cube_to_spheremap``), and ``softgl convert
ball.png pano.exr --from mirrorball --to equirect`` turns it back into a panorama.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

import softgl as sg
from shaders_py import mirrorball as shader

from . import environments
from .envmap_scene import FULLSCREEN, TRILINEAR
from .frame import Frame, Pass, check_effects, render_frame

BILINEAR = sg.Sampler(min_filter=sg.LINEAR, mag_filter=sg.LINEAR, wrap_s=sg.CLAMP_TO_EDGE, wrap_t=sg.CLAMP_TO_EDGE,
                      seamless=True)


@dataclass
class MirrorballScene:
    """Options of the mirrorball scene: the ball's image side (``width`` = ``height``) and its environment.

    ``mipmaps`` False samples the environment bilinearly at level 0 (GL's LINEAR), the
    sphere map's definition point by point; True (default) filters trilinearly, as a
    lens integrates over each pixel.
    """

    width: int = 512
    height: int = 512
    effects: tuple[str, ...] = ("reflect",)
    environment: str = "mars"
    environment_size: int = 512
    mipmaps: bool = True
    stats: dict = field(default_factory=dict, repr=False)
    notes: list = field(default_factory=list, repr=False)

    def __post_init__(self):
        self.environment = environments.installed_or_procedural(self.environment, self.notes)

    def validate(self) -> None:
        check_effects("mirrorball", self.effects, shader.EFFECTS)
        environments.check_source(self.environment)
        if self.width != self.height:
            raise ValueError(f"width, height: a mirror ball's image is square, got {self.width}x{self.height}")


def build_frame(scene: MirrorballScene, faces: np.ndarray | None = None) -> Frame:
    """The ball's one pass; ``faces`` (GL cube faces) replaces the scene's environment when given."""
    scene.validate()
    if faces is None:
        faces = environments.load_cube(scene.environment, scene.environment_size)
    environment = sg.samplerCube(sg.TextureCube(faces, mipmaps=scene.mipmaps), TRILINEAR if scene.mipmaps else BILINEAR)
    program = sg.Program(vertex=shader.vertex, fragment=shader.make_fragment(scene.effects))
    return Frame(scene.width, scene.height, dict(environment=environment, size=np.float32(scene.width)),
                 [Pass("ball", program, "mirrorball", ("VERTEX_BALL", "FRAGMENT_BALL"), {"a_ndc": FULLSCREEN},
                       depth_test=False, effect_defines=tuple(f"EFFECT_{e.upper()}" for e in scene.effects))])


def render(scene: MirrorballScene, faces: np.ndarray | None = None) -> np.ndarray:
    """Render the ball; returns the colour ``(size, size, 4)`` float32, row 0 at the bottom."""
    return render_frame(build_frame(scene, faces), scene.stats)
