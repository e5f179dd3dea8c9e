"""The fast sampling path: one generated numba kernel per sampler state (GL 4.6 §8.13-§8.15).

A lookup's :class:`SamplerState` (target, lookup kind, storage format, filters, the wrap
modes that matter, seamless, anisotropic or not) is written into the kernel's source as
literals, so the kernel holds only the arithmetic its state needs: no filter or wrap
branches, the texel decode of its format (``formats``: a packed unorm8 word through the
256-entry table, a normalized or float channel), an exact floor by truncation and
correction, REPEAT on a power-of-two size as a mask (``wrap.wrap_numba``), one flat index
per tap, unsigned so that numba adds no negative-index wraparound. The scalar GL rules
come from their files, as numba twins of the numpy reference: Table 8.20 from ``wrap``,
§8.14 (scale factor, log2, eq. 8.6, the level plan) from ``lod``, Table 8.19 and the
seamless folds from ``cube_faces``; LLVM inlines them and folds the literal state away.

What the reference path (``filter_reference``) computes, this computes in the same float32
operations in the same order, so the two agree bit for bit (tests/texture/test_specialize.py).
Within a run of lookups, a scale factor rho equal to the previous lookup's reuses its
log2 (derivatives are the same over a 2x2 quad and over an affine triangle), so the LOD is
computed once per quad.

Wrap modes other than REPEAT and CLAMP_TO_EDGE, the approximate log2, the anisotropy
cap, the texel offset, the level range and the lod clamps are run-time values, so that
the kernels a program needs are few: a shipped scene compiles a handful. Each state's
module is written to softgl's kernel cache (:func:`load_source`) and numba caches its
machine code beside it, once per machine.

The same generated lookup body serves the eager ``texture*()`` functions (the parallel
``kernel`` of the module) and compiled shaders (softgl.compile.lookups wraps
:func:`lookup_lines` in a function of texture pointers).
"""
from __future__ import annotations

import hashlib
import importlib.util
import os
import sys
from collections import namedtuple
from pathlib import Path

import numba
import numpy as np

from ..caches import cache_root
from ..enums import (CLAMP_TO_EDGE, LINEAR, LINEAR_MIPMAP_LINEAR, LINEAR_MIPMAP_NEAREST, NEAREST,
                     NEAREST_MIPMAP_LINEAR, REPEAT)
from ..numba_config import run_chunks
from . import cube_faces, lod, wrap

#: The literal part of a lookup's state. ``target``: "2d" or "cube"; ``lookup``: "lod"
#: (textureLod: lambda_base given) or "grad" (derivatives given); ``kind`` and ``channels``:
#: the storage format (formats.Format.kind); ``wrap_s``, ``wrap_t``: REPEAT, CLAMP_TO_EDGE,
#: or 0 for any other mode (read at run time); ``seamless``: a seamless cube map;
#: ``anisotropic``: max_anisotropy >= 2 on a "grad" lookup; ``offset``: the texel offset
#: (du, dv) of textureOffset & co.; ``pot``: every level's sides are powers of two (REPEAT
#: is then a mask).
SamplerState = namedtuple("SamplerState", "target lookup kind channels min_filter mag_filter "
                                          "wrap_s wrap_t seamless anisotropic offset pot")
#: The run-time part: ints (base level, last level q, levels per face, wrap s, wrap t,
#: approximate log2) and float32 (lod bias, min lod, max lod, max anisotropy,
#: c of §8.15, border RGBA); see :func:`parameters`.
INT_PARAMS = ("base", "q", "nlev", "ws", "wt", "approx")
FLOAT_PARAMS = ("lodbias", "minlod", "maxlod", "aniso", "cthr", "bc0", "bc1", "bc2", "bc3")

_LINEAR_FILTERS = (LINEAR, LINEAR_MIPMAP_NEAREST, LINEAR_MIPMAP_LINEAR)
_MIPMAP_LINEAR = (LINEAR_MIPMAP_LINEAR, NEAREST_MIPMAP_LINEAR)
_FAST_WRAPS = (REPEAT, CLAMP_TO_EDGE)


