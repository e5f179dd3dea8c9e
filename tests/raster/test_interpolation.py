"""Varyings, gl_FragCoord, derivatives, flat, clipping (GL 4.6 §13.7, §14.6.1 eq. 14.9)."""
import numpy as np
import pytest

import softgl as sg
from softgl.scene.transforms import clip_from_view
from tests.helpers.raster import passthrough, render

W = H = 48
FOV = 60.0
MVP = clip_from_view(FOV, 1.0, 0.1, 10.0).astype(np.float32)


def _clip(eye):
    eye = np.asarray(eye, np.float32)
    return np.concatenate([eye, np.ones((len(eye), 1), np.float32)], 1) @ MVP.T


def _eye_rays():
    """Eye-space ray direction (H, W, 3) through every pixel centre."""
    y, x = np.mgrid[0:H, 0:W] + 0.5
    t = np.tan(np.radians(FOV) / 2)
    return np.stack([(2 * x / W - 1) * t, (2 * y / H - 1) * t, -np.ones_like(x)], -1)


def _eye_position_program():
    return passthrough(fs=lambda f, u: sg.vec4(f.v_eye, 1.0))


def test_perspective_correct_against_ray_plane_intersection(backend):
    """A slanted quad: the interpolated eye position is where the pixel's ray meets the plane."""
    eye = np.array([[-2, -1.5, -2], [2, -1.5, -5], [2, 1.5, -5], [-2, 1.5, -2]], np.float32)
    fb = render(_clip(eye), W, H, backend, indices=[[0, 1, 2], [0, 2, 3]],
                program=_eye_position_program(), attrs={"a_eye": eye})
    covered = fb.color[..., 3] == 1
    assert covered.sum() > 0.5 * W * H
    n = np.cross(eye[1] - eye[0], eye[3] - eye[0])
    d = _eye_rays()
    t = (eye[0] @ n) / (d @ n)
    expected = d * t[..., None]
    err = np.abs(fb.color[..., :3] - expected)[covered].max()
    # Vertices snap to 1/256 pixel, which moves the rasterized plane by up to ~1/512 pixel;
    # here one pixel spans < 0.25 eye units, so 1e-3 bounds the error. Screen-linear
    # (non-perspective) interpolation would be off by ~0.1.
    assert err < 1e-3
    # gl_FragCoord.w = 1 / w_clip = 1 / -z_eye for this projection.
    prog = passthrough(fs=lambda f, u: sg.vec4(f.gl_FragCoord[:, 3:4]))
    fb2 = render(_clip(eye), W, H, backend, indices=[[0, 1, 2], [0, 2, 3]], program=prog,
                 attrs={"a_eye": eye})
    np.testing.assert_allclose(fb2.color[..., 0][covered], 1 / -expected[..., 2][covered],
                               rtol=1e-4)


def test_near_plane_crossing_triangle_is_clipped_not_wrapped(backend):
    """One vertex behind the eye: only the part in front of the near plane is drawn."""
    eye = np.array([[-1, -1, -2], [1, -1, -2], [0, 2.0, 1.0]], np.float32)  # last: z > 0
    fb = render(_clip(eye), W, H, backend, program=_eye_position_program(),
                attrs={"a_eye": eye}, depth_test=False)
    covered = fb.color[..., 3] == 1
    # Expected: pixels whose ray meets the triangle in front of the near plane (z <= -0.1).
    n = np.cross(eye[1] - eye[0], eye[2] - eye[0])
    d = _eye_rays()
    t = (eye[0] @ n) / (d @ n)
    hit = d * t[..., None]
    inside = np.ones((H, W), bool)
    for i in range(3):
        a, b = eye[i], eye[(i + 1) % 3]
        inside &= np.cross(b - a, hit - a) @ n >= 0
    expected = inside & (t > 0) & (hit[..., 2] <= -0.1)
    assert covered.sum() > 100
    assert (covered != expected).sum() <= 0.02 * expected.sum()   # edge pixels only
    assert (fb.color[..., 2][covered] <= -0.1 + 1e-4).all()         # nothing from behind
    np.testing.assert_allclose(fb.color[..., :3][covered & expected],
                               hit[covered & expected], atol=2e-4)


def test_gl_fragcoord_xy_and_window_depth(backend):
    pos = np.array([[-1, -1, -0.5, 1], [3, -1, -0.5, 1], [-1, 3, -0.5, 1]], np.float32)
    prog = passthrough(fs=lambda f, u: f.gl_FragCoord)
    fb = render(pos, 8, 6, backend, program=prog)
    y, x = np.mgrid[0:6, 0:8] + 0.5
    np.testing.assert_array_equal(fb.color[..., 0], x)
    np.testing.assert_array_equal(fb.color[..., 1], y)
    np.testing.assert_allclose(fb.color[..., 2], 0.25)
    np.testing.assert_allclose(fb.depth, 0.25)


def test_derivatives_of_an_affine_function_are_exact(backend):
    """For w = 1, a varying affine in NDC is affine in window space: dFdx, dFdy constant."""
    pos = np.array([[-1, -1, 0, 1], [3, -1, 0, 1], [-1, 3, 0, 1]], np.float32)
    a, b, c = 0.75, -2.0, 0.5
    value = a * pos[:, :1] + b * pos[:, 1:2] + c
    seen = []

    def fs(f, u):
        seen.append(len(f.v_value))
        return sg.vec4(sg.dFdx(f.v_value), sg.dFdy(f.v_value), sg.dFdx(f.gl_FragCoord[:, :2]))

    fb = render(pos, 10, 8, backend, program=passthrough(fs=fs, compile=False), attrs={"a_value": value})
    np.testing.assert_allclose(fb.color[..., 0], a * 2 / 10, rtol=1e-5)
    np.testing.assert_allclose(fb.color[..., 1], b * 2 / 8, rtol=1e-5)
    np.testing.assert_array_equal(fb.color[..., 2:], np.broadcast_to([1.0, 0.0], (8, 10, 2)))
    assert seen == [4 * 5 * 4]                     # one call, whole quads


def test_helpers_make_whole_quads_on_a_thin_triangle(backend):
    """A triangle covering single pixels of quads still gets exact derivatives."""
    pos = np.array([[-1, -1, 0, 1], [1, -1, 0, 1], [1, -0.9, 0, 1]], np.float32)
    value = 3.0 * pos[:, :1]
    fs = lambda f, u: sg.vec4(sg.dFdx(f.v_value), sg.dFdy(f.v_value), 0.0, 1.0)  # noqa: E731
    fb = render(pos, 32, 32, backend, program=passthrough(fs=fs), attrs={"a_value": value})
    covered = fb.color[..., 3] == 1
    assert covered.any()
    np.testing.assert_allclose(fb.color[..., 0][covered], 3 * 2 / 32, rtol=1e-4)
    np.testing.assert_allclose(fb.color[..., 1][covered], 0, atol=1e-5)


def test_flat_varyings_come_from_the_provoking_vertex(backend):
    eye = np.array([[-1, -1, -2], [1, -1, -2], [0, 2.0, 1.0]], np.float32)  # clipped too
    ids = np.array([[10.0], [20.0], [30.0]], np.float32)
    prog = passthrough(flat=("v_id",), fs=lambda f, u: sg.vec4(f.v_id, f.v_id, f.v_id, 1.0))
    fb = render(_clip(eye), W, H, backend, program=prog, attrs={"a_id": ids})
    assert set(np.unique(fb.color[..., 0])) == {0.0, 30.0}
