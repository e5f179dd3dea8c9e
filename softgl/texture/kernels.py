"""The fast sampling path: numba kernels, one lookup per ``prange`` iteration.

They compute exactly what ``filter_reference.py`` computes (read it for the semantics and
the GL 4.6 citations), in the same float32 operation order, so the two agree bit for bit.
Texture storage is the shared float32 RGBA buffer of ``textures.py``; sampler state comes
packed in two small arrays (see :func:`pack`) and travels as two tuples (:func:`_state`).

No array crosses a call boundary in the per-lookup path: a compiled call that takes an
array pays atomic reference-count updates (measured 50-60 ns per call), which the
threads contend on. So the work splits in two:

* plain ``@njit`` helpers take and return scalars only: wrapping (Table 8.20), the cube
  fold (§8.13.1), the level plan (§8.14.3), eq. 8.6-8.9, Table 8.19;
* the few functions that read ``data``, ``offsets`` or ``sizes`` are ``inline="always"``
  (:func:`_texel`, :func:`_tap`, :func:`_sample_level`, :func:`filtered`, :func:`_finish`,
  the per-lookup functions), so they become part of whichever kernel calls them. Each is
  inlined once per caller (taps, levels and anisotropic samples are loops), which keeps
  the first compile short.

``sample_kernel`` picks the parallel kernel of a call (2D or cube, explicit lod or
derivatives, and the specialised 2D and seamless-cube gradient kernels where the sampler
state allows). The per-lookup functions ``tex2d_lod``, ``tex2d_grad``, ``cube_lod`` and
``cube_grad`` and the specialised ``tex2d_grad_fast`` and ``cube_grad_fast`` (RGBA
4-tuples) are what those kernels run per element, and what compiled shaders call
(softgl.compile.lookups).
"""
from __future__ import annotations

import math

import numba
import numpy as np

from ..enums import (CLAMP_TO_BORDER, CLAMP_TO_EDGE, LINEAR, LINEAR_MIPMAP_LINEAR,
                     LINEAR_MIPMAP_NEAREST, MIRROR_CLAMP_TO_EDGE, MIRRORED_REPEAT,
                     NEAREST_MIPMAP_LINEAR, NEAREST_MIPMAP_NEAREST, REPEAT)
from ..numba_config import njit, njit_parallel, prange
from .cube_faces import MA_AXIS, MA_SIGN, SC_AXIS, SC_SIGN, TC_AXIS, TC_SIGN
from .sampler import MAX_TEXTURE_LOD_BIAS

#: Inlined into the caller (numba IR): the functions that read the texture arrays.
_inline = numba.njit(cache=True, nogil=True, fastmath=False, inline="always")

# indices into the packed integer / float sampler state; I_DU, I_DV: the texel offset of
# textureOffset & co. (0 in a bound sampler's state, see :func:`with_offset`)
(I_MIN, I_MAG, I_WS, I_WT, I_BASE, I_Q, I_ANISO, I_APPROX, I_SEAMLESS, I_CUBE, I_NLEVELS,
 I_DU, I_DV) = range(13)
F_MINLOD, F_MAXLOD, F_BIAS, F_C, F_BORDER = range(5)


def pack(tex, smp, q: int):
    """(int64 state, float32 state) arrays for the kernels."""
    ints = np.array([smp.min_filter, smp.mag_filter, smp.wrap_s, smp.wrap_t, smp.base_level, q,
                     int(smp.max_anisotropy), smp.approximate_lod, smp.seamless, tex.faces == 6,
                     tex.n_levels, 0, 0], np.int64)
    border = tex.format.decode_border(smp.border_color)
    floats = np.array([smp.min_lod, smp.max_lod, smp.lod_bias, smp.mag_threshold, *border], np.float32)
    return ints, floats


def with_offset(ints, offset):
    """A copy of the packed int state whose lookups add the texel offset (du, dv) to u, v."""
    out = np.array(ints, np.int64)
    out[I_DU], out[I_DV] = offset
    return out


@njit
def _state(ints, fs):
    """The packed sampler state as (13 int64, 8 float32) tuples, indexed like the arrays."""
    return ((ints[0], ints[1], ints[2], ints[3], ints[4], ints[5], ints[6], ints[7], ints[8],
             ints[9], ints[10], ints[11], ints[12]), (fs[0], fs[1], fs[2], fs[3], fs[4], fs[5], fs[6], fs[7]))


@njit
def _mirror(a):
    return a if a >= 0 else -(1 + a)


@njit
def _wrap(i, size, mode):
    """Table 8.20 for one integer texel coordinate (-1: border).

    Every mode maps [0, size) to itself, and REPEAT is a single step for the neighbours
    of the edges, so the common cases need no (slow, 64-bit) integer division.
    """
    if 0 <= i < size:
        return i
    if mode == REPEAT:
        if -size <= i < 0:
            return i + size
        if size <= i < 2 * size:
            return i - size
        return i % size
    if mode == CLAMP_TO_EDGE:
        return min(max(i, 0), size - 1)
    if mode == CLAMP_TO_BORDER:
        return -1 if (i < 0 or i >= size) else i
    if mode == MIRRORED_REPEAT:
        return (size - 1) - _mirror(i % (2 * size) - size)
    return min(max(_mirror(i), 0), size - 1)          # MIRROR_CLAMP_TO_EDGE


