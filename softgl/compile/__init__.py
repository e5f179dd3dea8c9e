"""Fused fragment-shader compilation: a Python shader traced once into one numba kernel.

See compiler.py for the pipeline (trace -> SSA graph -> generated source in a disk cache
-> numba ``cache=True``), codegen.py for the kernel's shape, and sym.py for what traces.
"""
from ..glsl.trace import Unsupported
from . import builtins as _builtins  # noqa: F401  registers the symbolic builtins
from .compiler import CompileFallbackWarning, FragmentCompiler, cache_dir

__all__ = ["CompileFallbackWarning", "FragmentCompiler", "Unsupported", "cache_dir"]
