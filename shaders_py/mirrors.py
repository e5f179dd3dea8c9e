"""Mirror balls in a room, ray-cast per pixel: the cube map's limits beside the exact answer.

Python twin of ``mirrors.glsl``. Every pixel's ray (from ``eye`` through the pixel,
``world_from_clip``) is intersected with up to three mirror balls (``centres``,
``radii``; a ball with ``hidden`` 1 is absent) and the room, the box ``|x|, |y|, |z| <=
room_half`` whose walls are analytic (:func:`wall_colour`). With ``torus`` 1 the
first slot is instead a mirror torus about ``centres[0]`` (axis +Y, radii
``torus_major``, ``torus_minor``), found by sphere tracing its distance function: a
concave object, which sees itself. Effects:

* ``room``: a ray that meets no ball shows the wall it reaches;
* ``mirror``: ball ``i`` reflects its own cube map ``cube0|1|2`` along R, the
  environment taken as infinitely far (the lecture's first limit);
* ``parallax``: with ``mirror``, the lookup is box-projected: R from the hit point
  meets the room's box, and the map (captured at the ball's centre) is read towards
  that wall point, which is exact for the walls seen from a convex ball;
* ``trace``: the reference, no map at all: the reflected ray is followed exactly, off
  other objects (and the torus off itself) up to ``max_bounces`` times, to the wall it
  reaches (black where it would meet yet another).

Each ball's map is looked up only at the fragments that see that ball.
"""
import numpy as np

import softgl as sg
from softgl.texture.masked import texture_where

EFFECTS = ("room", "mirror", "parallax", "trace")
BALLS = 3
NO_HIT = np.float32(1e30)
MARCH_STEPS = 96


def wall_hit(origin, d, u):
    """The point ``(k, 3)`` where ``origin + t d`` (inside the room) leaves it."""
    parallel = d == 0
    t = np.where(parallel, NO_HIT, (sg.sign(d) * u.room_half - origin) / np.where(parallel, 1.0, d))
    return origin + d * sg.min(sg.min(t[:, 0:1], t[:, 1:2]), t[:, 2:3])


def wall_colour(p, u):
    """Radiance ``(k, 3)`` of the wall at ``p``: one tint per wall, a checker of half-metre squares and a lamp above."""
    a = sg.abs(p) / u.room_half
    on_x = (a[:, 0:1] >= a[:, 1:2]) & (a[:, 0:1] >= a[:, 2:3])
    on_y = ~on_x & (a[:, 1:2] >= a[:, 2:3])
    positive = np.where(on_x, p[:, 0:1], np.where(on_y, p[:, 1:2], p[:, 2:3])) > 0
    tint = np.where(on_x, np.where(positive, np.float32([0.85, 0.30, 0.25]), np.float32([0.25, 0.55, 0.85])),
                    np.where(on_y, np.where(positive, np.float32([0.95, 0.95, 0.90]), np.float32([0.45, 0.42, 0.38])),
                             np.where(positive, np.float32([0.30, 0.75, 0.35]), np.float32([0.90, 0.75, 0.25]))))
    cells = sg.floor(2.0 * p)
    across = np.where(on_x, cells[:, 0:1], np.where(on_y, cells[:, 1:2], cells[:, 2:3]))   # the wall's own axis
    checker = sg.mod(cells[:, 0:1] + cells[:, 1:2] + cells[:, 2:3] - across, 2.0)
    lamp = (on_y & positive & (sg.length(p[:, 0:3:2]) < 0.6 * u.room_half)).astype(np.float32)
    return tint * (0.55 + 0.45 * checker) + lamp * np.float32([1.5, 1.4, 1.2])


def torus_distance(p, u):
    """Signed distance ``(k, 1)`` from ``p`` to the torus."""
    q = p - u.centres[0]
    ring = sg.length(sg.vec2(q[:, 0:1], q[:, 2:3])) - u.torus_major
    return sg.length(sg.vec2(ring, q[:, 1:2])) - u.torus_minor


def torus_normal(p, u):
    q = p - u.centres[0]
    around = u.torus_major * sg.normalize(sg.vec3(q[:, 0:1], np.zeros_like(q[:, :1]), q[:, 2:3]))
    return sg.normalize(q - around)


