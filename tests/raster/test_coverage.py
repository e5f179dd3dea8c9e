"""Coverage: watertight shared edges (top-left rule), analytic area, degenerate input."""
import numpy as np
import pytest

import softgl as sg
from tests.helpers.raster import jittered_grid, passthrough, render


@pytest.mark.parametrize("seed", range(4))
def test_mesh_is_watertight(seed, backend):
    """Every pixel of a screen-covering mesh is hit exactly once (additive count)."""
    rng = np.random.default_rng(seed)
    pos, tris = jittered_grid(rng, 9, 7, w_range=(0.5, 2.0) if seed % 2 else (1.0, 1.0),
                              snap=(40, 30) if seed < 2 else None)
    fb = render(pos, 40, 30, backend, indices=tris, blend="additive", depth_test=False)
    count = fb.color[..., 3]
    assert count.min() == 1 and count.max() == 1


def test_adjacent_triangles_share_an_edge_through_pixel_centres(backend):
    """A square split along a diagonal through pixel centres, and along pixel-centre rows."""
    # Window (4.5, 4.5)-(12.5, 12.5) on a 16 x 16 target: every edge passes through centres.
    lo, hi = 2 * 4.5 / 16 - 1, 2 * 12.5 / 16 - 1
    pos = np.array([[lo, lo, 0, 1], [hi, lo, 0, 1], [hi, hi, 0, 1], [lo, hi, 0, 1]])
    fb = render(pos, 16, 16, backend, indices=[[0, 1, 2], [0, 2, 3]], blend="additive",
                depth_test=False)
    count = fb.color[..., 3]
    assert count.max() == 1
    # Fill rule (y up): centres on the left and bottom edges are in, those on the right
    # and top edges are out: x in 4..11, y in 4..11.
    expected = np.zeros((16, 16))
    expected[4:12, 4:12] = 1
    np.testing.assert_array_equal(count, expected)


def _area(p):
    (x0, y0), (x1, y1), (x2, y2) = p
    return abs((x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0)) / 2


def test_coverage_matches_analytic_area(backend):
    """|covered pixels - area| <= sqrt(2) * perimeter + 4 per triangle; the mean error ~ 0."""
    rng = np.random.default_rng(7)
    size = 64
    errors, areas = [], []
    for _ in range(40):
        win = rng.uniform(0, size, (3, 2))
        pos = np.concatenate([win * 2 / size - 1, np.zeros((3, 1)), np.ones((3, 1))], 1)
        fb = render(pos, size, size, backend, depth_test=False)
        covered = (fb.color[..., 3] > 0).sum()
        perimeter = sum(np.hypot(*(win[i] - win[i - 1])) for i in range(3))
        assert abs(covered - _area(win)) <= np.sqrt(2) * perimeter + 4
        errors.append(covered - _area(win))
        areas.append(_area(win))
    assert abs(np.sum(errors)) < 0.01 * np.sum(areas)


@pytest.mark.parametrize("pos", [
    [[0, 0, 0, 1], [0.5, 0.5, 0, 1], [1, 1, 0, 1]],           # collinear: zero area
    [[0.1, 0.1, 0, 1]] * 3,                                   # a point
    [[-1, -1, 0, 1], [1, 1, 0, 1], [-1, -0.999, 0, 1]],       # sliver
], ids=["collinear", "point", "sliver"])
def test_degenerate_triangles_draw_nothing_or_a_sliver(pos, backend):
    fb = render(pos, 32, 32, backend, blend="additive", depth_test=False)
    assert fb.color[..., 3].max() <= 1
    assert (fb.color[..., 3] > 0).sum() <= 32


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_nonfinite_positions_drop_the_triangle(bad, backend):
    pos = np.array([[-1, -1, 0, 1], [1, -1, 0, 1], [0, 1, 0, 1],
                    [-1, -1, 0, 1], [1, -1, 0, 1], [0, bad, 0, 1]], np.float32)
    fb = render(pos, 16, 16, backend, blend="additive", depth_test=False)
    ref = render(pos[:3], 16, 16, backend, blend="additive", depth_test=False)
    np.testing.assert_array_equal(fb.color, ref.color)
    assert np.isfinite(fb.color).all()


def test_odd_framebuffer_sizes_and_one_pixel(backend):
    pos = np.array([[-1, -1, 0, 1], [3, -1, 0, 1], [-1, 3, 0, 1]], np.float32)
    for w, h in [(1, 1), (1, 7), (13, 3)]:
        fb = render(pos, w, h, backend, blend="additive", depth_test=False)
        assert (fb.color[..., 3] == 1).all()


def test_triangles_outside_the_viewport_are_ignored(backend):
    pos = np.array([[2, 2, 0, 1], [3, 2, 0, 1], [2, 3, 0, 1]], np.float32)
    fb = render(pos, 8, 8, backend)
    assert (fb.color == 0).all()


def test_face_culling_and_front_facing(backend):
    ccw = np.array([[-1, -1, 0, 1], [1, -1, 0, 1], [-1, 1, 0, 1]], np.float32)
    cw = ccw[[0, 2, 1]] * [-1, -1, 1, 1]
    pos = np.concatenate([ccw, cw])
    prog = passthrough(fs=lambda f, u: np.where(f.gl_FrontFacing[:, None], 1.0, 2.0)
                       * np.ones((1, 4), np.float32))
    fb = render(pos, 8, 8, backend, program=prog, depth_test=False)
    assert set(np.unique(fb.color[..., 0])) == {1.0, 2.0}
    for cull, keep in [("back", 1.0), ("front", 2.0)]:
        fb = render(pos, 8, 8, backend, program=prog, depth_test=False, cull_face=cull)
        assert set(np.unique(fb.color[..., 0])) == {0.0, keep}
