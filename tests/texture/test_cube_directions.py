"""Cube-map direction hard cases (GL 4.6 §8.13, Table 8.19; tie rule of
softgl/texture/cube_faces.py, measured on llvmpipe: ties go Z over Y over X, the face
sign is the sign bit of the major component, denormals flush, a non-finite sc/|ma| reads
as 0 = the face centre).

Lookups use a face-coded cube (R = face, G = column, B = row), NEAREST, so each result
names the texel GL picked.
"""
import itertools
from types import SimpleNamespace

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

import softgl as sg
from softgl.testing import strategies as gs
from softgl.texture import cube_faces
from softgl.testing import assert_bits_equal

from tests.helpers.hard_cases import F32, face_coded_cube

NEAREST = sg.Sampler(min_filter="nearest", mag_filter="nearest", seamless=True)
LINEAR = sg.Sampler(min_filter="linear", mag_filter="linear", seamless=True)


def _lookup(dirs, smp=NEAREST, faces=None, backend="numba"):
    cube = sg.samplerCube(sg.TextureCube(face_coded_cube() if faces is None else faces), smp)
    with sg.use_backend(backend):
        return sg.textureLod(cube, np.asarray(dirs, F32), 0.0)


def _rule_face(d):
    """The documented rule, written independently: X only if strictly largest, else Y if
    |y| > |z|, else Z; minus face if the major component's sign bit is set."""
    a = np.abs(d)
    axis = 0 if (a[0] > a[1] and a[0] > a[2]) else (1 if a[1] > a[2] else 2)
    return 2 * axis + int(np.signbit(d[axis]))


def _tie_directions():
    out = []
    for sx, sy, sz in itertools.product((1.0, -1.0), repeat=3):
        out += [(sx, sy, sz)]                                  # |x| = |y| = |z|
        out += [(sx, sy, 0.0), (sx, sy, 0.5 * sz)]             # |x| = |y|
        out += [(sx, 0.0, sz), (sx, 0.5 * sy, sz)]             # |x| = |z|
        out += [(0.0, sy, sz), (0.5 * sx, sy, sz)]             # |y| = |z|
    return np.array(sorted(set(out)), F32)


def test_exact_ties_all_sign_combinations_follow_the_rule():
    """Every two- and three-way tie with every sign combination: the documented face."""
    dirs = _tie_directions()
    out = _lookup(dirs)
    assert out[:, 0].astype(int).tolist() == [_rule_face(d) for d in dirs]
    for backend in ("numba", "numpy"):
        assert_bits_equal(_lookup(dirs, backend=backend), out)


def test_exact_ties_match_llvmpipe(gl):
    """The same directions on llvmpipe (seamless and not): identical texels."""
    from softgl.testing import llvmpipe_texture as gl_oracle
    dirs = _tie_directions()
    for seamless in (True, False):
        smp = sg.Sampler(min_filter="nearest", mag_filter="nearest", wrap_s="clamp_to_edge",
                         wrap_t="clamp_to_edge", seamless=seamless)
        assert_bits_equal(_lookup(dirs, smp), gl_oracle.sample_cube(gl, [face_coded_cube()], smp,
                                                                    dirs, lod=0.0))


def test_face_edges_one_ulp_either_side():
    """(1, 1 - ulp, z) is on +X, (1 - ulp, 1, z) on +Y; the exact tie (1, 1, z) on +Y."""
    below = np.nextafter(F32(1), F32(0))
    dirs = np.array([[1, below, 0.3], [below, 1, 0.3], [1, 1, 0.3], [1, 1, below],
                     [below, 1, 1], [1, below, 1]], F32)
    assert _lookup(dirs)[:, 0].astype(int).tolist() == [0, 2, 2, 2, 4, 4]


def test_face_edge_texel_is_the_last_column_not_past_it():
    """On an edge sc/|ma| = +-1 exactly, s = 1 -> u = S: NEAREST clamps to column S - 1
    (seamless: CLAMP_TO_EDGE within the face)."""
    out = _lookup(np.array([[1, 1, 0.3], [-1, 1, 0.3]], F32))
    assert out[0, 1] == 3 and out[1, 1] == 0      # +Y face: sc = +rx -> s = 1 and 0


