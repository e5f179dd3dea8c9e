"""The softgl command: render, bench, convert, warmup, info, cache.

Each subcommand is a thin shell over a library function; errors a user can fix
(a missing file, an unknown option value) print one line and exit with status 2.
Subcommands are registered in :data:`COMMANDS`, one entry each.
"""
from __future__ import annotations

import argparse
import platform
import re
import sys

from . import __version__

RENDER_EXAMPLES = """examples:
  softgl render earth -o earth.png --size 1024x768 --set time_of_day=18
  softgl render envmap --object torus --effects skybox,reflect -o torus.png
  softgl render orbit --list
  softgl render earth --frames 48 --set time_of_day=0:23.5 -o day_%04d.png --preview day.gif
"""


class _Parser(argparse.ArgumentParser):
    """An ArgumentParser whose epilog may be computed when help is shown (``epilog_fn``)."""

    def __init__(self, *args, epilog_fn=None, **kwargs):
        super().__init__(*args, formatter_class=argparse.RawDescriptionHelpFormatter, **kwargs)
        self.epilog_fn = epilog_fn

    def format_help(self):
        if self.epilog_fn is not None:   # it imports the scenes: only when help is asked for
            self.epilog = self.epilog_fn()
        return super().format_help()

    def error(self, message):
        """One line, as every other softgl error (argparse would print the usage first)."""
        self.exit(2, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def _width_height(text: str) -> tuple[int, int | None]:
    """``WxH`` -> (W, H); ``N`` -> (N, None). Both must be positive."""
    match = re.fullmatch(r"\s*(-?\d+)\s*(?:[xX]\s*(-?\d+)\s*)?", text)
    if match is None:
        raise argparse.ArgumentTypeError(f"expected WxH such as 1024x768, or N, got {text!r}")
    w, h = int(match.group(1)), None if match.group(2) is None else int(match.group(2))
    if w <= 0 or (h is not None and h <= 0):
        raise argparse.ArgumentTypeError(f"width and height must be positive, got {text!r}")
    return w, h


def _positive_int(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        value = 0
    if value <= 0:
        raise argparse.ArgumentTypeError(f"expected a positive whole number, got {text!r}")
    return value


def _size(text: str) -> tuple[int, int]:
    """``WxH``, or ``N`` for N x N."""
    w, h = _width_height(text)
    return w, w if h is None else h


def _size_or_n(text: str) -> int | tuple[int, int]:
    """``WxH`` as (W, H), ``N`` as the int N (its meaning depends on the command)."""
    w, h = _width_height(text)
    return w if h is None else (w, h)


def _attach_negative_values(argv: list[str]) -> list[str]:
    """``--size -5x10`` -> ``--size=-5x10``: argparse would read ``-5x10`` as an option."""
    out = []
    for item in argv:
        if out and out[-1] == "--size" and re.match(r"-\d", item):
            out[-1] = f"--size={item}"
        else:
            out.append(item)
    return out


def _info(args) -> None:
    import numpy

    from . import data
    from .numba_config import threading_summary
    from .testing import llvmpipe

    try:
        import OpenImageIO
        oiio = OpenImageIO.__version__
    except ImportError as exc:
        oiio = f"missing ({exc})"
    threads = threading_summary()
    ok, reason = llvmpipe.available()
    print(f"softgl {__version__}")
    print(f"python {platform.python_version()} on {platform.machine()}")
    print(f"numpy {numpy.__version__}")
    print(f"numba {threads['numba']}: threading layer {threads['threading_layer']}, "
          f"{threads['threads']} threads" + (", JIT disabled" if threads["jit_disabled"] else ""))
    print(f"OpenImageIO {oiio}")
    print(f"llvmpipe oracle: {'available: ' if ok else 'unavailable: '}{reason}")
    print("data:")
    for name, where in data.inventory().items():
        print(f"  {name}: {where}")
    print("caches (softgl cache clear empties them):")
    _print_caches("  ")


def _print_caches(indent: str = "") -> None:
    from .caches import cache_folders, folder_size

    for name, path in cache_folders().items():
        print(f"{indent}{name}: {path} ({folder_size(path) / 1e6:.1f} MB)")


def _cache(args) -> None:
    from .caches import clear_caches

    if args.action == "clear":
        freed = clear_caches()
        print(f"softgl cache: cleared {sum(freed.values()) / 1e6:.1f} MB "
              f"({', '.join(f'{k} {v / 1e6:.1f} MB' for k, v in freed.items())})")
    else:
        _print_caches()


def _render(args) -> int | None:
    from . import frames

    if frames.is_sequence(args):
        return frames.render_command(args)
    from .scene.render import render_command

    render_command(args)


def _bench(args) -> None:
    from .bench import bench_command

    bench_command(args)


def _convert(args) -> None:
    import time

    from . import progress
    from .envmap.convert import convert_file

    started = time.perf_counter()
    written = convert_file(args.input, args.output, to=args.to, size=args.size, source=args.source)
    progress.say(f"softgl convert: wrote {', '.join(written)} in {time.perf_counter() - started:.1f} s")


def _warmup(args) -> None:
    from .warmup import warm_up

    warm_up(args.scenes.split(",") if args.scenes else None)


def _shader_test(args) -> int:
    from .testing.shader_test import run_command

    return run_command(args.paths, json_path=args.json, compile_shaders=args.compile)


def _shader_test_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("paths", nargs="+", metavar="FILE|DIR", help=".shader_test files or folders of them")
    p.add_argument("--json", metavar="OUT", help="also write each file's result to this JSON file")
    p.add_argument("--compile", action="store_true",
                   help="run fragment shaders through the fused-kernel compiler (default: eager)")


def _render_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("scene", help="a built-in scene (earth, envmap, orbit; see below) or a .toml scene file")
    p.add_argument("-o", "--output", default=None, help="output image (PNG, JPEG, EXR, ...); default SCENE.png")
    p.add_argument("--size", type=_size, default=None, help="WxH, e.g. 1024x768; N means NxN")
    p.add_argument("--effects", default=None, help="comma-separated effects to run (default: the scene's)")
    p.add_argument("--object", default=None,
                   help="envmap: the object, sphere | torus | a Wavefront OBJ file")
    p.add_argument("--environment", default=None,
                   help="envmap, snell, mirrorball: mars | moon | grossmugl (real panoramas, Debian's stellarium-data) "
                        "| sky (procedural) | FILE (an equirect, a cross, or six comma-separated faces)")
    p.add_argument("--backend", choices=("numba", "numpy"), default="numba")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="set a scene option, e.g. --set time_of_day=18")
    p.add_argument("--list", action="store_true", help="print the scene's effects and options with defaults")
    sequence = p.add_argument_group("sequences (animations and sweeps, rendered on Dask)")
    sequence.add_argument("--frames", type=_positive_int, default=None, metavar="N",
                          help="render N frames; --set KEY=START:STOP moves an option linearly (both ends "
                               "included), --set KEY=a,b,c gives one value per frame; -o takes a pattern "
                               "such as out/frame_%%04d.png (default SCENE_%%04d.png); existing frames are skipped")
    sequence.add_argument("--scheduler", default=None, metavar="threads|processes|ADDRESS",
                          help="where frames run: a local cluster of one worker process per core (processes, "
                               "the default), threads of this process, or an existing dask scheduler "
                               "(tcp://host:8786)")
    sequence.add_argument("--preview", default=None, metavar="OUT.gif|OUT.mp4",
                          help="also write the frames as an animation (imageio; .mp4 needs imageio-ffmpeg)")
    sequence.add_argument("--fps", type=float, default=24.0, help="frames per second of --preview (default 24)")


def _bench_arguments(p: argparse.ArgumentParser) -> None:
    from .bench import SUITES

    p.add_argument("suite", nargs="?", default="filters", choices=SUITES,
                   help="filters and scenes are installed with softgl; sampling and raster run "
                        "benchmarks/bench_SUITE.py of a source checkout, from its root folder")
    p.add_argument("-o", "--output", default="bench-report", help="report folder")
    p.add_argument("--quick", action="store_true", help="fewer repeats, smaller sizes")
    p.add_argument("--scheduler", default=None, metavar="threads|processes|ADDRESS",
                   help="filters: spread scenes x modes over Dask workers, one timing run per worker thread "
                        "at a time (default: one at a time in this process)")


def _convert_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("input", help="an equirect (2:1), a cube cross (4:3 or 3:4), a sphere map, or six faces")
    p.add_argument("output")
    p.add_argument("--to", required=True, metavar="cube|cross|equirect|spheremap",
                   help="cube: six face files STEM_px.EXT ... STEM_nz.EXT; cross: one 4:3 image")
    p.add_argument("--from", dest="source", default=None, metavar="equirect|cube|cross|spheremap|mirrorball",
                   help="the input's kind (default: told by its shape); mirrorball: a photograph of a mirror ball "
                        "cropped to it, also writing STEM_solid_angle.exr (each output texel's solid angle in "
                        "ball pixels)")
    p.add_argument("--size", type=_size_or_n, default=None,
                   help="WxH of the output (a face for cube and cross); N is the face size for cube and "
                        "cross, the height for equirect (width 2N), the side for spheremap")


def _warmup_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--scenes", default=None, metavar="LIST",
                   help="comma-separated, from earth, envmap, orbit, convert (default: all)")


