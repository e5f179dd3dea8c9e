"""Helpers of the hard cases (docs/hard_cases.md): coded textures, the step-by-step refract
formula, clip-space triangles and coverage counts."""
from __future__ import annotations

import numpy as np

import softgl as sg

F32 = np.float32


def refract_formula(I, N, eta):
    """GLSL 4.60 §8.5 refract, evaluated step by step in float32 (the spec's expression order)."""
    I, N, eta = np.asarray(I, F32), np.asarray(N, F32), F32(eta)
    one = F32(1)
    with np.errstate(all="ignore"):
        d = (I * N).astype(F32)
        d = d[..., 0:1] + d[..., 1:2] + d[..., 2:3]
        k = one - eta * eta * (one - d * d)
        t = eta * I - (eta * d + np.sqrt(k)) * N
    return np.where(k < 0, F32(0), t).astype(F32), k


def face_coded_cube(size=4):
    """(6, S, S, 4): R = face index, G = column i, B = row j, A = 1 (a lookup names its texel)."""
    faces = np.zeros((6, size, size, 4), F32)
    faces[..., 0] = np.arange(6)[:, None, None]
    faces[..., 1] = np.arange(size)[None, None, :]
    faces[..., 2] = np.arange(size)[None, :, None]
    faces[..., 3] = 1
    return faces


def texel_coded_2d(w=4, h=4):
    """(h, w, 4): R = i / w, G = j / h, B = random-ish, A = (j * w + i) / (w h) (names the texel)."""
    j, i = np.indices((h, w))
    img = np.zeros((h, w, 4), F32)
    img[..., 0] = i / w
    img[..., 1] = j / h
    img[..., 2] = ((i * 7 + j * 3) % 5) / 5
    img[..., 3] = (j * w + i) / (w * h)
    return img


def level_coded(size=16, n=5):
    """Mip levels [(S >> d, S >> d, 4)] whose R channel is d / 8 (a lookup names its level)."""
    levels = []
    for d in range(n):
        s = max(1, size >> d)
        lv = np.zeros((s, s, 4), F32)
        lv[..., 0] = d / 8
        lv[..., 1] = np.indices((s, s))[1] / s
        lv[..., 3] = 1
        levels.append(lv)
    return levels


def passthrough(fs=None):
    """A Program forwarding a_pos to gl_Position and a_color to v_color (fs default: v_color)."""
    def vs(v, u):
        return {"gl_Position": v.a_pos, "v_color": v.a_color}
    return sg.Program(vertex=vs, fragment=fs or (lambda f, u: f.v_color))


def draw_clip(pos, width, height, indices=None, color=None, backend="numba", blend=None,
              depth_test=False, fb=None, depth_func="less"):
    """Draw clip-space positions (n, 4); returns the framebuffer. Colour default: (1, 1, 1, 1)."""
    pos = np.asarray(pos, F32)
    color = np.ones((len(pos), 4), F32) if color is None else np.asarray(color, F32)
    fb = fb or sg.Framebuffer(width, height)
    with sg.use_backend(backend):
        sg.draw(fb, passthrough(), {"a_pos": pos, "a_color": color}, indices=indices,
                depth_test=depth_test, blend=blend, depth_func=depth_func)
    return fb


def window_to_clip(xy, width, height, z=0.0, w=1.0):
    """Window coordinates (n, 2) in pixels -> clip (n, 4) with the given z and w."""
    xy = np.asarray(xy, np.float64)
    ndc = np.stack([xy[:, 0] / width * 2 - 1, xy[:, 1] / height * 2 - 1], 1)
    out = np.concatenate([ndc * w, np.full((len(xy), 1), z * w), np.full((len(xy), 1), w)], 1)
    return out.astype(F32)


def coverage_count(pos, width, height, indices=None, backend="numba"):
    """How many triangles cover each pixel (additive blend of 1s): (H, W) float32."""
    fb = draw_clip(pos, width, height, indices=indices, backend=backend, blend="additive")
    return fb.color[..., 0]
