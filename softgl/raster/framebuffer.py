"""The framebuffer: a colour buffer and a float32 depth buffer (GL 4.6 §9, §17.4).

Both are stored as GL stores them: row 0 is window y = 0 (the bottom row), so
``fb.color[y, x]`` is the pixel whose centre is at window (x + 0.5, y + 0.5). The
viewport and scissor box are draw state (draw.py), the whole framebuffer by default.

The colour buffer's internal format (GL 4.6 Table 8.12) decides what a written value
becomes (blend.py): RGBA32F (default) keeps it, RGBA16F rounds it to float16, RGBA8
clamps it to [0, 1] and rounds 255 c to the nearest integer. ``fb.color`` is float32 in
every format, holding the stored values (k / 255 for RGBA8).
"""
from __future__ import annotations

import numpy as np

from .blend import FORMAT_RGBA8, FORMAT_RGBA16F, FORMAT_RGBA32F, write_array
from .depth import DEPTH_CODES, DEPTH_COMPONENT32F, DEPTH_FORMATS, stored_depth_array
from .state import gl_enum

RGBA8, RGBA16F, RGBA32F = 0x8058, 0x881A, 0x8814
#: GL's MAX_DRAW_BUFFERS (the minimum maximum, GL 4.6 Table 23.84)
MAX_DRAW_BUFFERS = 8
COLOR_FORMATS = {RGBA32F: "rgba32f", RGBA16F: "rgba16f", RGBA8: "rgba8"}
_FORMAT_CODES = {RGBA32F: FORMAT_RGBA32F, RGBA16F: FORMAT_RGBA16F, RGBA8: FORMAT_RGBA8}

#: Largest width or height accepted (GL's usual MAX_VIEWPORT_DIMS); it bounds the
#: fixed-point window coordinates of setup.py and the guard band of clip.py.
MAX_SIZE = 16384


def _size(name: str, value) -> int:
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
        raise TypeError(f"{name}: expected an int, got {type(value).__name__}")
    if not 1 <= value <= MAX_SIZE:
        raise ValueError(f"{name}: expected 1 <= {name} <= {MAX_SIZE}, got {value}")
    return int(value)


class Framebuffer:
    """A ``width`` x ``height`` render target.

    ``color_format``: RGBA32F (default; not clamped, §17.3.6), RGBA16F or RGBA8 (GL enums
    or "rgba32f", "rgba16f", "rgba8"). ``depth_format``: DEPTH_COMPONENT32F (default) or
    DEPTH_COMPONENT24 ("depth32f", "depth24"; depth.py). ``stencil``: an 8-bit stencil
    buffer, ``fb.stencil`` (height, width) uint8 (stencil.py).

    A sequence of formats makes one colour attachment per format (multiple render targets,
    GL 4.6 §9.2, §17.4.1), output i of the fragment shader going to attachment i.

    Attributes:
        color: (height, width, 4) float32, RGBA, the values the format stores (attachment 0).
        colors: the colour attachments, a list of such arrays (``colors[0] is color``).
        depth: (height, width) float32 window depth in [0, 1].
    """

    def __init__(self, width: int, height: int, *, color_format=RGBA32F, depth_format=DEPTH_COMPONENT32F,
                 stencil: bool = False):
        self.width = _size("width", width)
        self.height = _size("height", height)
        formats = color_format if isinstance(color_format, (tuple, list)) else (color_format,)
        if not 1 <= len(formats) <= MAX_DRAW_BUFFERS:
            raise ValueError(f"color_format: expected 1..{MAX_DRAW_BUFFERS} formats, got {len(formats)}")
        self.color_formats = tuple(gl_enum("color_format", f, COLOR_FORMATS) for f in formats)
        self.format_codes = tuple(_FORMAT_CODES[f] for f in self.color_formats)
        self.color_format, self.format_code = self.color_formats[0], self.format_codes[0]
        self.depth_format = gl_enum("depth_format", depth_format, DEPTH_FORMATS)
        self.depth_code = DEPTH_CODES[self.depth_format]
        self.colors = [np.zeros((self.height, self.width, 4), np.float32) for _ in formats]
        self.color = self.colors[0]
        self.depth = np.ones((self.height, self.width), np.float32)
        self.stencil = np.zeros((self.height, self.width), np.uint8) if stencil else None

    def clear(self, color=(0.0, 0.0, 0.0, 0.0), depth: float = 1.0, stencil: int = 0) -> None:
        """Fill every colour buffer with ``color`` (4 floats), the depth buffer with ``depth``
        and the stencil buffer (if any) with ``stencil`` (its low 8 bits)."""
        c = np.asarray(color, np.float32)
        if c.shape != (4,):
            raise ValueError(f"color: expected 4 floats (RGBA), got shape {c.shape}")
        if not 0.0 <= float(depth) <= 1.0:
            raise ValueError(f"depth: expected a value in [0, 1], got {depth}")
        for image, code in zip(self.colors, self.format_codes):
            stored = c
            if code != FORMAT_RGBA32F:     # the cleared value as the format stores it
                stored = write_array(np.zeros(7, np.int64), np.zeros(4, np.float32), np.ones(4, bool),
                                     code, c[None], c[None])[0]
            image[0] = stored              # one row, then whole rows: fast wide copies
            image[1:] = image[0]
        self.depth.fill(stored_depth_array(self.depth_code, np.float32([depth]))[0])
        if self.stencil is not None:
            self.stencil.fill(int(stencil) & 255)

    def save(self, path) -> None:
        """Write the colour buffer to an image file (PNG, JPEG, EXR, ...; see :func:`softgl.io.write_image`)."""
        from ..io import write_image

        write_image(path, self.color)

    def _repr_png_(self) -> bytes:
        """The colour buffer as PNG bytes, so Jupyter shows a framebuffer as its image."""
        from ..io import png_bytes

        return png_bytes(self.color)

    def __repr__(self) -> str:
        return f"Framebuffer({self.width}, {self.height})"
