"""A perfect mirror ball seen from infinity (an orthographic camera looking down -Z).

Python twin of ``mirrorball.glsl``. The ball fills the square view; a pixel at
``(a, b) = 2 gl_FragCoord.xy / size - 1`` with ``a^2 + b^2 <= 1`` meets it where the
normal is ``n = (a, b, sqrt(1 - a^2 - b^2))``, and the eye ray (0, 0, -1) reflects to
``reflect((0, 0, -1), n)`` (GLSL 4.60 §8.5), which looks up the environment. That is
the sphere map's direction at (s, t) = (x, y) / size (:mod:`softgl.envmap.spheremap`).
Pixels off the ball are black and look nothing up.
"""
import numpy as np

import softgl as sg
from softgl.texture.masked import texture_where

EFFECTS = ("reflect",)
EYE_RAY = np.float32([0.0, 0.0, -1.0])


def vertex(v, u):
    return {"gl_Position": sg.vec4(v.a_ndc, 0.0, 1.0)}


def make_fragment(effects):
    """The ball's fragment shader: the reflected environment with ``reflect``, black without."""
    effects = frozenset(effects)

    def fragment(f, u):
        ab = 2.0 * f.gl_FragCoord[:, :2] / u.size - 1.0
        q = sg.dot(ab, ab)
        on_ball = q[:, 0] <= 1.0
        n = sg.vec3(ab, sg.sqrt(sg.max(1.0 - q, 0.0)))
        colour = np.zeros_like(n)
        if "reflect" in effects:
            r = sg.reflect(np.zeros_like(n) + EYE_RAY, n)
            colour = texture_where(u.environment, r, on_ball)[:, :3]
        return sg.vec4(colour, 1.0)

    return fragment
