"""The decorator that generated kernels and lookups import (``from softgl.compile.jit import
njit``): softgl.numba_config's ``njit_ieee``, configured there with every other kernel."""
from ..numba_config import njit_ieee as njit

__all__ = ["njit"]
