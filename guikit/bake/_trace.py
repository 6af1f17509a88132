"""Numba kernels that cast rays through the flattened octree.

Layout (built by `guikit.bake.octree.Octree`): a node reference is an int32,
``r >= 0`` for inner node r and ``r < 0`` for leaf ``~r``. Inner node r keeps
its eight children's tight boxes side by side (``cbox[r, plane, octant]``,
planes lo x, lo y, lo z, hi x, hi y, hi z) and their references
(``cref[r, octant]``), so one visit tests all eight boxes in a loop the
compiler turns into SIMD code. An empty octant's box has every plane at
+inf: its entry distance is +inf, which no ray reaches (the test is
entry < exit, strictly; boxes are padded, so no real box is lost by that).
Leaf l's triangles are blocks ``leaf_start[l] .. + leaf_count[l]`` of ``tri``,
each block eight triangles as 12 float32 rows of 8 (corners v0, v1, v2 and
the normal Ng = (v1 - v0) x (v2 - v0), by component), so a leaf is tested
with SIMD too; a leaf's last block is padded with zero triangles (Ng = 0),
which no ray hits.
Slot 8 * b + j is triangle j of block b.

Traversal is one ray at a time per thread (prange over blocks of rays) with
a small explicit stack. Children are pushed so that they pop in the order
the ray meets them: a ray going down an axis meets the upper octant first
along that axis, so octants in the order ``k ^ mask`` (k = 0..7, mask = the
direction's sign bits) are front to back for any ray. The box test yields a
byte of hit children already in that order, and only those are pushed.

The triangle test is the one Embree 4 runs by default: Pluecker edge
functions on the corners relative to the ray origin, in float32 with the
same FMA grouping and the same one-ulp edge tolerance, and 0 < t <= tfar. So
results agree with Embree's on shared edges, corners and grazing rays, not
only in the open (the tests hold it to 99.9 %).
"""

from __future__ import annotations

import numpy as np
from numba import njit, prange, types
from numba.extending import intrinsic

# Depth first over eight-way nodes needs at most 7 stack entries per level
# + 1; the caller sizes the stack with stack_size(depth).
# Rays per parallel work item: enough to amortise the scratch allocations,
# few enough to balance the load between threads.
BLOCK = 512
# Work items are handed to threads CHUNK at a time, as each thread finishes
# (numba's default splits the range evenly up front, so one thread slowed by
# another process on its core would hold up the whole call). The caller sets
# it with numba.set_parallel_chunksize: inside a kernel it would stop numba
# from caching the kernel.
CHUNK = 4
# A direction component smaller than this is treated as this (sign kept), so
# the slab test never computes 0 * inf.
_TINY = np.float32(1e-30)
_HUGE = np.float32(1e30)
# Embree's edge tolerance: one float32 ulp (FLT_EPSILON) of U + V + W.
_ULP = np.float32(2.0**-23)
# Bit tricks for walking the children a ray enters: set bits of a byte, and
# the indices of its set bits, highest first, packed four bits each (the
# order they go on the stack: farthest first, so the nearest pops next).
_POPCOUNT = np.array([bin(i).count("1") for i in range(256)], np.int32)
_SET_BITS_DOWN = np.array(
    [sum(j << (4 * k) for k, j in enumerate(j for j in range(7, -1, -1) if i >> j & 1))
     for i in range(256)], np.int64)


def stack_size(depth: int) -> int:
    """Stack entries a walk of a tree `depth` levels deep can need (7 per level + 1),
    and 8 of slack: `_push_children` writes all eight slots whatever it keeps."""
    return 7 * (depth + 1) + 16


@njit(cache=True, inline="always", error_model="numpy")
def _push_children(stack, sp, cref, r, bits, mask):
    """Push the children whose bits are set, farthest first; returns the new top.

    Without a branch per child: all eight slots are written in the order of
    the set bits (the unused ones past the top are overwritten later), and
    the top moves by the count. A loop over the set bits mispredicted its
    exit at every node and cost about a tenth of a ray.
    """
    order = _SET_BITS_DOWN[bits]
    for k in range(8):
        stack[sp + k] = cref[r, ((order >> (4 * k)) & 7) ^ mask]
    return sp + _POPCOUNT[bits]


