"""Numba kernels of the texture bake: each texel's rays made and cast in one pass.

A texel's `rays` directions are a rank-1 lattice over the hemisphere
(stratified in the cosine of the angle to the normal, golden-ratio steps in
azimuth) shifted by two random numbers per texel (a Cranley-Patterson
rotation), so every texel's estimate is unbiased while its noise is far
below that of independent directions. The random numbers come from a
counter-based hash of (seed, texel index): the map depends on nothing else
(not on threads or batches), and nothing per ray is stored in memory. The
triangle test is `guikit.bake._trace`'s, the same as the vertex bake's, so
results agree with Embree's on the same rays (see `texel_directions`, which
writes them out).

Before its rays, each texel gathers the leaves that any of them could reach:
those whose box meets the ball of radius tmax around the origin and is not
wholly below the tangent plane (every ray leaves the surface upwards). Its
rays then test only those leaves' boxes and triangles. Near open floor that
list is empty (the floor's own leaves lie below the plane) and the texel
costs no ray at all; where it would be long, or the rays are long against
the scene, the rays walk the tree as the vertex bake's do. Both give the
same answer.
"""

from __future__ import annotations

import numpy as np
from numba import njit, prange

from guikit.bake._trace import _inverse, _leaf_hits, _occluded_one, _occluded_pair

# Texels per parallel work item.
TEXEL_BLOCK = 64
# Leaves a texel may gather before its rays walk the tree instead: each ray
# tests every gathered leaf's box, which beats the walk only for a few.
MAX_NEAR_LEAVES = 16
_GOLDEN = np.uint64(0x9E3779B97F4A7C15)
_MIX1 = np.uint64(0xBF58476D1CE4E5B9)
_MIX2 = np.uint64(0x94D049BB133111EB)
# The fractional part of the golden ratio: azimuth steps that never line up.
_PHI_FRACTION = 0.6180339887498949


@njit(cache=True, inline="always")
def _splitmix(z):
    """SplitMix64's output function: a well-mixed uint64 of a uint64."""
    z = (z ^ (z >> np.uint64(30))) * _MIX1
    z = (z ^ (z >> np.uint64(27))) * _MIX2
    return z ^ (z >> np.uint64(31))


@njit(cache=True, inline="always")
def texel_shift(seed, texel):
    """Two uniform numbers in [0, 1) for one texel, from the seed and its index only."""
    a = _splitmix(np.uint64(seed) * _GOLDEN + np.uint64(texel))
    b = _splitmix(a + _GOLDEN)
    scale = 1.0 / 9007199254740992.0  # 2 ** -53
    return float(a >> np.uint64(11)) * scale, float(b >> np.uint64(11)) * scale


@njit(cache=True, inline="always")
def _basis(nx, ny, nz):
    """Two unit tangents completing the unit normal to an orthonormal frame (Duff et al.)."""
    sign = 1.0 if nz >= 0.0 else -1.0
    a = -1.0 / (sign + nz)
    b = nx * ny * a
    return (1.0 + sign * nx * nx * a, sign * b, -sign * nx,
            b, sign + ny * ny * a, -ny)


# One azimuth step of the lattice, 2 pi times the golden fraction, as a rotation.
_STEP_COS = float(np.cos(2.0 * np.pi * _PHI_FRACTION))
_STEP_SIN = float(np.sin(2.0 * np.pi * _PHI_FRACTION))


@njit(cache=True, inline="always")
def _first_azimuth(s2):
    """cos and sin of ray 0's azimuth, 2 pi s2; ray k's is k golden steps on."""
    return np.cos(2.0 * np.pi * s2), np.sin(2.0 * np.pi * s2)


@njit(cache=True, inline="always")
def _next_azimuth(c, s):
    """cos and sin one golden step further round: a rotation, not a cos and a sin
    per ray (those, with a float modulo, cost as much as a short ray's walk)."""
    return c * _STEP_COS - s * _STEP_SIN, s * _STEP_COS + c * _STEP_SIN


@njit(cache=True, inline="always")
def _direction(k, rays, s1, cos_phi, sin_phi, nx, ny, nz, tx, ty, tz, bx, by, bz, cosine):
    """Direction k of a texel's lattice around normal n, with tangents t and b, at
    azimuth (cos_phi, sin_phi)."""
    u1 = (k + 0.5) / rays + s1
    if u1 >= 1.0:  # (k + 0.5) / rays and s1 are in [0, 1): their sum mod 1
        u1 -= 1.0
    # Uniform over the hemisphere: cos(theta) uniform; cosine: its square is.
    c = np.sqrt(u1) if cosine else u1
    r = np.sqrt(max(0.0, 1.0 - c * c))
    x = r * cos_phi
    y = r * sin_phi
    return (x * tx + y * bx + c * nx, x * ty + y * by + c * ny, x * tz + y * bz + c * nz)


