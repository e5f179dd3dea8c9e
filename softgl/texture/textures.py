"""Texture objects: Texture2D and TextureCube (GL 4.6 §8.5, §8.13, §8.14.4).

Texels are stored as GL stores them (row 0 is t = 0), in their uploaded format
(``formats``: unorm8 packed one word per texel, the others (texels, channels)), in one
contiguous buffer, ``texels``, that both sampling paths read and decode at the tap:
image ``k = face * n_levels + level`` starts at row ``offsets[k]`` and is
``sizes[level] = (width, height)``, row-major (texel (i, j) at ``offsets[k] + j * w + i``).
An RGBA8 texture takes 4 bytes a texel, an R8 mask one.
"""
from __future__ import annotations

import numpy as np

from .cube_mipmaps import average_cube_edges
from .formats import Format, image_format
from .mipmaps import check_chain, full_chain_length, reduction
from .packed import stored as packed_stored
from .targets import LevelSizes


class _Texture(LevelSizes):
    """Shared storage of a texture's faces x levels (see the module docstring)."""

    faces = 1

    def __init__(self, name: str, levels, mipmaps: bool, srgb: bool, ndim: int, mipmap_filter: str,
                 smooth=None):
        downsample = reduction(mipmap_filter)
        given = list(levels) if isinstance(levels, (list, tuple)) else [levels]
        if not given:
            raise ValueError(f"{name}: expected an image or a non-empty list of levels")
        if mipmaps and len(given) > 1:
            raise ValueError("mipmaps: levels were given level by level; pass mipmaps=False")
        arrays = [image_format(f"{name}[{d}]" if len(given) > 1 else name, lv, srgb, ndim)
                  for d, lv in enumerate(given)]
        fmt = arrays[0][1]
        if any(f != fmt for _, f in arrays):
            raise ValueError(f"{name}: every level must have the format of level 0 ({fmt})")
        stored = [fmt.encode(self._check_faces(name, a)) for a, _ in arrays]
        check_chain(name, [(lv.shape[ndim - 2], lv.shape[ndim - 3]) for lv in stored])
        if mipmaps:
            h, w = stored[0].shape[ndim - 3:ndim - 1]
            decoded = fmt.decode_stored(stored[0])
            while len(stored) < full_chain_length(w, h):
                nxt = np.stack([downsample(f) for f in decoded.reshape((-1,) + decoded.shape[-3:])])
                nxt = smooth(nxt) if smooth else nxt
                q = fmt.quantize(nxt.reshape(decoded.shape[:-3] + nxt.shape[1:]))
                stored.append(fmt.encode(q))
                decoded = fmt.decode(q)
        self.format = fmt
        self.n_levels = len(stored)
        self.sizes = np.array([(lv.shape[ndim - 2], lv.shape[ndim - 3]) for lv in stored], np.int64)
        per_face = [lv.reshape((self.faces, -1) + lv.shape[ndim - 1:]) for lv in stored]   # [level][face]
        blocks = [per_face[d][f] for f in range(self.faces) for d in range(self.n_levels)]
        counts = np.array([len(b) for b in blocks], np.int64)
        self.offsets = np.concatenate([[0], np.cumsum(counts)[:-1]]).astype(np.int64)
        self.texels = np.ascontiguousarray(np.concatenate(blocks))

    @staticmethod
    def _check_faces(name, level):
        return level

    @classmethod
    def from_packed(cls, words, internal_format: str, **options):
        """A texture of packed uint32 ``words`` (one per texel, the image's shape without its
        channel axis) of GL ``internal_format`` "RGB10_A2", "R11F_G11F_B10F" or "RGB9_E5",
        as glTexImage with the matching packed type uploads them (softgl.texture.packed,
        GL 4.6 §8.4.4, §2.3.4, §8.5.2); ``options`` are the constructor's keywords. Texels
        decode exactly at upload (float16 RGB, float32 RGBA for RGB10_A2); generated mip
        levels are rounded to that storage, not back to the packed format."""
        if options.get("srgb"):
            raise ValueError("srgb: the packed formats are linear (GL has no sRGB variant of them)")
        return cls(packed_stored(words, internal_format), **options)

    def storage(self) -> dict[str, np.ndarray]:
        """The texture as plain arrays (its format as a string), for :meth:`from_storage`; e.g. to
        cache on disk. ``data`` holds the stored texels (``texels``)."""
        fmt = self.format
        return {"data": self.texels, "sizes": self.sizes, "offsets": self.offsets,
                "format": np.array(f"{np.dtype(fmt.dtype).str},{fmt.channels},{int(fmt.srgb)}")}

    @classmethod
    def from_storage(cls, storage: dict):
        """The texture that :meth:`storage` described, without decoding or filtering anything again."""
        dtype, channels, srgb = str(storage["format"]).split(",")
        tex = cls.__new__(cls)
        tex.format = Format(np.dtype(dtype), int(channels), bool(int(srgb)))
        tex.texels = np.ascontiguousarray(storage["data"])
        tex.sizes = np.ascontiguousarray(storage["sizes"], np.int64)
        tex.offsets = np.ascontiguousarray(storage["offsets"], np.int64)
        tex.n_levels = len(tex.sizes)
        want = tex.format.encode(np.zeros((1, tex.format.channels), tex.format.dtype))
        if (len(tex.offsets) != tex.faces * tex.n_levels or tex.texels.dtype != want.dtype
                or tex.texels.shape[1:] != want.shape[1:]):
            raise ValueError(f"storage: {len(tex.offsets)} images of {tex.texels.shape} {tex.texels.dtype} "
                             f"texels do not make a {cls.__name__} of {tex.n_levels} levels")
        return tex

    def level(self, d: int, face: int = 0) -> np.ndarray:
        """Level ``d`` (of ``face``) decoded, (height, width, 4) float32, row 0 = t = 0."""
        w, h = self.sizes[d]
        k = self.offsets[face * self.n_levels + d]
        return self.format.decode_stored(self.texels[k:k + w * h]).reshape(h, w, 4)

    def fetch(self, rows: np.ndarray) -> np.ndarray:
        """Texels ``rows`` of the store (image offset + j * w + i), decoded: (..., 4) float32."""
        return self.format.decode_stored(self.texels[rows])

    @property
    def data(self) -> np.ndarray:
        """Every texel decoded, (total texels, 4) float32, in the order of ``texels`` (a copy)."""
        return self.format.decode_stored(self.texels)

    @property
    def nbytes(self) -> int:
        """Bytes the texel store takes."""
        return int(self.texels.nbytes)

    def _repr_png_(self) -> bytes:
        """Level 0 as PNG bytes, so Jupyter shows a texture as its image."""
        from ..io import png_bytes

        return png_bytes(self.level(0))

    def __repr__(self):
        return (f"{type(self).__name__}({self.width}x{self.height}, {self.format.channels}ch "
                f"{self.format.dtype}{' sRGB' if self.format.srgb else ''}, {self.n_levels} levels)")


