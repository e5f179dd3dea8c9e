"""Environment-map parameterizations (cube, lat-long, sphere map) and conversions.

Direction <-> texture-coordinate maps with inverses, exact texel solid angles, cross
layouts, face-orientation conventions, a labelled debug environment, six cube-face
cameras, and conversions sampled through :mod:`softgl.texture` with mip/anisotropic
prefiltering. Read the module docstrings for the conventions.
"""
from .cameras import FaceCamera, camera_for_face, perspective_90, render_cube_map
from .convert import convert_file, read_envmap
from .cross import LAYOUTS, cross_to_faces, faces_to_cross
from .cube import FACE_NAMES, FACE_SUFFIXES, cube_coords, cube_direction, cube_texel_directions
from .debug import debug_cube
from .latlong import latlong_coords, latlong_direction
from .mirrorball import texels_in_ball_pixels
from .orientation import CONVENTIONS, faces_from_gl, faces_to_gl
from .plot import plot_solid_angles
from .resample import (cube_to_equirect, cube_to_spheremap, equirect_to_cube, equirect_to_spheremap,
                       spheremap_to_cube, spheremap_to_equirect)
from .solid_angle import (cube_texel_solid_angle, latlong_texel_solid_angle, solid_angle_ratio,
                          spheremap_texel_solid_angle)
from .spheremap import spheremap_coords, spheremap_direction

__all__ = [
    "FaceCamera", "camera_for_face", "perspective_90", "render_cube_map",
    "convert_file", "read_envmap", "LAYOUTS", "cross_to_faces", "faces_to_cross",
    "FACE_NAMES", "FACE_SUFFIXES", "cube_coords", "cube_direction", "cube_texel_directions",
    "debug_cube", "latlong_coords", "latlong_direction", "texels_in_ball_pixels", "CONVENTIONS", "faces_from_gl", "faces_to_gl",
    "plot_solid_angles",
    "cube_to_equirect", "cube_to_spheremap", "equirect_to_cube", "equirect_to_spheremap",
    "spheremap_to_cube", "spheremap_to_equirect",
    "cube_texel_solid_angle", "latlong_texel_solid_angle", "solid_angle_ratio",
    "spheremap_texel_solid_angle", "spheremap_coords", "spheremap_direction",
]