@njit
def _pick(a0, a1, a2, axis):
    """Component ``axis`` of (a0, a1, a2)."""
    return a0 if axis == 0 else (a1 if axis == 1 else a2)


@_inline
def _texel(data, offsets, fs, image, idx):
    """Texel ``idx`` (row j * w + i) of ``image`` (face * n_levels + level); -1: the border colour."""
    if idx < 0:
        return fs[F_BORDER], fs[F_BORDER + 1], fs[F_BORDER + 2], fs[F_BORDER + 3]
    row = offsets[image] + idx
    return data[row, 0], data[row, 1], data[row, 2], data[row, 3]


@njit
def _row(i, j, w):
    """Row j * w + i of a wrapped tap, or -1 where either coordinate is the border."""
    return -1 if (i < 0 or j < 0) else j * w + i


@njit
def _wrapped_rows(i0, j0, w, h, ws, wt):
    """Rows (j * w + i, or -1 for the border) of taps (i0, j0), (i0 + 1, j0), (i0, j0 + 1) and
    (i0 + 1, j0 + 1) after Table 8.20."""
    if 0 <= i0 and i0 + 1 < w and 0 <= j0 and j0 + 1 < h:
        r = j0 * w + i0
        return r, r + 1, r + w, r + w + 1
    i1, j1 = _wrap(i0 + 1, w, ws), _wrap(j0 + 1, h, wt)
    i0, j0 = _wrap(i0, w, ws), _wrap(j0, h, wt)
    return _row(i0, j0, w), _row(i1, j0, w), _row(i0, j1, w), _row(i1, j1, w)


@njit
def _fold(face, i, j, size):
    """cube_faces.fold_texel for one texel: (face', i', j'), in doubled integer coordinates."""
    vma = MA_SIGN[face] * size
    vsc = SC_SIGN[face] * (2 * i + 1 - size)
    vtc = TC_SIGN[face] * (2 * j + 1 - size)
    if abs(vsc) > size:
        vma, vsc = MA_SIGN[face] * (size - 1), (size if vsc > 0 else -size)
    if abs(vtc) > size:
        vma, vtc = MA_SIGN[face] * (size - 1), (size if vtc > 0 else -size)
    ma, sc = MA_AXIS[face], SC_AXIS[face]
    p0 = vma if ma == 0 else (vsc if sc == 0 else vtc)
    p1 = vma if ma == 1 else (vsc if sc == 1 else vtc)
    p2 = vma if ma == 2 else (vsc if sc == 2 else vtc)
    ax = 0 if (abs(p0) > abs(p1) and abs(p0) > abs(p2)) else (1 if abs(p1) > abs(p2) else 2)
    nf = 2 * ax + (1 if _pick(p0, p1, p2, ax) < 0 else 0)
    sc2 = SC_SIGN[nf] * _pick(p0, p1, p2, SC_AXIS[nf])
    tc2 = TC_SIGN[nf] * _pick(p0, p1, p2, TC_AXIS[nf])
    return nf, (sc2 + size - 1) // 2, (tc2 + size - 1) // 2


@njit
def _seamless_plan(face, i, j, w):
    """The texels of tap (i, j) on a seamless cube (§8.13.1): (count, 3 x (face, row)).

    count 1: the tap itself, or folded onto the adjacent face across an edge; count 3: a
    corner, the mean of the two folded neighbours and the face's own corner texel.
    """
    i, j = min(max(i, -1), w), min(max(j, -1), w)
    ci, cj = min(max(i, 0), w - 1), min(max(j, 0), w - 1)
    oi, oj = i != ci, j != cj
    if oi and oj:
        fa, ia, ja = _fold(face, i, cj, w)
        fb, ib, jb = _fold(face, ci, j, w)
        return 3, fa, ja * w + ia, fb, jb * w + ib, face, cj * w + ci
    f2, i2, j2 = _fold(face, i, j, w) if (oi or oj) else (face, i, j)
    return 1, f2, j2 * w + i2, 0, 0, 0, 0


@_inline
def _seamless_tap(data, offsets, ints, fs, face, level, i, j, w):
    """One tap (i, j) of a seamless cube, folded across an edge where it leaves the face
    (§8.13.1; a corner texel is the mean of the three real ones)."""
    n, fa, ra, fb, rb, fc, rc = _seamless_plan(face, i, j, w)
    tau = _texel(data, offsets, fs, fa * ints[I_NLEVELS] + level, ra)
    for m in range(1, n):
        f, r = (fb, rb) if m == 1 else (fc, rc)
        x = _texel(data, offsets, fs, f * ints[I_NLEVELS] + level, r)
        tau = (tau[0] + x[0], tau[1] + x[1], tau[2] + x[2], tau[3] + x[3])
    if n == 3:
        three = np.float32(3)
        tau = (tau[0] / three, tau[1] / three, tau[2] / three, tau[3] / three)
    return tau


