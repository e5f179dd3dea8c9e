"""Pipeline state in the core draw: blend state, colour mask and formats (numba vs numpy,
bit for bit), primitive assembly against GL's tables, whole draws with random state on
both backends, and bad state named in the error.

The same state is checked against llvmpipe in tests/moderngl/test_pipeline_state.py.
"""
import contextlib

import numba
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

import softgl as sg
from softgl.raster import blend, state
from softgl.raster.assembly import assemble

from tests.helpers.raster import assert_same_bits, passthrough, render

W, H = 37, 29


@numba.njit(cache=False)
def _write_all(bstate, bcolor, cmask, fmt, color, src):
    for f in range(len(src)):
        blend.write_pixel(bstate, bcolor, cmask, fmt, color, 0, f, src, f)


_SPECIAL = np.array([0.0, -0.0, 1.0, 0.5, 2.5, -1.0, np.nan, np.inf, -np.inf, 65519.0,
                     65520.0, 1e-6, 3e-8, 1 / 255, 0.5 / 255], np.float32)


@st.composite
def colour_writes(draw):
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    k = 64
    src = rng.uniform(-0.5, 1.5, (k, 4)).astype(np.float32)
    dst = rng.uniform(-0.5, 1.5, (k, 4)).astype(np.float32)
    for a in (src, dst):
        pick = rng.random((k, 4)) < 0.2
        a[pick] = rng.choice(_SPECIAL, pick.sum())
    on = draw(st.booleans())
    factors = [draw(st.sampled_from(list(state.BLEND_FACTORS))) for _ in range(4)]
    eqs = [draw(st.sampled_from(list(state.BLEND_EQUATIONS))) for _ in range(2)]
    bstate, bcolor = state.blend_state(factors if on else None, eqs,
                                       rng.choice(_SPECIAL, 4) if draw(st.booleans()) else rng.random(4))
    cmask = np.array([draw(st.booleans()) for _ in range(4)])
    fmt = draw(st.sampled_from([blend.FORMAT_RGBA32F, blend.FORMAT_RGBA16F, blend.FORMAT_RGBA8]))
    return bstate, bcolor, cmask, fmt, src, dst


@given(colour_writes())
def test_write_pixel_equals_write_array_bit_for_bit(case):
    bstate, bcolor, cmask, fmt, src, dst = case
    ref = blend.write_array(bstate, bcolor, cmask, fmt, src, dst.copy())
    color = dst.copy()[None]
    _write_all(bstate, bcolor, cmask, fmt, color, src)
    assert_same_bits(color[0], ref)


def test_float16_rounding_matches_numpy_on_every_binade():
    rng = np.random.default_rng(3)
    bits = rng.integers(0, 2**32, 200_000, dtype=np.uint64).astype(np.uint32)
    v = np.concatenate([bits.view(np.float32), _SPECIAL, -_SPECIAL])
    src = np.repeat(v[:, None], 4, axis=1)
    ones = np.ones(4, bool)
    off = np.zeros(7, np.int64)
    color = np.zeros((1, len(v), 4), np.float32)
    _write_all(off, np.zeros(4, np.float32), ones, blend.FORMAT_RGBA16F, color, src)
    with np.errstate(over="ignore"):
        assert_same_bits(color[0, :, 0], v.astype(np.float16).astype(np.float32))


def test_depth24_tests_and_stores_24_bit_depth(backend):
    """Two coplanar triangles whose window depths differ by a quarter of a 24-bit step (one
    float32 ulp there) are equal in a 24-bit buffer (depth_func "equal" passes) and not
    in a float one; a 24-bit buffer stores k / (2^24 - 1)."""
    top = 2 ** 24 - 1
    k = 2516582
    z = k / top                                  # window depth ~0.15, exactly on step k
    tri = np.array([[-1, -1, 2 * z - 1, 1], [3, -1, 2 * z - 1, 1], [-1, 3, 2 * z - 1, 1]], np.float64)
    near = tri.copy()
    near[:, 2] += 2 * 2.0 ** -26
    for fmt, passes in ((sg.DEPTH_COMPONENT24, True), (sg.DEPTH_COMPONENT32F, False)):
        fb = sg.Framebuffer(4, 4, depth_format=fmt)
        with sg.use_backend(backend):
            sg.draw(fb, passthrough(compile=False), {"a_pos": tri, "a_color": np.ones((3, 4))},
                    depth_func="always")
            stored = fb.depth.copy()
            sg.draw(fb, passthrough(compile=False), {"a_pos": near, "a_color": np.zeros((3, 4))},
                    depth_func="equal")
        assert (fb.color[..., 0] == 0).all() == passes
        assert (stored == np.float32(k / top)).all()


