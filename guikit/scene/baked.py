"""Per-vertex ambient access for mode "baked", from the octree baker (guikit.bake)."""

from __future__ import annotations

import logging
import os

import numpy as np

from guikit.extras import missing_extra
from guikit.scene.params import MODES
from guikit.scene.scene import Scene

log = logging.getLogger(__name__)
_warned_missing = False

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


NEEDS_BAKER = ("baked", "aomap")
"""The AO modes whose maps the octree baker (numba) makes."""


def baked_mode_missing() -> str | None:
    """None when mode "baked" can run, else one line naming the extra to install (numba)."""
    return missing_extra("numba", 'AO mode "baked"')


def available_modes() -> tuple[str, ...]:
    """The AO modes this install can run: `MODES`, less the baked ones ("baked", "aomap")
    without the bake extra.

    The first call that finds "baked" missing logs the reason once.
    """
    global _warned_missing
    message = baked_mode_missing()
    if message is None:
        return MODES
    if not _warned_missing:
        _warned_missing = True
        log.warning("%s; skipping that mode", message)
    return tuple(mode for mode in MODES if mode not in NEEDS_BAKER)


__all__ = ["BAKE_RAYS", "available_modes", "bake_scene_access", "baked_mode_missing"]