@njit
def _texel_space(x, size, offset):
    """filter_reference._texel_space: x * size (NaN x reads as 0), clamped to +-2**30, plus
    the texel offset."""
    if x != x:
        x = np.float32(0)
    u = x * np.float32(size)
    lim = np.float32(2.0 ** 30)
    u = min(max(u, -lim), lim)
    return u + np.float32(offset) if offset != 0 else u


@njit
def _level_plan(u, v, linear, clamp_nearest, w, h):
    """(i0, j0, alpha, beta, taps) of one level: NEAREST takes the one texel (floor u,
    floor v), clamped on a seamless cube; LINEAR the 4 of eq. 8.11 from (i0, j0)."""
    if not linear:
        i, j = np.int64(math.floor(u)), np.int64(math.floor(v))
        if clamp_nearest:
            i, j = min(max(i, 0), w - 1), min(max(j, 0), h - 1)
        return i, j, np.float32(0), np.float32(0), 1
    u0, v0 = u - np.float32(0.5), v - np.float32(0.5)
    fu, fv = np.float32(math.floor(u0)), np.float32(math.floor(v0))
    return np.int64(fu), np.int64(fv), u0 - fu, v0 - fv, 4


@_inline
def _sample_level(data, offsets, sizes, ints, fs, face, level, s, t, linear):
    """tau of one level (§8.14.2 NEAREST, or LINEAR: eq. 8.11 summed t00, t10, t01, t11).

    Taps wrap per Table 8.20, or on a seamless cube fold across the edges; off a seamless
    cube, the (up to) four texel loads are issued together, so their cache misses overlap.
    """
    one = np.float32(1)
    w, h = sizes[level, 0], sizes[level, 1]
    seamless = ints[I_CUBE] == 1 and ints[I_SEAMLESS] == 1
    i0, j0, a, b, taps = _level_plan(_texel_space(s, w, ints[I_DU]), _texel_space(t, h, ints[I_DV]),
                                     linear, seamless, w, h)
    w00, w10, w01, w11 = (one - a) * (one - b), a * (one - b), (one - a) * b, a * b
    # a seamless tap folds only off the face: a footprint inside it is a plain 2D one
    inside = 0 <= i0 and i0 + taps // 4 < w and 0 <= j0 and j0 + taps // 4 < h
    if not seamless or inside:
        image = face * ints[I_NLEVELS] + level
        r00, r10, r01, r11 = _wrapped_rows(i0, j0, w, h, ints[I_WS], ints[I_WT])
        t00 = _texel(data, offsets, fs, image, r00)
        if taps == 1:
            return t00
        t10 = _texel(data, offsets, fs, image, r10)
        t01 = _texel(data, offsets, fs, image, r01)
        t11 = _texel(data, offsets, fs, image, r11)
        return (w00 * t00[0] + w10 * t10[0] + w01 * t01[0] + w11 * t11[0],
                w00 * t00[1] + w10 * t10[1] + w01 * t01[1] + w11 * t11[1],
                w00 * t00[2] + w10 * t10[2] + w01 * t01[2] + w11 * t11[2],
                w00 * t00[3] + w10 * t10[3] + w01 * t01[3] + w11 * t11[3])
    tau = (a, a, a, a)
    for k in range(taps):
        di, dj = k & 1, k >> 1
        x = _seamless_tap(data, offsets, ints, fs, face, level, i0 + di, j0 + dj, w)
        if taps == 1:
            tau = x
        else:
            wk = w11 if k == 3 else (w01 if k == 2 else (w10 if k == 1 else w00))
            tau = ((wk * x[0], wk * x[1], wk * x[2], wk * x[3]) if k == 0 else
                   (tau[0] + wk * x[0], tau[1] + wk * x[1], tau[2] + wk * x[2], tau[3] + wk * x[3]))
    return tau


@njit
def _mip_plan(ints, fs, lam):
    """lod.mip_plan for one lambda (§8.14.3): (linear, d1, d2, frac)."""
    base, q, mn = ints[I_BASE], ints[I_Q], ints[I_MIN]
    mag = lam <= fs[F_C]
    filt = ints[I_MAG] if mag else mn
    linear = filt == LINEAR or filt == LINEAR_MIPMAP_NEAREST or filt == LINEAR_MIPMAP_LINEAR
    safe = min(max(lam, np.float32(0)), np.float32(q + 1))
    d1, d2, frac = base, base, np.float32(0)
    if mn == NEAREST_MIPMAP_NEAREST or mn == LINEAR_MIPMAP_NEAREST:
        if not (mag or lam <= np.float32(0.5)):
            d1 = min(base + np.int64(math.ceil(np.float64(safe) + 0.5)) - 1, q)   # exact, as mip_plan
            d2 = d1
    elif (mn == NEAREST_MIPMAP_LINEAR or mn == LINEAR_MIPMAP_LINEAR) and not mag:
        if np.float32(base) + lam >= np.float32(q):
            d1, d2 = q, q
        else:
            fl = np.float32(math.floor(safe))
            d1 = base + np.int64(fl)
            d2 = d1 + 1
            frac = lam - fl
    return linear, d1, d2, frac


