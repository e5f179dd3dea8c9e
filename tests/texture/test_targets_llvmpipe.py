"""The further texture targets and functions against Mesa llvmpipe, on random inputs
(lookups through transform feedback, softgl.testing.llvmpipe_texture.sample_target).

Measured (these tests assert it): NEAREST lookups, texelFetch, textureSize, gather on 2D
textures and arrays, integer lookups and depth comparisons under NEAREST filters equal
llvmpipe's exactly; LINEAR blends (3D trilinear, arrays, filtered depth comparison,
cube gathers whose corner taps are means) are within LINEAR_TOL = 5e-7. textureGrad
with a mipmapped filter differs by llvmpipe's approximate LOD (< 0.05, as for 2D); with
Sampler(approximate_lod=True) it is within LINEAR_TOL on 3D textures and depth
comparisons too (cube maps 1e-6).
Known llvmpipe deviations kept out of the comparison, each tested against the spec in
test_targets_semantics.py: an integer texture with min filter NEAREST selects levels as
NEAREST_MIPMAP_NEAREST would on llvmpipe (GL reads the base level); an incomplete integer
texture reads (0, 0, 0, 0) from texelFetch and the bits of 1.0f as alpha on llvmpipe
(GL: (0, 0, 0, 1)); a gather on a non-seamless cube map clamps to the face edge on
llvmpipe whatever the wrap mode (GL wraps per face: REPEAT differs on 15 % of random
lookups), so the cube gathers here use CLAMP_TO_EDGE, what cube maps are used with.
"""
import dataclasses

import numpy as np
import pytest

import softgl as sg
from softgl.testing import llvmpipe_texture as O

RNG = np.random.default_rng(15)
LINEAR_TOL = 5e-7
N = 1500
WRAPS = ("repeat", "clamp_to_edge", "clamp_to_border", "mirrored_repeat", "mirror_clamp_to_edge")
FILTERS = (("nearest", "nearest"), ("linear", "linear"), ("nearest_mipmap_nearest", "nearest"),
           ("linear_mipmap_linear", "linear"))
BORDER = (0.25, 0.5, 0.75, 1.0)


def _check(ours, theirs, exact):
    err = np.abs(np.asarray(ours, np.float64) - np.asarray(theirs, np.float64)).max()
    assert err == 0 if exact else err <= LINEAR_TOL, err


def _exact(smp):
    return smp.min_filter in (sg.NEAREST, sg.NEAREST_MIPMAP_NEAREST) and smp.mag_filter == sg.NEAREST


VOLUME = sg.Texture3D(RNG.random((8, 8, 8, 4)).astype(np.float32), mipmaps=True)
VOLUME_LEVELS = [VOLUME.level(d) for d in range(VOLUME.n_levels)]


@pytest.mark.parametrize("filters", FILTERS, ids=lambda f: f[0])
@pytest.mark.parametrize("wrap", WRAPS)
def test_3d_lod_every_wrap_and_filter(gl, filters, wrap):
    smp = sg.Sampler(min_filter=filters[0], mag_filter=filters[1], wrap_s=wrap, wrap_t="repeat", wrap_r=wrap,
                     border_color=BORDER)
    P = RNG.uniform(-0.5, 1.5, (N, 3)).astype(np.float32)
    lod = RNG.uniform(-1, 4, N).astype(np.float32)
    ours = sg.textureLod(sg.sampler3D(VOLUME, smp), P, lod[:, None])
    _check(ours, O.sample_target(gl, "sampler3D", O.GL_TEXTURE_3D, VOLUME_LEVELS, smp, P, lod=lod), _exact(smp))


