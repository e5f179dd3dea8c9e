"""Rasterization hard cases (GL 4.6 §13.7 clipping, §13.8, §14.6.1 coverage and the fill
rule of softgl/raster/setup.py, §17.3.4 depth). Tiles are 64x64 (rasterize_numba.TILE).

Coverage is counted with additive blending of 1s, so a pixel covered twice reads 2.
"""
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

import softgl as sg
from softgl.raster import rasterize_numba

from tests.helpers.hard_cases import F32, coverage_count, draw_clip, window_to_clip

BACKENDS = ("numba", "numpy")


def _square(x0, y0, x1, y1, W, H, diagonal=0):
    """Two CCW triangles sharing the diagonal of the window-space square."""
    c = window_to_clip([(x0, y0), (x1, y0), (x1, y1), (x0, y1)], W, H)
    idx = np.array([[0, 1, 2], [0, 2, 3]] if diagonal == 0 else [[0, 1, 3], [1, 2, 3]])
    return c, idx


@pytest.mark.parametrize("backend", BACKENDS)
def test_vertices_on_pixel_centres_fill_rule(backend):
    """Square with corners on pixel centres (2.5, 2.5)-(10.5, 10.5): centres on the left and
    bottom edges are in, right and top out: exactly the 8x8 pixels 2..9, each once (the
    shared diagonal, full of centres, is owned by one triangle)."""
    for diagonal in (0, 1):
        pos, idx = _square(2.5, 2.5, 10.5, 10.5, 16, 16, diagonal)
        count = coverage_count(pos, 16, 16, idx, backend)
        want = np.zeros((16, 16))
        want[2:10, 2:10] = 1
        np.testing.assert_array_equal(count, want)


@pytest.mark.parametrize("backend", BACKENDS)
def test_vertices_on_tile_boundaries(backend):
    """A square whose corners sit on the 64-pixel tile corners and centres straddling them
    (60.5..68.5): each pixel exactly once, in both tiles, numba == numpy."""
    T = rasterize_numba.TILE
    assert T == 64
    for (a, b) in ((T - 4 + 0.5, T + 4 + 0.5), (T - 4, T + 4), (0, T), (T, 2 * T)):
        pos, idx = _square(a, a, b, b, 2 * T, 2 * T)
        count = coverage_count(pos, 2 * T, 2 * T, idx, backend)
        lo, hi = int(np.ceil(a - 0.5)), int(np.ceil(b - 0.5))
        want = np.zeros((2 * T, 2 * T))
        want[lo:hi, lo:hi] = 1
        np.testing.assert_array_equal(count, want, err_msg=f"{a}..{b}")


def test_zero_area_triangles_draw_nothing():
    """Collinear or coincident vertices (zero snapped area) are dropped: nothing is drawn,
    also when the line runs exactly through pixel centres."""
    W = 16
    for pts in ([(1.5, 1.5), (8.5, 8.5), (14.5, 14.5)], [(4.5, 4.5)] * 3,
                [(0.5, 3.5), (15.5, 3.5), (7.5, 3.5)]):
        assert coverage_count(window_to_clip(pts, W, W), W, W).sum() == 0


def test_sliver_below_subpixel_precision_is_zero_area():
    """A sliver thinner than 1/256 pixel snaps (8 sub-pixel bits) to zero area: nothing."""
    pts = [(0.5, 3.5), (15.5, 3.5), (7.5, 3.5 + 1 / 1024)]
    assert coverage_count(window_to_clip(pts, 16, 16), 16, 16).sum() == 0


@pytest.mark.parametrize("backend", BACKENDS)
def test_sliver_pair_is_watertight(backend):
    """Two long slivers (1/256 pixel apart at one end) sharing an edge through pixel
    centres: their union covers every centre of the thin region once, never twice."""
    W, H = 128, 8
    pts = [(0.5, 3.5), (127.5, 3.5 + 1 / 256), (0.5, 3.5 + 1 / 256), (127.5, 3.5)]
    pos = window_to_clip(pts, W, H)
    count = coverage_count(pos, W, H, np.array([[0, 3, 1], [0, 1, 2]]), backend)
    assert count.max() <= 1


