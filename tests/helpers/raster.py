"""Helpers for the rasterizer tests: draw clip-space triangles with attributes in one call."""
import numpy as np

import softgl as sg


def passthrough(flat=(), discard=False, fs=None, compile="auto"):
    """Program whose vs forwards a_pos and every other attribute a_X as varying v_X and
    whose fs (default) returns v_color. ``compile=False`` for a shader that records the
    arrays it is given (a compiled shader is traced once, with symbolic arrays)."""
    def vs(v, u):
        out = {"gl_Position": v.a_pos}
        out.update({"v_" + k[2:]: a for k, a in vars(v).items() if k.startswith("a_") and k != "a_pos"})
        return out
    return sg.Program(vertex=vs, fragment=fs or (lambda f, u: f.v_color), flat=flat,
                      discard=discard, compile=compile)


def render(pos, width, height, backend="numba", indices=None, program=None, clear=None,
           **options):
    """Draw clip positions ``pos`` (n, 4) with attributes from options' ``attrs``; return fb."""
    attrs = {"a_pos": np.asarray(pos, np.float32)}
    attrs.update(options.pop("attrs", {}))
    if "a_color" not in attrs:
        attrs["a_color"] = np.ones((len(pos), 4), np.float32)
    fb = sg.Framebuffer(width, height)
    if clear is not None:
        fb.clear(*clear)
    with sg.use_backend(backend):
        sg.draw(fb, program or passthrough(), attrs, indices=indices, **options)
    return fb


def jittered_grid(rng, nx, ny, lo=-1.3, hi=1.3, jitter=0.2, w_range=(1.0, 1.0), snap=None):
    """A mesh of 2 (nx - 1)(ny - 1) triangles sharing edges, CCW, covering [lo, hi]^2 in NDC.

    ``snap=(W, H)`` moves the inner vertices onto the half-pixel lattice of a W x H target
    (pixel centres and corners: fill-rule ties). Returns clip positions (n, 4) float32
    (each vertex scaled by a random w) and (m, 3) indices.
    """
    gx, gy = np.meshgrid(np.linspace(lo, hi, nx), np.linspace(lo, hi, ny))
    step = (hi - lo) / (nx - 1)
    p = np.stack([gx, gy], -1).reshape(-1, 2)
    inner = ((p > lo) & (p < hi)).all(axis=1)
    p[inner] += rng.uniform(-jitter, jitter, (inner.sum(), 2)) * step
    if snap is not None:
        half = 2 / (2 * np.asarray(snap))                 # half a pixel in NDC
        p[inner] = np.round((p[inner] + 1) / half) * half - 1
    w = rng.uniform(*w_range, len(p))
    pos = np.concatenate([p * w[:, None], rng.uniform(-0.5, 0.5, (len(p), 1)) * w[:, None],
                          w[:, None]], 1)
    i, j = np.meshgrid(np.arange(ny - 1), np.arange(nx - 1), indexing="ij")
    a = (i * nx + j).reshape(-1)
    b, c, d = a + 1, a + nx, a + nx + 1
    flip = rng.random(len(a)) < 0.5
    t1 = np.where(flip[:, None], np.stack([a, b, d], 1), np.stack([a, b, c], 1))
    t2 = np.where(flip[:, None], np.stack([a, d, c], 1), np.stack([b, d, c], 1))
    return pos.astype(np.float32), np.concatenate([t1, t2])


def assert_same_bits(a, b):
    """float32 arrays equal bit for bit (so -0.0 differs from +0.0), NaN wherever the other is NaN."""
    a, b = np.ascontiguousarray(a, np.float32), np.ascontiguousarray(b, np.float32)
    assert a.shape == b.shape, (a.shape, b.shape)
    nan = np.isnan(a)
    np.testing.assert_array_equal(nan, np.isnan(b))
    np.testing.assert_array_equal(np.where(nan, 0, a.view(np.uint32)), np.where(nan, 0, b.view(np.uint32)))
