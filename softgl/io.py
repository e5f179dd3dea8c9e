"""Images in and out through OpenImageIO (PNG, JPEG, EXR, HDR, TIFF).

softgl arrays are stored as GL stores them: row 0 is the bottom (t = 0, y = 0).
Image files store the top row first, so 2D images are flipped on the way in and out
(``flip=False`` keeps file order, as GL programs upload cube-map faces).
Writes are atomic: the image goes to a temporary file beside the target, which is
renamed over it only once complete, so a failure never leaves a truncated file.
"""
from __future__ import annotations

import os
import tempfile

import numpy as np

_FLOAT_FORMATS = (".exr", ".hdr", ".tif", ".tiff")


def read_image(path, flip: bool = True) -> np.ndarray:
    """Read an image file as ``(H, W, C)``: uint8 for 8-bit files, float32 otherwise.

    Raises FileNotFoundError (missing), IsADirectoryError, or ValueError naming the
    file when OpenImageIO cannot decode all of it (a truncated file included).
    """
    import OpenImageIO as oiio

    path = os.fspath(path)
    if not os.path.exists(path):
        raise FileNotFoundError(f"{path}: no such image file")
    if os.path.isdir(path):
        raise IsADirectoryError(f"{path}: is a directory, expected an image file")
    inp = oiio.ImageInput.open(path)
    if inp is None:
        raise ValueError(f"{path}: cannot read image ({oiio.geterror().strip() or 'unknown format'})")
    try:
        spec = inp.spec()
        fmt = oiio.UINT8 if spec.format == oiio.TypeDesc(oiio.UINT8) else oiio.FLOAT
        pixels = inp.read_image(0, 0, 0, spec.nchannels, fmt)
        # A truncated JPEG still decodes (grey below the cut) and only sets the error.
        error = inp.geterror().strip()
        if pixels is None or error:
            raise ValueError(f"{path}: corrupt or incomplete image "
                             f"({error.splitlines()[0] if error else 'no pixels'})")
    finally:
        inp.close()
    pixels = np.asarray(pixels).reshape(spec.height, spec.width, spec.nchannels)
    return np.ascontiguousarray(pixels[::-1] if flip else pixels)


def to_uint8(image: np.ndarray) -> np.ndarray:
    """Quantize float colour in [0, 1] to uint8 (round to nearest; NaN becomes 0)."""
    image = np.nan_to_num(np.asarray(image, dtype=np.float32), nan=0.0)
    return (np.clip(image, 0.0, 1.0) * 255.0 + 0.5).astype(np.uint8)


_EIGHT_BIT_FORMATS = (".png", ".jpg", ".jpeg", ".bmp", ".tga")


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def check_output_path(path) -> str:
    """Fail early, before minutes of rendering, if ``path`` cannot take an image.

    Returns the lower-case extension. Raises ValueError (unsupported format) or
    OSError (missing folder, a directory, no permission) naming the path.
    """
    path = os.fspath(path)
    ext = os.path.splitext(path)[1].lower()
    if ext not in _FLOAT_FORMATS + _EIGHT_BIT_FORMATS:
        raise ValueError(f"{path}: unsupported image format {ext or '(no extension)'}; "
                         f"use one of {', '.join(_EIGHT_BIT_FORMATS + _FLOAT_FORMATS)}")
    folder = os.path.dirname(os.path.abspath(path))
    if os.path.isdir(path):
        raise IsADirectoryError(f"{path}: is a directory")
    if not os.path.isdir(folder):
        raise FileNotFoundError(f"{path}: folder {folder} does not exist")
    try:   # os.access says yes to root in /proc; creating a file is the real test
        fd, probe = tempfile.mkstemp(prefix=".softgl-", dir=folder)
    except OSError as exc:
        raise PermissionError(f"{path}: cannot create files in folder {folder} ({exc.strerror})") from None
    os.close(fd)
    os.unlink(probe)
    return ext


def _hide(message: str, tmp: str, path: str) -> str:
    """OpenImageIO's first error line, naming the target instead of the temporary file."""
    lines = message.strip().replace(tmp, path).replace(os.path.basename(tmp), os.path.basename(path)).splitlines()
    return lines[0] if lines else "unknown error"


def write_image(path, image, flip: bool = True) -> None:
    """Write ``(H, W, C)`` (or ``(H, W)``) pixels atomically; 8-bit for PNG/JPEG, float for EXR/HDR/TIFF.

    Float input to an 8-bit format is clamped to [0, 1] and rounded. Raises ValueError
    for an unsupported extension or shape, OSError when the target cannot be written.
    """
    import OpenImageIO as oiio

    path = os.fspath(path)
    image = np.asarray(image)
    if image.ndim == 2:
        image = image[..., None]
    if image.ndim != 3 or image.shape[2] not in (1, 2, 3, 4) or 0 in image.shape:
        raise ValueError(f"image: expected shape (H, W, C) with C in 1..4, got {image.shape}")
    ext = check_output_path(path)
    if ext in _FLOAT_FORMATS:
        pixels, fmt = image.astype(np.float32), oiio.FLOAT
    else:
        pixels = image if image.dtype == np.uint8 else to_uint8(image)
        if ext in (".jpg", ".jpeg") and pixels.shape[2] == 4:
            pixels = pixels[..., :3]
        fmt = oiio.UINT8
    if flip:
        pixels = pixels[::-1]
    pixels = np.ascontiguousarray(pixels)
    folder = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(prefix=".softgl-", suffix=ext, dir=folder)
    os.close(fd)
    try:
        out = oiio.ImageOutput.create(tmp)
        spec = oiio.ImageSpec(pixels.shape[1], pixels.shape[0], pixels.shape[2], fmt)
        if out is None or not out.open(tmp, spec):
            raise OSError(f"{path}: cannot write image ({_hide(oiio.geterror(), tmp, path)})")
        ok = out.write_image(pixels)
        err = out.geterror()
        out.close()
        if not ok:
            raise OSError(f"{path}: writing failed ({_hide(err, tmp, path)})")
        os.chmod(tmp, 0o666 & ~_umask())   # mkstemp makes 0600; give the file normal permissions
        try:
            os.replace(tmp, path)
        except OSError as exc:
            raise type(exc)(f"{path}: cannot write image ({exc.strerror})") from None
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)


def png_bytes(image, flip: bool = True) -> bytes:
    """``image`` (as :func:`write_image` takes it) encoded as an 8-bit PNG, e.g. for Jupyter's ``_repr_png_``."""
    with tempfile.TemporaryDirectory(prefix="softgl-png-") as folder:
        path = os.path.join(folder, "image.png")
        write_image(path, image, flip=flip)
        with open(path, "rb") as fh:
            return fh.read()