class Texture2D(_Texture):
    """A 2D texture. ``image`` (H, W, C), C in 1..4, uint8 (unorm), float16 or float32.

    Pass a list of images to give the mip levels yourself (each half the previous, as
    §8.14.4 sizes them), or ``mipmaps=True`` to build them as glGenerateMipmap does, with
    ``mipmap_filter``: ``"area"`` (default; the area average, which keeps the mean of odd
    sizes) or ``"bilinear"`` (Mesa's glGenerateMipmap: a LINEAR lookup at each new texel's
    centre); both are the 2x2 box on even sizes (softgl.texture.mipmaps).
    ``srgb=True`` decodes uint8 RGB as sRGB (GL's SRGB8 / SRGB8_ALPHA8).
    """

    def __init__(self, image, mipmaps: bool = False, srgb: bool = False, mipmap_filter: str = "area"):
        super().__init__("image", image, mipmaps, srgb, ndim=3, mipmap_filter=mipmap_filter)


class TextureCube(_Texture):
    """A cube map. ``faces`` (6, S, S, C) in GL order +X, -X, +Y, -Y, +Z, -Z (§8.13).

    Faces are uploaded unflipped (row 0 is t = 0 of each face, as GL programs upload
    skybox files). ``mipmaps=True`` builds the chain per face as glGenerateMipmap does,
    with ``mipmap_filter`` as for Texture2D; with ``filter_across_edges=True`` each
    generated level then averages the texels that meet across face edges and corners, so
    that the cube's seams stay consistent at every level (no GL driver does this; off by
    default).
    """

    faces = 6

    def __init__(self, faces, mipmaps: bool = False, srgb: bool = False,
                 filter_across_edges: bool = False, mipmap_filter: str = "area"):
        super().__init__("faces", faces, mipmaps, srgb, ndim=4, mipmap_filter=mipmap_filter,
                         smooth=average_cube_edges if filter_across_edges else None)

    @staticmethod
    def _check_faces(name, level):
        if level.shape[0] != 6:
            raise ValueError(f"{name}: expected 6 faces (+X,-X,+Y,-Y,+Z,-Z), got {level.shape[0]}")
        if level.shape[1] != level.shape[2]:
            raise ValueError(f"{name}: cube faces must be square, got {level.shape[2]}x{level.shape[1]}")
        return level

    @property
    def size(self) -> int:
        return self.width

    def _repr_png_(self) -> bytes:
        """Level 0 as a horizontal cross in GL orientation (softgl.envmap.cross), as PNG bytes."""
        from ..envmap.cross import faces_to_cross
        from ..io import png_bytes

        return png_bytes(faces_to_cross(np.stack([self.level(0, f) for f in range(6)])), flip=False)
