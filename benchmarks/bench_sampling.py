"""Sampler throughput: softgl (numba) vs Mesa llvmpipe, same machine, same run.

    python benchmarks/bench_sampling.py [--quick]

Textures: a 1024x1024 RGBA8 2D texture with its mip chain, and a cube map of six 512x512
RGBA8 faces with theirs. Each mode does 512 x 512 x 16 = 4M lookups. llvmpipe renders a
512x512 quad whose fragment shader fetches one base coordinate p per fragment from a float
texture and then does 16 lookups at p + k * step (k = 0..15) in a loop, so llvmpipe's
per-fragment cost (rasterization, the fetch, the write) is spread over 16 lookups, as a
sampling-heavy shader spreads it. softgl does the same 4M lookups in one eager call, on the
same coordinates in the same order (fragment by fragment, k inner).

Orders: ``coherent`` (p at the fragment centre, step a tenth of a texel: neighbouring
lookups read neighbouring texels) and ``random`` (p uniform in the texture, step a large
irrational fraction of it: every lookup lands somewhere else). Cube lookups use directions
(2p - 1, 1) rotated per k, so both orders also cross faces.

Prints Msamples/s, the ratio softgl / llvmpipe (> 1: softgl is faster), the load average
(the machine is shared), and numba's first-call compile time separately from the
cached-load time, with an empty cache in a fresh process.
"""
from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time

import numpy as np

SIDE = 512          # fragments per side
K = 16              # lookups per fragment
TEX = 1024          # 2D texture side (the cube's faces are TEX // 2)
MODES = [("NEAREST", dict(min_filter="nearest", mag_filter="nearest"), "lod"),
         ("LINEAR", dict(min_filter="linear"), "lod"),
         ("LINEAR_MIPMAP_LINEAR", dict(min_filter="linear_mipmap_linear"), "grad"),
         ("aniso 16x", dict(min_filter="linear_mipmap_linear", max_anisotropy=16), "grad")]
CUBE_MODES = [("cube NEAREST", dict(min_filter="nearest", mag_filter="nearest"), "lod"),
              ("cube LINEAR", dict(min_filter="linear"), "lod"),
              ("cube LINEAR_MIPMAP_LINEAR", dict(min_filter="linear_mipmap_linear"), "grad")]
#: textureGrad's derivatives: lambda about 1.3 on the 2D texture, 1:4 anisotropy
DX, DY = 2.5 / TEX, 0.625 / TEX


def _steps(order):
    return np.float32(0.1 / TEX) if order == "coherent" else np.float32(0.6180339887), \
        np.float32(0.0) if order == "coherent" else np.float32(0.4142135623)


def base_coords(order, rng):
    """(SIDE * SIDE, 4) float32 p per fragment, row-major from the bottom row."""
    if order == "coherent":
        y, x = np.mgrid[0:SIDE, 0:SIDE]
        st = np.stack([(x + 0.5) / SIDE, (y + 0.5) / SIDE], -1).reshape(-1, 2).astype(np.float32)
    else:
        st = rng.random((SIDE * SIDE, 2), np.float32)
    p = np.zeros((SIDE * SIDE, 4), np.float32)
    p[:, :2] = st
    return p


def lookup_coords(p, order, cube):
    """The (SIDE * SIDE * K, 2 | 3) coordinates the shader loop computes, k inner (float32)."""
    sx, sy = _steps(order)
    k = np.arange(K, dtype=np.float32)[None, :]
    s = p[:, :1] + k * sx
    t = p[:, 1:2] + k * sy
    if not cube:
        return np.stack([s, t], -1).reshape(-1, 2)
    one = np.float32(1)
    x, y = s * np.float32(2) - one, t * np.float32(2) - one
    z = np.cos(k * np.float32(0.4)).astype(np.float32) + np.zeros_like(x)
    return np.stack([x, y, z], -1).reshape(-1, 3)


def _best(fn, repeat):
    best = np.inf
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def softgl_seconds(sg, tex, spec, kind, P, repeat):
    smp = sg.Sampler(**spec)
    s = (sg.samplerCube if isinstance(tex, sg.TextureCube) else sg.sampler2D)(tex, smp)
    if kind == "lod":
        fn = (lambda: sg.textureLod(s, P, 0.0))
    else:
        dim = P.shape[1]
        dx = np.zeros(dim, np.float32)
        dy = np.zeros(dim, np.float32)
        dx[0], dy[1] = DX, DY
        fn = (lambda: sg.textureGrad(s, P, dx, dy))
    fn()                       # compile / load the kernel outside the timing
    return _best(fn, repeat)


_FS = """#version 330
uniform sampler2D coords; uniform {kind} tex; uniform vec2 step; out vec4 c;
void main() {{
    vec4 p = texelFetch(coords, ivec2(gl_FragCoord.xy), 0);
    vec4 acc = vec4(0.0);
    for (int k = 0; k < {K}; k++) {{
        vec2 q = p.xy + float(k) * step;
        {lookup}
    }}
    c = acc;
}}
"""
_LOOKUPS = {
    ("2d", "lod"): "acc += textureLod(tex, q, 0.0);",
    ("2d", "grad"): f"acc += textureGrad(tex, q, vec2({DX!r}, 0.0), vec2(0.0, {DY!r}));",
    ("cube", "lod"): "acc += textureLod(tex, vec3(q * 2.0 - 1.0, cos(float(k) * 0.4)), 0.0);",
    ("cube", "grad"): (f"acc += textureGrad(tex, vec3(q * 2.0 - 1.0, cos(float(k) * 0.4)), "
                       f"vec3({DX!r}, 0.0, 0.0), vec3(0.0, {DY!r}, 0.0));"),
}
_VS = "#version 330\nin vec2 v; void main() { gl_Position = vec4(v, 0, 1); }\n"


