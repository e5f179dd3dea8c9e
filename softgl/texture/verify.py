"""dEQP-style texture lookup verifier: is a result within what GL allows?

``verify(s, P, result, lod=... | dPdx=..., dPdy=...)`` takes a bound ``sampler2D`` or
``samplerCube``, the lookup coordinates and a ``result`` (..., 4) produced by any
implementation (a GPU, Mesa llvmpipe, user code) and decides per element whether that
result lies inside the set of values a conforming implementation may return, in the spirit
of dEQP's ``tcuTexLookupVerifier``. The set is bounded by an envelope built from softgl's
numpy reference path (``filter_reference``, never the numba kernels) evaluated at perturbed
inputs:

* coordinates (GL 4.6 §8.14.2, §8.15): u, v of every level used are shifted by
  +-``coord_err`` texels of *that* level (default 2**-8, 8 subtexel bits), at the four
  corners of that box plus the exact point. NEAREST is a step function and the box is
  narrower than a texel, so the corners reach every texel the box touches.
* cube maps (§8.13, Table 8.19): the same shift is applied to the face's (s, t) and the
  shifted point is turned back into a direction and face-selected again, so lookups on or
  near an edge (a tie between major axes) may come from the neighbouring face.
* level of detail (§8.14.1, eq. 8.6): lambda_base (the explicit ``lod`` or log2 rho from the
  derivatives) is widened to [lambda_base - lod_err, lambda_base + lod_err] before the bias
  and the [min_lod, max_lod] clamp (default 0.25, covering the approximate LOD of drivers).
  As in dEQP, the magnification filter (§8.15) is allowed where the lower bound is <= the
  threshold c and the minification filter where the upper bound is > c; the minification
  level choice (§8.14.3) is evaluated at both bounds, at the integers between them (the
  kinks of *_MIPMAP_LINEAR) and on both sides of every d + 1/2 (the level steps of
  *_MIPMAP_NEAREST), over the whole widened range. The threshold c is, by default, either
  the sampler's (0.5 for mag LINEAR with min NEAREST_MIPMAP_*, §8.15) or 0, the value Mesa
  llvmpipe and other drivers use: with c = 0.5 alone, llvmpipe's minified NEAREST lookups at
  0 < lambda <= 0.25 would be rejected (near lambda = 0.5 the LOD bound alone covers them).
  ``mag_threshold=`` pins c.
* weights: bilinear results are widened by 2**-weight_bits times the per-channel range of
  the four taps (eq. 8.11 weights, and the kink at a texel centre that the corners of the
  coordinate box can miss), and the level blend weight frac by +-2**-weight_bits.
* colour: the envelope is finally widened by ``color_tol`` (default 1/255 + 1e-6).

A channel passes if it lies in [lower, upper]. NaN: a NaN result fails unless a reference
candidate for that channel is NaN (the texture holds a NaN); such a channel accepts any
value. Anisotropic lookups (max_anisotropy > 1) average the per-tap envelopes with the
reference's own tap count and positions; an implementation that takes another number of
taps (the extension allows it) may be rejected.

The sampler's ``lookups`` counter is not changed by the verification.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..enums import LINEAR
from . import cube_faces, filter_reference, lod as lodmod
from .lookup import check_sampler, coordinates, per_element

F32 = np.float32
_INF = np.inf


@dataclass(frozen=True)
class VerifyResult:
    """Outcome of :func:`verify`, for the n = prod(batch shape) lookups, flattened.

    ok: bool, True if every element passed. bad: (k,) int64 flat indices of the failing
    elements. lower, upper: (n, 4) float64 allowed range per channel (NaN where a reference
    candidate was NaN: any value is accepted there). coords: (n, 2|3) float32 P; got:
    (n, 4) float32 result; lod: (n, 2) float32 [lower, upper] lambda after bias and clamp.
    """

    ok: bool
    bad: np.ndarray
    lower: np.ndarray
    upper: np.ndarray
    coords: np.ndarray
    got: np.ndarray
    lod: np.ndarray

    def __bool__(self) -> bool:
        return self.ok

    def report(self, limit: int = 10) -> str:
        """A readable listing of up to ``limit`` failing elements (index, P, lambda range,
        expected [lower, upper] per channel and the result)."""
        n = len(self.got)
        if self.ok:
            return f"verify: all {n} lookups within bounds"
        lines = [f"verify: {len(self.bad)} of {n} lookups out of bounds"]
        for i in self.bad[:limit]:
            p = ", ".join(f"{x:.7g}" for x in self.coords[i])
            exp = ", ".join("any" if np.isnan(lo) else f"[{lo:.6g}, {hi:.6g}]"
                            for lo, hi in zip(self.lower[i], self.upper[i]))
            got = ", ".join(f"{x:.6g}" for x in self.got[i])
            lines.append(f"  [{i}] P=({p}) lambda in [{self.lod[i, 0]:.4g}, {self.lod[i, 1]:.4g}]"
                         f"\n      expected ({exp})\n      got      ({got})")
        if len(self.bad) > limit:
            lines.append(f"  ... and {len(self.bad) - limit} more")
        return "\n".join(lines)

    def __str__(self) -> str:
        return self.report()


# --------------------------------------------------------------------------- helpers

def _direction(face, s, t):
    """Inverse of eq. 8.1 with |ma| = 1: the direction of (s, t) on ``face`` (n, 3) float32."""
    n = len(face)
    r = np.zeros((n, 3), F32)
    rows = np.arange(n)
    with np.errstate(all="ignore"):
        r[rows, cube_faces.MA_AXIS[face]] = cube_faces.MA_SIGN[face]
        r[rows, cube_faces.SC_AXIS[face]] = cube_faces.SC_SIGN[face] * (F32(2) * s - F32(1))
        r[rows, cube_faces.TC_AXIS[face]] = cube_faces.TC_SIGN[face] * (F32(2) * t - F32(1))
    return r


def _tap_range(tex, smp, face, level, s, t, border):
    """Per-channel max - min of the four LINEAR taps of eq. 8.11 at (s, t), (n, 4)."""
    w, h = tex.sizes[level, 0], tex.sizes[level, 1]
    u, v = filter_reference.texel_space(s, w), filter_reference.texel_space(t, h)
    with np.errstate(all="ignore"):
        i0 = np.floor(u - F32(0.5)).astype(np.int64)
        j0 = np.floor(v - F32(0.5)).astype(np.int64)
    taps = np.stack([filter_reference.tap(tex, smp, face, level, i0 + di, j0 + dj, w, h, border)
                     for di, dj in ((0, 0), (1, 0), (0, 1), (1, 1))])
    with np.errstate(all="ignore"):
        return taps.max(axis=0) - taps.min(axis=0)      # NaN taps: NaN (reference is NaN)


class _Env:
    """Running per-channel min/max of candidates, with a NaN flag (float64)."""

    def __init__(self, n):
        self.lo = np.full((n, 4), _INF)
        self.hi = np.full((n, 4), -_INF)
        self.nan = np.zeros((n, 4), bool)

    def add(self, lo, hi, use=None):
        lo, hi = np.asarray(lo, np.float64), np.asarray(hi, np.float64)
        nan = np.isnan(lo) | np.isnan(hi)
        if use is not None:
            keep = use[:, None]
            lo, hi, nan = np.where(keep, lo, _INF), np.where(keep, hi, -_INF), nan & keep
        self.lo = np.fmin(self.lo, lo)
        self.hi = np.fmax(self.hi, hi)
        self.nan |= nan


def _level_envelope(tex, smp, face, s, t, level, linear, border, coord_err, wprec):
    """Envelope (lo, hi) of one level's tau over the coordinate box (§8.14.2 / §8.15)."""
    env = _Env(len(s))
    w = tex.sizes[level, 0].astype(F32)
    h = tex.sizes[level, 1].astype(F32)
    ds, dt = F32(coord_err) / w, F32(coord_err) / h
    cube = tex.faces == 6
    for ks, kt in ((0, 0), (-1, -1), (1, -1), (-1, 1), (1, 1)):
        if ks == 0:
            f, ss, tt = face, s, t
        else:
            with np.errstate(all="ignore"):
                ss, tt = (s + F32(ks) * ds).astype(F32), (t + F32(kt) * dt).astype(F32)
            if cube:  # re-select the face: past an edge the neighbouring face wins
                f, ss, tt = cube_faces.face_coordinates(_direction(face, ss, tt))
            else:
                f = face
        tau = filter_reference.sample_level(tex, smp, f, level, ss, tt, linear, border)
        widen = np.where(linear[:, None], wprec * _tap_range(tex, smp, f, level, ss, tt, border), 0.0)
        env.add(tau - widen, tau + widen)
    return env


