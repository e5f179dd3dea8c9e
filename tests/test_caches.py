"""Derived arrays cached on disk: keyed by source files, parameters and code; written atomically."""
import os

import numpy as np
import pytest

from softgl.caches import cache_root, cached_arrays


@pytest.fixture()
def root(tmp_path, monkeypatch):
    monkeypatch.setenv("SOFTGL_CACHE", str(tmp_path / "cache"))
    return cache_root()


def _counting_build(calls, value=1.0):
    def build():
        calls.append(1)
        return {"image": np.full((4, 3), value, np.float32), "levels": np.arange(3)}
    return build


def test_second_call_loads_what_the_first_built(root, tmp_path):
    source = tmp_path / "src.bin"
    source.write_bytes(b"abc")
    calls = []
    first = cached_arrays("thing", _counting_build(calls), (source,), scale=2)
    second = cached_arrays("thing", _counting_build(calls), (source,), scale=2)
    assert calls == [1]
    assert sorted(second) == ["image", "levels"]
    np.testing.assert_array_equal(first["image"], second["image"])
    assert second["image"].dtype == np.float32 and second["image"].flags.writeable
    assert len(list((root / "derived").iterdir())) == 1                   # no temporary left


def test_a_changed_source_or_parameter_rebuilds(root, tmp_path):
    source = tmp_path / "src.bin"
    source.write_bytes(b"abc")
    calls = []
    cached_arrays("thing", _counting_build(calls), (source,), scale=2)
    cached_arrays("thing", _counting_build(calls), (source,), scale=3)
    assert len(calls) == 2
    source.write_bytes(b"abcd")
    os.utime(source, ns=(1, 1))
    cached_arrays("thing", _counting_build(calls), (source,), scale=2)
    assert len(calls) == 3
    assert len(list((root / "derived").iterdir())) == 1                   # the newest replaced the others


def test_entries_of_other_names_are_kept(root):
    cached_arrays("thing", _counting_build([]))
    cached_arrays("thing-2", _counting_build([]))
    cached_arrays("thing", _counting_build([]), scale=3)
    assert sorted(p.name.rsplit("-", 1)[0] for p in (root / "derived").iterdir()) == ["thing", "thing-2"]


def test_an_unreadable_entry_is_rebuilt(root):
    calls = []
    cached_arrays("thing", _counting_build(calls))
    (entry,) = (root / "derived").iterdir()
    (entry / "image.npy").write_bytes(b"not an npy file")
    again = cached_arrays("thing", _counting_build(calls, 1.0))
    assert len(calls) == 2 and again["image"].shape == (4, 3)
    np.testing.assert_array_equal(np.load(entry / "image.npy"), again["image"])


def test_an_unwritable_cache_still_returns_the_array(tmp_path, monkeypatch):
    blocker = tmp_path / "file"
    blocker.write_text("")
    monkeypatch.setenv("SOFTGL_CACHE", str(blocker))
    assert cached_arrays("thing", _counting_build([]))["image"].shape == (4, 3)


@pytest.mark.parametrize("image, srgb", [
    (np.random.default_rng(0).integers(0, 256, (12, 20, 3), dtype=np.uint8), True),
    (np.random.default_rng(1).random((9, 16, 1), np.float32), False)])
def test_a_texture_restored_from_the_cache_samples_as_the_original(root, image, srgb):
    import softgl as sg

    tex = sg.Texture2D(image, mipmaps=True, srgb=srgb)
    stored = cached_arrays("tex", tex.storage)
    again = sg.Texture2D.from_storage(cached_arrays("tex", tex.storage))
    assert type(stored["data"]) is np.ndarray
    assert repr(again) == repr(tex)
    smp = sg.Sampler(min_filter=sg.LINEAR_MIPMAP_LINEAR)
    p = np.random.default_rng(2).random((64, 2)).astype(np.float32)
    lod = np.linspace(0, 4, 64, dtype=np.float32)[:, None]
    np.testing.assert_array_equal(sg.textureLod(sg.sampler2D(again, smp), p, lod),
                                  sg.textureLod(sg.sampler2D(tex, smp), p, lod))


def test_a_storage_that_does_not_fit_is_rejected():
    import softgl as sg

    storage = sg.Texture2D(np.zeros((4, 4, 1), np.float32), mipmaps=True).storage()
    with pytest.raises(ValueError, match="storage:"):
        sg.Texture2D.from_storage(dict(storage, offsets=storage["offsets"][:1]))
