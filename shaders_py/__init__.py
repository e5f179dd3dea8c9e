"""The scenes' shaders in Python, each beside its GLSL original (same name, ``.glsl``)."""
from pathlib import Path


def glsl_source(name: str) -> str:
    """The GLSL twin of a Python shader module, e.g. ``glsl_source("earth")``."""
    return (Path(__file__).with_name(f"{name}.glsl")).read_text()


def glsl_stage(name: str, stage: str, defines=(), source: str | None = None) -> str:
    """One stage of a GLSL twin: ``#version 330``, the stage's define and the effects'
    defines, then the twin's source (or ``source``, a shader written in the twin's layout)."""
    header = "#version 330\n" + "".join(f"#define {d}\n" for d in (stage, *defines))
    return header + (glsl_source(name) if source is None else source)