def test_3d_grad_offset_fetch_size(gl):
    smp = sg.Sampler(min_filter="linear_mipmap_linear", wrap_r="clamp_to_edge")
    s = sg.sampler3D(VOLUME, smp)
    P = RNG.uniform(-0.5, 1.5, (N, 3)).astype(np.float32)
    dx, dy = (RNG.normal(0, 0.05, (N, 3)).astype(np.float32) for _ in "xy")
    grad = O.sample_target(gl, "sampler3D", O.GL_TEXTURE_3D, VOLUME_LEVELS, smp, P, dx=dx, dy=dy, call="grad")
    assert np.abs(sg.textureGrad(s, P, dx, dy) - grad).max() < 0.05
    approximate = sg.sampler3D(VOLUME, dataclasses.replace(smp, approximate_lod=True))     # llvmpipe's LOD
    _check(sg.textureGrad(approximate, P, dx, dy), grad, False)
    lod = RNG.uniform(-1, 4, N).astype(np.float32)
    call = "textureLodOffset(tex, in_p, in_lod, ivec3(1, -2, 3))"
    _check(sg.textureLodOffset(s, P, lod[:, None], np.array([1, -2, 3])),
           O.sample_target(gl, "sampler3D", O.GL_TEXTURE_3D, VOLUME_LEVELS, smp, P, lod=lod, call=call), False)
    ijk, levels = RNG.integers(-1, 9, (N, 3)), RNG.integers(-1, 5, N)
    call = "texelFetch(tex, ivec3(in_p), int(in_lod))"
    _check(sg.texelFetch(s, ijk, levels), O.sample_target(gl, "sampler3D", O.GL_TEXTURE_3D, VOLUME_LEVELS, smp,
                                                          ijk.astype(np.float32), lod=levels, call=call), True)
    for d in range(VOLUME.n_levels):
        size = O.sample_target(gl, "sampler3D", O.GL_TEXTURE_3D, VOLUME_LEVELS, smp, np.zeros((1, 3)),
                               call=f"vec4(textureSize(tex, {d}), 0.0)")
        assert sg.textureSize(s, d).tolist() == size[0, :3].tolist()


LAYERS = sg.Texture2DArray(RNG.random((5, 8, 8, 4)).astype(np.float32), mipmaps=True)
LAYER_LEVELS = [np.stack([t.level(d) for t in LAYERS.layers]) for d in range(LAYERS.n_levels)]


def _array_coords(n=N, layers=5):
    P = RNG.uniform(-0.5, 1.5, (n, 3)).astype(np.float32)
    P[:, 2] = RNG.uniform(-1.5, layers + 0.5, n)
    P[:24, 2] = np.arange(24) * 0.5 - 2            # the layer rule's ties: RNE
    return P


@pytest.mark.parametrize("filters", FILTERS, ids=lambda f: f[0])
def test_2d_array_lod_grad_fetch(gl, filters):
    smp = sg.Sampler(min_filter=filters[0], mag_filter=filters[1], wrap_s="repeat", wrap_t="clamp_to_border",
                     border_color=BORDER)
    s = sg.sampler2DArray(LAYERS, smp)
    P = _array_coords()
    lod = RNG.uniform(-1, 4, N).astype(np.float32)
    theirs = O.sample_target(gl, "sampler2DArray", O.GL_TEXTURE_2D_ARRAY, LAYER_LEVELS, smp, P, lod=lod)
    _check(sg.textureLod(s, P, lod[:, None]), theirs, _exact(smp))
    dx, dy = (RNG.normal(0, 0.05, (N, 2)).astype(np.float32) for _ in "xy")
    theirs = O.sample_target(gl, "sampler2DArray", O.GL_TEXTURE_2D_ARRAY, LAYER_LEVELS, smp, P, dx=dx, dy=dy,
                             call="grad")
    assert np.abs(sg.textureGrad(s, P, dx, dy) - theirs).max() < (0.05 if smp.uses_mipmaps else LINEAR_TOL)
    ij = np.stack([RNG.integers(-1, 9, N), RNG.integers(-1, 9, N), RNG.integers(-1, 6, N)], axis=1)
    levels = RNG.integers(-1, 5, N)
    call = "texelFetch(tex, ivec3(in_p), int(in_lod))"
    _check(sg.texelFetch(s, ij, levels), O.sample_target(gl, "sampler2DArray", O.GL_TEXTURE_2D_ARRAY,
                                                         LAYER_LEVELS, smp, ij.astype(np.float32), lod=levels,
                                                         call=call), True)
    size = O.sample_target(gl, "sampler2DArray", O.GL_TEXTURE_2D_ARRAY, LAYER_LEVELS, smp, np.zeros((1, 3)),
                           call="vec4(textureSize(tex, 2), 0.0)")
    assert sg.textureSize(s, 2).tolist() == size[0, :3].tolist()


@pytest.mark.parametrize("filters", FILTERS[:2], ids=lambda f: f[0])
def test_cube_array(gl, filters):
    smp = sg.Sampler(min_filter=filters[0], mag_filter=filters[1])
    cubes = sg.TextureCubeArray(RNG.random((3, 6, 4, 4, 4)).astype(np.float32))
    s = sg.samplerCubeArray(cubes, smp)
    P = RNG.normal(size=(N, 4)).astype(np.float32)
    P[:, 3] = RNG.uniform(-1, 3.5, N)
    faces = np.concatenate([np.stack([c.level(0, f) for f in range(6)]) for c in cubes.layers])
    theirs = O.sample_target(gl, "samplerCubeArray", O.GL_TEXTURE_CUBE_MAP_ARRAY, [faces], smp, P, lod=np.zeros(N))
    _check(sg.textureLod(s, P, 0.0), theirs, _exact(smp))
    gathered = O.sample_target(gl, "samplerCubeArray", O.GL_TEXTURE_CUBE_MAP_ARRAY, [faces], smp, P,
                               call="textureGather(tex, in_p, 2)")
    _check(sg.textureGather(s, P, 2), gathered, False)


