"""Ray-cast ambient occlusion baked per vertex or into texture maps, through an octree.

Importing this package loads numpy and numba only: no GL, no SDL.

Public API:
    Octree(positions, indices, *, leaf_size=240, max_depth=12): the spatial
        index, with `.intersects(origins, directions, max_distance=inf)`,
        `.first_hit(origins, directions)` and `.stats`.
    bake_vertex_ao(positions, indices, rays=32, max_distance=None, seed=0,
        weighting="uniform", progress=None): access per vertex in [0, 1].
    cached_bake(positions, indices, *, rays, max_distance, seed, weighting,
        cache_dir=None, progress=None): the same, cached on disk by content hash.
    bake_texture_ao(vertices, faces, uvs, *, size=512, rays=64,
        max_distance=None, seed=0, padding=4, normals=None, occluders=None,
        weighting="uniform", name="mesh", progress=None): a (size, size)
        float32 map of access over the mesh's UV layout (xNormal style).
    cached_texture_bake(vertices, faces, uvs, *, cache_dir=None,
        progress=None, **options): the same, cached on disk.
    bake_scene(meshes, *, texture=None, rays=None, seed=0, client=None, ...):
        every mesh of a scene against the whole scene, in this process or as
        tasks on a Dask cluster (`guikit.bake.farm`), the same bit for bit.

See docs/bake.md for the command line (`python -m guikit.bake`) and figures.
"""

from __future__ import annotations

from guikit.bake._validate import check_mesh
from guikit.extras import MissingExtraError, missing_extra

# numba is the `bake` extra. Without it this package still imports (so
# `python -m guikit.bake` can say what to install), and each name below raises
# MissingExtraError with that one line when it is used.
NUMBA_MISSING = missing_extra("numba", "guikit.bake (the AO baker)")
"""None when numba is installed; else the one line that says which extra to install."""
if NUMBA_MISSING is None:
    from guikit.bake.ao import ORIGIN_OFFSET, BakeWarning, bake_vertex_ao
    from guikit.bake.cache import (
        cache_key,
        cached_bake,
        cached_texture_bake,
        default_cache_dir,
        texture_cache_key,
    )
    from guikit.bake.farm import bake_scene
    from guikit.bake.octree import Octree, OctreeStats
    from guikit.bake.sampling import hemisphere_directions
    from guikit.bake.texture import bake_texture_ao
else:
    def __getattr__(name: str) -> object:
        if name in __all__:
            raise MissingExtraError(NUMBA_MISSING)
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")

__all__ = [
    "NUMBA_MISSING",
    "ORIGIN_OFFSET",
    "BakeWarning",
    "Octree",
    "OctreeStats",
    "bake_scene",
    "bake_texture_ao",
    "bake_vertex_ao",
    "cache_key",
    "cached_bake",
    "cached_texture_bake",
    "check_mesh",
    "default_cache_dir",
    "hemisphere_directions",
    "texture_cache_key",
]
