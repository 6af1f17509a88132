"""A disk cache of baked ambient occlusion, keyed by a hash of mesh and parameters.

Per-vertex bakes (`cached_bake`) and texture maps (`cached_texture_bake`) share it.
A result lives in ``<cache_dir>/<sha256>.npy``. The hash covers the mesh's
bytes (positions as float64, indices as int64, with their shapes), the bake
parameters and a format version, so any change to any of them bakes afresh.
Files are written atomically; a file that cannot be read back as the right
array is renamed to ``*.bad`` (kept for a look) and the bake is redone.
"""

from __future__ import annotations

import hashlib
import json
import os
import warnings
from pathlib import Path

import numpy as np
from numpy.typing import ArrayLike, NDArray

from guikit.bake._validate import check_mesh
from guikit.bake.ao import BakeWarning, Progress, bake_vertex_ao, check_bake_parameters
from guikit.bake.sampling import Weighting
from guikit.bake.texture import (
    bake_texture_ao,
    check_occluders,
    check_texture_size,
    corner_uvs,
)
from guikit.meshio import atomic_output

# Bump when the bake's output for the same inputs changes.
CACHE_FORMAT = 2
TEXTURE_FORMAT = 2  # 2: azimuths by rotation (the maps moved by rounding)
CACHE_ENV = "GUIKIT_BAKE_CACHE"


def default_cache_dir() -> Path:
    """$GUIKIT_BAKE_CACHE if set, else platformdirs' user cache dir for guikit, /bake."""
    override = os.environ.get(CACHE_ENV)
    if override:
        return Path(override)
    import platformdirs

    return Path(platformdirs.user_cache_dir("guikit")) / "bake"


def cache_key(
    positions: ArrayLike,
    indices: ArrayLike,
    *,
    rays: int = 32,
    max_distance: float | None = None,
    seed: int = 0,
    weighting: Weighting = "uniform",
) -> str:
    """The hex SHA-256 naming the cached bake of this mesh with these parameters.

    Raises:
        ValueError: malformed mesh or parameters (as `bake_vertex_ao`).
    """
    limit = check_bake_parameters(rays, max_distance, weighting, seed)
    points, faces = check_mesh(positions, indices)
    digest = hashlib.sha256()
    params = {"format": CACHE_FORMAT, "rays": int(rays), "max_distance": repr(limit),
              "seed": int(seed), "weighting": weighting,
              "positions": points.shape, "indices": faces.shape}
    digest.update(json.dumps(params, sort_keys=True).encode())
    digest.update(points.tobytes())
    digest.update(faces.tobytes())
    return digest.hexdigest()


def cached_bake(
    positions: ArrayLike,
    indices: ArrayLike,
    *,
    rays: int = 32,
    max_distance: float | None = None,
    seed: int = 0,
    weighting: Weighting = "uniform",
    cache_dir: str | os.PathLike[str] | None = None,
    progress: Progress | None = None,
) -> NDArray[np.float32]:
    """`bake_vertex_ao`, but a bake already on disk is loaded instead of redone.

    Args:
        positions, indices, rays, max_distance, seed, weighting, progress:
            As `bake_vertex_ao` (progress is only called when it bakes).
        cache_dir: Where results live; default `default_cache_dir()`. Created
            when missing.

    Returns:
        V float32 ambient access values in [0, 1].

    Raises:
        ValueError: malformed mesh or parameters.
    """
    key = cache_key(positions, indices, rays=rays, max_distance=max_distance, seed=seed,
                    weighting=weighting)
    folder = Path(cache_dir) if cache_dir is not None else default_cache_dir()
    path = folder / f"{key}.npy"
    n_vertices = np.shape(positions)[0] if np.size(positions) else 0
    cached = _load(path, (n_vertices,))
    if cached is not None:
        return cached
    access = bake_vertex_ao(positions, indices, rays=rays, max_distance=max_distance,
                            seed=seed, weighting=weighting, progress=progress)
    _store(path, access)
    return access


def _store(path: Path, access: NDArray[np.float32]) -> None:
    try:
        save_npy_atomic(path, access)
    except OSError as exc:
        # A read-only or full disk costs the next run a bake, not this one its result.
        warnings.warn(f"could not cache the bake in {path}: {exc}", BakeWarning, stacklevel=3)


