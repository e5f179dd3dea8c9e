"""GL enum values for texture state (GL 4.6 Tables 23.x), so moderngl's constants work too.

Public API takes either the GL integer or its lower-case name ("linear_mipmap_linear").
"""
from __future__ import annotations

NEAREST = 0x2600
LINEAR = 0x2601
NEAREST_MIPMAP_NEAREST = 0x2700
LINEAR_MIPMAP_NEAREST = 0x2701
NEAREST_MIPMAP_LINEAR = 0x2702
LINEAR_MIPMAP_LINEAR = 0x2703
REPEAT = 0x2901
CLAMP_TO_EDGE = 0x812F
CLAMP_TO_BORDER = 0x812D
MIRRORED_REPEAT = 0x8370
MIRROR_CLAMP_TO_EDGE = 0x8743

NAMES = {
    NEAREST: "nearest", LINEAR: "linear",
    NEAREST_MIPMAP_NEAREST: "nearest_mipmap_nearest", LINEAR_MIPMAP_NEAREST: "linear_mipmap_nearest",
    NEAREST_MIPMAP_LINEAR: "nearest_mipmap_linear", LINEAR_MIPMAP_LINEAR: "linear_mipmap_linear",
    REPEAT: "repeat", CLAMP_TO_EDGE: "clamp_to_edge", CLAMP_TO_BORDER: "clamp_to_border",
    MIRRORED_REPEAT: "mirrored_repeat", MIRROR_CLAMP_TO_EDGE: "mirror_clamp_to_edge",
}
_BY_NAME = {v: k for k, v in NAMES.items()}

MIN_FILTERS = (NEAREST, LINEAR, NEAREST_MIPMAP_NEAREST, LINEAR_MIPMAP_NEAREST,
               NEAREST_MIPMAP_LINEAR, LINEAR_MIPMAP_LINEAR)
MAG_FILTERS = (NEAREST, LINEAR)
WRAP_MODES = (REPEAT, CLAMP_TO_EDGE, CLAMP_TO_BORDER, MIRRORED_REPEAT, MIRROR_CLAMP_TO_EDGE)


def parse_enum(argument: str, value, allowed: tuple[int, ...]) -> int:
    """Return the GL value of ``value`` (an int or a lower-case name) if it is in ``allowed``.

    Raises ValueError naming ``argument`` and the accepted names otherwise.
    """
    code = _BY_NAME.get(value.lower()) if isinstance(value, str) else value
    if isinstance(code, bool) or not isinstance(code, int) or code not in allowed:
        names = ", ".join(NAMES[a] for a in allowed)
        raise ValueError(f"{argument}: unknown value {value!r}; expected one of {names}")
    return int(code)


#: The comparison functions of the depth test (GL 4.6 §17.3.4) and of depth-texture
#: comparison (§8.23.1), in GL's enum order GL_NEVER = 0x0200 ... GL_ALWAYS = 0x0207.
COMPARE_FUNCS = ("never", "less", "equal", "lequal", "greater", "notequal", "gequal", "always")
GL_NEVER = 0x0200


def compare_func_code(argument: str, value) -> int:
    """The index 0..7 of a comparison function (a name of COMPARE_FUNCS or its GL enum);
    ValueError naming ``argument`` otherwise."""
    if isinstance(value, str) and value.lower() in COMPARE_FUNCS:
        return COMPARE_FUNCS.index(value.lower())
    if isinstance(value, int) and not isinstance(value, bool) and GL_NEVER <= value <= GL_NEVER + 7:
        return int(value) - GL_NEVER
    raise ValueError(f"{argument}: expected one of {', '.join(COMPARE_FUNCS)} or a GL enum "
                     f"0x0200..0x0207, got {value!r}")
