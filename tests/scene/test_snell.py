"""Snell's window: the disc's radius against the geometry, the lecture's 50-degree example, lookups, the GLSL twin."""
import numpy as np
import pytest

import softgl as sg
from softgl.scene import snell_scene
from softgl.scene.frame import render_frame, with_glsl_shaders
from softgl.testing.llvmpipe_frame import psnr


def _render(**options):
    options = {"width": 96, "height": 96, "environment": "sky", "environment_size": 32, **options}
    scene = snell_scene.SnellScene(**options)
    return scene, snell_scene.render(scene)


def test_the_critical_angle_of_water_is_48_6_degrees():
    assert snell_scene.SnellScene(environment="sky").critical_angle() == pytest.approx(48.6, abs=0.05)


@pytest.mark.parametrize("depth, fov", [(1.0, 120.0), (4.0, 120.0), (2.0, 110.0)])
def test_the_window_radius_in_the_image_is_the_geometry_s_within_a_pixel(depth, fov):
    # window alone: outside it the surface mirrors nothing (black), inside it the sky shows
    scene, color = _render(width=160, height=160, effects=("window",), depth=depth, fov=fov)
    sky = color[..., :3].max(axis=-1) > 0
    expected = scene.window_radius_pixels()
    assert np.sqrt(sky.sum() / np.pi) == pytest.approx(expected, abs=1.0)          # from its area
    row = sky[80]                                                                   # across the centre row
    assert row.sum() / 2 == pytest.approx(expected, abs=1.0)


def test_the_lecture_s_50_degree_example_reflects():
    """Water to air at 50 degrees: sin(theta2) = 1.333 * 0.766 = 1.021 > 1, refract returns exactly 0."""
    assert 1.333 * np.sin(np.radians(50.0)) == pytest.approx(1.021, abs=5e-4)
    incident = np.float32([[np.sin(np.radians(50.0)), np.cos(np.radians(50.0)), 0.0]])
    refracted = sg.refract(incident, np.float32([[0.0, -1.0, 0.0]]), np.float32(1.333))
    assert (refracted == 0).all()
    # In the image, the pixel whose ray leaves the camera at 50 degrees shows the reflected ray
    # alone: the same colour as a render with no window at all.
    scene, full = _render(width=160, height=160)
    _, mirror_only = _render(width=160, height=160, effects=("reflection",))
    focal = 80 / np.tan(np.radians(scene.fov / 2))
    x = int(80 + focal * np.tan(np.radians(50.0)))
    np.testing.assert_array_equal(full[80, x], mirror_only[80, x])
    assert not np.array_equal(full[80, 80], mirror_only[80, 80])            # the window's centre does differ


def test_the_sky_is_looked_up_only_inside_the_window():
    window, color = _render(effects=("window", "reflection", "fresnel"))
    inside = int((_render(effects=("window",))[1][..., :3].max(axis=-1) > 0).sum())
    assert window.stats["lookups"]["environment"] == inside
    mirror, _ = _render(effects=("reflection",))
    assert mirror.stats["lookups"]["environment"] == 0
    prism, _ = _render(effects=("window", "dispersion"))
    # one lookup per channel, each inside its own (slightly different) window
    assert 2.9 * inside < prism.stats["lookups"]["environment"] < 3.1 * inside


def test_fresnel_brightens_the_mirror_towards_the_rim():
    _, with_fresnel = _render(width=160, height=160, effects=("window", "reflection", "fresnel"))
    _, without = _render(width=160, height=160, effects=("window", "reflection"))
    scene = snell_scene.SnellScene(environment="sky")
    rim = int(80 + scene.window_radius_pixels() * 160 / 768) - 2
    change = np.abs(with_fresnel[80, 80:rim] - without[80, 80:rim])[:, :3].sum(axis=-1)
    assert change[-1] > 10 * change[0]


def test_bad_options_are_named():
    for options, message in [({"fov": 175.0}, "fov: expected"), ({"depth": 9.0}, "depth: expected"),
                             ({"ior": 0.9}, "ior, ior_rgb"), ({"effects": ("window", "waves")}, "unknown effect waves")]:
        with pytest.raises(ValueError, match=message):
            snell_scene.SnellScene(environment="sky", **options).validate()


def test_the_glsl_twin_renders_the_python_image():
    scene = snell_scene.SnellScene(width=48, height=48, environment="sky", environment_size=32,
                                   effects=("window", "reflection", "fresnel", "dispersion"))
    python = render_frame(snell_scene.build_frame(scene))
    glsl = render_frame(with_glsl_shaders(snell_scene.build_frame(scene), compile=False))
    assert psnr(python, glsl) >= 60.0


def test_snell_on_softgl_matches_llvmpipe(gl):
    from softgl.testing.llvmpipe_frame import LlvmpipeFrame

    scene = snell_scene.SnellScene(width=96, height=96, environment="sky", environment_size=64,
                                   effects=("window", "reflection", "fresnel", "dispersion"))
    frame = snell_scene.build_frame(scene)
    assert psnr(LlvmpipeFrame(frame).render(), render_frame(frame)) >= 40.0
