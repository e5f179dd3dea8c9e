"""``softgl convert IN OUT --to cube|cross|equirect|spheremap [--size N|WxH]``: files in, files out.

Input kinds, told apart by shape (2D maps are read bottom row first, as softgl stores
them; faces and crosses in file order, as GL programs upload them):

* equirect: 2:1 (W = 2H), y-up (:mod:`softgl.envmap.latlong`);
* cube cross: 4:3 (horizontal) or 3:4 (vertical) (:mod:`softgl.envmap.cross`);
* sphere map: square (:mod:`softgl.envmap.spheremap`, eye looking down -Z);
* six faces: ``IN`` names a file that does not exist but ``STEM_px.EXT`` ... ``STEM_nz.EXT``
  do (``IN`` is ``STEM.EXT``, or any one of the six).

``--from`` names the input's kind instead (equirect, cube, cross, spheremap) and is
checked against its shape; ``--from mirrorball`` reads a square photograph of a mirror
ball cropped to the ball, which is a sphere map (:mod:`softgl.envmap.mirrorball`), and
writes beside an ``equirect`` or ``cube`` output ``STEM_solid_angle.exr``: the solid
angle of every output texel in ball pixels (an equirect, or a 4:3 cross of the faces).

Outputs (``--to``):

* ``cube``: six files ``STEM_px.EXT, STEM_nx, STEM_py, STEM_ny, STEM_pz, STEM_nz`` beside
  ``OUT = STEM.EXT``, each in the ``convention`` given ("gl": ready for
  glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + i, ...) unflipped);
* ``cross``: one horizontal 4:3 cross (``layout="vertical"``: 3:4) in GL orientation;
* ``equirect``: 2:1, ``--size`` is the height; ``spheremap``: square, ``--size`` the side.

``--size`` is that number N, or the output's ``WxH`` (a face's for ``cube`` and ``cross``),
which must have the output's shape: square faces and sphere maps, 2:1 equirects.

``--size`` defaults keep the angular resolution at the equator / face centre: face =
W/4 from an equirect, H = 2 S from faces, sphere side = 2 S. 8-bit formats (PNG, JPEG)
are written 8-bit, EXR/HDR float. Nothing is written unless everything is: all files go
to temporaries first and are renamed into place together.
"""
from __future__ import annotations

import os
import tempfile

import numpy as np

from .. import progress
from ..io import check_output_path, read_image, write_image
from .cross import cross_layout_of, cross_to_faces, faces_to_cross
from .cube import FACE_SUFFIXES
from .mirrorball import texels_in_ball_pixels
from .orientation import faces_from_gl, faces_to_gl
from .resample import (check_faces, cube_to_equirect, cube_to_spheremap, equirect_to_cube,
                       equirect_to_spheremap, spheremap_to_cube, spheremap_to_equirect)

TARGETS = ("cube", "cross", "equirect", "spheremap")
#: ``--from`` values and the kind of map each one is.
SOURCES = {"equirect": "equirect", "cube": "cube", "cross": "cube", "spheremap": "spheremap",
           "mirrorball": "spheremap"}


def face_paths(path) -> list[str]:
    """The six face files of ``path`` = STEM.EXT: ``STEM_px.EXT`` ... ``STEM_nz.EXT``."""
    stem, ext = os.path.splitext(os.fspath(path))
    for suffix in FACE_SUFFIXES:
        if stem.endswith("_" + suffix):
            stem = stem[:-len(suffix) - 1]
            break
    return [f"{stem}_{suffix}{ext}" for suffix in FACE_SUFFIXES]


def read_envmap(path, convention: str = "gl", dtype=None):
    """Read an environment map file -> ``(kind, array)``: kind in equirect, cube, spheremap.

    Cube maps (six files or a cross) come back as GL faces ``(6, S, S, C)``. ``dtype``
    None keeps the file's (uint8 for 8-bit files, float32 otherwise); ``np.float32``
    gives float32 in all cases, 8-bit values scaled to [0, 1] (unorm, GL 4.6 §2.3.5.1).
    """
    if dtype is not None and np.dtype(dtype) != np.float32:
        raise ValueError(f"dtype: expected None or np.float32, got {dtype!r}")
    kind, array = _read_envmap(os.fspath(path), convention)
    if dtype is not None and array.dtype == np.uint8:
        array = array.astype(np.float32) / np.float32(255.0)
    return kind, np.asarray(array, dtype) if dtype is not None else array