def llvmpipe_seconds(ctx, img, faces, spec, kind, cube, p, order, repeat):
    import moderngl
    target = "cube" if cube else "2d"
    prog = ctx.program(vertex_shader=_VS, fragment_shader=_FS.format(
        kind="samplerCube" if cube else "sampler2D", K=K, lookup=_LOOKUPS[target, kind]))
    ctex = ctx.texture((SIDE, SIDE), 4, p.tobytes(), dtype="f4")
    ctex.filter = (moderngl.NEAREST, moderngl.NEAREST)
    if cube:
        tex = ctx.texture_cube((TEX // 2, TEX // 2), 4, faces.tobytes())
    else:
        tex = ctx.texture((TEX, TEX), 4, img.tobytes())
    tex.build_mipmaps()
    filt = {"nearest": moderngl.NEAREST, "linear": moderngl.LINEAR,
            "linear_mipmap_linear": moderngl.LINEAR_MIPMAP_LINEAR}
    tex.filter = (filt[spec["min_filter"]], filt[spec.get("mag_filter", "linear")])
    tex.anisotropy = spec.get("max_anisotropy", 1.0)
    fbo = ctx.framebuffer([ctx.renderbuffer((SIDE, SIDE), 4, dtype="f4")])
    quad = ctx.buffer(np.array([-1, -1, 1, -1, -1, 1, 1, 1], np.float32).tobytes())
    vao = ctx.vertex_array(prog, [(quad, "2f", "v")])
    prog["coords"] = 0
    prog["tex"] = 1
    prog["step"] = tuple(float(v) for v in _steps(order))
    ctex.use(0)
    tex.use(1)
    fbo.use()

    def draw():
        vao.render(moderngl.TRIANGLE_STRIP)
        ctx.finish()
    draw()
    t = _best(draw, repeat)
    for o in (vao, quad, fbo, tex, ctex, prog):
        o.release()
    return t


def compile_times():
    """Seconds for a fresh process's first lookup of each kind: empty cache (compile), then cached."""
    code = ("import time, numpy as np, softgl as sg; t=time.perf_counter();"
            "s=sg.sampler2D(sg.Texture2D(np.zeros((2,2,4),np.uint8)), sg.Sampler(min_filter='linear'));"
            "sg.textureLod(s, np.zeros((4,2),np.float32), 0.0); print(time.perf_counter()-t)")
    with tempfile.TemporaryDirectory() as cache:
        env = dict(os.environ, NUMBA_CACHE_DIR=cache, SOFTGL_CACHE=cache)
        runs = [float(subprocess.run([sys.executable, "-c", code], env=env, capture_output=True,
                                     text=True, check=True).stdout.split()[-1]) for _ in range(2)]
    return runs


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--quick", action="store_true", help="one timing per mode instead of the best of 3")
    ap.add_argument("--only", default="", help="run only modes whose name contains this text")
    args = ap.parse_args(argv)
    repeat = 1 if args.quick else 3
    import softgl as sg
    rng = np.random.default_rng(0)
    img = rng.integers(0, 256, (TEX, TEX, 4), np.uint8)
    faces = rng.integers(0, 256, (6, TEX // 2, TEX // 2, 4), np.uint8)
    tex = sg.Texture2D(img, mipmaps=True)
    cube = sg.TextureCube(faces, mipmaps=True)
    try:
        from softgl.testing.llvmpipe import context
        ctx = context()
    except Exception as exc:  # noqa: BLE001  no EGL: softgl numbers only
        print(f"llvmpipe unavailable: {exc}")
        ctx = None
    n = SIDE * SIDE * K
    print(f"softgl from {os.path.dirname(sg.__file__)}; {n / 1e6:.1f}M lookups per row; "
          f"load average before {os.getloadavg()[0]:.2f}")
    print(f"{'mode':26s} {'order':9s} {'softgl Ms/s':>12s} {'llvmpipe Ms/s':>14s} {'ratio':>7s}")
    for name, spec, kind in [(m, s, k) for m, s, k in MODES + CUBE_MODES if args.only in m]:
        is_cube = name.startswith("cube")
        for order in ("coherent", "random"):
            p = base_coords(order, rng)
            P = lookup_coords(p, order, is_cube)
            ours = n / softgl_seconds(sg, cube if is_cube else tex, spec, kind, P, repeat) / 1e6
            theirs = (n / llvmpipe_seconds(ctx, img, faces, spec, kind, is_cube, p, order, repeat) / 1e6
                      if ctx else float("nan"))
            print(f"{name:26s} {order:9s} {ours:12.1f} {theirs:14.1f} {ours / theirs:7.2f}", flush=True)
    print(f"load average after {os.getloadavg()[0]:.2f}")
    cold, warm = compile_times()
    print(f"numba first lookup in a fresh process: {cold:.1f} s with an empty cache (compile), "
          f"{warm:.2f} s cached")


if __name__ == "__main__":
    main()