@_inline
def filtered(data, offsets, sizes, ints, fs, face, s, t, lam):
    """tau at lambda: the level plan of lod.mip_plan (§8.14.3), one level or two blended."""
    linear, d1, d2, frac = _mip_plan(ints, fs, lam)
    g = np.float32(1) - frac
    tau = (frac, frac, frac, frac)
    for n in range(1 if d1 == d2 else 2):
        x = _sample_level(data, offsets, sizes, ints, fs, face, d2 if n else d1, s, t, linear)
        tau = x if n == 0 else (g * tau[0] + frac * x[0], g * tau[1] + frac * x[1],
                                g * tau[2] + frac * x[2], g * tau[3] + frac * x[3])
    return tau


@njit
def _div(a, b):
    """IEEE a / b without numba's ZeroDivisionError."""
    if b == 0:
        if a != a or a == 0:
            return np.float32(np.nan)
        return np.float32(math.copysign(math.inf, a) * math.copysign(1.0, b))
    return a / b


@njit
def _exact_log2(x):
    """lod.log2 (exact): float32 log2, correctly rounded from float64."""
    if x == 0:
        return np.float32(-math.inf)
    if x < 0 or x != x:
        return np.float32(np.nan)
    return np.float32(math.log2(np.float64(x)))


@njit
def _log2(rho, approximate):
    """lod.log2: log2(rho), or llvmpipe's 0.5 * fastlog2(rho * rho) when ``approximate``."""
    if not approximate:
        return _exact_log2(rho)
    x = rho * rho
    if x > 0 and x < math.inf:
        m, e = math.frexp(x)
        return np.float32(0.5) * (np.float32(e - 1) + (np.float32(m) * np.float32(2) - np.float32(1)))
    return np.float32(0.5) * _exact_log2(x)


@njit
def _flush(x):
    return np.float32(math.copysign(0.0, x)) if abs(x) < np.float32(1.1754944e-38) else x


@njit
def _face(r0, r1, r2):
    a0, a1, a2 = abs(r0), abs(r1), abs(r2)
    ax = 0 if (a0 > a1 and a0 > a2) else (1 if a1 > a2 else 2)
    v = r0 if ax == 0 else (r1 if ax == 1 else r2)
    return 2 * ax + (1 if math.copysign(1.0, v) < 0 else 0)


@njit
def _unit(q):
    return q if (q == q and abs(q) < math.inf) else np.float32(0)


@njit
def _cube_st(r0, r1, r2):
    """Table 8.19 for one direction: (face, |ma|, sc/|ma|, tc/|ma|, s, t)."""
    half, one = np.float32(0.5), np.float32(1)
    r0, r1, r2 = _flush(r0), _flush(r1), _flush(r2)
    face = _face(r0, r1, r2)
    ama = abs(_pick(r0, r1, r2, MA_AXIS[face]) * np.float32(MA_SIGN[face]))
    qs = _unit(_div(_pick(r0, r1, r2, SC_AXIS[face]) * np.float32(SC_SIGN[face]), ama))
    qt = _unit(_div(_pick(r0, r1, r2, TC_AXIS[face]) * np.float32(TC_SIGN[face]), ama))
    return face, ama, qs, qt, (qs + one) * half, (qt + one) * half


@njit
def _cube_d(face, ama, qs, qt, g0, g1, g2):
    """(ds, dt) of a direction change (g0, g1, g2) on ``face``: the quotient rule."""
    half = np.float32(0.5)
    dma = _pick(g0, g1, g2, MA_AXIS[face]) * np.float32(MA_SIGN[face])
    ds = _div(_pick(g0, g1, g2, SC_AXIS[face]) * np.float32(SC_SIGN[face]) - qs * dma, ama) * half
    dt = _div(_pick(g0, g1, g2, TC_AXIS[face]) * np.float32(TC_SIGN[face]) - qt * dma, ama) * half
    return ds, dt


