"""The Earth scene: a multi-textured planet from NASA imagery, lit by the sun.

Only the textures the chosen effects need are loaded (and mipmapped): ``day`` loads
the Blue Marble, ``night`` the city lights, ``specular`` the land/sea mask, ``bump``
the ETOPO1 relief, ``clouds`` a procedural (or given) cloud map. ``atmosphere`` needs
no texture; it adds the rim inside the disc and a halo shell beyond the limb.
"""
from __future__ import annotations

import os
from dataclasses import dataclass, field

import numpy as np

import softgl as sg
from shaders_py import earth as shader
from shaders_py import envmap as envmap_shader

from .. import data
from ..caches import cached_arrays
from ..io import read_image
from ..texture import formats, mipmaps, textures
from . import mesh, procedural, transforms
from .envmap_scene import FULLSCREEN
from .frame import Frame, Pass, check_effects, check_shaders, render_frame, with_shaders
from .environments import starfield_cube

DEFAULT_EFFECTS = ("day", "night", "specular", "clouds", "bump", "atmosphere")
STARS = sg.Sampler(min_filter=sg.LINEAR_MIPMAP_LINEAR, mag_filter=sg.LINEAR, seamless=True,
                   wrap_s=sg.CLAMP_TO_EDGE, wrap_t=sg.CLAMP_TO_EDGE)
TRILINEAR = sg.Sampler(min_filter=sg.LINEAR_MIPMAP_LINEAR, mag_filter=sg.LINEAR,
                       wrap_s=sg.REPEAT, wrap_t=sg.CLAMP_TO_EDGE, max_anisotropy=4.0)


@dataclass
class EarthScene:
    """Options of the Earth scene; every field can be set from a TOML file or ``--set key=value``.

    Angles are in degrees. ``time_of_day`` is the UTC hour: it turns the Earth under
    the sun (12 puts the sun over longitude 0). ``camera_longitude`` and
    ``camera_latitude`` place the viewer above a point of the globe.
    """

    width: int = 1024
    height: int = 1024
    effects: tuple[str, ...] | None = None   # None: every effect whose data is installed
    time_of_day: float = 15.5
    day_of_year: int = 172
    camera_longitude: float = 15.0
    camera_latitude: float = 25.0
    camera_distance: float = 3.2
    fov: float = 40.0
    mesh_rings: int = 128
    mesh_segments: int = 256
    bump_strength: float = 0.006
    night_intensity: float = 1.6
    exposure: float = 1.25
    cloud_offset: tuple[float, float] = (0.0, 0.0)
    cloud_shadow_length: float = 0.004
    night_lights: str | None = None
    clouds_image: str | None = None
    shaders: str = "python"                  # "glsl": the GLSL twins; or a .glsl file in their layout
    stats: dict = field(default_factory=dict, repr=False)
    notes: list = field(default_factory=list, repr=False)

    def __post_init__(self):
        if self.effects is None:
            self.effects = available_effects(DEFAULT_EFFECTS, self.night_lights, self.notes)

    def validate(self) -> None:
        check_shaders(self.shaders)
        check_effects("earth", self.effects, shader.EFFECTS)
        if "night" in self.effects and data.night_lights(self.night_lights) is None:
            raise data.MissingDataError(
                "effect 'night' has no data: no city-lights image found. Install Debian's "
                "xplanet-images, set SOFTGL_NIGHT_LIGHTS, or pass night_lights=PATH "
                "(or leave 'night' out of --effects)")

    def sun_direction(self) -> np.ndarray:
        """Unit vector towards the sun in world space (the Earth's frame: +y north)."""
        declination = -23.44 * np.cos(np.radians(360.0 / 365.0 * (self.day_of_year + 10)))
        longitude = (12.0 - self.time_of_day) * 15.0  # sub-solar longitude
        lat, lon = np.radians(declination), np.radians(longitude)
        return np.array([np.cos(lat) * np.sin(lon), np.sin(lat), np.cos(lat) * np.cos(lon)], np.float32)

    def eye(self) -> np.ndarray:
        lat, lon = np.radians(self.camera_latitude), np.radians(self.camera_longitude)
        return self.camera_distance * np.array([np.cos(lat) * np.sin(lon), np.sin(lat),
                                                np.cos(lat) * np.cos(lon)], np.float32)


def available_effects(effects, night_lights: str | None, notes: list) -> tuple[str, ...]:
    """``effects`` less those whose data is not installed, each left out with a line in ``notes``.

    For a scene's default effects: an effect the user names explicitly and cannot have
    is an error instead (``validate``).
    """
    if "night" in effects and data.night_lights(night_lights) is None:
        notes.append("effect 'night' left out: no city-lights image found (install Debian's "
                     "xplanet-images or set SOFTGL_NIGHT_LIGHTS)")
        return tuple(e for e in effects if e != "night")
    return tuple(effects)


#: Textures this process loaded, by name, sRGB flag and their source files' (path, size, mtime).
_LOADED: dict[tuple, sg.Texture2D] = {}


def _mipmapped(name: str, image, sources=(), srgb=False):
    """A trilinear sampler (its own lookup counter) of the mipmapped texture of ``image()``, which reads ``sources``.

    The texture (decoded levels) is cached on disk, keyed by the source files and the
    code that builds it, so a warm run neither decodes nor filters the large maps again;
    a process keeps the textures it loaded, so the frames of a sequence on one Dask
    worker load each once.
    """
    key = (name, srgb, tuple((os.fspath(p), os.stat(p).st_size, os.stat(p).st_mtime_ns) for p in sources))
    if key not in _LOADED:
        storage = cached_arrays(f"earth-{name}", lambda: sg.Texture2D(image(), mipmaps=True, srgb=srgb).storage(),
                                sources, code=(procedural, textures, mipmaps, formats), srgb=srgb)
        _LOADED[key] = sg.Texture2D.from_storage(storage)
    return sg.sampler2D(_LOADED[key], TRILINEAR)


