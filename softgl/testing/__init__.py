"""Tools for testing shader code: hypothesis strategies, the Mesa llvmpipe oracle, and
:func:`assert_bits_equal` for twin paths that must agree bit for bit."""
from .bits import assert_bits_equal

__all__ = ["assert_bits_equal"]