@njit
def _footprint(wb, hb, aniso, dsdx, dtdx, dsdy, dtdy):
    """(rho, taps, ds, dt) from the (s, t) derivatives and the base level's size (eq. 8.7-8.9
    and anisotropy: ``taps`` samples along the major axis (ds, dt), rho of each one)."""
    one = np.float32(1)
    dudx, dvdx, dudy, dvdy = dsdx * wb, dtdx * hb, dsdy * wb, dtdy * hb
    px = np.float32(math.sqrt(dudx * dudx + dvdx * dvdx))
    py = np.float32(math.sqrt(dudy * dudy + dvdy * dvdy))
    major_x = px > py
    pmax, pmin = (px, py) if major_x else (py, px)
    rho, taps = pmax, one
    if aniso > 1:
        cap = np.float32(aniso)
        if pmax > 0:
            ratio = np.float32(np.ceil(_div(pmax, pmin)))
            taps = cap if ratio > cap else ratio
            if taps != taps:
                taps = one
        rho = pmax / taps
    ds, dt = (dsdx, dtdx) if major_x else (dsdy, dtdy)
    return rho, taps, ds, dt


@njit
def _scale_factor(wb, hb, aniso, approximate, dsdx, dtdx, dsdy, dtdy):
    """(lambda_base, taps, ds, dt): :func:`_footprint` and log2 of its rho."""
    rho, taps, ds, dt = _footprint(wb, hb, aniso, dsdx, dtdx, dsdy, dtdy)
    return _log2(rho, approximate), taps, ds, dt


@_inline
def _lambda(sizes, ints, dsdx, dtdx, dsdy, dtdy):
    """:func:`_scale_factor` on the base level of ``sizes``."""
    base = ints[I_BASE]
    return _scale_factor(np.float32(sizes[base, 0]), np.float32(sizes[base, 1]), ints[I_ANISO],
                         ints[I_APPROX] == 1, dsdx, dtdx, dsdy, dtdy)


@njit
def _final_lambda(fs, lam_base, bias):
    """Eq. 8.6: lambda_base (NaN reads as 0) plus the clamped total bias, clamped to the lods."""
    if lam_base != lam_base:
        lam_base = np.float32(0)
    b = fs[F_BIAS] + bias
    b = min(max(b, np.float32(-MAX_TEXTURE_LOD_BIAS)), np.float32(MAX_TEXTURE_LOD_BIAS))
    if b != b:
        b = np.float32(0)
    return min(max(lam_base + b, fs[F_MINLOD]), fs[F_MAXLOD])


@_inline
def _finish(data, offsets, sizes, ints, fs, face, s, t, lam_base, taps, ds, dt, bias):
    """Eq. 8.6 (bias, clamps) and the filter; ``taps`` > 1 sums N lookups along (ds, dt) / N."""
    ints, fs = _state(ints, fs)
    half, one, z = np.float32(0.5), np.float32(1), np.float32(0)
    lam = _final_lambda(fs, lam_base, bias)
    single = taps == one
    tau = (z, z, z, z)
    for i in range(1, np.int64(taps) + 1):
        off = np.float32(i) / (taps + one) - half
        sk, tk = (s, t) if single else (s + off * ds, t + off * dt)
        x = filtered(data, offsets, sizes, ints, fs, face, sk, tk, lam)
        tau = x if single else (tau[0] + x[0], tau[1] + x[1], tau[2] + x[2], tau[3] + x[3])
    if not single:
        tau = (tau[0] / taps, tau[1] / taps, tau[2] / taps, tau[3] / taps)
    return tau


@_inline
def tex2d_lod(data, offsets, sizes, ints, fs, s, t, lod, bias):
    """textureLod(sampler2D, (s, t), lod) + bias: the RGBA 4-tuple."""
    z = np.float32(0)
    return _finish(data, offsets, sizes, ints, fs, 0, s, t, lod, np.float32(1), z, z, bias)


@_inline
def tex2d_grad(data, offsets, sizes, ints, fs, s, t, dsdx, dtdx, dsdy, dtdy, bias):
    """textureGrad(sampler2D, (s, t), (dsdx, dtdx), (dsdy, dtdy)) + bias: the RGBA 4-tuple."""
    lam_base, taps, ds, dt = _lambda(sizes, ints, dsdx, dtdx, dsdy, dtdy)
    return _finish(data, offsets, sizes, ints, fs, 0, s, t, lam_base, taps, ds, dt, bias)


@_inline
def cube_lod(data, offsets, sizes, ints, fs, r0, r1, r2, lod, bias):
    """textureLod(samplerCube, r, lod) + bias: the RGBA 4-tuple."""
    face, _, _, _, s, t = _cube_st(r0, r1, r2)
    z = np.float32(0)
    return _finish(data, offsets, sizes, ints, fs, face, s, t, lod, np.float32(1), z, z, bias)


@_inline
def cube_grad(data, offsets, sizes, ints, fs, r0, r1, r2, x0, x1, x2, y0, y1, y2, bias):
    """textureGrad(samplerCube, r, x, y) + bias (derivatives of r, quotient rule): RGBA 4-tuple."""
    face, ama, qs, qt, s, t = _cube_st(r0, r1, r2)
    dsdx, dtdx = _cube_d(face, ama, qs, qt, x0, x1, x2)
    dsdy, dtdy = _cube_d(face, ama, qs, qt, y0, y1, y2)
    lam_base, taps, ds, dt = _lambda(sizes, ints, dsdx, dtdx, dsdy, dtdy)
    return _finish(data, offsets, sizes, ints, fs, face, s, t, lam_base, taps, ds, dt, bias)


