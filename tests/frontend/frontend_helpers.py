"""Draw a GLSL fragment shader over the whole window (uv in [0, 1]) and return the colour."""
import numpy as np

import softgl as sg

QUAD = np.array([[-1, -1], [3, -1], [-1, 3]], np.float32)    # one triangle over the window
VERTEX = """#version 130
in vec2 a_pos;
out vec2 uv;
void main() { uv = a_pos * 0.5 + 0.5; gl_Position = vec4(a_pos, 0.0, 1.0); }
"""


def shade(fragment: str, uniforms=None, size=4, compile=False) -> np.ndarray:
    """(size, size, 4) float32 colour, row 0 at the bottom (eager unless ``compile``)."""
    fb = sg.Framebuffer(size, size)
    sg.draw(fb, sg.Program.from_glsl(VERTEX, fragment, compile=compile), attributes={"a_pos": QUAD},
            uniforms=uniforms or {}, depth_test=False)
    return fb.color


def fragment(body: str, decls: str = "") -> str:
    """A #version 130 fragment shader with input ``uv`` and output ``color``."""
    return f"#version 130\nin vec2 uv;\nout vec4 color;\n{decls}\nvoid main() {{\n{body}\n}}\n"