def _read_envmap(path: str, convention: str):
    if not os.path.exists(path):
        faces = face_paths(path)
        if all(os.path.exists(p) for p in faces):
            images = [read_image(p, flip=False) for p in faces]
            if len({im.shape for im in images}) != 1:
                raise ValueError(f"{path}: the six face files differ in size or channels: "
                                 + ", ".join(f"{os.path.basename(p)} {im.shape[1]}x{im.shape[0]}"
                                             for p, im in zip(faces, images)))
            return "cube", faces_to_gl(check_faces(np.stack(images), name=path), convention)
        raise FileNotFoundError(f"{path}: no such image file (nor six faces {os.path.basename(faces[0])} ...)")
    image = read_image(path, flip=False)
    h, w = image.shape[:2]
    if w == 2 * h:
        return "equirect", np.ascontiguousarray(image[::-1])
    if w == h:
        return "spheremap", np.ascontiguousarray(image[::-1])
    if w * 3 == h * 4 or h * 3 == w * 4:
        cross_layout_of(image.shape, name=path)
        return "cube", faces_to_gl(cross_to_faces(image), convention)
    raise ValueError(f"{path}: {w}x{h} is not an environment map: expected a 2:1 equirect, "
                     f"a 4:3 or 3:4 cube cross, a square sphere map, or six face files")


