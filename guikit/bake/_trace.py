"""Numba kernels that cast rays through the flattened octree.

Layout (built by `guikit.bake.octree.Octree`): a node reference is an int32,
``r >= 0`` for inner node r and ``r < 0`` for leaf ``~r``. Inner node r keeps
its eight children's tight boxes side by side (``cbox[r, plane, octant]``,
planes lo x, lo y, lo z, hi x, hi y, hi z) and their references
(``cref[r, octant]``), so one visit tests all eight boxes as 8-lane vectors
(`_boxes_hit`, written in LLVM IR). An empty octant's box has every plane at
+inf: its entry distance is +inf, which no ray reaches (the test is
entry < exit, strictly; boxes are padded, so no real box is lost by that).
Leaf l's triangles are blocks ``leaf_start[l] .. + leaf_count[l]`` of ``tri``,
each block eight triangles as 12 float32 rows of 8 (corners v0, v1, v2 and
the normal Ng = (v1 - v0) x (v2 - v0), by component), so a leaf is tested
with SIMD too; a leaf's last block is padded with zero triangles (Ng = 0),
which no ray hits. Slot 8 * b + j is triangle j of block b. A leaf's
triangles are ordered so that each block is compact, and the blocks' boxes
sit eight to a row of ``lbox`` (leaf l's first row ``leaf_chunk[l]``, laid
out as ``cbox``): a ray tests a leaf's block boxes with the same vector test
and only the blocks it enters.

Traversal runs over blocks of rays in parallel (prange), each ray with a
small explicit stack; any-hit queries walk two rays at a time per thread,
one step of each in turn, since a single walk is a chain of dependent loads
that leaves the core waiting (`_occluded_pair`). Children are pushed so
that they pop in the order the ray meets them: a ray going down an axis
meets the upper octant first along that axis, so octants in the order
``k ^ mask`` (k = 0..7, mask = the direction's sign bits) are front to back
for any ray. A table indexed by the mask and the byte of children hit gives
them in that order, and only those are pushed.

The triangle test is the one Embree 4 runs by default: Pluecker edge
functions on the corners relative to the ray origin, in float32 with the
same FMA grouping and the same one-ulp edge tolerance, and 0 < t <= tfar
(for any-hit queries as Embree's division-free form, 0 < T sign(den) <=
|den| tfar). So results agree with Embree's on shared edges, corners and
grazing rays, not only in the open (the tests hold it to 99.9 %).
"""

from __future__ import annotations

import numpy as np
from llvmlite import ir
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
# The order children go on the stack: for each direction mask and each byte of
# children hit (bit j: octant j), the octants hit packed four bits each,
# farthest first, so the nearest pops next. A ray going down an axis meets the
# upper octant first along it, so octants in the order k ^ mask (k = 0..7) are
# front to back. One lookup, indexed mask * 256 + byte.
_POPCOUNT = np.array([bin(i).count("1") for i in range(256)], np.int32)
_PUSH_ORDER = np.array(
    [sum(j << (4 * n) for n, j in enumerate(
        k ^ mask for k in range(7, -1, -1) if (bits >> (k ^ mask)) & 1))
     for mask in range(8) for bits in range(256)], np.uint32)


def stack_size(depth: int) -> int:
    """Stack entries a walk of a tree `depth` levels deep can need (7 per level + 1),
    and 8 of slack: `_push_children` writes all eight slots whatever it keeps."""
    return 7 * (depth + 1) + 16


@njit(cache=True, inline="always", error_model="numpy")
def _push_children(stack, sp, cref, r, hit, mask):
    """Push the children of node r whose bits are set in `hit` (bit j: octant j),
    farthest first; returns the new top.

    Without a branch per child: all eight slots are written in push order (the
    unused ones past the top are overwritten later), and the top moves by the
    count. A loop over the set bits mispredicted its exit at every node and
    cost about a tenth of a ray. (An AVX2 permute and one vector store instead
    of the eight copies measured the same.)
    """
    order = _PUSH_ORDER[np.uint32(mask << 8) | np.uint32(hit)]
    for k in range(8):
        stack[sp + k] = cref[r, (order >> np.uint32(4 * k)) & np.uint32(7)]
    return sp + _POPCOUNT[hit]