DEPTH = sg.Texture2D(RNG.random((8, 8, 1)).astype(np.float32), mipmaps=True)
DEPTH_LEVELS = [DEPTH.level(d)[..., :1] for d in range(DEPTH.n_levels)]


@pytest.mark.parametrize("func", range(8), ids=lambda f: sg.enums.COMPARE_FUNCS[f])
@pytest.mark.parametrize("filters", FILTERS, ids=lambda f: f[0])
def test_filtered_depth_comparison_2d(gl, func, filters):
    smp = sg.Sampler(min_filter=filters[0], mag_filter=filters[1], wrap_s="repeat", wrap_t="clamp_to_border",
                     border_color=(0.5, 0, 0, 0))
    s = sg.sampler2DShadow(DEPTH, smp, compare_func=0x0200 + func)
    P = RNG.uniform(-0.5, 1.5, (N, 3)).astype(np.float32)
    P[:, 2] = RNG.uniform(-0.2, 1.2, N)
    P[:200, 2] = DEPTH.level(0)[RNG.integers(0, 8, 200), RNG.integers(0, 8, 200), 0]   # ties for EQUAL
    lod = RNG.uniform(-1, 4, N).astype(np.float32)
    theirs = O.sample_target(gl, "sampler2DShadow", O.GL_TEXTURE_2D, DEPTH_LEVELS, smp, P, lod=lod, texels="depth",
                             compare=0x0200 + func, call="vec4(textureLod(tex, in_p, in_lod))")
    _check(sg.texture_shadow(s, P, lod=lod[:, None])[:, 0], theirs[:, 0], _exact(smp))
    gathered = O.sample_target(gl, "sampler2DShadow", O.GL_TEXTURE_2D, DEPTH_LEVELS, smp, P, texels="depth",
                               compare=0x0200 + func, call="textureGather(tex, in_p.xy, in_p.z)")
    _check(sg.textureGather(s, P[:, :2], P[:, 2:]), gathered, True)


@pytest.mark.parametrize("seamless", [True, False])
@pytest.mark.parametrize("filters", FILTERS[:2] + FILTERS[3:], ids=lambda f: f[0])
def test_filtered_depth_comparison_cube(gl, seamless, filters):
    cube = sg.TextureCube(RNG.random((6, 4, 4, 1)).astype(np.float32), mipmaps=True)
    levels = [np.stack([cube.level(d, f)[..., :1] for f in range(6)]) for d in range(cube.n_levels)]
    smp = sg.Sampler(min_filter=filters[0], mag_filter=filters[1], seamless=seamless, wrap_s="clamp_to_edge",
                     wrap_t="clamp_to_edge")
    s = sg.samplerCubeShadow(cube, smp, compare_func="less")
    P = RNG.normal(size=(N, 4)).astype(np.float32)
    P[:, 3] = RNG.uniform(0, 1, N)
    theirs = O.sample_target(gl, "samplerCubeShadow", O.GL_TEXTURE_CUBE_MAP, levels, smp, P, texels="depth",
                             compare=0x0201, call="vec4(texture(tex, in_p))", seamless=seamless)
    _check(sg.texture_shadow(s, P)[:, 0], theirs[:, 0], _exact(smp))
    gathered = O.sample_target(gl, "samplerCubeShadow", O.GL_TEXTURE_CUBE_MAP, levels, smp, P, texels="depth",
                               compare=0x0201, call="textureGather(tex, in_p.xyz, in_p.w)", seamless=seamless)
    _check(sg.textureGather(s, P[:, :3], P[:, 3:]), gathered, not seamless)


def test_filtered_depth_comparison_2d_array(gl):
    layers = sg.Texture2DArray(RNG.random((4, 8, 8, 1)).astype(np.float32))
    levels = [np.stack([t.level(0)[..., :1] for t in layers.layers])]
    smp = sg.Sampler(min_filter="linear", mag_filter="linear", wrap_t="clamp_to_edge")
    s = sg.sampler2DArrayShadow(layers, smp, compare_func="gequal")
    P = np.concatenate([_array_coords(layers=4), RNG.uniform(0, 1, (N, 1)).astype(np.float32)], axis=1)
    theirs = O.sample_target(gl, "sampler2DArrayShadow", O.GL_TEXTURE_2D_ARRAY, levels, smp, P, texels="depth",
                             compare=0x0206, call="vec4(texture(tex, in_p))")
    _check(sg.texture_shadow(s, P)[:, 0], theirs[:, 0], False)
    gathered = O.sample_target(gl, "sampler2DArrayShadow", O.GL_TEXTURE_2D_ARRAY, levels, smp, P, texels="depth",
                               compare=0x0206, call="textureGather(tex, in_p.xyz, in_p.w)")
    _check(sg.textureGather(s, P[:, :3], P[:, 3:]), gathered, True)


