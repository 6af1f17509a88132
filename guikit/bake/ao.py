"""Per-vertex ambient occlusion baked by casting rays through an octree."""

from __future__ import annotations

import math
import warnings
from collections.abc import Callable

import numpy as np
from numpy.typing import ArrayLike, NDArray

from guikit.bake._validate import check_mesh
from guikit.bake.octree import Octree, triangle_normals
from guikit.bake.sampling import WEIGHTINGS, Weighting, hemisphere_directions

# Rays start this far above the triangle (along its unit normal), so the
# triangle cannot occlude itself; the design's value.
ORIGIN_OFFSET = 0.001
"""How far above its triangle, along the unit normal, a ray starts (scene units)."""
# Triangles per batch of rays: bounds the memory of a bake (32 rays x 16384
# triangles = 512k rays, about 12 MB) and sets how often progress is told.
BATCH_TRIANGLES = 16384
# Rays per batch at most: with more rays per triangle a batch holds fewer triangles.
BATCH_RAYS = 32 * BATCH_TRIANGLES
# Rays per point at most, checked before anything is allocated: a batch must
# hold one point's rays (about 60 bytes each), and past this the Monte-Carlo
# noise (0.5 / sqrt(rays) = 0.002) is far below what 8 bits can show.
MAX_RAYS = 1 << 16
# Seeds are 64-bit: the texture bake hashes (seed, texel) as unsigned 64-bit
# integers, so both bakes take the same range.
MAX_SEED = 2**64 - 1

Progress = Callable[[int, int], None]


class BakeWarning(UserWarning):
    """Something in the mesh was skipped during a bake (e.g. zero-area triangles)."""


def check_seed(seed: object) -> int:
    """Return `seed` as an int, or raise ValueError naming it.

    One rule for vertex and texture bakes: an integer from 0 to 2**64 - 1.

    Raises:
        ValueError: not an integer, negative, or past 64 bits.
    """
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)):
        raise ValueError(f"seed must be an integer from 0 to 2**64 - 1, got {seed!r}")
    if not 0 <= int(seed) <= MAX_SEED:
        raise ValueError(f"seed must be an integer from 0 to 2**64 - 1, got {int(seed)}")
    return int(seed)


def check_bake_parameters(rays: int, max_distance: float | None, weighting: str,
                          seed: object = 0) -> float:
    """Validate bake parameters and return max_distance as a float (inf for None).

    Raises:
        ValueError: rays is not a positive integer or above MAX_RAYS,
            max_distance is not a positive number, weighting is unknown, or
            seed is not an integer from 0 to 2**64 - 1 (see `check_seed`).
    """
    check_seed(seed)
    if isinstance(rays, bool) or not isinstance(rays, (int, np.integer)) or rays < 1:
        raise ValueError(f"rays must be a positive integer, got {rays!r}")
    if rays > MAX_RAYS:
        raise ValueError(f"rays must be at most {MAX_RAYS} per point (the memory of one "
                         f"batch of rays), got {rays}")
    if weighting not in WEIGHTINGS:
        raise ValueError(f"weighting must be one of {WEIGHTINGS}, got {weighting!r}")
    if max_distance is None:
        return math.inf
    try:
        limit = float(max_distance)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"max_distance must be a number, got {max_distance!r}") from exc
    if not limit > 0:  # also rejects NaN
        raise ValueError(f"max_distance must be positive, got {max_distance!r}")
    return limit


def bake_vertex_ao(
    positions: ArrayLike,
    indices: ArrayLike,
    rays: int = 32,
    max_distance: float | None = None,
    seed: int = 0,
    weighting: Weighting = "uniform",
    progress: Progress | None = None,
) -> NDArray[np.float32]:
    """Ambient access per vertex: the fraction of the sky each vertex sees.

    For every triangle, `rays` random directions over the hemisphere of its
    normal start at its centroid lifted 0.001 along the normal; the triangle's
    access is the fraction that hit nothing within max_distance. A vertex
    averages the access of the triangles that share it; a vertex in no
    triangle gets 1. Zero-area triangles cast no rays, occlude nothing and are
    counted in one BakeWarning.

    Args:
        positions: V x 3 vertex positions (real numbers, finite).
        indices: T x 3 vertex indices (integers in 0 .. V - 1).
        rays: Rays per triangle.
        max_distance: Hits farther than this do not occlude; None for no limit.
        seed: Seed of the random directions; the same seed gives the same result.
        weighting: "uniform" over the hemisphere (the design) or "cosine".
        progress: Called as progress(triangles_done, triangles_total) after
            each batch of rays.

    Returns:
        V float32 values in [0, 1]: 1 is fully open, 0 fully enclosed.

    Raises:
        ValueError: malformed mesh (naming the first bad element) or parameters.
    """
    limit = check_bake_parameters(rays, max_distance, weighting, seed)
    points, faces = check_mesh(positions, indices)
    access = np.ones(len(points), np.float32)
    if len(faces) == 0:
        return access
    normals, valid = triangle_normals(points, faces)
    skipped = int(np.count_nonzero(~valid))
    if skipped:
        warnings.warn(
            f"{skipped} zero-area triangle(s) skipped: they cast no rays and occlude nothing",
            BakeWarning,
            stacklevel=2,
        )
    faces, normals = faces[valid], normals[valid]
    per_triangle = _triangle_access(points, faces, normals, rays, limit, seed, weighting,
                                    progress)
    return _average_on_vertices(len(points), faces, per_triangle, access)


def _triangle_access(
    points: NDArray, faces: NDArray, normals: NDArray, rays: int, limit: float, seed: int,
    weighting: Weighting, progress: Progress | None,
) -> NDArray[np.float64]:
    if len(faces) == 0:
        return np.zeros(0)
    tree = Octree(points, faces)
    origins = points[faces].mean(axis=1) + ORIGIN_OFFSET * normals
    rng = np.random.default_rng(seed)
    access = np.empty(len(faces))
    batch = batch_size(rays, BATCH_TRIANGLES)
    for first in range(0, len(faces), batch):
        last = min(len(faces), first + batch)
        directions = hemisphere_directions(normals[first:last], rays, rng, weighting)
        starts = np.repeat(origins[first:last], rays, axis=0)
        blocked = tree.intersects(starts, directions.reshape(-1, 3), limit)
        access[first:last] = 1.0 - blocked.reshape(-1, rays).mean(axis=1)
        if progress is not None:
            progress(last, len(faces))
    return access


def batch_size(rays: int, most: int) -> int:
    """Points per batch: `most`, or fewer so that a batch casts at most BATCH_RAYS rays.

    The random numbers are drawn point after point, so the batch size never
    changes the result.
    """
    return max(1, min(most, BATCH_RAYS // rays))


def _average_on_vertices(
    n_vertices: int, faces: NDArray, per_triangle: NDArray, out: NDArray[np.float32]
) -> NDArray[np.float32]:
    corner_vertex = faces.ravel()
    total = np.bincount(corner_vertex, np.repeat(per_triangle, 3), minlength=n_vertices)
    count = np.bincount(corner_vertex, minlength=n_vertices)
    used = count > 0
    out[used] = np.clip(total[used] / count[used], 0.0, 1.0)
    return out
