"""The tracing hook of the GLSL builtins: how softgl.compile, above this layer, sees them.

Every public builtin is wrapped by :func:`traceable`. Outside a trace (the normal eager
path) the wrapper costs one global read and calls the numpy function unchanged. While
``softgl.compile`` traces a shader, arguments may be symbolic values (subclasses of
:class:`Traced`). A call that receives one runs the builtin's own numpy code on them: the
argument helpers (``_args``) accept symbolic values, and numpy's operators and
functions reach their symbolic forms through the ``__array_ufunc__`` /
``__array_function__`` protocols, so each builtin is written once for both paths. A
builtin whose work has no numpy spelling the tracer can follow (a texture lookup) has a
symbolic implementation, given by the compiler with :func:`register`, that replaces it.
"""
from __future__ import annotations

import contextlib
import contextvars
import functools


class Traced:
    """Base class of symbolic shader values (softgl.compile.sym.Sym).

    The argument helpers rely on this much of a traced value: ``dtype`` (a numpy dtype),
    ``vshape`` (its shape without the fragment axis: ``()`` or ``(n,)``),
    ``astype(dtype)``, and ``quad_difference(axis, precision)`` (a derivative, §8.14.1).
    """

    __slots__ = ()


class Unsupported(Exception):
    """The tracer met an operation it cannot compile; the shader then runs eagerly."""

    def __init__(self, operation: str):
        super().__init__(operation)
        self.operation = operation


_active = 0
_impls: dict = {}
_symbolic: contextvars.ContextVar[bool] = contextvars.ContextVar("softgl_symbolic_call", default=False)


def register(name: str, impl) -> None:
    """Replace builtin ``name`` by ``impl`` on symbolic arguments (softgl.compile does this)."""
    _impls[name] = impl


@contextlib.contextmanager
def tracing():
    """Enable dispatch of builtins on symbolic arguments."""
    global _active
    _active += 1
    try:
        yield
    finally:
        _active -= 1


def symbolic() -> bool:
    """True inside a builtin called with symbolic arguments (Python numbers stay literals there)."""
    return _active > 0 and _symbolic.get()


def _has_traced(args, kwargs) -> bool:
    for a in args:
        if isinstance(a, Traced):
            return True
        if isinstance(a, (tuple, list)) and any(isinstance(b, Traced) for b in a):
            return True
    return any(isinstance(v, Traced) for v in kwargs.values())


def traceable(fn):
    """Wrap a builtin so that it also runs on symbolic arguments (see the module docstring)."""
    name = fn.__name__

    @functools.wraps(fn)
    def wrapper(*args, **kwargs):
        if not _active:
            return fn(*args, **kwargs)
        traced = _has_traced(args, kwargs)
        impl = _impls.get(name) if traced else None
        if impl is not None:
            return impl(*args, **kwargs)
        token = _symbolic.set(traced)     # an eager call inside a symbolic one is eager again
        try:
            return fn(*args, **kwargs)
        finally:
            _symbolic.reset(token)

    return wrapper
