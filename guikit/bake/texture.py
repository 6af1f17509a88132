"""Ambient occlusion baked into a texture map, as xNormal bakes it, through the octree.

Every texel whose centre lies in a triangle's UV triangle becomes a surface
point (the barycentric mix of the triangle's corners) with a normal (its
triangle's, or the barycentric mix of given vertex normals); `rays`
directions over that normal's hemisphere (a randomly shifted stratified
lattice, see `guikit.bake._texel`) start 0.001 above the surface and the
texel's access is the fraction that hit nothing within max_distance, cast by
the same any-hit walk and triangle test as the per-vertex bake. Texels in no triangle are
then filled by dilation, `padding` rings deep, so bilinear filtering at a
chart's border shows no seam; texels beyond that are 1 (open).
"""

from __future__ import annotations

import warnings
from collections.abc import Callable

import numpy as np
from numpy.typing import ArrayLike, NDArray

from guikit.bake import _texel, uvmap
from guikit.bake._memory import memory_shortfall
from guikit.bake._validate import check_finite, check_mesh
from guikit.bake.ao import ORIGIN_OFFSET, BakeWarning, check_bake_parameters
from guikit.bake.octree import Octree, triangle_normals
from guikit.bake.sampling import Weighting

Progress = Callable[[int, int], None]
Occluders = tuple[ArrayLike, ArrayLike]

MAX_TEXTURE_SIZE = 16384
"""The largest map side: what GL implementations commonly accept as a texture."""
BYTES_PER_TEXEL = 32
"""Memory a bake holds per texel at its peak (map, owner, weights, dilation)."""
BATCH_TEXELS = 65536
"""Texels per kernel call: how often progress is told."""
TILE = 16
"""Texels are baked in square tiles of TILE x TILE, tile after tile: neighbouring
texels cast nearly the same rays through the same leaves, so a thread's work
item (a quarter tile, see `guikit.bake._texel.TEXEL_BLOCK`) stays in cache."""
# UVs this far outside [0, 1] count as on the border (exporters round).
_UV_SLACK = 1e-6


def check_texture_size(size: object) -> int:
    """Return `size` as an int, or raise ValueError naming it.

    Raises:
        ValueError: not a positive integer, above MAX_TEXTURE_SIZE, or a map
            that would not fit in the memory available now.
    """
    if isinstance(size, bool) or not isinstance(size, (int, np.integer)) or size < 1:
        raise ValueError(f"size must be a positive integer, got {size!r}")
    size = int(size)
    if size > MAX_TEXTURE_SIZE:
        raise ValueError(f"size {size} is larger than the largest map, {MAX_TEXTURE_SIZE}")
    shortfall = memory_shortfall(size * size * BYTES_PER_TEXEL, f"size {size}")
    if shortfall is not None:
        raise ValueError(shortfall)
    return size