# The kernels read scalars only (no row views: a view per lookup costs reference counting).

@njit_parallel
def _kernel_2d_lod(data, offsets, sizes, ints, fs, c, lods, grads, bias, out):
    ints, fs = _state(ints, fs)
    for k in prange(c.shape[0]):
        out[k, 0], out[k, 1], out[k, 2], out[k, 3] = tex2d_lod(
            data, offsets, sizes, ints, fs, c[k, 0], c[k, 1], lods[k], bias[k])


@njit_parallel
def _kernel_2d_grad(data, offsets, sizes, ints, fs, c, lods, g, bias, out):
    ints, fs = _state(ints, fs)
    for k in prange(c.shape[0]):
        out[k, 0], out[k, 1], out[k, 2], out[k, 3] = tex2d_grad(
            data, offsets, sizes, ints, fs, c[k, 0], c[k, 1], g[k, 0], g[k, 1], g[k, 2], g[k, 3], bias[k])


@njit_parallel
def _kernel_cube_lod(data, offsets, sizes, ints, fs, c, lods, grads, bias, out):
    ints, fs = _state(ints, fs)
    for k in prange(c.shape[0]):
        out[k, 0], out[k, 1], out[k, 2], out[k, 3] = cube_lod(
            data, offsets, sizes, ints, fs, c[k, 0], c[k, 1], c[k, 2], lods[k], bias[k])


@njit_parallel
def _kernel_cube_grad(data, offsets, sizes, ints, fs, c, lods, g, bias, out):
    ints, fs = _state(ints, fs)
    for k in prange(c.shape[0]):
        out[k, 0], out[k, 1], out[k, 2], out[k, 3] = cube_grad(
            data, offsets, sizes, ints, fs, c[k, 0], c[k, 1], c[k, 2], g[k, 0], g[k, 1], g[k, 2],
            g[k, 3], g[k, 4], g[k, 5], bias[k])


@_inline
def _wrap_fast(i, size, repeat):
    """:func:`_wrap` for REPEAT (``repeat``) or CLAMP_TO_EDGE, in line (i is off [0, size))."""
    if repeat:
        if -size <= i < 0:
            return i + size
        if size <= i < 2 * size:
            return i - size
        return i % size
    return min(max(i, 0), size - 1)


@_inline
def _bilinear_fast(data, offsets, sizes, level, s, t, rs, rt):
    """:func:`_sample_level` (LINEAR, 2D, REPEAT / CLAMP_TO_EDGE) with s, t already NaN-free."""
    one, half = np.float32(1), np.float32(0.5)
    lim = np.float32(2.0 ** 30)
    lv = np.uint64(level)                       # unsigned: no negative-index wraparound
    w, h = sizes[lv, 0], sizes[lv, 1]
    u = min(max(s * np.float32(w), -lim), lim)
    v = min(max(t * np.float32(h), -lim), lim)
    u0, v0 = u - half, v - half
    fu, fv = np.float32(math.floor(u0)), np.float32(math.floor(v0))
    i0, j0 = np.int64(fu), np.int64(fv)
    a, b = u0 - fu, v0 - fv
    if 0 <= i0 and i0 + 1 < w:
        ia, ib = i0, i0 + 1
    else:
        ia, ib = _wrap_fast(i0, w, rs), _wrap_fast(i0 + 1, w, rs)
    if 0 <= j0 and j0 + 1 < h:
        ja, jb = j0 * w, (j0 + 1) * w
    else:
        ja, jb = _wrap_fast(j0, h, rt) * w, _wrap_fast(j0 + 1, h, rt) * w
    off = offsets[lv]
    # unsigned (the rows are in range): no negative-index wraparound on the loads
    p00, p10 = np.uint64(off + ja + ia), np.uint64(off + ja + ib)
    p01, p11 = np.uint64(off + jb + ia), np.uint64(off + jb + ib)
    w00, w10, w01, w11 = (one - a) * (one - b), a * (one - b), (one - a) * b, a * b
    return (w00 * data[p00, 0] + w10 * data[p10, 0] + w01 * data[p01, 0] + w11 * data[p11, 0],
            w00 * data[p00, 1] + w10 * data[p10, 1] + w01 * data[p01, 1] + w11 * data[p11, 1],
            w00 * data[p00, 2] + w10 * data[p10, 2] + w01 * data[p01, 2] + w11 * data[p11, 2],
            w00 * data[p00, 3] + w10 * data[p10, 3] + w01 * data[p01, 3] + w11 * data[p11, 3])


