"""One ambient-occlusion texture map for the whole scene: a UV atlas and its bake.

Every object's own UV layout (see `guikit.scene.geometry`) is scaled into a
rectangle of one square atlas (the largest in a corner, the others in
shelves beside and above it, GUTTER_TEXELS apart), so the merged scene has
non-overlapping UVs and one `guikit.bake.bake_texture_ao` call bakes every
object with every other one as occluder (the floor's part shows the
columns' contact shadows). The
floor gets the texel density its size allows; the smaller objects get
DETAIL_DENSITY times more texels per unit of area, since their AO varies
over shorter distances.

Pure numpy; the bake imports guikit.bake (numba) only when it runs.
"""

from __future__ import annotations

import math
import os
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from guikit.scene.geometry import Mesh
from guikit.scene.scene import Scene

ATLAS_SIZE = 1024
"""Texels on a side of the scene's AO map."""
ATLAS_RAYS = 64
"""Rays per texel."""
GUTTER_TEXELS = 6
"""Texels kept free between two charts (the bake dilates PADDING of them)."""
PADDING = 3
DETAIL_DENSITY = 2.0
"""Texels per unit area on everything but the floor, relative to the floor."""


@dataclass(frozen=True)
class Chart:
    """Where one object's UV square went in the atlas: atlas = offset + uv * scale.

    Attributes:
        name: The object's name.
        offset: (2,) atlas position of the object's UV origin.
        scale: (2,) atlas units per unit of the object's own UV.
    """

    name: str
    offset: tuple[float, float]
    scale: tuple[float, float]


def _uvs_of(mesh: Mesh) -> np.ndarray:
    """The mesh's UVs (charted meshes have them: the caller checked)."""
    if mesh.uvs is None:
        raise ValueError(f"{mesh!r} has no UVs to lay out an AO map with")
    return mesh.uvs


def _chart_size(mesh: Mesh) -> tuple[np.ndarray, np.ndarray]:
    """(uv lower corner, world size of the chart's UV bounds) of a mesh's own layout."""
    uv = _uvs_of(mesh).astype(np.float64)
    lo, hi = uv.reshape(-1, 2).min(axis=0), uv.reshape(-1, 2).max(axis=0)
    p = mesh.triangles().astype(np.float64)
    area_3d = 0.5 * np.linalg.norm(np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]), axis=1).sum()
    e1, e2 = uv[:, 1] - uv[:, 0], uv[:, 2] - uv[:, 0]
    area_uv = 0.5 * np.abs(e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0]).sum()
    world_per_uv = math.sqrt(area_3d / max(area_uv, 1e-12))
    return lo, (hi - lo) * world_per_uv


class _Shelves:
    """Rows of rectangles filling a region left to right, bottom to top."""

    def __init__(self, x0: float, y0: float, x1: float, y1: float, gutter: float) -> None:
        self.x0, self.x1, self.y1, self.gutter = x0, x1, y1, gutter
        self.x, self.y, self.height = x0, y0, 0.0

    def place(self, w: float, h: float) -> tuple[float, float] | None:
        """Lower-left corner for a w x h rectangle, or None when the region is full."""
        if self.x + w > self.x1 + 1e-12:
            self.x, self.y, self.height = self.x0, self.y + self.height + self.gutter, 0.0
        if self.x + w > self.x1 + 1e-12 or self.y + h > self.y1 + 1e-12:
            return None
        corner = (self.x, self.y)
        self.x += w + self.gutter
        self.height = max(self.height, h)
        return corner


def _pack(sizes: np.ndarray, gutter: float) -> np.ndarray | None:
    """Place rectangles (N x 2 widths, heights) apart in the unit square, or None.

    The largest goes in the lower-left corner; the others, tallest first, fill
    shelves in the column to its right and then the strip above it.
    """
    corners = np.zeros_like(sizes)
    first = int(np.argmax(sizes[:, 0] * sizes[:, 1]))
    w0, h0 = sizes[first]
    if w0 + 2 * gutter > 1.0 or h0 + 2 * gutter > 1.0:
        return None
    corners[first] = (gutter, gutter)
    regions = [_Shelves(2 * gutter + w0, gutter, 1.0 - gutter, 1.0 - gutter, gutter),
               _Shelves(gutter, 2 * gutter + h0, gutter + w0, 1.0 - gutter, gutter)]
    for i in np.argsort(-sizes[:, 1], kind="stable"):
        if i == first:
            continue
        for region in regions:
            corner = region.place(*sizes[i])
            if corner is not None:
                corners[i] = corner
                break
        else:
            return None
    return corners