@njit(cache=True, inline="always", error_model="numpy")
def _inverse(d):
    if abs(d) < _TINY:
        return _HUGE if d >= 0 else -_HUGE
    return np.float32(1.0) / d


@njit(cache=True, inline="always", error_model="numpy")
def _octant_mask(dx, dy, dz):
    return (1 if dx < 0 else 0) | (2 if dy < 0 else 0) | (4 if dz < 0 else 0)


_F32 = ir.FloatType()
_I32 = ir.IntType(32)
_I64 = ir.IntType(64)
_V8F = ir.VectorType(_F32, 8)
_V8I = ir.VectorType(_I32, 8)


def _splat(builder, value):
    undef = ir.Constant(_V8F, ir.Undefined)
    lane = builder.insert_element(undef, value, ir.Constant(_I32, 0))
    return builder.shuffle_vector(lane, undef, ir.Constant(_V8I, [0] * 8))


def _vmin(builder, a, b):
    return builder.select(builder.fcmp_ordered("<", b, a), b, a)


def _vmax(builder, a, b):
    return builder.select(builder.fcmp_ordered("<", a, b), b, a)


def _slab_vectors(context, builder, signature, args):
    """IR of the slab test of row r's eight boxes: (entry distances t0, lanes hit)."""
    array = context.make_array(signature.args[0])(context, builder, args[0])
    row = args[1]
    row = builder.sext(row, _I64) if row.type.width < 64 else row
    start = builder.gep(array.data, [builder.mul(row, ir.Constant(_I64, 48))])
    planes_ptr = builder.bitcast(start, _V8F.as_pointer())
    planes = [builder.load(builder.gep(planes_ptr, [ir.Constant(_I64, k)]), align=4)
              for k in range(6)]
    origin = [_splat(builder, value) for value in args[2:5]]
    inverse = [_splat(builder, value) for value in args[5:8]]
    near, far = [], []
    for k in range(3):
        a = builder.fmul(builder.fsub(planes[k], origin[k]), inverse[k])
        b = builder.fmul(builder.fsub(planes[3 + k], origin[k]), inverse[k])
        near.append(_vmin(builder, a, b))
        far.append(_vmax(builder, a, b))
    zero = ir.Constant(_V8F, [0.0] * 8)
    t0 = _vmax(builder, _vmax(builder, near[0], near[1]), _vmax(builder, near[2], zero))
    t1 = _vmin(builder, _vmin(builder, far[0], far[1]),
               _vmin(builder, far[2], _splat(builder, args[8])))
    return t0, builder.fcmp_ordered("<", t0, t1)


@intrinsic
def _boxes_hit(typingctx, boxes, r, ox, oy, oz, ix, iy, iz, tmax):
    """Bit j set when the ray enters box j of row r of `boxes` (R x 6 x 8 float32).

    The slab test (entry max(min(lo, hi) per axis, 0), exit min(max(lo, hi) per
    axis, tmax), hit when entry < exit) on all eight boxes as 8-lane vectors,
    written in LLVM IR: numba compiled the loop with a bit per box to 4-lane
    halves and 64-bit shifts.
    """
    sig = types.int32(boxes, r, ox, oy, oz, ix, iy, iz, tmax)

    def codegen(context, builder, signature, args):
        _, hit = _slab_vectors(context, builder, signature, args)
        return builder.zext(builder.bitcast(hit, ir.IntType(8)), _I32)

    return sig, codegen


