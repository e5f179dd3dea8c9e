"""Run piglit's ``.shader_test`` files on softgl (the format of piglit's shader_runner).

A file has ``[require]``, ``[vertex shader]`` (or ``[vertex shader passthrough]``),
``[fragment shader]``, ``[vertex data]`` and ``[test]`` sections. The runner follows
shader_runner: a 250x250 RGBA8 window, a missing ``#version`` taken from the required GLSL
version, fixed-function stages where a shader is missing, ``draw rect`` as a two-triangle
strip, piglit's per-channel tolerance 3/256 for 8-bit channels. Each file ends as
``pass``, ``fail`` (with the first failed probe) or ``skip`` (with the feature softgl
lacks); a crash of softgl is a failure, never an exception out of the runner.
"""
from __future__ import annotations

import re
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .. import raster
from ..frontend.errors import GLSLError
from ..frontend.program import GLSLProgram, sampler_names, uniform_type
from ..frontend.translate import Unsupported
from ..frontend.types import builtin_type
from ..texture import (Sampler, Texture2D, Texture2DArray, Texture3D, sampler1D, sampler1DShadow, sampler2D,
                       sampler2DArray, sampler2DArrayShadow, sampler2DShadow, sampler3D)

WINDOW = 250
TOLERANCE = 3.0 / 256.0

_FIXED_VERTEX = """#version 110
void main() { gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
              gl_FrontColor = gl_Color; gl_TexCoord[0] = gl_MultiTexCoord0; }
"""
_FIXED_FRAGMENT = "#version 110\nvoid main() { gl_FragColor = gl_Color; }\n"


_SAMPLERS = {"sampler1D": sampler1D, "sampler2D": sampler2D, "sampler1DShadow": sampler1DShadow,
             "sampler2DShadow": sampler2DShadow, "sampler3D": sampler3D, "sampler2DArray": sampler2DArray,
             "sampler2DArrayShadow": sampler2DArrayShadow}
#: texture extensions that are core GL 3.0 and that the texture commands implement (RED depth mode)
CORE_TEXTURE_EXTENSIONS = ("GL_ARB_texture_rg",)
#: piglit's colour wheel (piglit_array_texture: layer k is colour k mod 4) and the 2x2x2
#: texels of piglit_rgbw_texture_3d (x fastest, then y, then z)
_WHEEL = np.float32([(1, 0, 0, 1), (0, 1, 0, 1), (0, 0, 1, 1), (1, 1, 1, 1)])
_RGBW_3D = np.float32([(1, 0, 0, 1), (0, 1, 0, 1), (0, 0, 1, 1), (1, 1, 1, 1),
                       (1, 1, 0, 1), (1, 0, 1, 1), (0, 1, 1, 1), (0, 0, 0, 1)]).reshape(2, 2, 2, 4)
_NEAREST_EDGE = dict(min_filter="nearest", mag_filter="nearest", wrap_s="clamp_to_edge",
                     wrap_t="clamp_to_edge", wrap_r="clamp_to_edge")


class Skip(Exception):
    """The test needs a feature softgl's runner or pipeline does not have."""


class ProbeFailure(Exception):
    pass


@dataclass
class Result:
    path: str
    status: str                  # "pass", "warn" (only a `probe warn` missed), "fail", "skip"
    reason: str = ""
    seconds: float = 0.0


@dataclass
class ShaderTest:
    require: list = field(default_factory=list)
    vertex: list = field(default_factory=list)       # one source per [vertex shader] section
    fragment: list = field(default_factory=list)
    passthrough: bool = False
    vertex_data: list = field(default_factory=list)
    test: list = field(default_factory=list)        # (line number, text)


