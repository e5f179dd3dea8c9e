"""Real panoramas: Stellarium's landscapes made whole (crop restored, transparent sky filled), found like the night lights."""
import numpy as np
import pytest

from softgl import data
from softgl.scene import envmap_scene, environments, panoramas

INSTALLED = data.panorama("mars") is not None
needs_stellarium = pytest.mark.skipif(not INSTALLED, reason="Debian's stellarium-data is not installed "
                                      "(apt-get install stellarium-data, or set SOFTGL_PANORAMA)")


def _photo(rows, width, sky_rows, ground=(0.6, 0.4, 0.2)):
    """RGBA uint8: ``sky_rows`` transparent rows on top, opaque ground below."""
    image = np.zeros((rows, width, 4), np.uint8)
    image[sky_rows:, :, :3] = np.uint8(np.array(ground) * 255)
    image[sky_rows:, :, 3] = 255
    return image


def test_the_moon_sky_is_black_and_the_ground_kept():
    whole = panoramas.full_equirect(_photo(8, 16, 3), sky="black")
    assert whole.shape == (8, 16, 3)
    np.testing.assert_array_equal(whole[:3], 0)
    np.testing.assert_allclose(whole[3:], np.broadcast_to(np.float32([153, 102, 51]) / 255, (5, 16, 3)), atol=1e-6)


def test_the_measured_sky_is_the_skyline_colour_darkening_to_the_zenith():
    whole = panoramas.full_equirect(_photo(64, 128, 32), sky="measured")
    skyline = np.float32([153, 102, 51]) / 255
    np.testing.assert_allclose(whole[31, 0], skyline * (1 - panoramas.ZENITH_DARKENING * np.sin(np.radians(90 / 64))),
                               rtol=1e-5)
    assert (whole[0, 0] < whole[31, 0]).all()                        # darker at the zenith


def test_a_crop_goes_back_to_its_latitudes():
    """Grossmugl's layout: cut at 11.25 degrees and squeezed; 101.25 of 180 degrees -> 9/16 of the rows."""
    crop = _photo(8, 64, 0)
    whole = panoramas.full_equirect(crop, top=11.25, sky="black")
    assert whole.shape == (32, 64, 3)
    assert (whole[:14] == 0).all() and (whole[14:] > 0).all()        # 32 * 101.25 / 180 = 18 rows of photograph


def test_bad_arguments_are_named():
    with pytest.raises(ValueError, match="sky: unknown value"):
        panoramas.full_equirect(_photo(4, 8, 1), sky="green")
    with pytest.raises(ValueError, match="top: expected a latitude"):
        panoramas.full_equirect(_photo(4, 8, 1), top=100.0)
    with pytest.raises(ValueError, match="image: no opaque pixel"):
        panoramas.full_equirect(np.zeros((4, 8, 4), np.uint8))
    with pytest.raises(ValueError, match="name: unknown panorama"):
        data.panorama("venus")


def test_softgl_panorama_names_a_folder_or_one_file(monkeypatch, tmp_path):
    monkeypatch.setattr(data, "_LANDSCAPE_FOLDERS", ())
    monkeypatch.delenv("SOFTGL_PANORAMA", raising=False)
    assert data.panorama("mars") is None
    (tmp_path / "mars").mkdir()
    (tmp_path / "mars" / "mars.png").write_bytes(b"")
    monkeypatch.setenv("SOFTGL_PANORAMA", str(tmp_path))
    assert data.panorama("mars") == tmp_path / "mars" / "mars.png"
    monkeypatch.setenv("SOFTGL_PANORAMA", str(tmp_path / "mars" / "mars.png"))
    assert data.panorama("mars") == tmp_path / "mars" / "mars.png"
    assert data.panorama("moon") is None


def test_without_the_package_the_scene_says_so_and_uses_the_procedural_sky(monkeypatch):
    monkeypatch.setattr(data, "_LANDSCAPE_FOLDERS", ())
    monkeypatch.delenv("SOFTGL_PANORAMA", raising=False)
    scene = envmap_scene.EnvmapScene(environment="mars")
    assert scene.environment == "procedural"
    assert "stellarium-data" in scene.notes[0]
    with pytest.raises(data.MissingDataError, match="stellarium-data"):
        environments.panorama_cube("moon", 8)


@needs_stellarium
def test_mars_has_a_butterscotch_sky_and_the_moon_a_black_one():
    mars = environments.load_cube("mars", 32)
    moon = environments.load_cube("moon", 32)
    assert mars.shape == moon.shape == (6, 32, 32, 3)
    zenith = mars[2, 12:20, 12:20].reshape(-1, 3).mean(axis=0)          # face +Y
    assert zenith[0] > zenith[1] > zenith[2] > 0.05
    assert moon[2].max() == 0
    assert moon[3].mean() > 0.1                                            # the lunar ground below


@needs_stellarium
def test_render_envmap_environment_mars(tmp_path):
    from softgl.cli import main

    out = tmp_path / "mars.png"
    assert main(["render", "envmap", "--environment", "mars", "--size", "32x32", "--set", "environment_size=32",
                 "-o", str(out)]) in (0, None)
    assert out.is_file()