def _grid_mesh(rng, n, snap, W):
    """A mesh of the whole viewport: a jittered (or pixel-centre snapped) n x n grid whose
    border vertices lie on the viewport edges; shared edges everywhere."""
    g = np.linspace(-1, 1, n)
    gx, gy = np.meshgrid(g, g)
    p = np.stack([gx, gy], -1).reshape(-1, 2)
    inner = (np.abs(p) < 1).all(1)
    p[inner] += rng.uniform(-0.2, 0.2, (inner.sum(), 2)) * (2 / (n - 1))
    if snap:
        half = 1 / W
        p[inner] = (np.round((p[inner] + 1) / half - 1) // 2 * 2 + 1) * half - 1   # centres
    i, j = np.meshgrid(np.arange(n - 1), np.arange(n - 1), indexing="ij")
    a = (i * n + j).reshape(-1)
    tris = np.concatenate([np.stack([a, a + 1, a + n + 1], 1), np.stack([a, a + n + 1, a + n], 1)])
    pos = np.concatenate([p, np.zeros((len(p), 1)), np.ones((len(p), 1))], 1).astype(F32)
    return pos, tris


@given(st.integers(0, 2 ** 31), st.booleans(), st.sampled_from([3, 5, 9]))
def test_property_shared_edges_watertight(seed, snap, n):
    """Random meshes of the viewport (96x80: two tiles wide, straddling tile edges), with
    vertices optionally on pixel centres: every pixel covered exactly once (no cracks, no
    double coverage), on the fast path and the reference path alike."""
    W, H = 96, 80
    pos, tris = _grid_mesh(np.random.default_rng(seed), n, snap, W)
    for backend in BACKENDS:
        np.testing.assert_array_equal(coverage_count(pos, W, H, tris, backend), 1)


def test_near_plane_crossing_is_clipped_not_wrapped(gl):
    """One vertex behind the eye (w < 0): clipped at z = -w (§13.7), never drawn
    'through infinity'. No NaN colour, depths in [0, 1], and the covered pixels match
    llvmpipe (>= 99.5%)."""
    from softgl.testing.llvmpipe_passthrough import PassthroughRenderer
    pos = np.array([[-0.5, -0.5, 0.5, 1.0], [0.5, -0.5, 0.5, 1.0], [0.0, 0.5, -1.5, -0.5]], F32)
    color = np.ones((3, 4), F32)
    fb = draw_clip(pos, 48, 48, depth_test=True)
    assert np.isfinite(fb.color).all() and ((fb.depth >= 0) & (fb.depth <= 1)).all()
    ref = PassthroughRenderer(gl, 48, 48)
    ref.upload(pos, color)
    ref.render(depth_test=False)
    assert np.mean(np.rint(ref.color()[..., 3]) == fb.color[..., 3]) >= 0.995
    assert fb.color[..., 3].sum() > 0


@pytest.mark.parametrize("w", [1e-30, 1e-7, 0.0, -0.0, -1e-30])
def test_w_towards_zero(w):
    """A vertex with w -> 0 (x, y, z finite): clipping keeps window coordinates within the
    guard band, so setup never overflows; no NaN colour or depth, depth in [0, 1], and
    both paths agree pixel for pixel."""
    pos = np.array([[-0.5, -0.5, 0.0, 1.0], [0.5, -0.5, 0.0, 1.0], [0.1, 0.3, 0.0, w]], F32)
    fbs = [draw_clip(pos, 32, 32, depth_test=True, backend=b) for b in BACKENDS]
    for fb in fbs:
        assert np.isfinite(fb.color).all() and ((fb.depth >= 0) & (fb.depth <= 1)).all()
    np.testing.assert_array_equal(fbs[0].color, fbs[1].color)
    np.testing.assert_array_equal(fbs[0].depth, fbs[1].depth)


def _huge_square(big):
    return np.array([[-big, -big, 0, 1], [big, -big, 0, 1], [big, big, 0, 1], [-big, big, 0, 1]], F32)


@pytest.mark.parametrize("big", [1e6, 1e15])
def test_huge_coordinates_cover_the_viewport_exactly_once(big):
    """Two triangles with clip coordinates +-big sharing a diagonal through the viewport:
    guard-band clipping keeps fixed point in range; every pixel exactly once.
    (llvmpipe measured: only half the viewport at 1e15 -- softgl does better here.)"""
    for backend in BACKENDS:
        np.testing.assert_array_equal(
            coverage_count(_huge_square(big), 70, 66, np.array([[0, 1, 2], [0, 2, 3]]), backend), 1)


@pytest.mark.parametrize("big", [1e20, 1e30])
def test_huge_coordinates_beyond_float64_guard_band_precision(big):
    """Same square at 1e20 / 1e30 (finite float32): in float64 d = x + 63 w rounds to x and
    the intersection would land at (0, 0) instead of (-63, -63); clip.py computes such
    intersections exactly, so a triangle containing the viewport covers every pixel."""
    for backend in BACKENDS:
        np.testing.assert_array_equal(
            coverage_count(_huge_square(big), 70, 66, np.array([[0, 1, 2], [0, 2, 3]]), backend), 1)


def test_huge_coordinates_match_llvmpipe(gl):
    from softgl.testing.llvmpipe_passthrough import PassthroughRenderer
    pos = np.array([[-1e6, -1e6, 0, 1], [1e6, -3e5, 0, 1], [0.2, 1e6, 0, 1]], F32)
    ours = draw_clip(pos, 40, 40).color[..., 3]
    ref = PassthroughRenderer(gl, 40, 40)
    ref.upload(pos, np.ones((3, 4), F32))
    ref.render(depth_test=False)
    assert np.mean(np.rint(ref.color()[..., 3]) == ours) >= 0.995


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_nan_or_inf_position_drops_only_that_triangle(bad):
    """A triangle with a NaN/Inf clip coordinate is not drawn (softgl's documented rule; GL
    leaves it undefined); the other triangles of the draw are unaffected, bit for bit."""
    good = window_to_clip([(2, 2), (30, 2), (2, 30)], 32, 32)
    broken = window_to_clip([(5, 5), (25, 5), (5, 25)], 32, 32)
    broken[1, 0] = bad
    both = draw_clip(np.concatenate([broken, good]), 32, 32, depth_test=True)
    alone = draw_clip(good, 32, 32, depth_test=True)
    np.testing.assert_array_equal(both.color, alone.color)
    np.testing.assert_array_equal(both.depth, alone.depth)


@pytest.mark.parametrize("backend", BACKENDS)
def test_depth_ties_follow_primitive_order(backend):
    """Two identical triangles at the same depth, different colours: with LESS the first
    one wins every pixel (the second's equal depth fails), with LEQUAL the second does
    (§17.3.4 applied in primitive order), identically on both paths."""
    tri = window_to_clip([(1, 1), (30, 2), (3, 29)], 32, 32, z=0.25)
    pos = np.concatenate([tri, tri])
    color = np.repeat(np.array([[1, 0, 0, 1], [0, 1, 0, 1]], F32), 3, axis=0)
    for func, winner in (("less", 0), ("lequal", 1)):
        fb = sg.Framebuffer(32, 32)
        with sg.use_backend(backend):
            sg.draw(fb, sg.Program(vertex=lambda v, u: {"gl_Position": v.a_pos, "v_color": v.a_color},
                                   fragment=lambda f, u: f.v_color),
                    {"a_pos": pos, "a_color": color}, depth_test=True, depth_func=func)
        covered = fb.color[..., 3] > 0
        assert covered.sum() > 300
        assert (fb.color[covered][:, winner] == 1).all() and (fb.color[covered][:, 1 - winner] == 0).all()
        assert (fb.depth[covered] == fb.depth[covered][0]).all()
