"""moderngl's Texture, TextureCube, depth textures and Renderbuffer over softgl textures.

Each object keeps its level-0 image as GL stores it (GL 4.6 §8.5, §9.2.4): rows from the
bottom (t = 0) up, ``components`` channels of the dtype "f1" (unsigned normalized byte),
"f2" (half) or "f4" (float); depth images are float32. Bytes in (``data=``, ``write``)
and out (``read``) are that layout, rows padded to ``alignment`` (GL_UNPACK_ALIGNMENT /
GL_PACK_ALIGNMENT, §8.4.3). A draw samples them through softgl (``sampled``) with the
texture's state (§8.10) or a bound Sampler's, and renders into them (``load`` / ``store``).
"""
from __future__ import annotations

import numpy as np

from .. import enums
from ..texture import sampler2D, samplerCube
from ..texture import Sampler as SGSampler
from ..texture import Texture2D as SGTexture2D
from ..texture import TextureCube as SGTextureCube
from .buffer import as_bytes
from .errors import Error

DTYPES = {"f1": np.uint8, "f2": np.float16, "f4": np.float32}
LINEAR, LINEAR_MIPMAP_LINEAR = 0x2601, 0x2703


def _dtype(dtype: str):
    if dtype not in DTYPES:
        raise NotImplementedError(f"softgl.moderngl: texture dtype {dtype!r} (softgl samples "
                                  f"'f1', 'f2' and 'f4' textures; integer textures are not supported)")
    return DTYPES[dtype]


def _size(name: str, size, n: int) -> tuple:
    if not isinstance(size, (tuple, list)) or len(size) != n or any(
            isinstance(v, bool) or not isinstance(v, (int, np.integer)) or v < 1 for v in size):
        raise ValueError(f"{name}: expected {n} positive ints, got {size!r}")
    return tuple(int(v) for v in size)


