"""The orbit scene's default layout: the mirror ball is in frame and reflects the Earth.

A mirror ball shows the direction at angle a from the one back to the viewer at sin(a/2)
of its radius; the Earth, seen from the ball within its angular radius of the direction
to the Earth's centre, must reach the inner half of the ball.
"""
import numpy as np
import pytest

from softgl.scene import earth
from softgl.scene.orbit import OrbitScene


def _angle(a, b):
    return np.degrees(np.arccos(np.clip(a @ b / np.linalg.norm(a) / np.linalg.norm(b), -1, 1)))


@pytest.mark.parametrize("width, height", [(1024, 1024), (1024, 768)])
def test_the_ball_is_in_frame_and_clear_of_the_earth(width, height):
    scene = OrbitScene(width=width, height=height, effects=("day", "mirror"))
    centre = scene.ball_position().astype(np.float64)
    eye, clip_from_world = earth.camera(scene.earth(width, height), target=0.5 * centre)
    clip = clip_from_world @ np.append(centre, 1.0)
    ndc = clip[:2] / clip[3]
    ball = np.degrees(np.arcsin(scene.ball_radius / np.linalg.norm(centre - eye)))
    half_height = scene.earth(width, height).fov / 2
    margin = np.tan(np.radians(ball)) / np.tan(np.radians(half_height))      # the ball's radius in NDC
    assert np.all(np.abs(ndc) + margin * np.array([height / width, 1.0]) < 1.0), ndc
    earth_disc = np.degrees(np.arcsin(1.0 / np.linalg.norm(eye)))
    assert _angle(-eye, centre - eye) > earth_disc + ball                   # not hidden by the Earth
    assert np.linalg.norm(centre) - scene.ball_radius > 1.035               # outside the atmosphere shell


def test_the_earth_reaches_the_inner_half_of_the_reflection():
    scene = OrbitScene()
    centre = scene.ball_position().astype(np.float64)
    eye = scene.earth(scene.width, scene.height).eye()
    back_to_viewer = _angle(eye - centre, -centre)
    earth_radius = np.degrees(np.arcsin(1.0 / np.linalg.norm(centre)))
    nearest = max(back_to_viewer - earth_radius, 0.0)
    assert np.sin(np.radians(nearest / 2)) < 0.5
