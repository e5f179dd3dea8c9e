"""textureLodOffset, textureGradOffset, textureProjLod, textureProjGrad, texelFetchOffset and
textureQueryLevels (GLSL 4.60 §8.9; offsets GL 4.6 §8.14.2) against llvmpipe, and both paths.

Measured through transform feedback (500 lookups per combination, 16x12 RGBA32F with its
mip chain): with offsets (1, -2), (-8, 7) and (3, 0), every wrap mode and filter, NEAREST
results match texel for texel, LINEAR within 1.8e-6 (llvmpipe adds offset / size to the
normalized coordinate in float32, softgl adds the offset to u = s * size as §8.14.2 writes
it). The projective functions match within 3.1e-6 (LINEAR; llvmpipe's projected coordinates
are not the correctly rounded float32 P.xy / P.q), texelFetchOffset and textureQueryLevels
exactly. The implicit-LOD forms (textureOffset,
textureProj) are tested in a draw in tests/raster/test_derivatives.py.
"""
import numpy as np
import pytest
from hypothesis import given, strategies as st

import softgl as sg
from softgl.enums import MAG_FILTERS, MIN_FILTERS, NEAREST, NEAREST_MIPMAP_NEAREST, WRAP_MODES
from softgl.testing import llvmpipe_texture as gl_oracle

_RNG = np.random.default_rng(21)
TEX = sg.Texture2D(_RNG.random((16, 12, 4)).astype(np.float32), mipmaps=True)
LEVELS = [TEX.level(d) for d in range(TEX.n_levels)]
OFFSETS = [(1, -2), (-8, 7), (3, 0)]
#: llvmpipe's projected coordinates differ from the float32 P.xy / P.q by an ulp or so
PROJ_TOL = 4e-6
N = 500


def _tolerance(smp):
    nearest = smp.min_filter in (NEAREST, NEAREST_MIPMAP_NEAREST) and smp.mag_filter == NEAREST
    return 0.0 if nearest else 1.8e-6


def _keep(smp, lod):
    """llvmpipe's mag/min threshold is 0 (see test_llvmpipe_texture): skip 0 < lambda <= 0.5 where §8.15 says 0.5."""
    return ~((lod > 0) & (lod <= 0.5)) if smp.mag_threshold else np.ones(len(lod), bool)


@pytest.mark.parametrize("offset", OFFSETS)
@pytest.mark.parametrize("min_filter", MIN_FILTERS)
def test_lod_offset_matches_llvmpipe(gl, offset, min_filter):
    P = _RNG.uniform(-1.5, 2.5, (N, 2)).astype(np.float32)
    lod = _RNG.uniform(-1, 5, N).astype(np.float32)
    call = f"textureLodOffset(tex, in_p, in_lod, ivec2({offset[0]}, {offset[1]}))"
    for wrap in WRAP_MODES:
        for mag in MAG_FILTERS:
            smp = sg.Sampler(min_filter=min_filter, mag_filter=mag, wrap_s=wrap, wrap_t=wrap,
                             border_color=(0.25, 0.5, 0.75, 1.0))
            ours = sg.textureLodOffset(sg.sampler2D(TEX, smp), P, lod[:, None], np.array(offset))
            theirs = gl_oracle.sample_2d(gl, LEVELS, smp, P, lod=lod, call=call)
            err = np.abs(ours - theirs).max(axis=1)[_keep(smp, lod)]
            assert err.max() <= _tolerance(smp), (hex(wrap), hex(mag), err.max())


def test_grad_offset_matches_llvmpipe(gl):
    smp = sg.Sampler(min_filter="linear_mipmap_linear", approximate_lod=True)
    P = _RNG.uniform(0, 1, (N, 2)).astype(np.float32)
    dx, dy = (_RNG.normal(0, 0.05, (N, 2)).astype(np.float32) for _ in "xy")
    ours = sg.textureGradOffset(sg.sampler2D(TEX, smp), P, dx, dy, np.array([-3, 2]))
    theirs = gl_oracle.sample_2d(gl, LEVELS, smp, P, dx=dx, dy=dy,
                                 call="textureGradOffset(tex, in_p, in_dx, in_dy, ivec2(-3, 2))")
    assert np.abs(ours - theirs).max() <= 2e-6


@pytest.mark.parametrize("components", [3, 4])
def test_projective_lookups_match_llvmpipe(gl, components):
    smp = sg.Sampler(min_filter="linear_mipmap_linear", approximate_lod=True)
    P = _RNG.uniform(-1, 2, (N, components)).astype(np.float32)
    P[:, -1] = _RNG.uniform(0.3, 3, N)
    lod = _RNG.uniform(-1, 4, N).astype(np.float32)
    s = sg.sampler2D(TEX, smp)
    theirs = gl_oracle.sample_2d(gl, LEVELS, smp, P, lod=lod, call="textureProjLod(tex, in_p, in_lod)")
    assert np.abs(sg.textureProjLod(s, P, lod[:, None]) - theirs).max() <= PROJ_TOL
    dx, dy = (_RNG.normal(0, 0.05, (N, 2)).astype(np.float32) for _ in "xy")
    pad = np.zeros((N, components - 2), np.float32)
    theirs = gl_oracle.sample_2d(gl, LEVELS, smp, P, dx=np.concatenate([dx, pad], 1),
                                 dy=np.concatenate([dy, pad], 1),
                                 call="textureProjGrad(tex, in_p, in_dx.xy, in_dy.xy)")
    assert np.abs(sg.textureProjGrad(s, P, dx, dy) - theirs).max() <= PROJ_TOL


