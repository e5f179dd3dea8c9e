import numpy as np

import softgl as sg

TRI_POS = np.float32([[-0.9, -0.95], [0.95, -0.7], [0.05, 0.92], [-0.8, 0.9]])
TRIS = np.array([[0, 1, 2], [0, 2, 3]])


def draw_both(vs, fs, attributes, uniforms, size=(40, 32), indices=TRIS, **kw):
    """Images (eager, compiled) of one draw, and the compiled program."""
    out = []
    for mode in (False, True):
        fb = sg.Framebuffer(*size)
        fb.clear(color=(0.1, 0.2, 0.3, 1.0))
        prog = sg.Program(vs, fs, compile=mode, **kw)
        sg.draw(fb, prog, attributes=attributes, indices=indices, uniforms=uniforms)
        out.append((fb.color.copy(), fb.depth.copy()))
    return out[0], out[1], prog
