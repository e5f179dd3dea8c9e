"""Depth test, depth write, blending, discard, early depth test (GL 4.6 §17.3)."""
import numpy as np
import pytest

import softgl as sg
from tests.helpers.raster import passthrough, render

# Two full-screen quads: first at window depth 0.25 colour 1, then depth 0.75 colour 2.
_QUAD = np.array([[-1, -1], [1, -1], [1, 1], [-1, 1]], np.float32)
POS = np.concatenate([np.c_[_QUAD, np.full(4, -0.5), np.ones(4)],
                      np.c_[_QUAD, np.full(4, 0.5), np.ones(4)]]).astype(np.float32)
IDX = np.array([[0, 1, 2], [0, 2, 3], [4, 5, 6], [4, 6, 7]])
COLOR = np.repeat(np.array([[1, 1, 1, 1], [2, 2, 2, 0.5]], np.float32), 4, 0)


@pytest.mark.parametrize("func, value, depth", [
    ("less", 1, 0.25), ("lequal", 1, 0.25), ("greater", 2, 0.75), ("gequal", 2, 0.75),
    ("always", 2, 0.75), ("never", 0, 1.0), ("notequal", 2, 0.75), ("equal", 0, 1.0),
    (sg.GREATER, 2, 0.75)])
def test_depth_funcs(func, value, depth, backend):
    fb = render(POS, 6, 4, backend, indices=IDX, attrs={"a_color": COLOR}, depth_func=func,
                clear=((0, 0, 0, 0), 1.0 if func not in ("greater", "gequal", sg.GREATER) else 0.0))
    if func in ("greater", "gequal", sg.GREATER):
        value, depth = 2, 0.75
    assert (fb.color[..., 0] == value).all()
    assert (fb.depth == np.float32(depth)).all()


def test_depth_write_off_and_depth_test_off(backend):
    fb = render(POS, 6, 4, backend, indices=IDX, attrs={"a_color": COLOR}, depth_write=False)
    assert (fb.depth == 1).all() and (fb.color[..., 0] == 2).all()   # both pass, last wins
    fb = render(POS, 6, 4, backend, indices=IDX, attrs={"a_color": COLOR}, depth_test=False)
    assert (fb.depth == 1).all() and (fb.color[..., 0] == 2).all()


def test_alpha_and_additive_blending(backend):
    fb = render(POS, 6, 4, backend, indices=IDX, attrs={"a_color": COLOR}, blend="alpha",
                depth_test=False, clear=((0.5, 0.5, 0.5, 0.5), 1.0))
    first = np.float32(1.0) * 1 + np.float32(0.5) * 0                  # a = 1 replaces
    expected = np.float32(2 * 0.5) + first * np.float32(0.5)
    np.testing.assert_allclose(fb.color[..., 0], expected)
    np.testing.assert_allclose(fb.color[..., 3], 0.5 * 0.5 + 1 * 0.5)
    fb = render(POS, 6, 4, backend, indices=IDX, attrs={"a_color": COLOR}, blend="additive",
                depth_test=True)
    np.testing.assert_allclose(fb.color[..., 0], 1.0)                 # far quad fails LESS


def test_discard_writes_neither_colour_nor_depth(backend):
    def fs(f, u):
        f.discard(f.gl_FragCoord[:, 0] < 3)
        return f.v_color
    fb = render(POS[:4], 6, 4, backend, indices=IDX[:2], attrs={"a_color": COLOR[:4]},
                program=passthrough(discard=True, fs=fs))
    assert (fb.color[:, :3] == 0).all() and (fb.depth[:, :3] == 1).all()
    assert (fb.color[:, 3:, 0] == 1).all() and (fb.depth[:, 3:] == 0.25).all()


def test_early_depth_test_shades_only_winning_quads(backend):
    """Hidden fragments are never shaded: the far quad drawn last costs no shader work."""
    shaded = []

    def fs(f, u):
        shaded.append(f.v_color[:, 0].copy())
        return f.v_color
    order = np.array([[4, 5, 6], [4, 6, 7], [0, 1, 2], [0, 2, 3]])  # far first, then near
    fb = render(POS, 8, 4, backend, indices=order, attrs={"a_color": COLOR},
                program=passthrough(fs=fs, compile=False))
    assert (fb.color[..., 0] == 1).all()
    assert len(shaded) == 1 and (shaded[0] == 1).all()
    # Helpers included, every shaded quad is whole; the diagonal's quads are shaded twice.
    assert len(shaded[0]) % 4 == 0 and 8 * 4 <= len(shaded[0]) <= 8 * 4 + 4 * 4


def test_thread_count_does_not_change_the_image():
    import numba
    from tests.helpers.raster import jittered_grid
    pos, tris = jittered_grid(np.random.default_rng(3), 30, 30, w_range=(0.5, 2))
    color = np.random.default_rng(4).random((len(pos), 4)).astype(np.float32)
    images = []
    for threads in (1, numba.config.NUMBA_NUM_THREADS):
        numba.set_num_threads(threads)
        fb = render(pos, 200, 150, indices=tris, attrs={"a_color": color}, blend="alpha")
        images.append((fb.color, fb.depth))
    numba.set_num_threads(numba.config.NUMBA_NUM_THREADS)
    np.testing.assert_array_equal(images[0][0], images[1][0])
    np.testing.assert_array_equal(images[0][1], images[1][1])
