"""Random pipeline state, the same moderngl script on llvmpipe and on softgl.moderngl.

Every draw picks at random: the primitive mode (TRIANGLES, TRIANGLE_STRIP, TRIANGLE_FAN)
over an element array with primitive restarts, the provoking vertex, the front face and
culling, the depth test and function, the depth range, a viewport that may overhang the
framebuffer, the scissor box, the colour mask and (60 % of draws) glBlendFuncSeparate
factors, glBlendEquationSeparate equations and the blend colour. softgl.moderngl maps all
of it onto softgl.draw's keywords, so this is a differential test of the core state.

Agreement (measured over the seeds below):
- RGBA8 without blending: every pixel identical (coverage, fill rule, provoking vertex,
  facing, scissor, viewport, masks are exact on both).
- RGBA8 with blending: within 2/255, 99 % of pixels within 1/255 (75-100 % identical):
  llvmpipe blends unorm8 buffers in 8-bit fixed point, softgl in float32 and rounds once.
- RGBA32F: within 2e-6 (float32 blending, no rounding step on either).
- Depth (24-bit buffers): within 1e-3 everywhere and 2e-5 on 90 % of the pixels: llvmpipe
  evaluates float32 depth planes, whose error grows on the random slivers' steep slopes;
  softgl interpolates in float64.
"""
import numpy as np
import pytest

import softgl.moderngl as softgl_moderngl
from tests.moderngl import pipeline_scripts as scripts

W, H = 53, 41


def _run(gl, script, *args):
    import moderngl

    expected = script(moderngl, gl, *args)
    gl.enable_only(moderngl.NOTHING)
    return expected, script(softgl_moderngl, softgl_moderngl.create_standalone_context(), *args)


def _split(data: bytes, dtype):
    n = W * H * 4 * np.dtype(dtype).itemsize
    return (np.frombuffer(data[:n], dtype).reshape(H, W, 4).astype(np.float64),
            np.frombuffer(data[n:], np.float32).reshape(H, W))


@pytest.mark.parametrize("seed", range(18))
def test_random_state_rgba8_matches_llvmpipe(gl, seed):
    expected, got = _run(gl, scripts.state_scene, seed, "f1")
    (ca, da), (cb, db) = _split(expected, np.uint8), _split(got, np.uint8)
    diff = np.abs(ca - cb)
    if scripts.random_state(seed)["blend"] is None:
        assert diff.max() == 0, f"{np.count_nonzero(diff.any(-1))} pixels differ"
    else:
        assert diff.max() <= 2
        assert np.mean(diff.max(-1) <= 1) >= 0.99
    dd = np.abs(da - db)
    assert dd.max() <= 1e-3
    assert np.mean(dd <= 2e-5) >= 0.9


@pytest.mark.parametrize("seed", range(0, 18, 3))
def test_random_state_rgba32f_matches_llvmpipe(gl, seed):
    expected, got = _run(gl, scripts.state_scene, seed, "f4")
    (ca, _), (cb, _) = _split(expected, np.float32), _split(got, np.float32)
    np.testing.assert_allclose(cb, ca, rtol=0, atol=2e-6)


def test_instancing_with_vertex_and_instance_ids_matches_llvmpipe(gl):
    expected, got = _run(gl, scripts.instanced_attributeless)
    assert got == expected


@pytest.mark.parametrize("seed", range(3))
def test_interpolation_qualifiers_match_llvmpipe(gl, seed):
    """noperspective (window-linear), smooth (perspective-correct) and flat, compiled, under
    strong perspective and near-plane clipping: same coverage; flat exact; the others within
    2e-3 (1.6e-4 for 99 % of pixels), llvmpipe evaluating float32 planes. noperspective
    and smooth differ from each other by far more than that."""
    import warnings

    from softgl.compile import CompileFallbackWarning
    with warnings.catch_warnings():
        warnings.simplefilter("error", CompileFallbackWarning)
        expected, got = _run(gl, scripts.interpolation_qualifiers, seed)
    a, b = (np.frombuffer(x, np.float32).reshape(3, 40, 48, 4) for x in (expected, got))
    covered = a[..., 0] >= 0
    np.testing.assert_array_equal(covered, b[..., 0] >= 0)
    d = np.abs(a - b)[covered]
    assert d.max() <= 2e-3 and np.quantile(d, 0.99) <= 2e-4
    np.testing.assert_array_equal(a[2], b[2])
    assert np.abs(b[0] - b[1])[covered[0]].max() > 0.05


def _targets(data: bytes):
    n, out, o = 40 * 32, [], 0
    for dtype, k in ((np.uint8, 4), (np.float32, 4), (np.float16, 4), (np.float32, 1)):
        size = n * k * np.dtype(dtype).itemsize
        out.append(np.frombuffer(data[o:o + size], dtype).reshape(32, 40, k).astype(np.float64))
        o += size
    return out


