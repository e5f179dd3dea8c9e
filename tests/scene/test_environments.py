"""The procedural sky baked into cube faces: each texel the mean over its square."""
import numpy as np
import pytest

from softgl.scene.environments import procedural_cube


def test_the_procedural_sky_texel_is_the_mean_over_its_square():
    """4x4 stratified samples of a 16-texel face are the centres of a 64-texel face's texels."""
    fine = procedural_cube(64, samples=1).astype(np.float64)
    block_mean = fine.reshape(6, 16, 4, 16, 4, 3).mean(axis=(2, 4))
    np.testing.assert_allclose(procedural_cube(16, samples=4), block_mean, atol=1e-6)
    edges = procedural_cube(16, samples=4)
    assert len(np.unique(edges.round(4))) > len(np.unique(procedural_cube(16, samples=1).round(4)))


@pytest.mark.parametrize("samples", [0, 2.5, True])
def test_bad_sample_counts_are_rejected(samples):
    with pytest.raises(ValueError, match="samples: expected a positive int"):
        procedural_cube(4, samples=samples)