@_inline
def _fast_lod_plan(sizes, ints, fs, dsdx, dtdx, dsdy, dtdy, bias, last_rho, last_log):
    """The level plan of the fast lookups: :func:`_scale_factor`, :func:`_log2` (exact),
    :func:`_final_lambda` and :func:`_mip_plan` for LINEAR on both sides of the threshold,
    in line. Returns (d1, d2, frac, taps, ds, dt, last_rho, last_log).

    ``(last_rho, last_log)``: the rho and log2(rho) of an earlier lookup (NaN: none), reused
    when rho repeats (derivatives are constant over a quad or an affine triangle): the same
    float32 value, so the same lambda.
    """
    z = np.float32(0)
    base, q = ints[I_BASE], ints[I_Q]
    # _scale_factor, with _log2 (exact) of a repeated rho reused
    rho, taps, ds, dt = _footprint(np.float32(sizes[base, 0]), np.float32(sizes[base, 1]), ints[I_ANISO],
                                   dsdx, dtdx, dsdy, dtdy)
    if rho == 0:
        lam = np.float32(-math.inf)
    elif rho < 0 or rho != rho:
        lam = np.float32(np.nan)
    elif rho == last_rho:
        lam = last_log
    else:
        lam = np.float32(math.log2(np.float64(rho)))   # correctly rounded, as _exact_log2
        last_rho, last_log = rho, lam
    lam = _final_lambda(fs, lam, bias)
    # _mip_plan (the filter is LINEAR on both sides of the threshold)
    d1, d2, frac = base, base, z
    if ints[I_MIN] == LINEAR_MIPMAP_LINEAR and not (lam <= fs[F_C]):
        if np.float32(base) + lam >= np.float32(q):
            d1, d2 = q, q
        else:
            fl = np.float32(math.floor(min(max(lam, z), np.float32(q + 1))))
            d1 = base + np.int64(fl)
            d2 = d1 + 1
            frac = lam - fl
    return d1, d2, frac, taps, ds, dt, last_rho, last_log


@_inline
def tex2d_grad_fast(data, offsets, sizes, ints, fs, s, t, dsdx, dtdx, dsdy, dtdy, bias, last_rho, last_log):
    """:func:`tex2d_grad` specialised (see :func:`fast_2d_grad_applies`): a 2D texture,
    REPEAT / CLAMP_TO_EDGE on both axes, exact log2, LINEAR magnification, LINEAR or
    LINEAR_MIPMAP_LINEAR minification, any anisotropy. Every tap is bilinear (one or two
    levels). The float32 operations are those of :func:`_finish`, :func:`filtered` and
    :func:`_sample_level`, in the same order, in line; the level plan is
    :func:`_fast_lod_plan`'s. Returns RGBA and the (rho, log2 rho) to pass on.
    """
    one, z, half = np.float32(1), np.float32(0), np.float32(0.5)
    d1, d2, frac, taps, ds, dt, last_rho, last_log = _fast_lod_plan(
        sizes, ints, fs, dsdx, dtdx, dsdy, dtdy, bias, last_rho, last_log)
    # _finish: ``taps`` samples along (ds, dt), each filtered / _sample_level
    rs, rt = ints[I_WS] == REPEAT, ints[I_WT] == REPEAT
    single = taps == one
    a0 = a1 = a2 = a3 = z
    for i in range(1, np.int64(taps) + 1):
        off = np.float32(i) / (taps + one) - half
        sk, tk = (s, t) if single else (s + off * ds, t + off * dt)
        if sk != sk:                                    # _texel_space: NaN reads as 0
            sk = z
        if tk != tk:
            tk = z
        x0, x1, x2, x3 = _bilinear_fast(data, offsets, sizes, d1, sk, tk, rs, rt)
        if d1 != d2:
            y0, y1, y2, y3 = _bilinear_fast(data, offsets, sizes, d2, sk, tk, rs, rt)
            gf = one - frac
            x0, x1 = gf * x0 + frac * y0, gf * x1 + frac * y1
            x2, x3 = gf * x2 + frac * y2, gf * x3 + frac * y3
        if single:
            return x0, x1, x2, x3, last_rho, last_log
        a0, a1, a2, a3 = a0 + x0, a1 + x1, a2 + x2, a3 + x3
    return a0 / taps, a1 / taps, a2 / taps, a3 / taps, last_rho, last_log


