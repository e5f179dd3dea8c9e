"""The further targets reuse the 2D / cube paths: property tests that they agree bit for bit.

* an array lookup is the 2D (cube) lookup of its layer, on the numba path (default) and
  the numpy reference (``use_backend("numpy")``);
* the LINEAR footprint (gather, filtered comparison) blends to the reference path's
  LINEAR texel on 2D textures and non-seamless cube maps, every wrap mode;
* an integer lookup reads the texel the float NEAREST path selects.
"""
import dataclasses

import numpy as np
from hypothesis import given, strategies as st

import softgl as sg
from softgl.texture import filter_reference, footprint

WRAPS = ("repeat", "clamp_to_edge", "clamp_to_border", "mirrored_repeat", "mirror_clamp_to_edge")
seeds = st.integers(0, 2 ** 32 - 1)


def _bits(a):
    return np.ascontiguousarray(a, np.float32).view(np.uint32)


@given(seeds, st.sampled_from(WRAPS), st.sampled_from(["numba", "numpy"]))
def test_an_array_lookup_is_its_layers_lookup(seed, wrap, backend):
    rng = np.random.default_rng(seed)
    layers = rng.random((3, 8, 8, 4)).astype(np.float32)
    smp = sg.Sampler(min_filter="linear_mipmap_linear", wrap_s=wrap, wrap_t=wrap, border_color=(0.1, 0.2, 0.3, 0.4))
    arr = sg.sampler2DArray(sg.Texture2DArray(layers, mipmaps=True), smp)
    P = rng.uniform(-1, 2, (64, 3)).astype(np.float32)
    P[:, 2] = rng.integers(0, 3, 64)
    lod = rng.uniform(-1, 4, (64, 1)).astype(np.float32)
    dx, dy = (rng.normal(0, 0.1, (64, 2)).astype(np.float32) for _ in "xy")
    with sg.use_backend(backend):
        got = sg.textureLod(arr, P, lod), sg.textureGrad(arr, P, dx, dy)
        for k in range(3):
            rows = P[:, 2] == k
            one = sg.sampler2D(arr.texture.layers[k], smp)
            want = sg.textureLod(one, P[rows, :2], lod[rows]), sg.textureGrad(one, P[rows, :2], dx[rows], dy[rows])
            for g, w in zip(got, want):
                assert (_bits(g[rows]) == _bits(w)).all()


@given(seeds, st.sampled_from(WRAPS), st.booleans())
def test_the_footprint_blends_to_the_reference_linear_texel(seed, wrap, cube):
    rng = np.random.default_rng(seed)
    smp = sg.Sampler(min_filter="linear", wrap_s=wrap, wrap_t=wrap, border_color=(0.1, 0.2, 0.3, 0.4),
                     seamless=False)
    tex = (sg.TextureCube(rng.random((6, 4, 4, 4)).astype(np.float32)) if cube
           else sg.Texture2D(rng.random((4, 8, 4)).astype(np.float32)))
    n = 200
    face = rng.integers(0, 6 if cube else 1, n)
    s, t = (rng.uniform(-1.5, 2.5, n).astype(np.float32) for _ in "st")
    level = np.zeros(n, np.int64)
    border = np.asarray(tex.format.decode_border(smp.border_color), np.float32)
    rows, alpha, beta = footprint.linear_rows(tex, smp, face, level, s, t)
    ours = footprint.bilinear(footprint.values(tex, rows, border), alpha, beta)
    reference = filter_reference.sample_level(tex, smp, face, level, s, t, np.ones(n, bool), border)
    assert (_bits(ours) == _bits(reference)).all()


@given(seeds, st.sampled_from(WRAPS))
def test_an_integer_lookup_reads_the_nearest_texel(seed, wrap):
    rng = np.random.default_rng(seed)
    texels = rng.integers(-2 ** 31, 2 ** 31, (6, 5, 4)).astype(np.int32)
    smp = sg.Sampler(min_filter="nearest", mag_filter="nearest", wrap_s=wrap, wrap_t=wrap)
    P = rng.uniform(-1.5, 2.5, (100, 2)).astype(np.float32)
    got = sg.texture(sg.isampler2D(sg.IntegerTexture(texels), smp), P)
    # the same selection on a float texture whose texels are their own coordinates
    ij = np.stack(np.meshgrid(np.arange(5), np.arange(6)), axis=-1).astype(np.float32)
    marked = dataclasses.replace(smp, border_color=(-1.0, -1.0, 0.0, 1.0))      # no texel is at (-1, -1)
    at = sg.texture(sg.sampler2D(sg.Texture2D(ij), marked), P)[:, :2].astype(int)
    border = ~((at >= 0).all(axis=1))
    assert (got[~border] == texels[at[~border, 1], at[~border, 0]]).all()
    assert (got[border] == 0).all()                                  # the Sampler's border (0, 0, 0, 0)