COLOUR = sg.Texture2D(RNG.random((8, 8, 4)).astype(np.float32))


@pytest.mark.parametrize("wrap", WRAPS)
def test_gather_2d_every_component_and_offset(gl, wrap):
    smp = sg.Sampler(min_filter="linear", wrap_s=wrap, wrap_t=wrap, border_color=BORDER)
    s = sg.sampler2D(COLOUR, smp)
    P = RNG.uniform(-1.5, 2.5, (N, 2)).astype(np.float32)
    for comp in range(4):
        call = f"textureGather(tex, in_p, {comp})"
        _check(sg.textureGather(s, P, comp), O.sample_target(gl, "sampler2D", O.GL_TEXTURE_2D, [COLOUR.level(0)],
                                                             smp, P, call=call), True)
    call = "textureGatherOffset(tex, in_p, ivec2(-3, 2), 1)"
    _check(sg.textureGatherOffset(s, P, np.array([-3, 2]), 1),
           O.sample_target(gl, "sampler2D", O.GL_TEXTURE_2D, [COLOUR.level(0)], smp, P, call=call), True)
    layered = sg.sampler2DArray(LAYERS, smp)
    Q = _array_coords()
    call = "textureGatherOffset(tex, in_p, ivec2(1, -1), 3)"
    _check(sg.textureGatherOffset(layered, Q, np.array([1, -1]), 3),
           O.sample_target(gl, "sampler2DArray", O.GL_TEXTURE_2D_ARRAY, LAYER_LEVELS, smp, Q, call=call), True)


@pytest.mark.parametrize("seamless", [True, False])
def test_gather_cube(gl, seamless):
    cube = sg.TextureCube(RNG.random((6, 4, 4, 4)).astype(np.float32))
    smp = sg.Sampler(min_filter="linear", seamless=seamless, wrap_s="clamp_to_edge", wrap_t="clamp_to_edge")
    P = RNG.normal(size=(N, 3)).astype(np.float32)
    theirs = O.sample_target(gl, "samplerCube", O.GL_TEXTURE_CUBE_MAP, [np.stack([cube.level(0, f) for f in range(6)])],
                             smp, P, call="textureGather(tex, in_p, 1)", seamless=seamless)
    _check(sg.textureGather(sg.samplerCube(cube, smp), P, 1), theirs, not seamless)


INT_LEVELS = [RNG.integers(-2 ** 31, 2 ** 31, (8 >> d, 8 >> d, 4)).astype(np.int32) for d in range(4)]
INT_TEXTURE = sg.IntegerTexture(INT_LEVELS)


@pytest.mark.parametrize("wrap", WRAPS)
def test_integer_2d(gl, wrap):
    smp = sg.Sampler(min_filter="nearest_mipmap_nearest", mag_filter="nearest", wrap_s=wrap, wrap_t=wrap,
                     border_color=(7, -3, 2, 1))
    s = sg.isampler2D(INT_TEXTURE, smp)
    P = RNG.uniform(-1, 2, (N, 2)).astype(np.float32)
    lod = RNG.uniform(-1, 4, N).astype(np.float32)
    ours = sg.textureLod(s, P, lod[:, None])
    assert ours.dtype == np.int32
    _check(ours, O.sample_target(gl, "isampler2D", O.GL_TEXTURE_2D, INT_LEVELS, smp, P, lod=lod, texels="i"), True)
    call = "textureGather(tex, in_p, 1)"
    _check(sg.textureGather(s, P, 1), O.sample_target(gl, "isampler2D", O.GL_TEXTURE_2D, INT_LEVELS, smp, P,
                                                      texels="i", call=call), True)
    ij, levels = RNG.integers(-1, 9, (N, 2)), RNG.integers(0, 4, N)
    call = "texelFetch(tex, ivec2(in_p), int(in_lod))"
    _check(sg.texelFetch(s, ij, levels), O.sample_target(gl, "isampler2D", O.GL_TEXTURE_2D, INT_LEVELS, smp,
                                                         ij.astype(np.float32), lod=levels, texels="i",
                                                         call=call), True)


