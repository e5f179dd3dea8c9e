"""Rasterizer tests: the backend fixture (shared helpers: tests/helpers/raster.py)."""
import pytest


@pytest.fixture(params=["numba", "numpy"])
def backend(request):
    """Run the test on the fast path and on the reference path."""
    return request.param