@njit(cache=True, error_model="numpy")
def _near_leaves(root, cbox, cref, stack, ox, oy, oz, nx, ny, nz, tmax, leaves, boxes,
                 distance):
    """Gather the leaves a ray from o in n's hemisphere can reach within tmax, nearest first.

    Returns:
        How many were written to leaves / boxes, or -1 when more than fit.
    """
    if root < 0:
        leaves[0] = ~root
        for k in range(3):
            boxes[0, k] = -np.inf
            boxes[0, 3 + k] = np.inf
        return 1
    reach = tmax * tmax
    count = 0
    stack[0] = root
    sp = 1
    while sp > 0:
        sp -= 1
        r = stack[sp]
        for j in range(8):
            lx, ly, lz = cbox[r, 0, j], cbox[r, 1, j], cbox[r, 2, j]
            if lx == np.inf:
                continue  # an empty octant
            hx, hy, hz = cbox[r, 3, j], cbox[r, 4, j], cbox[r, 5, j]
            # Squared distance from o to the box, against the ball.
            ex = max(lx - ox, 0.0, ox - hx)
            ey = max(ly - oy, 0.0, oy - hy)
            ez = max(lz - oz, 0.0, oz - hz)
            if ex * ex + ey * ey + ez * ez > reach:
                continue
            # The box's highest point over the tangent plane through o.
            top = (max(nx * (lx - ox), nx * (hx - ox)) + max(ny * (ly - oy), ny * (hy - oy))
                   + max(nz * (lz - oz), nz * (hz - oz)))
            if top < 0.0:
                continue
            child = cref[r, j]
            if child >= 0:
                stack[sp] = child
                sp += 1
                continue
            if count == leaves.shape[0]:
                return -1
            # Insertion by distance, nearest first: an occluded ray stops early.
            gap = ex * ex + ey * ey + ez * ez
            m = count
            while m > 0 and distance[m - 1] > gap:
                leaves[m] = leaves[m - 1]
                distance[m] = distance[m - 1]
                for k in range(6):
                    boxes[m, k] = boxes[m - 1, k]
                m -= 1
            leaves[m] = ~child
            distance[m] = gap
            boxes[m, 0], boxes[m, 1], boxes[m, 2] = lx, ly, lz
            boxes[m, 3], boxes[m, 4], boxes[m, 5] = hx, hy, hz
            count += 1
    return count


@njit(cache=True, inline="always", error_model="numpy")
def _near_blocked(leaf_start, leaf_count, leaf_chunk, lbox, tri, leaves, boxes, n_leaves,
                  ox, oy, oz, dx, dy, dz, tmax):
    """Whether the ray hits a triangle of the gathered leaves within tmax."""
    ix = _inverse(dx)
    iy = _inverse(dy)
    iz = _inverse(dz)
    for m in range(n_leaves):
        ax = (boxes[m, 0] - ox) * ix
        bx = (boxes[m, 3] - ox) * ix
        ay = (boxes[m, 1] - oy) * iy
        by = (boxes[m, 4] - oy) * iy
        az = (boxes[m, 2] - oz) * iz
        bz = (boxes[m, 5] - oz) * iz
        t0 = max(max(min(ax, bx), min(ay, by)), max(min(az, bz), np.float32(0.0)))
        t1 = min(min(max(ax, bx), max(ay, by)), min(max(az, bz), tmax))
        if t0 < t1:
            leaf = leaves[m]
            if _leaf_hits(tri, lbox, leaf_chunk[leaf], leaf_start[leaf], leaf_count[leaf],
                          ox, oy, oz, dx, dy, dz, ix, iy, iz, tmax):
                return True
    return False