def _lambda_candidates(lo, hi, lod_err):
    """Both bounds, the integers and both sides of the half-integers inside [lo, hi]."""
    cands = [lo, hi]
    with np.errstate(all="ignore"):
        start = np.floor(np.where(np.isfinite(lo), lo, 0.0) * 2.0) / 2.0
        for m in range(1, int(np.ceil(2 * lod_err * 2)) + 3):
            p = start + m / 2.0
            for x in (p, np.nextafter(p.astype(F32), F32(np.inf)).astype(np.float64)):
                cands.append(np.clip(x, lo, hi))
    return cands


def _envelope(tex, smp, face, s, t, lo_lam, hi_lam, border, *, coord_err, lod_err, wprec, thresholds):
    """Envelope of the filtered lookup (§8.14-§8.15) at (face, s, t) for lambda in [lo, hi]."""
    n = len(s)
    env = _Env(n)
    q = filter_reference.last_level(tex, smp)
    c_min, c_max = thresholds
    base = np.full(n, smp.base_level, np.int64)
    mag = lo_lam <= c_max
    if mag.any():
        linear = np.full(n, smp.mag_filter == LINEAR)
        e = _level_envelope(tex, smp, face, s, t, base, linear, border, coord_err, wprec)
        env.add(e.lo, e.hi, mag)
        env.nan |= e.nan & mag[:, None]
    mini = hi_lam > c_min
    if not mini.any():
        return env
    cands = _lambda_candidates(lo_lam, hi_lam, lod_err) if smp.uses_mipmaps else [lo_lam]
    cache = {}
    for lam in cands:
        linear, d1, d2, frac = lodmod.mip_plan(lam, smp, q, magnification=False)
        envs = []
        for d in (d1, d2):
            key = d.tobytes()
            if key not in cache:
                cache[key] = _level_envelope(tex, smp, face, s, t, d, linear, border, coord_err, wprec)
            envs.append(cache[key])
        e1, e2 = envs
        blend = (d1 != d2)[:, None]
        for f in (np.clip(frac - wprec, 0, 1), np.clip(frac + wprec, 0, 1)):
            f = np.where(blend[:, 0], f, 0.0)[:, None]
            with np.errstate(all="ignore"):
                corners = [np.where(f == 0, a, (1 - f) * a + f * b)
                           for a in (e1.lo, e1.hi) for b in (e2.lo, e2.hi)]
                env.add(np.min(corners, axis=0), np.max(corners, axis=0), mini)
        env.nan |= (e1.nan | (e2.nan & blend)) & mini[:, None]
    return env


