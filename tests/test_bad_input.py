"""Bad input, nothing lost: every public entry point rejects bad arguments with a
ValueError/TypeError naming the argument (API.md); the CLI exits non-zero with one line;
image writes are atomic (temp file, then os.replace), so a failure mid-write -- no
permission, disk full -- leaves no partial or temporary file and keeps an existing one.

Running as root, permissions cannot be taken away (chattr/bind mounts unavailable), so
failures are simulated by monkeypatching os.replace / OpenImageIO's writer.
"""
import errno
import os
import subprocess
import sys

import numpy as np
import pytest

import softgl as sg
from softgl import cli, io

from tests.helpers.hard_cases import F32

V3 = np.ones((2, 3), F32)
TEX = sg.Texture2D(np.zeros((4, 4, 4), F32))
S2D = sg.sampler2D(TEX, sg.Sampler(min_filter="linear"))
CUBE = sg.samplerCube(sg.TextureCube(np.zeros((6, 2, 2, 3), F32)), sg.Sampler(min_filter="linear"))
PROG = sg.Program(vertex=lambda v, u: {"gl_Position": v.a_pos}, fragment=lambda f, u: np.ones((len(f.gl_FragCoord), 4), F32))
POS = np.array([[-1, -1, 0, 1], [1, -1, 0, 1], [0, 1, 0, 1]], F32)


def _draw(**kw):
    args = dict(fb=sg.Framebuffer(4, 4), program=PROG, attributes={"a_pos": POS})
    args.update(kw)
    return sg.draw(args.pop("fb"), args.pop("program"), args.pop("attributes"), **args)


