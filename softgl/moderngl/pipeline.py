"""One moderngl draw on softgl: the context's fixed-function state -> softgl.draw.

GL state (GL 4.6 §13.8 viewport, §14.6.1 culling, §14.9.2 scissor, §17.3.4 depth test,
§17.3.6 blending, §17.4.2 masks) is applied as softgl offers it: the draw renders into a
softgl Framebuffer the size of the viewport, filled from the bound framebuffer's images,
and what the scissor box, colour mask and depth mask allow is written back. A state
softgl cannot reproduce raises NotImplementedError naming it.
"""
from __future__ import annotations

import numpy as np

from ..raster import Framebuffer as SGFramebuffer
from ..raster import Program as SGProgram
from ..raster import draw as sg_draw
from .errors import Error
from .textures import Texture, TextureCube

BLEND, DEPTH_TEST, CULL_FACE, RASTERIZER_DISCARD = 1, 2, 4, 8
ONE, SRC_ALPHA, ONE_MINUS_SRC_ALPHA, FUNC_ADD = 0x1, 0x302, 0x303, 0x8006
_BLENDS = {(SRC_ALPHA, ONE_MINUS_SRC_ALPHA) * 2: "alpha", (ONE, ONE) * 2: "additive"}
DEPTH_FUNCS = {"<": "less", "<=": "lequal", ">": "greater", ">=": "gequal", "==": "equal",
               "!=": "notequal", "0": "never", "1": "always"}


def uniform_values(ctx, prog) -> dict:
    """Uniform values by GLSL name; samplers bound to the texture (and sampler) of their unit."""
    out = {}
    for u in prog.uniforms():
        if not u.is_sampler:
            out[u.name] = u.draw_value()
            continue
        if u.gtype.dims:
            raise NotImplementedError(f"softgl.moderngl: arrays of samplers ({u.name!r})")
        unit = int(u.value)
        tex = ctx.texture_units.get(unit)
        if tex is None:
            continue
        want = TextureCube if u.element.name.startswith("samplerCube") else Texture
        if u.element.name not in ("sampler2D", "samplerCube") or not isinstance(tex, want):
            raise NotImplementedError(f"softgl.moderngl: {u.element.name} {u.name!r} reading a "
                                      f"{type(tex).__name__} (sampler2D Textures and samplerCube "
                                      f"TextureCubes only)")
        out[u.name] = tex.sampled(ctx.sampler_units.get(unit), ctx.seamless)
    return out


def _blend(ctx) -> str | None:
    if not ctx.flags & BLEND:
        return None
    eq = ctx.blend_equation if isinstance(ctx.blend_equation, tuple) else (ctx.blend_equation,) * 2
    func = tuple(ctx.blend_func) * (2 if len(ctx.blend_func) == 2 else 1)
    if set(eq) != {FUNC_ADD} or func not in _BLENDS:
        raise NotImplementedError(f"softgl.moderngl: blend_func {ctx.blend_func} with blend_equation "
                                  f"{ctx.blend_equation} (softgl blends DEFAULT_BLENDING and "
                                  f"ADDITIVE_BLENDING with FUNC_ADD)")
    return _BLENDS[func]


#: (cull_face, front_face) -> softgl's cull_face, whose front faces are counter-clockwise
_CULL = {("back", "ccw"): "back", ("front", "ccw"): "front", ("back", "cw"): "front",
         ("front", "cw"): "back", ("front_and_back", "ccw"): "all", ("front_and_back", "cw"): "all"}


def _cull(ctx, prog):
    if ctx.front_face not in ("ccw", "cw"):
        raise ValueError(f"front_face: expected 'ccw' or 'cw', got {ctx.front_face!r}")
    if ctx.front_face == "cw" and "gl_FrontFacing" in prog.glsl.fragment.builtins_used:
        raise NotImplementedError("softgl.moderngl: front_face 'cw' with a shader reading gl_FrontFacing")
    if not ctx.flags & CULL_FACE:
        return None
    if (ctx.cull_face, ctx.front_face) not in _CULL:
        raise ValueError(f"cull_face: expected 'back', 'front' or 'front_and_back', got {ctx.cull_face!r}")
    return _CULL[ctx.cull_face, ctx.front_face]


def _clamped(program: SGProgram) -> SGProgram:
    """The program with its colour clamped to [0, 1], as blending into a fixed-point buffer
    clamps the source (§17.3.6.1)."""
    fragment = program.fragment

    def clamped(f, u):
        return np.clip(fragment(f, u), 0.0, 1.0)
    return SGProgram(program.vertex, clamped, flat=program.flat, discard=program.discard, compile=False)


def draw(ctx, prog, attributes: dict, tris: np.ndarray) -> None:
    fbo = ctx.fbo
    if fbo is None:
        raise Error("no framebuffer is bound: call fbo.use() first")
    if len(fbo.color_attachments) > 1:
        raise NotImplementedError("softgl.moderngl: drawing into several colour attachments")
    if ctx.wireframe:
        raise NotImplementedError("softgl.moderngl: wireframe (polygon mode LINE)")
    if tuple(ctx.polygon_offset) != (0.0, 0.0):
        raise NotImplementedError("softgl.moderngl: polygon_offset")
    if ctx.provoking_vertex != ctx.LAST_VERTEX_CONVENTION and prog.program.flat:
        raise NotImplementedError("softgl.moderngl: provoking_vertex FIRST_VERTEX_CONVENTION")
    cull, blend = _cull(ctx, prog), _blend(ctx)
    if cull == "all" or ctx.flags & RASTERIZER_DISCARD:
        return
    colour = fbo.color_attachments[0] if fbo.color_attachments else None
    depth = fbo.depth_attachment
    program = prog.program
    if blend is not None and colour is not None and colour.dtype == "f1":
        program = _clamped(program)
    x, y, w, h = fbo.viewport
    target = SGFramebuffer(w, h)
    inside = np.s_[max(y, 0):min(y + h, fbo.height), max(x, 0):min(x + w, fbo.width)]
    local = np.s_[inside[0].start - y:inside[0].stop - y, inside[1].start - x:inside[1].stop - x]
    if colour is not None:
        target.color[local] = colour.load()[inside]
    if depth is not None:
        target.depth[local] = depth.load()[inside]
    test = bool(ctx.flags & DEPTH_TEST) and depth is not None
    if ctx.depth_func not in DEPTH_FUNCS:
        raise ValueError(f"depth_func: expected one of {', '.join(DEPTH_FUNCS)}, got {ctx.depth_func!r}")
    sg_draw(target, program, attributes, indices=tris, uniforms=uniform_values(ctx, prog),
            depth_test=test, cull_face=cull, depth_func=DEPTH_FUNCS[ctx.depth_func],
            depth_write=bool(fbo.depth_mask), blend=blend)
    keep = np.zeros((h, w), bool)
    keep[local] = True
    if fbo.scissor is not None:
        sx, sy, sw, sh = fbo.scissor
        box = np.zeros((h, w), bool)
        box[max(sy - y, 0):max(sy + sh - y, 0), max(sx - x, 0):max(sx + sw - x, 0)] = True
        keep &= box
    if colour is not None and any(fbo.active_color_mask):
        image = colour.load()
        mask = keep[local][..., None] & np.array(fbo.active_color_mask, bool)
        image[inside] = np.where(mask, target.color[local], image[inside])
        colour.store(image)
    if depth is not None and test and fbo.depth_mask:
        image = depth.load()
        image[inside] = np.where(keep[local], target.depth[local], image[inside])
        depth.store(image)