def test_corners_all_eight_go_to_a_z_face_corner_texel():
    """|x| = |y| = |z|: a Z face (sign of z), and a corner texel of it (s, t in {0, 1})."""
    dirs = np.array(list(itertools.product((1.0, -1.0), repeat=3)), F32)
    out = _lookup(dirs)
    assert out[:, 0].astype(int).tolist() == [4 if d[2] > 0 else 5 for d in dirs]
    assert set(out[:, 1].tolist()) <= {0.0, 3.0} and set(out[:, 2].tolist()) <= {0.0, 3.0}


def test_zero_vector_and_signed_zeros():
    """(0,0,0) -> +Z centre; a -0.0 z selects -Z (sign bit); -0.0 x or y alone -> +Z."""
    dirs = np.array([[0, 0, 0], [0, 0, -0.0], [-0.0, -0.0, -0.0], [-0.0, 0, 0], [0, -0.0, 0]], F32)
    face, s, t = cube_faces.face_coordinates(dirs)
    assert face.tolist() == [4, 5, 5, 4, 4]
    assert (s == 0.5).all() and (t == 0.5).all()
    out = _lookup(dirs)
    assert out[:, 0].astype(int).tolist() == [4, 5, 5, 4, 4] and (out[:, 1:3] == 2).all()


def test_zero_and_signed_zero_match_llvmpipe(gl):
    from softgl.testing import llvmpipe_texture as gl_oracle
    dirs = np.array([[0, 0, 0], [0, 0, -0.0], [-0.0, -0.0, -0.0], [-0.0, 0, 0], [1e-40, 0, 0],
                     [0, 0, -1e-40]], F32)
    assert_bits_equal(_lookup(dirs), gl_oracle.sample_cube(gl, [face_coded_cube()], NEAREST,
                                                           dirs, lod=0.0))


def test_nan_components_read_a_real_texel_and_do_not_leak():
    """NaN components (GL undefined): softgl's documented rule reads the face centre; the
    result is a texel of the cube (never NaN), and the other lanes are unchanged.
    (llvmpipe picks other texels for NaN -- measured, not matched.)"""
    nan = np.nan
    bad = np.array([[nan, 0, 0], [0, nan, 0], [0, 0, nan], [nan, nan, nan], [1, nan, 0],
                    [nan, 1, 0.5], [np.inf, np.inf, 0], [np.inf, np.inf, np.inf]], F32)
    good = np.array([[0.3, -1, 0.2]], F32)
    out = _lookup(np.concatenate([bad, good]))
    assert np.isfinite(out).all()
    assert ((out[:, 1:3] >= 0) & (out[:, 1:3] <= 3) & (out[:, 1:3] == np.floor(out[:, 1:3]))).all()
    assert_bits_equal(out[-1:], _lookup(good))
    lin = _lookup(np.concatenate([bad, good]), LINEAR, faces=np.random.default_rng(0)
                  .random((6, 4, 4, 4)).astype(F32))
    assert np.isfinite(lin).all() and ((lin >= 0) & (lin <= 1)).all()


def test_direction_scale_invariance_up_to_1e38():
    """Only the direction matters: d * 1e38 and d * 1e-30 pick the texel d does. (llvmpipe
    measured: the face centre at 1e38, its 1/|ma| flushes to 0 -- softgl is exact.)"""
    d = np.array([[1, 1, 1], [-1, 0.75, -0.25], [0.3, -1, 0.2], [1, 0.999, 0.5]], F32)
    base = _lookup(d)
    assert_bits_equal(_lookup(d * F32(1e38)), base)
    assert_bits_equal(_lookup(d * F32(1e-30)), base)


def test_lecture_example_face_minus_x():
    """R = (-4, 3, -1): face -X, s = 0.375, t = 0.125 (Table 8.19; DESIGN.md's trap)."""
    face, s, t = cube_faces.face_coordinates(np.array([[-4, 3, -1]], F32))
    assert (int(face[0]), float(s[0]), float(t[0])) == (1, 0.375, 0.125)


def test_refract_zero_vector_as_direction_would_sample_plus_z_centre():
    """The zero vector refract returns on TIR, if used as a direction, reads the +Z face
    centre: a plausible colour, not an error -- so shaders must skip it (next test)."""
    t = sg.refract(np.array([[1, -0.01, 0]], F32), np.array([[0, 1, 0]], F32), 1.5)
    assert (t == 0).all()
    out = _lookup(t)
    assert out[0, 0] == 4 and (out[0, 1:3] == 2).all()


