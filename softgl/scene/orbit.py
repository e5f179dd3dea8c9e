"""A mirror ball orbiting the Earth, reflecting a dynamic cube map.

Each frame first renders the Earth six times from the ball's centre with six
90-degree cameras (softgl.envmap.cameras), one per cube face, into a TextureCube; then
the main view draws the Earth and the ball, whose fragment shader reflects that cube.
The Earth's textures are loaded once and shared by all seven views.

A mirror ball shows every direction around it: the one back to the viewer at its
centre, one at angle a from that at sin(a/2) of its radius, so what lies behind the
viewer fills the middle and the rest is squeezed towards the rim. By default the ball
hangs beside the Earth and a little behind it, low and close (its surface 0.1 radii
above the atmosphere), where the Earth covers a wide band of directions: about a sixth
of the ball shows the Earth, against a twentieth from a ball farther out in front. The main view
looks midway between the Earth and the ball, so both are in frame at 4:3 and 1:1.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

import softgl as sg
from shaders_py import envmap as envmap_shader

from .. import progress
from ..envmap.cameras import render_cube_map
from . import earth, mesh, transforms
from .frame import Pass, render_frame

DEFAULT_EFFECTS = ("day", "night", "specular", "clouds", "atmosphere", "stars", "mirror")
MIRROR_SAMPLER = sg.Sampler(min_filter=sg.LINEAR_MIPMAP_LINEAR, mag_filter=sg.LINEAR,
                            wrap_s=sg.CLAMP_TO_EDGE, wrap_t=sg.CLAMP_TO_EDGE, seamless=True)


@dataclass
class OrbitScene:
    """Options (angles in degrees): the Earth's options, plus the ball's orbit and cube-map size."""

    width: int = 1024
    height: int = 768
    effects: tuple[str, ...] | None = None   # None: every effect whose data is installed
    time_of_day: float = 15.5
    camera_longitude: float = 15.0
    camera_latitude: float = 20.0
    camera_distance: float = 6.0
    ball_radius: float = 0.35
    orbit_radius: float = 1.4
    orbit_angle: float = -110.0
    cube_size: int = 256
    night_lights: str | None = None
    stats: dict = field(default_factory=dict, repr=False)
    notes: list = field(default_factory=list, repr=False)

    def __post_init__(self):
        if self.effects is None:
            self.effects = earth.available_effects(DEFAULT_EFFECTS, self.night_lights, self.notes)

    def earth(self, width: int, height: int) -> earth.EarthScene:
        fx = tuple(e for e in self.effects if e != "mirror")
        return earth.EarthScene(width=width, height=height, effects=fx, time_of_day=self.time_of_day,
                                camera_longitude=self.camera_longitude,
                                camera_latitude=self.camera_latitude,
                                camera_distance=self.camera_distance, night_lights=self.night_lights,
                                mesh_rings=96, mesh_segments=192)

    def validate(self) -> None:
        self.earth(self.width, self.height).validate()

    def ball_position(self) -> np.ndarray:
        """The ball's centre: on an orbit about +y, ``orbit_angle`` degrees east of the camera's meridian."""
        a = np.radians(self.camera_longitude + self.orbit_angle)
        return np.float32(self.orbit_radius) * np.array([np.sin(a), 0.35, np.cos(a)], np.float32)


def render(scene: OrbitScene) -> np.ndarray:
    """Render the six cube faces, then the main view; returns ``(height, width, 4)`` float32."""
    main = scene.earth(scene.width, scene.height)
    main.validate()
    samplers = earth.load_samplers(main)
    mirror = "mirror" in scene.effects
    with progress.task("render orbit (6 cube faces, then the view)" if mirror else "render orbit",
                       total=7 if mirror else 1) as task:
        return _render(scene, main, samplers, task)


def _render(scene: OrbitScene, main: earth.EarthScene, samplers: dict, task) -> np.ndarray:
    centre = scene.ball_position()

    def render_face(camera, size):
        view = (centre, (camera.projection @ camera.view).astype(np.float32))
        color = render_frame(earth.build_frame(scene.earth(size, size), samplers, view))
        task.step("cube face")
        return color

    frame = earth.build_frame(main, samplers, earth.camera(main, target=0.5 * scene.ball_position()))
    if "mirror" in scene.effects:
        faces = render_cube_map(render_face, scene.cube_size, position=centre, near=0.05, far=20.0)
        cube = sg.samplerCube(sg.TextureCube(faces[..., :3], mipmaps=True), MIRROR_SAMPLER)
        ball = mesh.uv_sphere(1.0, 48, 96)
        model = (transforms.translation(centre) @ np.diag([scene.ball_radius] * 3 + [1.0])).astype(np.float32)
        frame.passes.append(Pass("mirror ball", sg.Program(vertex=envmap_shader.object_vertex,
                                                              fragment=envmap_shader.make_object_fragment({"reflect"})),
                                    "envmap", ("VERTEX_OBJECT", "FRAGMENT_OBJECT"),
                                    {"a_position": ball.positions, "a_normal": ball.normals}, ball.indices,
                                    cull_face="back", effect_defines=("EFFECT_REFLECT",),
                                    uniforms={"environment": cube, "model": model}))
    color = render_frame(frame, scene.stats)
    task.step("view")
    return color