@njit(parallel=True, cache=True, nogil=True, error_model="numpy")
def texel_access(root, cbox, cref, leaf_start, leaf_count, leaf_chunk, lbox, tri, origins,
                 normals, texel_ids, rays, seed, tmax, cosine, gather, out, n_stack):
    """Write into out[i] the fraction of texel i's rays that hit nothing within tmax.

    Args:
        root .. tri: The octree's traversal layout (see guikit.bake._trace).
        origins: N x 3 float64 ray origins (surface points lifted off the surface).
        normals: N x 3 float64 unit normals, the hemispheres' axes.
        texel_ids: N int64 map indices of the texels, which seed their rays.
        rays: Rays per texel.
        seed: The bake's seed.
        tmax: float32 ray length.
        cosine: Cosine-weighted directions instead of uniform.
        gather: Gather the leaves in reach first (worth it for rays short
            against the scene; long rays walk the tree straight away).
        out: N float32 results.
        n_stack: Traversal stack entries.
    """
    n = origins.shape[0]
    n_blocks = (n + TEXEL_BLOCK - 1) // TEXEL_BLOCK
    for block in prange(n_blocks):
        stack = np.empty(n_stack, np.int32)
        stack_b = np.empty(n_stack, np.int32)
        leaves = np.empty(MAX_NEAR_LEAVES, np.int32)
        boxes = np.empty((MAX_NEAR_LEAVES, 6), np.float32)
        distance = np.empty(MAX_NEAR_LEAVES, np.float32)
        for i in range(block * TEXEL_BLOCK, min(n, (block + 1) * TEXEL_BLOCK)):
            nx, ny, nz = normals[i, 0], normals[i, 1], normals[i, 2]
            ox = np.float32(origins[i, 0])
            oy = np.float32(origins[i, 1])
            oz = np.float32(origins[i, 2])
            near = -1
            if gather:
                near = _near_leaves(root, cbox, cref, stack, ox, oy, oz, np.float32(nx),
                                    np.float32(ny), np.float32(nz), tmax, leaves, boxes,
                                    distance)
            if near == 0:
                out[i] = 1.0
                continue
            tx, ty, tz, bx, by, bz = _basis(nx, ny, nz)
            s1, s2 = texel_shift(seed, texel_ids[i])
            cos_phi, sin_phi = _first_azimuth(s2)
            if near > 0:
                escaped = 0
                for k in range(rays):
                    dx, dy, dz = _direction(k, rays, s1, cos_phi, sin_phi, nx, ny, nz,
                                            tx, ty, tz, bx, by, bz, cosine)
                    cos_phi, sin_phi = _next_azimuth(cos_phi, sin_phi)
                    if not _near_blocked(leaf_start, leaf_count, leaf_chunk, lbox, tri,
                                         leaves, boxes, near, ox, oy, oz, np.float32(dx),
                                         np.float32(dy), np.float32(dz), tmax):
                        escaped += 1
            else:
                escaped = _walked_escapes(root, cbox, cref, leaf_start, leaf_count,
                                          leaf_chunk, lbox, tri, stack, stack_b, ox, oy, oz,
                                          rays, s1, cos_phi, sin_phi, nx, ny, nz,
                                          tx, ty, tz, bx, by, bz, cosine, tmax)
            out[i] = escaped / rays


@njit(cache=True, inline="always", error_model="numpy")
def _walked_escapes(root, cbox, cref, leaf_start, leaf_count, leaf_chunk, lbox, tri, stack,
                    stack_b, ox, oy, oz, rays, s1, cos_phi, sin_phi, nx, ny, nz,
                    tx, ty, tz, bx, by, bz, cosine, tmax):
    """How many of a texel's rays hit nothing within tmax, each walking the whole tree.

    The rays go two at a time (`guikit.bake._trace._occluded_pair`: two
    interleaved walks keep the core busy where one waits on its loads).
    """
    escaped = 0
    for k in range(0, rays - 1, 2):
        ax, ay, az = _direction(k, rays, s1, cos_phi, sin_phi, nx, ny, nz, tx, ty, tz,
                                bx, by, bz, cosine)
        cos_phi, sin_phi = _next_azimuth(cos_phi, sin_phi)
        cx, cy, cz = _direction(k + 1, rays, s1, cos_phi, sin_phi, nx, ny, nz, tx, ty, tz,
                                bx, by, bz, cosine)
        cos_phi, sin_phi = _next_azimuth(cos_phi, sin_phi)
        hit_a, hit_b = _occluded_pair(
            root, cbox, cref, leaf_start, leaf_count, leaf_chunk, lbox, tri, stack, stack_b,
            ox, oy, oz, np.float32(ax), np.float32(ay), np.float32(az), tmax,
            ox, oy, oz, np.float32(cx), np.float32(cy), np.float32(cz), tmax)
        escaped += (0 if hit_a else 1) + (0 if hit_b else 1)
    if rays % 2:
        dx, dy, dz = _direction(rays - 1, rays, s1, cos_phi, sin_phi, nx, ny, nz, tx, ty, tz,
                                bx, by, bz, cosine)
        if not _occluded_one(root, cbox, cref, leaf_start, leaf_count, leaf_chunk, lbox, tri,
                             stack, ox, oy, oz, np.float32(dx), np.float32(dy), np.float32(dz),
                             tmax):
            escaped += 1
    return escaped


@njit(parallel=True, cache=True, nogil=True)
def texel_directions(normals, texel_ids, rays, seed, cosine, out):
    """Write the directions `texel_access` casts: out[i * rays + k] for texel i's ray k."""
    for i in prange(normals.shape[0]):
        nx, ny, nz = normals[i, 0], normals[i, 1], normals[i, 2]
        tx, ty, tz, bx, by, bz = _basis(nx, ny, nz)
        s1, s2 = texel_shift(seed, texel_ids[i])
        cos_phi, sin_phi = _first_azimuth(s2)
        for k in range(rays):
            dx, dy, dz = _direction(k, rays, s1, cos_phi, sin_phi, nx, ny, nz, tx, ty, tz,
                                    bx, by, bz, cosine)
            cos_phi, sin_phi = _next_azimuth(cos_phi, sin_phi)
            out[i * rays + k, 0] = dx
            out[i * rays + k, 1] = dy
            out[i * rays + k, 2] = dz
