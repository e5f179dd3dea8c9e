"""A frame: the draws of a scene, described once, run by softgl or by a real GL.

A scene builds a :class:`Frame` (size, clear colour, uniforms with their samplers, and
an ordered list of :class:`Pass` es). :func:`render_frame` runs it through softgl; the
same frame runs on Mesa llvmpipe with each pass's GLSL twin
(``softgl.testing.llvmpipe_frame``), which is how fidelity (PSNR) and speed ratios are
measured on identical inputs.
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

import softgl as sg

from .. import progress


@dataclass
class Pass:
    """One draw call: a Python program, the GLSL twin's stage defines, geometry and fixed-function state."""

    name: str
    program: sg.Program
    glsl: str                       # shader file in shaders_py/ (without .glsl)
    glsl_defines: tuple[str, str]   # (vertex stage define, fragment stage define)
    attributes: dict
    indices: np.ndarray | None = None
    depth_test: bool = True
    cull_face: str | None = None
    blend: str | None = None
    effect_defines: tuple[str, ...] = ()
    uniforms: dict = field(default_factory=dict)   # overrides of the frame's, for this pass only


@dataclass
class Frame:
    width: int
    height: int
    uniforms: dict
    passes: list[Pass]
    clear_color: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 1.0)
    timings: dict = field(default_factory=dict)

    def samplers(self) -> dict:
        """Every sampler uniform of the frame and its passes, by name."""
        merged = dict(self.uniforms)
        for p in self.passes:
            merged.update(p.uniforms)
        return {k: v for k, v in merged.items() if isinstance(v, (sg.sampler2D, sg.samplerCube))}


def check_effects(scene: str, effects, known) -> None:
    """ValueError naming the effects of ``effects`` that scene ``scene`` does not have (``known``)."""
    unknown = sorted(set(effects) - set(known))
    if unknown:
        raise ValueError(f"effects: unknown effect {', '.join(unknown)}; the {scene} scene has {', '.join(known)}")


def with_glsl_shaders(frame: Frame, compile="auto", source: str | None = None) -> Frame:
    """The same frame with every pass's program translated from GLSL (softgl.frontend):
    each pass's twin in shaders_py/, or ``source``, a file's text in the twins' layout
    (one ``#ifdef`` block per stage define, the effects as ``EFFECT_*`` defines)."""
    from shaders_py import glsl_stage

    passes = [replace(p, program=sg.Program.from_glsl(
        glsl_stage(p.glsl, p.glsl_defines[0], p.effect_defines, source),
        glsl_stage(p.glsl, p.glsl_defines[1], p.effect_defines, source), compile=compile))
        for p in frame.passes]
    return replace(frame, passes=passes, timings={})


def check_shaders(shaders: str) -> None:
    """A scene's ``shaders`` option: "python", "glsl" (the twins) or a GLSL file's path."""
    if shaders not in ("python", "glsl") and not (shaders.endswith(".glsl") and Path(shaders).is_file()):
        raise ValueError(f"shaders: expected 'python', 'glsl' or an existing .glsl file, got {shaders!r}")


def with_shaders(frame: Frame, shaders: str) -> Frame:
    """The frame with the shaders a scene's ``shaders`` option names (see check_shaders)."""
    if shaders == "python":
        return frame
    return with_glsl_shaders(frame, source=None if shaders == "glsl" else Path(shaders).read_text())


def render_frame(frame: Frame, stats: dict | None = None) -> np.ndarray:
    """Run every pass through softgl; returns the colour ``(height, width, 4)`` float32, row 0 at the bottom.

    ``frame.timings`` gets the seconds each pass took; ``stats``, if given, gets them as
    ``"seconds"`` and the lookups of every sampler as ``"lookups"``.
    """
    fb = sg.Framebuffer(frame.width, frame.height)
    fb.clear(color=frame.clear_color)
    with progress.task(f"render {frame.width}x{frame.height}", total=len(frame.passes)) as task:
        for p in frame.passes:
            started = time.perf_counter()
            sg.draw(fb, p.program, attributes=p.attributes, indices=p.indices,
                    uniforms={**frame.uniforms, **p.uniforms},
                    depth_test=p.depth_test, cull_face=p.cull_face, blend=p.blend)
            frame.timings[p.name] = time.perf_counter() - started
            task.step(p.name)
    if stats is not None:
        stats["lookups"] = {name: s.lookups for name, s in frame.samplers().items()}
        stats["seconds"] = dict(frame.timings)
    return fb.color
