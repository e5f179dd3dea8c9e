"""The GLSL 4.60 builtin functions a vertex or fragment shader may call (§8), as signatures.

Each line is ``ret name(params)`` with generic names expanded over sizes, as the spec
writes them: ``genType`` float/vec2-4, ``genIType``, ``genUType``, ``genBType``; ``vec``,
``ivec``, ``uvec``, ``bvec`` sizes 2-4 only; ``mat`` every float matrix (with ``matT`` its
transpose). All generic names of one line vary together. ``out`` marks an out parameter.
"""
from __future__ import annotations

import re

from .types import GType, builtin_type, vec

_TABLE = """
genType radians(genType)
genType degrees(genType)
genType sin(genType)
genType cos(genType)
genType tan(genType)
genType asin(genType)
genType acos(genType)
genType atan(genType, genType)
genType atan(genType)
genType sinh(genType)
genType cosh(genType)
genType tanh(genType)
genType asinh(genType)
genType acosh(genType)
genType atanh(genType)
genType pow(genType, genType)
genType exp(genType)
genType log(genType)
genType exp2(genType)
genType log2(genType)
genType sqrt(genType)
genType inversesqrt(genType)
genType abs(genType)
genIType abs(genIType)
genType sign(genType)
genIType sign(genIType)
genType floor(genType)
genType trunc(genType)
genType round(genType)
genType roundEven(genType)
genType ceil(genType)
genType fract(genType)
genType mod(genType, float)
genType mod(genType, genType)
genType modf(genType, out genType)
genType min(genType, genType)
genType min(genType, float)
genIType min(genIType, genIType)
genIType min(genIType, int)
genUType min(genUType, genUType)
genUType min(genUType, uint)
genType max(genType, genType)
genType max(genType, float)
genIType max(genIType, genIType)
genIType max(genIType, int)
genUType max(genUType, genUType)
genUType max(genUType, uint)
genType clamp(genType, genType, genType)
genType clamp(genType, float, float)
genIType clamp(genIType, genIType, genIType)
genIType clamp(genIType, int, int)
genUType clamp(genUType, genUType, genUType)
genUType clamp(genUType, uint, uint)
genType mix(genType, genType, genType)
genType mix(genType, genType, float)
genType mix(genType, genType, genBType)
genIType mix(genIType, genIType, genBType)
genUType mix(genUType, genUType, genBType)
genBType mix(genBType, genBType, genBType)
genType step(genType, genType)
genType step(float, genType)
genType smoothstep(genType, genType, genType)
genType smoothstep(float, float, genType)
genBType isnan(genType)
genBType isinf(genType)
genIType floatBitsToInt(genType)
genUType floatBitsToUint(genType)
genType intBitsToFloat(genIType)
genType uintBitsToFloat(genUType)
genType fma(genType, genType, genType)
genType frexp(genType, out genIType)
genType ldexp(genType, genIType)
uint packUnorm2x16(vec2)
uint packSnorm2x16(vec2)
uint packUnorm4x8(vec4)
uint packSnorm4x8(vec4)
vec2 unpackUnorm2x16(uint)
vec2 unpackSnorm2x16(uint)
vec4 unpackUnorm4x8(uint)
vec4 unpackSnorm4x8(uint)
uint packHalf2x16(vec2)
vec2 unpackHalf2x16(uint)
float length(genType)
float distance(genType, genType)
float dot(genType, genType)
vec3 cross(vec3, vec3)
genType normalize(genType)
genType faceforward(genType, genType, genType)
genType reflect(genType, genType)
genType refract(genType, genType, float)
mat matrixCompMult(mat, mat)
mat outerProduct(colvec, rowvec)
matT transpose(mat)
float determinant(sqmat)
sqmat inverse(sqmat)
bvec lessThan(vec, vec)
bvec lessThan(ivec, ivec)
bvec lessThan(uvec, uvec)
bvec lessThanEqual(vec, vec)
bvec lessThanEqual(ivec, ivec)
bvec lessThanEqual(uvec, uvec)
bvec greaterThan(vec, vec)
bvec greaterThan(ivec, ivec)
bvec greaterThan(uvec, uvec)
bvec greaterThanEqual(vec, vec)
bvec greaterThanEqual(ivec, ivec)
bvec greaterThanEqual(uvec, uvec)
bvec equal(vec, vec)
bvec equal(ivec, ivec)
bvec equal(uvec, uvec)
bvec equal(bvec, bvec)
bvec notEqual(vec, vec)
bvec notEqual(ivec, ivec)
bvec notEqual(uvec, uvec)
bvec notEqual(bvec, bvec)
bool any(bvec)
bool all(bvec)
bvec not(bvec)
genUType uaddCarry(genUType, genUType, out genUType)
genUType usubBorrow(genUType, genUType, out genUType)
void umulExtended(genUType, genUType, out genUType, out genUType)
void imulExtended(genIType, genIType, out genIType, out genIType)
genIType bitfieldExtract(genIType, int, int)
genUType bitfieldExtract(genUType, int, int)
genIType bitfieldInsert(genIType, genIType, int, int)
genUType bitfieldInsert(genUType, genUType, int, int)
genIType bitfieldReverse(genIType)
genUType bitfieldReverse(genUType)
genIType bitCount(genIType)
genIType bitCount(genUType)
genIType findLSB(genIType)
genIType findLSB(genUType)
genIType findMSB(genIType)
genIType findMSB(genUType)
genType dFdx(genType)
genType dFdy(genType)
genType fwidth(genType)
genType dFdxFine(genType)
genType dFdyFine(genType)
genType dFdxCoarse(genType)
genType dFdyCoarse(genType)
genType fwidthFine(genType)
genType fwidthCoarse(genType)
float noise1(genType)
vec2 noise2(genType)
vec3 noise3(genType)
vec4 noise4(genType)
vec4 texture(sampler2D, vec2)
vec4 texture(sampler2D, vec2, float)
vec4 texture(samplerCube, vec3)
vec4 texture(samplerCube, vec3, float)
vec4 textureLod(sampler2D, vec2, float)
vec4 textureLod(samplerCube, vec3, float)
vec4 textureGrad(sampler2D, vec2, vec2, vec2)
vec4 textureGrad(samplerCube, vec3, vec3, vec3)
vec4 textureProj(sampler2D, vec3)
vec4 textureProj(sampler2D, vec3, float)
vec4 textureProj(sampler2D, vec4)
vec4 textureProj(sampler2D, vec4, float)
vec4 texelFetch(sampler2D, ivec2, int)
vec4 texelFetchOffset(sampler2D, ivec2, int, ivec2)
vec4 textureOffset(sampler2D, vec2, ivec2)
vec4 textureOffset(sampler2D, vec2, ivec2, float)
vec4 textureLodOffset(sampler2D, vec2, float, ivec2)
vec4 textureGradOffset(sampler2D, vec2, vec2, vec2, ivec2)
vec4 textureProjLod(sampler2D, vec3, float)
vec4 textureProjLod(sampler2D, vec4, float)
vec4 textureProjGrad(sampler2D, vec3, vec2, vec2)
vec4 textureProjGrad(sampler2D, vec4, vec2, vec2)
int textureQueryLevels(sampler2D)
int textureQueryLevels(samplerCube)
ivec2 textureSize(sampler2D, int)
ivec2 textureSize(samplerCube, int)
vec4 texture2D(sampler2D, vec2)
vec4 texture2D(sampler2D, vec2, float)
vec4 texture2DLod(sampler2D, vec2, float)
vec4 texture2DProj(sampler2D, vec3)
vec4 texture2DProj(sampler2D, vec3, float)
vec4 texture2DProj(sampler2D, vec4)
vec4 texture2DProj(sampler2D, vec4, float)
vec4 texture2DProjLod(sampler2D, vec3, float)
vec4 texture2DProjLod(sampler2D, vec4, float)
vec4 textureCube(samplerCube, vec3)
vec4 textureCube(samplerCube, vec3, float)
vec4 textureCubeLod(samplerCube, vec3, float)
vec4 shadow2D(sampler2DShadow, vec3)
vec4 shadow2D(sampler2DShadow, vec3, float)
vec4 shadow2DProj(sampler2DShadow, vec4)
vec4 shadow2DProj(sampler2DShadow, vec4, float)
vec4 shadow2DLod(sampler2DShadow, vec3, float)
vec4 shadow2DProjLod(sampler2DShadow, vec4, float)
float texture(sampler2DShadow, vec3)
float texture(sampler2DShadow, vec3, float)
float textureProj(sampler2DShadow, vec4)
float textureProj(sampler2DShadow, vec4, float)
float textureLod(sampler2DShadow, vec3, float)
vec4 texture1D(sampler1D, float)
vec4 texture1D(sampler1D, float, float)
vec4 texture1DLod(sampler1D, float, float)
vec4 texture1DProj(sampler1D, vec2)
vec4 texture1DProj(sampler1D, vec4)
vec4 texture(sampler1D, float)
vec4 texture(sampler1D, float, float)
vec4 textureLod(sampler1D, float, float)
vec4 textureProj(sampler1D, vec2)
vec4 textureProj(sampler1D, vec4)
vec4 shadow1D(sampler1DShadow, vec3)
vec4 shadow1D(sampler1DShadow, vec3, float)
vec4 shadow1DProj(sampler1DShadow, vec4)
vec4 shadow1DProj(sampler1DShadow, vec4, float)
vec4 shadow1DLod(sampler1DShadow, vec3, float)
float texture(sampler1DShadow, vec3)
float texture(sampler1DShadow, vec3, float)
vec4 ftransform()
"""