def state_of(tex, smp, lookup: str, offset=(0, 0)) -> SamplerState:
    """The :class:`SamplerState` of ``lookup`` ("lod" or "grad") on texture ``tex`` with Sampler
    ``smp`` and texel offset ``offset``."""
    cube = tex.faces == 6
    return SamplerState("cube" if cube else "2d", lookup, tex.format.kind, tex.format.channels,
                        smp.min_filter, smp.mag_filter,
                        smp.wrap_s if smp.wrap_s in _FAST_WRAPS else 0,
                        smp.wrap_t if smp.wrap_t in _FAST_WRAPS else 0,
                        bool(cube and smp.seamless),
                        lookup == "grad" and smp.max_anisotropy >= 2, tuple(int(o) for o in offset),
                        bool(((tex.sizes & (tex.sizes - 1)) == 0).all()))


def parameters(tex, smp, q: int) -> tuple[np.ndarray, np.ndarray]:
    """The run-time state (:data:`INT_PARAMS` int64, :data:`FLOAT_PARAMS` float32) of a lookup."""
    ints = np.array([smp.base_level, q, tex.n_levels, smp.wrap_s, smp.wrap_t, smp.approximate_lod], np.int64)
    border = tex.format.decode_border(smp.border_color)
    floats = np.array([smp.lod_bias, smp.min_lod, smp.max_lod, smp.max_anisotropy, smp.mag_threshold,
                       *border], np.float32)
    return ints, floats


class Lines:
    """Indented source lines."""

    def __init__(self, indent=1):
        self.lines, self.indent = [], indent

    def __call__(self, *lines):
        self.lines += ["    " * self.indent + ln for ln in lines]

    def block(self):
        lines = self

        class _Block:
            def __enter__(self):
                lines.indent += 1

            def __exit__(self, *exc):
                lines.indent -= 1
        return _Block()


def _decode(st: SamplerState, out: str, row: str, e: Lines):
    """``out0..3`` = texel ``row`` of ``tx`` decoded (formats.Format.decode_stored)."""
    e(f"_r = np.uint64({row})")
    fill = ["Z", "Z", "Z", "ONE"]
    if st.kind == "unorm8":
        e("_p = tx[_r]")
        vals = [f"tab[{c}, (_p >> {8 * c}) & 255]" if c < 3 else "tab[3, _p >> 24]"
                for c in range(st.channels)]
    elif st.kind == "half":
        vals = [f"tab[tx[_r, {c}]]" for c in range(st.channels)]
    elif st.kind == "norm":
        vals = [f"max(np.float32(tx[_r, {c}]) / SCALE, -ONE)" for c in range(st.channels)]
    else:
        vals = [f"np.float32(tx[_r, {c}])" for c in range(st.channels)]
    for c in range(4):
        e(f"{out}{c} = {vals[c] if c < st.channels else fill[c]}")


def _fetch(st: SamplerState, out: str, image: str, i: str, j: str, e: Lines, border: bool):
    """``out0..3`` = texel (i, j) of ``image``, or the border colour where i or j is BORDER."""
    if border:
        e(f"if {i} < 0 or {j} < 0:")
        with e.block():
            e(*(f"{out}{c} = bc{c}" for c in range(4)))
        e("else:")
        with e.block():
            _decode(st, out, f"{image} + {j} * w + {i}", e)
    else:
        _decode(st, out, f"{image} + {j} * w + {i}", e)


def _floor(var: str, x: str, e: Lines):
    """``var`` = floor(x) as an integer, exact for |x| <= 2**30: truncate, then correct negatives."""
    e(f"{var} = np.int32({x})", f"if np.float32({var}) > {x}:")
    with e.block():
        e(f"{var} = {var} - 1")


def _wrap_expr(st, mode: int, name: str, i: str, size: str) -> str:
    if mode == CLAMP_TO_EDGE or (mode == REPEAT and st.pot):
        return wrap.wrap_source(mode, i, size)
    return f"wrap_numba({i}, {size}, {mode if mode else name})"


