"""The same moderngl scripts on Mesa llvmpipe (real moderngl) and on softgl.moderngl."""
import functools

import numpy as np
import pytest

import softgl.moderngl as softgl_moderngl
from softgl.testing.llvmpipe_frame import psnr
from tests.moderngl import moderngl_scripts as scripts


def _both(gl, script):
    import moderngl

    expected = script(moderngl, gl)
    gl.enable_only(moderngl.NOTHING)
    return expected, script(softgl_moderngl, softgl_moderngl.create_standalone_context())


@pytest.mark.parametrize("script", [scripts.textured_quad, scripts.transform_feedback,
                                    scripts.state_round_trips, scripts.float_targets, scripts.clears])
def test_bytes_identical(gl, script):
    expected, got = _both(gl, script)
    assert got == expected


@pytest.mark.parametrize("script, width, height, components", [
    (scripts.depth_and_culling, 40, 32, 4), (scripts.instanced_quads, 48, 48, 4),
    (scripts.instanced_cubes, 64, 64, 3), (scripts.mipmapped_plane, 96, 64, 3),
    (scripts.skybox_reflection, 80, 64, 3), (scripts.render_to_texture, 37, 37, 4)])
def test_pixels_within_40db(gl, script, width, height, components):
    expected, got = _both(gl, script)
    assert len(got) == len(expected)
    n = width * height * components
    a, b = (np.frombuffer(x[:n], np.uint8).reshape(height, width, components) / 255.0 for x in (expected, got))
    assert psnr(a, b) >= 40.0
    assert np.abs(a - b).max() <= 4 / 255 + 1e-9
    if len(expected) > n:                           # the depth buffer, as float32
        da, db = (np.frombuffer(x[n:], np.float32) for x in (expected, got))
        assert np.abs(da - db).max() < 2e-5


def test_anisotropic_filtering_is_close(gl):
    """GL leaves the anisotropic footprint to the implementation (GL 4.6 §8.14.1): softgl's
    and llvmpipe's 8x filters agree at 27.5 dB, each about 25-28 dB from its own trilinear."""
    expected, got = _both(gl, functools.partial(scripts.mipmapped_plane, anisotropy=8.0))
    a, b = (np.frombuffer(x, np.uint8).reshape(64, 96, 3) / 255.0 for x in (expected, got))
    assert psnr(a, b) >= 26.0
