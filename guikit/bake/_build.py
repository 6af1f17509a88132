"""Numba kernels that build the octree: exact triangle-box overlap and subdivision.

The build runs single-threaded (it is a small part of a bake) and writes flat
arrays that the traversal kernels in `guikit.bake._trace` walk without any
Python objects. Node boxes are the *tight* bounds of what a cell holds (the
union of its triangles' bounding boxes clipped to the cell), not the cell
itself, so rays skip the empty part of every cell.
"""

from __future__ import annotations

import numpy as np
from numba import njit

# The box a triangle is tested against is grown by this fraction of its half
# size, so a triangle that merely touches a cell face lands in both cells
# despite rounding in the float64 SAT arithmetic.
_SAT_SLACK = 1e-9
# Stacked, duplicated or coplanar triangles that no plane separates would
# otherwise be copied into every octant they touch down to max_depth (60
# identical quads made 98,089 nodes and 2.9 M references). So a split that
# hands each of several children all of the node's triangles is undone (the
# node is a leaf), and a child that got all its parent's triangles while a sibling got
# fewer counts as a stalled split: after this many in a row it is a leaf.
# Allowing a few keeps a cluster of small triangles under a big one splitting.
MAX_STALLED_SPLITS = 3


@njit(cache=True, inline="always")
def _axis_separates(p0: float, p1: float, p2: float, radius: float) -> bool:
    lo = min(p0, min(p1, p2))
    hi = max(p0, max(p1, p2))
    return lo > radius or hi < -radius


@njit(cache=True)
def triangle_box_overlap(center, half, a, b, c) -> bool:
    """Akenine-Moller separating-axis test of a triangle against a box.

    Args:
        center: Box centre, 3 floats.
        half: Box half sizes, 3 floats.
        a, b, c: Triangle corners, 3 floats each.

    Returns:
        True when the closed triangle and the closed box share a point.
    """
    hx = half[0] * (1.0 + _SAT_SLACK)
    hy = half[1] * (1.0 + _SAT_SLACK)
    hz = half[2] * (1.0 + _SAT_SLACK)
    v0x, v0y, v0z = a[0] - center[0], a[1] - center[1], a[2] - center[2]
    v1x, v1y, v1z = b[0] - center[0], b[1] - center[1], b[2] - center[2]
    v2x, v2y, v2z = c[0] - center[0], c[1] - center[1], c[2] - center[2]
    # The three box face normals: the triangle's bounds against the box.
    if _axis_separates(v0x, v1x, v2x, hx):
        return False
    if _axis_separates(v0y, v1y, v2y, hy):
        return False
    if _axis_separates(v0z, v1z, v2z, hz):
        return False
    e0x, e0y, e0z = v1x - v0x, v1y - v0y, v1z - v0z
    e1x, e1y, e1z = v2x - v1x, v2y - v1y, v2z - v1z
    e2x, e2y, e2z = v0x - v2x, v0y - v2y, v0z - v2z
    # The nine cross products of box axes and triangle edges.
    for ex, ey, ez in ((e0x, e0y, e0z), (e1x, e1y, e1z), (e2x, e2y, e2z)):
        # axis = X cross e = (0, -ez, ey)
        r = hy * abs(ez) + hz * abs(ey)
        if _axis_separates(
            -ez * v0y + ey * v0z, -ez * v1y + ey * v1z, -ez * v2y + ey * v2z, r
        ):
            return False
        # axis = Y cross e = (ez, 0, -ex)
        r = hx * abs(ez) + hz * abs(ex)
        if _axis_separates(ez * v0x - ex * v0z, ez * v1x - ex * v1z, ez * v2x - ex * v2z, r):
            return False
        # axis = Z cross e = (-ey, ex, 0)
        r = hx * abs(ey) + hy * abs(ex)
        if _axis_separates(
            -ey * v0x + ex * v0y, -ey * v1x + ex * v1y, -ey * v2x + ex * v2y, r
        ):
            return False
    # The triangle's own plane.
    nx = e0y * e1z - e0z * e1y
    ny = e0z * e1x - e0x * e1z
    nz = e0x * e1y - e0y * e1x
    dist = nx * v0x + ny * v0y + nz * v0z
    r = hx * abs(nx) + hy * abs(ny) + hz * abs(nz)
    return abs(dist) <= r


@njit(cache=True)
def _grow(arr, needed):
    """`arr`, or a copy at least twice as long once `needed` rows do not fit.

    One function for the int and the float arrays: numba compiles a version per
    argument type.
    """
    if needed <= arr.shape[0]:
        return arr
    size = max(needed, 2 * arr.shape[0])
    out = np.empty((size,) + arr.shape[1:], arr.dtype)  # noqa: RUF005 (numba has no star-unpacking)
    out[: arr.shape[0]] = arr
    return out


