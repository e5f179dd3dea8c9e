"""Determinism: the same inputs give bit-identical images, run to run and with 1 or 2
numba threads (rasterize_numba processes each 64x64 tile serially in primitive order;
sampling is one independent lookup per prange iteration)."""
import hashlib
import os
import subprocess
import sys

import numpy as np
import pytest

import softgl as sg

from tests.helpers.hard_cases import F32, face_coded_cube

_SCRIPT = r"""
import hashlib, numba, numpy as np
from softgl.scene.render import build_scene
scene, render = build_scene("envmap", {"width": 48, "height": 40, "environment_size": 32})
color = np.ascontiguousarray(render(scene), np.float32)
print(numba.get_num_threads(), hashlib.sha256(color.tobytes()).hexdigest(), float(color.sum()))
"""


def _render_in_subprocess(threads: int):
    env = dict(os.environ, NUMBA_NUM_THREADS=str(threads))
    r = subprocess.run([sys.executable, "-c", _SCRIPT], capture_output=True, text=True,
                       env=env, timeout=300, cwd=os.path.dirname(os.path.dirname(os.path.dirname(__file__))))
    assert r.returncode == 0, r.stderr[-500:]
    n, digest, total = r.stdout.split()[-3:]
    return int(n), digest, float(total)


def test_envmap_render_bit_identical_with_1_and_2_threads():
    """The envmap scene (every effect) rendered in fresh processes with NUMBA_NUM_THREADS
    = 1, 2 and 2 again: identical SHA-256 of the float32 image, and not a blank image."""
    runs = [_render_in_subprocess(t) for t in (1, 2, 2)]
    assert [r[0] for r in runs] == [1, 2, 2]
    assert len({r[1] for r in runs}) == 1, runs
    assert runs[0][2] > 0


def _hash(a):
    return hashlib.sha256(np.ascontiguousarray(a).tobytes()).hexdigest()


def test_in_process_draw_and_sampling_repeat_bit_identically():
    """Overlapping translucent triangles (blend order matters) and a seamless cube lookup
    batch: repeated calls give the same bytes."""
    rng = np.random.default_rng(2)
    pos = np.concatenate([rng.uniform(-1.2, 1.2, (300, 2)), rng.uniform(-0.9, 0.9, (300, 1)),
                          np.ones((300, 1))], 1).astype(F32)
    color = rng.random((300, 4)).astype(F32)
    prog = sg.Program(vertex=lambda v, u: {"gl_Position": v.a_pos, "v_color": v.a_color},
                      fragment=lambda f, u: f.v_color)

    def once():
        fb = sg.Framebuffer(130, 70)                   # 3 x 2 tiles, partial edge tiles
        sg.draw(fb, prog, {"a_pos": pos, "a_color": color}, blend="alpha", depth_test=False)
        return _hash(fb.color)
    assert once() == once() == once()
    cube = sg.samplerCube(sg.TextureCube(face_coded_cube(), mipmaps=True),
                          sg.Sampler(min_filter="linear_mipmap_linear", max_anisotropy=4))
    d = rng.normal(size=(2000, 3)).astype(F32)
    g = (rng.normal(size=(2000, 3)) * 0.05).astype(F32)
    assert _hash(sg.textureGrad(cube, d, g, g[::-1])) == _hash(sg.textureGrad(cube, d, g, g[::-1]))
