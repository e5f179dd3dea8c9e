"""The shipped scenes' GLSL twins, run through the front end, render what the Python shaders do."""
import warnings

import numpy as np
import pytest

from softgl.compile import CompileFallbackWarning
from softgl.scene import earth, envmap_scene
from softgl.scene.frame import render_frame, with_glsl_shaders
from softgl.testing.llvmpipe_frame import psnr


def eager(frame):
    for p in frame.passes:
        p.program.compile = False
    return frame


@pytest.mark.parametrize("module, scene, min_psnr", [
    (envmap_scene, envmap_scene.EnvmapScene(width=64, height=64, environment_size=64), 120.0),
    (earth, earth.EarthScene(width=64, height=64), 80.0),
], ids=["envmap", "earth"])
def test_glsl_twin_renders_the_python_image(module, scene, min_psnr):
    python = render_frame(eager(module.build_frame(scene)))
    glsl = render_frame(with_glsl_shaders(module.build_frame(scene), compile=False))
    assert np.isfinite(glsl).all()
    assert psnr(python, glsl) >= min_psnr
    with warnings.catch_warnings():            # and through the compiler, with no fallback
        warnings.simplefilter("error", CompileFallbackWarning)
        compiled = render_frame(with_glsl_shaders(module.build_frame(scene), compile=True))
    assert psnr(python, compiled) >= min_psnr


def test_glsl_envmap_on_softgl_matches_llvmpipe_running_the_same_source(gl):
    from softgl.testing.llvmpipe_frame import LlvmpipeFrame

    scene = envmap_scene.EnvmapScene(width=96, height=96, environment_size=64)
    frame = with_glsl_shaders(envmap_scene.build_frame(scene), compile=False)
    assert psnr(LlvmpipeFrame(frame).render(), render_frame(frame)) >= 40.0