def _flat(name, value, batch, dim):
    a = np.asarray(value, np.float32)
    try:
        return np.ascontiguousarray(np.broadcast_to(a, batch + (dim,))).reshape(-1, dim)
    except ValueError:
        raise ValueError(f"{name}: shape {a.shape} does not broadcast against P {batch + (dim,)}") from None


# --------------------------------------------------------------------------- public

def verify(s, P, result, *, lod=None, dPdx=None, dPdy=None, bias=None,
           coord_err: float = 2.0 ** -8, lod_err: float = 0.25, weight_bits: int = 8,
           color_tol: float = 1.0 / 255 + 1e-6, mag_threshold=None) -> VerifyResult:
    """Check ``result`` of texture lookups against what GL 4.6 §8.13-§8.15 allows.

    s: a ``sampler2D`` or ``samplerCube``. P: (..., 2) float texture coordinates, or (..., 3)
    cube directions. result: (..., 4) float, the implementation's output for those lookups
    (same batch shape as P). Exactly one of ``lod`` (textureLod: (..., 1) array or float,
    lambda_base of §8.14.1) or the pair ``dPdx``, ``dPdy`` (textureGrad / implicit
    derivatives: arrays broadcasting to P's shape; cube: derivatives of the direction) must
    be given. ``bias``: the shader's LOD bias, (..., 1) array or float (default 0).

    Precision: ``coord_err`` texels of subtexel error per level (§8.14.2; 2**-8 = 8 bits),
    ``lod_err`` on lambda_base (§8.14.1), ``weight_bits`` of filtering weight precision
    (eq. 8.11 and the mip blend of §8.14.3), ``color_tol`` absolute per-channel tolerance.
    See the module docstring for how the envelope is built.

    Returns a :class:`VerifyResult` (flattened over the batch shape; ``bad`` holds flat
    indices). Raises TypeError / ValueError naming the argument on bad input. Does not
    change ``s.lookups``.
    """
    dim = check_sampler(s)
    Pf = coordinates("P", s, P)
    batch = Pf.shape[:-1]
    res = np.asarray(result)
    if res.dtype.kind not in "fiu":
        raise TypeError(f"result: expected a float array, got dtype {res.dtype}")
    if res.shape != batch + (4,):
        raise ValueError(f"result: expected shape {batch + (4,)} (P's batch shape + (4,)), got {res.shape}")
    if lod is not None and (dPdx is not None or dPdy is not None):
        raise ValueError("lod: give either lod (textureLod) or dPdx and dPdy (textureGrad), not both")
    if lod is None and dPdx is None and dPdy is None:
        raise ValueError("lod: missing; give lod=... (textureLod) or dPdx=..., dPdy=... (textureGrad)")
    if lod is None and (dPdx is None or dPdy is None):
        missing = "dPdx" if dPdx is None else "dPdy"
        raise ValueError(f"{missing}: missing; textureGrad needs both dPdx and dPdy")
    for name, v in (("coord_err", coord_err), ("lod_err", lod_err), ("color_tol", color_tol)):
        if not (np.isfinite(v) and v >= 0):
            raise ValueError(f"{name}: expected a finite number >= 0, got {v!r}")
    if isinstance(weight_bits, bool) or not isinstance(weight_bits, (int, np.integer)) or weight_bits < 1:
        raise ValueError(f"weight_bits: expected an integer >= 1, got {weight_bits!r}")

    saved = s.lookups
    try:
        return _verify(s, np.ascontiguousarray(Pf.reshape(-1, dim)), batch, dim,
                       res.reshape(-1, 4).astype(F32), lod, dPdx, dPdy, bias,
                       float(coord_err), float(lod_err), 2.0 ** -int(weight_bits), float(color_tol),
                       mag_threshold)
    finally:
        s.lookups = saved


