"""A program: a vertex shader and a fragment shader written as Python functions over arrays.

``vs(v, u)`` runs once per draw over all vertices: ``v.<attribute>`` is an ``(n, ...)``
array, ``u.<uniform>`` whatever was passed in ``uniforms``. It returns a dict with
``"gl_Position"`` ``(n, 4)`` clip coordinates and any number of varyings ``(n, ...)``.

``fs(f, u)`` runs once per draw (or per bounded chunk of whole 2x2 quads) over all the
fragments to shade, quad-major (softgl.glsl.derivatives): ``f.<varying>`` ``(k, ...)``
float32, ``f.gl_FragCoord`` ``(k, 4)``, ``f.gl_FrontFacing`` ``(k,)`` bool. It returns the
colour ``(k, 4)`` float32. It may call ``f.discard(mask)`` with a ``(k,)`` bool mask (GLSL
``discard``) if the program is declared with ``discard=True`` -- as a GLSL compiler
knows statically that a shader contains ``discard``, which turns off early depth testing.
"""
from __future__ import annotations

import warnings

import numpy as np

from ..glsl.derivatives import check_precision
from .framebuffer import MAX_DRAW_BUFFERS


class _WindowLinear:
    """The fragment shader's ``f`` with ``noperspective`` varyings interpolated linearly in
    window space (GL 4.6 §14.6.1 eq. 14.11, GLSL §4.5).

    The vertex stage stores such a varying premultiplied by its vertex's clip w, so the
    perspective-correct rule of fragments.py yields sum_i b_i g_i / (1 / w), which times
    gl_FragCoord.w (= 1 / w) is the window-space sum_i b_i g_i; clipping (clip.py, linear
    in clip space) keeps the identity, as lerp(g w) / lerp(w) is the window-linear value
    at the new vertex. One interpolation rule serves all three qualifiers, compiled or not.
    """

    def __init__(self, f, names):
        self._f, self._names = f, names

    def __setattr__(self, name, value):
        if name.startswith("_"):
            object.__setattr__(self, name, value)
        else:                                  # f.gl_FragDepth = ...
            setattr(self._f, name, value)

    def __getattr__(self, name):
        value = getattr(self._f, name)
        if name not in self._names:
            return value
        fc = self._f.gl_FragCoord
        if isinstance(value, np.ndarray):      # (k, ...) arrays
            return value * fc[:, 3].reshape((-1,) + (1,) * (value.ndim - 1))
        return value * (fc[..., 3] if value.vshape == () else fc[..., 3:4])   # traced, no k axis


def _window_linear(fragment, names):
    def fs(f, u):
        return fragment(_WindowLinear(f, names), u)
    fs.__qualname__ = getattr(fragment, "__qualname__", "fragment")
    return fs


