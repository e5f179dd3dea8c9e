"""Lookup throughput of the further texture targets: softgl vs Mesa llvmpipe, same run.

512x512 = 262144 lookups per case at random coordinates. llvmpipe draws a 512x512 quad
whose fragment shader reads its coordinate from a float texture and does the same
lookup (draws timed with ctx.finish(), the program built once); softgl calls the eager
function on the same coordinates. The two run interleaved, best of 3 each. Prints
Msamples/s and the ratio softgl / llvmpipe. The new targets sample in numpy, except
arrays and integer textures, which reuse the numba 2D path per layer / index texture.
"""
from __future__ import annotations

import time

import numpy as np

SIDE = 512


def _seconds(fn):
    t0 = time.perf_counter()
    fn()
    return time.perf_counter() - t0


def _cases(sg, rng):
    n = SIDE * SIDE
    p = rng.random((n, 4), np.float32)
    volume = sg.Texture3D(rng.random((64, 64, 64, 4)).astype(np.float32), mipmaps=True)
    layers = sg.Texture2DArray(rng.random((8, 256, 256, 4)).astype(np.float32), mipmaps=True)
    depth = sg.Texture2D(rng.random((256, 256, 1)).astype(np.float32), mipmaps=True)
    colour = sg.Texture2D(rng.random((256, 256, 4)).astype(np.float32))
    ints = rng.integers(-1000, 1000, (256, 256, 4)).astype(np.int32)
    trilinear = sg.Sampler(min_filter="linear_mipmap_linear")
    linear = sg.Sampler(min_filter="linear")
    nearest = sg.Sampler(min_filter="nearest", mag_filter="nearest")
    s3, sa = sg.sampler3D(volume, trilinear), sg.sampler2DArray(layers, trilinear)
    sd, sc = sg.sampler2DShadow(depth, linear), sg.sampler2D(colour, linear)
    si = sg.isampler2D(sg.IntegerTexture(ints), nearest)
    q = p.copy()
    q[:, 2] *= 8
    from softgl.testing import llvmpipe_texture as O
    return p, [
        ("sampler3D trilinear", "sampler3D", "textureLod(tex, p.xyz, p.w * 4.0)",
         lambda: sg.textureLod(s3, p[:, :3], p[:, 3:] * 4),
         (O.GL_TEXTURE_3D, [volume.level(d) for d in range(volume.n_levels)], "f", None), trilinear, p),
        ("sampler2DArray trilinear", "sampler2DArray", "textureLod(tex, p.xyz, p.w * 4.0)",
         lambda: sg.textureLod(sa, q[:, :3], q[:, 3:] * 4),
         (O.GL_TEXTURE_2D_ARRAY, [np.stack([t.level(d) for t in layers.layers]) for d in range(layers.n_levels)],
          "f", None), trilinear, q),
        ("sampler2DShadow linear", "sampler2DShadow", "vec4(texture(tex, p.xyz))",
         lambda: sg.texture_shadow(sd, p[:, :3]),
         (O.GL_TEXTURE_2D, [depth.level(0)[..., :1]], "depth", 0x0203), linear, p),
        ("textureGather", "sampler2D", "textureGather(tex, p.xy, 1)",
         lambda: sg.textureGather(sc, p[:, :2], 1),
         (O.GL_TEXTURE_2D, [colour.level(0)], "f", None), linear, p),
        ("isampler2D nearest", "isampler2D", "vec4(texture(tex, p.xy))",
         lambda: sg.texture(si, p[:, :2]),
         (O.GL_TEXTURE_2D, [ints], "i", None), nearest, p),
    ]


def _llvmpipe(ctx, kind, expr, texture, smp, coords):
    """A function that draws the lookup quad once (and finishes), built once."""
    import moderngl

    import softgl as sg
    from softgl.testing import llvmpipe_texture as O
    from softgl.testing.llvmpipe import apply_sampler_state

    fs = (f"#version 450\nuniform sampler2D coords;\nuniform {kind} tex;\nout vec4 color;\n"
          f"void main() {{ vec4 p = texelFetch(coords, ivec2(gl_FragCoord.xy), 0); color = {expr}; }}")
    prog = ctx.program(vertex_shader=O._QUAD_VS, fragment_shader=fs)
    fbo = ctx.framebuffer(color_attachments=[ctx.texture((SIDE, SIDE), 4, dtype="f4")])
    vao = ctx.vertex_array(prog, [(ctx.buffer(O.QUAD.tobytes()), "4f", "a_pos")])
    data = O.RawTexture(O.GL_TEXTURE_2D, [coords.reshape(SIDE, SIDE, 4)])
    tex = O.RawTexture(*texture)
    nearest = sg.Sampler(min_filter="nearest", mag_filter="nearest")

    def draw():
        data.use(0)
        apply_sampler_state(O.GL_TEXTURE_2D, nearest)
        tex.use(1)
        apply_sampler_state(tex.target, smp)
        O._raw()["uniform1i"](prog.glo, prog["coords"].location, 0)
        O._raw()["uniform1i"](prog.glo, prog["tex"].location, 1)
        fbo.use()
        ctx.viewport = (0, 0, SIDE, SIDE)
        vao.render(moderngl.TRIANGLE_STRIP)
        ctx.finish()
    return draw


def main():
    import os

    import softgl as sg
    from softgl.testing import llvmpipe

    ok, renderer = llvmpipe.available()
    if not ok:
        raise SystemExit(f"llvmpipe unavailable: {renderer}")
    ctx = llvmpipe.context()
    _, cases = _cases(sg, np.random.default_rng(0))
    print(f"{SIDE * SIDE} lookups per case; load average {os.getloadavg()[0]:.2f}; {renderer}")
    for name, kind, expr, ours, texture, smp, coords in cases:
        theirs = _llvmpipe(ctx, kind, expr, texture, smp, coords)
        t0 = time.perf_counter()
        ours()                                  # first call: numba compile or cache load
        first = time.perf_counter() - t0
        theirs()
        t_ours, t_theirs = [], []
        for _ in range(3):                      # interleaved: the machine is shared
            t_ours.append(_seconds(ours))
            t_theirs.append(_seconds(theirs))
        a, b = min(t_ours), min(t_theirs)
        rate = SIDE * SIDE / 1e6
        print(f"{name:26s} softgl {rate / a:7.2f} Ms/s  llvmpipe {rate / b:7.2f} Ms/s  "
              f"ratio {b / a:6.3f}  (first softgl call {first:.2f} s)")


if __name__ == "__main__":
    main()
