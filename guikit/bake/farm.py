"""Scene bakes: many meshes, each against the whole scene, in this process or on Dask.

`bake_scene` builds one octree of every mesh together (each mesh is
occluded by all the others and by itself), cuts the work into tasks of
about `TASK_RAYS` rays (runs of triangles for vertex bakes, runs of 16 x 16
tiles for texture bakes) and runs them here, or, given a
`dask.distributed.Client`, as Dask tasks on its workers: the octree is
scattered once to every worker, each task ships only its own origins and
normals, and Dask re-runs the tasks of a worker that dies.

Results do not depend on where or in which order the tasks run: a vertex
task starts its random stream where the whole mesh's stream would be at its
first triangle (PCG64 is advanced, not re-seeded), and a texel's rays come
from (seed, texel index) alone. So a bake with 0, 1 or 20 workers gives the
same arrays, bit for bit, as `bake_vertex_ao` / `bake_texture_ao` of a mesh
with the rest of the scene as occluders.

`dask[distributed]` is the `farm` extra; without it `client=None` still works.
"""

from __future__ import annotations

import warnings
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from guikit.bake._validate import check_mesh
from guikit.bake.ao import (
    ORIGIN_OFFSET,
    BakeWarning,
    _average_on_vertices,
    check_bake_parameters,
)
from guikit.bake.octree import Octree, triangle_normals
from guikit.bake.sampling import Weighting, hemisphere_directions
from guikit.bake.texture import TILE, TexelSamples, check_texture_size, fill_map

TASK_RAYS = 1 << 21
"""Rays per task, about 2 million: a second or so of one core, so a lost
worker costs little and many workers share the load evenly."""
TASK_RETRIES = 3
"""Times Dask re-runs a task whose run failed (besides re-running the tasks
of a worker that died, which it does by itself)."""
# Random numbers one vertex-bake ray draws (two uniforms: see hemisphere_directions).
_DRAWS_PER_RAY = 2

Progress = Callable[[int, int], None]
MeshLike = Any
"""A mesh of the scene: an object with `positions`, `indices` (and `uvs` for a
texture bake), such as `guikit.meshio.Mesh`, or a tuple (positions, indices)
or (positions, indices, uvs)."""


@dataclass(frozen=True)
class _Part:
    """One mesh's share of the scene: its checked arrays and where its vertices start."""

    positions: NDArray[np.float64]
    indices: NDArray[np.int64]
    uvs: NDArray[np.float64] | None
    name: str


def _parts(meshes: Sequence[MeshLike], texture: bool) -> list[_Part]:
    parts = []
    for number, mesh in enumerate(meshes):
        name = getattr(mesh, "name", None) or f"mesh {number}"
        if isinstance(mesh, (tuple, list)):
            if len(mesh) not in (2, 3):
                raise ValueError(f"{name}: a mesh must be (positions, indices) or (positions, "
                                 f"indices, uvs), got a {type(mesh).__name__} of {len(mesh)}")
            positions, indices, uvs = (*mesh, None)[:3]
            if positions is None or indices is None:
                raise ValueError(f"{name}: a mesh's positions and indices must be arrays")
        else:
            positions, indices = mesh.positions, mesh.indices
            uvs = getattr(mesh, "uvs", None)
        try:
            points, faces = check_mesh(positions, indices)
        except ValueError as exc:
            raise ValueError(f"{name}: {exc}") from None
        if texture and uvs is None:
            raise ValueError(f"{name} has no UVs: a texture bake needs texture coordinates "
                             "(OBJ 'vt' in its faces)")
        parts.append(_Part(points, faces, uvs, name))
    return parts


def _scene_tree(parts: list[_Part]) -> Octree:
    offsets = np.cumsum([0] + [len(p.positions) for p in parts])
    positions = np.vstack([p.positions for p in parts]) if parts else np.zeros((0, 3))
    indices = (np.vstack([p.indices + offsets[k] for k, p in enumerate(parts)])
               if parts else np.zeros((0, 3), np.int64))
    return Octree(positions, indices)