def parse_file(text: str) -> ShaderTest:
    t, section, buf = ShaderTest(), None, []

    def flush():
        body = "".join(buf)
        if section == "vertex shader":
            t.vertex.append(body)
        elif section == "fragment shader":
            t.fragment.append(body)
        elif section == "vertex shader passthrough":
            t.passthrough = True
        elif section is not None and section not in ("require", "vertex data", "test", "comment"):
            raise Skip(f"section [{section}]")
    for number, line in enumerate(text.splitlines(keepends=True), 1):
        m = re.match(r"^\[([^\]]+)\]\s*$", line)
        if m:
            flush()
            section, buf = m.group(1).strip(), []
            continue
        buf.append(line)
        stripped = "" if section in ("vertex shader", "fragment shader") else line.split("#", 1)[0].strip()
        if section == "require" and stripped:
            t.require.append(stripped)
        elif section == "vertex data" and stripped:
            t.vertex_data.append(stripped)
        elif section == "test" and stripped:
            t.test.append((number, stripped))
    flush()
    return t


def _glsl_version(require) -> int:
    for r in require:
        m = re.match(r"GLSL\s*>=?\s*(\d+)\.(\d+)", r)
        if m:
            return int(m.group(1)) * 100 + int(m.group(2))
    return 110


def _with_version(source: str, version: int) -> str:
    if re.search(r"^\s*#\s*version", source, re.M):
        return source
    return f"#version {version}\n#line 1\n" + source      # errors keep the file's line numbers


