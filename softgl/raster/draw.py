"""draw(): the pipeline of one draw call, GL 4.6 §10-§17, stage by stage.

    vertex stage (vertex_stage.py, §11.1)   -> clip coordinates and varyings per vertex
    primitive assembly (assembly.py, §10.1) -> triangles (lists, strips, fans; instances)
    clipping (clip.py, §13.7)               -> triangles inside the near/far planes and guard band
    setup (setup.py, §13.8, §14.6.1)        -> viewport, depth range, fixed-point edge functions,
                                               front face, culling, scissor rectangle
    rasterization (rasterize_*.py, §14.6)   -> quad records (2x2 pixels, one triangle)
    fragment stage (fragments.py, §15)      -> ONE shader call over whole quads (chunked)
    per-fragment operations (depth.py, blend.py, §17.3) in primitive order: depth test,
                                               blending, colour mask, the buffer's format

Two fragment orders, both GL's observable semantics:

- *Early depth test* (depth test on, no blending, a program without discard): a
  depth-only pass over all triangles in primitive order finds, per pixel, the last
  fragment to pass the depth test (and writes depth); then only the (quad, triangle)
  pairs that won at least one pixel are shaded -- 4 fragments each, helpers included --
  and each writes the pixels it won. The shader never runs on hidden fragments (the
  "effects run only where they cover" rule).
- *Late*: every covered quad is shaded; discard, depth test and blending are then
  applied per fragment in primitive order.

The backend (softgl.use_backend) picks rasterize_numba (default) or its numpy reference rasterize,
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

from dataclasses import replace
from types import SimpleNamespace

import numba
import numpy as np

from ..glsl.derivatives import fragment_stage
from ..numba_config import current_backend
from . import rasterize, rasterize_numba
from .assembly import assemble, check_cull_face, point_sequence
from .blend import ColorWrite
from .clip import clip_triangles
from .depth import depth_func_code, stored_depth_array
from .fragments import Quads, build_fragments, interpolate, interpolate_numba
from .framebuffer import MAX_SIZE, Framebuffer
from .program import Program
from .lines import expand_lines, segments
from .points import expand_points, point_sizes
from .setup import Window, setup_triangles
from .stencil import stencil_state
from .setup import polygon_offset as offset_triangles
from .state import (CCW, CW, FIRST_VERTEX_CONVENTION, FRONT_FACES, FUNC_ADD, LAST_VERTEX_CONVENTION,
                    LINE_LOOP, LINE_STRIP, LINES, MODES, POINTS, PROVOKING, TRIANGLES, blend_state,
                    gl_enum, rectangle)
from .state import color_mask as color_mask_of
from .state import depth_range as depth_range_of
from .vertex_stage import run_vertex_stage

#: Quads per fragment-shader call: bounds the shader's temporaries (4 fragments a quad).
CHUNK_QUADS = 1 << 18

_BACKENDS = {"numba": (rasterize_numba, interpolate_numba),
             "numpy": (rasterize, interpolate)}


def _colour(out, n: int, what: str):
    if out is None:
        return None
    out = np.asarray(out)
    if out.shape != (n, 4):
        raise ValueError(f"fragment shader: expected a ({n}, 4) colour array{what}, got shape {out.shape}")
    if out.dtype.kind != "f":
        raise TypeError(f"fragment shader: expected a float32 colour array{what}, got dtype {out.dtype}")
    return np.ascontiguousarray(out, np.float32)


def _outputs(program, out, n: int) -> list:
    """The shader's colours per output location: (n, 4) float32 arrays or None (not written)."""
    if program.outputs == 1:
        return [_colour(out, n, "")]
    if not isinstance(out, (tuple, list)) or len(out) != program.outputs:
        raise ValueError(f"fragment shader: Program(outputs={program.outputs}) returns a tuple of "
                         f"{program.outputs} colour arrays, got {type(out).__name__}")
    return [_colour(c, n, f" at output {i}") for i, c in enumerate(out)]


def _frag_depth(f, n: int) -> np.ndarray:
    """gl_FragDepth as written, (n,) float32 clamped to [0, 1] (§15.2.3, §17.3.4)."""
    z = getattr(f, "gl_FragDepth", None)
    if z is None:
        raise ValueError("fragment shader: Program(writes_depth=True) must set f.gl_FragDepth")
    z = np.asarray(z, np.float32)
    if z.size != n:
        raise ValueError(f"fragment shader: f.gl_FragDepth must be ({n},) or ({n}, 1), got shape {z.shape}")
    return np.clip(z.reshape(n), 0.0, 1.0)