#: the texture functions of the 3D and array targets, per target: $T its name, $P the
#: coordinate, $dP a derivative, $O an offset (none on cube map arrays: their lines with
#: $O and texelFetch are left out), $Q textureQueryLod's coordinate (GLSL 4.60 §8.9)
_TARGET_TEMPLATE = """
gvec4 texture(gsampler$T, $P)
gvec4 texture(gsampler$T, $P, float)
gvec4 textureLod(gsampler$T, $P, float)
gvec4 textureGrad(gsampler$T, $P, $dP, $dP)
gvec4 textureOffset(gsampler$T, $P, $O)
gvec4 textureOffset(gsampler$T, $P, $O, float)
gvec4 textureLodOffset(gsampler$T, $P, float, $O)
gvec4 textureGradOffset(gsampler$T, $P, $dP, $dP, $O)
gvec4 texelFetch(gsampler$T, ivec3, int)
gvec4 texelFetchOffset(gsampler$T, ivec3, int, $O)
ivec3 textureSize(gsampler$T, int)
int textureQueryLevels(gsampler$T)
vec2 textureQueryLod(gsampler$T, $Q)
"""
_TARGETS = (("3D", "vec3", "vec3", "ivec3", "vec3"), ("2DArray", "vec3", "vec2", "ivec2", "vec2"),
            ("CubeArray", "vec4", "vec3", None, "vec3"))
