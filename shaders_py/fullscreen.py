"""The vertex stage of the ray-cast scenes: one full-screen triangle, a ray per pixel.

``v_dir`` is the world direction from ``eye`` through each corner of the triangle (the
far-plane point ``world_from_clip`` gives), so each fragment gets its own ray. The GLSL
twins write the same stage in their own file (GLSL has no include).
"""
import softgl as sg


def vertex(v, u):
    """A full-screen triangle at depth 0; ``v_dir`` is the world direction through each corner."""
    world = sg.vec4(v.a_ndc, 1.0, 1.0) @ u.world_from_clip.T
    return {"gl_Position": sg.vec4(v.a_ndc, 0.0, 1.0), "v_dir": world[:, :3] / world[:, 3:4] - u.eye}
