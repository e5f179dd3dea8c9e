"""Texture lookups through real GLSL on Mesa llvmpipe (transform feedback, float32 out).

Give it mip levels and a softgl Sampler; every field of the sampler is set on the GL
texture (``llvmpipe.apply_sampler_state``), so the same lookups can be compared with
softgl's, or with :func:`softgl.verify`.
"""
from __future__ import annotations

import functools

import numpy as np

from .llvmpipe import (GL_TEXTURE_2D, GL_TEXTURE_CUBE_MAP, GL_TEXTURE_CUBE_MAP_SEAMLESS, gl_functions,
                       apply_sampler_state)

GL_TEXTURE_CUBE_MAP_POSITIVE_X = 0x8515
_GL_RGBA, _GL_FLOAT, _GL_UNSIGNED_BYTE = 0x1908, 0x1406, 0x1401

_VS = """#version 450
uniform {kind} tex;
in {pvec} in_p; in float in_lod; in {pvec} in_dx; in {pvec} in_dy;
out vec4 out_c;
void main() {{ out_c = {call}; }}
"""
#: ``call``: one of these names, or any vec4 GLSL expression of tex, in_p, in_lod, in_dx, in_dy
#: (in_p is vec2 for a sampler2D, vec3 for a samplerCube, vec4 where ``p`` has 4 columns)
_CALLS = {"lod": "textureLod(tex, in_p, in_lod)", "grad": "textureGrad(tex, in_p, in_dx, in_dy)",
          "fetch": "texelFetch(tex, ivec2(in_p), int(in_lod))"}


@functools.lru_cache(maxsize=None)
def _program(ctx, kind, call, dim):
    pvec = f"vec{dim}"
    return ctx.program(vertex_shader=_VS.format(kind=kind, pvec=pvec, call=_CALLS.get(call, call)),
                       varyings=["out_c"])


def _run(ctx, kind, tex, target, smp, p, lod, dx, dy, call):
    n, dim = p.shape
    prog = _program(ctx, kind, call, dim)
    lod = np.broadcast_to(np.asarray(0.0 if lod is None else lod, np.float32).reshape(-1), (n,))
    dx = np.zeros_like(p) if dx is None else dx
    dy = np.zeros_like(p) if dy is None else dy
    attrs = np.concatenate([p, lod[:, None], dx, dy], axis=1).astype("f4")
    vbo = ctx.buffer(attrs.tobytes())
    fmt = f"{dim}f 1f {dim}f {dim}f"
    names = [a for a in ("in_p", "in_lod", "in_dx", "in_dy") if a in prog]
    layout = fmt if len(names) == 4 else None
    if layout is None:  # the compiler dropped unused inputs: skip them with padding
        keep = {"in_p": f"{dim}f", "in_lod": "1f", "in_dx": f"{dim}f", "in_dy": f"{dim}f"}
        layout = " ".join(keep[a] if a in prog else f"{keep[a][0]}x4" for a in keep)
    vao = ctx.vertex_array(prog, [(vbo, layout, *names)] if names else [])
    out = ctx.buffer(reserve=n * 16)
    tex.use(0)
    apply_sampler_state(target, smp)
    import moderngl
    vao.transform(out, mode=moderngl.POINTS, vertices=n)
    result = np.frombuffer(out.read(), np.float32).reshape(n, 4).copy()
    for obj in (vao, vbo, out):
        obj.release()
    return result


#: moderngl dtype of each texel dtype: uint8 is RGBA8 (unorm), uint16 RGBA16 (unorm), float16
#: RGBA16F, else RGBA32F.
_DTYPES = {np.dtype(np.uint8): "f1", np.dtype(np.uint16): "nu2", np.dtype(np.float16): "f2"}


def _texels(a):
    """``a`` as the contiguous texels of its GL format (uint8, float16 or float32) and that format."""
    a = np.asarray(a)
    dtype = _DTYPES.get(a.dtype, "f4")
    return np.ascontiguousarray(a if dtype != "f4" else a.astype(np.float32)), dtype