@njit(cache=True, inline="always", error_model="numpy")
def _inverse(d):
    if abs(d) < _TINY:
        return _HUGE if d >= 0 else -_HUGE
    return np.float32(1.0) / d


@njit(cache=True, inline="always", error_model="numpy")
def _octant_mask(dx, dy, dz):
    return (1 if dx < 0 else 0) | (2 if dy < 0 else 0) | (4 if dz < 0 else 0)


@njit(cache=True, inline="always", error_model="numpy")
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


@njit(cache=True, inline="always", error_model="numpy")
def _children_hit(cbox, r, mask, ox, oy, oz, ix, iy, iz, tmax):
    """Bit k set when the ray enters child k ^ mask of node r: bits in front-to-back order."""
    bits = np.int32(0)
    for j in range(8):
        t0, t1 = _slab(cbox, r, j, ox, oy, oz, ix, iy, iz, tmax)
        bits |= np.int32(t0 < t1) << np.int32(j ^ mask)
    return bits


@njit(cache=True, inline="always", error_model="numpy")
def _children_entry(cbox, r, mask, ox, oy, oz, ix, iy, iz, tmax, tn):
    """As `_children_hit`, also writing each child's entry distance to tn[j]."""
    bits = np.int32(0)
    for j in range(8):
        t0, t1 = _slab(cbox, r, j, ox, oy, oz, ix, iy, iz, tmax)
        tn[j] = t0
        bits |= np.int32(t0 < t1) << np.int32(j ^ mask)
    return bits


@intrinsic
def _fma(typingctx, a, b, c):
    """a * b + c rounded once (float32), as Embree's madd/msub compile on FMA hardware."""
    sig = types.float32(types.float32, types.float32, types.float32)

    def codegen(context, builder, signature, args):
        return builder.fma(*args)

    return sig, codegen


@njit(cache=True, inline="always", error_model="numpy")
def _cross_dot(ax, ay, az, bx, by, bz, dx, dy, dz):
    """dot(cross(a, b), d) with Embree's grouping of products and FMAs."""
    cx = _fma(ay, bz, -(az * by))
    cy = _fma(az, bx, -(ax * bz))
    cz = _fma(ax, by, -(ay * bx))
    return _fma(cx, dx, _fma(cy, dy, cz * dz))


@njit(cache=True, inline="always", error_model="numpy")
def _triangle_t(tri, b, j, ox, oy, oz, dx, dy, dz, tmax):
    """Distance along the ray to triangle j of block b, or inf when it misses in (0, tmax].

    Embree's Pluecker test: corners relative to the origin, the three edge
    functions U, V, W, inclusive of the edges to one ulp of U + V + W so
    that a ray through a shared edge hits at least one of its triangles.
    """
    ax = tri[b, 0, j] - ox
    ay = tri[b, 1, j] - oy
    az = tri[b, 2, j] - oz
    bx = tri[b, 3, j] - ox
    by = tri[b, 4, j] - oy
    bz = tri[b, 5, j] - oz
    cx = tri[b, 6, j] - ox
    cy = tri[b, 7, j] - oy
    cz = tri[b, 8, j] - oz
    u = _cross_dot(cx - ax, cy - ay, cz - az, cx + ax, cy + ay, cz + az, dx, dy, dz)
    v = _cross_dot(ax - bx, ay - by, az - bz, ax + bx, ay + by, az + bz, dx, dy, dz)
    w = _cross_dot(bx - cx, by - cy, bz - cz, bx + cx, by + cy, bz + cz, dx, dy, dz)
    eps = _ULP * abs(u + v + w)
    # (Comparisons rather than min / max: numba's min and max do not vectorise.)
    inside = ((u >= -eps) & (v >= -eps) & (w >= -eps)) | ((u <= eps) & (v <= eps) & (w <= eps))
    nx = tri[b, 9, j]
    ny = tri[b, 10, j]
    nz = tri[b, 11, j]
    den = _fma(nx, dx, _fma(ny, dy, nz * dz))
    t = _fma(ax, nx, _fma(ay, ny, az * nz)) / den
    ok = inside & (den != 0) & (t > 0) & (t <= tmax)
    return t if ok else np.float32(np.inf)