# (id, thunk, exception, words the message must contain)
CASES = [
    # GLSL builtins: shapes, dtypes
    ("dot-size-mismatch", lambda: sg.dot(np.ones(3), np.ones(2)), ValueError, ["components"]),
    ("dot-5-components", lambda: sg.dot(np.ones(5), np.ones(5)), ValueError, ["x", "(..., n)"]),
    ("cross-scalar", lambda: sg.cross(1.0, 1.0), ValueError, ["scalar"]),   # dot(float, float) is GLSL
    ("mul-ambiguous", lambda: sg.mul(np.ones((4, 4)), np.ones((4, 4))), ValueError, ["kind"]),
    ("determinant-3x2", lambda: sg.determinant(np.ones((3, 2))), ValueError, ["m", "square"]),
    ("bitcount-float", lambda: sg.bitCount(np.ones(3, F32)), TypeError, ["value", "dtype"]),
    ("lessthan-bool", lambda: sg.lessThan(np.ones(3, bool), np.ones(3, bool)), TypeError, ["x", "bool"]),
    ("pack-size", lambda: sg.packUnorm4x8(np.ones(2, F32)), ValueError, ["v", "(..., n)"]),
    ("dot-string", lambda: sg.dot(np.array(["a", "b"]), V3), TypeError, ["x", "dtype"]),
    ("cross-vec2", lambda: sg.cross(np.ones(2), np.ones(2)), ValueError, ["x"]),
    ("cross-broadcast", lambda: sg.cross(np.ones((2, 3)), np.ones((3, 3))), ValueError, ["broadcast"]),
    ("normalize-object", lambda: sg.normalize(np.array([None, 1, 2])), TypeError, ["x"]),
    ("normalize-bool", lambda: sg.normalize(np.array([True, False, True])), TypeError, ["x"]),
    ("length-complex", lambda: sg.length(np.ones(3, complex)), TypeError, ["x"]),
    ("reflect-mismatch", lambda: sg.reflect(np.ones(3), np.ones(4)), ValueError, ["I", "N"]),
    ("refract-eta-vec", lambda: sg.refract(V3, V3, np.ones((2, 3))), ValueError, ["eta"]),
    ("refract-eta-str", lambda: sg.refract(V3, V3, "1.5"), TypeError, ["eta"]),
    ("refract-I-vec2-N-vec3", lambda: sg.refract(np.ones(2), np.ones(3), 1.0), ValueError, ["I", "N"]),
    ("faceforward-nref", lambda: sg.faceforward(V3, V3, np.ones((2, 2))), ValueError, ["Nref"]),
    ("mix-str-a", lambda: sg.mix(V3, V3, "x"), TypeError, ["a"]),
    ("mix-broadcast", lambda: sg.mix(np.ones((2, 3)), np.ones((3, 3)), 0.5), ValueError, ["broadcast"]),
    ("clamp-str", lambda: sg.clamp(V3, "0", 1), TypeError, ["minVal"]),
    ("pow-str", lambda: sg.pow("2", 2), TypeError, ["x"]),
    ("mod-broadcast", lambda: sg.mod(np.ones(3), np.ones(2)), ValueError, ["broadcast"]),
    ("vec3-no-args", lambda: sg.vec3(), ValueError, ["vec3"]),
    ("vec3-too-few", lambda: sg.vec3(np.ones(2)[None], np.ones(0)[None]), ValueError, ["vec3"]),
    ("vec2-unused-argument", lambda: sg.vec2(np.ones(2), np.ones(2)), ValueError, ["vec2"]),
    ("dFdx-outside-fragment", lambda: sg.dFdx(np.ones(4)), ValueError, ["fragment"]),
    ("fragment-stage-not-quads", lambda: sg.fragment_stage(5).__enter__(), ValueError, ["multiple of 4"]),
    # textures
    ("tex2d-empty", lambda: sg.Texture2D(np.zeros((0, 4, 4), F32)), ValueError, ["empty"]),
    ("tex2d-2d-array", lambda: sg.Texture2D(np.zeros((4, 4), F32)), ValueError, ["axes"]),
    ("tex2d-5-channels", lambda: sg.Texture2D(np.zeros((4, 4, 5), F32)), ValueError, ["channels"]),
    ("tex2d-int32", lambda: sg.Texture2D(np.zeros((4, 4, 4), np.int32)), TypeError, ["dtype"]),
    ("tex2d-string", lambda: sg.Texture2D(np.array([["a"]])), TypeError, ["dtype"]),
    ("tex2d-srgb-float", lambda: sg.Texture2D(np.zeros((4, 4, 3), F32), srgb=True), ValueError, ["srgb"]),
    ("tex2d-bad-level-size", lambda: sg.Texture2D([np.zeros((4, 4, 4), F32), np.zeros((3, 2, 4), F32)]), ValueError, ["level 1"]),
    ("tex2d-levels-and-mipmaps", lambda: sg.Texture2D([np.zeros((4, 4, 4), F32)] * 2, mipmaps=True), ValueError, ["mipmaps"]),
    ("tex2d-empty-list", lambda: sg.Texture2D([]), ValueError, ["non-empty"]),
    ("cube-5-faces", lambda: sg.TextureCube(np.zeros((5, 2, 2, 3), F32)), ValueError, ["6 faces"]),
    ("cube-not-square", lambda: sg.TextureCube(np.zeros((6, 2, 3, 3), F32)), ValueError, ["square"]),
    ("cube-3-axes", lambda: sg.TextureCube(np.zeros((6, 2, 2), F32)), ValueError, ["axes"]),
    # samplers and enums
    ("sampler-bad-min", lambda: sg.Sampler(min_filter="trilinear"), ValueError, ["min_filter"]),
    ("sampler-mag-mipmap", lambda: sg.Sampler(mag_filter=sg.LINEAR_MIPMAP_LINEAR), ValueError, ["mag_filter"]),
    ("sampler-bad-wrap-int", lambda: sg.Sampler(wrap_s=0x1234), ValueError, ["wrap_s"]),
    ("sampler-wrap-bool", lambda: sg.Sampler(wrap_t=True), ValueError, ["wrap_t"]),
    ("sampler-wrap-float", lambda: sg.Sampler(wrap_r=float(sg.REPEAT)), ValueError, ["wrap_r"]),
    ("sampler-border-3", lambda: sg.Sampler(border_color=(0, 0, 0)), ValueError, ["border_color"]),
    ("sampler-border-str", lambda: sg.Sampler(border_color=("a", 0, 0, 0)), TypeError, ["border_color"]),
    ("sampler-lod-nan", lambda: sg.Sampler(min_lod=float("nan")), ValueError, ["min_lod"]),
    ("sampler-lod-order", lambda: sg.Sampler(min_lod=2, max_lod=1), ValueError, ["min_lod"]),
    ("sampler-aniso-0", lambda: sg.Sampler(max_anisotropy=0.5), ValueError, ["max_anisotropy"]),
    ("sampler-base-neg", lambda: sg.Sampler(base_level=-1), ValueError, ["base_level"]),
    ("sampler-base-above-max", lambda: sg.Sampler(base_level=3, max_level=2), ValueError, ["base_level"]),
    ("incomplete-mipmap", lambda: sg.sampler2D(TEX), ValueError, ["min_filter", "mip"]),
    ("sampler2D-of-cube", lambda: sg.sampler2D(CUBE.texture), TypeError, ["Texture2D"]),
    ("sampler2D-bad-sampler", lambda: sg.sampler2D(TEX, "linear"), TypeError, ["sampler"]),
    ("base-level-missing", lambda: sg.sampler2D(TEX, sg.Sampler(min_filter="linear", base_level=2)), ValueError, ["base_level"]),
    # lookups
    ("texture-not-sampler", lambda: sg.texture(TEX, np.zeros((1, 2), F32)), TypeError, ["sampler"]),
    ("texture-P-size", lambda: sg.texture(S2D, np.zeros((1, 3), F32)), ValueError, ["P", "(..., 2)"]),
    ("texture-cube-P-size", lambda: sg.texture(CUBE, np.zeros((1, 2), F32)), ValueError, ["P", "(..., 3)"]),
    ("texture-int-P", lambda: sg.texture(S2D, np.zeros((1, 2), np.int32)), TypeError, ["floating point"]),
    ("texture-scalar-P", lambda: sg.texture(S2D, np.float32(0)), ValueError, ["scalar"]),
    ("textureLod-lod-vec", lambda: sg.textureLod(S2D, np.zeros((3, 2), F32), np.zeros((3, 2))), ValueError, ["lod"]),
    ("textureLod-lod-broadcast", lambda: sg.textureLod(S2D, np.zeros((3, 2), F32), np.zeros((4, 1))), ValueError, ["lod", "broadcast"]),
    ("textureLod-lod-str", lambda: sg.textureLod(S2D, np.zeros((3, 2), F32), "0"), TypeError, ["lod"]),
    ("texture-bias-shape", lambda: sg.texture(S2D, np.zeros((3, 2), F32), bias=np.zeros((3, 3))), ValueError, ["bias"]),
    ("textureGrad-shape", lambda: sg.textureGrad(S2D, np.zeros((3, 2), F32), np.zeros((4, 2), F32), np.zeros((3, 2), F32)), ValueError, ["dPdx"]),
    ("textureGrad-int", lambda: sg.textureGrad(S2D, np.zeros((3, 2), F32), np.zeros((3, 2), np.int64), np.zeros((3, 2), F32)), TypeError, ["dPdx"]),
    ("texelFetch-float", lambda: sg.texelFetch(S2D, np.zeros((1, 2), F32), 0), TypeError, ["ij"]),
    ("texelFetch-cube", lambda: sg.texelFetch(CUBE, np.zeros((1, 2), np.int32), 0), TypeError, ["sampler2D"]),
    ("texelFetch-lod-float", lambda: sg.texelFetch(S2D, np.zeros((1, 2), np.int32), 0.0), TypeError, ["lod"]),
    ("texelFetch-lod-missing", lambda: sg.texelFetch(S2D, np.zeros((1, 2), np.int32), 3), ValueError, ["lod"]),
    ("textureSize-neg", lambda: sg.textureSize(S2D, -1), ValueError, ["lod"]),
    # rasterizer
    ("fb-zero", lambda: sg.Framebuffer(0, 4), ValueError, ["width"]),
    ("fb-float", lambda: sg.Framebuffer(4.0, 4), TypeError, ["width"]),
    ("fb-huge", lambda: sg.Framebuffer(4, 100000), ValueError, ["height"]),
    ("fb-clear-color", lambda: sg.Framebuffer(4, 4).clear(color=(0, 0, 0)), ValueError, ["color"]),
    ("fb-clear-depth", lambda: sg.Framebuffer(4, 4).clear(depth=2.0), ValueError, ["depth"]),
    ("program-not-callable", lambda: sg.Program(vertex=None, fragment=lambda f, u: 0), TypeError, ["vertex"]),
    ("draw-not-fb", lambda: _draw(fb=np.zeros((4, 4))), TypeError, ["fb"]),
    ("draw-not-program", lambda: _draw(program=lambda v, u: 0), TypeError, ["program"]),
    ("draw-uniforms-list", lambda: _draw(uniforms=[1]), TypeError, ["uniforms"]),
    ("draw-cull", lambda: _draw(cull_face="both"), ValueError, ["cull_face"]),
    ("draw-depth-func", lambda: _draw(depth_func="smaller"), ValueError, ["depth_func"]),
    ("draw-blend", lambda: _draw(blend="multiply"), ValueError, ["blend"]),
    ("draw-no-attributes", lambda: _draw(attributes={}), ValueError, ["attributes"]),
    ("draw-attr-str", lambda: _draw(attributes={"a_pos": np.array(["x"] * 3)}), TypeError, ["a_pos"]),
    ("draw-attr-count", lambda: _draw(attributes={"a_pos": POS, "a_uv": np.zeros((2, 2))}), ValueError, ["a_uv"]),
    ("draw-indices-float", lambda: _draw(indices=np.zeros((1, 3))), TypeError, ["indices"]),
    ("draw-indices-shape", lambda: _draw(indices=np.zeros((1, 4), int)), ValueError, ["indices"]),
    ("draw-indices-range", lambda: _draw(indices=np.array([[0, 1, 3]])), ValueError, ["indices"]),
    ("draw-indices-negative", lambda: _draw(indices=np.array([[0, -1, 2]])), ValueError, ["indices"]),
    ("vs-no-position", lambda: _draw(program=sg.Program(vertex=lambda v, u: {}, fragment=PROG.fragment)), ValueError, ["gl_Position"]),
    ("vs-position-shape", lambda: _draw(program=sg.Program(vertex=lambda v, u: {"gl_Position": v.a_pos[:, :3]}, fragment=PROG.fragment)), ValueError, ["gl_Position"]),
    ("fs-wrong-shape", lambda: _draw(program=sg.Program(vertex=PROG.vertex, fragment=lambda f, u: np.ones((1, 4), F32))), ValueError, ["fragment shader"]),
    ("fs-int-colour", lambda: _draw(program=sg.Program(vertex=PROG.vertex, fragment=lambda f, u: np.ones((len(f.gl_FragCoord), 4), int))), TypeError, ["fragment shader"]),
    ("backend-unknown", lambda: sg.use_backend("cuda").__enter__(), ValueError, ["backend"]),
    # image I/O
    ("write-bad-shape", lambda: io.write_image("/tmp/x.png", np.zeros((2, 2, 7))), ValueError, ["image"]),
    ("write-empty", lambda: io.write_image("/tmp/x.png", np.zeros((0, 2, 3))), ValueError, ["image"]),
    ("write-bad-ext", lambda: io.write_image("/tmp/x.xyz", np.zeros((2, 2, 3))), ValueError, ["unsupported"]),
    ("write-no-ext", lambda: io.write_image("/tmp/noext", np.zeros((2, 2, 3))), ValueError, ["unsupported"]),
    ("write-missing-folder", lambda: io.write_image("/nonexistent-softgl/x.png", np.zeros((2, 2, 3))), FileNotFoundError, ["folder"]),
    ("write-to-directory", lambda: io.write_image("/tmp", np.zeros((2, 2, 3))), ValueError, ["unsupported"]),
    ("read-missing", lambda: io.read_image("/nonexistent-softgl/x.png"), FileNotFoundError, ["no such"]),
    ("read-directory", lambda: io.read_image("/tmp"), IsADirectoryError, ["directory"]),
]


