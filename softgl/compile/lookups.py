"""One compiled lookup function per (texture function, sampler state), shared by all kernels.

A generated fragment kernel calls ``lookup(ptrs, coordinates..., bias)``: the body is
softgl.texture.specialize's, the one the eager texture*() kernels run, with the sampler
state as literals (the filters, wraps, format, and here also the lod clamps, bias and
border colour), so LLVM keeps only the arithmetic of that state. A call rather than the
body inlined into every lookup site keeps a shader's compile short; it costs a few percent
of a lookup. The module is cached on disk (specialize.load_source), so a sampler state
compiles once per machine, whichever shader uses it.

Textures reach the lookup as :func:`sampler_pointers` tuples (scalars), not arrays: an
array argument of a compiled call costs atomic reference counting on every call (measured
50-60 ns, contended between the threads). The lookup rebuilds the arrays from the
pointers; those views own no memory, so nothing is counted. The texture object keeps the
memory alive for the draw. The texture's level count and last level come from the tuple
too, so textures of one format bound with one Sampler share one compiled lookup.
"""
from __future__ import annotations

import hashlib
import sys
from pathlib import Path

import numba
import numpy as np
from numba import types
from numba.extending import intrinsic

from ..texture import specialize

#: texture function (softgl.compile's names) -> (target, lookup kind)
FUNCTIONS = {"tex2d_lod": ("2d", "lod"), "tex2d_grad": ("2d", "grad"),
             "cube_lod": ("cube", "lod"), "cube_grad": ("cube", "grad")}


def slot_spec(bound, offset=(0, 0)) -> tuple:
    """What a compiled lookup of bound sampler ``bound`` (with texel ``offset``) depends on,
    as a tuple of Python literals (it is written into the generated kernel's source):
    (SamplerState fields but target and lookup, texel dtype, scale, int params, float params);
    the texture's level count and last level are left to run time."""
    tex, smp = bound.texture, bound.sampler
    st = specialize.state_of(tex, smp, "grad", offset)
    ints, floats = specialize.parameters(tex, smp, bound.last_level)
    fixed = [int(v) for v in ints]
    fixed[specialize.INT_PARAMS.index("q")] = fixed[specialize.INT_PARAMS.index("nlev")] = 0
    aniso = smp.max_anisotropy >= 2
    return (tuple(st)[2:9] + (aniso,) + tuple(st)[10:], tex.format.kernel_texels(tex.texels[:0]).dtype.str,
            float(tex.format.scale), tuple(fixed), tuple(float(v) for v in floats))


def _pointer_cast(item):
    @intrinsic
    def cast(typingctx, address):
        ptr = types.CPointer(item)

        def codegen(context, builder, signature, args):
            return builder.inttoptr(args[0], context.get_value_type(ptr))
        return ptr(types.intp), codegen
    return cast


#: pointer casts by numpy dtype string, for the generated lookups
POINTER = {np.dtype(t).str: _pointer_cast(numba.from_dtype(np.dtype(t)))
           for t in (np.uint8, np.uint16, np.uint32, np.int8, np.int16, np.float32, np.int64)}


def sampler_pointers(bound) -> tuple:
    """(texels, texel rows, table, offsets, images, sizes, levels, q) of a bound sampler: its
    texture's store as addresses and lengths, and the last mip level it reads."""
    tex = bound.texture
    texels = tex.format.kernel_texels(tex.texels)
    table = tex.format.table
    for name, a in (("texels", texels), ("table", table), ("offsets", tex.offsets), ("sizes", tex.sizes)):
        if not a.flags.c_contiguous:
            raise TypeError(f"texture {name}: expected a C-contiguous array")
    return (texels.ctypes.data, texels.shape[0], table.ctypes.data, tex.offsets.ctypes.data,
            tex.offsets.shape[0], tex.sizes.ctypes.data, tex.sizes.shape[0], int(bound.last_level))


def source(function: str, spec: tuple) -> str:
    """Python source of a module whose ``lookup`` is ``function`` for sampler slot ``spec``
    (:func:`slot_spec`)."""
    target, kind = FUNCTIONS[function]
    fields, dtype, scale, ints, floats = spec
    st = specialize.SamplerState(target, kind, *fields[:7], fields[7] and kind == "grad", *fields[8:])
    coords, extra = specialize.coordinate_names(st)
    channels = st.channels
    e = specialize.Lines(1)
    shape = "(ptrs[1],)" if st.kind == "unorm8" else f"(ptrs[1], {channels})"
    table = "(4, 256)" if st.kind != "half" else "(65536,)"
    e(f"tx = numba.carray(TX_PTR(ptrs[0]), {shape})", f"tab = numba.carray(F4_PTR(ptrs[2]), {table})",
      "offs = numba.carray(I8_PTR(ptrs[3]), (ptrs[4],))", "sizes = numba.carray(I8_PTR(ptrs[5]), (ptrs[6], 2))")
    values = dict(zip(specialize.INT_PARAMS, ints), q="ptrs[7]", nlev="ptrs[4] // " + str(6 if target == "cube" else 1))
    e(*(f"{name} = {values[name]}" for name in specialize.INT_PARAMS))
    e(*(f"{name} = np.float32({float(v)!r})" for name, v in zip(specialize.FLOAT_PARAMS, floats)))
    e("last_rho, last_log = NAN, NAN")
    specialize.lookup_lines(st, e)
    e("return o0, o1, o2, o3")
    args = ", ".join(coords + extra + ["bias"])
    lines = specialize.module_prelude(st, scale)
    lines[0] = f"# generated by softgl.compile.lookups for {function} {spec!r} -- do not edit"
    return "\n".join(lines + ["import numba", "from softgl.compile.lookups import POINTER", "",
                              f"TX_PTR, F4_PTR, I8_PTR = POINTER[{dtype!r}], POINTER['<f4'], POINTER['<i8']",
                              "", "", "@njit", f"def lookup(ptrs, {args}):"] + e.lines + [""])


def dependencies_digest() -> str:
    """The hash of what a generated lookup runs besides its own source."""
    if not _DIGEST:
        h = hashlib.sha256(specialize.dependencies_digest().encode())
        h.update(Path(sys.modules[__name__].__file__).read_bytes())
        _DIGEST.append(h.hexdigest())
    return _DIGEST[0]


_DIGEST: list[str] = []


def lookup_function(function: str, spec: tuple):
    """The cached, compiled ``lookup`` of :func:`source` (a numba dispatcher)."""
    return specialize.load_source(source(function, spec), "tex", dependencies_digest()).lookup