def _default_size(kind: str, array: np.ndarray, to: str) -> int:
    n = array.shape[1]                      # equirect: W = 2H; faces: S; sphere map: S
    if kind == "equirect":
        return {"cube": n // 4, "cross": n // 4, "spheremap": n // 2}.get(to, n // 2)
    if kind == "cube":
        return 2 * n
    return max(n // 2, 1)


def _to_cube(kind, array, size, up):
    if kind == "cube":
        return array if size == array.shape[1] else equirect_to_cube(cube_to_equirect(array, 2 * size, up), size, up)
    return equirect_to_cube(array, size, up) if kind == "equirect" else spheremap_to_cube(array, size)


def _write_all(files: list[tuple[str, np.ndarray, bool]]) -> None:
    """Write every ``(path, image, flip)`` to a temporary beside it, then rename them all."""
    staged, placed = [], []
    try:
        for path, image, flip in files:
            folder = os.path.dirname(os.path.abspath(path))
            if not os.path.isdir(folder):
                raise FileNotFoundError(f"{path}: folder {folder} does not exist")
            fd, tmp = tempfile.mkstemp(prefix=".softgl-", suffix=os.path.splitext(path)[1], dir=folder)
            os.close(fd)
            staged.append((tmp, path))
            try:
                write_image(tmp, image, flip=flip)
            except (OSError, ValueError) as exc:      # name the target, never the temporary
                raise type(exc)(str(exc).replace(tmp, path)) from None
        # Keep what each target held before, so a failed rename can put everything back.
        for tmp, path in staged:
            backup = None
            if os.path.exists(path):
                backup = tempfile.mkstemp(prefix=".softgl-old-", dir=os.path.dirname(os.path.abspath(path)))
                os.close(backup[0])
                os.replace(path, backup[1])
                backup = backup[1]
            placed.append((path, backup))
            os.replace(tmp, path)
    except BaseException:
        for path, backup in reversed(placed):
            if backup is not None:
                os.replace(backup, path)
            elif os.path.exists(path):
                os.unlink(path)
        raise
    finally:
        for tmp, _ in staged:
            if os.path.exists(tmp):
                os.unlink(tmp)
        for _, backup in placed:
            if backup is not None and os.path.exists(backup):
                os.unlink(backup)


def _size_number(to: str, size) -> int | None:
    """The N of ``size`` (an int N, a ``(width, height)`` pair, or None) for target ``to``."""
    if size is None or isinstance(size, (int, np.integer)) and not isinstance(size, bool):
        if size is not None and size < 1:
            raise ValueError(f"--size: expected a positive integer, got {size!r}")
        return size
    if not (isinstance(size, tuple) and len(size) == 2 and all(isinstance(v, (int, np.integer)) for v in size)):
        raise TypeError(f"--size: expected an int N or a (width, height) pair, got {size!r}")
    w, h = size
    if w < 1 or h < 1:
        raise ValueError(f"--size: width and height must be positive, got {w}x{h}")
    if to == "equirect":
        if w != 2 * h:
            raise ValueError(f"--size: an equirect is 2:1, got {w}x{h} (try {2 * h}x{h})")
    elif w != h:
        what = "a sphere map" if to == "spheremap" else "a cube face"
        raise ValueError(f"--size: {what} is square, got {w}x{h}")
    return h


def _converted(kind, array, output, to, size, up, convention, layout) -> list[tuple[str, np.ndarray, bool]]:
    """The ``(path, image, flip)`` files of :func:`convert_file`."""
    if to in ("cube", "cross"):
        faces = _to_cube(kind, array, size, up)
        if to == "cross":
            return [(os.fspath(output), faces_to_cross(faces, layout), False)]
        return [(p, f, False) for p, f in zip(face_paths(output), faces_from_gl(faces, convention))]
    if to == "equirect":
        out = {"cube": lambda: cube_to_equirect(array, size, up),
               "equirect": lambda: cube_to_equirect(equirect_to_cube(array, size // 2, up), size, up),
               "spheremap": lambda: spheremap_to_equirect(array, size, up)}[kind]()
    else:
        out = {"cube": lambda: cube_to_spheremap(array, size),
               "equirect": lambda: equirect_to_spheremap(array, size, up),
               "spheremap": lambda: cube_to_spheremap(spheremap_to_cube(array, size // 2), size)}[kind]()
    return [(os.fspath(output), out, True)]


def _solid_angle_file(output, to: str, ball_size: int, size: int, up: str) -> tuple[str, np.ndarray, bool]:
    """The ``STEM_solid_angle.exr`` file written beside a mirror ball's conversion."""
    stem = os.path.splitext(os.fspath(output))[0]
    ratio = texels_in_ball_pixels(ball_size, "equirect" if to == "equirect" else "cube", size, up)
    image = ratio[..., None].astype(np.float32)
    if to == "equirect":
        return f"{stem}_solid_angle.exr", image, True
    return f"{stem}_solid_angle.exr", faces_to_cross(image), False


def convert_file(input, output, to: str, size: int | tuple[int, int] | None = None, up: str = "y",
                 convention: str = "gl", layout: str = "horizontal", source: str | None = None) -> list[str]:
    """Convert the environment map file ``input`` to ``output`` (see the module docstring).

    Returns the paths written. Raises ValueError naming the argument or file for a bad
    ``to``/``size``/input shape, FileNotFoundError/OSError for files. The output paths
    are checked before any work.
    """
    if to not in TARGETS:
        raise ValueError(f"--to: unknown value {to!r}; expected one of {', '.join(TARGETS)}")
    if source is not None and source not in SOURCES:
        raise ValueError(f"--from: unknown value {source!r}; expected one of {', '.join(SOURCES)}")
    if source == "mirrorball" and to not in ("equirect", "cube"):
        raise ValueError(f"--from mirrorball: expected --to equirect or cube, got {to!r}")
    size = _size_number(to, size)
    for path in face_paths(output) if to == "cube" else [os.fspath(output)]:
        check_output_path(path)
    with progress.task(f"convert to {to}", total=3) as task:
        kind, array = read_envmap(input, convention)
        if source is not None and SOURCES[source] != kind:
            raise ValueError(f"--from {source}: {input} is laid out as {kind} "
                             f"({array.shape[1]}x{array.shape[0]}), not {SOURCES[source]}")
        task.step("read")
        size = size or _default_size(kind, array, to)
        files = _converted(kind, array, output, to, size, up, convention, layout)
        if source == "mirrorball":
            files.append(_solid_angle_file(output, to, array.shape[0], size, up))
        task.step("resampled")
        _write_all(files)
        task.step("written")
    return [p for p, _, _ in files]
