"""Mesa llvmpipe, a CPU OpenGL 4.5 driver, as an oracle for differential tests.

It runs through ``moderngl.create_standalone_context(backend="egl")`` where moderngl,
libEGL and Mesa's DRI drivers are installed. Everything here degrades to a clear
reason string when they are not, so tests can skip cleanly.
"""
from __future__ import annotations

import functools


@functools.lru_cache(maxsize=1)
def _context_or_reason():
    try:
        import moderngl
    except ImportError as exc:
        return None, f"moderngl is not installed ({exc})"
    try:
        ctx = moderngl.create_standalone_context(backend="egl", require=330)
    except Exception as exc:  # moderngl raises plain Exception when EGL is unusable
        return None, f"no EGL OpenGL context ({exc})"
    # A standalone EGL context has no default framebuffer; without one bound, even
    # transform feedback fails with GL_INVALID_FRAMEBUFFER_OPERATION.
    ctx.simple_framebuffer((1, 1)).use()
    return ctx, ctx.info.get("GL_RENDERER", "unknown renderer")


def available() -> tuple[bool, str]:
    """(True, renderer name) if an EGL GL context can be made, else (False, why not)."""
    ctx, text = _context_or_reason()
    return ctx is not None, text


def context():
    """The shared moderngl context; raises RuntimeError with the reason if there is none."""
    ctx, text = _context_or_reason()
    if ctx is None:
        raise RuntimeError(f"llvmpipe oracle unavailable: {text}")
    return ctx


_PREFIX = {"f": ("", "f"), "i": ("i", "i"), "u": ("u", "u")}   # dtype kind -> (GLSL prefix, moderngl format)
_DTYPES = {"f": "float32", "i": "int32", "u": "uint32"}


def _glsl_type(kind: str, n: int) -> str:
    scalar = {"f": "float", "i": "int", "u": "uint"}[kind]
    return scalar if n == 1 else f"{_PREFIX[kind][0]}vec{n}"


def evaluate(expression: str, inputs: dict, components: int = 4, prelude: str = "",
             result: str = "float32", version: int = 330) -> "np.ndarray":
    """Evaluate a GLSL expression per element on llvmpipe, through transform feedback.

    ``inputs`` maps attribute names to ``(n, k)`` float32, int32 or uint32 arrays (k in
    1..4; float, int, uint attributes); the expression may use them by name (and anything
    declared in ``prelude``, such as uniforms, set them on the returned program's context
    yourself). ``result`` is the dtype of the ``components``-wide output ("float32",
    "int32" or "uint32"); ``version`` the ``#version`` line. Returns the ``(n, components)``
    results exactly as the driver computed them.
    """
    import numpy as np

    ctx = context()
    arrays = {}
    for k, v in inputs.items():
        a = np.asarray(v)
        kind = a.dtype.kind if a.dtype.kind in "iu" else "f"
        arrays[k] = (np.ascontiguousarray(a, _DTYPES[kind]), kind)
    out_kind = np.dtype(result).kind if np.dtype(result).kind in "iu" else "f"
    n = len(next(iter(arrays.values()))[0])
    decls = "".join(f"in {_glsl_type(kind, a.shape[1])} {k};\n" for k, (a, kind) in arrays.items())
    flat = "flat " if out_kind != "f" else ""
    source = (f"#version {version}\n{prelude}\n{decls}{flat}out {_glsl_type(out_kind, components)} r;\n"
              f"void main() {{ r = {expression}; }}\n")
    program = ctx.program(vertex_shader=source, varyings=["r"])
    buffers = [(ctx.buffer(a.tobytes()), f"{a.shape[1]}{_PREFIX[kind][1]}", k)
               for k, (a, kind) in arrays.items() if k in program]
    vao = ctx.vertex_array(program, buffers)
    out = ctx.buffer(reserve=n * 4 * components)
    try:
        vao.transform(out, vertices=n)
        return np.frombuffer(out.read(), _DTYPES[out_kind]).reshape(n, components).copy()
    finally:
        for buf, _, _ in buffers:
            buf.release()
        out.release()
        vao.release()
        program.release()


# Texture state moderngl does not expose (every wrap mode, border colour, LOD range and
# bias, base/max level, anisotropy) is set with glTexParameter* through ctypes.
GL_TEXTURE_2D, GL_TEXTURE_CUBE_MAP, GL_TEXTURE_CUBE_MAP_SEAMLESS = 0x0DE1, 0x8513, 0x884F
_INT_PARAMS = {"min_filter": 0x2801, "mag_filter": 0x2800, "wrap_s": 0x2802, "wrap_t": 0x2803,
               "wrap_r": 0x8072, "base_level": 0x813C, "max_level": 0x813D}
_FLOAT_PARAMS = {"min_lod": 0x813A, "max_lod": 0x813B, "lod_bias": 0x8501, "max_anisotropy": 0x84FE}
_BORDER_COLOR = 0x1004


@functools.lru_cache(maxsize=1)
def gl_functions() -> dict:
    """GL entry points moderngl does not wrap, called through ctypes on the current context:
    glTexParameter{i,f,fv} ("i", "f", "fv"; "float4" is the ctypes float[4]),
    glGetTexImage ("get") and glTexSubImage2D ("sub")."""
    import ctypes
    import ctypes.util

    egl = ctypes.CDLL(ctypes.util.find_library("EGL"))
    egl.eglGetProcAddress.restype = ctypes.c_void_p
    egl.eglGetProcAddress.argtypes = [ctypes.c_char_p]

    def fn(name, *args):
        return ctypes.CFUNCTYPE(None, *args)(egl.eglGetProcAddress(name))
    u, i, f, p = ctypes.c_uint, ctypes.c_int, ctypes.c_float, ctypes.c_void_p
    return {"i": fn(b"glTexParameteri", u, u, i), "f": fn(b"glTexParameterf", u, u, f),
            "fv": fn(b"glTexParameterfv", u, u, ctypes.POINTER(f)), "float4": f * 4,
            "get": fn(b"glGetTexImage", u, i, u, u, p),
            "sub": fn(b"glTexSubImage2D", u, i, i, i, i, i, u, u, p)}


def apply_sampler_state(target: int, sampler) -> None:
    """Set every field of a softgl ``Sampler`` on the texture bound to ``target`` (GL_TEXTURE_2D or _CUBE_MAP)."""
    gl = gl_functions()
    for name, pname in _INT_PARAMS.items():
        gl["i"](target, pname, int(getattr(sampler, name)))
    for name, pname in _FLOAT_PARAMS.items():
        gl["f"](target, pname, float(getattr(sampler, name)))
    gl["fv"](target, _BORDER_COLOR, gl["float4"](*sampler.border_color))
