"""The sphere map as the lecture defines it: a mirror ball seen from infinity, and back.

    python examples/mirror_ball.py [ENVIRONMENT]      # mars (default), moon, grossmugl, sky, FILE

Renders the ball (softgl render mirrorball), shows it equals GL's sphere-map
parameterization (PSNR), turns it back into a panorama (softgl convert --from
mirrorball) and measures the round trip by latitude and by angle from the direction
behind the ball, where the photograph's rim smears one direction round a circle.
Writes ball.png, ball_roundtrip.png, ball_roundtrip_error.png, ball_solid_angle.png.
"""
import sys

import numpy as np

import softgl as sg
from softgl.envmap import (cube_to_equirect, cube_to_spheremap, latlong_direction, spheremap_direction,
                           spheremap_to_equirect, texels_in_ball_pixels)
from softgl.envmap.cube import texel_st
from softgl.envmap.latlong import latlong_texel_uv
from softgl.io import write_image
from softgl.scene import environments, mirrorball_scene
from softgl.testing.llvmpipe_frame import psnr

SIZE, HEIGHT = 512, 256
scene = mirrorball_scene.MirrorballScene(width=SIZE, height=SIZE, environment=sys.argv[1] if len(sys.argv) > 1 else "mars")
for note in scene.notes:
    print("note:", note)
faces = environments.load_cube(scene.environment, 256)
ball = mirrorball_scene.render(scene, faces)[..., :3]
write_image("ball.png", ball)
print(f"ball.png: {scene.stats['lookups']['environment']} lookups for {SIZE}x{SIZE} pixels "
      f"({np.pi / 4:.3f} of them on the ball)")

# 1. The ball is the sphere map: point by point (bilinear, level 0) and filtered (trilinear).
exact_scene = mirrorball_scene.MirrorballScene(width=SIZE, height=SIZE, environment=scene.environment, mipmaps=False)
point = mirrorball_scene.render(exact_scene, faces)[..., :3]
directions = spheremap_direction(texel_st(SIZE))
inside = ~np.isnan(directions[..., 0])
definition = np.zeros_like(point)
definition[inside] = sg.textureLod(sg.samplerCube(sg.TextureCube(faces), mirrorball_scene.BILINEAR),
                                   directions[inside], 0.0)[:, :3]
print(f"ball vs the sphere map's definition (bilinear, level 0): PSNR {psnr(point, definition):.1f} dB")
print(f"ball vs softgl.envmap.cube_to_spheremap (trilinear): "
      f"PSNR {psnr(ball, cube_to_spheremap(faces, SIZE, max_anisotropy=1.0)):.1f} dB")

# 2. Back to a panorama, measured against the environment's own.
back = spheremap_to_equirect(ball, HEIGHT)
reference = cube_to_equirect(faces, HEIGHT)
write_image("ball_roundtrip.png", back)
write_image("ball_roundtrip_error.png", np.clip(4 * np.abs(back - reference), 0, 1))
uv = latlong_texel_uv(HEIGHT)
latitude = np.degrees(np.pi * (uv[..., 1] - 0.5))
from_back = np.degrees(np.arccos(np.clip(-latlong_direction(uv)[..., 2], -1, 1)))   # angle from -Z
print("round trip environment -> ball -> environment, PSNR (dB):")
for lo in range(-90, 90, 30):
    band = (latitude >= lo) & (latitude < lo + 30)
    print(f"  latitude {lo:+4d}..{lo + 30:+4d}: {psnr(back[band], reference[band]):5.1f}")
for lo in range(0, 180, 30):
    band = (from_back >= lo) & (from_back < lo + 30)
    print(f"  {lo:3d}..{lo + 30:3d} degrees from behind the ball: {psnr(back[band], reference[band]):5.1f}")

# 3. How the ball samples: each panorama texel's solid angle in ball pixels (log scale, 1 = grey).
ratio = texels_in_ball_pixels(SIZE, "equirect", HEIGHT)
print(f"ball pixels per panorama texel: {ratio.min():.3f} (poles) .. {np.median(ratio):.2f} (median) .. "
      f"{ratio.max():.0f} (behind the ball, the rim's slivers)")
write_image("ball_solid_angle.png", np.clip(0.5 + np.log10(ratio) / 4, 0, 1)[..., None].repeat(3, axis=2))