@intrinsic
def _boxes_entry(typingctx, boxes, r, ox, oy, oz, ix, iy, iz, tmax, entry):
    """As `_boxes_hit`, also writing each box's entry distance to entry[j] (8 float32)."""
    sig = types.int32(boxes, r, ox, oy, oz, ix, iy, iz, tmax, entry)

    def codegen(context, builder, signature, args):
        t0, hit = _slab_vectors(context, builder, signature, args)
        out = context.make_array(signature.args[9])(context, builder, args[9])
        builder.store(t0, builder.bitcast(out.data, _V8F.as_pointer()), align=4)
        return builder.zext(builder.bitcast(hit, ir.IntType(8)), _I32)

    return sig, codegen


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
def _pluecker(tri, b, j, ox, oy, oz, dx, dy, dz):
    """Embree's Pluecker test of triangle j of block b: (inside, numerator T, den).

    Corners relative to the origin, the three edge functions U, V, W,
    inclusive of the edges to one ulp of U + V + W so that a ray through a
    shared edge hits at least one of its triangles; the hit distance is T / den.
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
    return inside, _fma(ax, nx, _fma(ay, ny, az * nz)), den


@njit(cache=True, inline="always", error_model="numpy")
def _triangle_t(tri, b, j, ox, oy, oz, dx, dy, dz, tmax):
    """Distance along the ray to triangle j of block b, or inf when it misses in (0, tmax]."""
    inside, num, den = _pluecker(tri, b, j, ox, oy, oz, dx, dy, dz)
    t = num / den
    ok = inside & (den != 0) & (t > 0) & (t <= tmax)
    return t if ok else np.float32(np.inf)


@njit(cache=True, inline="always", error_model="numpy")
def _triangle_blocks(tri, b, j, ox, oy, oz, dx, dy, dz, tmax):
    """Whether triangle j of block b blocks the ray in (0, tmax]: Embree's depth test
    without a division, 0 < T sign(den) <= |den| tmax."""
    inside, num, den = _pluecker(tri, b, j, ox, oy, oz, dx, dy, dz)
    signed = num if den > 0 else -num
    return inside & (den != 0) & (signed > 0) & (signed <= abs(den) * tmax)


@njit(cache=True, inline="always", error_model="numpy")
def _block_hits(tri, b, ox, oy, oz, dx, dy, dz, tmax, out_t):
    """Distance to each of the 8 triangles of block b along the ray, inf where it misses."""
    for j in range(8):
        out_t[j] = _triangle_t(tri, b, j, ox, oy, oz, dx, dy, dz, tmax)


@njit(cache=True, inline="always", error_model="numpy")
def _block_hit(tri, b, ox, oy, oz, dx, dy, dz, tmax):
    """Whether the ray hits one of the 8 triangles of block b within tmax."""
    hit = False
    for j in range(8):
        hit |= _triangle_blocks(tri, b, j, ox, oy, oz, dx, dy, dz, tmax)
    return hit


@njit(cache=True, inline="always", error_model="numpy")
def _leaf_hits(tri, lbox, chunk, first, count, ox, oy, oz, dx, dy, dz, ix, iy, iz, tmax):
    """Whether the ray hits a triangle of blocks first .. first + count - 1 within tmax.

    A leaf of one block is tested straight away (the ray has just entered the
    leaf's box, which is about the block's); otherwise the ray first tests the
    leaf's block boxes eight at a time (`lbox`, chunks from `chunk` on) and
    only the blocks it enters.
    """
    if count == 1:
        return _block_hit(tri, first, ox, oy, oz, dx, dy, dz, tmax)
    for c in range((count + 7) >> 3):
        bits = _boxes_hit(lbox, chunk + c, ox, oy, oz, ix, iy, iz, tmax)
        base = first + 8 * c
        for j in range(8):
            if (bits >> j) & 1 and _block_hit(tri, base + j, ox, oy, oz, dx, dy, dz, tmax):
                return True
    return False


@njit(cache=True, inline="always", error_model="numpy")
def _leaf_nearest(tri, lbox, chunk, first, count, ox, oy, oz, dx, dy, dz, ix, iy, iz, tmax,
                  scratch):
    """Nearest hit distance in (0, tmax] among the leaf's blocks and its slot (inf, -1).

    Blocks whose boxes the ray does not enter before the nearest hit so far are
    skipped, as in `_leaf_hits`.
    """
    best = tmax
    slot = -1
    for c in range((count + 7) >> 3):
        base = first + 8 * c
        # One block: the ray has just entered the leaf's box, which is about the block's.
        bits = 1 if count == 1 else _boxes_hit(lbox, chunk + c, ox, oy, oz, ix, iy, iz, best)
        for j in range(min(8, count - 8 * c)):
            if (bits >> j) & 1:
                b = base + j
                _block_hits(tri, b, ox, oy, oz, dx, dy, dz, best, scratch)
                for k in range(8):
                    if scratch[k] < best:
                        best = scratch[k]
                        slot = 8 * b + k
    if slot < 0:
        return np.float32(np.inf), -1
    return best, slot


@njit(cache=True, inline="always", error_model="numpy")
def _walk_step(cbox, cref, leaf_start, leaf_count, leaf_chunk, lbox, tri, stack, sp,
               ox, oy, oz, dx, dy, dz, ix, iy, iz, mask, tmax):
    """One step of an any-hit walk: pop a node and test it; returns (new top, hit).

    An inner node pushes the children the ray enters; a leaf tests its
    triangles. After a hit the top is 0, so the walk ends.
    """
    sp -= 1
    r = stack[sp]
    if r < 0:
        leaf = ~r
        if _leaf_hits(tri, lbox, leaf_chunk[leaf], leaf_start[leaf], leaf_count[leaf],
                      ox, oy, oz, dx, dy, dz, ix, iy, iz, tmax):
            return 0, True
        return sp, False
    hit = _boxes_hit(cbox, r, ox, oy, oz, ix, iy, iz, tmax)
    return _push_children(stack, sp, cref, r, hit, mask), False


@njit(cache=True, inline="always", error_model="numpy")
def _occluded_one(root, cbox, cref, leaf_start, leaf_count, leaf_chunk, lbox, tri, stack,
                  ox, oy, oz, dx, dy, dz, tmax):
    """Whether one ray hits a triangle at 0 < t <= tmax."""
    ix = _inverse(dx)
    iy = _inverse(dy)
    iz = _inverse(dz)
    mask = _octant_mask(dx, dy, dz)
    stack[0] = root
    sp = 1
    hit = False
    while sp > 0:
        sp, hit = _walk_step(cbox, cref, leaf_start, leaf_count, leaf_chunk, lbox, tri, stack,
                             sp, ox, oy, oz, dx, dy, dz, ix, iy, iz, mask, tmax)
    return hit


@njit(cache=True, inline="always", error_model="numpy")
def _occluded_pair(root, cbox, cref, leaf_start, leaf_count, leaf_chunk, lbox, tri,
                   stack_a, stack_b, ax, ay, az, adx, ady, adz, atmax,
                   bx, by, bz, bdx, bdy, bdz, btmax):
    """`_occluded_one` for two rays a and b at once, one step of each in turn.

    A walk is a chain of dependent loads and tests (pop, load the node's
    boxes, test, push), so one ray leaves most of the core idle waiting on
    latency; two independent walks interleaved fill it (measured: 1.25x
    faster per ray on the sphere scene, 1.6x on the floor's texel rays,
    with the same answers).
    """
    aix = _inverse(adx)
    aiy = _inverse(ady)
    aiz = _inverse(adz)
    amask = _octant_mask(adx, ady, adz)
    bix = _inverse(bdx)
    biy = _inverse(bdy)
    biz = _inverse(bdz)
    bmask = _octant_mask(bdx, bdy, bdz)
    stack_a[0] = root
    stack_b[0] = root
    spa = 1
    spb = 1
    hit_a = False
    hit_b = False
    while spa > 0 and spb > 0:
        spa, hit_a = _walk_step(cbox, cref, leaf_start, leaf_count, leaf_chunk, lbox, tri,
                                stack_a, spa, ax, ay, az, adx, ady, adz, aix, aiy, aiz, amask,
                                atmax)
        spb, hit_b = _walk_step(cbox, cref, leaf_start, leaf_count, leaf_chunk, lbox, tri,
                                stack_b, spb, bx, by, bz, bdx, bdy, bdz, bix, biy, biz, bmask,
                                btmax)
    while spa > 0:
        spa, hit_a = _walk_step(cbox, cref, leaf_start, leaf_count, leaf_chunk, lbox, tri,
                                stack_a, spa, ax, ay, az, adx, ady, adz, aix, aiy, aiz, amask,
                                atmax)
    while spb > 0:
        spb, hit_b = _walk_step(cbox, cref, leaf_start, leaf_count, leaf_chunk, lbox, tri,
                                stack_b, spb, bx, by, bz, bdx, bdy, bdz, bix, biy, biz, bmask,
                                btmax)
    return hit_a, hit_b


@njit(parallel=True, cache=True, nogil=True, error_model="numpy")
def occluded(root, cbox, cref, leaf_start, leaf_count, leaf_chunk, lbox, tri, origins,
             directions, tmax, out, n_stack):
    """Write into `out[i]` whether ray i hits any triangle at 0 < t <= tmax[i].

    Rays are walked two at a time (`_occluded_pair`).
    """
    n_rays = origins.shape[0]
    n_blocks = (n_rays + BLOCK - 1) // BLOCK
    for b in prange(n_blocks):
        stack_a = np.empty(n_stack, np.int32)
        stack_b = np.empty(n_stack, np.int32)
        end = min(n_rays, (b + 1) * BLOCK)
        i = b * BLOCK
        while i + 1 < end:
            j = i + 1
            out[i], out[j] = _occluded_pair(
                root, cbox, cref, leaf_start, leaf_count, leaf_chunk, lbox, tri,
                stack_a, stack_b,
                origins[i, 0], origins[i, 1], origins[i, 2],
                directions[i, 0], directions[i, 1], directions[i, 2], tmax[i],
                origins[j, 0], origins[j, 1], origins[j, 2],
                directions[j, 0], directions[j, 1], directions[j, 2], tmax[j],
            )
            i += 2
        if i < end:
            out[i] = _occluded_one(
                root, cbox, cref, leaf_start, leaf_count, leaf_chunk, lbox, tri, stack_a,
                origins[i, 0], origins[i, 1], origins[i, 2],
                directions[i, 0], directions[i, 1], directions[i, 2], tmax[i],
            )


@njit(cache=True, error_model="numpy")
def _nearest_one(root, cbox, cref, leaf_start, leaf_count, leaf_chunk, lbox, tri, stack,
                 stack_t, tn, scratch, ox, oy, oz, dx, dy, dz):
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
            t, s = _leaf_nearest(tri, lbox, leaf_chunk[leaf], leaf_start[leaf],
                                 leaf_count[leaf], ox, oy, oz, dx, dy, dz, ix, iy, iz, best_t,
                                 scratch)
            if s >= 0 and t < best_t:
                best_t = t
                best_slot = s
            continue
        hit = _boxes_entry(cbox, r, ox, oy, oz, ix, iy, iz, best_t, tn)
        order = _PUSH_ORDER[np.uint32(mask << 8) | np.uint32(hit)]
        for k in range(8):
            j = (order >> np.uint32(4 * k)) & np.uint32(7)
            stack[sp + k] = cref[r, j]
            stack_t[sp + k] = tn[j]
        sp += _POPCOUNT[hit]
    return best_t, best_slot


@njit(parallel=True, cache=True, nogil=True, error_model="numpy")
def nearest(root, cbox, cref, leaf_start, leaf_count, leaf_chunk, lbox, tri, origins,
            directions, out_t, out_slot, n_stack):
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
                root, cbox, cref, leaf_start, leaf_count, leaf_chunk, lbox, tri, stack, stack_t, tn,
                scratch,
                origins[i, 0], origins[i, 1], origins[i, 2],
                directions[i, 0], directions[i, 1], directions[i, 2],
            )
            out_t[i] = t
            out_slot[i] = s
