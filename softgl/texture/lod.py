"""Level of detail and mip level choice, GL 4.6 §8.14.1 and §8.14.3 (reference path, numpy).

All float32. With u = s * w_base, v = t * h_base and their window derivatives:

    Px = sqrt(du/dx^2 + dv/dx^2),  Py = sqrt(du/dy^2 + dv/dy^2)        (eq. 8.7-8.9)
    rho = max(Px, Py), or with anisotropy (max_anisotropy > 1):
        N = min(ceil(Pmax / Pmin), floor(max_anisotropy)),  rho = Pmax / N
    lambda_base = log2(rho)         (or the explicit lod of textureLod)
    lambda' = lambda_base + clamp(lod_bias + bias, -MAX_TEXTURE_LOD_BIAS, +MAX...)
    lambda = clamp(lambda', min_lod, max_lod)                           (eq. 8.6)

A NaN lambda_base (NaN derivatives or lod) reads as 0. log2 is correctly rounded from
float64 in both paths. ``approximate`` (Sampler(approximate_lod=True)) computes lambda_base
as Mesa llvmpipe does: 0.5 * fastlog2(rho^2), with fastlog2(m 2**e) = e + (m - 1) for m in
[1, 2), the piecewise-linear log2 exact at powers of two (gallivm's lp_build_fast_log2;
lp_build_lod_selector in lp_bld_sample.c squares rho, takes fastlog2 and halves it).
Squaring first halves the error of the linear pieces: |0.5 fastlog2(rho^2) - log2(rho)|
<= 0.043, where fastlog2(rho) would be off by up to 0.086.

Each numpy function ``x`` has its scalar numba twin ``x_numba`` below it (one lookup's
values, the same float32 operations in the same order); the generated sampling kernels
(``specialize``) call the twins with the sampler state as literals.
"""
from __future__ import annotations

import math

import numpy as np

from ..enums import (LINEAR, LINEAR_MIPMAP_LINEAR, LINEAR_MIPMAP_NEAREST, NEAREST_MIPMAP_LINEAR,
                     NEAREST_MIPMAP_NEAREST)
from ..numba_config import njit
from .sampler import MAX_TEXTURE_LOD_BIAS, Sampler

F32 = np.float32


def fastlog2(x: np.ndarray) -> np.ndarray:
    """float32 e + (m - 1) for x = m * 2**e, m in [1, 2): log2 linear between powers of two,
    exact at them; log2's values for 0, inf, negative and NaN x."""
    with np.errstate(all="ignore"):
        m, e = np.frexp(x.astype(F32))        # x = m * 2**e, m in [0.5, 1)
        approx = (e - 1).astype(F32) + (m * F32(2) - F32(1))
        return np.where(np.isfinite(x) & (x > 0), approx, np.log2(x)).astype(F32)


@njit
def _exact_log2_numba(x):
    """float32 log2, correctly rounded from float64 (log2's values for 0, negative, NaN)."""
    if x == 0:
        return np.float32(-math.inf)
    if x < 0 or x != x:
        return np.float32(np.nan)
    return np.float32(math.log2(np.float64(x)))


def log2(rho: np.ndarray, approximate: bool = False) -> np.ndarray:
    """lambda_base = log2(rho), float32 correctly rounded; ``approximate``: llvmpipe's
    0.5 * fastlog2(rho * rho) (see the module docstring)."""
    with np.errstate(all="ignore"):
        if not approximate:
            return np.log2(rho.astype(np.float64)).astype(F32)
        return (F32(0.5) * fastlog2((rho * rho).astype(F32))).astype(F32)


@njit
def log2_numba(rho, approximate):
    """:func:`log2` of one float32 rho."""
    if not approximate:
        return _exact_log2_numba(rho)
    x = rho * rho
    if x > 0 and x < math.inf:
        m, e = math.frexp(x)
        return np.float32(0.5) * (np.float32(e - 1) + (np.float32(m) * np.float32(2) - np.float32(1)))
    return np.float32(0.5) * _exact_log2_numba(x)


def scale_factor(dudx, dvdx, dudy, dvdy, max_anisotropy: float):
    """(rho, N, major_x) per lookup: eq. 8.7-8.9 with EXT_texture_filter_anisotropic.

    N is the float32 tap count (1 without anisotropy), ``major_x`` is True where the
    taps go along the x derivative (Px > Py), else along y.
    """
    with np.errstate(all="ignore"):
        px = np.sqrt(dudx * dudx + dvdx * dvdx)
        py = np.sqrt(dudy * dudy + dvdy * dvdy)
        major_x = px > py
        pmax, pmin = np.where(major_x, px, py), np.where(major_x, py, px)
        if max_anisotropy <= 1:
            return pmax, np.ones_like(pmax), major_x
        cap = F32(np.floor(max_anisotropy))
        n = np.where(pmax > 0, np.minimum(np.ceil(pmax / pmin), cap), F32(1)).astype(F32)
        n = np.where(np.isnan(n), F32(1), n)
        return (pmax / n).astype(F32), n, major_x


