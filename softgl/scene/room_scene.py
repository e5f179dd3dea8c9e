"""Mirror objects in a room: the four limits of cube-map reflections, each beside the exact answer.

The lecture lists four limits of cube-map reflections; this scene shows them
(:mod:`shaders_py.mirrors`), with ``effects`` choosing the answer:

* *the environment is assumed infinitely far*: ``room,mirror`` reads each ball's map
  along R, as if the walls were at infinity; ``room,mirror,parallax`` box-projects the
  lookup onto the room (a local cube map); ``room,trace`` intersects the reflected ray
  with the room exactly, the reference both are measured against;
* *no reflections between objects*: each ball's map is a dynamic cube map, rendered
  from its centre by six 90-degree cameras (:mod:`softgl.envmap.cameras`) with the
  other balls in it reflecting *their* maps of the previous round; ``bounces`` rounds
  (1: maps of the walls alone) converge towards ``trace``, which follows the reflected
  ray off the other balls up to ``max_bounces`` times;
* *one map per object*: every ball needs its own six renders each round;
  ``stats["maps"]`` records their seconds and bytes.

* *no self-reflection*: ``torus`` puts a mirror torus in the room instead of balls; its
  cube map, captured at its centre without it, cannot show the torus in itself, while
  ``trace`` follows its rays off itself.
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np

import softgl as sg
from shaders_py import fullscreen, mirrors as shader

from ..envmap.cameras import render_cube_map
from . import transforms
from .envmap_scene import FULLSCREEN, TRILINEAR
from .frame import Frame, Pass, check_effects, render_frame

#: Ball centres and radius by count: one off-centre, near the floor and a wall (parallax shows);
#: two or three close together on the floor (they see each other large).
LAYOUTS = {1: ([[0.7, -1.2, -0.6]], 0.8),
           2: ([[-0.55, -1.5, -0.5], [0.55, -1.5, -0.5]], 0.5),
           3: ([[-0.55, -1.5, -0.5], [0.55, -1.5, -0.5], [0.0, -1.5, 0.45]], 0.5)}
#: The torus: centre, major and minor radius, lying on the floor.
TORUS = ((0.1, -1.7, -0.4), 0.7, 0.3)


@dataclass
class RoomScene:
    """Options of the room scene (lengths in metres, angles in degrees).

    ``samples`` renders ``samples x samples`` rays per pixel and averages them: the
    traced reference takes one point per ray, which aliases the checkered walls the
    balls shrink, while a cube-map lookup is prefiltered; compare them supersampled.
    """

    width: int = 640
    height: int = 480
    effects: tuple[str, ...] = ("room", "mirror", "parallax")
    balls: int = 1
    torus: bool = False
    bounces: int = 1
    max_bounces: int = 6
    cube_size: int = 128
    room_half: float = 2.0
    eye: tuple[float, ...] = (-0.6, -0.3, 1.8)
    target: tuple[float, ...] = (0.1, -1.3, -0.3)
    fov: float = 60.0
    samples: int = 1
    stats: dict = field(default_factory=dict, repr=False)

    def validate(self) -> None:
        check_effects("room", self.effects, shader.EFFECTS)
        if self.balls not in LAYOUTS:
            raise ValueError(f"balls: expected 1, 2 or 3, got {self.balls}")
        if self.bounces < 1 or self.max_bounces < 0:
            raise ValueError(f"bounces, max_bounces: expected >= 1 and >= 0, got {self.bounces}, {self.max_bounces}")
        if {"mirror", "trace"} <= set(self.effects) or ("parallax" in self.effects and "mirror" not in self.effects):
            raise ValueError(f"effects: parallax needs mirror, and mirror and trace exclude each other, "
                             f"got {','.join(self.effects)}")
        if self.samples < 1:
            raise ValueError(f"samples: expected a positive integer, got {self.samples}")
        if len(self.eye) != 3 or np.abs(self.eye).max() >= self.room_half:
            raise ValueError(f"eye: expected a point inside the room (|x|, |y|, |z| < {self.room_half}), got {self.eye}")

    def objects(self) -> int:
        """How many objects have a map: the balls, or the torus alone."""
        return 1 if self.torus else self.balls

    def layout(self) -> tuple[np.ndarray, np.ndarray]:
        """Centres ``(3, 3)`` and radii ``(3,)`` float32, the unused slots zero (the torus: its centre first)."""
        centres, radius = ([TORUS[0]], 0.0) if self.torus else LAYOUTS[self.balls]
        c = np.zeros((shader.BALLS, 3), np.float32)
        c[:len(centres)] = centres
        return c, np.float32([radius] * len(centres) + [0.0] * (shader.BALLS - len(centres)))


def _uniforms(scene: RoomScene, eye, clip_from_world, hidden, cubes) -> dict:
    centres, radii = scene.layout()
    return dict(eye=np.float32(eye), world_from_clip=np.linalg.inv(clip_from_world).astype(np.float32),
                centres=centres, radii=radii, hidden=np.float32(hidden), room_half=np.float32(scene.room_half),
                max_bounces=np.int32(scene.max_bounces), torus=np.float32(scene.torus),
                torus_major=np.float32(TORUS[1]), torus_minor=np.float32(TORUS[2]),
                **{f"cube{i}": c for i, c in enumerate(cubes)})


def _frame(scene: RoomScene, width: int, height: int, effects, uniforms) -> Frame:
    effects = sorted(effects)
    # eager: the traced loops (MARCH_STEPS sphere-tracing steps per bounce) unrolled into one fused
    # kernel take numba minutes to compile, far longer than the frame they would speed up
    program = sg.Program(vertex=fullscreen.vertex, fragment=shader.make_fragment(effects), compile=False)
    return Frame(width, height, uniforms,
                 [Pass("room", program, "mirrors", ("VERTEX_MIRRORS", "FRAGMENT_MIRRORS"), {"a_ndc": FULLSCREEN},
                       depth_test=False, effect_defines=tuple(f"EFFECT_{e.upper()}" for e in effects))])


def _blank_cubes() -> list:
    return [sg.samplerCube(sg.TextureCube(np.zeros((6, 1, 1, 3), np.float32)), TRILINEAR)] * shader.BALLS


def dynamic_maps(scene: RoomScene, cubes: list, first_round: bool) -> list:
    """One round of the balls' cube maps: each rendered from its centre, itself hidden, the others
    (absent in the first round) reflecting ``cubes``; appends the round's seconds and bytes to ``stats["maps"]``."""
    centres, _ = scene.layout()
    maps = list(cubes)
    started = time.perf_counter()
    for i in range(scene.objects()):
        hidden = [1.0 if first_round or j == i or j >= scene.objects() else 0.0 for j in range(shader.BALLS)]

        def face(camera, size, hidden=hidden, i=i):
            uniforms = _uniforms(scene, centres[i], camera.projection @ camera.view, hidden, cubes)
            return render_frame(_frame(scene, size, size, set(scene.effects) & {"room", "mirror", "parallax"},
                                       uniforms))[..., :3]

        faces = render_cube_map(face, scene.cube_size, position=centres[i], near=0.01, far=10.0)
        maps[i] = sg.samplerCube(sg.TextureCube(faces, mipmaps=True), TRILINEAR)
    seconds = time.perf_counter() - started
    levels = sum(maps[i].texture.level(d, 0).nbytes * 6 for i in range(scene.objects())
                 for d in range(maps[i].texture.n_levels))
    scene.stats.setdefault("maps", []).append({"maps": scene.objects(), "seconds": seconds, "bytes": levels})
    return maps


def build_frame(scene: RoomScene) -> Frame:
    """The main view, after ``bounces`` rounds of dynamic maps (none for ``trace`` or without ``mirror``)."""
    scene.validate()
    cubes = _blank_cubes()
    if "mirror" in scene.effects:
        for bounce in range(scene.bounces):
            cubes = dynamic_maps(scene, cubes, first_round=bounce == 0)
    clip_from_world = (transforms.clip_from_view(scene.fov, scene.width / scene.height, 0.01, 10.0)
                       @ transforms.view_from_world(scene.eye, scene.target))
    hidden = [0.0 if j < scene.objects() else 1.0 for j in range(shader.BALLS)]
    return _frame(scene, scene.width * scene.samples, scene.height * scene.samples, scene.effects,
                  _uniforms(scene, scene.eye, clip_from_world, hidden, cubes))


def render(scene: RoomScene) -> np.ndarray:
    """Render the scene; returns the colour ``(height, width, 4)`` float32, row 0 at the bottom."""
    k = scene.samples
    color = render_frame(build_frame(scene), scene.stats)
    return color.reshape(scene.height, k, scene.width, k, 4).mean(axis=(1, 3), dtype=np.float32)
