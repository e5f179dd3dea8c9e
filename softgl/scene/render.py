"""``softgl render``: build a scene from its name or a TOML file, render it, write the image.

A TOML scene file names a built-in scene and sets its options::

    scene = "earth"
    effects = ["day", "night", "clouds"]
    time_of_day = 18.5
    width = 800
    height = 600

A ``[frames]`` table makes it a sequence (:mod:`softgl.frames`)::

    [frames]
    count = 24
    time_of_day = "0:23"             # 0, 1, ..., 23: from start to stop, both included
    camera_latitude = [0, 2, 4, 6, 8, 10, 12, 14, 16, 18, 20, 22,    # or one value per frame
                       24, 22, 20, 18, 16, 14, 12, 10, 8, 6, 4, 2]
"""
from __future__ import annotations

import dataclasses
import difflib
import textwrap
import time
import types
import typing
from pathlib import Path

try:
    import tomllib
except ImportError:  # Python 3.10
    import tomli as tomllib

from .. import progress
from ..io import check_output_path, write_image
from ..numba_config import use_backend

def _scenes() -> dict:
    from . import earth, envmap_scene, mirrorball_scene, orbit, room_scene, snell_scene

    return {"earth": (earth.EarthScene, earth.render), "envmap": (envmap_scene.EnvmapScene, envmap_scene.render),
            "orbit": (orbit.OrbitScene, orbit.render), "snell": (snell_scene.SnellScene, snell_scene.render),
            "mirrorball": (mirrorball_scene.MirrorballScene, mirrorball_scene.render),
            "room": (room_scene.RoomScene, room_scene.render)}


def _all_effects(name: str) -> tuple[str, ...]:
    from shaders_py import earth, envmap, mirrorball, mirrors, snell

    return {"earth": earth.EFFECTS, "envmap": envmap.EFFECTS, "orbit": earth.EFFECTS + ("mirror",),
            "snell": snell.EFFECTS, "mirrorball": mirrorball.EFFECTS, "room": mirrors.EFFECTS}[name]


_INTERNAL_FIELDS = ("stats", "notes")


def _options(cls) -> list[dataclasses.Field]:
    return [f for f in dataclasses.fields(cls) if f.name not in _INTERNAL_FIELDS]


def describe_scene(name: str) -> str:
    """The effects and options (with defaults) of built-in scene ``name``, as ``render --list`` prints them."""
    cls = _scenes()[name][0]
    default = cls()
    lines = [f"{name}: effects {', '.join(_all_effects(name))}",
             f"  default effects: {', '.join(default.effects)}",
             *(f"  note: {note}" for note in getattr(default, "notes", ())), "  options (--set KEY=VALUE):"]
    for f in _options(cls):
        value = getattr(default, f.name)
        if f.name == "effects":
            value = "every effect whose data is installed" if f.default is None else ",".join(value)
        elif isinstance(value, tuple):
            value = ",".join(str(v) for v in value)
        lines.append(f"    {f.name} = {value}")
    return "\n".join(lines)


def scenes_help() -> str:
    """The scenes with their effects and option names, for ``softgl render --help``."""
    lines = ["scenes (softgl render SCENE --list shows an option's default):"]
    for name in _scenes():
        lines += [f"  {name}: effects {', '.join(_all_effects(name))}",
                  textwrap.fill(f"options: {', '.join(f.name for f in _options(_scenes()[name][0]))}", 88,
                                initial_indent="    ", subsequent_indent="      ")]
    return "\n".join(lines)


def option_type(cls, key: str):
    """The type of scene option ``key`` of options class ``cls`` (``X`` for ``X | None``); ValueError if unknown."""
    fields = {f.name for f in _options(cls)}
    if key not in fields:
        close = difflib.get_close_matches(key, fields, n=1)
        hint = f"did you mean {close[0]!r}? " if close else ""
        raise ValueError(f"unknown scene option {key!r}; {hint}options are {', '.join(sorted(fields))}")
    kind = typing.get_type_hints(cls)[key]
    if typing.get_origin(kind) in (typing.Union, types.UnionType):   # "X | None"
        kind = next(a for a in typing.get_args(kind) if a is not type(None))
    return kind