def _shade(program, tri, quads: Quads, vout, clipped, orig_tris, uniforms, interpolate, primitive_ids):
    """Run the fragment shader over ``quads`` in chunks of whole quads.

    Returns the colours per output (a list of (4r, 4) float32 arrays, None where an
    output is not written), window depth z (4r,) float32 (gl_FragDepth if the shader
    writes it) and keep (4r,) bool (False where the shader discarded), quad-major like
    ``quads``.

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
                color, z, keep = result
                return [color], z, keep
    parts = []
    for lo in range(0, len(quads), CHUNK_QUADS):
        part = slice(lo, lo + CHUNK_QUADS)
        chunk = Quads(quads.qx[part], quads.qy[part], quads.tri[part], quads.mask[part])
        f = build_fragments(tri, chunk, vout, orig_tris, clipped.smooth, interpolate,
                            program.discard, primitive_ids)
        n = 4 * len(chunk)
        with fragment_stage(n, program.derivatives):
            out = _outputs(program, program.fragment(f, uniforms), n)
        z = _frag_depth(f, n) if program.writes_depth else np.ascontiguousarray(f.gl_FragCoord[:, 2])
        parts.append((out, z, ~f.discarded))
    if len(parts) == 1:
        return parts[0]
    first = parts[0][0]
    colours = [None if first[i] is None else np.concatenate([p[0][i] for p in parts])
               for i in range(len(first))]
    return colours, np.concatenate([p[1] for p in parts]), np.concatenate([p[2] for p in parts])


def _resolve_all(raster, quads, z, colours, keep, fb, test, code, write, out, sstate, facing) -> None:
    """Per-fragment operations into every colour attachment an output writes (§17.4.1).
    Each attachment's pass starts from the same depth and stencil buffers, so the tests
    decide alike for all; only the last pass updates ``fb.depth`` and ``fb.stencil``."""
    targets = [(c, color, fmt, out.cmask) for c, color, fmt in zip(colours, fb.colors, fb.format_codes)
               if c is not None]
    if not targets:                        # no colour written: the depth test and writes only
        targets = [(np.zeros((len(z), 4), np.float32), fb.color, out.fmt, np.zeros(4, bool))]
    for i, (src, color, fmt, cmask) in enumerate(targets):
        last = i == len(targets) - 1
        depth = fb.depth if last or not test else fb.depth.copy()
        stencil = None if sstate is None else fb.stencil if last else fb.stencil.copy()
        raster.resolve(quads, z, src, keep, color, depth, test, code, write,
                       ColorWrite(out.bstate, out.bcolor, cmask, fmt), stencil, sstate, facing)


def _enabled_distances(written: np.ndarray, enabled) -> np.ndarray:
    """The enabled clip distances (n, P'); an enabled plane the shader does not write is
    undefined in GL, so softgl keeps every point there."""
    enabled = sorted({int(i) for i in enabled})
    if any(not 0 <= i < 8 for i in enabled):
        raise ValueError(f"clip_distances: expected plane indices 0..7, got {enabled}")
    return written[:, [i for i in enabled if i < written.shape[1]]]


def _window(fb: Framebuffer, viewport, depth_range, scissor, front_face, points: bool) -> Window:
    """The draw's viewport, depth range, pixel rectangle (the framebuffer cut by the
    scissor box and, but for points, the viewport) and front face. Clipping keeps a
    triangle's fragments inside the viewport; a point is clipped by its centre alone, so
    its square may cover pixels beyond it (§13.7, §14.4)."""
    vx, vy, vw, vh = (0, 0, fb.width, fb.height) if viewport is None else rectangle("viewport", viewport)
    if max(abs(vx), abs(vy), vw, vh) > MAX_SIZE:
        raise ValueError(f"viewport: expected |x|, |y|, width, height <= {MAX_SIZE}, got {viewport!r}")
    x0, y0, x1, y1 = 0, 0, fb.width - 1, fb.height - 1
    if not points:
        x0, y0, x1, y1 = max(vx, 0), max(vy, 0), min(vx + vw - 1, x1), min(vy + vh - 1, y1)
    if scissor is not None:
        sx, sy, sw, sh = rectangle("scissor", scissor)
        x0, y0, x1, y1 = max(x0, sx), max(y0, sy), min(x1, sx + sw - 1), min(y1, sy + sh - 1)
    clockwise = gl_enum("front_face", front_face, FRONT_FACES) == CW
    return Window((vx, vy, vw, vh), depth_range_of(depth_range), (x0, y0, x1, y1), clockwise)


def _offset(value) -> tuple[float, float]:
    try:
        factor, units = (float(v) for v in value)
    except (TypeError, ValueError):
        raise TypeError(f"polygon_offset: expected None or (factor, units), got {value!r}") from None
    return factor, units


def draw(fb: Framebuffer, program: Program, attributes: dict, indices=None, uniforms=None,
         depth_test: bool = True, cull_face=None, *, depth_func="less", depth_write: bool = True,
         blend=None, clip_distances=(), mode=TRIANGLES, instances: int = 1, divisors=None,
         vertices=None, restart_index=None, provoking_vertex=LAST_VERTEX_CONVENTION,
         front_face=CCW, viewport=None, depth_range=(0.0, 1.0), scissor=None,
         color_mask=(True, True, True, True), blend_equation=FUNC_ADD,
         blend_color=(0.0, 0.0, 0.0, 0.0), point_size=1.0, program_point_size: bool = False,
         polygon_offset=None, depth_clamp: bool = False, stencil_test: bool = False,
         stencil_func=("always", 0, 0xFF), stencil_op=("keep", "keep", "keep"),
         stencil_write_mask=0xFF) -> None:
    """Draw triangles into ``fb`` (see API.md; GL's names for every state).

    Args:
        fb: the Framebuffer drawn into (its colour and depth arrays are updated in place).
        program: Program(vertex=vs, fragment=fs).
        attributes: name -> (n, ...) numeric array, all with the same n (per-instance
            ones, named in ``divisors``, excepted).
        indices: (m, 3) integer triangles in [0, n), a 1-D element array (any mode), or
            None for the vertices in order.
        uniforms: name -> value, seen by both shaders as ``u.<name>``.
        depth_test: enable the depth test (§17.3.4); off, depth is neither tested nor written.
        cull_face: None, "back" or "front" (the front face is set by ``front_face``).
        depth_func: "less" (default), "never", "equal", "lequal", "greater", "notequal",
            "gequal", "always", or the GL enum.
        depth_write: glDepthMask.
        blend: None (off), "alpha" (SRC_ALPHA, ONE_MINUS_SRC_ALPHA), "additive" (ONE, ONE),
            or glBlendFunc's (src, dst) / glBlendFuncSeparate's (src_rgb, dst_rgb,
            src_alpha, dst_alpha) factors (§17.3.6, Table 17.2).
        clip_distances: the enabled user clip planes i (GL_CLIP_DISTANCEi, §13.7.1): a point
            is drawn where every enabled ``gl_ClipDistance[i]`` the vertex shader writes is >= 0.
        mode: TRIANGLES (default), TRIANGLE_STRIP, TRIANGLE_FAN, POINTS (points.py), LINES,
            LINE_STRIP or LINE_LOOP (width 1, lines.py) (§10.1).
        instances: glDrawArraysInstanced's instance count; the vertex shader sees
            ``v.gl_InstanceID`` and ``v.gl_VertexID`` (n * instances,) int32.
        divisors: attribute name -> glVertexAttribDivisor (>= 1): the attribute is per
            instance, instance j reading element j // divisor.
        vertices: the vertex count per instance, for a draw whose attributes are all
            per instance (or absent); default: the per-vertex attributes' length.
        restart_index: primitive restart (§10.3.6): this element of ``indices`` starts a new
            strip, fan or run of triangles. None: off.
        provoking_vertex: LAST_VERTEX_CONVENTION (default) or FIRST_VERTEX_CONVENTION:
            whose values ``flat`` varyings take (§13.6).
        front_face: CCW (default) or CW (glFrontFace, §14.6.1).
        viewport: (x, y, width, height) (glViewport, §13.8.1); None: the whole framebuffer.
        depth_range: (near, far) (glDepthRange), clamped to [0, 1].
        scissor: (x, y, width, height) or None (the scissor test off, §14.9.2).
        color_mask: glColorMask's 4 booleans (§17.4.2).
        blend_equation: FUNC_ADD (default), FUNC_SUBTRACT, FUNC_REVERSE_SUBTRACT, MIN, MAX,
            or an (rgb, alpha) pair (glBlendEquationSeparate).
        blend_color: glBlendColor (the CONSTANT_* factors).
        point_size: glPointSize, the size of POINTS (§14.4).
        program_point_size: GL_PROGRAM_POINT_SIZE: the vertex shader's ``gl_PointSize``
            output sizes the points instead; the fragment shader reads ``f.gl_PointCoord``.
        polygon_offset: None (GL_POLYGON_OFFSET_FILL off) or glPolygonOffset's (factor,
            units) for triangles (§14.6.5; setup.polygon_offset).
        depth_clamp: GL_DEPTH_CLAMP (§13.7): no clipping at the near and far planes; each
            fragment's depth is clamped to the depth range instead (before the test).
        stencil_test: GL_STENCIL_TEST (§17.3.3) on ``fb.stencil``, with glStencilFunc's
            (func, ref, mask), glStencilOp's (sfail, dpfail, dppass) and glStencilMask,
            each for both faces or a (front, back) pair (stencil.py).
    """
    if not isinstance(fb, Framebuffer):
        raise TypeError(f"fb: expected a Framebuffer, got {type(fb).__name__}")
    if not isinstance(program, Program):
        raise TypeError(f"program: expected a Program, got {type(program).__name__}")
    if uniforms is not None and not isinstance(uniforms, dict):
        raise TypeError(f"uniforms: expected a dict or None, got {type(uniforms).__name__}")
    check_cull_face(cull_face)
    code = depth_func_code(depth_func)
    bstate, bcolor = blend_state(blend, blend_equation, blend_color)
    out = ColorWrite(bstate, bcolor, color_mask_of(color_mask), fb.format_code)
    points = gl_enum("mode", mode, MODES) == POINTS
    lines = gl_enum("mode", mode, MODES) in (LINES, LINE_STRIP, LINE_LOOP)
    # a line's parallelogram reaches up to half a pixel past its clipped ends, its depth
    # extrapolated there: not clipped again, each fragment's depth clamped (as llvmpipe)
    window = replace(_window(fb, viewport, depth_range, scissor, front_face, points),
                     depth_clamp=bool(depth_clamp) or lines)
    raster, interpolate = _BACKENDS[current_backend()]
    u = SimpleNamespace(**(uniforms or {}))

    vout, n = run_vertex_stage(program, attributes, u, instances, divisors, vertices)
    copies = n * np.arange(vout.n // max(n, 1))           # each instance's first vertex
    distances = _enabled_distances(vout.clip_distance, clip_distances)
    if points:
        one = point_sequence(indices, n, restart_index)
        sizes = point_sizes(vout, point_size, program_point_size)
        vout, orig_tris, drawn = expand_points(vout, (one[None] + copies[:, None]).reshape(-1), sizes,
                                               window.viewport, distances, bool(depth_clamp))
        primitive_ids = (drawn % max(len(one), 1)).astype(np.int32)
        distances = vout.clip_distance
        window, cull_face = replace(window, clockwise=False), None     # points face the front
    elif lines:
        one = segments(indices, n, gl_enum("mode", mode, MODES), restart_index)
        segs = (one[None] + copies[:, None, None]).reshape(-1, 2)
        first = gl_enum("provoking_vertex", provoking_vertex, PROVOKING) == FIRST_VERTEX_CONVENTION
        vout, orig_tris, drawn = expand_lines(vout, segs, segs[:, 0 if first else 1], window.viewport,
                                              distances, bool(depth_clamp))
        primitive_ids = (drawn % max(len(one), 1)).astype(np.int32)
        distances = vout.clip_distance
        window, cull_face = replace(window, clockwise=False), None      # lines face the front
    else:
        one = assemble(indices, n, mode, provoking_vertex, restart_index)
        orig_tris = one if len(copies) == 1 else (one[None] + copies[:, None, None]).reshape(-1, 3)
        primitive_ids = (np.arange(len(orig_tris)) % max(len(one), 1)).astype(np.int32)
    clipped = clip_triangles(vout.position, vout.smooth, orig_tris, distances, window.depth_clamp)
    if window.rect[0] > window.rect[2] or window.rect[1] > window.rect[3]:
        return                             # nothing of the viewport (or scissor box) is on fb
    tri = setup_triangles(clipped.position, clipped.tris, clipped.prim, window, cull_face)
    if len(tri) == 0:
        return
    if lines:
        tri.front[:] = True
    if polygon_offset is not None and not (points or lines):
        factor, units = _offset(polygon_offset)
        offset_triangles(tri, factor, units, fb.depth_code)
    test = bool(depth_test)
    zclamp = (min(window.depth_range), max(window.depth_range)) if window.depth_clamp else None
    sstate = None
    if stencil_test:
        if fb.stencil is None:
            raise ValueError("stencil_test: the framebuffer has no stencil buffer (Framebuffer(..., stencil=True))")
        sstate = stencil_state(stencil_func, stencil_op, stencil_write_mask)
    if test and out.bstate[0] == 0 and not program.discard and not program.writes_depth and sstate is None:
        quads = raster.visible_quads(tri, fb.depth, code, bool(depth_write), fb.depth_code, zclamp)
        test = False                       # already resolved: each record writes what it won
    else:
        quads = raster.covered_quads(tri, fb.width, fb.height)
    if len(quads) == 0:
        return
    colours, z, keep = _shade(program, tri, quads, vout, clipped, orig_tris, u, interpolate, primitive_ids)
    if test and zclamp is not None:
        z = np.clip(z, np.float32(zclamp[0]), np.float32(zclamp[1]))
    if test and fb.depth_code:
        z = stored_depth_array(fb.depth_code, z)
    _resolve_all(raster, quads, z, colours, keep, fb, test, code, bool(depth_write), out, sstate,
                 None if sstate is None else np.ascontiguousarray(tri.front[quads.tri]))