def test_rgba8_stores_round_half_even_of_255c():
    fb = sg.Framebuffer(4, 1, color_format=sg.RGBA8)
    fb.clear((0.5 / 255, 1.5 / 255, 2.0, -1.0))
    np.testing.assert_array_equal(fb.color[0, 0] * 255, np.float32([0, 2, 255, 0]))


# ----- primitive assembly (GL 4.6 §10.1.6-§10.1.8, Table 13.3) -----
@pytest.mark.parametrize("mode, provoking, expected", [
    (sg.TRIANGLES, sg.LAST_VERTEX_CONVENTION, [[0, 1, 2], [3, 4, 5]]),
    (sg.TRIANGLES, sg.FIRST_VERTEX_CONVENTION, [[1, 2, 0], [4, 5, 3]]),
    (sg.TRIANGLE_STRIP, sg.LAST_VERTEX_CONVENTION, [[0, 1, 2], [2, 1, 3], [2, 3, 4], [4, 3, 5]]),
    (sg.TRIANGLE_STRIP, sg.FIRST_VERTEX_CONVENTION, [[1, 2, 0], [3, 2, 1], [3, 4, 2], [5, 4, 3]]),
    (sg.TRIANGLE_FAN, sg.LAST_VERTEX_CONVENTION, [[0, 1, 2], [0, 2, 3], [0, 3, 4], [0, 4, 5]]),
    (sg.TRIANGLE_FAN, sg.FIRST_VERTEX_CONVENTION, [[2, 0, 1], [3, 0, 2], [4, 0, 3], [5, 0, 4]]),
])
def test_assembly_follows_gl_tables(mode, provoking, expected):
    """Column 2 is the provoking vertex (3i, i, i + 1 first; 3i + 2, i + 2, i + 2 last),
    and every triangle has the winding GL gives it (cyclic rotations of GL's order)."""
    np.testing.assert_array_equal(assemble(None, 6, mode, provoking), expected)


def test_line_segments_follow_gl():
    from softgl.raster.lines import segments
    r = 99
    idx = np.array([0, 1, 2, 3, 4, r, 5, 6, 7])
    np.testing.assert_array_equal(segments(idx, 8, sg.LINES, r), [[0, 1], [2, 3], [5, 6]])
    np.testing.assert_array_equal(segments(idx, 8, sg.LINE_STRIP, r),
                                  [[0, 1], [1, 2], [2, 3], [3, 4], [5, 6], [6, 7]])
    np.testing.assert_array_equal(segments(None, 3, sg.LINE_LOOP), [[0, 1], [1, 2], [2, 0]])


def test_primitive_restart_starts_new_strips():
    r = 0xFFFF
    tris = assemble(np.array([0, 1, 2, 3, r, r, 4, 5, 6, r, 7, 8]), 9, "triangle_strip", None, r)
    np.testing.assert_array_equal(tris, [[0, 1, 2], [2, 1, 3], [4, 5, 6]])
    fan = assemble(np.array([9, 0, 1, 2, 9, 3, 4, 5]), 9, sg.TRIANGLE_FAN, None, 9)
    np.testing.assert_array_equal(fan, [[0, 1, 2], [3, 4, 5]])


def test_instances_see_their_ids_and_per_instance_attributes(backend):
    seen = {}

    def vs(v, u):
        seen.update(vid=v.gl_VertexID.copy(), iid=v.gl_InstanceID.copy(), off=v.a_off.copy())
        return {"gl_Position": np.concatenate([v.a_pos[:, :2] * 0.2 + v.a_off, v.a_pos[:, 2:]], 1),
                "v_color": np.repeat(v.gl_InstanceID[:, None] / 4.0, 4, 1)}
    prog = sg.Program(vertex=vs, fragment=lambda f, u: f.v_color, compile=False)
    tri = np.array([[-1, -1, 0, 1], [1, -1, 0, 1], [-1, 1, 0, 1]], np.float32)
    offsets = np.array([[-0.5, -0.5], [0.5, 0.5]], np.float32)
    fb = sg.Framebuffer(W, H)
    with sg.use_backend(backend):
        sg.draw(fb, prog, {"a_pos": tri, "a_off": offsets}, instances=4, divisors={"a_off": 2},
                depth_test=False)
    np.testing.assert_array_equal(seen["vid"], np.tile([0, 1, 2], 4))
    np.testing.assert_array_equal(seen["iid"], np.repeat([0, 1, 2, 3], 3))
    np.testing.assert_array_equal(seen["off"], offsets[np.repeat([0, 0, 1, 1], 3)])
    assert fb.color[5, 6, 0] == 0.25 and fb.color[19, 25, 0] == 0.75   # the later instance on top


