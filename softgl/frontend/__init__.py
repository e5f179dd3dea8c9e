"""GLSL source -> softgl shaders: preprocess, parse, type-check, translate (GLSL 4.60).

    prog = softgl.glsl_program(vertex=VS, fragment=FS)     # == softgl.Program.from_glsl(...)

The translation emits what a hand-written Python shader would be (``prog.glsl.fragment.python``
shows it), so shaders from GLSL run on the same pipeline. Errors are ``GLSLError`` with
``line:column``; valid GLSL that needs a feature softgl lacks raises ``Unsupported``.
"""
from .errors import GLSLError
from .program import GLSLProgram, glsl_program
from .translate import Unsupported

__all__ = ["GLSLError", "GLSLProgram", "Unsupported", "glsl_program"]