def _nearest(st, level, out, e):
    seamless = st.seamless
    _floor("_i", "u", e)
    _floor("_j", "v", e)
    if seamless:                                   # §8.13.1: NEAREST clamps to the face
        e("_i = min(max(_i, 0), w - 1)", "_j = min(max(_j, 0), h - 1)")
    else:
        e(f"_i = {_wrap_expr(st, st.wrap_s, 'ws', '_i', 'w')}", f"_j = {_wrap_expr(st, st.wrap_t, 'wt', '_j', 'h')}")
    _fetch(st, out, "img", "_i", "_j", e, border=not seamless and 0 in (st.wrap_s, st.wrap_t))


def _bilinear(st, level, out, e):
    e("u0 = u - HALF", "v0 = v - HALF")
    _floor("i0", "u0", e)
    _floor("j0", "v0", e)
    e("fa = u0 - np.float32(i0)", "fb = v0 - np.float32(j0)",
      "w00 = (ONE - fa) * (ONE - fb)", "w10 = fa * (ONE - fb)", "w01 = (ONE - fa) * fb", "w11 = fa * fb")

    def blend():
        for c in range(4):
            e(f"{out}{c} = w00 * t00{c} + w10 * t10{c} + w01 * t01{c} + w11 * t11{c}")

    taps = (("t00", "ia", "ja"), ("t10", "ib", "ja"), ("t01", "ia", "jb"), ("t11", "ib", "jb"))
    if st.seamless:
        # a footprint inside the face is a plain 2D one; off it, the taps fold (§8.13.1)
        e("if 0 <= i0 and i0 + 1 < w and 0 <= j0 and j0 + 1 < h:")
        with e.block():
            e("ia, ib, ja, jb = i0, i0 + 1, j0, j0 + 1")
            for name, i, j in taps:
                _fetch(st, name, "img", i, j, e, border=False)
            blend()
        e("else:")
        with e.block():
            e(f"{', '.join(f'{out}{c}' for c in range(4))} = _seamless_bilinear("
              f"tx, tab, offs, nlev, {level}, face, i0, j0, w, w00, w10, w01, w11)")
        return
    e(f"ia = {_wrap_expr(st, st.wrap_s, 'ws', 'i0', 'w')}", f"ib = {_wrap_expr(st, st.wrap_s, 'ws', 'i0 + 1', 'w')}",
      f"ja = {_wrap_expr(st, st.wrap_t, 'wt', 'j0', 'h')}", f"jb = {_wrap_expr(st, st.wrap_t, 'wt', 'j0 + 1', 'h')}")
    border = 0 in (st.wrap_s, st.wrap_t)
    for name, i, j in taps:
        _fetch(st, name, "img", i, j, e, border)
    blend()


def _level(st: SamplerState, level: str, sk: str, tk: str, out: str, linear, e: Lines):
    """``out0..3`` = tau of one level at (sk, tk) (filter_reference.sample_level)."""
    e(f"w = sizes[{level}, 0]", f"h = sizes[{level}, 1]",
      f"img = offs[{'face * nlev + ' if st.target == 'cube' else ''}{level}]",
      f"u = {sk} * np.float32(w)", f"v = {tk} * np.float32(h)",
      # NaN (only from a NaN coordinate: the size is finite and > 0) reads as 0, and the
      # clamp to +-2**30, in one rarely taken branch per axis
      "if not (-LIM <= u <= LIM):", "    u = Z if u != u else (-LIM if u < 0 else LIM)",
      "if not (-LIM <= v <= LIM):", "    v = Z if v != v else (-LIM if v < 0 else LIM)")
    if st.offset[0]:
        e(f"u = u + np.float32({st.offset[0]})")
    if st.offset[1]:
        e(f"v = v + np.float32({st.offset[1]})")
    if linear is True:
        _bilinear(st, level, out, e)
    elif linear is False:
        _nearest(st, level, out, e)
    else:
        e(f"if {linear}:")
        with e.block():
            _bilinear(st, level, out, e)
        e("else:")
        with e.block():
            _nearest(st, level, out, e)