def test_texel_fetch_offset_matches_llvmpipe(gl):
    smp = sg.Sampler(min_filter="nearest_mipmap_nearest")
    ij = _RNG.integers(-2, 18, (N, 2))
    for lod in range(3):
        ours = sg.texelFetchOffset(sg.sampler2D(TEX, smp), ij, lod, np.array([2, -1]))
        theirs = gl_oracle.sample_2d(gl, LEVELS, smp, ij.astype(np.float32), lod=np.float32(lod),
                                     call="texelFetchOffset(tex, ivec2(in_p), int(in_lod), ivec2(2, -1))")
        inside = ((ij + [2, -1] >= 0) & (ij + [2, -1] < TEX.sizes[lod])).all(axis=1)
        np.testing.assert_array_equal(ours[inside], theirs[inside])   # outside: undefined in GL
        np.testing.assert_array_equal(ours, sg.texelFetch(sg.sampler2D(TEX, smp), ij + [2, -1], lod))


@pytest.mark.parametrize("levels,state", [(1, dict(min_filter="linear")), (5, {}), (5, dict(base_level=1)),
                                          (5, dict(base_level=1, max_level=2)),
                                          (1, dict(min_filter="nearest"))])
def test_query_levels_matches_llvmpipe(gl, levels, state):
    smp = sg.Sampler(**state)
    chain = [np.zeros((16 >> d, 16 >> d, 4), np.float32) for d in range(levels)]
    theirs = gl_oracle.sample_2d(gl, chain, smp, np.zeros((1, 2), np.float32),
                                 call="vec4(textureQueryLevels(tex))")[0, 0]
    assert sg.textureQueryLevels(sg.sampler2D(sg.Texture2D(chain), smp)) == theirs
    cube = [np.zeros((6, 16 >> d, 16 >> d, 4), np.float32) for d in range(levels)]
    theirs = gl_oracle.sample_cube(gl, cube, smp, np.ones((1, 3), np.float32),
                                   call="vec4(textureQueryLevels(tex))")[0, 0]
    assert sg.textureQueryLevels(sg.samplerCube(sg.TextureCube(cube), smp)) == theirs


offsets = st.tuples(st.integers(-8, 7), st.integers(-8, 7))
states = st.builds(sg.Sampler, min_filter=st.sampled_from(MIN_FILTERS), mag_filter=st.sampled_from(MAG_FILTERS),
                   wrap_s=st.sampled_from(WRAP_MODES), wrap_t=st.sampled_from(WRAP_MODES),
                   border_color=st.just((0.1, 0.2, 0.3, 0.4)), max_anisotropy=st.sampled_from([1.0, 4.0]),
                   approximate_lod=st.booleans())


@given(smp=states, offset=offsets, seed=st.integers(0, 2**32 - 1), grad=st.booleans())
def test_offsets_are_the_same_on_both_paths(smp, offset, seed, grad):
    rng = np.random.default_rng(seed)
    s = sg.sampler2D(TEX, smp)
    P = rng.uniform(-2, 3, (64, 2)).astype(np.float32)
    if grad:
        dx, dy = (rng.normal(0, 10 ** rng.uniform(-3, 0), (64, 2)).astype(np.float32) for _ in "xy")
        call = lambda: sg.textureGradOffset(s, P, dx, dy, np.array(offset))  # noqa: E731
    else:
        lod = rng.uniform(-2, 6, (64, 1)).astype(np.float32)
        call = lambda: sg.textureLodOffset(s, P, lod, np.array(offset))  # noqa: E731
    fast = call()
    with sg.use_backend("numpy"):
        ref = call()
    np.testing.assert_array_equal(fast, ref)


def test_zero_offset_is_the_plain_lookup():
    s = sg.sampler2D(TEX, sg.Sampler(min_filter="linear_mipmap_linear"))
    P = _RNG.uniform(0, 1, (50, 2)).astype(np.float32)
    lod = _RNG.uniform(0, 3, (50, 1)).astype(np.float32)
    np.testing.assert_array_equal(sg.textureLodOffset(s, P, lod, np.array([0, 0])), sg.textureLod(s, P, lod))
    np.testing.assert_array_equal(sg.textureProjLod(s, np.concatenate([P, np.ones((50, 1), np.float32)], 1), lod),
                                  sg.textureLod(s, P, lod))


@pytest.mark.parametrize("call,error,words", [
    (lambda s, c: sg.textureLodOffset(s, np.zeros((1, 2), np.float32), 0.0, np.array([8, 0])), ValueError,
     ["offset", "-8, 7"]),
    (lambda s, c: sg.textureLodOffset(s, np.zeros((1, 2), np.float32), 0.0, np.array([0.5, 0])), TypeError,
     ["offset"]),
    (lambda s, c: sg.textureLodOffset(c, np.zeros((1, 3), np.float32), 0.0, np.array([1, 0])), TypeError,
     ["sampler2D"]),
    (lambda s, c: sg.texelFetchOffset(s, np.zeros((1, 2), int), 0, np.array([1, 2, 3])), ValueError, ["offset"]),
    (lambda s, c: sg.textureProjLod(s, np.zeros((1, 2), np.float32), 0.0), ValueError, ["P", "(..., 3)"]),
    (lambda s, c: sg.textureProjLod(c, np.zeros((1, 4), np.float32), 0.0), TypeError, ["sampler2D"]),
    (lambda s, c: sg.textureQueryLevels(TEX), TypeError, ["sampler"]),
])
def test_bad_input_is_named(call, error, words):
    cube = sg.samplerCube(sg.TextureCube(np.zeros((6, 2, 2, 4), np.float32)), sg.Sampler(min_filter="nearest"))
    with pytest.raises(error) as info:
        call(sg.sampler2D(TEX), cube)
    assert all(w in str(info.value) for w in words), info.value
