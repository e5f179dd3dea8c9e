"""draw(): the pipeline of one draw call, GL 4.6 §10-§17, stage by stage.

    vertex stage (vertex_stage.py, §11.1)   -> clip coordinates and varyings per vertex
    primitive assembly (assembly.py, §10.1) -> triangles
    clipping (clip.py, §13.7)               -> triangles inside the near/far planes and guard band
    setup (setup.py, §13.8, §14.6.1)        -> window-space fixed-point edge functions, culling
    rasterization (rasterize_*.py, §14.6)   -> quad records (2x2 pixels, one triangle)
    fragment stage (fragments.py, §15)      -> ONE shader call over whole quads (chunked)
    per-fragment operations (depth.py, blend.py, §17.3) in primitive order

Two fragment orders, both GL's observable semantics:

- *Early depth test* (depth test on, no blending, a program without discard): a
  depth-only pass over all triangles in primitive order finds, per pixel, the last
  fragment to pass the depth test (and writes depth); then only the (quad, triangle)
  pairs that won at least one pixel are shaded -- 4 fragments each, helpers included --
  and each writes the pixels it won. The shader never runs on hidden fragments (the
  "effects run only where they cover" rule).
- *Late*: every covered quad is shaded; discard, depth test and blending are then
  applied per fragment in primitive order.

The backend (softgl.use_backend) picks rasterize_numba (default) or rasterize_reference,
and the matching interpolation of fragments.py.

Fused shaders: a program compiled by softgl.compile gets, at ``_shade``, the quad records
``Quads(qx, qy, tri, mask)``, the per-triangle arrays of ``Triangles`` (edge functions,
area, z, 1/w, vertex indices) and the vertex varying matrix ``smooth`` (N, C); its kernel
interpolates the four fragments of each quad itself (as fragments._interpolate does) and
returns colours and depth, so the (k, C) varying arrays are never built. Rasterization
and shading are not fused per tile: measured (benchmarks/bench_compile.py, "rest"), the
vertex stage, setup, rasterization and depth/resolve together take 10-15% of a compiled
frame, so the quad records between the stages cost little.
"""
from __future__ import annotations

from types import SimpleNamespace

import numba
import numpy as np

from ..glsl.derivatives import fragment_stage
from ..numba_config import current_backend
from . import rasterize_numba, rasterize_reference
from .assembly import assemble, check_cull_face
from .blend import blend_code
from .clip import clip_triangles
from .depth import depth_func_code
from .fragments import Quads, build_fragments, interpolate_numba, interpolate_reference
from .framebuffer import Framebuffer
from .program import Program
from .setup import setup_triangles
from .vertex_stage import run_vertex_stage

#: Quads per fragment-shader call: bounds the shader's temporaries (4 fragments a quad).
CHUNK_QUADS = 1 << 18

_BACKENDS = {"numba": (rasterize_numba, interpolate_numba),
             "numpy": (rasterize_reference, interpolate_reference)}


def _shade(program, tri, quads: Quads, vout, clipped, orig_tris, uniforms, interpolate):
    """Run the fragment shader over ``quads`` in chunks of whole quads.

    Returns colours (4r, 4) float32, window depth z (4r,) float32 and keep (4r,) bool
    (False where the shader discarded), quad-major like ``quads``.

    A program compiled by softgl.compile (numba backend) shades all records in one fused
    kernel instead; if its shader cannot be traced it falls back here, eagerly. With
    NUMBA_DISABLE_JIT=1 a generated kernel would be a per-quad Python loop: eager instead.
    """
    fused = current_backend() == "numba" and not numba.config.DISABLE_JIT
    compiler = program.compiler if fused else None
    if compiler is not None:
        prepared = compiler.prepare(vout, uniforms)
        if prepared is not None:
            result = compiler.run(prepared, tri, quads, vout, orig_tris, clipped.smooth)
            if result is not None:
                return result
    parts = []
    for lo in range(0, len(quads), CHUNK_QUADS):
        part = slice(lo, lo + CHUNK_QUADS)
        chunk = Quads(quads.qx[part], quads.qy[part], quads.tri[part], quads.mask[part])
        f = build_fragments(tri, chunk, vout, orig_tris, clipped.smooth, interpolate,
                            program.discard)
        n = 4 * len(chunk)
        with fragment_stage(n, program.derivatives):
            out = np.asarray(program.fragment(f, uniforms))
        if out.shape != (n, 4):
            raise ValueError(f"fragment shader: expected a ({n}, 4) colour array, got shape {out.shape}")
        if out.dtype.kind != "f":
            raise TypeError(f"fragment shader: expected a float32 colour array, got dtype {out.dtype}")
        parts.append((np.ascontiguousarray(out, np.float32),
                      np.ascontiguousarray(f.gl_FragCoord[:, 2]), ~f.discarded))
    if len(parts) == 1:
        return parts[0]
    return tuple(np.concatenate(p) for p in zip(*parts))


