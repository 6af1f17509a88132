"""Numba kernels that cast rays through the flattened octree.

Both queries run one ray at a time on each thread (prange over blocks of
rays), walking the tree with a small explicit stack. Children are pushed in
the order the ray meets them: a ray whose direction is negative along an axis
meets the upper octant first along that axis, so visiting octants as
``k ^ mask`` for k = 0..7 (mask = the sign bits) is front to back for any ray.

The triangle test is Moller-Trumbore in the division-free form Embree uses
(float32, edges inclusive, 0 < t <= tfar), so results agree with Embree's
on edges and corners as well as in the open.
"""

from __future__ import annotations

import numpy as np
from numba import njit, prange

STACK_SIZE = 256
# Rays per parallel work item: large enough to amortise the stack allocation,
# small enough to balance load between threads.
BLOCK = 1024
# A direction component smaller than this is treated as this (sign kept), so
# the slab test never computes 0 * inf.
_TINY = np.float32(1e-30)
_HUGE = np.float32(1e30)


@njit(cache=True, inline="always")
def _inverse(d):
    if abs(d) < _TINY:
        return _HUGE if d >= 0 else -_HUGE
    return np.float32(1.0) / d


@njit(cache=True, inline="always")
def _slab(box, node, ox, oy, oz, ix, iy, iz):
    """Entry and exit distance of a ray through a node's box."""
    tx0 = (box[node, 0] - ox) * ix
    tx1 = (box[node, 3] - ox) * ix
    ty0 = (box[node, 1] - oy) * iy
    ty1 = (box[node, 4] - oy) * iy
    tz0 = (box[node, 2] - oz) * iz
    tz1 = (box[node, 5] - oz) * iz
    tnear = max(max(min(tx0, tx1), min(ty0, ty1)), min(tz0, tz1))
    tfar = min(min(max(tx0, tx1), max(ty0, ty1)), max(tz0, tz1))
    return tnear, tfar


@njit(cache=True, inline="always")
def _hit_distance(tri, s, ox, oy, oz, dx, dy, dz, tfar):
    """Distance to triangle slot `s`, or -1 when the ray misses it within tfar."""
    cx = tri[s, 0] - ox
    cy = tri[s, 1] - oy
    cz = tri[s, 2] - oz
    nx = tri[s, 9]
    ny = tri[s, 10]
    nz = tri[s, 11]
    den = nx * dx + ny * dy + nz * dz
    t = nx * cx + ny * cy + nz * cz
    flip = den < 0
    if flip:
        den = -den
        t = -t
    # Reject on distance first: half of all triangles lie behind the ray.
    # (den == 0 fails here too: t <= 0, or 0 * inf is NaN.)
    if not (t > 0 and t <= den * tfar):
        return np.float32(-1.0)
    rx = cy * dz - cz * dy
    ry = cz * dx - cx * dz
    rz = cx * dy - cy * dx
    u = rx * tri[s, 6] + ry * tri[s, 7] + rz * tri[s, 8]
    v = rx * tri[s, 3] + ry * tri[s, 4] + rz * tri[s, 5]
    if flip:
        u = -u
        v = -v
    if den != 0 and u >= 0 and v >= 0 and u + v <= den:
        return t / den
    return np.float32(-1.0)


@njit(cache=True, inline="always")
def _octant_mask(dx, dy, dz):
    mask = 0
    if dx < 0:
        mask |= 1
    if dy < 0:
        mask |= 2
    if dz < 0:
        mask |= 4
    return mask


@njit(cache=True)
def _occluded_one(box, child, start, count, tri, stack, ox, oy, oz, dx, dy, dz, tmax):
    ix = _inverse(dx)
    iy = _inverse(dy)
    iz = _inverse(dz)
    tnear, tfar = _slab(box, 0, ox, oy, oz, ix, iy, iz)
    if tnear > tfar or tfar < 0 or tnear > tmax:
        return False
    mask = _octant_mask(dx, dy, dz)
    stack[0] = 0
    sp = 1
    while sp > 0:
        sp -= 1
        node = stack[sp]
        n = count[node]
        if n >= 0:
            first = start[node]
            for s in range(first, first + n):
                if _hit_distance(tri, s, ox, oy, oz, dx, dy, dz, tmax) >= 0:
                    return True
            continue
        for k in range(7, -1, -1):
            c = child[node, k ^ mask]
            if c < 0:
                continue
            tnear, tfar = _slab(box, c, ox, oy, oz, ix, iy, iz)
            if tnear <= tfar and tfar >= 0 and tnear <= tmax:
                stack[sp] = c
                sp += 1
    return False


@njit(parallel=True, cache=True)
def occluded(box, child, start, count, tri, origins, directions, tmax, out):
    """Write into `out[i]` whether ray i hits any triangle at 0 < t <= tmax[i]."""
    n_rays = origins.shape[0]
    n_blocks = (n_rays + BLOCK - 1) // BLOCK
    for b in prange(n_blocks):
        stack = np.empty(STACK_SIZE, np.int32)
        for i in range(b * BLOCK, min(n_rays, (b + 1) * BLOCK)):
            out[i] = _occluded_one(
                box, child, start, count, tri, stack,
                origins[i, 0], origins[i, 1], origins[i, 2],
                directions[i, 0], directions[i, 1], directions[i, 2],
                tmax[i],
            )


@njit(cache=True)
def _nearest_one(box, child, start, count, tri, stack, stack_t, ox, oy, oz, dx, dy, dz):
    ix = _inverse(dx)
    iy = _inverse(dy)
    iz = _inverse(dz)
    best_t = np.float32(np.inf)
    best_slot = -1
    tnear, tfar = _slab(box, 0, ox, oy, oz, ix, iy, iz)
    if tnear > tfar or tfar < 0:
        return best_t, best_slot
    mask = _octant_mask(dx, dy, dz)
    stack[0] = 0
    stack_t[0] = tnear
    sp = 1
    while sp > 0:
        sp -= 1
        node = stack[sp]
        # A box entered beyond the nearest hit so far cannot hold a nearer one.
        if stack_t[sp] > best_t:
            continue
        n = count[node]
        if n >= 0:
            first = start[node]
            for s in range(first, first + n):
                t = _hit_distance(tri, s, ox, oy, oz, dx, dy, dz, best_t)
                if t >= 0 and t < best_t:
                    best_t = t
                    best_slot = s
            continue
        for k in range(7, -1, -1):
            c = child[node, k ^ mask]
            if c < 0:
                continue
            tnear, tfar = _slab(box, c, ox, oy, oz, ix, iy, iz)
            if tnear <= tfar and tfar >= 0 and tnear <= best_t:
                stack[sp] = c
                stack_t[sp] = tnear
                sp += 1
    return best_t, best_slot


@njit(parallel=True, cache=True)
def nearest(box, child, start, count, tri, origins, directions, out_t, out_slot):
    """Write the nearest hit's distance (inf on a miss) and slot (-1) per ray."""
    n_rays = origins.shape[0]
    n_blocks = (n_rays + BLOCK - 1) // BLOCK
    for b in prange(n_blocks):
        stack = np.empty(STACK_SIZE, np.int32)
        stack_t = np.empty(STACK_SIZE, np.float32)
        for i in range(b * BLOCK, min(n_rays, (b + 1) * BLOCK)):
            t, s = _nearest_one(
                box, child, start, count, tri, stack, stack_t,
                origins[i, 0], origins[i, 1], origins[i, 2],
                directions[i, 0], directions[i, 1], directions[i, 2],
            )
            out_t[i] = t
            out_slot[i] = s
