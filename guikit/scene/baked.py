"""Per-vertex ambient access for mode "baked", from the octree baker (guikit.bake)."""

from __future__ import annotations

import os

import numpy as np

from guikit.scene.scene import Scene

BAKE_RAYS = 64
"""Rays per triangle (the seed's demo casts 32; the floor's large cells want more)."""


def bake_scene_access(scene: Scene, radius: float, *, rays: int = BAKE_RAYS,
                      cache_dir: str | os.PathLike[str] | None = None) -> np.ndarray:
    """Uniform-hemisphere access per vertex of `scene.merged`, rays as long as `radius`.

    The result is cached on disk by content hash (guikit.bake.cached_bake), so
    only the first run pays for the bake.

    Args:
        scene: the scene; all its objects occlude each other.
        radius: ray length, the same occlusion radius the screen-space modes use.
        rays: rays per triangle.
        cache_dir: where bakes are cached (default: the user cache folder).

    Returns:
        float32 (V,) access in [0, 1].
    """
    from guikit.bake import cached_bake

    mesh = scene.merged
    return cached_bake(mesh.positions, mesh.indices.astype(np.int64), rays=rays,
                       max_distance=float(radius), seed=0, weighting="uniform",
                       cache_dir=cache_dir)


__all__ = ["BAKE_RAYS", "bake_scene_access"]
