"""A mirror ball seen from infinity is GL's sphere map; a photograph of one converts back, with its sampling measured."""
import numpy as np
import pytest

import softgl as sg
from softgl import data
from softgl.envmap import (convert_file, cube_to_spheremap, spheremap_direction, spheremap_texel_solid_angle,
                           texels_in_ball_pixels)
from softgl.envmap.cube import texel_st
from softgl.io import read_image, write_image
from softgl.scene import environments, mirrorball_scene
from softgl.scene.frame import render_frame, with_glsl_shaders
from softgl.testing.llvmpipe_frame import psnr

SIZE = 96


def _ball(environment="sky", mipmaps=True, faces=None):
    scene = mirrorball_scene.MirrorballScene(width=SIZE, height=SIZE, environment=environment, mipmaps=mipmaps)
    return scene, mirrorball_scene.render(scene, faces)[..., :3]


def test_the_ball_is_the_sphere_map_point_by_point():
    faces = environments.load_cube("sky", 32)
    scene, ball = _ball(mipmaps=False, faces=faces)
    directions = spheremap_direction(texel_st(SIZE))
    inside = ~np.isnan(directions[..., 0])
    definition = np.zeros_like(ball)
    definition[inside] = sg.textureLod(sg.samplerCube(sg.TextureCube(faces), mirrorball_scene.BILINEAR),
                                       directions[inside], 0.0)[:, :3]
    assert psnr(ball, definition) >= 100.0
    assert scene.stats["lookups"]["environment"] == inside.sum()        # off the ball nothing is looked up
    assert (ball[~inside] == 0).all()


@pytest.mark.skipif(data.panorama("mars") is None, reason="Debian's stellarium-data is not installed")
def test_the_filtered_ball_of_mars_matches_cube_to_spheremap_to_50_db():
    faces = environments.load_cube("mars", 128)
    _, ball = _ball("mars", faces=faces)
    assert psnr(ball, cube_to_spheremap(faces, SIZE, max_anisotropy=1.0)) >= 50.0


def test_every_ball_pixel_holds_the_same_solid_angle_but_the_rim():
    omega = spheremap_texel_solid_angle(64)
    assert omega.sum() == pytest.approx(4 * np.pi)
    np.testing.assert_allclose(omega[16:48, 16:48], 16 / 64 ** 2)
    ratio = texels_in_ball_pixels(64, "equirect", 32)
    equator = (np.pi / 32) * np.sin(np.pi / 32)                     # dphi (sin theta1 - sin theta0), above the equator
    assert ratio[16, 0] == pytest.approx(equator / (16 / 64 ** 2), rel=1e-6)           # the seam: +Z, the ball's centre
    assert ratio[16, 32] > ratio[16, 0]                                               # -Z: a rim sliver
    assert texels_in_ball_pixels(64, "cube", 8).shape == (6, 8, 8)
    with pytest.raises(ValueError, match="layout: unknown value"):
        texels_in_ball_pixels(64, "spheremap", 8)
    with pytest.raises(ValueError, match="ball_size: expected a positive integer"):
        texels_in_ball_pixels(0, "cube", 8)


def test_convert_from_mirrorball_writes_the_panorama_and_its_solid_angle_map(tmp_path):
    _, ball = _ball()
    write_image(tmp_path / "ball.exr", ball)
    written = convert_file(tmp_path / "ball.exr", tmp_path / "pano.exr", to="equirect", size=24, source="mirrorball")
    assert written == [str(tmp_path / "pano.exr"), str(tmp_path / "pano_solid_angle.exr")]
    pano, ratio = read_image(written[0]), read_image(written[1])
    assert pano.shape == (24, 48, 3) and ratio.shape == (24, 48, 1)
    np.testing.assert_allclose(ratio[..., 0], texels_in_ball_pixels(SIZE, "equirect", 24), rtol=1e-6)
    with pytest.raises(ValueError, match="--from mirrorball: expected --to equirect or cube"):
        convert_file(tmp_path / "ball.exr", tmp_path / "b.exr", to="spheremap", source="mirrorball")
    with pytest.raises(ValueError, match="--from equirect: .* is laid out as spheremap"):
        convert_file(tmp_path / "ball.exr", tmp_path / "c.exr", to="cube", source="equirect")
    with pytest.raises(ValueError, match="--from: unknown value"):
        convert_file(tmp_path / "ball.exr", tmp_path / "c.exr", to="cube", source="fisheye")


def test_the_glsl_twin_renders_the_python_ball():
    """The twin's LOD comes from dFdx (fine: per row of a quad, softgl's default), texture()'s from the
    quad (coarse); they agree where the reflected direction is nearly linear across a quad and part
    towards the rim, where it turns fastest."""
    scene = mirrorball_scene.MirrorballScene(width=48, height=48, environment="sky", environment_size=32)
    python = render_frame(mirrorball_scene.build_frame(scene))
    glsl = render_frame(with_glsl_shaders(mirrorball_scene.build_frame(scene), compile=False))
    y, x = np.mgrid[:48, :48]
    inner = np.hypot(x + 0.5 - 24, y + 0.5 - 24) < 0.8 * 24
    assert psnr(python[inner], glsl[inner]) >= 65.0
    assert psnr(python, glsl) >= 40.0


def test_a_ball_image_must_be_square():
    with pytest.raises(ValueError, match="width, height: a mirror ball's image is square"):
        mirrorball_scene.MirrorballScene(width=64, height=32, environment="sky").validate()