@njit(cache=True, inline="always", error_model="numpy")
def _block_hits(tri, b, ox, oy, oz, dx, dy, dz, tmax, out_t):
    """Distance to each of the 8 triangles of block b along the ray, inf where it misses."""
    for j in range(8):
        out_t[j] = _triangle_t(tri, b, j, ox, oy, oz, dx, dy, dz, tmax)


@njit(cache=True, inline="always", error_model="numpy")
def _leaf_hits(tri, first, count, ox, oy, oz, dx, dy, dz, tmax):
    """Whether the ray hits a triangle of blocks first .. first + count - 1 within tmax."""
    for b in range(first, first + count):
        hit = False
        for j in range(8):
            hit |= _triangle_t(tri, b, j, ox, oy, oz, dx, dy, dz, tmax) != np.inf
        if hit:
            return True
    return False


@njit(cache=True, inline="always", error_model="numpy")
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


@njit(cache=True, error_model="numpy")
def _occluded_one(root, cbox, cref, leaf_start, leaf_count, tri, stack,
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
        bits = _children_hit(cbox, r, mask, ox, oy, oz, ix, iy, iz, tmax)
        sp = _push_children(stack, sp, cref, r, bits, mask)
    return False


@njit(parallel=True, cache=True, nogil=True, error_model="numpy")
def occluded(root, cbox, cref, leaf_start, leaf_count, tri, origins, directions, tmax,
             out, n_stack):
    """Write into `out[i]` whether ray i hits any triangle at 0 < t <= tmax[i]."""
    n_rays = origins.shape[0]
    n_blocks = (n_rays + BLOCK - 1) // BLOCK
    for b in prange(n_blocks):
        stack = np.empty(n_stack, np.int32)
        for i in range(b * BLOCK, min(n_rays, (b + 1) * BLOCK)):
            out[i] = _occluded_one(
                root, cbox, cref, leaf_start, leaf_count, tri, stack,
                origins[i, 0], origins[i, 1], origins[i, 2],
                directions[i, 0], directions[i, 1], directions[i, 2],
                tmax[i],
            )


@njit(cache=True, error_model="numpy")
def _nearest_one(root, cbox, cref, leaf_start, leaf_count, tri, stack, stack_t, tn,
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
        bits = _children_entry(cbox, r, mask, ox, oy, oz, ix, iy, iz, best_t, tn)
        order = _SET_BITS_DOWN[bits]
        for k in range(8):
            j = ((order >> (4 * k)) & 7) ^ mask
            stack[sp + k] = cref[r, j]
            stack_t[sp + k] = tn[j]
        sp += _POPCOUNT[bits]
    return best_t, best_slot


@njit(parallel=True, cache=True, nogil=True, error_model="numpy")
def nearest(root, cbox, cref, leaf_start, leaf_count, tri, origins, directions, out_t,
            out_slot, n_stack):
    """Write the nearest hit's distance (inf on a miss) and slot (-1) per ray."""
    n_rays = origins.shape[0]
    n_blocks = (n_rays + BLOCK - 1) // BLOCK
    for b in prange(n_blocks):
        stack = np.empty(n_stack, np.int32)
        stack_t = np.empty(n_stack, np.float32)
        tn = np.empty(8, np.float32)
        scratch = np.empty(8, np.float32)
        for i in range(b * BLOCK, min(n_rays, (b + 1) * BLOCK)):
            t, s = _nearest_one(
                root, cbox, cref, leaf_start, leaf_count, tri, stack, stack_t, tn,
                scratch,
                origins[i, 0], origins[i, 1], origins[i, 2],
                directions[i, 0], directions[i, 1], directions[i, 2],
            )
            out_t[i] = t
            out_slot[i] = s
