"""The environment-mapping scene: a skybox and an object that reflects, refracts and disperses it."""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

import softgl as sg
from shaders_py import envmap as shader

from . import environments, mesh, transforms
from .frame import Frame, Pass, check_effects, check_shaders, render_frame, with_shaders

TRILINEAR = sg.Sampler(min_filter=sg.LINEAR_MIPMAP_LINEAR, mag_filter=sg.LINEAR,
                       wrap_s=sg.CLAMP_TO_EDGE, wrap_t=sg.CLAMP_TO_EDGE, seamless=True)
FULLSCREEN = np.float32([[-1, -1], [3, -1], [-1, 3]])


@dataclass
class EnvmapScene:
    """Options of the envmap scene (angles in degrees).

    ``object`` is "sphere", "torus" or an OBJ file; ``environment`` is "procedural" (or
    "sky"), a real panorama ("mars", "moon", "grossmugl": :mod:`softgl.scene.panoramas`),
    an equirect panorama file, a cross image, or six comma-separated face files
    (+X,-X,+Y,-Y,+Z,-Z). A named panorama that is not installed falls back to the
    procedural sky, with a line in ``notes``.
    """

    width: int = 1024
    height: int = 1024
    effects: tuple[str, ...] = ("skybox", "reflect", "refract", "fresnel", "dispersion")
    object: str = "sphere"
    environment: str = "procedural"
    environment_size: int = 512
    ior: float = 1.5
    ior_rgb: tuple[float, ...] = (1.47, 1.50, 1.55)
    reflectivity: float = 0.5
    fresnel_offset: float = 0.04
    fresnel_scale: float = 0.96
    fresnel_power: float = 5.0
    schlick: bool = False
    camera_azimuth: float = 20.0
    camera_elevation: float = 12.0
    camera_distance: float = 3.6
    fov: float = 50.0
    shaders: str = "python"                  # "glsl": the GLSL twins; or a .glsl file in their layout
    stats: dict = field(default_factory=dict, repr=False)
    notes: list = field(default_factory=list, repr=False)

    def __post_init__(self):
        self.environment = environments.installed_or_procedural(self.environment, self.notes)

    def validate(self) -> None:
        check_shaders(self.shaders)
        check_effects("envmap", self.effects, shader.EFFECTS)
        environments.check_source(self.environment)
        if self.object not in ("sphere", "torus") and not Path(self.object).is_file():
            raise FileNotFoundError(f"{self.object}: no such OBJ file (object)")
        if len(self.ior_rgb) != 3:
            raise ValueError(f"ior_rgb: expected three indices (red, green, blue), got {self.ior_rgb}")

    def eye(self) -> np.ndarray:
        a, e = np.radians(self.camera_azimuth), np.radians(self.camera_elevation)
        return self.camera_distance * np.array([np.cos(e) * np.sin(a), np.sin(e), np.cos(e) * np.cos(a)],
                                               np.float32)

    def load_mesh(self) -> mesh.Mesh:
        if self.object == "sphere":
            return mesh.uv_sphere(1.0, 96, 192)
        if self.object == "torus":
            return mesh.torus(1.0, 0.4, 64, 128)
        return mesh.load_obj(self.object)


def build_frame(scene: EnvmapScene) -> Frame:
    """The draws of the scene: the object, then the skybox (a full-screen triangle at the far
    plane, depth-tested, so only the sky that shows is shaded)."""
    scene.validate()
    environment = sg.samplerCube(sg.TextureCube(environments.load_cube(scene.environment, scene.environment_size),
                                                mipmaps=True), TRILINEAR)
    eye = scene.eye()
    clip_from_world = (transforms.clip_from_view(scene.fov, scene.width / scene.height, 0.1, 50.0)
                       @ transforms.view_from_world(eye, (0.0, 0.0, 0.0)))
    uniforms = dict(environment=environment, eye=eye, model=np.eye(4, dtype=np.float32),
                    clip_from_world=clip_from_world.astype(np.float32),
                    world_from_clip=np.linalg.inv(clip_from_world).astype(np.float32),
                    ior=np.float32(scene.ior), ior_rgb=np.float32(scene.ior_rgb),
                    reflectivity=np.float32(scene.reflectivity), schlick=scene.schlick,
                    fresnel_offset=np.float32(scene.fresnel_offset),
                    fresnel_scale=np.float32(scene.fresnel_scale),
                    fresnel_power=np.float32(scene.fresnel_power))
    passes = []
    object_effects = sorted(set(scene.effects) - {"skybox"})
    if object_effects:
        obj = scene.load_mesh()
        passes.append(Pass("object", sg.Program(vertex=shader.object_vertex,
                                                fragment=shader.make_object_fragment(object_effects)),
                           "envmap", ("VERTEX_OBJECT", "FRAGMENT_OBJECT"),
                           {"a_position": obj.positions, "a_normal": obj.normals}, obj.indices,
                           cull_face="back", effect_defines=tuple(f"EFFECT_{e.upper()}" for e in object_effects)))
    if "skybox" in scene.effects:
        # last, at the far plane: the early depth test skips the sky behind the object
        passes.append(Pass("skybox", sg.Program(vertex=shader.skybox_vertex, fragment=shader.skybox_fragment),
                           "envmap", ("VERTEX_SKYBOX", "FRAGMENT_SKYBOX"), {"a_ndc": FULLSCREEN}))
    return with_shaders(Frame(scene.width, scene.height, uniforms, passes), scene.shaders)


def render(scene: EnvmapScene) -> np.ndarray:
    """Render the scene; returns the colour ``(height, width, 4)`` float32, row 0 at the bottom."""
    return render_frame(build_frame(scene), scene.stats)
