"""Ray-cast ambient occlusion baked per vertex, through an octree (numpy + numba).

Importing this package loads numpy and numba only: no GL, no SDL.

Public API:
    Octree(positions, indices, *, leaf_size=60, max_depth=12): the spatial
        index, with `.intersects(origins, directions, max_distance=inf)`,
        `.first_hit(origins, directions)` and `.stats`.
    bake_vertex_ao(positions, indices, rays=32, max_distance=None, seed=0,
        weighting="uniform", progress=None): access per vertex in [0, 1].
    cached_bake(positions, indices, *, rays, max_distance, seed, weighting,
        cache_dir=None, progress=None): the same, cached on disk by content hash.

See docs/bake.md for the command line (`python -m guikit.bake`) and figures.
"""

from __future__ import annotations

from guikit.bake._validate import check_mesh
from guikit.bake.ao import ORIGIN_OFFSET, BakeWarning, bake_vertex_ao
from guikit.bake.cache import cache_key, cached_bake, default_cache_dir
from guikit.bake.octree import Octree, OctreeStats
from guikit.bake.sampling import hemisphere_directions

__all__ = [
    "ORIGIN_OFFSET",
    "BakeWarning",
    "Octree",
    "OctreeStats",
    "bake_vertex_ao",
    "cache_key",
    "cached_bake",
    "check_mesh",
    "default_cache_dir",
    "hemisphere_directions",
]