def tile_order(texels: NDArray[np.int64], size: int) -> NDArray[np.int64]:
    """Flat texel indices sorted tile by tile (TILE x TILE squares), rows within a tile.

    The order paces nothing but the caches: a texel's rays depend on the seed
    and its own index, so the map is the same in any order.
    """
    row, column = np.divmod(texels, size)
    tiles_across = -(-size // TILE)
    tile = (row // TILE) * tiles_across + column // TILE
    return texels[np.argsort(tile, kind="stable")]


def corner_uvs(uvs: ArrayLike | None, faces: NDArray[np.int64], n_vertices: int,
               name: str) -> NDArray[np.float64]:
    """The UV of every triangle corner, T x 3 x 2, from per-vertex or per-corner UVs.

    Args:
        uvs: V x 2 (one UV per vertex) or T x 3 x 2 (per corner, as OBJ's
            ``vt`` indices give them, which allows seams).
        faces: T x 3 vertex indices.
        n_vertices: V.
        name: The mesh's name, for errors.

    Raises:
        ValueError: no UVs, the wrong shape, NaN or infinite values, or a UV
            outside [0, 1] (naming the mesh, triangle and corner).
    """
    if uvs is None:
        raise ValueError(f"{name} has no UVs: a texture bake needs texture coordinates "
                         "(OBJ 'vt' in its faces)")
    array = np.asarray(uvs, dtype=np.float64)
    if array.shape == (n_vertices, 2):
        corners = array[faces]
    elif array.shape == (len(faces), 3, 2):
        corners = array
    else:
        raise ValueError(f"{name}: uvs must have shape ({n_vertices}, 2) per vertex or "
                         f"({len(faces)}, 3, 2) per corner, got {array.shape}")
    for bad, what in ((np.isnan(corners), "has no UV (NaN)"),
                      (np.isinf(corners), "has an infinite UV"),
                      ((corners < -_UV_SLACK) | (corners > 1 + _UV_SLACK),
                       "has a UV outside [0, 1]")):
        if bad.any():
            t, c, _ = (int(i) for i in np.argwhere(bad)[0])
            u, v = corners[t, c]
            raise ValueError(f"{name}: triangle {t} corner {c} {what}: ({u:g}, {v:g}); the "
                             "map needs every triangle inside the unit square (UVs are not "
                             "wrapped)")
    return np.clip(corners, 0.0, 1.0)


def _interpolated_normals(normals: ArrayLike, faces: NDArray, owner: NDArray,
                          bary: NDArray, n_vertices: int, name: str) -> NDArray:
    array = np.asarray(normals, dtype=np.float64)
    if array.shape != (n_vertices, 3):
        raise ValueError(f"{name}: normals must have shape ({n_vertices}, 3), got "
                         f"{array.shape}")
    try:
        check_finite("normals", array)
    except ValueError as exc:
        raise ValueError(f"{name}: {exc}") from None
    corners = array[faces[owner]]
    mixed = ((1.0 - bary[:, 0] - bary[:, 1])[:, None] * corners[:, 0]
             + bary[:, 0, None] * corners[:, 1] + bary[:, 1, None] * corners[:, 2])
    length = np.linalg.norm(mixed, axis=1, keepdims=True)
    if not np.all(length > 1e-12):
        raise ValueError(f"{name}: normals are zero or cancel out inside a triangle")
    return mixed / length


class TexelSamples:
    """The texels a mesh covers in UV space, each with its surface point and normal.

    Attributes:
        size: The map's side.
        texel: N flat texel indices (row * size + column) of covered texels.
        points: N x 3 float64 surface points.
        normals: N x 3 float64 unit normals (the hemisphere's axis).
        offsets: N x 3 float64 origins: points lifted along the triangle's
            own normal, so a ray never starts below its triangle.
    """

    def __init__(self, points: ArrayLike, faces: ArrayLike, uvs: ArrayLike | None, size: int,
                 *, normals: ArrayLike | None = None, name: str = "mesh") -> None:
        positions, tris = check_mesh(points, faces)
        self.size = check_texture_size(size)
        corners = corner_uvs(uvs, tris, len(positions), name)
        face_normal, has_area = triangle_normals(positions, tris)
        uv_px = corners * self.size
        e1 = uv_px[:, 1] - uv_px[:, 0]
        e2 = uv_px[:, 2] - uv_px[:, 0]
        uv_area = e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0]
        longest = np.max(np.stack([np.sum(e * e, axis=1) for e in (e1, e2, e2 - e1)]),
                         axis=0) if len(tris) else np.zeros(0)
        flat_uv = has_area & ~(np.abs(uv_area) > 1e-12 * longest)
        self._report(name, flat_uv, has_area)
        owner = np.full((self.size, self.size), -1, np.int32)
        bary = np.zeros((self.size, self.size, 2), np.float32)
        margin = np.zeros((self.size, self.size), np.float32)
        overlaps, first, second = uvmap.rasterize(uv_px, flat_uv | ~has_area, owner, bary,
                                                  margin)
        if overlaps:
            warnings.warn(f"{name}: triangles overlap in UV space on {overlaps} texel(s) "
                          f"(first: triangles {first} and {second}); each such texel shows "
                          "one of them", BakeWarning, stacklevel=3)
        self.texel = tile_order(np.flatnonzero(owner >= 0), self.size)
        tri = owner.ravel()[self.texel]
        w = bary.reshape(-1, 2)[self.texel].astype(np.float64)
        a, b, c = (positions[tris[tri, k]] for k in range(3))
        self.points = (1.0 - w[:, 0] - w[:, 1])[:, None] * a + w[:, :1] * b + w[:, 1:] * c
        own = face_normal[tri]
        self.normals = own if normals is None else _interpolated_normals(
            normals, tris, tri, w, len(positions), name)
        self.offsets = self.points + ORIGIN_OFFSET * own

    @staticmethod
    def _report(name: str, flat_uv: NDArray, has_area: NDArray) -> None:
        count = int(np.count_nonzero(flat_uv))
        if count:
            first = int(np.flatnonzero(flat_uv)[0])
            warnings.warn(f"{name}: {count} triangle(s) have zero area in UV space (first: "
                          f"triangle {first}); they get no texels but still occlude",
                          BakeWarning, stacklevel=4)

    def __len__(self) -> int:
        return len(self.texel)

    def subset(self, which: slice | NDArray) -> TexelSamples:
        """The samples `which` selects (a slice or index array; slices give views)."""
        part = object.__new__(TexelSamples)
        part.size = self.size
        for name in ("texel", "points", "normals", "offsets"):
            setattr(part, name, getattr(self, name)[which])
        return part


def check_occluders(occluders: object) -> tuple[NDArray, NDArray] | None:
    """`occluders` as a checked (positions, indices) pair, or None.

    Raises:
        ValueError: not a pair (naming what it is), or a malformed mesh.
    """
    if occluders is None:
        return None
    if not isinstance(occluders, (tuple, list)) or len(occluders) != 2:
        what = (f"a {type(occluders).__name__} of {len(occluders)}"
                if isinstance(occluders, (tuple, list)) else f"{type(occluders).__name__}")
        raise ValueError(f"occluders must be a (positions, indices) pair, got {what}")
    try:
        return check_mesh(*occluders)
    except ValueError as exc:
        raise ValueError(f"occluders: {exc}") from None


def _occluder_tree(positions: NDArray, faces: NDArray, occluders: Occluders | None
                   ) -> Octree:
    checked = check_occluders(occluders)
    if checked is None:
        return Octree(positions, faces)
    other_points, other_faces = checked
    return Octree(np.vstack([positions, other_points]),
                  np.vstack([faces, other_faces + len(positions)]))


def bake_texture_ao(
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
    occluders: Occluders | None = None,
    weighting: Weighting = "uniform",
    name: str = "mesh",
    progress: Progress | None = None,
) -> NDArray[np.float32]:
    """A size x size map of ambient access over the mesh's UV layout.

    Args:
        vertices: V x 3 positions.
        faces: T x 3 vertex indices.
        uvs: V x 2 per vertex or T x 3 x 2 per triangle corner, every value
            in [0, 1] (they are not wrapped: a UV outside raises).
        size: The map's side in texels.
        rays: Rays per texel.
        max_distance: Hits farther than this do not occlude; None: no limit.
        seed: Seed of the directions; the same seed gives the same map.
        padding: Rings of texels around the covered ones filled by dilation.
        normals: Optional V x 3 vertex normals, interpolated per texel for
            the hemisphere (rays below the triangle can then hit the mesh
            itself, as in xNormal); None uses each triangle's own normal.
        occluders: Another mesh, (positions, indices), that occludes but
            gets no texels: the rest of the scene when baking one object.
        weighting: "uniform" over the hemisphere or "cosine".
        name: The mesh's name in errors and warnings.
        progress: Called as progress(texels_done, texels_total) per batch.

    Returns:
        float32 (size, size), row i at v = (i + 0.5) / size, column j at
        u = (j + 0.5) / size; 1 is open, 0 enclosed.

    Raises:
        ValueError: no UVs (naming the mesh), UVs of the wrong shape or
            outside [0, 1], a bad size (naming it), a malformed mesh, or bad
            parameters. Overlapping and zero-area UV triangles are reported
            as BakeWarning.
    """
    limit = check_bake_parameters(rays, max_distance, weighting, seed)
    if isinstance(padding, bool) or not isinstance(padding, (int, np.integer)) or padding < 0:
        raise ValueError(f"padding must be a non-negative integer, got {padding!r}")
    samples = TexelSamples(vertices, faces, uvs, size, normals=normals, name=name)
    positions, tris = check_mesh(vertices, faces)
    access = sample_access(samples, _occluder_tree(positions, tris, occluders), rays=rays,
                           limit=limit, seed=seed, weighting=weighting, progress=progress)
    return fill_map(samples, access, padding)


def sample_access(samples: TexelSamples, tree: Octree, *, rays: int, limit: float, seed: int,
                  weighting: Weighting, progress: Progress | None = None
                  ) -> NDArray[np.float32]:
    """Fraction of each sample's rays that escape, cast through `tree`, batch by batch.

    Batches only pace the progress calls: each texel's rays depend on the
    seed and its texel index alone.
    """
    access = np.empty(len(samples), np.float32)
    for first in range(0, len(samples), BATCH_TEXELS):
        last = min(len(samples), first + BATCH_TEXELS)
        access[first:last] = tree.hemisphere_access(
            samples.offsets[first:last], samples.normals[first:last],
            samples.texel[first:last], rays=rays, seed=seed, max_distance=limit,
            cosine=weighting == "cosine")
        if progress is not None:
            progress(last, len(samples))
    if progress is not None and len(samples) == 0:
        progress(0, 0)
    return access


def fill_map(samples: TexelSamples, access: NDArray, padding: int) -> NDArray[np.float32]:
    """The map: covered texels' access, `padding` rings dilated, the rest 1."""
    size = samples.size
    flat = np.ones(size * size, np.float32)
    known = np.zeros(size * size, np.bool_)
    flat[samples.texel] = access
    known[samples.texel] = True
    values = flat.reshape(size, size)
    uvmap.dilate(values, known.reshape(size, size), int(padding))
    return values


def texture_rays(samples: TexelSamples, rays: int, seed: int = 0,
                 weighting: Weighting = "uniform") -> tuple[NDArray, NDArray]:
    """All the rays a texture bake casts, float32 origins and directions (N * rays x 3).

    For benchmarks and tests: Embree given these rays answers what the bake's
    kernel computes without storing them.
    """
    directions = np.empty((len(samples) * rays, 3), np.float32)
    _texel.texel_directions(samples.normals, samples.texel.astype(np.int64), int(rays),
                            np.uint64(seed), weighting == "cosine", directions)
    origins = np.repeat(samples.offsets.astype(np.float32), rays, axis=0)
    return origins, directions


def map_to_image(access: NDArray) -> NDArray[np.uint8]:
    """An 8-bit grey RGB image of a map, v = 1 on the top row (as UV editors show it)."""
    grey = np.clip(np.rint(np.asarray(access)[::-1] * 255.0), 0, 255).astype(np.uint8)
    return np.repeat(grey[:, :, None], 3, axis=2)


def image_to_map(image: NDArray[np.uint8]) -> NDArray[np.float32]:
    """The map an image from `map_to_image` holds (its red channel, rows back to v up)."""
    return (np.asarray(image)[::-1, :, 0] / np.float32(255.0)).astype(np.float32)


__all__ = ["MAX_TEXTURE_SIZE", "TILE", "TexelSamples", "bake_texture_ao", "check_occluders",
           "check_texture_size", "corner_uvs", "fill_map", "image_to_map", "map_to_image",
           "sample_access", "texture_rays", "tile_order"]