def _enabled_distances(written: np.ndarray, enabled) -> np.ndarray:
    """The enabled clip distances (n, P'); an enabled plane the shader does not write is
    undefined in GL, so softgl keeps every point there."""
    enabled = sorted({int(i) for i in enabled})
    if any(not 0 <= i < 8 for i in enabled):
        raise ValueError(f"clip_distances: expected plane indices 0..7, got {enabled}")
    return written[:, [i for i in enabled if i < written.shape[1]]]


def draw(fb: Framebuffer, program: Program, attributes: dict, indices=None, uniforms=None,
         depth_test: bool = True, cull_face=None, *, depth_func="less", depth_write: bool = True,
         blend=None, clip_distances=()) -> None:
    """Draw triangles into ``fb`` (see API.md).

    Args:
        fb: the Framebuffer drawn into (its colour and depth arrays are updated in place).
        program: Program(vertex=vs, fragment=fs).
        attributes: name -> (n, ...) numeric array, all with the same n.
        indices: (m, 3) integer triangles in [0, n), or None for consecutive triples.
        uniforms: name -> value, seen by both shaders as ``u.<name>``.
        depth_test: enable the depth test (§17.3.4); off, depth is neither tested nor written.
        cull_face: None, "back" or "front" (front = counter-clockwise).
        depth_func: "less" (default), "never", "equal", "lequal", "greater", "notequal",
            "gequal", "always", or the GL enum.
        depth_write: glDepthMask.
        blend: None, "alpha" (SRC_ALPHA, ONE_MINUS_SRC_ALPHA) or "additive" (ONE, ONE).
        clip_distances: the enabled user clip planes i (GL_CLIP_DISTANCEi, §13.7.1): a point
            is drawn where every enabled ``gl_ClipDistance[i]`` the vertex shader writes is >= 0.
    """
    if not isinstance(fb, Framebuffer):
        raise TypeError(f"fb: expected a Framebuffer, got {type(fb).__name__}")
    if not isinstance(program, Program):
        raise TypeError(f"program: expected a Program, got {type(program).__name__}")
    if uniforms is not None and not isinstance(uniforms, dict):
        raise TypeError(f"uniforms: expected a dict or None, got {type(uniforms).__name__}")
    check_cull_face(cull_face)
    code, bcode = depth_func_code(depth_func), blend_code(blend)
    raster, interpolate = _BACKENDS[current_backend()]
    u = SimpleNamespace(**(uniforms or {}))

    vout = run_vertex_stage(program, attributes, u)
    orig_tris = assemble(indices, vout.n)
    clipped = clip_triangles(vout.position, vout.smooth, orig_tris,
                             _enabled_distances(vout.clip_distance, clip_distances))
    tri = setup_triangles(clipped.position, clipped.tris, clipped.prim, fb.width, fb.height,
                          cull_face)
    if len(tri) == 0:
        return
    test = bool(depth_test)
    if test and bcode == 0 and not program.discard:
        quads = raster.visible_quads(tri, fb.depth, code, bool(depth_write))
        test = False                       # already resolved: each record writes what it won
    else:
        quads = raster.covered_quads(tri, fb.width, fb.height)
    if len(quads) == 0:
        return
    color, z, keep = _shade(program, tri, quads, vout, clipped, orig_tris, u, interpolate)
    raster.resolve(quads, z, color, keep, fb.color, fb.depth, test, code, bool(depth_write), bcode)
