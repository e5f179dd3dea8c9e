"""What Python users expect: fb.save, images in Jupyter, sg.io / sg.envmap, float envmaps, clear hints."""
import numpy as np
import pytest

import softgl as sg
from softgl.io import read_image, write_image

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def test_framebuffer_save_writes_its_colour(tmp_path):
    fb = sg.Framebuffer(6, 4)
    fb.clear(color=(1.0, 0.0, 0.0, 1.0))
    fb.color[0, 0] = (0.0, 0.0, 1.0, 1.0)          # bottom-left in GL order
    fb.save(tmp_path / "fb.png")
    image = read_image(tmp_path / "fb.png")
    assert image.shape == (4, 6, 4)
    assert tuple(image[0, 0]) == (0, 0, 255, 255) and tuple(image[1, 1]) == (255, 0, 0, 255)


def test_framebuffer_and_textures_show_in_jupyter(tmp_path):
    fb = sg.Framebuffer(5, 3)
    fb.clear(color=(0.0, 1.0, 0.0, 1.0))
    tex = sg.Texture2D(np.full((7, 9, 3), 200, np.uint8))
    cube = sg.TextureCube(np.random.default_rng(0).random((6, 4, 4, 3), np.float32))
    for obj, shape in ((fb, (3, 5, 4)), (tex, (7, 9, 4)), (cube, (12, 16, 4))):
        png = obj._repr_png_()
        assert png.startswith(PNG_SIGNATURE)
        (tmp_path / "x.png").write_bytes(png)
        assert read_image(tmp_path / "x.png").shape == shape


def test_io_and_envmap_come_with_import_softgl():
    assert sg.io.write_image is write_image
    assert callable(sg.envmap.cube_to_equirect)


def test_read_envmap_as_float32(tmp_path):
    write_image(tmp_path / "pano.png", np.full((8, 16, 3), 1.0, np.float32))
    kind, raw = sg.envmap.read_envmap(tmp_path / "pano.png")
    kind, image = sg.envmap.read_envmap(tmp_path / "pano.png", dtype=np.float32)
    assert kind == "equirect" and raw.dtype == np.uint8
    assert image.dtype == np.float32 and image.max() == 1.0
    with pytest.raises(ValueError, match="dtype: expected None or np.float32"):
        sg.envmap.read_envmap(tmp_path / "pano.png", dtype=np.int16)


def test_default_min_filter_without_mipmaps_says_how_to_fix_it():
    tex = sg.Texture2D(np.zeros((8, 8, 3), np.float32))
    with pytest.raises(ValueError, match=r"GL's default min_filter.*mipmaps=True.*min_filter=sg\.LINEAR"):
        sg.sampler2D(tex)
    sg.sampler2D(tex, sg.Sampler(min_filter=sg.LINEAR))