@njit(cache=True)
def _tight_bounds(tri_lo, tri_hi, tris, cell_lo, cell_hi):
    """Union of the triangles' bounding boxes, each clipped to the cell."""
    lo = np.full(3, np.inf)
    hi = np.full(3, -np.inf)
    for t in tris:
        for k in range(3):
            lo[k] = min(lo[k], max(tri_lo[t, k], cell_lo[k]))
            hi[k] = max(hi[k], min(tri_hi[t, k], cell_hi[k]))
    return lo, hi


@njit(cache=True, nogil=True)
def build_octree(v0, v1, v2, root_lo, root_hi, leaf_size, max_depth, pad):
    """Subdivide the root box until every leaf holds fewer than `leaf_size` triangles.

    A node also becomes a leaf at `max_depth`, when splitting it would give
    each of several children all of its triangles, or after MAX_STALLED_SPLITS splits in a
    row that each handed it all of its parent's triangles (no progress). That
    bounds the tree by the triangle count when triangles cannot be separated.

    Args:
        v0, v1, v2: Triangle corners, Tx3 float64.
        root_lo, root_hi: The root cell, 3 float64 each.
        leaf_size: A node with fewer triangles than this is a leaf.
        max_depth: A node at this depth is a leaf whatever it holds.
        pad: Tight node bounds are grown by this much on every side.

    Returns:
        (node_box Nx6 float32 tight bounds lo/hi, node_child Nx8 int32 child ids
        by octant with -1 for an empty octant, node_start N int32 and node_count
        N int32 giving a leaf's slice of `slot_tri` (count -1 for an inner
        node), node_depth N int32, slot_tri S int32 triangle ids in leaf order).
    """
    n_tri = v0.shape[0]
    tri_lo = np.minimum(np.minimum(v0, v1), v2)
    tri_hi = np.maximum(np.maximum(v0, v1), v2)

    # Triangle lists of nodes still to process live in one pool.
    pool = np.empty(max(16, 4 * n_tri), np.int32)
    pool[:n_tri] = np.arange(n_tri).astype(np.int32)
    pool_used = n_tri

    cap = 64
    node_box = np.empty((cap, 6), np.float32)
    node_child = np.full((cap, 8), -1, np.int32)
    node_start = np.zeros(cap, np.int32)
    node_count = np.full(cap, -1, np.int32)
    node_depth = np.zeros(cap, np.int32)
    node_stall = np.zeros(cap, np.int32)
    cell_lo = np.empty((cap, 3), np.float64)
    cell_hi = np.empty((cap, 3), np.float64)
    list_start = np.zeros(cap, np.int64)
    list_count = np.zeros(cap, np.int64)
    n_nodes = 1
    cell_lo[0] = root_lo
    cell_hi[0] = root_hi
    list_start[0] = 0
    list_count[0] = n_tri

    slot_tri = np.empty(max(16, 2 * n_tri), np.int32)
    n_slots = 0

    stack = np.empty(64 * (max_depth + 2), np.int64)
    stack[0] = 0
    sp = 1
    child_tris = np.empty(max(1, n_tri), np.int32)
    center = np.empty(3)
    half = np.empty(3)
    clo = np.empty(3)
    chi = np.empty(3)
    while sp > 0:
        sp -= 1
        node = stack[sp]
        start = list_start[node]
        count = list_count[node]
        tris = pool[start : start + count]
        lo, hi = _tight_bounds(tri_lo, tri_hi, tris, cell_lo[node], cell_hi[node])
        for k in range(3):
            node_box[node, k] = np.float32(lo[k] - pad)
            node_box[node, 3 + k] = np.float32(hi[k] + pad)
            # float32 rounding must never shrink the box.
            if node_box[node, k] > lo[k] - pad:
                node_box[node, k] = np.nextafter(node_box[node, k], np.float32(-np.inf))
            if node_box[node, 3 + k] < hi[k] + pad:
                node_box[node, 3 + k] = np.nextafter(node_box[node, 3 + k], np.float32(np.inf))
        if (count < leaf_size or node_depth[node] >= max_depth
                or node_stall[node] >= MAX_STALLED_SPLITS):
            slot_tri = _grow(slot_tri, n_slots + count)
            slot_tri[n_slots : n_slots + count] = tris
            node_start[node] = n_slots
            node_count[node] = count
            n_slots += count
            continue
        first_child = n_nodes
        pool_mark = pool_used
        separated = False
        mid = 0.5 * (cell_lo[node] + cell_hi[node])
        for octant in range(8):
            for k in range(3):
                if (octant >> k) & 1:
                    clo[k] = mid[k]
                    chi[k] = cell_hi[node, k]
                else:
                    clo[k] = cell_lo[node, k]
                    chi[k] = mid[k]
                center[k] = 0.5 * (clo[k] + chi[k])
                half[k] = 0.5 * (chi[k] - clo[k])
            n_child_tris = 0
            for t in tris:
                if (
                    tri_lo[t, 0] > chi[0]
                    or tri_lo[t, 1] > chi[1]
                    or tri_lo[t, 2] > chi[2]
                    or tri_hi[t, 0] < clo[0]
                    or tri_hi[t, 1] < clo[1]
                    or tri_hi[t, 2] < clo[2]
                ):
                    continue
                if triangle_box_overlap(center, half, v0[t], v1[t], v2[t]):
                    child_tris[n_child_tris] = t
                    n_child_tris += 1
            if n_child_tris == 0:
                continue
            if n_nodes == node_box.shape[0]:
                new_cap = 2 * n_nodes
                node_box = _grow(node_box, new_cap)
                grown_child = np.full((new_cap, 8), -1, np.int32)
                grown_child[:n_nodes] = node_child[:n_nodes]
                node_child = grown_child
                node_start = _grow(node_start, new_cap)
                grown_count = np.full(new_cap, -1, np.int32)
                grown_count[:n_nodes] = node_count[:n_nodes]
                node_count = grown_count
                node_depth = _grow(node_depth, new_cap)
                node_stall = _grow(node_stall, new_cap)
                cell_lo = _grow(cell_lo, new_cap)
                cell_hi = _grow(cell_hi, new_cap)
                list_start = _grow(list_start, new_cap)
                list_count = _grow(list_count, new_cap)
            child = n_nodes
            n_nodes += 1
            node_child[node, octant] = child
            node_depth[child] = node_depth[node] + 1
            node_stall[child] = node_stall[node] + 1 if n_child_tris == count else 0
            separated |= n_child_tris < count
            cell_lo[child] = clo
            cell_hi[child] = chi
            pool = _grow(pool, pool_used + n_child_tris)
            # The parent's list may have moved with the pool: re-slice it.
            tris = pool[start : start + count]
            pool[pool_used : pool_used + n_child_tris] = child_tris[:n_child_tris]
            list_start[child] = pool_used
            list_count[child] = n_child_tris
            pool_used += n_child_tris
        if n_nodes - first_child == 1:
            # All in one octant: a zoom into the cluster, not a stalled split.
            node_stall[first_child] = node_stall[node]
        elif not separated:
            # Every child got all of the node's triangles: the split is undone
            # and the node is a leaf, holding them once instead of 8 times.
            n_nodes = first_child
            pool_used = pool_mark
            node_child[node, :] = -1
            tris = pool[start : start + count]
            slot_tri = _grow(slot_tri, n_slots + count)
            slot_tri[n_slots : n_slots + count] = tris
            node_start[node] = n_slots
            node_count[node] = count
            n_slots += count
            continue
        # Children go on the stack in reverse so the build is depth first in
        # octant order: a node's subtree then sits close together in memory.
        for octant in range(7, -1, -1):
            child = node_child[node, octant]
            if child >= 0:
                stack[sp] = child
                sp += 1
    return (
        node_box[:n_nodes].copy(),
        node_child[:n_nodes].copy(),
        node_start[:n_nodes].copy(),
        node_count[:n_nodes].copy(),
        node_depth[:n_nodes].copy(),
        slot_tri[:n_slots].copy(),
    )


