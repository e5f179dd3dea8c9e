"""moderngl's Framebuffer: colour and depth attachments, clear and read (GL 4.6 §9, §17.4, §18.2).

Attachments are Textures or Renderbuffers holding their images as GL stores them (row 0
= the bottom row). ``viewport``, ``scissor`` (None: the scissor test is off),
``color_mask`` and ``depth_mask`` are per framebuffer, as moderngl keeps them; moderngl
applies ``color_mask`` when the framebuffer is used or cleared (``active_color_mask``),
``depth_mask`` at once.
"""
from __future__ import annotations

import numpy as np

from .errors import Error
from .textures import DTYPES, from_rgba, pack


class Framebuffer:
    """ctx.framebuffer(color_attachments=(), depth_attachment=None)."""

    def __init__(self, ctx, color_attachments=(), depth_attachment=None):
        if not isinstance(color_attachments, (list, tuple)):
            color_attachments = (color_attachments,)
        self.ctx, self.extra = ctx, None
        self.color_attachments = tuple(color_attachments)
        self.depth_attachment = depth_attachment
        every = self.color_attachments + ((depth_attachment,) if depth_attachment else ())
        if not every:
            raise Error("the framebuffer is empty")
        if any(a.depth for a in self.color_attachments):
            raise Error("color_attachments: a depth texture or renderbuffer is not a colour attachment")
        if depth_attachment is not None and not depth_attachment.depth:
            raise Error("depth_attachment: expected a depth texture or depth renderbuffer")
        sizes = {a.size for a in every}
        if len(sizes) != 1:
            raise Error(f"the attachments have different sizes {sorted(sizes)}")
        self.size = every[0].size
        self.width, self.height = self.size
        self.samples = 0
        self.viewport = (0, 0, self.width, self.height)
        self.scissor = None
        self.color_mask = self.active_color_mask = (True, True, True, True)
        self.depth_mask = True

    def use(self) -> None:
        """Bind for drawing; as in moderngl, this is when ``color_mask`` takes effect."""
        self.ctx.fbo = self
        self.active_color_mask = self.color_mask

    def clear(self, red=0.0, green=0.0, blue=0.0, alpha=0.0, depth=1.0, viewport=None, color=None):
        """moderngl's clear: every colour channel (moderngl clears through the colour
        mask, then applies it) and the depth buffer where depth_mask allows, inside
        ``viewport`` (or the scissor box, or everywhere)."""
        if color is not None:
            red, green, blue, alpha, *_ = tuple(color) + (0.0, 0.0, 0.0, 0.0)
        box = viewport if viewport is not None else self.scissor
        self.clear_buffers(box, (red, green, blue, alpha), depth if self.depth_mask else None, (True,) * 4)
        self.active_color_mask = self.color_mask

    def clear_buffers(self, box, rgba, depth, color_mask) -> None:
        """glClear (§17.4.3) inside ``box`` (x, y, w, h; None: everywhere): the colour
        buffers' channels ``color_mask`` lets through to ``rgba`` (None: not cleared),
        the depth buffer to ``depth`` (None: not cleared)."""
        x, y, w, h = (0, 0, self.width, self.height) if box is None else (
            (0, 0, *box) if len(box) == 2 else tuple(box))
        region = np.s_[max(y, 0):max(y + h, 0), max(x, 0):max(x + w, 0)]
        mask = np.array(color_mask, bool)
        for a in self.color_attachments if rgba is not None else ():
            values = a.load()
            values[region] = np.where(mask, np.array(rgba, np.float32), values[region])
            a.store(values)
        if self.depth_attachment is not None and depth is not None:
            d = self.depth_attachment.load()
            d[region] = np.float32(min(max(depth, 0.0), 1.0))
            self.depth_attachment.store(d)

    def read(self, viewport=None, components=3, attachment=0, alignment=1, dtype="f1", clamp=False) -> bytes:
        """glReadPixels (§18.2): rows from the bottom, ``components`` channels of ``dtype``;
        ``attachment=-1`` reads the depth buffer (float32)."""
        x, y, w, h = (0, 0, self.width, self.height) if viewport is None else (
            (0, 0, *viewport) if len(viewport) == 2 else tuple(viewport))
        if x < 0 or y < 0 or x + w > self.width or y + h > self.height:
            raise NotImplementedError("softgl.moderngl: reading outside the framebuffer")
        if attachment == -1:
            if self.depth_attachment is None:
                raise Error("the framebuffer has no depth attachment")
            if dtype not in ("f4", "f1"):
                raise NotImplementedError(f"softgl.moderngl: reading depth as {dtype!r}")
            d = self.depth_attachment.load()[y:y + h, x:x + w, None]
            return pack(d.astype(np.float32) if dtype == "f4" else from_rgba(d, np.uint8, 1), alignment)
        if not 0 <= attachment < len(self.color_attachments):
            raise Error(f"attachment: expected -1 or 0..{len(self.color_attachments) - 1}, got {attachment}")
        if dtype not in DTYPES:
            raise NotImplementedError(f"softgl.moderngl: reading pixels as {dtype!r} (f1, f2, f4 only)")
        if not 1 <= components <= 4:
            raise ValueError(f"components: expected 1..4, got {components!r}")
        rgba = self.color_attachments[attachment].load()[y:y + h, x:x + w]
        if clamp:
            rgba = np.clip(rgba, 0.0, 1.0)
        return pack(from_rgba(rgba, DTYPES[dtype], components), alignment)

    @property
    def bits(self) -> dict:
        return {"red": 8, "green": 8, "blue": 8, "alpha": 8, "depth": 24, "stencil": 0}

    def release(self) -> None:
        """Nothing to free: the attachments own the images."""
