"""Fresnel three ways: the lecture's fr = offset + scale (1 + V.N)^n, Schlick, and Fresnel's equations."""
from types import SimpleNamespace

import numpy as np
import pytest

from shaders_py.envmap import fresnel_weight
from shaders_py.snell import fresnel_dielectric


def _exact(cos_i, ior):
    eta = 1.0 / ior
    return fresnel_dielectric(cos_i, np.sqrt(1.0 - eta * eta * (1.0 - cos_i * cos_i)), eta)


def test_fresnel_s_equations_at_normal_and_grazing_incidence():
    assert _exact(np.float64(1.0), 1.5) == pytest.approx(0.04)
    assert _exact(np.float64(1.0), 1.333) == pytest.approx((0.333 / 2.333) ** 2)
    assert _exact(np.float64(1e-9), 1.5) == pytest.approx(1.0, abs=1e-6)
    # the same interface from the other side: reflectance is symmetric in (cos_i, eta) <-> (cos_t, 1/eta)
    cos_i = np.float64(0.8)
    cos_t = np.sqrt(1 - (1 - cos_i ** 2) / 1.5 ** 2)
    assert fresnel_dielectric(cos_t, cos_i, 1.5) == pytest.approx(fresnel_dielectric(cos_i, cos_t, 1 / 1.5))


def test_schlick_follows_the_exact_dielectric_within_four_hundredths():
    cos_i = np.cos(np.radians(np.linspace(0, 89.9, 300)))
    f0 = 0.04
    assert np.abs(f0 + (1 - f0) * (1 - cos_i) ** 5 - _exact(cos_i, 1.5)).max() < 0.04


@pytest.mark.parametrize("scale, power", [(0.1, 0.5), (0.5, 2.0), (0.5, 10.0)])
def test_the_envmap_shader_uses_the_lecture_s_formula(scale, power):
    theta = np.radians(np.float32([0.0, 30.0, 60.0, 80.0]))
    n = np.tile(np.float32([[0.0, 0.0, 1.0]]), (4, 1))
    v = np.stack([np.sin(theta), np.zeros(4), -np.cos(theta)], axis=1).astype(np.float32)   # towards the surface
    u = SimpleNamespace(schlick=False, ior=1.5, fresnel_offset=np.float32(0.02), fresnel_scale=np.float32(scale),
                        fresnel_power=np.float32(power))
    expected = 0.02 + scale * (1 + np.sum(v * n, axis=1)) ** power
    np.testing.assert_allclose(fresnel_weight(v, n, u)[:, 0], expected, rtol=1e-5, atol=1e-7)