def _floats(text: str) -> list[float]:
    return [float(x) for x in re.findall(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?", text)]


def _ortho(l, r, b, t, n=-1.0, f=1.0):
    m = np.eye(4, dtype=np.float32)
    m[0, 0], m[1, 1], m[2, 2] = 2 / (r - l), 2 / (t - b), -2 / (f - n)
    m[3, 0], m[3, 1], m[3, 2] = -(r + l) / (r - l), -(t + b) / (t - b), -(f + n) / (f - n)
    return m.T                                       # rows x columns, as a uniform value takes it


class Runner:
    def __init__(self, test: ShaderTest, compile_shaders=False):
        self.t = test
        self.version = _glsl_version(test.require)
        self.size = (WINDOW, WINDOW)
        for r in test.require:
            if re.match(r"GL_\w+", r) and not r.startswith(("GL_MAX", *CORE_TEXTURE_EXTENSIONS)):
                raise Skip(f"extension {r.split()[0]}")
            if r.startswith(("GLSL ES", "GL ES")):
                raise Skip("OpenGL ES")
            m = re.match(r"SIZE\s+(\d+)\s+(\d+)", r)
            if m:
                self.size = (int(m.group(1)), int(m.group(2)))
        self.fb = raster.Framebuffer(*self.size, color_format=raster.RGBA8)   # piglit's RGBA8 window
        self.tolerance = np.full(4, TOLERANCE)
        self.uniforms: dict = {}
        self.current_color = (1.0, 1.0, 1.0, 1.0)
        self.clip_planes: set = set()          # enabled GL_CLIP_DISTANCEi
        self.textures: dict = {}
        self.params: dict = {}
        self.depth: dict = {}                # unit -> compare state of a depth texture
        self.compile = compile_shaders
        self.program = self.link()

    def link(self) -> GLSLProgram:
        if self.t.passthrough:
            vs = ("#version 130\nin vec4 piglit_vertex;\nvoid main() { gl_Position = piglit_vertex; }\n"
                  if self.version >= 130 else
                  "#version 110\nattribute vec4 piglit_vertex;\nvoid main() { gl_Position = piglit_vertex; }\n")
        elif self.t.vertex:
            vs = [_with_version(src, self.version) for src in self.t.vertex]
        else:
            vs = _FIXED_VERTEX
        fs = [_with_version(src, self.version) for src in self.t.fragment] or _FIXED_FRAGMENT
        self.expect_link_error = any(line.startswith("link error") for _, line in self.t.test)
        return GLSLProgram(vs, fs)

    # ----- drawing -----
    def uniform_values(self) -> dict:
        """The uniforms set so far; a sampler's value is the texture unit it reads (0 unset)."""
        types = {**self.program.vertex.uniforms(), **self.program.fragment.uniforms()}
        out = dict(self.uniforms)
        for name, t in types.items():
            for key in sampler_names(name, t):
                unit = int(np.asarray(self.uniforms.get(key, 0)).reshape(-1)[0])
                if unit not in self.textures:
                    raise Skip(f"sampler '{key}' reads texture unit {unit}, which has no texture")
                out[key] = self.sampler(unit, uniform_type(types, key).name)
        return out

    def sampler(self, unit, glsl_type):
        tex, state = self.textures[unit]
        state = dict(state, **self.params.get(unit, {}))
        kind = _SAMPLERS.get(glsl_type)
        if kind is None:
            raise Skip(f"{glsl_type} uniforms")
        if glsl_type.endswith("Shadow") != (unit in self.depth):
            raise Skip(f"{glsl_type} reading a {'depth' if unit in self.depth else 'colour'} texture")
        try:
            return kind(tex, Sampler(**state), **self.depth.get(unit, {}))
        except TypeError as exc:            # e.g. a sampler3D uniform reading a 2D texture unit
            raise Skip(f"{glsl_type} reading a {type(tex).__name__}: {exc}") from None

    def draw(self, attributes: dict, tris, mode=raster.TRIANGLES):
        prog = self.program.program(compile="auto" if self.compile else False)
        attrs = {}
        for name in list(self.program.vertex.inputs()) + [n for n in self.program.vertex.builtins_used]:
            if name in attributes:
                attrs[name] = attributes[name]
        if "gl_Color" in self.program.vertex.builtins_used:     # the current colour (glColor)
            n = len(next(iter(attributes.values())))
            attrs["gl_Color"] = np.tile(np.float32(self.current_color), (n, 1))
        missing = [n for n in self.program.vertex.inputs() if n not in attrs]
        if missing:
            raise Skip(f"vertex attributes {missing} have no data")
        if not attrs:
            attrs["_count"] = np.zeros((len(next(iter(attributes.values()))), 1), np.float32)
        raster.draw(self.fb, prog, attributes=attrs, indices=tris, uniforms=self.uniform_values(),
                    depth_test=False, clip_distances=self.clip_planes, mode=mode)

    def draw_rect(self, x, y, w, h, tex=None):
        pos = np.array([[x, y, 0, 1], [x + w, y, 0, 1], [x, y + h, 0, 1], [x + w, y + h, 0, 1]],
                       np.float32)
        attributes = {"piglit_vertex": pos, "gl_Vertex": pos}
        uv = np.array([[0, 0], [1, 0], [0, 1], [1, 1]], np.float32) if tex is None else np.asarray(tex, np.float32)
        attributes["piglit_texcoord"] = uv
        attributes["gl_MultiTexCoord0"] = np.concatenate([uv, np.tile([[0, 1]], (4, 1))], axis=1).astype(np.float32)
        self.draw(attributes, np.array([[0, 1, 2], [2, 1, 3]]))

    def draw_arrays(self, mode, first, count):
        """[vertex data]: a header of name/type/components columns, then one vertex a row."""
        if mode not in ("GL_POINTS", "GL_LINES", "GL_LINE_STRIP", "GL_LINE_LOOP", "GL_TRIANGLES",
                        "GL_TRIANGLE_STRIP", "GL_TRIANGLE_FAN", "GL_QUADS"):
            raise Skip(f"primitive {mode}")
        if not self.t.vertex_data:                 # attribute-less: gl_VertexID alone
            self.draw_primitives(mode, {"_count": np.zeros((count, 1), np.float32)})
            return
        header = [(h.split("/") + ["float", "1"])[:3] for h in self.t.vertex_data[0].split()]
        columns = {name: [] for name, _, _ in header}
        for row in self.t.vertex_data[1:]:
            values = iter(row.split())
            for name, kind, comps in header:
                n = int(re.search(r"\d+", comps).group()) if re.search(r"\d", comps) else 1
                if "mat" in comps:
                    raise Skip("matrix vertex attributes")
                columns[name].append([next(values) for _ in range(n)])
        attributes = {}
        for name, kind, _ in header:
            rows = columns[name][first:first + count]
            if kind in ("int", "uint"):
                bits = np.array([[int(v, 0) & 0xFFFFFFFF for v in r] for r in rows], np.uint32)
                attributes[name] = bits.view(np.int32) if kind == "int" else bits
            else:
                attributes[name] = np.array([[float(v) for v in r] for r in rows], np.float32)
        if "piglit_vertex" in attributes:
            attributes["gl_Vertex"] = attributes["piglit_vertex"]
        self.draw_primitives(mode, attributes)

    def draw_primitives(self, mode, attributes):
        """``mode``'s primitives over the vertices of ``attributes`` (GL 4.6 §10.1; GL_QUADS,
        of the compatibility profile, as two triangles each)."""
        k = len(next(iter(attributes.values())))
        if mode != "GL_QUADS":
            self.draw(attributes, None, getattr(raster, mode[3:]))
            return
        tris = np.array([t for q in range(0, k - 3, 4) for t in ([q, q + 1, q + 2], [q, q + 2, q + 3])])
        if len(tris):
            self.draw(attributes, tris.reshape(-1, 3))

    # ----- probes -----
    def probe(self, x0, y0, w, h, expected, line):
        expected = np.asarray(expected, np.float64)
        x0, y0 = int(x0), int(y0)
        region = self.fb.color[y0:y0 + h, x0:x0 + w, :len(expected)].astype(np.float64)
        if region.size == 0:
            raise ProbeFailure(f"line {line}: probe at ({x0}, {y0}) is outside the window")
        bad = np.abs(region - expected) > self.tolerance[:len(expected)]
        if bad.any():
            yy, xx = np.argwhere(bad.any(axis=2))[0]
            got = ", ".join(f"{v:.4f}" for v in region[yy, xx])
            want = ", ".join(f"{v:.4f}" for v in expected)
            raise ProbeFailure(f"line {line}: probe at ({x0 + xx}, {y0 + yy}) expected ({want}), got ({got})")

    # ----- the [test] section -----
    def set_uniform(self, rest, line):
        parts = rest.split(None, 2)
        if len(parts) < 3:
            raise ProbeFailure(f"line {line}: malformed uniform command")
        kind, name, values = parts
        if kind.startswith("sampler") or kind in ("handle",):
            raise Skip(f"uniform {kind}")
        types = {**self.program.vertex.uniforms(), **self.program.fragment.uniforms()}
        t = uniform_type(types, name)
        nums = values.replace(",", " ").replace(";", " ").split()
        if kind.startswith(("uint", "uvec")):
            arr = np.array([int(v, 0) & 0xFFFFFFFF for v in nums], np.uint32)
        elif kind.startswith(("int", "ivec")):
            arr = np.array([int(float.fromhex(v)) if v.startswith(("0x", "-0x")) else int(v, 0) for v in nums],
                           np.int64).astype(np.int32)
        elif kind.startswith(("bool", "bvec")):
            arr = np.array([v.lower() in ("1", "true") for v in nums])
        elif kind.startswith(("float", "vec", "mat")):
            # a hex value is the float's bit pattern, as shader_runner reads it
            arr = np.array([np.uint32(int(v, 16) & 0xFFFFFFFF).view(np.float32) if "0x" in v.lower()
                            else np.float32(float(v)) for v in nums], np.float32)
        else:
            raise Skip(f"uniform type {kind}")
        given = builtin_type(kind)
        if given is not None and arr.size < given.size:
            # shader_runner passes a whole value of the command's type even when the line
            # gives fewer numbers (the rest are left unset there): softgl sets them to zero
            arr = np.concatenate([arr, np.zeros(given.size - arr.size, arr.dtype)])
        if t is None or (not t.dims and not t.is_opaque_or_struct and arr.size != t.size):
            return          # no such active uniform, or a glUniform of the wrong size: GL ignores it
        self.uniforms[name] = arr

    def run(self) -> list[str]:
        """Run the [test] commands; returns the misses of `probe warn` commands (piglit's
        "warn": a result the test finds doubtful, not wrong)."""
        if self.expect_link_error:
            raise ProbeFailure("expected a link error, but the program linked")
        warnings = []
        for line, cmd in self.t.test:
            if cmd.startswith("probe warn "):
                try:
                    self.command_probe(line, "probe " + cmd[len("probe warn "):])
                except ProbeFailure as miss:
                    warnings.append(str(miss))
                continue
            self.command(line, cmd)
        return warnings

    def command(self, line, cmd):
        m = re.match
        if cmd.startswith("clear color"):
            self.clear_color = _floats(cmd)
        elif cmd == "clear":
            self.fb.clear(color=tuple(getattr(self, "clear_color", (0, 0, 0, 0))))
        elif m(r"draw rect ortho ", cmd):
            x, y, w, h = _floats(cmd)[:4]
            W, H = self.size
            self.draw_rect(-1 + 2 * x / W, -1 + 2 * y / H, 2 * w / W, 2 * h / H)
        elif m(r"draw rect tex ", cmd):
            v = _floats(cmd)
            tx, ty, tw, th = v[4:8]
            self.draw_rect(*v[:4], tex=[[tx, ty], [tx + tw, ty], [tx, ty + th], [tx + tw, ty + th]])
        elif m(r"draw rect (-?\d|-?\.)", cmd):
            self.draw_rect(*_floats(cmd)[:4])
        elif m(r"draw arrays ", cmd):
            words = cmd.split()
            if "instanced" in words:
                raise Skip("instanced draws")
            self.draw_arrays(words[2], int(words[3]), int(words[4]))
        elif m(r"ortho", cmd):
            v = _floats(cmd)
            W, H = self.size
            proj = _ortho(*(v[:4] if len(v) >= 4 else (0, W, 0, H)))
            self.uniforms["gl_ProjectionMatrix"] = proj
            self.uniforms["gl_ModelViewProjectionMatrix"] = proj
        elif m(r"uniform ", cmd):
            self.set_uniform(cmd[len("uniform "):], line)
        elif m(r"(relative )?probe (rgba?|all|rect)", cmd):
            self.command_probe(line, cmd)
        elif m(r"tolerance", cmd):
            v = _floats(cmd)
            self.tolerance = np.array(v if len(v) == 4 else v[:1] * 4)
        elif m(r"texture rgbw 3D (\d+)", cmd):
            self.textures[int(_floats(cmd[len("texture rgbw 3D"):])[0])] = (Texture3D(_RGBW_3D), _NEAREST_EDGE)
        elif m(r"texture rgbw 1D (\d+)", cmd):
            self.textures[int(_floats(cmd[len("texture rgbw 1D"):])[0])] = (Texture2D(_WHEEL[None]), _NEAREST_EDGE)
        elif m(r"texture rgbw 2DArray (\d+) \(", cmd):
            unit, w, h, layers = (int(x) for x in _floats(cmd[len("texture rgbw 2DArray"):])[:4])
            img = np.broadcast_to(_WHEEL[np.arange(layers) % 4][:, None, None], (layers, h, w, 4))
            self.textures[unit] = (Texture2DArray(np.ascontiguousarray(img)), _NEAREST_EDGE)
        elif m(r"texture shadow2DArray (\d+) \(", cmd):    # shadow2D's depth ramp in every layer
            unit, w, h, layers = (int(x) for x in _floats(cmd[len("texture shadow2DArray"):])[:4])
            depth = np.tile(np.arange(w, dtype=np.float32) / (w - 1), (layers, h, 1))[..., None]
            self.textures[unit] = (Texture2DArray(depth), _NEAREST_EDGE)
            self.depth[unit] = {"compare_func": "greater"}
        elif m(r"texture rgbw (\d+) \(", cmd):
            unit, w, h = (int(x) for x in _floats(cmd)[:3])
            img = np.zeros((h, w, 4), np.float32)
            img[: h // 2, : w // 2] = (1, 0, 0, 1)
            img[: h // 2, w // 2:] = (0, 1, 0, 1)
            img[h // 2:, : w // 2] = (0, 0, 1, 1)
            img[h // 2:, w // 2:] = (1, 1, 1, 1)
            self.textures[unit] = (Texture2D((img * 255).astype(np.uint8)),
                                   dict(min_filter="nearest", mag_filter="nearest",
                                        wrap_s="clamp_to_edge", wrap_t="clamp_to_edge"))
        elif m(r"texture shadow2D (\d+) \(", cmd):
            # piglit's depth texture: depth x / (w - 1) in every row; compare GREATER, NEAREST
            unit, w, h = (int(x) for x in _floats(cmd[len("texture shadow2D"):])[:3])
            depth = np.tile(np.arange(w, dtype=np.float32) / (w - 1), (h, 1))[..., None]
            self.textures[unit] = (Texture2D(depth), dict(
                min_filter="nearest", mag_filter="nearest", wrap_s="clamp_to_edge",
                wrap_t="clamp_to_edge"))
            self.depth[unit] = {"compare_func": "greater"}
        elif m(r"texture shadow1D (\d+) \(", cmd):        # a 1D depth ramp, as shadow2D's
            unit, w = (int(x) for x in _floats(cmd[len("texture shadow1D"):])[:2])
            self.textures[unit] = (Texture2D(np.float32(np.arange(w) / (w - 1))[None, :, None]), dict(
                min_filter="nearest", mag_filter="nearest", wrap_s="clamp_to_edge", wrap_t="clamp_to_edge"))
            self.depth[unit] = {"compare_func": "greater"}
        elif m(r"texture miptree (\d+)", cmd):
            # piglit's miptree: 8x8 with levels 0-3 solid red, green, blue, white
            levels = [np.tile(np.uint8(c), (8 >> d, 8 >> d, 1)) for d, c in
                      enumerate(([255, 0, 0, 255], [0, 255, 0, 255], [0, 0, 255, 255], [255] * 4))]
            self.textures[int(_floats(cmd)[0])] = (Texture2D(levels), dict(
                min_filter="nearest_mipmap_nearest", mag_filter="nearest",
                wrap_s="clamp_to_edge", wrap_t="clamp_to_edge"))
        elif m(r"texture checkerboard ", cmd):
            v = _floats(cmd)
            unit, level, w, h = (int(x) for x in v[:4])
            if level != 0:
                raise Skip("checkerboard texture levels other than 0")
            black, white = v[4:8], v[8:12]
            img = np.empty((h, w, 4), np.float32)
            yy, xx = np.mgrid[:h, :w]
            quad = (xx >= w // 2) ^ (yy >= h // 2)
            img[:] = black
            img[quad] = white
            self.textures[unit] = (Texture2D(np.round(img * 255).astype(np.uint8)),
                                   dict(min_filter="nearest", mag_filter="nearest",
                                        wrap_s="clamp_to_edge", wrap_t="clamp_to_edge"))
        elif m(r"texparameter (1D|2D|3D|2DArray) ", cmd):
            words = cmd.split()
            unit = max(self.textures) if self.textures else 0
            if words[2] in ("compare_func", "depth_mode") and unit in self.depth:
                self.depth[unit][words[2]] = words[3]
                return
            key = {"min": "min_filter", "mag": "mag_filter", "wrap_s": "wrap_s", "wrap_t": "wrap_t", "wrap_r": "wrap_r",
                   "lod_bias": "lod_bias", "min_lod": "min_lod", "max_lod": "max_lod"}.get(words[2])
            if key is None:
                raise Skip(f"texparameter {words[2]}")
            value = float(words[3]) if key.endswith(("lod", "bias")) else words[3]
            self.params.setdefault(unit, {})[key] = value
        elif m(r"clip plane ", cmd):
            v = _floats(cmd[len("clip plane"):])          # eye-space plane; modelview is identity
            self.uniforms[f"gl_ClipPlane[{int(v[0])}]"] = np.float32(v[1:5])
        elif m(r"color ", cmd):
            self.current_color = tuple(_floats(cmd)[:4])
        elif m(r"(link success|link error|hint )", cmd):
            pass                                # hints change no result softgl computes
        elif m(r"(enable|disable) GL_CLIP_(PLANE|DISTANCE)(\d)", cmd):
            on, plane = cmd.startswith("enable"), int(re.search(r"\d+$", cmd).group())
            self.clip_planes = (self.clip_planes | {plane}) if on else (self.clip_planes - {plane})
        elif m(r"(enable|disable) GL_", cmd):
            raise Skip(f"'{cmd}'")
        else:
            raise Skip(f"test command '{cmd.split()[0]} {cmd.split()[1] if len(cmd.split()) > 1 else ''}'".rstrip())

    def command_probe(self, line, cmd):
        W, H = self.size
        v = _floats(cmd)
        n = 4 if "rgba" in cmd.split() else 3
        if cmd.startswith("probe all"):
            self.probe(0, 0, W, H, v[:n], line)
        elif "rect" in cmd:
            x, y, w, h = v[:4]
            if cmd.startswith("relative"):
                x, y, w, h = x * W, y * H, w * W, h * H
            self.probe(x, y, int(w), int(h), v[4:4 + n], line)
        else:
            x, y = v[:2]
            if cmd.startswith("relative"):           # shader_runner clamps to the last pixel
                x, y = min(x * W, W - 1), min(y * H, H - 1)
            self.probe(x, y, 1, 1, v[2:2 + n], line)


def run_file(path, compile_shaders=False) -> Result:
    """Run one .shader_test file; never raises for what the file does."""
    start = time.perf_counter()
    path = str(path)
    try:
        text = Path(path).read_text(errors="replace")
        test = parse_file(text)
        if not test.fragment and not test.vertex and not test.passthrough:
            raise Skip("no vertex or fragment shader")
        warnings = Runner(test, compile_shaders).run()
        status, reason = ("warn", warnings[0]) if warnings else ("pass", "")
    except Skip as err:
        status, reason = "skip", str(err)
    except Unsupported as err:
        status, reason = "skip", str(err)
    except ProbeFailure as err:
        status, reason = "fail", str(err)
    except GLSLError as err:
        status, reason = "fail", f"compile error: {err}"
    except Exception as err:                    # a softgl bug: reported, never raised
        status, reason = "fail", f"crash: {type(err).__name__}: {err}"
    return Result(path, status, reason.splitlines()[0] if reason else "", time.perf_counter() - start)


def collect(paths) -> list[Path]:
    """The .shader_test files named by ``paths`` (files, or folders searched recursively)."""
    files = []
    for p in map(Path, paths):
        if p.is_dir():
            files.extend(sorted(p.rglob("*.shader_test")))
        elif p.exists():
            files.append(p)
        else:
            raise FileNotFoundError(f"no such file or folder: {p}")
    return files


def run_command(paths, json_path=None, compile_shaders=False) -> int:
    """``softgl shader-test``: one line per file, a closing count line; 1 if any failed."""
    import json
    import os

    results = []
    for f in collect(paths):
        r = run_file(f, compile_shaders)
        results.append(r)
        print(f"{r.status}: {f}" + (f": {r.reason}" if r.reason else ""), flush=True)
    counts = {k: sum(r.status == k for r in results) for k in ("pass", "warn", "fail", "skip")}
    warned = f", {counts['warn']} warned" if counts["warn"] else ""
    print(f"{counts['pass']} passed{warned}, {counts['fail']} failed, {counts['skip']} skipped")
    if json_path:
        tmp = f"{json_path}.partial"
        with open(tmp, "w") as fh:
            json.dump([vars(r) for r in results], fh, indent=1)
        os.replace(tmp, json_path)
    return 1 if counts["fail"] else 0
