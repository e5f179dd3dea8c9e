"""The framebuffer: an RGBA32F colour buffer and a float32 depth buffer (GL 4.6 §9, §17.4).

Both are stored as GL stores them: row 0 is window y = 0 (the bottom row), so
``fb.color[y, x]`` is the pixel whose centre is at window (x + 0.5, y + 0.5). The
viewport is always the whole framebuffer (§13.8.1).
"""
from __future__ import annotations

import numpy as np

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

    Attributes:
        color: (height, width, 4) float32, RGBA, not clamped (a floating-point buffer, §17.3.6).
        depth: (height, width) float32 window depth in [0, 1].
    """

    def __init__(self, width: int, height: int):
        self.width = _size("width", width)
        self.height = _size("height", height)
        self.color = np.zeros((self.height, self.width, 4), np.float32)
        self.depth = np.ones((self.height, self.width), np.float32)

    def clear(self, color=(0.0, 0.0, 0.0, 0.0), depth: float = 1.0) -> None:
        """Fill the colour buffer with ``color`` (4 floats) and the depth buffer with ``depth``."""
        c = np.asarray(color, np.float32)
        if c.shape != (4,):
            raise ValueError(f"color: expected 4 floats (RGBA), got shape {c.shape}")
        if not 0.0 <= float(depth) <= 1.0:
            raise ValueError(f"depth: expected a value in [0, 1], got {depth}")
        self.color[0] = c                  # one row, then whole rows: fast wide copies
        self.color[1:] = self.color[0]
        self.depth.fill(depth)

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