def _envmap_inputs(k, grazing=True):
    """k fragments (whole quads) on a sphere-like patch seen at grazing incidence."""
    rng = np.random.default_rng(3)
    normal = np.tile(np.array([0, 1, 0], F32), (k, 1))
    world = np.zeros((k, 3), F32)
    world[:, 0] = rng.uniform(-0.1, 0.1, k)
    world[:, 2] = rng.uniform(-0.1, 0.1, k)
    eye = np.array([-10.0, 0.05 if grazing else 10.0, 0.0], F32)
    return SimpleNamespace(v_normal=normal, v_world=world), eye


def test_envmap_shader_skips_lookups_for_tir_zero_vectors():
    """shaders_py/envmap.py: where refract gives 0 (TIR, here eta = 1/0.5 = 2 at grazing
    incidence), the refraction lookup is skipped (texture_where mask) and the reflection
    takes full weight: exactly one lookup per fragment, the reflected one."""
    from shaders_py import envmap
    k = 16
    f, eye = _envmap_inputs(k)
    env = sg.samplerCube(sg.TextureCube(face_coded_cube()), LINEAR)
    u = SimpleNamespace(environment=env, eye=eye, ior=F32(0.5), ior_rgb=F32([0.5, 0.5, 0.5]),
                        reflectivity=F32(0.2), schlick=False, fresnel_offset=F32(0.04),
                        fresnel_scale=F32(0.96), fresnel_power=F32(5.0))
    i = sg.normalize(f.v_world - eye)
    assert (sg.refract(i, f.v_normal, 2.0) == 0).all()        # premise: all TIR
    for effects in (("refract",), ("refract", "fresnel"), ("dispersion", "fresnel")):
        env.lookups = 0
        with sg.fragment_stage(k):
            out = envmap.make_object_fragment(effects)(f, u)
        assert env.lookups == k, effects
        assert np.isfinite(out).all()
        with sg.fragment_stage(k):
            refl = sg.texture(env, sg.reflect(i, sg.normalize(f.v_normal)))
        np.testing.assert_array_equal(out[:, :3], refl[:, :3])


# ---- properties ----

_FACES = np.random.default_rng(11).random((6, 5, 5, 4)).astype(F32)


@given(gs.directions())
def test_property_paths_agree_and_stay_in_hull(d):
    """Hard directions (ties, corners, -0.0, 1e-20..1e20 scales): numba and numpy paths
    agree bit for bit, LINEAR results lie within [min, max] of the cube's texels, and the
    face is the documented rule's."""
    dirs = d[None]
    fast = _lookup(dirs, LINEAR, _FACES, "numba")
    ref = _lookup(dirs, LINEAR, _FACES, "numpy")
    assert_bits_equal(fast, ref)
    assert (fast >= _FACES.min((0, 1, 2)) - 1e-6).all() and (fast <= _FACES.max((0, 1, 2)) + 1e-6).all()
    face, s, t = cube_faces.face_coordinates(dirs)
    assert int(face[0]) == _rule_face(cube_faces.flush_denormals(d))
    assert 0 <= s[0] <= 1 and 0 <= t[0] <= 1


@given(st.integers(0, 5), st.integers(0, 3), gs.floats32(-0.999, 0.999),
       st.sampled_from([1e-6, 1e-5, 1e-4]))
def test_property_seamless_continuity_across_face_edges(face, edge, along, eps):
    """Seamless LINEAR: two directions a hair either side of a face edge (on different
    faces) give lookups within 8 S eps of each other (continuity; a non-seamless lookup
    can jump by a whole texel difference)."""
    ma, sc, tc = cube_faces.MA_AXIS[face], cube_faces.SC_AXIS[face], cube_faces.TC_AXIS[face]
    sign = cube_faces.MA_SIGN[face]
    axis, other = (sc, tc) if edge < 2 else (tc, sc)
    side = 1.0 if edge % 2 else -1.0
    a = np.zeros(3, np.float64)
    a[ma], a[axis], a[other] = sign, side, along
    inside, outside = a.copy(), a.copy()
    inside[axis] = side * (1 - eps)             # still on `face`
    outside[ma] = sign * (1 - eps)              # now on the neighbour across the edge
    dirs = np.array([inside, outside], F32)
    f, _, _ = cube_faces.face_coordinates(dirs)
    assert f[0] == face and f[1] != face
    out = _lookup(dirs, LINEAR, _FACES)
    assert np.abs(out[0] - out[1]).max() <= 8 * 5 * eps + 1e-6