#: the functions the template does not cover: "g" expands to the float, int and uint
#: samplers ("", "i", "u") with gvec4 their vec4, ivec4, uvec4 result
_GTEXTURE = """
gvec4 textureProj(gsampler3D, vec4)
gvec4 textureProj(gsampler3D, vec4, float)
gvec4 textureProjLod(gsampler3D, vec4, float)
gvec4 textureProjGrad(gsampler3D, vec4, vec3, vec3)
gvec4 textureGather(gsampler2DArray, vec3)
gvec4 textureGather(gsampler2DArray, vec3, int)
gvec4 textureGatherOffset(gsampler2DArray, vec3, ivec2)
gvec4 textureGatherOffset(gsampler2DArray, vec3, ivec2, int)
gvec4 textureGather(gsamplerCubeArray, vec4)
gvec4 textureGather(gsamplerCubeArray, vec4, int)
gvec4 textureGather(gsampler2D, vec2)
gvec4 textureGather(gsampler2D, vec2, int)
gvec4 textureGatherOffset(gsampler2D, vec2, ivec2)
gvec4 textureGatherOffset(gsampler2D, vec2, ivec2, int)
gvec4 textureGather(gsamplerCube, vec3)
gvec4 textureGather(gsamplerCube, vec3, int)
vec2 textureQueryLod(gsampler2D, vec2)
vec2 textureQueryLod(gsamplerCube, vec3)
"""


def _target_lines() -> str:
    """_TARGET_TEMPLATE for each of _TARGETS, as table lines."""
    out = []
    for target, P, dP, O, Q in _TARGETS:
        for line in _TARGET_TEMPLATE.strip().splitlines():
            if O is None and ("$O" in line or "texelFetch" in line):
                continue
            for key, value in (("$T", target), ("$dP", dP), ("$P", P), ("$O", O or ""), ("$Q", Q)):
                line = line.replace(key, value)
            out.append(line)
    return "\n".join(out)


#: depth-comparison lookups beyond sampler2DShadow's texture / textureLod / textureProj
_SHADOW = """
float texture(samplerCubeShadow, vec4)
float texture(samplerCubeShadow, vec4, float)
float texture(sampler2DArrayShadow, vec4)
float textureOffset(sampler2DShadow, vec3, ivec2)
float textureOffset(sampler2DShadow, vec3, ivec2, float)
float textureLodOffset(sampler2DShadow, vec3, float, ivec2)
float textureGrad(sampler2DShadow, vec3, vec2, vec2)
float textureGradOffset(sampler2DShadow, vec3, vec2, vec2, ivec2)
float textureProjLod(sampler2DShadow, vec4, float)
float textureProjGrad(sampler2DShadow, vec4, vec2, vec2)
float textureGrad(samplerCubeShadow, vec4, vec3, vec3)
float textureGrad(sampler2DArrayShadow, vec4, vec2, vec2)
float textureOffset(sampler2DArrayShadow, vec4, ivec2)
float textureGradOffset(sampler2DArrayShadow, vec4, vec2, vec2, ivec2)
vec4 textureGather(sampler2DShadow, vec2, float)
vec4 texelFetch(sampler1D, int, int)
int textureSize(sampler1D, int)
int textureSize(sampler1DShadow, int)
int textureQueryLevels(sampler1D)
int textureQueryLevels(sampler1DShadow)
vec4 textureGatherOffset(sampler2DShadow, vec2, float, ivec2)
vec4 textureGatherOffset(sampler2DArrayShadow, vec3, float, ivec2)
vec4 textureGather(samplerCubeShadow, vec3, float)
vec4 textureGather(sampler2DArrayShadow, vec3, float)
ivec2 textureSize(sampler2DShadow, int)
ivec2 textureSize(samplerCubeShadow, int)
ivec3 textureSize(sampler2DArrayShadow, int)
int textureQueryLevels(sampler2DShadow)
int textureQueryLevels(samplerCubeShadow)
int textureQueryLevels(sampler2DArrayShadow)
vec2 textureQueryLod(sampler2DShadow, vec2)
vec2 textureQueryLod(samplerCubeShadow, vec3)
vec4 texture3D(sampler3D, vec3)
vec4 texture3D(sampler3D, vec3, float)
vec4 texture3DLod(sampler3D, vec3, float)
vec4 texture3DProj(sampler3D, vec4)
vec4 texture3DProj(sampler3D, vec4, float)
vec4 texture3DProjLod(sampler3D, vec4, float)
"""


