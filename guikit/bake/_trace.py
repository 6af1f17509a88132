"""Numba kernels that cast rays through the flattened octree.

Layout (built by `guikit.bake.octree.Octree`): a node reference is an int32,
``r >= 0`` for inner node r and ``r < 0`` for leaf ``~r``. Inner node r keeps
its eight children's tight boxes side by side (``cbox[r, plane, octant]``,
planes lo x, lo y, lo z, hi x, hi y, hi z), their references
(``cref[r, octant]``) and a byte with a bit per non-empty octant
(``present[r]``), so one visit tests all eight boxes in a loop the compiler
turns into SIMD code.
Leaf l's triangles are blocks ``leaf_start[l] .. + leaf_count[l]`` of ``tri``,
each block eight triangles as 12 float32 rows of 8 (v0, e1 = v0 - v1,
e2 = v2 - v0, Ng = e2 x e1, by component), so a leaf is tested with SIMD too;
a leaf's last block is padded with zero triangles (Ng = 0), which no ray hits.
Slot 8 * b + j is triangle j of block b.

Traversal is one ray at a time per thread (prange over blocks of rays) with
a small explicit stack. Children are pushed so that they pop in the order
the ray meets them: a ray going down an axis meets the upper octant first
along that axis, so octants in the order ``k ^ mask`` (k = 0..7, mask = the
direction's sign bits) are front to back for any ray. The box test yields a
byte of hit children already in that order, and only those are pushed.

The triangle test is Moller-Trumbore in the division-free form Embree uses
(float32, edges inclusive, 0 < t <= tfar), so results agree with Embree's
on edges and corners as well as in the open.
"""

from __future__ import annotations

import numpy as np
from numba import njit, prange

# Depth first over eight-way nodes needs at most 7 entries per level + 8.
STACK_SIZE = 256
# Rays per parallel work item: enough to amortise the scratch allocations,
# few enough to balance the load between threads.
BLOCK = 512
# A direction component smaller than this is treated as this (sign kept), so
# the slab test never computes 0 * inf.
_TINY = np.float32(1e-30)
_HUGE = np.float32(1e30)
# Bit tricks for walking the children a ray enters: set bits of a byte and
# the index of its lowest set bit.
_POPCOUNT = np.array([bin(i).count("1") for i in range(256)], np.int32)
_LOWEST_BIT = np.array([0] + [((i & -i).bit_length() - 1) for i in range(1, 256)], np.int32)


@njit(cache=True, inline="always")
def _inverse(d):
    if abs(d) < _TINY:
        return _HUGE if d >= 0 else -_HUGE
    return np.float32(1.0) / d


@njit(cache=True, inline="always")
def _octant_mask(dx, dy, dz):
    return (1 if dx < 0 else 0) | (2 if dy < 0 else 0) | (4 if dz < 0 else 0)


@njit(cache=True, inline="always")
def _slab(cbox, r, j, ox, oy, oz, ix, iy, iz, tmax):
    """Entry and exit distance of the ray through child j of node r, clipped to [0, tmax]."""
    ax = (cbox[r, 0, j] - ox) * ix
    bx = (cbox[r, 3, j] - ox) * ix
    ay = (cbox[r, 1, j] - oy) * iy
    by = (cbox[r, 4, j] - oy) * iy
    az = (cbox[r, 2, j] - oz) * iz
    bz = (cbox[r, 5, j] - oz) * iz
    t0 = max(max(min(ax, bx), min(ay, by)), max(min(az, bz), np.float32(0.0)))
    t1 = min(min(max(ax, bx), max(ay, by)), min(max(az, bz), tmax))
    return t0, t1


@njit(cache=True, inline="always")
def _children_hit(cbox, r, present, mask, ox, oy, oz, ix, iy, iz, tmax):
    """Bit k set when the ray enters child k ^ mask of node r: bits in front-to-back order."""
    bits = np.int32(0)
    for j in range(8):
        t0, t1 = _slab(cbox, r, j, ox, oy, oz, ix, iy, iz, tmax)
        bits |= (np.int32(t0 <= t1) & (present >> np.int32(j))) << np.int32(j ^ mask)
    return bits


