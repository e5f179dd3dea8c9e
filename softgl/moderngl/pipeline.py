"""One moderngl draw on softgl: the context's fixed-function state -> softgl.draw.

GL state (GL 4.6 §10.1 primitive modes, §13.6 provoking vertex, §13.8 viewport, §14.6.1
front face and culling, §14.9.2 scissor, §17.3.4 depth test, §17.3.6 blending, §17.4.2
masks, polygon offset, depth clamp, point size) maps one to one onto softgl.draw's
keywords: the draw renders into a softgl Framebuffer with one colour attachment per
attachment, of its format (f1: RGBA8, f2: RGBA16F, f4: RGBA32F), and 24-bit depth, filled
from the bound framebuffer's images, which get its result back. A state softgl cannot
reproduce raises NotImplementedError naming it.
"""
from __future__ import annotations

from ..raster import DEPTH_COMPONENT24, RGBA8, RGBA16F, RGBA32F
from ..raster import Framebuffer as SGFramebuffer
from ..raster import draw as sg_draw
from .errors import Error
from .textures import Texture, TextureCube

BLEND, DEPTH_TEST, CULL_FACE, RASTERIZER_DISCARD, PROGRAM_POINT_SIZE = 1, 2, 4, 8, 16
FUNC_ADD = 0x8006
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


def _blend(ctx):
    """The context's blend state as softgl.draw's blend / blend_equation keywords."""
    if not ctx.flags & BLEND:
        return None, FUNC_ADD
    return tuple(ctx.blend_func), ctx.blend_equation


def _cull(ctx):
    if ctx.front_face not in ("ccw", "cw"):
        raise ValueError(f"front_face: expected 'ccw' or 'cw', got {ctx.front_face!r}")
    if not ctx.flags & CULL_FACE:
        return None
    if ctx.cull_face not in ("back", "front", "front_and_back"):
        raise ValueError(f"cull_face: expected 'back', 'front' or 'front_and_back', got {ctx.cull_face!r}")
    return "all" if ctx.cull_face == "front_and_back" else ctx.cull_face


#: moderngl colour dtypes -> the softgl colour buffer format that stores the same values
_FORMATS = {"f1": RGBA8, "f2": RGBA16F, "f4": RGBA32F}


def draw(ctx, prog, attributes: dict, indices, mode: int, instances: int, vertices: int,
         restart_index=None) -> None:
    """One glDraw* of ``prog`` into the bound framebuffer: ``attributes`` of the
    ``vertices`` vertices of one instance, and per-instance ones (instances, k) named in
    ``attributes["divisors"]``; ``indices`` the element array, ``restart_index`` the
    element that restarts a primitive (None: off)."""
    fbo = ctx.fbo
    if fbo is None:
        raise Error("no framebuffer is bound: call fbo.use() first")
    if ctx.wireframe:
        raise NotImplementedError("softgl.moderngl: wireframe (polygon mode LINE)")
    cull = _cull(ctx)
    if cull == "all" or ctx.flags & RASTERIZER_DISCARD:
        return
    blend, equation = _blend(ctx)
    colours = fbo.color_attachments
    depth = fbo.depth_attachment
    target = SGFramebuffer(fbo.width, fbo.height,
                           color_format=[_FORMATS[c.dtype] for c in colours] or RGBA32F,
                           depth_format=DEPTH_COMPONENT24)
    for image, attachment in zip(target.colors, colours):
        image[...] = attachment.load()
    if depth is not None:
        target.depth[...] = depth.load()
    test = bool(ctx.flags & DEPTH_TEST) and depth is not None
    if ctx.depth_func not in DEPTH_FUNCS:
        raise ValueError(f"depth_func: expected one of {', '.join(DEPTH_FUNCS)}, got {ctx.depth_func!r}")
    mask = fbo.active_color_mask if colours else (False,) * 4
    attributes = dict(attributes)
    divisors = attributes.pop("divisors")
    sg_draw(target, prog.program, attributes, indices=indices, uniforms=uniform_values(ctx, prog),
            depth_test=test, cull_face=cull, depth_func=DEPTH_FUNCS[ctx.depth_func],
            depth_write=bool(fbo.depth_mask), blend=blend, blend_equation=equation,
            blend_color=ctx.blend_color, depth_range=ctx.depth_range,
            mode=mode, instances=instances, divisors=divisors, vertices=vertices,
            restart_index=restart_index,
            provoking_vertex=ctx.provoking_vertex, front_face=ctx.front_face,
            viewport=fbo.viewport, scissor=fbo.scissor, color_mask=mask, point_size=ctx.point_size,
            program_point_size=bool(ctx.flags & PROGRAM_POINT_SIZE),
            # moderngl enables GL_POLYGON_OFFSET_FILL when either value is non-zero
            polygon_offset=tuple(ctx.polygon_offset) if any(ctx.polygon_offset) else None,
            depth_clamp=ctx.depth_clamp_range is not None)
    if any(mask):
        for image, attachment in zip(target.colors, colours):
            attachment.store(image)
    if test and fbo.depth_mask:
        depth.store(target.depth)