@njit(cache=True, nogil=True)
def order_leaf_slots(centroid, slot_tri, start, count, block):
    """Reorder each leaf's slice of slot_tri so that consecutive runs of `block`
    triangles are spatially compact (then a block's bounding box is small and a
    ray can skip the block by it).

    Each leaf's triangles are split recursively at the `block` boundary nearest
    the median of their centroids along the widest axis, so every run but the
    last holds exactly `block` triangles and the number of blocks is unchanged.

    Args:
        centroid: T x 3 float64 triangle centroids.
        slot_tri: S int32 triangle ids, leaves one after another (modified).
        start, count: Each leaf's range in slot_tri.
        block: Triangles per block.
    """
    seg_lo = np.empty(64, np.int64)
    seg_hi = np.empty(64, np.int64)
    for leaf in range(start.shape[0]):
        n = count[leaf]
        if n <= block:
            continue
        seg_lo[0] = start[leaf]
        seg_hi[0] = start[leaf] + n
        sp = 1
        while sp > 0:
            sp -= 1
            lo = seg_lo[sp]
            hi = seg_hi[sp]
            if hi - lo <= block:
                continue
            ids = slot_tri[lo:hi]
            widest, extent = 0, -1.0
            for k in range(3):
                values = centroid[ids, k]
                e = values.max() - values.min()
                if e > extent:
                    widest, extent = k, e
            order = np.argsort(centroid[ids, widest], kind="mergesort")
            slot_tri[lo:hi] = ids[order]
            # The split: a multiple of `block` from lo, about half way.
            half = (hi - lo + 1) // 2
            mid = lo + max(block, ((half + block // 2) // block) * block)
            if mid >= hi:
                mid = lo + ((hi - lo - 1) // block) * block
            if sp + 2 > seg_lo.shape[0]:
                seg_lo = _grow(seg_lo, 2 * seg_lo.shape[0])
                seg_hi = _grow(seg_hi, 2 * seg_hi.shape[0])
            seg_lo[sp], seg_hi[sp] = lo, mid
            seg_lo[sp + 1], seg_hi[sp + 1] = mid, hi
            sp += 2
