"""numba decorator of generated kernels: cached, nogil (run_chunks threads), no fast-math,
IEEE division (0/0 is NaN, not an error)."""
import numba

njit = numba.njit(cache=True, nogil=True, fastmath=False, error_model="numpy")