def _coerce(cls, key: str, value):
    """Convert ``value`` (from TOML or a ``--set`` string) to the type of field ``key``."""
    kind = option_type(cls, key)
    if value in ("", "none", None) and kind is not typing.get_type_hints(cls)[key]:
        return None
    if typing.get_origin(kind) is tuple:
        items = value.split(",") if isinstance(value, str) else list(value)
        item_type = typing.get_args(kind)[0]
        try:
            return tuple(item_type(v.strip() if isinstance(v, str) else v) for v in items if v != "")
        except ValueError:
            raise ValueError(f"scene option {key}: cannot read {value!r} as a list of "
                             f"{item_type.__name__}") from None
    if kind is bool and isinstance(value, str):
        return value.lower() in ("1", "true", "yes", "on")
    try:
        return kind(value)
    except (TypeError, ValueError):
        raise ValueError(f"scene option {key}: cannot read {value!r} as {kind.__name__}") from None


def scene_settings(name_or_file: str) -> tuple[str, dict, dict]:
    """(built-in scene name, options set by the file, its ``[frames]`` table) of a name or a TOML file.

    A built-in name sets no options and has no ``[frames]`` table.
    """
    if not name_or_file.endswith(".toml"):
        if name_or_file not in _scenes():
            raise ValueError(f"unknown scene {name_or_file!r}; built-in scenes are {', '.join(_scenes())}")
        return name_or_file, {}, {}
    path = Path(name_or_file)
    if not path.is_file():
        raise FileNotFoundError(f"{path}: no such scene file")
    try:
        settings = tomllib.loads(path.read_text())
    except tomllib.TOMLDecodeError as exc:
        raise ValueError(f"{path}: malformed TOML ({exc})") from None
    name = settings.pop("scene", None)
    if name is None:
        raise ValueError(f"{path}: missing 'scene = \"earth\"' (or another built-in scene name)")
    if name not in _scenes():
        raise ValueError(f"{path}: unknown scene {name!r}; built-in scenes are {', '.join(_scenes())}")
    frames = settings.pop("frames", {})
    if not isinstance(frames, dict):
        raise ValueError(f"{path}: 'frames' must be a table ([frames] with count = N and the swept options)")
    try:
        settings = {k: _coerce(_scenes()[name][0], k, v) for k, v in settings.items()}
    except ValueError as exc:
        raise ValueError(f"{path}: {exc}") from None
    return name, settings, frames


def build_scene(name_or_file: str, options: dict):
    """The scene object and its render function, from a built-in name or a TOML file, with ``options`` applied."""
    name, settings, _ = scene_settings(name_or_file)
    cls, render = _scenes()[name]
    values = {**settings, **{k: _coerce(cls, k, v) for k, v in options.items()}}
    scene = cls(**values)
    scene.validate()
    return scene, render


def scene_class(name: str):
    """The options dataclass of built-in scene ``name``."""
    return _scenes()[name][0]


def command_options(args) -> dict:
    """The scene options a ``softgl render`` command line sets: ``--set``, ``--effects``, ``--object``, ``--size``."""
    options = {}
    for item in args.set:
        key, sep, value = item.partition("=")
        if not sep:
            raise ValueError(f"--set: expected KEY=VALUE, got {item!r}")
        options[key.strip()] = value
    if args.effects is not None:
        options["effects"] = args.effects
    if args.object is not None:
        options["object"] = args.object
    if args.environment is not None:
        options["environment"] = args.environment
    if args.size is not None:
        options["width"], options["height"] = args.size
    return options


def render_command(args) -> None:
    """Entry point of ``softgl render`` (see softgl.cli)."""
    if args.list:
        if args.scene not in _scenes():
            raise ValueError(f"--list: unknown scene {args.scene!r}; built-in scenes are {', '.join(_scenes())}")
        print(describe_scene(args.scene))
        return
    scene, render = build_scene(args.scene, command_options(args))
    output = args.output or f"{Path(args.scene).stem}.png"
    check_output_path(output)
    started = time.perf_counter()
    progress.say(f"softgl render: {type(scene).__name__} {scene.width}x{scene.height}, effects "
                 f"{','.join(scene.effects)} ({args.backend} backend)")
    for note in getattr(scene, "notes", ()):
        progress.say(f"softgl render: note: {note}")
    with use_backend(args.backend), progress.working_on(f"render {args.scene}"):
        color = render(scene)
    write_image(output, color)
    progress.say(f"softgl render: wrote {output} in {time.perf_counter() - started:.1f} s")
