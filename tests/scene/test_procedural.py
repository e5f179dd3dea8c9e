"""Relief estimated from ETOPO1's colours: no ridges along coasts, no steps at JPEG's chroma cells."""
import numpy as np

from softgl.scene.procedural import relief_from_hypsometric

PALE_SHALLOW_SEA = (174, 229, 223)
LOWLAND_GREEN = (60, 160, 70)
DESERT_TAN = (200, 150, 90)


def test_shallow_sea_colours_on_the_masks_land_side_stay_flat():
    rgb = np.zeros((32, 64, 3), np.uint8)
    rgb[:, :20] = PALE_SHALLOW_SEA                   # the map's sea reaches farther than the mask's
    rgb[:, 20:] = LOWLAND_GREEN
    water = np.zeros((32, 64), np.float32)           # the mask calls everything land
    height = relief_from_hypsometric(rgb, water)[..., 0]
    assert height[:, :8].max() < 0.005, height[:, :8].max()            # sea level, not a grey summit
    assert height.max() < 0.05                                          # the lowland stays low: no ridge


def test_grey_summits_are_high():
    rgb = np.full((64, 64, 3), LOWLAND_GREEN, np.uint8)
    rgb[16:48, 16:48] = (215, 215, 215)
    height = relief_from_hypsometric(rgb, np.zeros((64, 64), np.float32))[..., 0]
    assert height[32, 32] > 0.9 and height[2, 2] < 0.05


def test_sixteen_texel_colour_cells_become_gentle_slopes():
    cells = (np.indices((64, 64)) // 16).sum(0) % 2 == 1
    rgb = np.where(cells[..., None], np.uint8(DESERT_TAN), np.uint8(LOWLAND_GREEN))
    height = relief_from_hypsometric(rgb, np.zeros((64, 64), np.float32))[..., 0]
    step = height.max() - height.min()
    assert step > 0.5                                 # the cells still differ in height
    steepest = max(np.abs(np.diff(height, axis=a)).max() for a in (0, 1))
    assert steepest < 0.1 * step, steepest / step