@njit(cache=True, inline="always")
def _children_entry(cbox, r, present, mask, ox, oy, oz, ix, iy, iz, tmax, tn):
    """As `_children_hit`, also writing each child's entry distance to tn[j]."""
    bits = np.int32(0)
    for j in range(8):
        t0, t1 = _slab(cbox, r, j, ox, oy, oz, ix, iy, iz, tmax)
        tn[j] = t0
        bits |= (np.int32(t0 <= t1) & (present >> np.int32(j))) << np.int32(j ^ mask)
    return bits


@njit(cache=True, inline="always")
def _block_hits(tri, b, ox, oy, oz, dx, dy, dz, tmax, out_t):
    """Distance to each of the 8 triangles of block b along the ray, inf where it misses."""
    inf = np.float32(np.inf)
    for j in range(8):
        cx = tri[b, 0, j] - ox
        cy = tri[b, 1, j] - oy
        cz = tri[b, 2, j] - oz
        den = tri[b, 9, j] * dx + tri[b, 10, j] * dy + tri[b, 11, j] * dz
        t = tri[b, 9, j] * cx + tri[b, 10, j] * cy + tri[b, 11, j] * cz
        rx = cy * dz - cz * dy
        ry = cz * dx - cx * dz
        rz = cx * dy - cy * dx
        u = rx * tri[b, 6, j] + ry * tri[b, 7, j] + rz * tri[b, 8, j]
        v = rx * tri[b, 3, j] + ry * tri[b, 4, j] + rz * tri[b, 5, j]
        # Embree flips the signs by den's sign bit instead of dividing.
        sign = np.float32(-1.0) if den < 0 else np.float32(1.0)
        aden = den * sign
        t *= sign
        u *= sign
        v *= sign
        ok = (aden != 0) & (u >= 0) & (v >= 0) & (u + v <= aden) & (t > 0) & (t <= aden * tmax)
        out_t[j] = t / aden if ok else inf


@njit(cache=True, inline="always")
def _leaf_hits(tri, first, count, ox, oy, oz, dx, dy, dz, tmax):
    """Whether the ray hits a triangle of blocks first .. first + count - 1 within tmax."""
    for b in range(first, first + count):
        hit = False
        for j in range(8):
            cx = tri[b, 0, j] - ox
            cy = tri[b, 1, j] - oy
            cz = tri[b, 2, j] - oz
            den = tri[b, 9, j] * dx + tri[b, 10, j] * dy + tri[b, 11, j] * dz
            t = tri[b, 9, j] * cx + tri[b, 10, j] * cy + tri[b, 11, j] * cz
            rx = cy * dz - cz * dy
            ry = cz * dx - cx * dz
            rz = cx * dy - cy * dx
            u = rx * tri[b, 6, j] + ry * tri[b, 7, j] + rz * tri[b, 8, j]
            v = rx * tri[b, 3, j] + ry * tri[b, 4, j] + rz * tri[b, 5, j]
            sign = np.float32(-1.0) if den < 0 else np.float32(1.0)
            aden = den * sign
            t *= sign
            u *= sign
            v *= sign
            hit |= (
                (aden != 0) & (u >= 0) & (v >= 0) & (u + v <= aden) & (t > 0) & (t <= aden * tmax)
            )
        if hit:
            return True
    return False


@njit(cache=True, inline="always")
def _leaf_nearest(tri, first, count, ox, oy, oz, dx, dy, dz, tmax, scratch):
    """Nearest hit distance in (0, tmax] among the leaf's blocks and its slot (inf, -1)."""
    best = tmax
    slot = -1
    for b in range(first, first + count):
        _block_hits(tri, b, ox, oy, oz, dx, dy, dz, best, scratch)
        for j in range(8):
            if scratch[j] < best:
                best = scratch[j]
                slot = 8 * b + j
    if slot < 0:
        return np.float32(np.inf), -1
    return best, slot


