"""The cube map's limits, each measured against the exact answer (softgl render room).

    python examples/cube_map_limits.py

1. The environment is assumed infinitely far: a mirror ball in a room, its map read
   along R (room_far.png) and box-projected (room_local.png), beside the traced
   reference (room_reference.png); PSNR on the ball's pixels.
2. No reflections between objects: three balls, each with a dynamic cube map re-rendered
   from the others' maps, bounce by bounce (balls_bounce_N.png); the change per bounce
   and the PSNR against the traced inter-reflections (balls_reference.png), on the
   pixels where one ball is seen in another.
3. No self-reflection: a mirror torus, its cube map (torus_mapped.png) beside the
   traced reference (torus_reference.png) and their difference (torus_error.png); PSNR
   where the torus sees itself and elsewhere on it.
4. One map per object: the seconds and bytes of 1, 2 and 3 dynamic maps.
"""
import time

import numpy as np

from softgl.io import write_image
from softgl.scene import room_scene
from softgl.testing.llvmpipe_frame import psnr

SIZE = dict(width=320, height=240, samples=4)


def render(name=None, **options):
    scene = room_scene.RoomScene(**{**SIZE, **options})
    color = room_scene.render(scene)
    if name:
        write_image(name, color)
    return scene, color


print("1. infinitely far vs local (box-projected) cube map, against the traced room:")
_, walls = render(effects=("room",))
ball = walls[..., :3].max(axis=-1) < 0.05
_, reference = render("room_reference.png", effects=("room", "trace"))
for name, effects in (("room_far.png", ("room", "mirror")), ("room_local.png", ("room", "mirror", "parallax"))):
    _, color = render(name, effects=effects)
    write_image(name.replace(".png", "_error.png"), np.clip(4 * np.abs(color - reference), 0, 1)[..., :3])
    print(f"   {name:16s} PSNR on the ball {psnr(color[ball], reference[ball]):5.1f} dB, "
          f"whole image {psnr(color, reference):5.1f} dB")

print("2. three balls, dynamic cube maps iterated, against the traced inter-reflections:")
_, reference = render("balls_reference.png", balls=3, effects=("room", "trace"))
_, first_only = render(balls=3, effects=("room", "trace"), max_bounces=0)   # black where a reflection meets a ball
_, walls = render(balls=3, effects=("room",))
inter = (walls[..., :3].max(axis=-1) < 0.05) & (first_only[..., :3].max(axis=-1) < 0.02)
print(f"   ({inter.sum()} pixels see one ball in another)")
previous = None
for bounces in range(1, 6):
    _, color = render(f"balls_bounce_{bounces}.png", balls=3, bounces=bounces)
    change = "" if previous is None else f", change from bounce {bounces - 1}: {np.abs(color - previous).mean():.5f}"
    print(f"   bounce {bounces}: PSNR where balls see balls {psnr(color[inter], reference[inter]):5.1f} dB, "
          f"whole image {psnr(color, reference):5.1f} dB{change}")
    previous = color

print("3. a torus: its cube map cannot hold the torus itself")
view = dict(torus=True, eye=(0.1, -0.9, 1.0), target=(0.1, -1.75, -0.4), samples=2)
_, walls = render(effects=("room",), **view)
_, first_only = render(effects=("room", "trace"), max_bounces=0, **view)
torus = walls[..., :3].max(axis=-1) < 0.05
sees_itself = torus & (first_only[..., :3].max(axis=-1) < 0.02)
_, reference = render("torus_reference.png", effects=("room", "trace"), **view)
_, mapped = render("torus_mapped.png", effects=("room", "mirror", "parallax"), **view)
write_image("torus_error.png", np.clip(4 * np.abs(mapped - reference), 0, 1)[..., :3])
print(f"   {sees_itself.sum()} of {torus.sum()} torus pixels see the torus: PSNR there "
      f"{psnr(mapped[sees_itself], reference[sees_itself]):5.1f} dB, elsewhere on it "
      f"{psnr(mapped[torus & ~sees_itself], reference[torus & ~sees_itself]):5.1f} dB")

print("4. one map per object (cube face 128, RGBA float32 with mipmaps), one round:")
for balls in (1, 2, 3):
    started = time.perf_counter()
    scene, _ = render(balls=balls, samples=1)
    rounds = scene.stats["maps"]
    print(f"   {balls} ball(s): maps {rounds[0]['seconds']:.2f} s, {rounds[0]['bytes'] / 2**20:.2f} MiB; "
          f"frame {time.perf_counter() - started:.2f} s")
