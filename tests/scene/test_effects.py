"""A scene runs exactly the effects it calls for: lookups are counted per sampler."""
import numpy as np
import pytest

from softgl.data import MissingDataError
from softgl.scene import earth, envmap_scene


def _envmap(**options):
    scene = envmap_scene.EnvmapScene(width=48, height=48, environment_size=32, **options)
    return scene, envmap_scene.render(scene)


def test_skybox_alone_samples_once_per_shaded_fragment():
    scene, color = _envmap(effects=("skybox",))
    # One full-screen pass over an empty depth buffer: every pixel is one fragment of whole quads.
    assert scene.stats["lookups"]["environment"] == 48 * 48
    assert np.isfinite(color).all()


def test_the_sky_behind_the_object_is_not_shaded():
    mirror, object_only = _envmap(effects=("reflect",))
    both, _ = _envmap(effects=("skybox", "reflect"))
    sky_lookups = both.stats["lookups"]["environment"] - mirror.stats["lookups"]["environment"]
    sky_pixels = int(np.all(object_only == [0, 0, 0, 1], axis=-1).sum())   # the clear colour shows
    # the skybox comes last, at the far plane: every visible sky pixel is shaded, and only
    # the quads that have one (far fewer than the 48 x 48 of a sky drawn first)
    assert 0 < sky_pixels <= sky_lookups < (sky_pixels + 48 * 48) // 2


def test_no_effect_means_no_lookup_and_no_pass():
    scene, color = _envmap(effects=())
    assert scene.stats["lookups"]["environment"] == 0
    np.testing.assert_array_equal(color, np.broadcast_to([0, 0, 0, 1], color.shape))


def test_dispersion_costs_three_refraction_lookups_reflection_only_where_weighted():
    mirror, _ = _envmap(effects=("reflect",))
    glass, _ = _envmap(effects=("refract",))
    prism, _ = _envmap(effects=("refract", "dispersion"))
    covered = mirror.stats["lookups"]["environment"]        # one reflect lookup per fragment
    assert covered > 0
    # refract alone: weight 0 except total internal reflection, which cannot happen
    # entering glass (eta < 1), so exactly one lookup per fragment.
    assert glass.stats["lookups"]["environment"] == covered
    assert prism.stats["lookups"]["environment"] == 3 * covered


def test_total_internal_reflection_skips_the_refraction_lookup():
    # ior < 1 (a bubble): eta = 1/ior > 1, so grazing fragments reflect totally.
    bubble, color = _envmap(effects=("refract",), ior=0.75)
    mirror, _ = _envmap(effects=("reflect",))
    covered = mirror.stats["lookups"]["environment"]
    lookups = bubble.stats["lookups"]["environment"]
    # Each fragment does exactly one lookup: refraction, or reflection where k < 0.
    assert lookups == covered
    assert np.isfinite(color).all()


def test_unknown_effect_is_rejected_by_name():
    with pytest.raises(ValueError, match="unknown effect sparkle"):
        _envmap(effects=("skybox", "sparkle"))
    with pytest.raises(ValueError, match="unknown effect glitter"):
        earth.EarthScene(effects=("day", "glitter")).validate()


def test_earth_loads_only_the_textures_its_effects_use():
    scene = earth.EarthScene(width=32, height=32, effects=("clouds", "atmosphere"))
    samplers = earth.load_samplers(scene)
    assert set(samplers) == {"clouds"}


def test_earth_night_without_data_says_so(monkeypatch, tmp_path):
    monkeypatch.setattr(earth.data, "_NIGHT_LIGHT_CANDIDATES", ())
    monkeypatch.delenv("SOFTGL_NIGHT_LIGHTS", raising=False)
    with pytest.raises(MissingDataError, match="effect 'night' has no data"):
        earth.EarthScene(effects=("day", "night")).validate()


def _earth_lookups(time_of_day):
    # Equinox, camera over the equator at longitude 15: the sun is behind the Earth at
    # 23:00 UTC (sub-solar longitude -165) and straight behind the camera at 11:00.
    scene = earth.EarthScene(width=64, height=64, effects=("clouds", "atmosphere"), mesh_rings=32,
                             mesh_segments=64, day_of_year=80, camera_latitude=0.0,
                             time_of_day=time_of_day)
    color = earth.render(scene)
    assert np.isfinite(color).all()
    return scene.stats["lookups"]["clouds"]


def test_cloud_shadows_are_sampled_only_on_the_lit_side():
    fragments = _earth_lookups(23.0)      # night side: cloud cover only, one lookup each
    lit = _earth_lookups(11.0)            # day side: cover + shadow on (almost) every fragment
    assert fragments > 0
    assert fragments < lit <= 2 * fragments
    assert lit > 1.9 * fragments
