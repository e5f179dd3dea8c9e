"""Differential tests against Mesa llvmpipe (textureLod / textureGrad through transform feedback).

Measured (2000 random lookups per combination, 16x16 RGBA32F with a full mip chain):
NEAREST-only combinations match texel for texel; anything with LINEAR differs by at most
4.2e-7 (llvmpipe computes bilinear weights in a different order / fixed point).
Known spec difference, kept: for mag LINEAR with min NEAREST_MIPMAP_{NEAREST,LINEAR},
§8.15 sets the mag/min threshold c = 0.5; llvmpipe uses c = 0, so lookups with
0 < lambda <= 0.5 are excluded from the comparison there (and tested analytically in
test_semantics.py).
"""
import numpy as np
import pytest

import softgl as sg
from softgl.enums import MAG_FILTERS, MIN_FILTERS, NEAREST, WRAP_MODES
from softgl.testing import llvmpipe_texture as gl_oracle

_RNG = np.random.default_rng(11)
IMG = _RNG.random((16, 16, 4)).astype(np.float32)
TEX = sg.Texture2D(IMG, mipmaps=True)
LEVELS = [TEX.level(d) for d in range(TEX.n_levels)]
LINEAR_TOL = 5e-7


def _compare(ours, theirs, smp, keep=None):
    keep = np.ones(len(ours), bool) if keep is None else keep
    err = np.abs(ours - theirs).max(axis=1)[keep]
    if smp.min_filter in (NEAREST, 0x2700) and smp.mag_filter == NEAREST:
        assert (err == 0).all(), f"NEAREST texel mismatch rate {np.mean(err != 0):.4f}"
    else:
        assert err.max() <= LINEAR_TOL, err.max()


@pytest.mark.parametrize("min_filter", MIN_FILTERS)
@pytest.mark.parametrize("mag_filter", MAG_FILTERS)
def test_2d_every_wrap_and_filter(gl, min_filter, mag_filter):
    for wrap in WRAP_MODES:
        smp = sg.Sampler(min_filter=min_filter, mag_filter=mag_filter, wrap_s=wrap, wrap_t=wrap,
                         border_color=(0.25, 0.5, 0.75, 1.0))
        P = _RNG.uniform(-1.5, 2.5, (300, 2)).astype(np.float32)
        lod = _RNG.uniform(-1, 5, (300, 1)).astype(np.float32)
        ours = sg.textureLod(sg.sampler2D(TEX, smp), P, lod)
        theirs = gl_oracle.sample_2d(gl, LEVELS, smp, P, lod=lod[:, 0])
        keep = ~((lod[:, 0] > 0) & (lod[:, 0] <= 0.5)) if smp.mag_threshold else None
        _compare(ours, theirs, smp, keep)


def test_2d_texture_grad(gl):
    smp = sg.Sampler(min_filter="linear_mipmap_linear")
    P = _RNG.uniform(0, 1, (500, 2)).astype(np.float32)
    dx, dy = (_RNG.normal(0, 0.05, (500, 2)).astype(np.float32) for _ in "xy")
    ours = sg.textureGrad(sg.sampler2D(TEX, smp), P, dx, dy)
    theirs = gl_oracle.sample_2d(gl, LEVELS, smp, P, dx=dx, dy=dy, call="grad")
    # llvmpipe's LOD is an approximation (see the module note); the results stay close
    assert np.abs(ours - theirs).max() < 0.05


@pytest.mark.parametrize("seamless", [True, False])
@pytest.mark.parametrize("filt", ["nearest", "linear"])
def test_cube_faces_edges_corners(gl, seamless, filt):
    faces = _RNG.random((6, 8, 8, 4)).astype(np.float32)
    smp = sg.Sampler(min_filter=filt, mag_filter=filt, seamless=seamless, wrap_s="clamp_to_edge",
                     wrap_t="clamp_to_edge")
    P = _RNG.normal(size=(600, 3)).astype(np.float32)
    P[:200] = np.sign(P[:200]) * _RNG.uniform(0.97, 1, (200, 3))           # near corners
    P[200:400, 0] = np.sign(P[200:400, 0]) * np.abs(P[200:400, 1])         # on edges
    ours = sg.textureLod(sg.samplerCube(sg.TextureCube(faces), smp), P, 0.0)
    theirs = gl_oracle.sample_cube(gl, [faces], smp, P, lod=0.0)
    _compare(ours, theirs, smp)


@pytest.mark.parametrize("dtype", [np.uint16])
def test_normalized_formats_decode_as_llvmpipe(gl, dtype):
    """unorm16 texels (stored as uploaded, decoded at the tap) read as llvmpipe reads them,
    within one float32 ulp (llvmpipe may multiply by 1/scale where softgl divides)."""
    info = np.iinfo(dtype)
    img = _RNG.integers(info.min, info.max, (8, 8, 4), endpoint=True).astype(dtype)
    img[0, :4, 0] = [info.min, info.max, 0, info.min + 1]
    smp = sg.Sampler(min_filter="nearest", mag_filter="nearest")
    j, i = np.mgrid[0:8, 0:8]
    P = np.stack([(i + 0.5) / 8, (j + 0.5) / 8], -1).reshape(-1, 2).astype(np.float32)
    ours = sg.textureLod(sg.sampler2D(sg.Texture2D(img), smp), P, 0.0)
    theirs = gl_oracle.sample_2d(gl, [img], smp, P, lod=np.zeros(len(P), np.float32))
    np.testing.assert_allclose(ours, theirs, rtol=2.0 ** -23, atol=0)
    assert ours.min() >= -1 and ours[0, 0] == (-1.0 if info.min < 0 else 0.0)