# ----- whole draws, both backends -----
@st.composite
def stateful_scenes(draw):
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    n = draw(st.integers(3, 30))
    w = rng.uniform(0.3, 2.0, (n, 1))
    pos = np.concatenate([rng.uniform(-1.3, 1.3, (n, 2)) * w, rng.uniform(-1.2, 1.2, (n, 1)) * w, w], 1)
    color = rng.uniform(-0.2, 1.2, (n, 4)).astype(np.float32)
    options = {"mode": draw(st.sampled_from([sg.TRIANGLES, sg.TRIANGLE_STRIP, sg.TRIANGLE_FAN, sg.POINTS,
                                             sg.LINES, sg.LINE_STRIP, sg.LINE_LOOP])),
               "point_size": float(rng.uniform(1, 9)),
               "polygon_offset": draw(st.sampled_from([None, (1.5, -3.0), (-1.0, 8.0)])),
               "depth_clamp": draw(st.booleans()),
               "front_face": draw(st.sampled_from(["ccw", "cw"])),
               "cull_face": draw(st.sampled_from([None, "back", "front"])),
               "depth_test": draw(st.booleans()),
               "depth_func": draw(st.sampled_from(["less", "greater", "always"])),
               "depth_range": tuple(rng.uniform(0, 1, 2)),
               "viewport": (int(rng.integers(-8, 8)), int(rng.integers(-8, 8)),
                            int(rng.integers(5, 50)), int(rng.integers(5, 40))),
               "scissor": draw(st.sampled_from([None, (3, 2, 20, 15)])),
               "color_mask": tuple(draw(st.booleans()) for _ in range(4)),
               "provoking_vertex": draw(st.sampled_from([sg.FIRST_VERTEX_CONVENTION,
                                                         sg.LAST_VERTEX_CONVENTION]))}
    if draw(st.booleans()):
        options["blend"] = [draw(st.sampled_from(list(state.BLEND_FACTORS))) for _ in range(4)]
        options["blend_equation"] = [draw(st.sampled_from(list(state.BLEND_EQUATIONS))) for _ in range(2)]
        options["blend_color"] = tuple(rng.random(4))
    fmt = (draw(st.sampled_from([sg.RGBA32F, sg.RGBA16F, sg.RGBA8])),
           draw(st.sampled_from([sg.DEPTH_COMPONENT32F, sg.DEPTH_COMPONENT24])))
    indices = None
    if draw(st.booleans()):
        indices = rng.integers(0, n + 1, 3 * n)
        options["restart_index"] = n
    return pos.astype(np.float32), color, indices, options, fmt, draw(st.booleans())


def _draw(pos, color, indices, options, fmt, flat, backend):
    fb = sg.Framebuffer(W, H, color_format=fmt[0], depth_format=fmt[1])
    fb.clear((0.25, 0.5, 0.75, 0.5), 0.6)
    with sg.use_backend(backend):
        sg.draw(fb, passthrough(flat=("v_color",) if flat else ()), {"a_pos": pos, "a_color": color},
                indices=indices, **options)
    return fb


@given(stateful_scenes())
def test_stateful_draws_agree_on_both_backends(scene):
    fast, ref = (_draw(*scene, backend) for backend in ("numba", "numpy"))
    assert_same_bits(fast.depth, ref.depth)
    np.testing.assert_allclose(fast.color, ref.color, rtol=1e-6, atol=1e-6)


def test_scissor_and_viewport_bound_the_pixels_written(backend):
    quad = np.array([[-1, -1, 0, 1], [1, -1, 0, 1], [-1, 1, 0, 1], [1, 1, 0, 1]], np.float32)
    fb = render(quad, W, H, backend, mode=sg.TRIANGLE_STRIP, viewport=(-4, 3, 20, 30),
                scissor=(2, 0, 30, 12))
    written = fb.color[..., 3] != 0
    expected = np.zeros((H, W), bool)
    expected[3:12, 2:16] = True
    np.testing.assert_array_equal(written, expected)


