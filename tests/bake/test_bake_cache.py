"""The bake cache: one bake per mesh and parameters, and never a crash on a bad file."""

from __future__ import annotations

import os
import warnings
from pathlib import Path

import numpy as np
import pytest

from guikit.bake import BakeWarning, bake_vertex_ao, cache_key, cached_bake, shapes
from guikit.bake.cache import CACHE_ENV, default_cache_dir

MESH = shapes.merge(shapes.box((0, 0, 0), (1, 1, 1)), shapes.box((1.2, 0, 0), (2, 1, 0.5)))


class Counter:
    """A progress callback that counts how many bakes really ran."""

    def __init__(self) -> None:
        self.bakes = 0

    def __call__(self, done: int, total: int) -> None:
        if done == total:
            self.bakes += 1


def test_a_second_call_loads_instead_of_baking(tmp_path: Path) -> None:
    counter = Counter()
    first = cached_bake(*MESH, rays=16, cache_dir=tmp_path, progress=counter)
    files = list(tmp_path.glob("*.npy"))
    assert counter.bakes == 1 and len(files) == 1
    stamp = files[0].stat().st_mtime_ns
    second = cached_bake(*MESH, rays=16, cache_dir=tmp_path, progress=counter)
    assert counter.bakes == 1  # no bake ran
    assert files[0].stat().st_mtime_ns == stamp  # nothing rewritten
    assert np.array_equal(first, second)
    assert np.array_equal(first, bake_vertex_ao(*MESH, rays=16))
    assert files[0].name == cache_key(*MESH, rays=16) + ".npy"


def test_every_parameter_and_the_mesh_are_part_of_the_key() -> None:
    base = cache_key(*MESH)
    variants = [
        cache_key(*MESH, rays=8),
        cache_key(*MESH, max_distance=2.0),
        cache_key(*MESH, seed=1),
        cache_key(*MESH, weighting="cosine"),
        cache_key(MESH[0] + [0, 0, 1e-6], MESH[1]),
        cache_key(MESH[0], MESH[1][::-1]),
    ]
    assert len({base, *variants}) == len(variants) + 1
    # The dtype the caller used does not matter, only the values.
    assert cache_key(MESH[0].astype(np.float32), MESH[1].astype(np.int64)) == cache_key(
        MESH[0].astype(np.float32).astype(np.float64), MESH[1])


@pytest.mark.parametrize("content", [b"", b"not an npy file", b"\x93NUMPY\x01\x00garbage"])
def test_a_corrupt_file_is_kept_aside_and_baked_again(tmp_path: Path, content: bytes) -> None:
    path = tmp_path / (cache_key(*MESH, rays=8) + ".npy")
    path.write_bytes(content)
    counter = Counter()
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        access = cached_bake(*MESH, rays=8, cache_dir=tmp_path, progress=counter)
    assert counter.bakes == 1
    assert any(issubclass(w.category, BakeWarning) and "corrupt" in str(w.message)
               for w in caught)
    assert (tmp_path / (path.name + ".bad")).read_bytes() == content
    assert np.array_equal(np.load(path), access)


def test_a_file_with_the_wrong_array_is_treated_as_corrupt(tmp_path: Path) -> None:
    path = tmp_path / (cache_key(*MESH, rays=8) + ".npy")
    np.save(path, np.full(3, 2.0, np.float32))  # wrong length and out of [0, 1]
    counter = Counter()
    with pytest.warns(BakeWarning, match="corrupt"):
        access = cached_bake(*MESH, rays=8, cache_dir=tmp_path, progress=counter)
    assert counter.bakes == 1 and access.shape == (len(MESH[0]),)
    assert (tmp_path / (path.name + ".bad")).exists()


def test_writes_leave_no_temporary_files(tmp_path: Path) -> None:
    cached_bake(*MESH, rays=4, cache_dir=tmp_path / "deep" / "er")
    assert [p.suffix for p in (tmp_path / "deep" / "er").iterdir()] == [".npy"]


def test_an_unwritable_cache_still_returns_the_bake(tmp_path: Path) -> None:
    blocker = tmp_path / "file"
    blocker.write_text("a file where the cache folder should be")
    with pytest.warns(BakeWarning, match="could not cache"):
        access = cached_bake(*MESH, rays=4, cache_dir=blocker / "bake")
    assert np.array_equal(access, bake_vertex_ao(*MESH, rays=4))


def test_default_cache_dir_follows_the_environment(monkeypatch, tmp_path: Path) -> None:
    monkeypatch.setenv(CACHE_ENV, str(tmp_path / "mine"))
    assert default_cache_dir() == tmp_path / "mine"
    monkeypatch.delenv(CACHE_ENV)
    assert default_cache_dir().parts[-2:] == ("guikit", "bake") or (
        default_cache_dir().name == "bake" and "guikit" in str(default_cache_dir()))
    monkeypatch.setenv(CACHE_ENV, str(tmp_path / "env"))
    cached_bake(*MESH, rays=4)
    assert len(os.listdir(tmp_path / "env")) == 1


def test_bad_input_is_refused_before_touching_the_cache(tmp_path: Path) -> None:
    with pytest.raises(ValueError, match=r"indices\[0, 0\] = 9"):
        cached_bake(np.zeros((3, 3)), [[9, 1, 2]], cache_dir=tmp_path)
    assert not tmp_path.exists() or not any(tmp_path.iterdir())