@njit(cache=True)
def _occluded_one(root, cbox, cref, present, leaf_start, leaf_count, tri, stack,
                  ox, oy, oz, dx, dy, dz, tmax):
    ix = _inverse(dx)
    iy = _inverse(dy)
    iz = _inverse(dz)
    mask = _octant_mask(dx, dy, dz)
    stack[0] = root
    sp = 1
    while sp > 0:
        sp -= 1
        r = stack[sp]
        if r < 0:
            leaf = ~r
            if _leaf_hits(tri, leaf_start[leaf], leaf_count[leaf], ox, oy, oz, dx, dy, dz,
                          tmax):
                return True
            continue
        bits = _children_hit(cbox, r, present[r], mask, ox, oy, oz, ix, iy, iz, tmax)
        # Push the children hit, farthest first, so the nearest pops next.
        n = _POPCOUNT[bits]
        top = sp + n - 1
        while bits:
            stack[top] = cref[r, _LOWEST_BIT[bits] ^ mask]
            top -= 1
            bits &= bits - 1
        sp += n
    return False


@njit(parallel=True, cache=True)
def occluded(root, cbox, cref, present, leaf_start, leaf_count, tri, origins, directions, tmax,
             out):
    """Write into `out[i]` whether ray i hits any triangle at 0 < t <= tmax[i]."""
    n_rays = origins.shape[0]
    n_blocks = (n_rays + BLOCK - 1) // BLOCK
    for b in prange(n_blocks):
        stack = np.empty(STACK_SIZE, np.int32)
        for i in range(b * BLOCK, min(n_rays, (b + 1) * BLOCK)):
            out[i] = _occluded_one(
                root, cbox, cref, present, leaf_start, leaf_count, tri, stack,
                origins[i, 0], origins[i, 1], origins[i, 2],
                directions[i, 0], directions[i, 1], directions[i, 2],
                tmax[i],
            )


@njit(cache=True)
def _nearest_one(root, cbox, cref, present, leaf_start, leaf_count, tri, stack, stack_t, tn,
                 scratch, ox, oy, oz, dx, dy, dz):
    ix = _inverse(dx)
    iy = _inverse(dy)
    iz = _inverse(dz)
    mask = _octant_mask(dx, dy, dz)
    best_t = np.float32(np.inf)
    best_slot = -1
    stack[0] = root
    stack_t[0] = np.float32(0.0)
    sp = 1
    while sp > 0:
        sp -= 1
        # A box entered beyond the nearest hit so far cannot hold a nearer one.
        if stack_t[sp] > best_t:
            continue
        r = stack[sp]
        if r < 0:
            leaf = ~r
            t, s = _leaf_nearest(tri, leaf_start[leaf], leaf_count[leaf], ox, oy, oz,
                                 dx, dy, dz, best_t, scratch)
            if s >= 0 and t < best_t:
                best_t = t
                best_slot = s
            continue
        bits = _children_entry(cbox, r, present[r], mask, ox, oy, oz, ix, iy, iz, best_t, tn)
        n = _POPCOUNT[bits]
        top = sp + n - 1
        while bits:
            j = _LOWEST_BIT[bits] ^ mask
            stack[top] = cref[r, j]
            stack_t[top] = tn[j]
            top -= 1
            bits &= bits - 1
        sp += n
    return best_t, best_slot


@njit(parallel=True, cache=True)
def nearest(root, cbox, cref, present, leaf_start, leaf_count, tri, origins, directions, out_t,
            out_slot):
    """Write the nearest hit's distance (inf on a miss) and slot (-1) per ray."""
    n_rays = origins.shape[0]
    n_blocks = (n_rays + BLOCK - 1) // BLOCK
    for b in prange(n_blocks):
        stack = np.empty(STACK_SIZE, np.int32)
        stack_t = np.empty(STACK_SIZE, np.float32)
        tn = np.empty(8, np.float32)
        scratch = np.empty(8, np.float32)
        for i in range(b * BLOCK, min(n_rays, (b + 1) * BLOCK)):
            t, s = _nearest_one(
                root, cbox, cref, present, leaf_start, leaf_count, tri, stack, stack_t, tn,
                scratch,
                origins[i, 0], origins[i, 1], origins[i, 2],
                directions[i, 0], directions[i, 1], directions[i, 2],
            )
            out_t[i] = t
            out_slot[i] = s