def texture_2d(ctx, levels):
    """A GL 2D texture holding the given mip levels [(H, W, 4), ...]: RGBA8 for uint8 levels,
    RGBA16F for float16, else RGBA32F."""
    h, w = levels[0].shape[:2]
    dtype = _texels(levels[0])[1]
    tex = ctx.texture((w, h), 4, dtype=dtype)
    if len(levels) > 1:
        tex.build_mipmaps(0, len(levels) - 1)   # allocates the chain; the levels overwrite it
    for i, lv in enumerate(levels):
        tex.write(_texels(lv)[0].tobytes(), level=i)
    return tex


def texture_cube(ctx, faces, n_levels=1, upper=()):
    """A GL cube map of ``faces`` (6, S, S, 4) (RGBA8, RGBA16F or RGBA32F, as texture_2d); with
    ``n_levels`` > 1 glGenerateMipmap builds the rest, and the levels 1, 2, ... given in
    ``upper`` (each (6, s, s, 4)) then overwrite the generated ones (moderngl writes cube
    level 0 only, so they go through glTexSubImage2D)."""
    s = faces.shape[1]
    texels, dtype = _texels(faces)
    tex = ctx.texture_cube((s, s), 4, dtype=dtype)
    for f in range(6):
        tex.write(f, texels[f].tobytes())
    if n_levels > 1:
        tex.build_mipmaps(0, n_levels - 1)
    if len(upper):
        tex.use(0)
        for d, level in enumerate(upper, start=1):
            for f in range(6):
                write_cube_face(level[f], f, d)
    return tex


def read_cube_face(size: int, face: int, level: int) -> np.ndarray:
    """Level ``level`` of face ``face`` (GL order) of the cube map bound to unit 0, as
    (size, size, 4) float32 (glGetTexImage)."""
    out = np.empty((size, size, 4), np.float32)
    gl_functions()["get"](GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, level, _GL_RGBA, _GL_FLOAT,
                           out.ctypes.data)
    return out


def write_cube_face(texels: np.ndarray, face: int, level: int) -> None:
    """glTexSubImage2D of (s, s, 4) ``texels`` into level ``level`` of ``face`` of the cube
    map bound to unit 0 (uint8 texels as unsigned bytes, others as float32)."""
    a, dtype = _texels(texels)
    a, kind = (a, _GL_UNSIGNED_BYTE) if dtype == "f1" else (a.astype(np.float32), _GL_FLOAT)
    gl_functions()["sub"](GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, level, 0, 0, a.shape[1], a.shape[0],
                           _GL_RGBA, kind, a.ctypes.data)


def sample_2d(ctx, levels, smp, p, lod=None, dx=None, dy=None, call="lod"):
    """Look up a 2D texture given as mip levels [(H, W, 4)...] (see texture_2d); returns (n, 4)."""
    tex = texture_2d(ctx, levels)
    try:
        return _run(ctx, "sampler2D", tex, GL_TEXTURE_2D, smp, np.asarray(p, np.float32),
                    lod, dx, dy, call)
    finally:
        tex.release()


def sample_cube(ctx, levels, smp, p, lod=None, dx=None, dy=None, call="lod"):
    """Look up a cube map given as mip levels [(6, S, S, 4), (6, S/2, S/2, 4), ...]; returns (n, 4)."""
    tex = texture_cube(ctx, levels[0], len(levels), levels[1:])
    (ctx.enable_direct if smp.seamless else ctx.disable_direct)(GL_TEXTURE_CUBE_MAP_SEAMLESS)
    try:
        return _run(ctx, "samplerCube", tex, GL_TEXTURE_CUBE_MAP, smp, np.asarray(p, np.float32),
                    lod, dx, dy, call)
    finally:
        tex.release()