def test_colour_mask_and_min_max_equations(backend):
    quad = np.array([[-1, -1, 0, 1], [1, -1, 0, 1], [-1, 1, 0, 1], [1, 1, 0, 1]], np.float32)
    colour = np.tile(np.float32([0.2, 0.9, 0.5, 0.1]), (4, 1))
    fb = render(quad, 4, 4, backend, clear=((0.5, 0.5, 0.5, 0.5),), mode=sg.TRIANGLE_STRIP,
                attrs={"a_color": colour}, blend=(sg.ZERO, sg.ZERO), blend_equation=(sg.MIN, sg.MAX),
                color_mask=(True, True, False, True))
    np.testing.assert_array_equal(fb.color[2, 2], np.float32([0.2, 0.5, 0.5, 0.5]))


@pytest.mark.parametrize("options, match", [
    ({"mode": 0x000A}, "mode"), ({"mode": "quads"}, "mode"),
    ({"mode": sg.POINTS, "point_size": 0}, "point_size"),
    ({"blend": ("one", "two")}, "blend"), ({"blend": (1, 1, 1)}, "blend"),
    ({"blend": "alpha", "blend_equation": "plus"}, "blend_equation"),
    ({"blend_color": (1, 2)}, "blend_color"), ({"viewport": (0, 0, -1, 4)}, "viewport"),
    ({"viewport": (0, 0, 1.5, 4)}, "viewport"), ({"scissor": (0, 0, 4)}, "scissor"),
    ({"color_mask": (True, False)}, "color_mask"), ({"front_face": "left"}, "front_face"),
    ({"provoking_vertex": 3}, "provoking_vertex"), ({"instances": -1}, "instances"),
    ({"divisors": {"a_nope": 1}}, "divisors"), ({"depth_range": "near"}, "depth_range"),
    ({"polygon_offset": 1.0}, "polygon_offset"),
])
def test_bad_state_is_named(options, match):
    tri = np.array([[-1, -1, 0, 1], [1, -1, 0, 1], [-1, 1, 0, 1]], np.float32)
    with pytest.raises((ValueError, TypeError), match=match):
        render(tri, 4, 4, **options)
    with pytest.raises(ValueError, match="color_format"):
        sg.Framebuffer(4, 4, color_format="rgb565")


@pytest.mark.filterwarnings("error::softgl.compile.CompileFallbackWarning")
@pytest.mark.parametrize("compile", [False, "auto"])
def test_noperspective_is_linear_in_window_space(backend, compile):
    """A varying equal to each vertex's window (x, y) interpolates, noperspective, to the
    pixel centre itself (a linear function of window space), under strong perspective
    and with a vertex behind the near plane (clipped)."""
    pos = np.array([[-0.9, -0.8, 0.2, 0.4], [2.4, -0.3, 0.5, 3.0], [-0.2, 1.1, -1.6, 1.1]], np.float64)
    window = np.stack([(pos[:, 0] / pos[:, 3] + 1) * W / 2, (pos[:, 1] / pos[:, 3] + 1) * H / 2], 1)

    def vs(v, u):
        return {"gl_Position": v.a_pos, "v_win": v.a_win, "v_smooth": v.a_win}

    def fs(f, u):
        return sg.vec4(f.v_win, f.v_smooth)
    prog = sg.Program(vertex=vs, fragment=fs, noperspective=("v_win",), compile=compile)
    fb = sg.Framebuffer(W, H)
    fb.clear((-1, -1, -1, -1))
    with sg.use_backend(backend):
        sg.draw(fb, prog, {"a_pos": pos, "a_win": window.astype(np.float32)}, depth_test=False)
    ys, xs = np.nonzero(fb.color[..., 0] >= 0)
    assert len(xs) > 50
    centre = np.stack([xs + 0.5, ys + 0.5], 1)
    np.testing.assert_allclose(fb.color[ys, xs, :2], centre, atol=2e-4 * W)
    assert np.abs(fb.color[ys, xs, 2:] - centre).max() > 1.0          # smooth is not linear


