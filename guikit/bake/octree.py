"""An octree over a triangle mesh, answering batched ray queries with numba kernels."""

from __future__ import annotations

import time
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass

import numba
import numpy as np
from numpy.typing import ArrayLike, NDArray

from guikit.bake import _build, _texel, _trace
from guikit.bake._validate import check_max_distance, check_mesh, check_rays

DEFAULT_LEAF_SIZE = 240
DEFAULT_MAX_DEPTH = 12
# hemisphere_access gathers the leaves within reach first when rays are
# shorter than this fraction of the octree's root cube.
GATHER_REACH = 0.125


@dataclass(frozen=True)
class OctreeStats:
    """Shape of a built octree.

    Attributes:
        node_count: Nodes in the tree, inner and leaf, empty octants not counted.
        leaf_count: Leaves among them.
        depth: Depth of the deepest leaf (the root is depth 0).
        triangles: Triangles in the tree (zero-area ones are left out).
        triangle_refs: Triangle references summed over leaves; a triangle that
            straddles cells is counted once per leaf.
        max_triangles_per_leaf: The fullest leaf.
        mean_triangles_per_leaf: triangle_refs / leaf_count.
        build_seconds: Wall time of the build.
    """

    node_count: int
    leaf_count: int
    depth: int
    triangles: int
    triangle_refs: int
    max_triangles_per_leaf: int
    mean_triangles_per_leaf: float
    build_seconds: float


@contextmanager
def _dynamic_schedule() -> Iterator[None]:
    """Hand the next parallel kernel's work to threads in small chunks, as they free up."""
    previous = numba.set_parallel_chunksize(_trace.CHUNK)
    try:
        yield
    finally:
        numba.set_parallel_chunksize(previous)


def triangle_normals(
    positions: NDArray[np.float64], indices: NDArray[np.int64]
) -> tuple[NDArray[np.float64], NDArray[np.bool_]]:
    """Unit normals (v1 - v0) x (v2 - v0) and a mask of the triangles with area.

    A triangle counts as zero-area when its cross product is zero or tiny
    against its longest edge (collinear corners), which rounding cannot turn
    into a usable normal.
    """
    v0 = positions[indices[:, 0]]
    e1 = positions[indices[:, 1]] - v0
    e2 = positions[indices[:, 2]] - v0
    cross = np.cross(e1, e2)
    length = np.linalg.norm(cross, axis=1)
    e3 = e2 - e1
    longest_sq = np.max(
        np.stack([np.einsum("ij,ij->i", e, e) for e in (e1, e2, e3)]), axis=0
    ) if len(indices) else np.zeros(0)
    valid = length > 1e-12 * longest_sq
    normals = np.zeros_like(cross)
    normals[valid] = cross[valid] / length[valid, None]
    return normals, valid


def _flatten(
    box: NDArray, child: NDArray, count: NDArray
) -> tuple[int, NDArray, NDArray]:
    """The inner nodes of the build in the traversal layout of `guikit.bake._trace`.

    Returns:
        (root reference, cbox, cref).
    """
    is_leaf = count >= 0
    inner_ids = np.flatnonzero(~is_leaf)
    leaf_ids = np.flatnonzero(is_leaf)
    ref = np.empty(len(count), np.int32)
    ref[inner_ids] = np.arange(len(inner_ids), dtype=np.int32)
    ref[leaf_ids] = ~np.arange(len(leaf_ids), dtype=np.int32)
    children = child[inner_ids]
    # An empty octant's box lies at +inf on every axis: no ray enters it.
    cbox = np.full((len(inner_ids), 6, 8), np.inf, np.float32)
    rows, octants = np.nonzero(children >= 0)
    cbox[rows, :, octants] = box[children[rows, octants]]
    cref = np.zeros((len(inner_ids), 8), np.int32)
    cref[rows, octants] = ref[children[rows, octants]]
    return int(ref[0]), cbox, cref