def _resample_nearest(image: np.ndarray, height: int, width: int) -> np.ndarray:
    rows = np.arange(height) * image.shape[0] // height
    cols = np.arange(width) * image.shape[1] // width
    return image[rows][:, cols]


def _relief() -> np.ndarray:
    """Land elevation estimated from ETOPO1's colours, flat over water (see procedural)."""
    rgb = read_image(data.topography())
    return procedural.relief_from_hypsometric(rgb, _resample_nearest(data.ocean_mask("5min"), *rgb.shape[:2]))


def load_samplers(scene: EarthScene) -> dict:
    """The samplers the scene's effects use, and nothing else."""
    fx = set(scene.effects)
    samplers = {}
    if "day" in fx:
        samplers["day"] = _mipmapped("day", lambda: read_image(data.blue_marble()), [data.blue_marble()], srgb=True)
    if "night" in fx:
        lights = data.night_lights(scene.night_lights)
        samplers["night"] = _mipmapped("night", lambda: read_image(lights), [lights], srgb=True)
    if "specular" in fx:
        samplers["ocean"] = _mipmapped("ocean", lambda: data.ocean_mask("5min")[..., None],
                                       [data.ocean_mask_path("5min")])
    if "bump" in fx:
        samplers["relief"] = _mipmapped("relief", _relief, [data.topography(), data.ocean_mask_path("5min")])
    if "clouds" in fx:
        if scene.clouds_image:
            samplers["clouds"] = _mipmapped("clouds", lambda: read_image(scene.clouds_image)[..., :1],
                                            [scene.clouds_image])
        else:
            samplers["clouds"] = _mipmapped("clouds", procedural.cloud_cover)
    if "stars" in fx:
        samplers["environment"] = sg.samplerCube(sg.TextureCube(starfield_cube(), mipmaps=True), STARS)
    return samplers


def camera(scene: EarthScene, target=(0.0, 0.0, 0.0)) -> tuple[np.ndarray, np.ndarray]:
    """The scene's viewer, looking at ``target``: eye position (3,) and ``clip_from_world`` (4, 4)."""
    eye = scene.eye()
    clip_from_world = (transforms.clip_from_view(scene.fov, scene.width / scene.height, 0.1, 12.0)
                       @ transforms.view_from_world(eye, target))
    return eye, clip_from_world


def build_frame(scene: EarthScene, samplers: dict | None = None, view=None) -> Frame:
    """The draws of the scene: the surface, then (with ``atmosphere``) the halo shell.

    ``samplers`` (from :func:`load_samplers`) and ``view`` (an ``(eye, clip_from_world)``
    pair, default :func:`camera`) let several frames share textures, e.g. the six faces
    of a dynamic cube map.
    """
    scene.validate()
    samplers = load_samplers(scene) if samplers is None else samplers
    sphere = mesh.uv_sphere(1.0, scene.mesh_rings, scene.mesh_segments)
    eye, clip_from_world = camera(scene) if view is None else view
    uniforms = dict(samplers, model=np.eye(4, dtype=np.float32),
                    clip_from_world=clip_from_world.astype(np.float32), eye=eye,
                    sun_dir=scene.sun_direction(), bump_strength=np.float32(scene.bump_strength),
                    night_intensity=np.float32(scene.night_intensity), exposure=np.float32(scene.exposure),
                    cloud_offset=np.float32(scene.cloud_offset),
                    cloud_shadow_length=np.float32(scene.cloud_shadow_length))
    if "relief" in samplers:
        size = sg.textureSize(samplers["relief"], 0)
        uniforms["relief_texel"] = (1.0 / np.asarray(size, np.float32)).astype(np.float32)
    attributes = {"a_position": sphere.positions, "a_normal": sphere.normals,
                  "a_tangent": sphere.tangents, "a_uv": sphere.uvs}
    defines = tuple(f"EFFECT_{e.upper()}" for e in scene.effects)
    passes = []
    if "stars" in scene.effects:
        uniforms["world_from_clip"] = np.linalg.inv(clip_from_world).astype(np.float32)
        passes.append(Pass("stars", sg.Program(vertex=envmap_shader.skybox_vertex, fragment=envmap_shader.skybox_fragment),
                           "envmap", ("VERTEX_SKYBOX", "FRAGMENT_SKYBOX"), {"a_ndc": FULLSCREEN}, depth_test=False))
    passes += [Pass("surface", sg.Program(vertex=shader.vertex, fragment=shader.make_fragment(scene.effects)),
                   "earth", ("VERTEX", "FRAGMENT_SURFACE"), attributes, sphere.indices,
                   cull_face="back", effect_defines=defines)]
    if "atmosphere" in scene.effects:
        shell = {**attributes, "a_position": sphere.positions * np.float32(1.035)}
        passes.append(Pass("halo", sg.Program(vertex=shader.vertex, fragment=shader.halo_fragment),
                           "earth", ("VERTEX", "FRAGMENT_HALO"), shell, sphere.indices,
                           cull_face="front", blend="additive"))
    return with_shaders(Frame(scene.width, scene.height, uniforms, passes), scene.shaders)


def render(scene: EarthScene) -> np.ndarray:
    """Render the scene; returns the colour ``(height, width, 4)`` float32, row 0 at the bottom."""
    return render_frame(build_frame(scene), scene.stats)