def _cache_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("action", nargs="?", default="list", choices=("list", "clear"),
                   help="list the cache folders with their sizes (default), or empty them")


def _nothing(p: argparse.ArgumentParser) -> None:
    pass


def _render_epilog() -> str:
    from .scene.render import scenes_help

    return scenes_help() + "\n\n" + RENDER_EXAMPLES


#: name -> (help, add_arguments, run, epilog_fn); ``softgl --help`` lists them in this order.
COMMANDS = {
    "render": ("render a built-in scene or a TOML scene file", _render_arguments, _render, _render_epilog),
    "bench": ("run benchmarks and write tables and plots", _bench_arguments, _bench, None),
    "convert": ("convert between environment-map layouts", _convert_arguments, _convert, None),
    "warmup": ("compile the numba kernels ahead of time (after install, in CI images)",
               _warmup_arguments, _warmup, None),
    "shader-test": ("run piglit .shader_test files: one line each, then 'N passed, N failed, N skipped'",
                    _shader_test_arguments, _shader_test, None),
    "info": ("versions, threading, llvmpipe, data found, cache folders", _nothing, _info, None),
    "cache": ("list or clear softgl's cache folders", _cache_arguments, _cache, None),
}


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="softgl", description="A GPU-free OpenGL-style rasterizer and GLSL shader emulator.")
    parser.add_argument("--version", action="version", version=f"softgl {__version__}")
    common = argparse.ArgumentParser(add_help=False)
    common.add_argument("-q", "--quiet", action="store_true",
                        help="print only errors and results: no notes, compile notice or progress")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    for name, (text, add_arguments, run, epilog_fn) in COMMANDS.items():
        p = sub.add_parser(name, help=text, description=text, parents=[common], epilog_fn=epilog_fn)
        add_arguments(p)
        p.set_defaults(run=run)
    return parser


def main(argv: list[str] | None = None) -> int:
    try:
        args = build_parser().parse_args(_attach_negative_values(sys.argv[1:] if argv is None else list(argv)))
    except SystemExit as exc:           # --help, --version, or a usage error already printed
        return exc.code
    from . import progress

    progress.set_quiet(args.quiet)
    count, seconds = progress.compile_summary()
    try:
        status = args.run(args) or 0
    except (OSError, ValueError, TypeError) as exc:
        print(f"softgl {args.command}: error: {exc}", file=sys.stderr)
        return 2
    finally:
        count, seconds = (a - b for a, b in zip(progress.compile_summary(), (count, seconds)))
        if count:
            progress.say(f"softgl: compiled {count} numba kernels in {seconds:.1f} s; "
                         "cached, so later runs skip this")
        progress.set_quiet(False)
    return status


if __name__ == "__main__":
    sys.exit(main())
