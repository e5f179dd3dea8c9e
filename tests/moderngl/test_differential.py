"""The same moderngl scripts on Mesa llvmpipe (real moderngl) and on softgl.moderngl."""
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
                                    scripts.state_round_trips])
def test_bytes_identical(gl, script):
    expected, got = _both(gl, script)
    assert got == expected


@pytest.mark.parametrize("script, size", [(scripts.depth_and_culling, (32, 40)),
                                          (scripts.instanced_quads, (48, 48)),
                                          (scripts.skybox_reflection, (64, 80))])
def test_pixels_within_40db(gl, script, size):
    expected, got = _both(gl, script)
    assert len(got) == len(expected)
    n = size[0] * size[1]
    a = np.frombuffer(expected[:n * 4 if script is not scripts.skybox_reflection else n * 3], np.uint8)
    b = np.frombuffer(got[:len(a)], np.uint8)
    assert psnr(a / 255.0, b / 255.0) >= 40.0
    assert np.abs(a.astype(int) - b).max() <= 8
