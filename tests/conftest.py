"""Shared test configuration: hypothesis profiles and the llvmpipe oracle fixture.

Helpers shared by several test files are modules imported by their package path from
the repository root, ``from tests.helpers.hard_cases import ...`` (pytest's importlib
mode resolves it wherever pytest runs).
"""
import os

import pytest
from hypothesis import HealthCheck, settings

# "ci" keeps the whole suite within a few minutes on 2 cores; "thorough" is for long runs:
#   pytest --hypothesis-profile=thorough
# "ci" is derandomized, so a CI run is reproducible; "thorough" explores new examples.
settings.register_profile("ci", max_examples=60, deadline=None, derandomize=True,
                          suppress_health_check=[HealthCheck.too_slow])
settings.register_profile("thorough", max_examples=2000, deadline=None,
                          suppress_health_check=[HealthCheck.too_slow])
settings.register_profile("dev", max_examples=20, deadline=None)
settings.load_profile(os.environ.get("SOFTGL_HYPOTHESIS_PROFILE", "ci"))


@pytest.fixture(scope="session")
def gl():
    """A moderngl context on Mesa llvmpipe; the test is skipped, with the reason, without one."""
    from softgl.testing import llvmpipe

    ok, reason = llvmpipe.available()
    if not ok:
        pytest.skip(f"llvmpipe oracle unavailable: {reason}")
    return llvmpipe.context()