def test_integer_other_targets(gl):
    smp = sg.Sampler(min_filter="nearest", mag_filter="nearest", wrap_s="clamp_to_edge")
    texels = RNG.integers(0, 2 ** 32, (3, 4, 4, 2), dtype=np.uint64).astype(np.uint32)
    full = np.zeros((3, 4, 4, 4), np.uint32)
    full[..., :2], full[..., 3] = texels, 1
    P = _array_coords(layers=3)
    for target, kind, gl_target in (("2DArray", "usampler2DArray", O.GL_TEXTURE_2D_ARRAY),
                                    ("3D", "usampler3D", O.GL_TEXTURE_3D)):
        s = getattr(sg, kind)(sg.IntegerTexture(texels, target), smp)
        Q = P if target == "2DArray" else RNG.uniform(-0.5, 1.5, (N, 3)).astype(np.float32)
        _check(sg.texture(s, Q), O.sample_target(gl, kind, gl_target, [full], smp, Q, texels="u",
                                                 call="texture(tex, in_p)"), True)
    faces = RNG.integers(-50, 50, (6, 4, 4, 4)).astype(np.int32)
    cube = sg.isamplerCube(sg.IntegerTexture(faces, "Cube"), smp)
    D = RNG.normal(size=(N, 3)).astype(np.float32)
    _check(sg.texture(cube, D), O.sample_target(gl, "isamplerCube", O.GL_TEXTURE_CUBE_MAP, [faces], smp, D,
                                                texels="i", call="texture(tex, in_p)"), True)


def test_incomplete_integer_texture_reads_what_gl_says(gl):
    s = sg.isampler2D(sg.IntegerTexture(INT_LEVELS[0]))          # default filters are LINEAR
    P = RNG.uniform(0, 1, (8, 2)).astype(np.float32)
    theirs = O.sample_target(gl, "isampler2D", O.GL_TEXTURE_2D, INT_LEVELS[:1], s.sampler, P, texels="i",
                             call="texture(tex, in_p)")
    ours = sg.texture(s, P)
    assert (ours[:, :3] == 0).all() and (ours[:, 3] == 1).all()
    assert (theirs[:, :3] == 0).all()            # llvmpipe's alpha is the bits of 1.0f (module note)


def test_depth_comparison_with_offsets_and_derivatives(gl):
    smp = sg.Sampler(min_filter="linear_mipmap_linear", mag_filter="linear", approximate_lod=True)
    s = sg.sampler2DShadow(DEPTH, smp, compare_func="lequal")
    P = RNG.uniform(-0.5, 1.5, (N, 3)).astype(np.float32)
    lod = RNG.uniform(-1, 4, N).astype(np.float32)
    dx, dy = (RNG.normal(0, 0.1, (N, 2)).astype(np.float32) for _ in "xy")

    def oracle(call, **kw):
        return O.sample_target(gl, "sampler2DShadow", O.GL_TEXTURE_2D, DEPTH_LEVELS, smp, P, texels="depth",
                               compare=0x0203, call=f"vec4({call})", **kw)[:, 0]
    _check(sg.texture_shadow(s, P, lod=lod[:, None], offset=(2, -3))[:, 0],
           oracle("textureLodOffset(tex, in_p, in_lod, ivec2(2, -3))", lod=lod), False)
    ours = sg.texture_shadow(s, P, grads=(dx, dy), offset=(-1, 1))[:, 0]          # approximate_lod: llvmpipe's
    _check(ours, oracle("textureGradOffset(tex, in_p, in_dx, in_dy, ivec2(-1, 1))", dx=dx, dy=dy), False)
    cube = sg.TextureCube(RNG.random((6, 8, 8, 1)).astype(np.float32), mipmaps=True)
    levels = [np.stack([cube.level(d, f)[..., :1] for f in range(6)]) for d in range(cube.n_levels)]
    Q = RNG.normal(size=(N, 4)).astype(np.float32)
    Q[:, 3] = RNG.uniform(0, 1, N)
    cx, cy = (RNG.normal(0, 0.1, (N, 3)).astype(np.float32) for _ in "xy")
    ours = sg.texture_shadow(sg.samplerCubeShadow(cube, smp, compare_func="less"), Q, grads=(cx, cy))[:, 0]
    theirs = O.sample_target(gl, "samplerCubeShadow", O.GL_TEXTURE_CUBE_MAP, levels, smp, Q, dx=cx, dy=cy,
                             texels="depth", compare=0x0201, call="vec4(textureGrad(tex, in_p, in_dx, in_dy))")
    assert np.abs(ours - theirs[:, 0]).max() <= 1e-6
