"""Run a softgl Frame on Mesa llvmpipe with each pass's GLSL twin: the same meshes,
uniforms, texels (every mip level softgl built, uploaded as RGBA32F) and sampler state.

Used to measure fidelity (PSNR of softgl's image against llvmpipe's) and speed ratios
on identical inputs.
"""
from __future__ import annotations

import statistics
import time

import numpy as np

from shaders_py import glsl_stage

from . import llvmpipe, llvmpipe_texture

_BLEND = {"additive": ("ONE", "ONE"), "alpha": ("SRC_ALPHA", "ONE_MINUS_SRC_ALPHA")}


def _upload(ctx, bound):
    import softgl as sg

    tex = bound.texture
    if isinstance(bound, sg.samplerCube):
        faces = np.stack([tex.level(0, f) for f in range(6)])
        return llvmpipe_texture.texture_cube(ctx, faces, tex.n_levels), llvmpipe.GL_TEXTURE_CUBE_MAP
    levels = [tex.level(d) for d in range(tex.n_levels)]
    return llvmpipe_texture.texture_2d(ctx, levels), llvmpipe.GL_TEXTURE_2D


def _set_uniform(member, value):
    value = np.asarray(value)
    if value.dtype == np.bool_:
        member.value = bool(value)
    elif value.dtype.kind in "iu":
        member.write(np.ascontiguousarray(value, np.int32).tobytes())
    elif value.ndim == 2 and member.array_length == 1:   # a matrix: GLSL's are column-major
        member.write(np.ascontiguousarray(value.T, np.float32).tobytes())
    else:                                                # vectors, and arrays of them row by row
        member.write(np.ascontiguousarray(value, np.float32).tobytes())


class LlvmpipeFrame:
    """A frame uploaded to llvmpipe once, to render (and time) as often as needed."""

    def __init__(self, frame):
        import moderngl

        import softgl as sg

        self.ctx = ctx = llvmpipe.context()
        self.frame = frame
        self.fbo = ctx.framebuffer(color_attachments=[ctx.texture((frame.width, frame.height), 4, dtype="f4")],
                                   depth_attachment=ctx.depth_renderbuffer((frame.width, frame.height)))
        self.textures = {}
        for unit, (name, bound) in enumerate(frame.samplers().items()):
            self.textures[name] = (unit, *_upload(ctx, bound), bound.sampler)
        self.draws = []
        for p in frame.passes:
            program = ctx.program(vertex_shader=glsl_stage(p.glsl, p.glsl_defines[0], p.effect_defines),
                                  fragment_shader=glsl_stage(p.glsl, p.glsl_defines[1], p.effect_defines))
            for name, value in {**frame.uniforms, **p.uniforms}.items():
                if name not in program:
                    continue
                if isinstance(value, (sg.sampler2D, sg.samplerCube)):
                    program[name].value = self.textures[name][0]
                else:
                    _set_uniform(program[name], value)
            buffers = [(ctx.buffer(np.ascontiguousarray(a, np.float32).tobytes()), f"{a.shape[1]}f", k)
                       for k, a in p.attributes.items() if k in program]
            ibo = None if p.indices is None else ctx.buffer(np.ascontiguousarray(p.indices, np.int32).tobytes())
            vao = ctx.vertex_array(program, buffers, index_buffer=ibo, index_element_size=4)
            self.draws.append((p, vao))
        self._moderngl = moderngl

    def render(self) -> np.ndarray:
        """Draw every pass; returns the colour ``(height, width, 4)`` float32, row 0 at the bottom."""
        mgl, ctx = self._moderngl, self.ctx
        self.fbo.use()
        self.fbo.clear(*self.frame.clear_color, depth=1.0)
        ctx.front_face = "ccw"
        ctx.enable_direct(llvmpipe.GL_TEXTURE_CUBE_MAP_SEAMLESS)
        for unit, gl_tex, target, sampler in self.textures.values():
            gl_tex.use(unit)
            llvmpipe.apply_sampler_state(target, sampler)
        for p, vao in self.draws:
            flags = (mgl.DEPTH_TEST if p.depth_test else 0) | (mgl.CULL_FACE if p.cull_face else 0) \
                | (mgl.BLEND if p.blend else 0)
            ctx.disable(mgl.DEPTH_TEST | mgl.CULL_FACE | mgl.BLEND)
            if flags:
                ctx.enable(flags)
            if p.cull_face:
                ctx.cull_face = p.cull_face
            if p.blend:
                ctx.blend_func = tuple(getattr(mgl, f) for f in _BLEND[p.blend])
            vao.render(mgl.TRIANGLES)
        ctx.finish()
        return np.frombuffer(self.fbo.read(components=4, dtype="f4"), np.float32).reshape(
            self.frame.height, self.frame.width, 4).copy()

    def time(self, repeats: int = 5) -> dict:
        """Seconds per frame: warm-up first, then median, min and max of ``repeats`` renders."""
        self.render()
        times = []
        for _ in range(repeats):
            started = time.perf_counter()
            self.render()
            times.append(time.perf_counter() - started)
        return {"median": statistics.median(times), "min": min(times), "max": max(times)}


def psnr(a: np.ndarray, b: np.ndarray, peak: float = 1.0) -> float:
    """Peak signal-to-noise ratio in dB between two images in [0, peak] (clamped), over RGB."""
    a = np.clip(np.asarray(a, np.float64)[..., :3], 0, peak)
    b = np.clip(np.asarray(b, np.float64)[..., :3], 0, peak)
    mse = np.mean((a - b) ** 2)
    return float("inf") if mse == 0 else float(10 * np.log10(peak * peak / mse))
