"""setup.py and clip.py: the numba fast paths give the reference's outputs exactly."""
import numpy as np
import pytest

from softgl.numba_config import use_backend
from softgl.raster import clip, setup
from softgl.testing import assert_bits_equal


def _random_clip(rng, n):
    w = rng.choice([rng.uniform(0.2, 2.0), -0.5, 1e-30, 0.0], size=(n, 1), p=[0.85, 0.05, 0.05, 0.05])
    xyz = rng.uniform(-1.5, 1.5, (n, 3)) * np.abs(w)
    pos = np.concatenate([xyz, w], 1)
    pos[rng.random(n) < 0.03, 0] = np.nan
    half = rng.random(n) < 0.3                    # snap some to the half-pixel lattice
    pos[half, :2] = np.round(pos[half, :2] * 8) / 8
    return pos


def _random_window(rng, width, height):
    """A viewport that may overhang the framebuffer, a depth range (possibly reversed),
    a pixel rectangle inside both and a front face."""
    vx, vy = (int(v) for v in rng.integers(-10, 10, 2))
    vw, vh = (int(v) for v in rng.integers(1, 60, 2))
    x0, y0 = max(vx, 0) + int(rng.integers(0, 4)), max(vy, 0) + int(rng.integers(0, 4))
    rect = (x0, y0, min(vx + vw, width) - 1 - int(rng.integers(0, 4)),
            min(vy + vh, height) - 1 - int(rng.integers(0, 4)))
    return setup.Window((vx, vy, vw, vh), tuple(rng.uniform(0, 1, 2)), rect, bool(rng.random() < 0.5),
                        bool(rng.random() < 0.5))


@pytest.mark.parametrize("seed", range(8))
@pytest.mark.parametrize("cull", [None, "back", "front"])
def test_setup_numba_equals_reference(seed, cull):
    rng = np.random.default_rng(seed)
    pos = _random_clip(rng, 300)
    tris = rng.integers(0, 300, (500, 3)).astype(np.int64)
    prim = np.arange(500, dtype=np.int64)
    window = setup.Window.whole(37, 29) if seed < 2 else _random_window(rng, 37, 29)
    with use_backend("numba"):
        fast = setup.setup_triangles(pos, tris, prim, window, cull)
    ref = setup.setup_reference(pos, tris, prim, window, cull)
    for name in ("vert", "prim", "front", "edge", "bias", "area2", "zs", "inv_w", "bbox"):
        a, b = getattr(fast, name), getattr(ref, name)
        assert a.dtype == b.dtype and a.shape == b.shape, name
        assert_bits_equal(a, b, err_msg=name)


@pytest.mark.parametrize("seed", range(8))
def test_clip_classification_numba_equals_reference(seed):
    rng = np.random.default_rng(seed)
    pos = _random_clip(rng, 300) * rng.choice([1.0, 100.0, 1e20], size=(300, 1))
    pos[rng.random(300) < 0.1, 3] = np.inf
    tris = rng.integers(0, 300, (500, 3)).astype(np.int64)
    smooth = rng.random((300, 2)).astype(np.float32)
    with use_backend("numba"):
        fast = clip.clip_triangles(pos, smooth, tris, depth_clamp=seed % 2 == 1)
    with use_backend("numpy"):
        ref = clip.clip_triangles(pos, smooth, tris, depth_clamp=seed % 2 == 1)
    for name in ("position", "smooth", "tris", "prim"):
        assert_bits_equal(getattr(fast, name), getattr(ref, name), err_msg=name)


@pytest.mark.parametrize("seed", range(6))
@pytest.mark.parametrize("func", [1, 3, 4, 7])
def test_fused_visible_quads_equal_the_reference(seed, func):
    """rasterize_numba.visible_quads (fused depth pass + records, row spans) gives the same
    depth buffer and the same set of (quad, triangle, mask) records as the numpy reference."""
    from softgl.raster import rasterize_numba as rn
    from softgl.raster import rasterize as rr
    rng = np.random.default_rng(seed)
    n = 90
    w = rng.uniform(0.5, 2.0, (n, 1))
    pos = np.concatenate([rng.uniform(-1.3, 1.3, (n, 2)) * w, rng.uniform(-1, 1, (n, 1)) * w, w], 1)
    if seed % 2:
        pos[:, :2] = np.round(pos[:, :2] / w * 40) / 40 * w
    tris = np.arange(n).reshape(-1, 3)
    W, H = 150, 131
    with use_backend("numba"):
        tri = setup.setup_triangles(pos, tris, np.arange(len(tris)), setup.Window.whole(W, H), None)
    d0 = np.full((H, W), 0.7, np.float32)
    d1 = d0.copy()
    fast = rn.visible_quads(tri, d0, func, True)
    ref = rr.visible_quads(tri, d1, func, True)
    assert_bits_equal(d0, d1)

    def records(q):
        r = np.stack([q.qy, q.qx, q.tri, q.mask], 1)
        return r[np.lexsort(r.T[::-1])]
    assert_bits_equal(records(fast), records(ref))
