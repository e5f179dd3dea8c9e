"""The cube map's limits in the room scene, each against the exact (traced) reference."""
import numpy as np
import pytest

from softgl.scene import room_scene
from softgl.scene.frame import render_frame, with_glsl_shaders
from softgl.testing.llvmpipe_frame import psnr


def _render(**options):
    scene = room_scene.RoomScene(**{"width": 80, "height": 60, "cube_size": 32, **options})
    return scene, room_scene.render(scene)


def test_a_local_cube_map_beats_the_infinitely_far_one():
    """On the ball's pixels, 4x4 rays each (the traced reference aliases otherwise): about 18 dB against 34."""
    _, walls = _render(effects=("room",), samples=4)
    ball = walls[..., :3].max(axis=-1) < 0.05                    # the balls are black without mirror or trace
    _, reference = _render(effects=("room", "trace"), samples=4)
    _, far = _render(effects=("room", "mirror"), samples=4)
    _, local = _render(effects=("room", "mirror", "parallax"), samples=4)
    assert psnr(local[ball], reference[ball]) > psnr(far[ball], reference[ball]) + 10.0


def test_inter_reflections_converge_bounce_by_bounce():
    _, reference = _render(balls=3, effects=("room", "trace"), samples=2)
    _, first_only = _render(balls=3, effects=("room", "trace"), max_bounces=0, samples=2)
    _, walls = _render(balls=3, effects=("room",), samples=2)
    inter = (walls[..., :3].max(axis=-1) < 0.05) & (first_only[..., :3].max(axis=-1) < 0.02)
    assert inter.sum() > 20                                              # one ball seen in another
    images = [_render(balls=3, bounces=b, samples=2)[1] for b in (1, 2, 3, 4)]
    changes = [np.abs(b - a).mean() for a, b in zip(images, images[1:])]
    assert changes[0] > changes[1] > changes[2]
    assert psnr(images[-1][inter], reference[inter]) > psnr(images[0][inter], reference[inter])


def test_the_torus_map_misses_its_own_reflection():
    view = dict(torus=True, samples=2, eye=(0.1, -0.9, 1.0), target=(0.1, -1.75, -0.4))
    _, walls = _render(effects=("room",), **view)
    _, first_only = _render(effects=("room", "trace"), max_bounces=0, **view)   # black where it sees itself
    torus = walls[..., :3].max(axis=-1) < 0.05
    sees_itself = torus & (first_only[..., :3].max(axis=-1) < 0.02)
    assert sees_itself.sum() > 20
    _, reference = _render(effects=("room", "trace"), **view)
    scene, mapped = _render(effects=("room", "mirror", "parallax"), **view)
    assert scene.stats["maps"][0]["maps"] == 1
    elsewhere = torus & ~sees_itself
    assert psnr(mapped[sees_itself], reference[sees_itself]) < psnr(mapped[elsewhere], reference[elsewhere]) - 8.0


def test_only_the_effects_called_for_run():
    traced, _ = _render(balls=3, effects=("room", "trace"))
    assert sum(traced.stats["lookups"].values()) == 0 and "maps" not in traced.stats
    mirrored, _ = _render(balls=2, bounces=2)
    assert mirrored.stats["lookups"]["cube2"] == 0                       # no third ball, no third map
    assert 0 < mirrored.stats["lookups"]["cube0"] and 0 < mirrored.stats["lookups"]["cube1"]
    rounds = mirrored.stats["maps"]
    assert len(rounds) == 2 and all(r["maps"] == 2 for r in rounds)
    # one map per ball: six faces stored RGBA float32, with mipmaps (4/3 of the base level)
    assert rounds[0]["bytes"] == pytest.approx(2 * 6 * 32 * 32 * 4 * 4 * 4 / 3, rel=0.01)


def test_bad_options_are_named():
    for options, message in [({"balls": 4}, "balls: expected 1, 2 or 3"), ({"bounces": 0}, "bounces, max_bounces"),
                             ({"effects": ("room", "parallax")}, "parallax needs mirror"),
                             ({"effects": ("mirror", "trace")}, "mirror and trace exclude"),
                             ({"eye": (0.0, 0.0, 3.0)}, "eye: expected a point inside the room"),
                             ({"samples": 0}, "samples: expected a positive integer")]:
        with pytest.raises(ValueError, match=message):
            room_scene.RoomScene(**options).validate()


@pytest.mark.parametrize("torus", [False, True], ids=["balls", "torus"])
@pytest.mark.parametrize("effects, min_psnr", [(("room", "trace"), 100.0), (("room", "mirror", "parallax"), 40.0)])
def test_the_glsl_twin_renders_the_python_image(effects, min_psnr, torus):
    frame = room_scene.build_frame(room_scene.RoomScene(width=48, height=36, balls=3, torus=torus, cube_size=16,
                                                        effects=effects))
    assert psnr(render_frame(frame), render_frame(with_glsl_shaders(frame, compile=False))) >= min_psnr


def test_the_traced_room_on_softgl_matches_llvmpipe(gl):
    from softgl.testing.llvmpipe_frame import LlvmpipeFrame

    frame = room_scene.build_frame(room_scene.RoomScene(width=64, height=48, balls=3, effects=("room", "trace")))
    assert psnr(LlvmpipeFrame(frame).render(), render_frame(frame)) >= 60.0