def torus_hit(origin, d, u):
    """The torus along ``origin + t d``, sphere-traced from t = 2e-3: ``(t (k, 1), index (k,))`` as :func:`object_hit`."""
    t = np.zeros_like(origin[:, :1]) + np.float32(2e-3)
    for _ in range(MARCH_STEPS):
        t = sg.min(t + torus_distance(origin + d * t, u), 20.0)
    hit = (sg.abs(torus_distance(origin + d * t, u)) < 1e-3) & (t < 20.0)
    return np.where(hit, t, NO_HIT), np.where(hit[:, 0], 0, -1)


def object_hit(origin, d, u):
    """Nearest object along ``origin + t d``: ``(t (k, 1), index (k,))``, t = NO_HIT and index -1 for none."""
    if u.torus > 0.5:
        if u.hidden[0] > 0.5:
            return np.zeros_like(origin[:, :1]) + NO_HIT, np.zeros_like(origin[:, 0], dtype=np.int64) - 1
        return torus_hit(origin, d, u)
    return ball_hit(origin, d, u)


def centre_of(index, u):
    """The centre ``(k, 3)`` of ball ``index`` (the first for -1)."""
    i = index[:, None]
    return np.where(i == 2, u.centres[2], np.where(i == 1, u.centres[1], u.centres[0]))


def object_normal(p, index, u):
    """The unit normal ``(k, 3)`` at ``p`` on object ``index``."""
    if u.torus > 0.5:
        return torus_normal(p, u)
    return sg.normalize(p - centre_of(index, u))


def ball_hit(origin, d, u):
    """Nearest ball along ``origin + t d``, t > 1e-4: ``(t (k, 1), index (k,))``, t = NO_HIT and index -1 for none."""
    best = np.zeros_like(origin[:, :1]) + NO_HIT
    index = np.zeros_like(origin[:, 0], dtype=np.int64) - 1
    for i in range(BALLS):
        if u.hidden[i] > 0.5:
            continue
        oc = origin - u.centres[i]
        b = sg.dot(oc, d)
        disc = b * b - (sg.dot(oc, oc) - u.radii[i] * u.radii[i])
        t = -b - sg.sqrt(sg.max(disc, 0.0))
        closer = (disc >= 0) & (t > 1e-4) & (t < best)
        best = np.where(closer, t, best)
        index = np.where(closer[:, 0], i, index)
    return best, index


def make_fragment(effects):
    """The fragment shader for a set of ``EFFECTS``."""
    effects = frozenset(effects)

    def fragment(f, u):
        d = sg.normalize(f.v_dir)
        origin = np.zeros_like(d) + u.eye
        t, index = object_hit(origin, d, u)
        on_ball = index >= 0
        colour = np.zeros_like(d)
        if "room" in effects:
            colour = np.where(on_ball[:, None], colour, wall_colour(wall_hit(origin, d, u), u))
        p = origin + d * np.where(on_ball[:, None], t, 0.0)
        r = sg.reflect(d, object_normal(p, index, u))
        if "trace" in effects:
            live = on_ball
            for _ in range(int(u.max_bounces)):
                t2, index2 = object_hit(p, r, u)
                bounced = live & (index2 >= 0)
                p = np.where(bounced[:, None], p + r * t2, p)
                r = np.where(bounced[:, None], sg.reflect(r, object_normal(p, index2, u)), r)
                live = bounced
            _, last = object_hit(p, r, u)
            colour = np.where(on_ball[:, None], wall_colour(wall_hit(p, r, u), u), colour)
            colour = np.where((live & (last >= 0))[:, None], np.float32(0.0), colour)   # bounces left unfollowed
        elif "mirror" in effects:
            lookup = wall_hit(p, r, u) - centre_of(index, u) if "parallax" in effects else r
            for i, cube in enumerate((u.cube0, u.cube1, u.cube2)):
                mine = index == i
                if u.hidden[i] < 0.5:
                    colour = np.where(mine[:, None], texture_where(cube, lookup, mine)[:, :3], colour)
        return sg.vec4(colour, 1.0)

    return fragment