def _leaf_blocks(
    v0: NDArray, v1: NDArray, v2: NDArray, slot_tri: NDArray, start: NDArray, count: NDArray,
    pad: float,
) -> tuple[NDArray, NDArray, NDArray, NDArray, NDArray, NDArray]:
    """Pack each leaf's triangles into blocks of eight for the SIMD triangle test.

    A leaf's triangles are first ordered so that each block is spatially
    compact (`guikit.bake._build.order_leaf_slots`), and each block gets its
    bounding box: a ray tests a leaf's block boxes eight at a time and only the
    blocks it enters.

    Args:
        v0, v1, v2: Triangle corners, float64.
        slot_tri: Triangle of each leaf slot, leaves one after another.
        start, count: Each leaf's range in slot_tri (leaves in build order).
        pad: Block boxes are grown by this much on every side (as node boxes).

    Returns:
        (tri, block_start, block_count, block_tri, leaf_chunk, lbox): tri is
        B x 12 x 8 float32 (v0, v1, v2, Ng = (v1 - v0) x (v2 - v0)); block_tri
        maps slot 8 * b + j to a triangle, -1 for padding; lbox is C x 6 x 8
        float32, the boxes of eight consecutive blocks of a leaf side by side
        (planes as the nodes' `cbox`, +inf past the leaf's last block), and
        leaf l's blocks 8 k .. 8 k + 7 have chunk leaf_chunk[l] + k.
    """
    slot_tri = slot_tri.copy()
    centroid = (v0 + v1 + v2) / 3.0
    _build.order_leaf_slots(centroid, slot_tri, start.astype(np.int64),
                            count.astype(np.int64), 8)
    blocks = (count + 7) // 8
    block_start = np.zeros(len(count), np.int32)
    np.cumsum(blocks[:-1], out=block_start[1:])
    n_blocks = int(blocks.sum())
    block_tri = np.full(8 * n_blocks, -1, np.int32)
    # Leaves' slots need not lie in leaf order in slot_tri: go by rank in leaf.
    before = np.zeros(len(count), np.int64)
    np.cumsum(count[:-1], out=before[1:])
    total = int(count.sum())
    rank = np.arange(total) - np.repeat(before, count)
    block_tri[8 * np.repeat(block_start, count) + rank] = slot_tri[np.repeat(start, count) + rank]
    used = block_tri >= 0
    rows = np.zeros((8 * n_blocks, 12), np.float32)
    a, b, c = v0[block_tri[used]], v1[block_tri[used]], v2[block_tri[used]]
    rows[used, 0:3] = a
    rows[used, 3:6] = b
    rows[used, 6:9] = c
    # The normal from float64 corners, so it is as good as float32 can hold.
    rows[used, 9:12] = np.cross(b - a, c - a)
    tri = np.ascontiguousarray(rows.reshape(n_blocks, 8, 12).transpose(0, 2, 1))
    leaf_chunk, lbox = _block_boxes(v0, v1, v2, block_tri, block_start, blocks, pad)
    return tri, block_start, blocks.astype(np.int32), block_tri, leaf_chunk, lbox


def _block_boxes(
    v0: NDArray, v1: NDArray, v2: NDArray, block_tri: NDArray, block_start: NDArray,
    blocks: NDArray, pad: float,
) -> tuple[NDArray, NDArray]:
    """Each block's padded bounding box, eight blocks of a leaf to a chunk (see _leaf_blocks)."""
    n_blocks = len(block_tri) // 8
    ids = block_tri.reshape(n_blocks, 8)
    safe = np.maximum(ids, 0)
    corners = np.stack([v0[safe], v1[safe], v2[safe]], axis=2)  # B x 8 x 3 corners x 3
    used = (ids >= 0)[:, :, None, None]
    lo = np.where(used, corners, np.inf).min(axis=(1, 2)) - pad
    hi = np.where(used, corners, -np.inf).max(axis=(1, 2)) + pad
    lo32, hi32 = lo.astype(np.float32), hi.astype(np.float32)
    # float32 rounding must never shrink a box.
    lo32 = np.where(lo32 > lo, np.nextafter(lo32, np.float32(-np.inf)), lo32)
    hi32 = np.where(hi32 < hi, np.nextafter(hi32, np.float32(np.inf)), hi32)
    chunks = (blocks + 7) // 8
    leaf_chunk = np.zeros(len(blocks), np.int32)
    np.cumsum(chunks[:-1], out=leaf_chunk[1:])
    lbox = np.full((max(1, int(chunks.sum())), 6, 8), np.inf, np.float32)
    leaf = np.repeat(np.arange(len(blocks)), blocks)
    rank = np.arange(n_blocks) - np.repeat(block_start, blocks)
    chunk = leaf_chunk[leaf] + rank // 8
    lane = rank % 8
    for k in range(3):
        lbox[chunk, k, lane] = lo32[:, k]
        lbox[chunk, 3 + k, lane] = hi32[:, k]
    return leaf_chunk, lbox