# ------------------------------------------------------------------ the tasks
def vertex_task(tree: Octree, origins: NDArray, normals: NDArray, first: int, rays: int,
                limit: float, seed: int, weighting: Weighting) -> NDArray[np.float64]:
    """Access of a run of one mesh's triangles, starting at its triangle `first`.

    The random stream is the mesh's own (`numpy.random.default_rng(seed)`),
    advanced past the draws of the triangles before `first`: the same numbers
    `bake_vertex_ao` draws for them.
    """
    # PCG64 (default_rng's generator) can jump ahead; numpy types bit_generator as any one.
    bit_generator = np.random.PCG64(seed)
    bit_generator.advance(first * rays * _DRAWS_PER_RAY)
    rng = np.random.Generator(bit_generator)
    directions = hemisphere_directions(normals, rays, rng, weighting)
    starts = np.repeat(origins, rays, axis=0)
    blocked = tree.intersects(starts, directions.reshape(-1, 3), limit)
    return 1.0 - blocked.reshape(-1, rays).mean(axis=1)


def texel_task(tree: Octree, offsets: NDArray, normals: NDArray, texels: NDArray, rays: int,
               limit: float, seed: int, weighting: Weighting) -> NDArray[np.float32]:
    """Access of a run of one mesh's texels (see `Octree.hemisphere_access`)."""
    return tree.hemisphere_access(offsets, normals, texels, rays=rays, seed=seed,
                                  max_distance=limit, cosine=weighting == "cosine")


@dataclass
class _Job:
    """A task to run and where its result goes: mesh `mesh`, items first .. first + n."""

    mesh: int
    first: int
    function: Callable[..., NDArray]
    args: tuple