def _filtered(st, sk, tk, out, linear, e):
    """``out0..3`` = tau at (sk, tk): one level, or two blended (§8.14.3)."""
    _level(st, "d1", sk, tk, out, linear, e)
    if st.min_filter in _MIPMAP_LINEAR:
        e("if d1 != d2:")
        with e.block():
            _level(st, "d2", sk, tk, "y", linear, e)
            for c in range(4):
                e(f"{out}{c} = (ONE - frac) * {out}{c} + frac * y{c}")


def _needs_lambda(st) -> bool:
    mipmapped = st.min_filter not in (NEAREST, LINEAR)
    return mipmapped or st.min_filter != st.mag_filter


def reuses_log2(st: SamplerState) -> bool:
    """Whether a lookup of state ``st`` takes a log2 of rho, which a run of lookups reuses."""
    return st.lookup == "grad" and _needs_lambda(st)


def lookup_lines(st: SamplerState, e: Lines):
    """The body of one lookup: from the coordinates (s, t | r0, r1, r2), ``lod`` or the
    derivatives (gx0.., gy0..) and ``bias`` to ``o0..o3``; reads and updates
    (last_rho, last_log). Names it expects: tx, tab, offs, sizes and the run-time
    parameters (:data:`INT_PARAMS`, :data:`FLOAT_PARAMS`)."""
    cube, grad = st.target == "cube", st.lookup == "grad"
    if cube:
        e("face, ama, qs, qt, s, t = face_coordinates_numba(r0, r1, r2)")
        if grad:
            e("dsdx, dtdx = face_derivatives_numba(face, ama, qs, qt, gx0, gx1, gx2)",
              "dsdy, dtdy = face_derivatives_numba(face, ama, qs, qt, gy0, gy1, gy2)")
    elif grad:
        e("dsdx, dtdx, dsdy, dtdy = gx0, gx1, gy0, gy1")
    need = _needs_lambda(st)
    if grad and (need or st.anisotropic):
        e("wb = np.float32(sizes[base, 0])", "hb = np.float32(sizes[base, 1])",
          f"rho, taps, major_x = scale_factor_numba(dsdx * wb, dtdx * hb, dsdy * wb, dtdy * hb, "
          f"{'aniso' if st.anisotropic else '1.0'})")
        if need:
            e("if rho == last_rho:", "    lb = last_log", "else:",
              "    lb = log2_numba(rho, approx != 0)", "    last_rho = rho", "    last_log = lb",
              "lam = final_lambda_numba(lb, bias, lodbias, minlod, maxlod)")
    elif need:
        e("lam = final_lambda_numba(lod, bias, lodbias, minlod, maxlod)")
    if need:
        e(f"linear, d1, d2, frac = mip_plan_numba(lam, {st.min_filter}, {st.mag_filter}, cthr, base, q)")
    else:
        e("d1 = d2 = base", "frac = Z")
    lin_min, lin_mag = st.min_filter in _LINEAR_FILTERS, st.mag_filter in _LINEAR_FILTERS
    linear = lin_min if (lin_min == lin_mag or not need) else "linear"
    if not grad:
        _filtered(st, "s", "t", "o", linear, e)
        return
    if not st.anisotropic:                    # the reference's sum of one tap: 0 + tau
        _filtered(st, "s", "t", "x", linear, e)
        e(*(f"o{c} = Z + x{c}" for c in range(4)))
        return
    e("if major_x:", "    ds, dt = dsdx, dtdx", "else:", "    ds, dt = dsdy, dtdy",
      "o0 = o1 = o2 = o3 = Z", "for ka in range(1, int(taps) + 1):")
    with e.block():
        e("off = np.float32(ka) / (taps + ONE) - HALF", "if taps == ONE:", "    sk, tk = s, t", "else:",
          "    sk, tk = s + off * ds, t + off * dt")
        _filtered(st, "sk", "tk", "x", linear, e)
        e(*(f"o{c} = o{c} + x{c}" for c in range(4)))
    e(*(f"o{c} = o{c} / taps" for c in range(4)))


