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

from ..glsl.derivatives import check_precision


class Program:
    """Program(vertex=vs, fragment=fs, *, flat=(), discard=False, compile="auto", derivatives="fine").

    Args:
        vertex: the vertex shader ``vs(v, u) -> dict``.
        fragment: the fragment shader ``fs(f, u) -> (k, 4) float32``.
        flat: names of varyings declared ``flat``: not interpolated, every fragment of a
            triangle gets the value of its provoking (last) vertex (GL 4.6 §13.6).
        discard: True if ``fs`` may call ``f.discard(mask)``.
        compile: "auto" (default) runs ``fs`` as one fused numba kernel (softgl.compile)
            when it traces, else eagerly with one CompileFallbackWarning naming the
            operation and line; True compiles or raises; False runs ``fs`` eagerly, one
            numpy call per operation. The compiled path is used on the "numba" backend
            only, and not for shaders that ``discard``. A new shader compiles in 2-10 s
            (each new sampler state adds about 5 s, once per machine); kernels are cached
            on disk, so later processes load them in milliseconds.
        derivatives: what plain ``dFdx``, ``dFdy`` and ``fwidth`` compute in ``fs`` (GLSL
            4.60 §8.14.1 leaves the choice to the implementation): "fine" (default, per
            row and column of the quad, as Mesa llvmpipe does) or "coarse" (one value per
            quad). ``dFdxFine``, ``dFdxCoarse`` and the others are what their names say
            either way; the implicit LOD of ``texture()`` is per quad in both
            (softgl.glsl.derivatives).

    Further options (such as compiling ``fs`` into a fused per-tile kernel, see draw.py)
    are keyword-only, so they can be added without breaking callers.
    """

    def __init__(self, vertex, fragment, *, flat=(), discard: bool = False, compile="auto",
                 derivatives: str = "fine"):
        for name, fn in (("vertex", vertex), ("fragment", fragment)):
            if not callable(fn):
                raise TypeError(f"{name}: expected a callable shader, got {type(fn).__name__}")
        if isinstance(flat, str):
            flat = (flat,)
        self.vertex = vertex
        self.fragment = fragment
        self.flat = tuple(flat)
        self.discard = bool(discard)
        if compile not in (True, False, "auto"):
            raise ValueError(f"compile: expected True, False or 'auto', got {compile!r}")
        self.compile = compile
        self.derivatives = check_precision("derivatives", derivatives)
        self._compiler = None

    @classmethod
    def from_glsl(cls, vertex: str, fragment: str, *, compile="auto") -> "Program":
        """A Program from GLSL source (softgl.frontend.glsl_program; raises GLSLError)."""
        from ..frontend import glsl_program       # the front end sits above raster
        return glsl_program(vertex, fragment, compile=compile)

    @property
    def compiler(self):
        """The FragmentCompiler of ``fragment`` (None with compile=False or discard=True)."""
        if self.compile is False or (self.discard and self.compile == "auto"):
            return None
        if self._compiler is None:
            from ..compile import FragmentCompiler
            self._compiler = FragmentCompiler(self.fragment, self.compile, derivatives=self.derivatives)
        return self._compiler