@pytest.mark.parametrize("thunk,exc,words", [c[1:] for c in CASES], ids=[c[0] for c in CASES])
def test_bad_argument_is_rejected_clearly(thunk, exc, words):
    """Each bad input raises the documented exception type whose message names the
    argument (or what is wrong), on one line."""
    with pytest.raises(exc) as info:
        thunk()
    msg = str(info.value)
    assert "\n" not in msg, msg
    for w in words:
        assert w.lower() in msg.lower(), (w, msg)


def test_bad_input_count():
    """The catalogue's bad-input table is what the docs count (keep them in sync)."""
    assert len(CASES) >= 90


@pytest.fixture
def corrupt_files(tmp_path):
    files = {}
    (tmp_path / "trunc.png").write_bytes(b"\x89PNG\r\n\x1a\n" + b"\0" * 20)
    files["truncated PNG"] = tmp_path / "trunc.png"
    (tmp_path / "text.png").write_text("not an image")
    files["text named .png"] = tmp_path / "text.png"
    (tmp_path / "x.xyz").write_bytes(b"\0" * 64)
    files["unsupported format"] = tmp_path / "x.xyz"
    unreadable = tmp_path / "unreadable.png"
    io.write_image(unreadable, np.zeros((2, 2, 3), np.uint8))
    good = unreadable.read_bytes()
    unreadable.write_bytes(good[: len(good) // 2])
    files["half a PNG"] = unreadable
    return files


def test_read_corrupt_or_unsupported_raises_value_error_naming_the_file(corrupt_files):
    for what, path in corrupt_files.items():
        with pytest.raises(ValueError) as info:
            io.read_image(path)
        assert str(path) in str(info.value), what


# ---- atomic writes ----

def _leftovers(folder):
    return sorted(p.name for p in folder.iterdir() if p.name.startswith(".softgl-"))


@pytest.mark.parametrize("err", [errno.ENOSPC, errno.EACCES, errno.EROFS])
def test_failed_rename_leaves_no_file_and_keeps_old(tmp_path, monkeypatch, err):
    """os.replace failing (disk full, no permission, read-only): OSError, no temporary left,
    a previous image at the target path is unchanged."""
    target = tmp_path / "out.png"
    io.write_image(target, np.full((2, 2, 3), 7, np.uint8))
    before = target.read_bytes()

    def fail(src, dst):
        raise OSError(err, os.strerror(err), str(dst))
    monkeypatch.setattr(io.os, "replace", fail)
    with pytest.raises(OSError):
        io.write_image(target, np.zeros((8, 8, 3), np.uint8))
    assert target.read_bytes() == before and _leftovers(tmp_path) == []
    fresh = tmp_path / "fresh.exr"
    with pytest.raises(OSError):
        io.write_image(fresh, np.zeros((8, 8, 3), F32))
    assert not fresh.exists() and _leftovers(tmp_path) == []


class _DiskFullOutput:
    """Stands in for OpenImageIO.ImageOutput: writes part of the file, then ENOSPC."""

    @staticmethod
    def create(path):
        return _DiskFullOutput(path)

    def __init__(self, path):
        self.path = path

    def open(self, path, spec):
        return True

    def write_image(self, pixels):
        with open(self.path, "wb") as fh:
            fh.write(b"\x89PNG\r\n\x1a\n" + bytes(100))
        raise OSError(errno.ENOSPC, "No space left on device", self.path)

    def geterror(self):
        return ""

    def close(self):
        pass


def test_disk_full_mid_write_leaves_no_partial_file(tmp_path, monkeypatch):
    import OpenImageIO
    target = tmp_path / "out.png"
    monkeypatch.setattr(OpenImageIO, "ImageOutput", _DiskFullOutput)
    with pytest.raises(OSError) as info:
        io.write_image(target, np.zeros((8, 8, 3), np.uint8))
    assert info.value.errno == errno.ENOSPC
    assert not target.exists() and _leftovers(tmp_path) == []


# ---- CLI ----

def _cli(capsys, *argv):
    rc = cli.main(list(argv))
    err = capsys.readouterr().err.strip().splitlines()
    return rc, err


CLI_BAD = [
    ("unknown-scene", ["render", "nosuchscene", "-o", "{tmp}/a.png"], "unknown scene"),
    ("missing-toml", ["render", "{tmp}/none.toml", "-o", "{tmp}/a.png"], "no such scene file"),
    ("malformed-toml", ["render", "{tmp}/bad.toml", "-o", "{tmp}/a.png"], "malformed"),
    ("toml-no-scene", ["render", "{tmp}/noscene.toml", "-o", "{tmp}/a.png"], "missing"),
    ("unknown-effect", ["render", "envmap", "--effects", "glow", "--size", "8x8", "-o", "{tmp}/a.png"], "effect"),
    ("unknown-option", ["render", "envmap", "--set", "colour=red", "-o", "{tmp}/a.png"], "unknown scene option"),
    ("bad-set", ["render", "envmap", "--set", "noequals", "-o", "{tmp}/a.png"], "KEY=VALUE"),
    ("bad-option-type", ["render", "envmap", "--set", "ior=glass", "-o", "{tmp}/a.png"], "ior"),
    ("output-ext", ["render", "envmap", "--size", "8x8", "-o", "{tmp}/a.gif"], "unsupported"),
    ("output-folder", ["render", "envmap", "--size", "8x8", "-o", "{tmp}/no/a.png"], "does not exist"),
    ("output-is-dir", ["render", "envmap", "--size", "8x8", "-o", "{tmp}/dir.png"], "directory"),
    ("convert-missing", ["convert", "{tmp}/none.png", "{tmp}/o.png", "--to", "equirect"], "no such"),
    ("convert-corrupt", ["convert", "{tmp}/bad.png", "{tmp}/o.png", "--to", "equirect"], "bad.png"),
    ("convert-directory", ["convert", "{tmp}/dir.png", "{tmp}/o.png", "--to", "equirect"], "directory"),
    ("convert-unsupported-in", ["convert", "{tmp}/x.xyz", "{tmp}/o.png", "--to", "equirect"], "x.xyz"),
    ("convert-bad-to", ["convert", "{tmp}/eq.png", "{tmp}/o.png", "--to", "sphere"], "--to"),
    ("convert-bad-size", ["convert", "{tmp}/eq.png", "{tmp}/o.png", "--to", "cube", "--size", "0"], "--size"),
    ("convert-not-envmap", ["convert", "{tmp}/odd.png", "{tmp}/o.png", "--to", "cube"], "not an environment map"),
    ("convert-out-ext", ["convert", "{tmp}/eq.png", "{tmp}/o.gif", "--to", "equirect"], "unsupported"),
]


@pytest.fixture
def cli_files(tmp_path):
    (tmp_path / "bad.toml").write_text("scene = [unclosed")
    (tmp_path / "noscene.toml").write_text("width = 8\n")
    (tmp_path / "bad.png").write_text("not a png")
    (tmp_path / "x.xyz").write_bytes(b"\0" * 64)
    (tmp_path / "dir.png").mkdir()
    io.write_image(tmp_path / "eq.png", np.zeros((8, 16, 3), np.uint8))
    io.write_image(tmp_path / "odd.png", np.zeros((5, 7, 3), np.uint8))
    return tmp_path


@pytest.mark.parametrize("argv,words", [c[1:] for c in CLI_BAD], ids=[c[0] for c in CLI_BAD])
def test_cli_bad_input_exits_2_with_one_line(cli_files, capsys, argv, words):
    before = set(os.listdir(cli_files))
    rc, err = _cli(capsys, *[a.format(tmp=cli_files) for a in argv])
    assert rc == 2
    errors = [line for line in err if "error" in line]
    assert len(errors) == 1 and words.lower() in errors[0].lower(), err
    assert set(os.listdir(cli_files)) == before               # nothing written, no temporaries


@pytest.mark.parametrize("argv", [["render", "envmap", "--size", "0x8"], ["render", "envmap", "--size", "big"],
                                  ["render", "envmap", "--backend", "cuda"], ["bench", "nosuchsuite"],
                                  ["frobnicate"], ["convert", "a.png", "b.png"]])
def test_cli_usage_errors_exit_2(argv, capsys):
    """argparse usage errors (bad --size, unknown choice, missing --to): exit status 2, one
    error line on stderr."""
    assert cli.main(argv) == 2
    errors = [line for line in capsys.readouterr().err.splitlines() if "error:" in line]
    assert len(errors) == 1


def test_cli_render_disk_full_leaves_no_file(tmp_path, capsys, monkeypatch):
    """softgl render envmap with the final rename failing (ENOSPC): exit 2, one line, no
    output file and no temporary in the folder."""
    def fail(src, dst):
        raise OSError(errno.ENOSPC, "No space left on device", str(dst))
    monkeypatch.setattr(io.os, "replace", fail)
    rc, err = _cli(capsys, "render", "envmap", "--size", "16x16", "-o", str(tmp_path / "a.png"))
    assert rc == 2 and sum("error" in line for line in err) == 1
    assert "No space left" in [line for line in err if "error" in line][0]
    assert os.listdir(tmp_path) == []


def test_cli_convert_disk_full_mid_faces_writes_nothing(tmp_path, capsys, monkeypatch):
    """convert --to cube writes six faces 'together': disk full while writing the 4th face
    leaves none of the six (and no temporaries)."""
    import OpenImageIO
    io.write_image(tmp_path / "eq.png", np.zeros((16, 32, 3), np.uint8))
    real = OpenImageIO.ImageOutput
    calls = {"n": 0}

    class Flaky:
        @staticmethod
        def create(path):
            calls["n"] += 1
            return _DiskFullOutput(path) if calls["n"] == 4 else real.create(path)
    monkeypatch.setattr(OpenImageIO, "ImageOutput", Flaky)
    rc, err = _cli(capsys, "convert", str(tmp_path / "eq.png"), str(tmp_path / "sky.png"), "--to", "cube")
    assert rc == 2 and calls["n"] == 4
    assert sorted(os.listdir(tmp_path)) == ["eq.png"]


def test_cli_convert_rename_failure_mid_faces_writes_nothing(tmp_path, capsys, monkeypatch):
    """convert's docstring: 'Nothing is written unless everything is'. Here the 3rd final
    rename fails (e.g. EACCES on that name): the two faces already renamed must be removed."""
    io.write_image(tmp_path / "eq.png", np.zeros((16, 32, 3), np.uint8))
    from softgl.envmap import convert
    real = os.replace
    finals = {"n": 0}

    def flaky(src, dst):
        if os.path.basename(str(src)).startswith(".softgl-") and "sky_" in os.path.basename(str(dst)):
            finals["n"] += 1
            if finals["n"] == 3:
                raise OSError(errno.EACCES, "Permission denied", str(dst))
        return real(src, dst)
    monkeypatch.setattr(convert.os, "replace", flaky)
    rc, err = _cli(capsys, "convert", str(tmp_path / "eq.png"), str(tmp_path / "sky.png"), "--to", "cube")
    assert rc == 2
    assert sorted(os.listdir(tmp_path)) == ["eq.png"]


def test_cli_subprocess_one_line_and_nonzero(tmp_path):
    """As a real process (the `softgl` entry point): exit 2 and exactly one stderr line."""
    exe = os.path.join(os.path.dirname(sys.executable), "softgl")
    r = subprocess.run([exe, "render", "nosuchscene", "-o", str(tmp_path / "a.png")],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1, r.stderr
    assert os.listdir(tmp_path) == []


def test_cli_info_runs(capsys):
    assert cli.main(["info"]) == 0
    assert "softgl" in capsys.readouterr().out
