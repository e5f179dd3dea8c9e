"""The top-level namespace: ``softgl.__all__`` is the public API (docs/api.md), and
``sg.texture`` is both the package softgl.texture and GLSL's texture()."""
import importlib
import types

import numpy as np

import softgl as sg
from softgl.testing import assert_bits_equal


def test_all_lists_existing_public_names_only():
    assert len(sg.__all__) == len(set(sg.__all__))
    assert all(hasattr(sg, name) for name in sg.__all__)
    namespace = {}
    exec("from softgl import *", namespace)
    assert set(namespace) - {"__builtins__"} == set(sg.__all__)
    internal = {"numba_config", "progress", "frontend", "compile", "caches", "warmup", "frames", "enums"}
    assert not internal & set(sg.__all__)


def test_texture_is_the_package_and_the_glsl_function():
    lookup = importlib.import_module("softgl.texture.lookup")
    import softgl.texture.lookup as by_import_as
    assert by_import_as is lookup and sg.texture.lookup is lookup
    assert isinstance(sg.texture, types.ModuleType)
    s = sg.sampler2D(sg.Texture2D(np.arange(64, dtype=np.float32).reshape(4, 4, 4) / 64),
                     sg.Sampler(min_filter=sg.LINEAR))
    P = np.float32([[0.3, 0.6], [0.9, 0.1]])
    assert_bits_equal(sg.texture(s, P), lookup.texture(s, P))
    assert_bits_equal(sg.texture(s, P, -1.0), lookup.texture(s, P, -1.0))