def _seamless_helper(st: SamplerState) -> list[str]:
    """The off-face bilinear taps of a seamless cube (filter_reference.tap's folds)."""
    e = Lines(1)
    e("acc0 = acc1 = acc2 = acc3 = Z", "for k in range(4):")
    with e.block():
        e("n, fa, ra, fb, rb, fc, rc = seamless_plan_numba(face, i0 + (k & 1), j0 + (k >> 1), w)")
        _decode(st, "x", "offs[fa * nlev + level] + ra", e)
        e("if n == 3:")
        with e.block():
            _decode(st, "y", "offs[fb * nlev + level] + rb", e)
            e(*(f"x{c} = x{c} + y{c}" for c in range(4)))
            _decode(st, "y", "offs[fc * nlev + level] + rc", e)
            e(*(f"x{c} = (x{c} + y{c}) / np.float32(3)" for c in range(4)))
        e("wk = w11 if k == 3 else (w01 if k == 2 else (w10 if k == 1 else w00))", "if k == 0:")
        with e.block():
            e(*(f"acc{c} = wk * x{c}" for c in range(4)))
        e("else:")
        with e.block():
            e(*(f"acc{c} = acc{c} + wk * x{c}" for c in range(4)))
    e("return acc0, acc1, acc2, acc3")
    return (["@njit", "def _seamless_bilinear(tx, tab, offs, nlev, level, face, i0, j0, w, w00, w10, w01, w11):"]
            + e.lines)


def coordinate_names(st: SamplerState) -> tuple[list[str], list[str]]:
    """(coordinate names, lod-or-derivative names) of one lookup of state ``st``."""
    coords = ["r0", "r1", "r2"] if st.target == "cube" else ["s", "t"]
    dim = len(coords)
    extra = ([f"gx{k}" for k in range(dim)] + [f"gy{k}" for k in range(dim)]) if st.lookup == "grad" else ["lod"]
    return coords, extra


HEADER = ["import numpy as np",
          "from softgl.numba_config import njit",
          "from softgl.texture.wrap import wrap_numba",
          "from softgl.texture.lod import final_lambda_numba, log2_numba, mip_plan_numba, scale_factor_numba",
          "from softgl.texture.cube_faces import (face_coordinates_numba, face_derivatives_numba,",
          "                                       seamless_plan_numba)",
          "",
          "Z, ONE, HALF = np.float32(0), np.float32(1), np.float32(0.5)",
          "LIM = np.float32(2.0 ** 30)",
          "NAN = np.float32(np.nan)"]


def module_prelude(st: SamplerState, scale: float) -> list[str]:
    """The lines every module of state ``st`` starts with (constants, the seamless helper)."""
    lines = [f"# generated by softgl.texture.specialize for {st!r} -- do not edit"] + HEADER
    lines.append(f"SCALE = np.float32({float(scale)!r})")
    lines.append("")
    if st.seamless:
        lines += ["", *_seamless_helper(st), ""]
    return lines


def unpack_lines(e: Lines):
    """Read the run-time parameters from ``ip`` (int64) and ``fp`` (float32) into scalars."""
    e(f"{', '.join(INT_PARAMS)} = {', '.join(f'ip[{k}]' for k in range(len(INT_PARAMS)))}",
      f"{', '.join(FLOAT_PARAMS)} = {', '.join(f'fp[{k}]' for k in range(len(FLOAT_PARAMS)))}")