@_inline
def cube_grad_fast(data, offsets, sizes, ints, fs, r0, r1, r2, x0, x1, x2, y0, y1, y2, bias):
    """:func:`cube_grad` specialised (see :func:`fast_cube_grad_applies`): a seamless cube,
    exact log2, LINEAR magnification, LINEAR or LINEAR_MIPMAP_LINEAR minification, any
    anisotropy. The level plan is :func:`_fast_lod_plan`'s; the taps are :func:`_finish`'s
    and :func:`filtered`'s, in the same order, each level by :func:`_sample_level`."""
    one, z, half = np.float32(1), np.float32(0), np.float32(0.5)
    nan = np.float32(np.nan)
    face, ama, qs, qt, s, t = _cube_st(r0, r1, r2)
    dsdx, dtdx = _cube_d(face, ama, qs, qt, x0, x1, x2)
    dsdy, dtdy = _cube_d(face, ama, qs, qt, y0, y1, y2)
    d1, d2, frac, taps, ds, dt, _, _ = _fast_lod_plan(sizes, ints, fs, dsdx, dtdx, dsdy, dtdy, bias, nan, nan)
    single = taps == one
    a0 = a1 = a2 = a3 = z
    for i in range(1, np.int64(taps) + 1):
        off = np.float32(i) / (taps + one) - half
        sk, tk = (s, t) if single else (s + off * ds, t + off * dt)
        c0, c1, c2, c3 = _sample_level(data, offsets, sizes, ints, fs, face, d1, sk, tk, True)
        if d1 != d2:
            e0, e1, e2, e3 = _sample_level(data, offsets, sizes, ints, fs, face, d2, sk, tk, True)
            gf = one - frac
            c0, c1 = gf * c0 + frac * e0, gf * c1 + frac * e1
            c2, c3 = gf * c2 + frac * e2, gf * c3 + frac * e3
        if single:
            return c0, c1, c2, c3
        a0, a1, a2, a3 = a0 + c0, a1 + c1, a2 + c2, a3 + c3
    return a0 / taps, a1 / taps, a2 / taps, a3 / taps


@njit_parallel
def _kernel_cube_grad_fast(data, offsets, sizes, ints, fs, c, lods, g, bias, out):
    """:func:`_kernel_cube_grad` for the states of :func:`fast_cube_grad_applies`."""
    for k in prange(c.shape[0]):
        out[k, 0], out[k, 1], out[k, 2], out[k, 3] = cube_grad_fast(
            data, offsets, sizes, ints, fs, c[k, 0], c[k, 1], c[k, 2], g[k, 0], g[k, 1], g[k, 2],
            g[k, 3], g[k, 4], g[k, 5], bias[k])


def fast_cube_grad_applies(ints) -> bool:
    """Whether this sampler state is one :func:`cube_grad_fast` handles."""
    return (ints[I_CUBE] == 1 and ints[I_SEAMLESS] == 1 and ints[I_APPROX] == 0
            and ints[I_MAG] == LINEAR and ints[I_MIN] in (LINEAR, LINEAR_MIPMAP_LINEAR)
            and ints[I_DU] == 0 and ints[I_DV] == 0)


#: Lookups per serial run of :func:`_kernel_2d_grad_fast` (its prange goes over runs).
_FAST_CHUNK = 512


@njit_parallel
def _kernel_2d_grad_fast(data, offsets, sizes, ints, fs, c, lods, g, bias, out):
    """:func:`_kernel_2d_grad` for the states of :func:`fast_2d_grad_applies`: runs of
    :func:`tex2d_grad_fast`, each passing its log2 on to the next."""
    n = c.shape[0]
    for chunk in prange((n + _FAST_CHUNK - 1) // _FAST_CHUNK):
        last_rho, last_log = np.float32(np.nan), np.float32(np.nan)
        for kk in range(chunk * _FAST_CHUNK, min(n, (chunk + 1) * _FAST_CHUNK)):
            k = np.uint64(kk)                       # unsigned: no negative-index wraparound
            out[k, 0], out[k, 1], out[k, 2], out[k, 3], last_rho, last_log = tex2d_grad_fast(
                data, offsets, sizes, ints, fs, c[k, 0], c[k, 1], g[k, 0], g[k, 1], g[k, 2], g[k, 3],
                bias[k], last_rho, last_log)


def fast_2d_grad_applies(ints) -> bool:
    """Whether this sampler state is one :func:`tex2d_grad_fast` handles."""
    return (ints[I_CUBE] == 0 and ints[I_APPROX] == 0
            and ints[I_WS] in (REPEAT, CLAMP_TO_EDGE) and ints[I_WT] in (REPEAT, CLAMP_TO_EDGE)
            and ints[I_MAG] == LINEAR and ints[I_MIN] in (LINEAR, LINEAR_MIPMAP_LINEAR)
            and ints[I_DU] == 0 and ints[I_DV] == 0)


def sample_kernel(data, offsets, sizes, ints, fs, coords, lods, grads, bias, out):
    """Every lookup of ``filter_reference.sample`` into ``out``; grads (n, 2 dim) = [dPdx, dPdy],
    or (0, 0) for explicit lods. Runs the kernel of this call's kind (2D or cube, lod or grad)."""
    explicit, cube = grads.shape[0] == 0, coords.shape[1] == 3
    kernel = ((_kernel_cube_lod if explicit else
               (_kernel_cube_grad_fast if fast_cube_grad_applies(ints) else _kernel_cube_grad)) if cube else
              (_kernel_2d_lod if explicit else
               (_kernel_2d_grad_fast if fast_2d_grad_applies(ints) else _kernel_2d_grad)))
    kernel(data, offsets, sizes, ints, fs, coords, lods, grads, bias, out)