def _verify(s, coords, batch, dim, got, lod_value, dPdx, dPdy, bias, coord_err, lod_err, wprec, tol,
            mag_threshold):
    tex, smp = s.texture, s.sampler
    n = len(coords)
    border = np.asarray(tex.format.decode_border(smp.border_color), F32)
    bias = np.zeros(n, F32) if bias is None else per_element("bias", bias, batch)
    face, st_s, st_t = filter_reference.face_and_st(tex, coords)
    taps = np.ones(n, F32)
    if lod_value is not None:
        lam_base = per_element("lod", lod_value, batch).astype(F32)
    else:
        dx, dy = _flat("dPdx", dPdx, batch, dim), _flat("dPdy", dPdy, batch, dim)
        if tex.faces == 6:
            (dsdx, dtdx), (dsdy, dtdy) = (cube_faces.face_derivatives(coords, d, face) for d in (dx, dy))
        else:
            dsdx, dtdx, dsdy, dtdy = dx[:, 0], dx[:, 1], dy[:, 0], dy[:, 1]
        w, h = F32(tex.sizes[smp.base_level, 0]), F32(tex.sizes[smp.base_level, 1])
        rho, taps, major_x = lodmod.scale_factor(dsdx * w, dtdx * h, dsdy * w, dtdy * h,
                                                 smp.max_anisotropy)
        lam_base = lodmod.log2(rho, smp.approximate_lod)
        dmaj_s, dmaj_t = np.where(major_x, dsdx, dsdy), np.where(major_x, dtdx, dtdy)
    with np.errstate(all="ignore"):
        nanlam = np.isnan(lam_base)
        lo_base = np.where(nanlam, F32(0), lam_base - F32(lod_err)).astype(F32)
        hi_base = np.where(nanlam, F32(0), lam_base + F32(lod_err)).astype(F32)
    lo_lam = lodmod.final_lambda(lo_base, smp, bias).astype(np.float64)
    hi_lam = lodmod.final_lambda(hi_base, smp, bias).astype(np.float64)
    cs = (0.0, float(smp.mag_threshold)) if mag_threshold is None else (float(mag_threshold),)
    kw = dict(coord_err=coord_err, lod_err=lod_err, wprec=wprec, thresholds=(min(cs), max(cs)))

    if int(taps.max(initial=1)) <= 1:
        env = _envelope(tex, smp, face, st_s, st_t, lo_lam, hi_lam, border, **kw)
        lower, upper, nan = env.lo, env.hi, env.nan
    else:  # anisotropic: mean of the per-tap envelopes (the reference's taps, §8.14.1 ext.)
        lower, upper = np.zeros((n, 4)), np.zeros((n, 4))
        nan = np.zeros((n, 4), bool)
        for k in range(1, int(taps.max()) + 1):
            use = taps >= k
            off = F32(k) / (taps + F32(1)) - F32(0.5)
            with np.errstate(all="ignore"):
                sk = np.where(taps == 1, st_s, st_s + off * dmaj_s).astype(F32)
                tk = np.where(taps == 1, st_t, st_t + off * dmaj_t).astype(F32)
            e = _envelope(tex, smp, face, sk, tk, lo_lam, hi_lam, border, **kw)
            lower += np.where(use[:, None], e.lo, 0.0)
            upper += np.where(use[:, None], e.hi, 0.0)
            nan |= e.nan & use[:, None]
        lower /= taps[:, None]
        upper /= taps[:, None]

    lower = np.where(nan, np.nan, lower - tol)
    upper = np.where(nan, np.nan, upper + tol)
    g = got.astype(np.float64)
    with np.errstate(invalid="ignore"):
        inside = (g >= lower) & (g <= upper)
    passed = (inside | nan).all(axis=1)
    bad = np.flatnonzero(~passed).astype(np.int64)
    lam = np.stack([lo_lam, hi_lam], axis=1).astype(F32)
    return VerifyResult(ok=bool(passed.all()), bad=bad, lower=lower, upper=upper,
                        coords=coords, got=got, lod=lam)


__all__ = ["verify", "VerifyResult"]