@njit
def scale_factor_numba(dudx, dvdx, dudy, dvdy, max_anisotropy):
    """:func:`scale_factor` of one lookup (float32 scalars): (rho, N, major_x)."""
    one = np.float32(1)
    px = np.float32(math.sqrt(dudx * dudx + dvdx * dvdx))
    py = np.float32(math.sqrt(dudy * dudy + dvdy * dvdy))
    major_x = px > py
    pmax, pmin = (px, py) if major_x else (py, px)
    if max_anisotropy <= 1:
        return pmax, one, major_x
    n = one
    if pmax > 0:
        ratio = np.float32(np.ceil(pmax / pmin))
        cap = np.float32(math.floor(max_anisotropy))
        n = cap if ratio > cap else ratio
        if n != n:
            n = one
    return pmax / n, n, major_x


def final_lambda(lam_base: np.ndarray, smp: Sampler, bias: np.ndarray) -> np.ndarray:
    """Eq. 8.6: add the clamped total bias, then clamp to [min_lod, max_lod]."""
    with np.errstate(all="ignore"):
        lam_base = np.where(np.isnan(lam_base), F32(0), lam_base)
        b = np.clip(F32(smp.lod_bias) + bias, F32(-MAX_TEXTURE_LOD_BIAS), F32(MAX_TEXTURE_LOD_BIAS))
        b = np.where(np.isnan(b), F32(0), b)
        lam = lam_base + b
        return np.minimum(np.maximum(lam, F32(smp.min_lod)), F32(smp.max_lod)).astype(F32)


@njit
def final_lambda_numba(lam_base, bias, lod_bias, min_lod, max_lod):
    """:func:`final_lambda` of one lookup; the sampler's lod_bias, min_lod, max_lod as float32."""
    if lam_base != lam_base:
        lam_base = np.float32(0)
    b = min(max(lod_bias + bias, np.float32(-MAX_TEXTURE_LOD_BIAS)), np.float32(MAX_TEXTURE_LOD_BIAS))
    if b != b:
        b = np.float32(0)
    return min(max(lam_base + b, min_lod), max_lod)


def mip_plan(lam: np.ndarray, smp: Sampler, q: int, magnification: bool = True):
    """§8.14.3 / §8.15: (linear, d1, d2, frac) per lookup.

    ``linear``: bilinear (else nearest) within a level; levels d1 and d2 are blended as
    (1 - frac) * tau(d1) + frac * tau(d2) (d1 = d2, frac = 0 for a single level). ``q``
    is the last usable level, min(base + levels - 1, max_level). ``magnification=False``
    plans the minification filter at every lambda (no test against c; for the verifier's
    bounds, which may be float64). frac has lam's dtype.
    """
    base = smp.base_level
    safe = np.clip(lam, F32(0), F32(q + 1))       # integer conversions only where used
    mag = lam <= F32(smp.mag_threshold) if magnification else np.zeros(lam.shape, bool)
    filt = np.where(mag, smp.mag_filter, smp.min_filter)
    linear = np.isin(filt, (LINEAR, LINEAR_MIPMAP_NEAREST, LINEAR_MIPMAP_LINEAR))
    d1 = np.full(lam.shape, base, np.int64)
    d2 = d1.copy()
    frac = np.zeros(lam.shape, lam.dtype)
    if smp.min_filter in (NEAREST_MIPMAP_NEAREST, LINEAR_MIPMAP_NEAREST):
        # ceil(lambda + 1/2) in float64, where the sum is exact (float32 would round at d + 1/2).
        near = np.minimum(base + np.ceil(safe.astype(np.float64) + 0.5).astype(np.int64) - 1, q)
        d1 = d2 = np.where(mag | (lam <= F32(0.5)), base, near)
    elif smp.min_filter in (NEAREST_MIPMAP_LINEAR, LINEAR_MIPMAP_LINEAR):
        # safe for lam: the same where minified (lam > c >= 0), and the verifier's rule below 0
        top = ~mag & (F32(base) + safe >= F32(q))
        fl = np.floor(safe)
        blend = ~mag & ~top
        d1 = np.where(top, q, np.where(blend, base + fl.astype(np.int64), base))
        d2 = np.where(blend, d1 + 1, d1)
        frac = np.where(blend, safe - fl, lam.dtype.type(0))
    return linear, d1, d2, frac


@njit
def mip_plan_numba(lam, min_filter, mag_filter, mag_threshold, base, q):
    """:func:`mip_plan` of one lambda, the sampler's filters, c and base level given."""
    mag = lam <= mag_threshold
    filt = mag_filter if mag else min_filter
    linear = filt == LINEAR or filt == LINEAR_MIPMAP_NEAREST or filt == LINEAR_MIPMAP_LINEAR
    safe = min(max(lam, np.float32(0)), np.float32(q + 1))
    d1, d2, frac = base, base, np.float32(0)
    if min_filter == NEAREST_MIPMAP_NEAREST or min_filter == LINEAR_MIPMAP_NEAREST:
        if not (mag or lam <= np.float32(0.5)):
            d1 = min(base + int(math.ceil(np.float64(safe) + 0.5)) - 1, q)
            d2 = d1
    elif (min_filter == NEAREST_MIPMAP_LINEAR or min_filter == LINEAR_MIPMAP_LINEAR) and not mag:
        if np.float32(base) + safe >= np.float32(q):
            d1, d2 = q, q
        else:
            fl = np.float32(math.floor(safe))
            d1 = base + int(fl)
            d2 = d1 + 1
            frac = safe - fl
    return linear, d1, d2, frac