def test_multiple_targets_and_frag_depth_on_both_backends(backend):
    """Program(outputs=2, writes_depth=True): output i goes to attachment i in its own
    format, None leaves an attachment unwritten, gl_FragDepth (clamped to [0, 1]) is what
    the depth test sees; the compiled path falls back with a warning naming the feature."""
    tri = np.array([[-1, -1, 0, 1], [3, -1, 0, 1], [-1, 3, 0, 1]], np.float32)

    def fs(f, u):
        f.gl_FragDepth = f.gl_FragCoord[:, 0] / 4.0 - 0.25        # -0.125 .. 0.625
        c = np.repeat(f.gl_FragCoord[:, :1], 4, axis=1) / 8
        return (c, None, 1.0 - c)
    prog = sg.Program(vertex=lambda v, u: {"gl_Position": v.a_pos}, fragment=fs, outputs=3,
                      writes_depth=True)
    fb = sg.Framebuffer(4, 2, color_format=(sg.RGBA8, sg.RGBA32F, sg.RGBA16F))
    fb.clear((0.5, 0.5, 0.5, 0.5), depth=0.3)
    from softgl.compile import CompileFallbackWarning
    with sg.use_backend(backend), pytest.warns(CompileFallbackWarning, match="3 colour outputs") \
            if backend == "numba" else contextlib.nullcontext():
        sg.draw(fb, prog, {"a_pos": tri}, depth_func="less")
    passed = np.array([True, True, False, False])                  # depth 0, 0.125 < 0.3
    x = np.arange(4) + 0.5
    np.testing.assert_array_equal(fb.colors[0][0, :, 0], np.where(passed, np.rint(x / 8 * 255), 128).astype(np.float32) / 255)
    assert (fb.colors[1] == 0.5).all()
    np.testing.assert_array_equal(fb.colors[2][0, :, 0], np.where(passed, np.float16(1 - x / 8), 0.5).astype(np.float32))
    np.testing.assert_array_equal(fb.depth[0], np.float32([0.0, 0.125, 0.3, 0.3]))
    with pytest.raises(ValueError, match="tuple of 3"):
        sg.draw(fb, sg.Program(vertex=prog.vertex, fragment=lambda f, u: f.gl_FragCoord, outputs=3,
                               compile=False), {"a_pos": tri}, depth_test=False)


@pytest.mark.filterwarnings("error::softgl.compile.CompileFallbackWarning")
def test_points_cover_their_square_and_give_point_coord(backend):
    """A 4-pixel point at a pixel corner covers the 4 x 4 pixels around it, gl_PointCoord
    (0, 0) at the top left; a point outside the view volume is dropped whole (compiled)."""
    pos = np.array([[0.0, 0.0, 0.0, 1.0], [0.999, 0.0, 0.0, 1.0], [0.0, 0.0, 1.5, 1.0]], np.float32)

    def vs(v, u):
        return {"gl_Position": v.a_pos, "gl_PointSize": np.full(3, 4.0)}
    prog = sg.Program(vertex=vs, fragment=lambda f, u: sg.vec4(f.gl_PointCoord, 0.0, 1.0))
    fb = sg.Framebuffer(16, 16)
    with sg.use_backend(backend):
        sg.draw(fb, prog, {"a_pos": pos}, mode=sg.POINTS, program_point_size=True)
    covered = fb.color[..., 3] == 1
    expected = np.zeros((16, 16), bool)
    expected[6:10, 6:10] = True                  # the point at x = 16 is cut by the framebuffer
    expected[6:10, 14:16] = True
    np.testing.assert_array_equal(covered, expected)
    s = (np.arange(6, 10) + 0.5 - 6) / 4
    np.testing.assert_allclose(fb.color[6, 6:10, 0], s, atol=1e-6)
    np.testing.assert_allclose(fb.color[6:10, 6, 1], 1 - s, atol=1e-6)     # t = 0 at the top


@given(st.integers(0, 2**32 - 1))
def test_line_corners_compiled_equal_their_python_twin(seed):
    """The diamond-exit decisions (lines._corners) compiled and run as plain Python agree,
    on random ends, half of them on pixel centres, edges and diamond corners."""
    from softgl.raster import lines
    rng = np.random.default_rng(seed)
    xw = rng.uniform(-3, 40, (64, 2)).astype(np.float32)
    yw = rng.uniform(-3, 30, (64, 2)).astype(np.float32)
    snap = rng.random((64, 2)) < 0.5
    xw[snap] = np.round(xw[snap] * 2) / 2
    yw[snap] = np.round(yw[snap] * 2) / 2
    out = []
    for compiled in (True, False):
        cx, cy, major = np.zeros((64, 4), np.int64), np.zeros((64, 4), np.int64), np.zeros(64, bool)
        if compiled:
            ok = lines._corners(xw, yw, cx, cy, major)
        else:                              # every helper as plain Python, then restored
            names = ("_iround", "_sign", "_start_end", "_moves")
            saved = {n: getattr(lines, n) for n in names}
            try:
                for n in names:
                    setattr(lines, n, saved[n].py_func)
                ok = lines._corners.py_func(xw, yw, cx, cy, major)
            finally:
                for n in names:
                    setattr(lines, n, saved[n])
        out.append((ok, cx, cy, major))
    assert out[0][0].sum() > 50
    for a, b in zip(*out):
        np.testing.assert_array_equal(a, b)