def _sampler_lines(table: str, prefixes) -> list:
    """The lines of ``table`` for each sampler prefix ("", "i", "u"): gsampler -> prefix +
    sampler, gvec4 -> prefix + vec4."""
    return [line.replace("gsampler", p + "sampler").replace("gvec4", p + "vec4")
            for p in prefixes for line in table.strip().splitlines()]


def _integer_lines(table: str) -> list:
    """The isampler / usampler twins of the GLSL 1.30 sampler2D and samplerCube functions of
    ``table`` (the 1.10 names texture2D* / textureCube* have none): an integer sampler
    takes what its float twin takes and returns an ivec4 / uvec4."""
    twins = [line for line in table.strip().splitlines()
             if re.match(r"\w+ (texture(?!2D|Cube)\w*|texel\w+)\((sampler2D|samplerCube)[,)]", line)]
    return [re.sub(r"^vec4 ", p + "vec4 ", line).replace("(sampler", f"({p}sampler")
            for p in ("i", "u") for line in twins]


_GENERIC = {"genType": "float", "genIType": "int", "genUType": "uint", "genBType": "bool",
            "vec": "float", "ivec": "int", "uvec": "uint", "bvec": "bool"}
_MATRICES = [(c, r) for c in (2, 3, 4) for r in (2, 3, 4)]


class Signature:
    """One concrete overload: parameter types, which are ``out``, and the return type."""

    def __init__(self, name, ret, params, outs):
        self.name, self.ret, self.params, self.outs = name, ret, tuple(params), tuple(outs)

    @property
    def directions(self) -> tuple:
        """"in" or "out" per parameter, as a user function's (scope.UserFunction)."""
        return tuple("out" if o else "in" for o in self.outs)

    def __repr__(self):
        ps = ", ".join(("out " if o else "") + str(p) for p, o in zip(self.params, self.outs))
        return f"{self.ret} {self.name}({ps})"


def _concrete(word: str, n: int, mat: tuple) -> GType:
    if word in _GENERIC:
        return vec(_GENERIC[word], n)
    c, r = mat
    if word in ("mat", "sqmat"):
        return GType("float", mat)
    if word == "matT":
        return GType("float", (r, c))
    if word == "colvec":
        return GType("float", (r,))
    if word == "rowvec":
        return GType("float", (c,))
    t = builtin_type(word)
    assert t is not None, word
    return t


def _expand(line: str):
    head, params = line.split("(", 1)
    ret, name = head.split()
    params = [p.strip() for p in params.rstrip(")").split(",") if p.strip()]
    words = [ret] + [p.split()[-1] for p in params]
    outs = [p.startswith("out ") for p in params]
    sizes = [1]
    if any(w.startswith("gen") for w in words):
        sizes = [1, 2, 3, 4]
    elif any(w in ("vec", "ivec", "uvec", "bvec") for w in words):
        sizes = [2, 3, 4]
    mats = [(2, 2)]
    if "sqmat" in words:
        mats = [(2, 2), (3, 3), (4, 4)]
    elif any(w in ("mat", "matT", "colvec", "rowvec") for w in words):
        mats = _MATRICES
    for n in sizes:
        for m in mats:
            types = [_concrete(w, n, m) for w in words]
            yield Signature(name, types[0], types[1:], outs)


def _build() -> dict:
    table: dict[str, list] = {}
    lines = (_TABLE.strip().splitlines() + _sampler_lines(_target_lines() + _GTEXTURE, ("", "i", "u"))
             + _integer_lines(_TABLE) + _SHADOW.strip().splitlines())
    for line in lines:
        for sig in _expand(line):
            table.setdefault(sig.name, []).append(sig)
    return table


BUILTINS: dict[str, list] = _build()
