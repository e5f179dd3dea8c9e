"""numba decorators of generated kernels: cached, no fast-math, IEEE division (0/0 is NaN, not an error)."""
import numba

njit = numba.njit(cache=True, nogil=True, fastmath=False, error_model="numpy")
njit_parallel = numba.njit(cache=True, nogil=True, fastmath=False, error_model="numpy", parallel=True)
prange = numba.prange