def unpack(name: str, data, shape: tuple, dtype, alignment: int) -> np.ndarray:
    """Bytes of ``shape[:-3]`` images of (h, w, c) texels, rows padded to ``alignment``."""
    if alignment not in (1, 2, 4, 8):
        raise ValueError(f"alignment: expected 1, 2, 4 or 8, got {alignment!r}")
    *lead, h, w, c = shape
    item = np.dtype(dtype).itemsize
    row = -(-w * c * item // alignment) * alignment
    images = int(np.prod(lead)) if lead else 1
    if data is None:
        return np.zeros(shape, dtype)
    b = as_bytes(name, data)
    if len(b) != images * h * row:
        raise Error(f"{name}: expected {images * h * row} bytes for {w}x{h} texels of {c} "
                    f"components ({np.dtype(dtype).name}, alignment {alignment}), got {len(b)}")
    raw = np.frombuffer(b, np.uint8).reshape(images * h, row)[:, :w * c * item]
    return raw.copy().view(dtype).reshape(shape)


def pack(image: np.ndarray, alignment: int) -> bytes:
    """The bytes of ``image`` (..., h, w, c), each row padded to ``alignment``."""
    h, w, c = image.shape[-3:]
    rows = np.ascontiguousarray(image).reshape(-1, w * c).view(np.uint8)
    pad = -rows.shape[1] % alignment
    return (np.pad(rows, ((0, 0), (0, pad))) if pad else rows).tobytes()


def decode(image: np.ndarray) -> np.ndarray:
    """Stored texels as float32; unorm8 as llvmpipe converts it, c * float32(1 / 255) (§2.3.5.1)."""
    if image.dtype == np.uint8:
        return image.astype(np.float32) * np.float32(1 / 255)
    return image.astype(np.float32)


def to_rgba(image: np.ndarray) -> np.ndarray:
    """Stored texels as float32 RGBA, missing channels G = B = 0, A = 1 (Table 15.1)."""
    f = decode(image)
    if f.shape[-1] == 4:
        return f
    fill = np.broadcast_to(np.array([0, 0, 0, 1], np.float32)[f.shape[-1]:], f.shape[:-1] + (4 - f.shape[-1],))
    return np.concatenate([f, fill], axis=-1)


def from_rgba(rgba: np.ndarray, dtype, components: int) -> np.ndarray:
    """Float RGBA stored in a colour buffer of ``dtype``; unorm8 is round(255 clamp(c))
    (§2.3.5.2), computed as llvmpipe does: the product in float32, rounded half to even."""
    c = rgba[..., :components]
    if dtype != np.uint8:
        return c.astype(dtype)
    return np.rint(np.clip(c.astype(np.float32), 0, 1) * np.float32(255)).astype(np.uint8)


def depth24(depth: np.ndarray) -> np.ndarray:
    """Window depth as a DEPTH_COMPONENT24 buffer holds it, moderngl's depth format:
    round(d (2^24 - 1)) / (2^24 - 1) (§13.8.1, §2.3.5.2)."""
    top = np.float64(2 ** 24 - 1)
    return (np.rint(np.clip(depth, 0.0, 1.0).astype(np.float64) * top) / top).astype(np.float32)


class _Sampling:
    """The sampler state a texture object carries (GL 4.6 §8.10), as moderngl exposes it."""

    def _init_state(self, repeat: bool):
        self.filter = (LINEAR, LINEAR)
        self.wrap = [enums.REPEAT if repeat else enums.CLAMP_TO_EDGE] * 3      # S, T, R
        self.anisotropy = 1.0
        self.border = (0.0, 0.0, 0.0, 0.0)
        self.min_lod, self.max_lod = -1000.0, 1000.0
        self._max_level = 1000

    def _repeat(axis: int):
        def get(self) -> bool:
            return self.wrap[axis] == enums.REPEAT

        def put(self, value) -> None:
            self.wrap[axis] = enums.REPEAT if value else enums.CLAMP_TO_EDGE
        return property(get, put)

    repeat_x, repeat_y, repeat_z = _repeat(0), _repeat(1), _repeat(2)
    del _repeat

    @property
    def border_color(self) -> tuple:
        return self.border

    @border_color.setter
    def border_color(self, value) -> None:
        """As moderngl: setting a border colour makes every axis CLAMP_TO_BORDER."""
        self.border = tuple(float(c) for c in value)
        self.wrap = [enums.CLAMP_TO_BORDER] * 3

    def sg_sampler(self, unorm: bool, seamless: bool, max_level: int) -> SGSampler:
        """The softgl Sampler; a unorm texture clamps the border colour to [0, 1] (§8.14.2).
        ``max_level`` is the texture's (TEXTURE_MAX_LEVEL is texture state, not sampler state)."""
        border = tuple(min(max(c, 0.0), 1.0) for c in self.border) if unorm else self.border
        if self.compare_func not in ("", "?"):
            raise NotImplementedError(f"softgl.moderngl: depth comparison (compare_func "
                                      f"{self.compare_func!r}); set compare_func = '' to sample depth")
        return SGSampler(min_filter=self.filter[0], mag_filter=self.filter[1], wrap_s=self.wrap[0],
                         wrap_t=self.wrap[1], wrap_r=self.wrap[2], border_color=border,
                         min_lod=self.min_lod, max_lod=self.max_lod, seamless=seamless,
                         max_anisotropy=max(1.0, float(self.anisotropy)), max_level=max_level)


class _Image(_Sampling):
    """A texture's images (``image``, then ``levels`` 1..n once mipmaps are built) and
    their softgl texture, rebuilt when they change."""

    def build_mipmaps(self, base=0, max_level=1000) -> None:
        """glGenerateMipmap (§8.14.4, Mesa's filter); the filter becomes
        (LINEAR_MIPMAP_LINEAR, LINEAR), as moderngl sets it. Levels stay as built until the
        next build_mipmaps, as in GL: writing level 0 does not regenerate them."""
        if base:
            raise NotImplementedError("softgl.moderngl: build_mipmaps with base > 0")
        built = self._kind(self.image, mipmaps=True, mipmap_filter="bilinear")
        self.levels = [from_rgba(np.stack([built.level(d, f) for f in range(built.faces)]),
                                 self.image.dtype, self.components).reshape(
                           self.image.shape[:-3] + built.level(d).shape[:2] + (self.components,))
                       for d in range(1, built.n_levels)]
        self._max_level, self._sg = int(max_level), None
        self.filter = (LINEAR_MIPMAP_LINEAR, LINEAR)

    def use(self, location=0) -> None:
        self.ctx.bind_texture(location, self)

    @property
    def swizzle(self) -> str:
        return "RGBA"

    @swizzle.setter
    def swizzle(self, value) -> None:
        if value != "RGBA":
            raise NotImplementedError(f"softgl.moderngl: texture swizzle {value!r} (RGBA only)")

    def changed(self) -> None:
        self._sg = None

    def sg_texture(self):
        if self._sg is None:
            self._sg = self._kind([decode(lv) for lv in [self.image] + self.levels])
        return self._sg

    def sampled(self, sampler=None, seamless: bool = True):
        """The texture as a softgl sampler uniform, with its own or ``sampler``'s state."""
        bind = samplerCube if self._kind is SGTextureCube else sampler2D
        state = (sampler or self).sg_sampler(self.image.dtype == np.uint8, seamless, self._max_level)
        return bind(self.sg_texture(), state)

    def release(self) -> None:
        self._sg = None


def _region(viewport, size) -> tuple:
    if viewport is None:
        return (0, 0) + tuple(size)
    return (0, 0, *viewport) if len(viewport) == 2 else tuple(viewport)


class Texture(_Image):
    """ctx.texture(size, components, data=None, samples=0, alignment=1, dtype="f1") and
    ctx.depth_texture(size, data=None, samples=0, alignment=4)."""

    _kind = SGTexture2D

    def __init__(self, ctx, size, components, data=None, samples=0, alignment=1, dtype="f1",
                 depth=False):
        if samples:
            raise NotImplementedError("softgl.moderngl: multisample textures (samples > 0)")
        if not isinstance(components, int) or not 1 <= components <= 4:
            raise ValueError(f"components: expected 1..4, got {components!r}")
        self.ctx, self.extra, self.samples = ctx, None, 0
        self.width, self.height = _size("size", size, 2)
        self.components, self.dtype, self.depth = components, dtype, depth
        self.image = unpack("data", data, (self.height, self.width, components), _dtype(dtype), alignment)
        self.levels, self._sg = [], None
        self._init_state(repeat=not depth)
        self.compare_func = "<=" if depth else ""

    @property
    def size(self) -> tuple:
        return self.width, self.height

    def write(self, data, viewport=None, level=0, alignment=1) -> None:
        if level:
            raise NotImplementedError("softgl.moderngl: writing mip levels other than 0")
        x, y, w, h = _region(viewport, self.size)
        self.image[y:y + h, x:x + w] = unpack("data", data, (h, w, self.components), self.image.dtype, alignment)
        self.changed()

    def read(self, level=0, alignment=1) -> bytes:
        if level:
            raise NotImplementedError("softgl.moderngl: reading mip levels other than 0")
        return pack(self.image, alignment)

    # as a framebuffer attachment
    def load(self) -> np.ndarray:
        return self.image[..., 0].astype(np.float32) if self.depth else to_rgba(self.image)

    def store(self, values: np.ndarray) -> None:
        self.image[...] = (depth24(values).reshape(self.image.shape) if self.depth
                           else from_rgba(values, self.image.dtype, self.components))
        self.changed()


class TextureCube(_Image):
    """ctx.texture_cube(size, components, data=None, alignment=1, dtype="f1"): six faces
    +X, -X, +Y, -Y, +Z, -Z one after the other in ``data`` (§8.13)."""

    _kind = SGTextureCube

    def __init__(self, ctx, size, components, data=None, alignment=1, dtype="f1"):
        w, h = _size("size", size, 2)
        if w != h:
            raise Error(f"size: cube map faces must be square, got {w}x{h}")
        if not isinstance(components, int) or not 1 <= components <= 4:
            raise ValueError(f"components: expected 1..4, got {components!r}")
        self.ctx, self.extra, self.size, self.components, self.dtype = ctx, None, (w, h), components, dtype
        self.depth = False
        self.image = unpack("data", data, (6, h, w, components), _dtype(dtype), alignment)
        self.levels, self._sg = [], None
        self._init_state(repeat=True)
        self.compare_func = ""

    def write(self, face, data, viewport=None, alignment=1) -> None:
        if not 0 <= face < 6:
            raise ValueError(f"face: expected 0..5, got {face!r}")
        x, y, w, h = _region(viewport, self.size)
        self.image[face, y:y + h, x:x + w] = unpack("data", data, (h, w, self.components),
                                                    self.image.dtype, alignment)
        self.changed()

    def read(self, face, alignment=1) -> bytes:
        return pack(self.image[face], alignment)


class Renderbuffer:
    """ctx.renderbuffer(size, components=4, samples=0, dtype="f1") and depth_renderbuffer."""

    def __init__(self, ctx, size, components=4, samples=0, dtype="f1", depth=False):
        if samples:
            raise NotImplementedError("softgl.moderngl: multisample renderbuffers (samples > 0)")
        self.ctx, self.extra, self.samples = ctx, None, 0
        self.width, self.height = _size("size", size, 2)
        self.components, self.dtype, self.depth = components, dtype, depth
        shape = (self.height, self.width) + (() if depth else (components,))
        self.image = np.ones(shape + (1,), np.float32) if depth else np.zeros(shape, _dtype(dtype))

    @property
    def size(self) -> tuple:
        return self.width, self.height

    load, store = Texture.load, Texture.store

    def changed(self) -> None:
        """Nothing samples a renderbuffer."""

    def release(self) -> None:
        pass


class Sampler(_Sampling):
    """ctx.sampler(repeat_x=True, ..., filter=None, anisotropy=1.0, compare_func="?",
    border_color=None, min_lod=-1000.0, max_lod=1000.0, texture=None): a sampler object
    (§8.2) that overrides the state of the texture bound to the same unit."""

    def __init__(self, ctx, repeat_x=True, repeat_y=True, repeat_z=True, filter=None,
                 anisotropy=1.0, compare_func="?", border_color=None, min_lod=-1000.0,
                 max_lod=1000.0, texture=None):
        self.ctx, self.extra, self.texture = ctx, None, texture
        self._init_state(repeat=True)
        self.repeat_x, self.repeat_y, self.repeat_z = repeat_x, repeat_y, repeat_z
        self.filter = tuple(filter or (LINEAR, LINEAR))
        self.anisotropy, self.compare_func = anisotropy, compare_func
        if border_color is not None:
            self.border_color = border_color
        self.min_lod, self.max_lod = min_lod, max_lod

    def use(self, location=0) -> None:
        self.ctx.bind_sampler(location, self)
        if self.texture is not None:
            self.texture.use(location)

    def clear(self, location=0) -> None:
        self.ctx.bind_sampler(location, None)

    def release(self) -> None:
        pass