@pytest.mark.parametrize("seed", range(4))
def test_multiple_render_targets_and_frag_depth_match_llvmpipe(gl, seed):
    """Three attachments of their own formats through layout(location) outputs and
    gl_FragData, with gl_FragDepth into a 24-bit depth buffer: the pixels both cover
    (>= 99.5 % of them; the rest are coverage ties of random slivers) are identical,
    depth included, but for RGBA16F: llvmpipe converts to float16 toward zero, softgl to
    nearest (GL allows both, §2.3.4.2), so within one float16 ulp there. A vec2 output's
    z and w are undefined in GL: only x, y compared."""
    expected, got = _run(gl, scripts.multiple_targets, seed)
    a, b = _targets(expected), _targets(got)
    same = (a[0] == b[0]).all(-1)
    assert same.mean() >= 0.995
    for k in (0, 1, 3):
        np.testing.assert_array_equal(a[k][same], b[k][same], err_msg=f"attachment {k}")
    np.testing.assert_allclose(b[2][same][:, :2], a[2][same][:, :2], rtol=2.0 ** -10, atol=2.0 ** -24)


def test_primitive_id_matches_llvmpipe(gl):
    """gl_PrimitiveID in the fragment stage, exact. Only without primitive restart and
    instancing: softgl counts each instance's primitives from 0, restarts not counted;
    llvmpipe's IDs there follow another count, not reproduced."""
    expected, got = _run(gl, scripts.primitive_ids)
    a, b = (np.frombuffer(x, np.uint8).reshape(40, 48, 4) for x in (expected, got))
    assert len(np.unique(a[..., 0])) > 5
    np.testing.assert_array_equal(a, b)


@pytest.mark.parametrize("seed", range(4))
@pytest.mark.parametrize("program_size", [True, False])
def test_points_match_llvmpipe(gl, seed, program_size):
    """POINTS of 1-12 pixels (gl_PointSize, or ctx.point_size for a shader that does not
    write it) near and across the viewport's edges: coverage identical on >= 99.8 % of
    the pixels (square edges through pixel centres of overlapping points may differ),
    gl_PointCoord within 7e-4 for 99 % of the pixels both cover and 1.5e-3 for 99 % of
    the components (llvmpipe interpolates in float32; the rest are pixels on the shared
    edge of two overlapping squares, which each side gives to another point)."""
    expected, got = _run(gl, scripts.random_points, seed, program_size)
    a, b = (np.frombuffer(x, np.float32).reshape(41, 53, 4) for x in (expected, got))
    assert np.mean((a[..., 0] >= 0) == (b[..., 0] >= 0)) >= 0.998
    both = (a[..., 0] >= 0) & (b[..., 0] >= 0)
    d = np.abs(a[..., :2] - b[..., :2])[both]
    assert np.quantile(d, 0.99) <= 7e-4
    assert np.mean(d <= 1.5e-3) >= 0.99


@pytest.mark.parametrize("seed", range(6))
def test_polygon_offset_matches_llvmpipe(gl, seed):
    """glPolygonOffset(factor in [-2, 2], units in [-40, 40]) on random tilted triangles into
    24-bit depth: same pixels, depth within 2e-4 on 99 % of them and 5e-3 everywhere (the
    slope term: float32 planes in llvmpipe, the snapped edge functions in softgl, which
    differ by ~1e-3 of it on steep slivers; r = 2^-23 on both)."""
    expected, got = _run(gl, scripts.polygon_offset, seed)
    a, b = (np.frombuffer(x, np.float32).reshape(40, 48) for x in (expected, got))
    np.testing.assert_array_equal(a < 1, b < 1)
    d = np.abs(a - b)
    assert d.max() <= 5e-3 and np.quantile(d[a < 1], 0.99) <= 2e-4


@pytest.mark.parametrize("seed", range(3))
def test_polygon_offset_units_are_exact(gl, seed):
    """Constant-depth triangles (no slope term): the units * r offset, identical."""
    expected, got = _run(gl, scripts.polygon_offset, seed, True)
    assert got == expected


@pytest.mark.parametrize("seed", range(6))
def test_depth_clamp_matches_llvmpipe(gl, seed):
    """depth_clamp_range (GL_DEPTH_CLAMP) on triangles crossing the near and far planes:
    >= 99.9 % of pixels identical in colour (no near/far clipping, the clamped depths
    deciding the test), depth within 1e-3 where they are (float32 planes in llvmpipe)."""
    expected, got = _run(gl, scripts.depth_clamp, seed)
    n = 48 * 40 * 4
    ca, cb = (np.frombuffer(x[:n], np.uint8).reshape(40, 48, 4) for x in (expected, got))
    da, db = (np.frombuffer(x[n:], np.float32).reshape(40, 48) for x in (expected, got))
    same = (ca == cb).all(-1)
    assert same.mean() >= 0.999
    assert np.abs(da - db)[same].max() <= 1e-3


@pytest.mark.parametrize("seed", range(8))
@pytest.mark.parametrize("mode", ["LINES", "LINE_STRIP", "LINE_LOOP"])
def test_lines_match_llvmpipe(gl, seed, mode):
    """Width-1 lines under perspective, crossing the near plane, ends on pixel centres and
    diamond corners: the diamond-exit rule's pixels identical on >= 99.8 % of the pixels
    (measured: 21 of 24 scenes exact, the others 1-2 pixels whose centre lies exactly on
    the long edge of a line's parallelogram), varyings within 2e-6 where both draw."""
    expected, got = _run(gl, scripts.random_lines, seed, mode)
    a, b = (np.frombuffer(x, np.float32).reshape(40, 52, 4) for x in (expected, got))
    ca, cb = a[..., 0] >= 0, b[..., 0] >= 0
    assert np.mean(ca == cb) >= 0.998 and np.count_nonzero(ca != cb) <= 3
    np.testing.assert_allclose(b[ca & cb], a[ca & cb], rtol=0, atol=2e-6)