class Program:
    """Program(vertex=vs, fragment=fs, *, flat=(), noperspective=(), discard=False, compile="auto",
    derivatives="fine").

    Args:
        vertex: the vertex shader ``vs(v, u) -> dict``.
        fragment: the fragment shader ``fs(f, u) -> (k, 4) float32``.
        flat: names of varyings declared ``flat``: not interpolated, every fragment of a
            triangle gets the value of its provoking vertex (GL 4.6 §13.6; the last one
            unless draw(provoking_vertex=FIRST_VERTEX_CONVENTION)).
        noperspective: names of varyings declared ``noperspective``: interpolated linearly
            in window space (§14.6.1 eq. 14.11) instead of perspective-correctly.
        discard: True if ``fs`` may call ``f.discard(mask)``.
        compile: "auto" (default) runs ``fs`` as one fused numba kernel (softgl.compile)
            when it traces, else eagerly with one CompileFallbackWarning naming the
            operation and line; True compiles or raises; False runs ``fs`` eagerly, one
            numpy call per operation. The compiled path is used on the "numba" backend
            only, and not for shaders that ``discard``. A new shader compiles in 2-10 s
            (each new sampler state adds about 5 s, once per machine); kernels are cached
            on disk, so later processes load them in milliseconds.
        outputs: how many colour outputs ``fs`` has (GL 4.6 §17.4.1, multiple render
            targets): with more than one it returns a tuple, entry i (a (k, 4) array, or
            None where the shader writes nothing) going to colour attachment i.
        writes_depth: True if ``fs`` sets ``f.gl_FragDepth`` ((k,) or (k, 1)), the depth
            tested and stored instead of the interpolated one (§15.2.3); as a GLSL
            compiler knows statically, this turns early depth testing off.
        derivatives: what plain ``dFdx``, ``dFdy`` and ``fwidth`` compute in ``fs`` (GLSL
            4.60 §8.14.1 leaves the choice to the implementation): "fine" (default, per
            row and column of the quad, as Mesa llvmpipe does) or "coarse" (one value per
            quad). ``dFdxFine``, ``dFdxCoarse`` and the others are what their names say
            either way; the implicit LOD of ``texture()`` is per quad in both
            (softgl.glsl.derivatives).

    Further options (such as compiling ``fs`` into a fused per-tile kernel, see draw.py)
    are keyword-only, so they can be added without breaking callers.
    """

    def __init__(self, vertex, fragment, *, flat=(), noperspective=(), discard: bool = False,
                 compile="auto", derivatives: str = "fine", outputs: int = 1,
                 writes_depth: bool = False):
        for name, fn in (("vertex", vertex), ("fragment", fragment)):
            if not callable(fn):
                raise TypeError(f"{name}: expected a callable shader, got {type(fn).__name__}")
        flat = (flat,) if isinstance(flat, str) else tuple(flat)
        noperspective = (noperspective,) if isinstance(noperspective, str) else tuple(noperspective)
        both = set(flat) & set(noperspective)
        if both:
            raise ValueError(f"noperspective: {sorted(both)} are also flat")
        self.vertex = vertex
        self.fragment = _window_linear(fragment, noperspective) if noperspective else fragment
        self.flat = flat
        self.noperspective = noperspective
        self.discard = bool(discard)
        if compile not in (True, False, "auto"):
            raise ValueError(f"compile: expected True, False or 'auto', got {compile!r}")
        self.compile = compile
        self.derivatives = check_precision("derivatives", derivatives)
        if isinstance(outputs, bool) or not isinstance(outputs, int) or not 1 <= outputs <= MAX_DRAW_BUFFERS:
            raise ValueError(f"outputs: expected an int 1..{MAX_DRAW_BUFFERS}, got {outputs!r}")
        self.outputs = outputs
        self.writes_depth = bool(writes_depth)
        self._compiler = None
        self._warned = False

    @classmethod
    def from_glsl(cls, vertex: str, fragment: str, *, compile="auto") -> "Program":
        """A Program from GLSL source (softgl.frontend.glsl_program; raises GLSLError)."""
        from ..frontend import glsl_program       # the front end sits above raster
        return glsl_program(vertex, fragment, compile=compile)

    @property
    def eager_only(self) -> str | None:
        """What of this program the fused compiler cannot express (None: nothing)."""
        if self.outputs > 1:
            return f"{self.outputs} colour outputs (multiple render targets)"
        if self.writes_depth:
            return "gl_FragDepth"
        return None

    @property
    def compiler(self):
        """The FragmentCompiler of ``fragment`` (None with compile=False or discard=True,
        or, with one CompileFallbackWarning naming it, for what only runs eagerly)."""
        if self.compile is False or (self.discard and self.compile == "auto"):
            return None
        if self.eager_only is not None:
            from ..compile import CompileFallbackWarning
            if self.compile is True:
                raise ValueError(f"compile=True: softgl.compile cannot compile {self.eager_only}")
            if not self._warned:
                self._warned = True
                warnings.warn(f"softgl.compile: fragment shader {getattr(self.fragment, '__qualname__', '?')!r} "
                              f"runs eagerly: {self.eager_only}", CompileFallbackWarning, stacklevel=4)
            return None
        if self._compiler is None:
            from ..compile import FragmentCompiler
            self._compiler = FragmentCompiler(self.fragment, self.compile, derivatives=self.derivatives)
        return self._compiler
