"""The error a GLSL compiler reports: a message at a source line and column."""
from __future__ import annotations


class GLSLError(ValueError):
    """A GLSL compile or link error, ``"<stage> <line>:<column>: <message>"``.

    Attributes:
        line, column: 1-based source position (0 where the error has none).
        stage: "vertex", "fragment" or "" (the program as a whole).
    """

    def __init__(self, message: str, line: int = 0, column: int = 0, stage: str = ""):
        self.message, self.line, self.column, self.stage = message, line, column, stage
        where = f"{line}:{column}: " if line else ""
        super().__init__(f"{stage + ' ' if stage else ''}{where}{message}")

    def in_stage(self, stage: str) -> "GLSLError":
        """The same error, labelled with the shader stage it was found in."""
        return GLSLError(self.message, self.line, self.column, stage)
