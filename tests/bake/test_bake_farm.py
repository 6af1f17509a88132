"""Scene bakes (`guikit.bake.bake_scene`): here and on a real Dask LocalCluster of processes.

The results must be the same, bit for bit, with no cluster, one worker and
two, and when a worker is killed halfway (Dask re-runs its tasks).
"""

from __future__ import annotations

import os
import signal

import numpy as np
import pytest

from guikit.bake import bake_scene, bake_texture_ao, bake_vertex_ao, farm, shapes


def scene() -> list[tuple]:
    """A floor with UVs, a cube with an atlas on it and a sphere beside it (with UVs)."""
    floor = shapes.uv_grid((-2.0, -2.0), (2.0, 2.0), cells=4)
    cube = shapes.uv_box((-0.5, 0.0, -0.5), (0.5, 1.0, 0.5))
    ball_p, ball_i = shapes.icosphere(2, radius=0.4, center=(1.2, 0.4, 0.0))
    # Spherical UVs squeezed into [0, 1], enough for a map (overlaps only warn).
    d = ball_p - (1.2, 0.4, 0.0)
    ball_uv = np.column_stack([np.arctan2(d[:, 2], d[:, 0]) / (2 * np.pi) + 0.5,
                               np.arccos(np.clip(d[:, 1] / 0.4, -1, 1)) / np.pi])
    return [floor, cube, (ball_p, ball_i, ball_uv)]


def others(meshes: list[tuple], k: int) -> tuple[np.ndarray, np.ndarray]:
    return shapes.merge(*[m[:2] for j, m in enumerate(meshes) if j != k])


def test_a_vertex_scene_bake_is_each_mesh_baked_with_the_rest_as_occluders(monkeypatch) -> None:
    monkeypatch.setattr(farm, "TASK_RAYS", 16 * 50)  # several tasks per mesh
    meshes = scene()
    got = bake_scene(meshes, rays=16, seed=5)
    for k, mesh in enumerate(meshes):
        positions, indices = shapes.merge(mesh[:2], others(meshes, k))
        alone = bake_vertex_ao(positions, indices, rays=16, seed=5)[:len(mesh[0])]
        # The merged bake draws the whole mesh's stream; its first triangles are this mesh's.
        assert got[k].shape == (len(mesh[0]),)
        assert np.array_equal(got[k], alone), k


def test_a_texture_scene_bake_matches_bake_texture_ao(monkeypatch) -> None:
    monkeypatch.setattr(farm, "TASK_RAYS", 16 * 256)
    meshes = scene()[:2]
    maps = bake_scene(meshes, texture=32, rays=16, max_distance=2.0, seed=3)
    for k, (positions, indices, uvs) in enumerate(meshes):
        expected = bake_texture_ao(positions, indices, uvs, size=32, rays=16, max_distance=2.0,
                                   seed=3, occluders=others(meshes, k))
        assert np.array_equal(maps[k], expected), k
    assert maps[0].min() < 0.9  # the cube shades the floor


def test_bad_scenes_are_named() -> None:
    with pytest.raises(ValueError, match=r"mesh 1 has no UVs"):
        bake_scene([scene()[0], shapes.box()], texture=16)
    with pytest.raises(ValueError, match=r"mesh 0: indices\[0, 0\] = 9 is out of range"):
        bake_scene([(np.zeros((3, 3)), [[9, 0, 1]])])
    with pytest.raises(ValueError, match=r"seed must be an integer from 0 to 2\*\*64 - 1"):
        bake_scene([shapes.box()], seed=-1)


@pytest.fixture(scope="module")
def cluster():
    from distributed import Client, LocalCluster

    with LocalCluster(n_workers=1, threads_per_worker=1, processes=True,
                      dashboard_address=":0", env={"NUMBA_NUM_THREADS": "1"}) as local, \
            Client(local) as client:
        yield local, client


@pytest.mark.filterwarnings("ignore:.*overlap in UV space:guikit.bake.BakeWarning")
def test_scene_bakes_are_bit_identical_with_0_1_and_2_workers_and_a_killed_one(
    cluster, monkeypatch
) -> None:
    local, client = cluster
    monkeypatch.setattr(farm, "TASK_RAYS", 16 * 64)  # about 20 tasks
    meshes = scene()
    here = bake_scene(meshes, rays=16, seed=11)
    maps_here = bake_scene(meshes, texture=24, rays=8, seed=11)
    one = bake_scene(meshes, rays=16, seed=11, client=client)
    local.scale(2)
    client.wait_for_workers(2, timeout=120)
    two = bake_scene(meshes, rays=16, seed=11, client=client)
    maps_two = bake_scene(meshes, texture=24, rays=8, seed=11, client=client)
    for a, b, c in zip(here, one, two, strict=True):
        assert np.array_equal(a, b) and np.array_equal(a, c)
    for a, b in zip(maps_here, maps_two, strict=True):
        assert np.array_equal(a, b)

    # Kill a worker once the first tasks are back; Dask re-runs what it held.
    pids = client.run(os.getpid)
    victim = sorted(pids.values())[0]
    seen = []

    def kill_after_first(done: int, total: int) -> None:
        seen.append((done, total))
        if done == 1:
            os.kill(victim, signal.SIGKILL)

    survived = bake_scene(meshes, rays=16, seed=11, client=client, progress=kill_after_first)
    assert seen[-1][0] == seen[-1][1] > 2
    for a, b in zip(here, survived, strict=True):
        assert np.array_equal(a, b)
    assert victim not in client.run(os.getpid).values()


def test_the_cli_bakes_on_a_local_cluster_with_the_same_result(tmp_path) -> None:
    import subprocess
    import sys

    from guikit.meshio import load_obj, save_obj

    path = tmp_path / "scene.obj"
    save_obj(path, *shapes.merge(*[m[:2] for m in scene()]))
    out = tmp_path / "ao.npy"
    env = {**os.environ, "GUIKIT_BAKE_CACHE": str(tmp_path / "cache")}
    result = subprocess.run([sys.executable, "-m", "guikit.bake", str(path), "--rays", "8",
                             "--workers", "2", "--out", str(out)], capture_output=True,
                            text=True, env=env, timeout=300)
    assert result.returncode == 0, result.stderr[-3000:]
    mesh = load_obj(path)
    assert np.array_equal(np.load(out), bake_vertex_ao(mesh.positions, mesh.indices, rays=8))
    assert list((tmp_path / "cache").glob("*.npy"))  # stored where a local bake finds it