class Octree:
    """Octree of a triangle mesh for any-hit and nearest-hit ray queries.

    Each node splits its cell into eight octants; a node is a leaf when it holds
    fewer than `leaf_size` triangles or sits at `max_depth`. A triangle goes into
    every octant it overlaps, by an exact separating-axis triangle-box test.
    For traversal each node keeps the tight bounds of its contents, so rays
    skip the empty part of a cell. Zero-area triangles are left out: no ray
    can hit them.

    Ray queries take N x 3 origins and directions (any real dtype, computed in
    float32); directions need not be unit length, and distances are measured
    in multiples of the direction, as in Embree. They run on all cores.

    Args:
        positions: V x 3 vertex positions.
        indices: T x 3 vertex indices of triangles.
        leaf_size: A node with fewer triangles than this is a leaf.
        max_depth: Nodes at this depth are leaves whatever they hold (this ends
            the subdivision where many triangles meet at one point).

    Raises:
        ValueError: the mesh is malformed (see `guikit.bake.check_mesh`) or
            leaf_size / max_depth are below 1 / 0.
    """

    def __init__(
        self,
        positions: ArrayLike,
        indices: ArrayLike,
        *,
        leaf_size: int = DEFAULT_LEAF_SIZE,
        max_depth: int = DEFAULT_MAX_DEPTH,
    ) -> None:
        if leaf_size < 1:
            raise ValueError(f"leaf_size must be at least 1, got {leaf_size}")
        if max_depth < 0:
            raise ValueError(f"max_depth must be at least 0, got {max_depth}")
        started = time.perf_counter()
        points, faces = check_mesh(positions, indices)
        _, valid = triangle_normals(points, faces)
        self._tri_ids = np.flatnonzero(valid).astype(np.int32)
        faces = faces[valid]
        self._n_triangles = len(faces)
        if len(faces) == 0:
            self._empty = True
            self._stats = OctreeStats(0, 0, 0, 0, 0, 0, 0.0, time.perf_counter() - started)
            return
        self._empty = False
        self._build(points, faces, leaf_size, max_depth)
        self._stats = self._measure(time.perf_counter() - started)

    def _build(
        self, points: NDArray, faces: NDArray, leaf_size: int, max_depth: int
    ) -> None:
        v0, v1, v2 = (np.ascontiguousarray(points[faces[:, k]]) for k in range(3))
        used = points[np.unique(faces)]
        lo, hi = used.min(axis=0), used.max(axis=0)
        centre = 0.5 * (lo + hi)
        # A cube keeps the octants' proportions even; the margin keeps
        # triangles on the bounding box faces strictly inside the root.
        half = 0.5 * float(np.max(hi - lo)) * (1.0 + 1e-6) + 1e-12
        root_lo = centre - half
        root_hi = centre + half
        pad = 1e-5 * (2.0 * half) + 1e-7 * float(np.max(np.abs(used)))
        self._extent = 2.0 * half
        box, child, start, count, depth, slot_tri = _build.build_octree(
            v0, v1, v2, root_lo, root_hi, leaf_size, max_depth, pad
        )
        self._count, self._depth = count, depth
        self._stack = _trace.stack_size(int(depth.max()))
        self._root, self._cbox, self._cref = _flatten(box, child, count)
        leaves = count >= 0
        (self._tri, self._leaf_start, self._leaf_count, block_tri, self._leaf_chunk,
         self._lbox) = _leaf_blocks(v0, v1, v2, slot_tri, start[leaves], count[leaves], pad)
        self._slot_ids = np.where(block_tri >= 0, self._tri_ids[np.maximum(block_tri, 0)], -1)

    def _measure(self, seconds: float) -> OctreeStats:
        leaves = self._count >= 0
        per_leaf = self._count[leaves]
        return OctreeStats(
            node_count=len(self._count),
            leaf_count=int(leaves.sum()),
            depth=int(self._depth[leaves].max()),
            triangles=self._n_triangles,
            triangle_refs=int(per_leaf.sum()),
            max_triangles_per_leaf=int(per_leaf.max()),
            mean_triangles_per_leaf=float(per_leaf.mean()),
            build_seconds=seconds,
        )

    def _layout(self) -> tuple:
        return (self._root, self._cbox, self._cref, self._leaf_start, self._leaf_count,
                self._leaf_chunk, self._lbox, self._tri)

    @property
    def stats(self) -> OctreeStats:
        """Node count, depth, triangles per leaf and build time."""
        return self._stats

    def intersects(
        self, origins: ArrayLike, directions: ArrayLike, max_distance: ArrayLike = np.inf
    ) -> NDArray[np.bool_]:
        """Whether each ray hits a triangle at a distance 0 < t <= max_distance.

        Args:
            origins: N x 3 ray origins.
            directions: N x 3 ray directions.
            max_distance: One number for all rays or N numbers, in multiples of
                the direction's length; inf for no limit.

        Returns:
            N bools, True where the ray is blocked.

        Raises:
            ValueError: shapes do not match or max_distance is NaN.
        """
        o, d = check_rays(origins, directions)
        tmax = check_max_distance(max_distance, len(o))
        out = np.zeros(len(o), np.bool_)
        if len(o) and not self._empty:
            with _dynamic_schedule():
                _trace.occluded(*self._layout(), o, d, tmax, out, self._stack)
        return out

    def first_hit(
        self, origins: ArrayLike, directions: ArrayLike
    ) -> tuple[NDArray[np.float32], NDArray[np.int32]]:
        """Distance to and index of the nearest triangle each ray hits (t > 0).

        Args:
            origins: N x 3 ray origins.
            directions: N x 3 ray directions.

        Returns:
            (distance, triangle): N float32 distances in multiples of the
            direction's length (inf on a miss) and N int32 indices into the
            mesh's triangles (-1 on a miss).

        Raises:
            ValueError: shapes do not match.
        """
        o, d = check_rays(origins, directions)
        distance = np.full(len(o), np.inf, np.float32)
        triangle = np.full(len(o), -1, np.int32)
        if len(o) and not self._empty:
            slot = np.empty(len(o), np.int32)
            with _dynamic_schedule():
                _trace.nearest(*self._layout(), o, d, distance, slot, self._stack)
            hit = slot >= 0
            triangle[hit] = self._slot_ids[slot[hit]]
        return distance, triangle

    def hemisphere_access(
        self, origins: ArrayLike, normals: ArrayLike, keys: ArrayLike, *, rays: int,
        seed: int = 0, max_distance: float = np.inf, cosine: bool = False,
    ) -> NDArray[np.float32]:
        """Fraction of `rays` directions over each normal's hemisphere that hit nothing.

        The directions are made inside the kernel (see `guikit.bake._texel`):
        a stratified lattice shifted by random numbers drawn from (seed, key),
        so point i's result depends on its key, not on the batch it is in.

        Args:
            origins: N x 3 ray origins.
            normals: N x 3 unit normals.
            keys: N non-negative integers naming the points (texel indices).
            rays: Directions per point.
            seed: Seed of the random shifts.
            max_distance: Hits farther than this do not count.
            cosine: Cosine-weighted instead of uniform directions.

        Returns:
            N float32 values in [0, 1].
        """
        o = np.ascontiguousarray(origins, dtype=np.float64).reshape(-1, 3)
        n = np.ascontiguousarray(normals, dtype=np.float64).reshape(-1, 3)
        ids = np.ascontiguousarray(keys, dtype=np.int64).reshape(-1)
        if not (len(o) == len(n) == len(ids)):
            raise ValueError(f"origins ({len(o)}), normals ({len(n)}) and keys ({len(ids)}) "
                             "differ in length")
        out = np.ones(len(o), np.float32)
        if len(o) and not self._empty:
            # Gathering the leaves in reach pays when a ray reaches a small part
            # of the scene.
            gather = float(max_distance) < GATHER_REACH * self._extent
            with _dynamic_schedule():
                _texel.texel_access(*self._layout(), o, n, ids, int(rays), np.uint64(seed),
                                    np.float32(max_distance), bool(cosine), gather, out,
                                    self._stack)
        return out
