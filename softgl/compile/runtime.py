"""Texture views from raw pointers: what generated kernels call to read a texture.

Textures reach a generated kernel as :func:`sampler_pointers` tuples (scalars), not
arrays: an array argument of a compiled call costs atomic reference counting on every
call (measured 50-60 ns, contended between the threads), and the lookups are calls.
:func:`texture_arrays` rebuilds the three arrays inside the callee from the pointers;
those views own no memory, so nothing is counted. The texture object keeps the memory
alive for the draw.
"""
from __future__ import annotations

import numba
import numpy as np
from numba import types
from numba.extending import intrinsic

from ..numba_config import njit_inline
from ..texture.kernels import I_Q


def _pointer_cast(item):
    @intrinsic
    def cast(typingctx, address):
        ptr = types.CPointer(item)

        def codegen(context, builder, signature, args):
            return builder.inttoptr(args[0], context.get_value_type(ptr))
        return ptr(types.intp), codegen
    return cast


_f32_ptr = _pointer_cast(types.float32)
_i64_ptr = _pointer_cast(types.int64)


def sampler_pointers(bound) -> tuple:
    """(data, texels, offsets, images, sizes, levels, q) of a bound sampler: its texture's
    store as addresses and lengths, and the last mip level it reads (kernels.I_Q)."""
    tex = bound.texture
    for name, a, dt in (("data", tex.data, np.float32), ("offsets", tex.offsets, np.int64),
                        ("sizes", tex.sizes, np.int64)):
        if a.dtype != dt or not a.flags.c_contiguous:
            raise TypeError(f"texture {name}: expected a C-contiguous {np.dtype(dt)} array")
    return (tex.data.ctypes.data, tex.data.shape[0], tex.offsets.ctypes.data, tex.offsets.shape[0],
            tex.sizes.ctypes.data, tex.sizes.shape[0], int(bound.state[0][I_Q]))


@njit_inline
def texture_arrays(ptrs):
    """The (texels, 4) float32 data, (n,) offsets and (levels, 2) sizes behind ``ptrs``."""
    data, texels, offsets, images, sizes, levels, _ = ptrs
    return (numba.carray(_f32_ptr(data), (texels, 4)), numba.carray(_i64_ptr(offsets), (images,)),
            numba.carray(_i64_ptr(sizes), (levels, 2)))