def source(st: SamplerState, scale: float = 1.0) -> str:
    """Python source of the module whose ``kernel`` runs lookups lo..hi - 1 of state ``st``:
    kernel(lo, hi, tx, tab, offs, sizes, ip, fp, coords, lods, g, bias, out); nogil, so that
    threads run chunks of one call (numba_config.run_chunks: no parfor to compile)."""
    coords, extra = coordinate_names(st)
    e = Lines(1)
    unpack_lines(e)
    # lods, g and bias_ hold one row per lookup, or one row for all of them
    e(*(f"{v}step = np.uint64(1 if {a}.shape[0] > 1 else 0)" for v, a in (("l", "lods"), ("g", "g"), ("b", "bias_"))),
      "last_rho, last_log = NAN, NAN", "for kk in range(lo, hi):")
    with e.block():
        e("k = np.uint64(kk)")
        e(*(f"{name} = coords_[k, {m}]" for m, name in enumerate(coords)))
        if st.lookup == "grad":
            e(*(f"{name} = g[k * gstep, {m}]" for m, name in enumerate(extra)))
        elif _needs_lambda(st):
            e("lod = lods[k * lstep]")
        if _needs_lambda(st):
            e("bias = bias_[k * bstep]")
        lookup_lines(st, e)
        e(*(f"out[k, {ch}] = o{ch}" for ch in range(4)))
    return "\n".join(module_prelude(st, scale) + [
        "", "@njit", "def kernel(lo, hi, tx, tab, offs, sizes, ip, fp, coords_, lods, g, bias_, out):"]
        + e.lines + [""])


_LOADED: dict[str, object] = {}


def dependencies_digest() -> str:
    """What a generated module runs besides its own source (numba's cache sees only the file)."""
    h = hashlib.sha256(numba.__version__.encode() + np.__version__.encode())
    for mod in (wrap, lod, cube_faces, sys.modules[__name__]):
        h.update(Path(mod.__file__).read_bytes())
    return h.hexdigest()


def load_source(src: str, prefix: str, digest: str = ""):
    """Write ``src`` to softgl's kernel cache (keyed by its hash, ``prefix`` and ``digest``: the
    hash of what it depends on) and import it, once per process; numba caches beside it."""
    key = prefix + "_" + hashlib.sha256((digest + src).encode()).hexdigest()[:24]
    if key in _LOADED:
        return _LOADED[key]
    folder = cache_root() / "kernels"
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / f"{key}.py"
    if not path.exists() or path.read_text() != src:
        tmp = path.with_suffix(f".tmp{os.getpid()}")
        tmp.write_text(src)
        os.replace(tmp, path)
    name = f"softgl_kernels.{key}"
    spec = importlib.util.spec_from_file_location(name, path)
    mod = importlib.util.module_from_spec(spec)
    sys.modules[name] = mod
    spec.loader.exec_module(mod)
    _LOADED[key] = mod
    return mod


_DIGEST: list[str] = []


def kernel(st: SamplerState, scale: float = 1.0):
    """The compiled eager kernel of state ``st`` (see :func:`source`)."""
    if not _DIGEST:
        _DIGEST.append(dependencies_digest())
    return load_source(source(st, scale), "tex", _DIGEST[0]).kernel


_EMPTY = np.zeros((0, 0), np.float32)
_EMPTY1 = np.zeros(0, np.float32)


def sample(bound, coords, lods, grads, bias, out, offset=(0, 0)):
    """Every lookup of ``filter_reference.sample`` on bound sampler ``bound`` into ``out`` (n, 4):
    coords (n, 2|3); lods (n,) (textureLod) or grads (n, 2 dim) = [dPdx, dPdy]; bias (n,);
    lods, grads and bias may instead hold one row, then read for every lookup."""
    tex, smp = bound.texture, bound.sampler
    st = state_of(tex, smp, "lod" if lods is not None else "grad", offset)
    ip, fp = parameters(tex, smp, bound.last_level)
    args = (tex.format.kernel_texels(tex.texels), tex.format.table, tex.offsets, tex.sizes, ip, fp, coords,
            _EMPTY1 if lods is None else lods, _EMPTY if grads is None else grads, bias, out)
    run_chunks(kernel(st, tex.format.scale), 0, len(coords), args)
