"""GLSL's built-in variables and constants per stage (GLSL 4.60 §7; compatibility §7.1.1).

Each entry: name -> (type, storage) where storage is "in", "out" or "uniform". Outputs of
the vertex stage that the fragment stage reads under another name are listed in
``COMPAT_VARYINGS`` (e.g. ``gl_FrontColor`` arrives as ``gl_Color``).
"""
from __future__ import annotations

from .types import BOOL, FLOAT, INT, GType

VEC2, VEC4 = GType("float", (2,)), GType("float", (4,))
MAT3, MAT4 = GType("float", (3, 3)), GType("float", (4, 4))
DEPTH_RANGE = GType("struct", name="gl_DepthRangeParameters",
                    fields=(("near", FLOAT), ("far", FLOAT), ("diff", FLOAT)))

#: Implementation limits softgl reports (§7.3): GL 4.6's minimum maxima.
CONSTANTS = {
    "gl_MaxLights": 8, "gl_MaxClipPlanes": 8, "gl_MaxTextureUnits": 8,
    "gl_MaxTextureCoords": 8, "gl_MaxVertexAttribs": 16,
    "gl_MaxVertexUniformComponents": 1024, "gl_MaxVaryingFloats": 60,
    "gl_MaxVaryingComponents": 60, "gl_MaxVertexTextureImageUnits": 16,
    "gl_MaxCombinedTextureImageUnits": 80, "gl_MaxTextureImageUnits": 16,
    "gl_MaxFragmentUniformComponents": 1024, "gl_MaxDrawBuffers": 8,
    "gl_MaxClipDistances": 8,
}

_MATRIX_UNIFORMS = {}
for _m in ("gl_ModelViewMatrix", "gl_ProjectionMatrix", "gl_ModelViewProjectionMatrix"):
    for _suffix in ("", "Inverse", "Transpose", "InverseTranspose"):
        _MATRIX_UNIFORMS[_m + _suffix] = (MAT4, "uniform")
for _suffix in ("", "Inverse", "Transpose", "InverseTranspose"):
    _MATRIX_UNIFORMS["gl_TextureMatrix" + _suffix] = (MAT4.array_of(8), "uniform")

UNIFORMS = dict(_MATRIX_UNIFORMS, gl_NormalMatrix=(MAT3, "uniform"),
                gl_NormalScale=(FLOAT, "uniform"), gl_DepthRange=(DEPTH_RANGE, "uniform"),
                gl_ClipPlane=(VEC4.array_of(8), "uniform"))

VERTEX = {
    "gl_Position": (VEC4, "out"), "gl_PointSize": (FLOAT, "out"),
    "gl_ClipVertex": (VEC4, "out"), "gl_ClipDistance": (FLOAT.array_of(8), "out"),
    "gl_VertexID": (INT, "in"), "gl_InstanceID": (INT, "in"),
    "gl_Vertex": (VEC4, "in"), "gl_Normal": (GType("float", (3,)), "in"),
    "gl_Color": (VEC4, "in"), "gl_SecondaryColor": (VEC4, "in"), "gl_FogCoord": (FLOAT, "in"),
    **{f"gl_MultiTexCoord{i}": (VEC4, "in") for i in range(8)},
    "gl_FrontColor": (VEC4, "out"), "gl_BackColor": (VEC4, "out"),
    "gl_FrontSecondaryColor": (VEC4, "out"), "gl_BackSecondaryColor": (VEC4, "out"),
    "gl_TexCoord": (VEC4.array_of(8), "out"), "gl_FogFragCoord": (FLOAT, "out"),
}

FRAGMENT = {
    "gl_FragCoord": (VEC4, "in"), "gl_FrontFacing": (BOOL, "in"), "gl_PointCoord": (VEC2, "in"),
    "gl_PrimitiveID": (INT, "in"),
    "gl_FragColor": (VEC4, "out"), "gl_FragData": (VEC4.array_of(8), "out"),
    "gl_FragDepth": (FLOAT, "out"),
    "gl_Color": (VEC4, "in"), "gl_SecondaryColor": (VEC4, "in"),
    "gl_TexCoord": (VEC4.array_of(8), "in"), "gl_FogFragCoord": (FLOAT, "in"),
    "gl_ClipDistance": (FLOAT.array_of(8), "in"),
}

#: fragment input -> the vertex output it reads (front-facing colours; GLSL 1.20 §7.6).
#: the compatibility profile's colours the vertex stage clamps to [0, 1]
#: (glClampColor's CLAMP_VERTEX_COLOR, TRUE by default)
CLAMPED_COLORS = {"gl_FrontColor", "gl_BackColor", "gl_FrontSecondaryColor", "gl_BackSecondaryColor"}
COMPAT_VARYINGS = {"gl_Color": "gl_FrontColor", "gl_SecondaryColor": "gl_FrontSecondaryColor",
                   "gl_TexCoord": "gl_TexCoord", "gl_FogFragCoord": "gl_FogFragCoord",
                   "gl_ClipDistance": "gl_ClipDistance"}


def stage_variables(stage: str) -> dict:
    return dict(UNIFORMS, **(VERTEX if stage == "vertex" else FRAGMENT))