def scene_atlas(scene: Scene, size: int = ATLAS_SIZE) -> tuple[np.ndarray, list[Chart]]:
    """Per-corner UVs of `scene.merged` packing every object into one square atlas.

    Args:
        scene: Its objects must all have UVs (every generator and the knot do).
        size: The map's side in texels (sets the gutter's width in UV units).

    Returns:
        (float32 (T, 3, 2) atlas UVs, one Chart per object).

    Raises:
        ValueError: an object without UVs, named.
    """
    missing = [o.name for o in scene.objects if o.mesh.uvs is None]
    if missing:
        raise ValueError(f"scene object {missing[0]!r} has no UVs: cannot place it in the "
                         "AO atlas")
    los, extents = zip(*(_chart_size(o.mesh) for o in scene.objects), strict=True)
    density = np.array([1.0 if o.name == "floor" else math.sqrt(DETAIL_DENSITY)
                        for o in scene.objects])
    world = np.array(extents) * density[:, None]
    gutter = GUTTER_TEXELS / size
    # The largest scale at which the shelves still fit, by bisection.
    low, high = 0.0, 1.0 / world.max()
    for _ in range(40):
        middle = 0.5 * (low + high)
        if _pack(world * middle, gutter) is None:
            high = middle
        else:
            low = middle
    corners = _pack(world * low, gutter)
    if corners is None:  # even the gutters alone overflow the map
        raise ValueError(f"{len(scene.objects)} objects do not fit an AO map of {size} texels "
                         f"with {GUTTER_TEXELS}-texel gutters between them")
    charts, parts = [], []
    for obj, lo, extent, corner in zip(scene.objects, los, world * low, corners, strict=True):
        uv = _uvs_of(obj.mesh).astype(np.float64)
        span = uv.reshape(-1, 2).max(axis=0) - lo
        scale = extent / np.maximum(span, 1e-12)
        offset = corner - lo * scale
        charts.append(Chart(obj.name, tuple(offset), tuple(scale)))
        parts.append(offset + uv * scale)
    return np.concatenate(parts).astype(np.float32), charts


def bake_scene_aomap(scene: Scene, radius: float, *, size: int = ATLAS_SIZE,
                     rays: int = ATLAS_RAYS, cache_dir: str | os.PathLike[str] | None = None,
                     progress: Callable[[int, int], None] | None = None) -> np.ndarray:
    """The scene's AO map: uniform-hemisphere access per atlas texel, rays `radius` long.

    Cached on disk by content hash (guikit.bake.cached_texture_bake), so only
    the first run pays for the bake.

    Returns:
        float32 (size, size); row i is v = (i + 0.5) / size, as glTexImage2D reads it.
    """
    from guikit.bake import cached_texture_bake

    uvs, _ = scene_atlas(scene, size)
    mesh = scene.merged
    return cached_texture_bake(mesh.positions, mesh.indices.astype(np.int64), uvs,
                               size=size, rays=rays, max_distance=float(radius), seed=0,
                               padding=PADDING, name="scene", cache_dir=cache_dir,
                               progress=progress)


def split_uv_seams(mesh: Mesh, uvs: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Vertices for drawing with per-vertex UVs: one per distinct (vertex, UV) pair.

    Args:
        mesh: The mesh.
        uvs: (T, 3, 2) per-corner UVs (e.g. from `scene_atlas`).

    Returns:
        (source vertex of each new vertex (V',), its UV (V', 2) float32,
        new indices (T, 3) uint32). Positions, normals and any per-vertex
        data are taken from `mesh` through the source array.
    """
    corner_vertex = mesh.indices.astype(np.int64).reshape(-1)
    keys = np.column_stack([corner_vertex.astype(np.float64),
                            np.asarray(uvs, np.float64).reshape(-1, 2)])
    unique, inverse = np.unique(keys, axis=0, return_inverse=True)
    source = unique[:, 0].astype(np.int64)
    return source, unique[:, 1:].astype(np.float32), inverse.reshape(-1, 3).astype(np.uint32)


__all__ = ["ATLAS_RAYS", "ATLAS_SIZE", "Chart", "bake_scene_aomap", "scene_atlas",
           "split_uv_seams"]