def texture_cache_key(
    vertices: ArrayLike,
    faces: ArrayLike,
    uvs: ArrayLike | None,
    *,
    size: int = 512,
    rays: int = 64,
    max_distance: float | None = None,
    seed: int = 0,
    padding: int = 4,
    normals: ArrayLike | None = None,
    occluders: tuple[ArrayLike, ArrayLike] | None = None,
    weighting: Weighting = "uniform",
    name: str = "mesh",
) -> str:
    """The hex SHA-256 naming the cached map of `bake_texture_ao` with these arguments.

    Raises:
        ValueError: malformed mesh, UVs or parameters (as `bake_texture_ao`).
    """
    limit = check_bake_parameters(rays, max_distance, weighting, seed)
    size = check_texture_size(size)
    points, tris = check_mesh(vertices, faces)
    corners = corner_uvs(uvs, tris, len(points), name)
    arrays = [points, tris, corners]
    if normals is not None:
        arrays.append(np.asarray(normals, np.float64))
    checked = check_occluders(occluders)
    if checked is not None:
        arrays.extend(checked)
    params = {"format": TEXTURE_FORMAT, "kind": "texture", "size": size, "rays": int(rays),
              "max_distance": repr(limit), "seed": int(seed), "padding": int(padding),
              "weighting": weighting, "normals": normals is not None,
              "occluders": occluders is not None, "shapes": [a.shape for a in arrays]}
    digest = hashlib.sha256(json.dumps(params, sort_keys=True).encode())
    for array in arrays:
        digest.update(np.ascontiguousarray(array).tobytes())
    return digest.hexdigest()


def cached_texture_bake(
    vertices: ArrayLike,
    faces: ArrayLike,
    uvs: ArrayLike | None,
    *,
    cache_dir: str | os.PathLike[str] | None = None,
    progress: Progress | None = None,
    **options,
) -> NDArray[np.float32]:
    """`bake_texture_ao`, but a map already on disk (same mesh, UVs, options) is loaded.

    A cached file that is not a (size, size) float32 map in [0, 1] is moved
    to ``<key>.npy.bad`` with a BakeWarning and the map is baked again.

    Args:
        vertices, faces, uvs, progress: As `bake_texture_ao`.
        cache_dir: Where maps live; default `default_cache_dir()`.
        **options: The keyword arguments of `bake_texture_ao` (size, rays,
            max_distance, seed, padding, normals, occluders, weighting, name).

    Raises:
        ValueError: as `bake_texture_ao`.
    """
    key = texture_cache_key(vertices, faces, uvs, **options)
    folder = Path(cache_dir) if cache_dir is not None else default_cache_dir()
    path = folder / f"{key}.npy"
    size = int(options.get("size", 512))
    cached = _load(path, (size, size))
    if cached is not None:
        return cached
    access = bake_texture_ao(vertices, faces, uvs, progress=progress, **options)
    _store(path, access)
    return access


def _load(path: Path, shape: tuple[int, ...]) -> NDArray[np.float32] | None:
    if not path.exists():
        return None
    try:
        data = np.load(path, allow_pickle=False)
        if (
            data.dtype != np.float32
            or data.shape != shape
            or not np.all((data >= 0) & (data <= 1))
        ):
            raise ValueError(f"holds {data.dtype} {data.shape}, not float32 {shape} in [0, 1]")
        return data
    except (OSError, ValueError, EOFError) as exc:
        bad = path.with_name(path.name + ".bad")
        try:
            os.replace(path, bad)
            where = f"moved to {bad}"
        except OSError:
            where = "left in place"
        warnings.warn(f"corrupt bake cache {path} ({exc}), {where}; baking again",
                      BakeWarning, stacklevel=3)
        return None


def save_npy_atomic(path: str | os.PathLike[str], array: NDArray) -> None:
    """Write `array` as .npy at `path` via a temporary file and os.replace.

    Readers never see a half-written file; the folder is created if missing.

    Raises:
        OSError: the folder cannot be created or written.
    """
    target = Path(path)
    target.parent.mkdir(parents=True, exist_ok=True)
    with atomic_output(target) as handle:
        np.save(handle, array, allow_pickle=False)
