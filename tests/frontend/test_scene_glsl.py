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


def test_render_a_toml_scene_with_the_users_glsl_file(tmp_path):
    from shaders_py import glsl_source
    from softgl.cli import main
    from softgl.io import read_image

    src = glsl_source("envmap").replace("fColor = vec4(mix(rgb, reflected, weight), 1.0);",
                                        "fColor = vec4(1.0, 0.0, 0.0, 1.0);")
    assert "vec4(1.0, 0.0, 0.0, 1.0)" in src
    (tmp_path / "red.glsl").write_text(src)
    (tmp_path / "red.toml").write_text(f'scene = "envmap"\nshaders = "{tmp_path / "red.glsl"}"\n')
    out = tmp_path / "red.png"
    assert main(["render", str(tmp_path / "red.toml"), "--size", "48x48", "-o", str(out), "--quiet"]) == 0
    img = read_image(str(out))
    assert (img[24, 24, :3] == [255, 0, 0]).all()         # the object, shaded by the user's file
