"""Differential tests against Mesa llvmpipe (real GLSL through moderngl/EGL).

Coverage: a mesh of triangles sharing edges, each triangle with its own vertices
coloured by its index, so every pixel says which triangle covered it; softgl and
llvmpipe must agree on that ownership map (fill rule, sub-pixel snapping, clipping).
The match rate is printed (pytest -s) and must be >= 99.9 %.
Interpolation: random varyings under strong perspective (w from 0.3 to 3) agree within
1e-3 absolute everywhere and 3e-4 for 99 % of the pixels both cover (values in [0, 1];
llvmpipe evaluates float32 attribute planes, softgl float64 barycentrics).
"""
import numpy as np
import pytest

from softgl.testing.llvmpipe_passthrough import PassthroughRenderer
from tests.helpers.raster import jittered_grid, render


def _ownership_scene(seed, size):
    rng = np.random.default_rng(seed)
    pos, tris = jittered_grid(rng, 12, 10, w_range=(0.5, 2.0), snap=size if seed % 2 else None)
    pos = pos[tris.reshape(-1)]                                # unshare vertices
    ident = np.repeat(np.arange(1, len(tris) + 1, dtype=np.float32), 3)
    color = np.stack([ident, ident, ident, np.ones_like(ident)], 1)
    return pos, color


@pytest.mark.parametrize("seed", range(4))
def test_coverage_matches_llvmpipe(gl, seed):
    size = (61, 47)
    pos, color = _ownership_scene(seed, size)
    ref = PassthroughRenderer(gl, *size)
    ref.upload(pos, color)
    ref.render(depth_test=False)
    theirs = np.rint(ref.color()[..., 0])
    ours = np.rint(render(pos, *size, attrs={"a_color": color}, depth_test=False).color[..., 0])
    rate = np.mean(theirs == ours)
    print(f"\nllvmpipe coverage match, seed {seed}: {100 * rate:.3f}% of {theirs.size} pixels")
    assert rate >= 0.999


def test_edges_through_pixel_centres_match_llvmpipe(gl):
    """Fill-rule ties everywhere: a fan of triangles whose vertices are all pixel centres."""
    size = (32, 32)
    rng = np.random.default_rng(11)
    centres = (rng.integers(0, 32, (60, 3, 2)) + 0.5) * 2 / 32 - 1
    pos = np.concatenate([centres.reshape(-1, 2), np.zeros((180, 1)), np.ones((180, 1))], 1)
    color = np.ones((180, 4), np.float32)
    for t in range(60):
        p = pos[3 * t:3 * t + 3].astype(np.float32)
        ref = PassthroughRenderer(gl, *size)
        ref.upload(p, color[:3])
        ref.render(depth_test=False)
        ours = render(p, *size, depth_test=False).color[..., 3]
        np.testing.assert_array_equal(ref.color()[..., 3], ours, err_msg=f"triangle {t}")


def test_interpolated_values_match_llvmpipe(gl):
    size = (64, 48)
    rng = np.random.default_rng(5)
    pos, tris = jittered_grid(rng, 6, 6, w_range=(0.3, 3.0))
    color = rng.random((len(pos), 4)).astype(np.float32)
    ref = PassthroughRenderer(gl, *size)
    ref.upload(pos, color, tris)
    ref.render()
    theirs = ref.color()
    ours = render(pos, *size, indices=tris, attrs={"a_color": color}).color
    both = (theirs[..., 3] > 0) & (ours[..., 3] > 0)
    assert both.mean() > 0.95
    err = np.abs(theirs - ours)[both]
    print(f"\nllvmpipe interpolation: max |diff| {err.max():.2e}, 99th percentile "
          f"{np.quantile(err, 0.99):.2e}")
    assert err.max() < 1e-3 and np.quantile(err, 0.99) < 3e-4