def _vertex_jobs(parts: list[_Part], rays: int, limit: float, seed: int,
                 weighting: Weighting) -> tuple[list[_Job], list[tuple]]:
    jobs, shapes = [], []
    per_task = max(1, TASK_RAYS // rays)
    skipped = 0
    for number, part in enumerate(parts):
        normals, valid = triangle_normals(part.positions, part.indices)
        skipped += int(np.count_nonzero(~valid))
        faces, normals = part.indices[valid], normals[valid]
        origins = part.positions[faces].mean(axis=1) + ORIGIN_OFFSET * normals
        shapes.append((len(part.positions), faces))
        for first in range(0, len(faces), per_task):
            last = min(len(faces), first + per_task)
            jobs.append(_Job(number, first, vertex_task,
                             (origins[first:last], normals[first:last], first, rays, limit,
                              seed, weighting)))
    if skipped:
        warnings.warn(f"{skipped} zero-area triangle(s) skipped: they cast no rays and "
                      "occlude nothing", BakeWarning, stacklevel=3)
    return jobs, shapes


def _texture_jobs(parts: list[_Part], size: int, rays: int, limit: float, seed: int,
                  weighting: Weighting) -> tuple[list[_Job], list[TexelSamples]]:
    jobs, samples = [], []
    # Whole tiles per task (texels come tile by tile), so a task's rays stay coherent.
    per_task = max(TILE * TILE, TASK_RAYS // rays // (TILE * TILE) * (TILE * TILE))
    for number, part in enumerate(parts):
        texels = TexelSamples(part.positions, part.indices, part.uvs, size, name=part.name)
        samples.append(texels)
        for first in range(0, len(texels), per_task):
            chunk = slice(first, first + per_task)
            jobs.append(_Job(number, first, texel_task,
                             (texels.offsets[chunk], texels.normals[chunk],
                              texels.texel[chunk], rays, limit, seed, weighting)))
    return jobs, samples


# ------------------------------------------------------------------ running
def _run_here(tree: Octree, jobs: list[_Job], progress: Progress | None) -> list[NDArray]:
    results = []
    for done, job in enumerate(jobs, start=1):
        results.append(job.function(tree, *job.args))
        if progress is not None:
            progress(done, len(jobs))
    return results


def _run_on(client: Any, tree: Octree, jobs: list[_Job], progress: Progress | None
            ) -> list[NDArray]:
    """The jobs as Dask tasks: the tree scattered once to every worker, results in order."""
    from distributed import as_completed

    scattered = client.scatter(tree, broadcast=True)
    futures = [client.submit(job.function, scattered, *job.args, retries=TASK_RETRIES,
                             pure=False) for job in jobs]
    index = {future.key: k for k, future in enumerate(futures)}
    results: list[NDArray | None] = [None] * len(jobs)
    for done, future in enumerate(as_completed(futures), start=1):
        results[index[future.key]] = future.result()
        if progress is not None:
            progress(done, len(jobs))
    finished = [result for result in results if result is not None]
    if len(finished) != len(jobs):  # as_completed yields every future, or raises
        raise RuntimeError(f"{len(jobs) - len(finished)} bake tasks gave no result")
    return finished


def bake_scene(
    meshes: Sequence[MeshLike],
    *,
    texture: int | None = None,
    rays: int | None = None,
    max_distance: float | None = None,
    seed: int = 0,
    weighting: Weighting = "uniform",
    padding: int = 4,
    client: Any = None,
    progress: Progress | None = None,
) -> list[NDArray[np.float32]]:
    """Bake every mesh of a scene, each against the whole scene, here or on a Dask cluster.

    Args:
        meshes: The scene's meshes: objects with `positions`, `indices` (and
            `uvs` for a texture bake), or (positions, indices[, uvs]) tuples.
        texture: None for per-vertex access, or the side of each mesh's map
            (over its own UVs, as `bake_texture_ao`).
        rays: Rays per triangle or texel (default 32, or 64 for maps).
        max_distance: Hits farther than this do not occlude; None: no limit.
        seed: Seed of the directions (0 to 2**64 - 1): the same seed gives
            the same arrays, bit for bit, wherever the tasks run.
        weighting: "uniform" over the hemisphere or "cosine".
        padding: Texels dilated around the UV charts (texture bakes).
        client: A `dask.distributed.Client` to run the tasks on its workers;
            None runs them in this process.
        progress: Called as progress(tasks_done, tasks_total) as tasks finish.

    Returns:
        One array per mesh, in order: V float32 access per vertex, or a
        (texture, texture) float32 map (row 0 at v = 0).

    Raises:
        ValueError: a malformed mesh (named "mesh 3" or by its `name`), a mesh
            without UVs for a texture bake, or bad parameters.
    """
    rays = (32 if texture is None else 64) if rays is None else rays
    limit = check_bake_parameters(rays, max_distance, weighting, seed)
    if texture is not None:
        texture = check_texture_size(texture)
    if isinstance(padding, bool) or not isinstance(padding, (int, np.integer)) or padding < 0:
        raise ValueError(f"padding must be a non-negative integer, got {padding!r}")
    parts = _parts(meshes, texture is not None)
    tree = _scene_tree(parts)
    if texture is None:
        jobs, shapes = _vertex_jobs(parts, rays, limit, int(seed), weighting)
    else:
        jobs, samples = _texture_jobs(parts, texture, rays, limit, int(seed), weighting)
    results = (_run_here(tree, jobs, progress) if client is None
               else _run_on(client, tree, jobs, progress))
    per_mesh: list[list[NDArray]] = [[] for _ in parts]
    for job, result in zip(jobs, results, strict=True):
        per_mesh[job.mesh].append(result)
    if texture is None:
        return [_average_on_vertices(n_vertices, faces,
                                     np.concatenate(done) if done else np.zeros(0),
                                     np.ones(n_vertices, np.float32))
                for (n_vertices, faces), done in zip(shapes, per_mesh, strict=True)]
    return [fill_map(texels, np.concatenate(done).astype(np.float32) if done
                     else np.zeros(0, np.float32), padding)
            for texels, done in zip(samples, per_mesh, strict=True)]


def local_client(workers: int, threads: int | None = None) -> Any:
    """A `dask.distributed.Client` on a LocalCluster of `workers` processes.

    Each worker runs one task at a time, its numba kernels on `threads`
    threads (default: the machine's cores shared out among the workers).

    Raises:
        guikit.extras.MissingExtraError: dask.distributed is not installed.
    """
    import os

    from guikit.extras import require

    require("distributed", "a scene bake on Dask")
    from distributed import Client, LocalCluster

    per_worker = threads or max(1, (os.cpu_count() or 1) // workers)
    cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                           dashboard_address=":0",
                           env={"NUMBA_NUM_THREADS": str(per_worker)})
    return Client(cluster)


__all__ = ["TASK_RAYS", "TASK_RETRIES", "bake_scene", "local_client", "texel_task",
           "vertex_task"]
