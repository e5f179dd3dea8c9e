"""The smallest softgl program: one perspective-correct textured triangle, as in GL.

    python examples/draw_a_textured_triangle.py
"""
import numpy as np

import softgl as sg
from softgl.io import write_image

# A checkerboard texture with mipmaps, sampled trilinearly.
checker = ((np.indices((64, 64)) // 8).sum(0) % 2).astype(np.float32)[..., None]   # 8x8-texel squares
sampler = sg.sampler2D(sg.Texture2D(checker, mipmaps=True),
                       sg.Sampler(min_filter=sg.LINEAR_MIPMAP_LINEAR, max_anisotropy=8))

# Clip-space positions with w != 1: the far vertex recedes, and the uv stay perspective-correct.
positions = np.float32([[-1.0, -1.0, 0.0, 1.0], [1.0, -1.0, 0.0, 1.0], [0.0, 3.0, 2.9, 3.0]])
uvs = np.float32([[0, 0], [2, 0], [1, 6]])


def vertex(v, u):
    return {"gl_Position": v.a_position, "v_uv": v.a_uv}


def fragment(f, u):
    return sg.vec4(sg.texture(u.checker, f.v_uv)[:, :1] * np.float32([1.0, 0.8, 0.5]), 1.0)


fb = sg.Framebuffer(320, 240)
fb.clear(color=(0.1, 0.1, 0.2, 1.0))
sg.draw(fb, sg.Program(vertex=vertex, fragment=fragment),
        attributes={"a_position": positions, "a_uv": uvs}, uniforms={"checker": sampler})
write_image("triangle.png", fb.color)
print(f"triangle.png: {sampler.lookups} lookups")
