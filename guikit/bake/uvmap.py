"""Texture space for the map bake: which triangle covers each texel, and dilation.

Texel (row i, column j) of a size x size map is the square
``[j, j + 1] x [i, i + 1] / size`` of UV space: its centre is
``u = (j + 0.5) / size, v = (i + 0.5) / size``, so row 0 is v = 0 (the layout
glTexImage2D expects; a PNG shows it flipped, v = 1 on top, see
`guikit.bake.texture`). A texel belongs to the triangle whose UV triangle holds
its centre; texels on an edge shared by two triangles go to either, and
texels whose centre is inside no triangle are filled by `dilate`.
"""

from __future__ import annotations

import numpy as np
from numba import njit
from numpy.typing import NDArray

# Barycentric slack: a texel centre on an edge (rounding either way) is inside.
_EDGE_EPS = 1e-9
# A texel counts as covered twice (overlapping UVs) only when its centre lies
# this far inside both triangles, in barycentric units: centres on a shared
# edge or corner are never reported.
OVERLAP_MARGIN = 1e-4


@njit(cache=True, nogil=True)
def rasterize(uv_px, degenerate, owner, bary, margin):
    """Give each texel the triangle whose UV triangle holds its centre.

    Args:
        uv_px: T x 3 x 2 float64 corners in texel units (u * size, v * size).
        degenerate: T bools, True for triangles to skip (zero UV or 3D area).
        owner: size x size int32, -1 on entry; the triangle of each texel.
        bary: size x size x 2 float32: barycentric weights of corners 1 and 2.
        margin: size x size float32 scratch: how far inside its owner each
            texel centre lies (the smallest barycentric weight).

    Returns:
        (overlapping texels, first triangle, second triangle): texels whose
        centres lie well inside two triangles, and the first such pair.
    """
    size = owner.shape[0]
    overlaps = 0
    first_a = -1
    first_b = -1
    for t in range(uv_px.shape[0]):
        if degenerate[t]:
            continue
        ax, ay = uv_px[t, 0, 0], uv_px[t, 0, 1]
        bx, by = uv_px[t, 1, 0], uv_px[t, 1, 1]
        cx, cy = uv_px[t, 2, 0], uv_px[t, 2, 1]
        area = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax)
        inv = 1.0 / area
        # Texel centres j + 0.5 inside the triangle's bounds.
        j0 = max(0, int(np.ceil(min(ax, min(bx, cx)) - 0.5)))
        j1 = min(size - 1, int(np.floor(max(ax, max(bx, cx)) - 0.5)))
        i0 = max(0, int(np.ceil(min(ay, min(by, cy)) - 0.5)))
        i1 = min(size - 1, int(np.floor(max(ay, max(by, cy)) - 0.5)))
        for i in range(i0, i1 + 1):
            py = i + 0.5
            for j in range(j0, j1 + 1):
                px = j + 0.5
                w1 = ((px - ax) * (cy - ay) - (py - ay) * (cx - ax)) * inv
                w2 = ((bx - ax) * (py - ay) - (by - ay) * (px - ax)) * inv
                w0 = 1.0 - w1 - w2
                inside = min(w0, min(w1, w2))
                if inside < -_EDGE_EPS:
                    continue
                if owner[i, j] >= 0:
                    if inside > OVERLAP_MARGIN and margin[i, j] > OVERLAP_MARGIN:
                        overlaps += 1
                        if first_a < 0:
                            first_a = owner[i, j]
                            first_b = t
                    if inside <= margin[i, j]:
                        continue
                owner[i, j] = t
                margin[i, j] = inside
                bary[i, j, 0] = w1
                bary[i, j, 1] = w2
    return overlaps, first_a, first_b


@njit(cache=True, nogil=True)
def dilate(values, known, passes):
    """Fill unknown texels from their known neighbours, one ring per pass.

    Each pass gives every unknown texel with a known 8-neighbour the mean of
    those neighbours' values; it is known from the next pass on. After
    `passes` passes every texel within that many texels (Chebyshev distance)
    of a known one has a value, so bilinear filtering at a chart's border
    blends only real values.

    Args:
        values: size x size float32, filled in place.
        known: size x size bools, updated in place.
        passes: Rings to fill.
    """
    rows, cols = values.shape
    fresh = np.empty((rows * cols, 2), np.int32)
    fresh_values = np.empty(rows * cols, np.float32)
    for _ in range(passes):
        n_fresh = 0
        for i in range(rows):
            for j in range(cols):
                if known[i, j]:
                    continue
                total = 0.0
                count = 0
                for di in range(-1, 2):
                    for dj in range(-1, 2):
                        y = i + di
                        x = j + dj
                        if 0 <= y < rows and 0 <= x < cols and known[y, x]:
                            total += values[y, x]
                            count += 1
                if count:
                    fresh[n_fresh, 0] = i
                    fresh[n_fresh, 1] = j
                    fresh_values[n_fresh] = total / count
                    n_fresh += 1
        if n_fresh == 0:
            return
        for k in range(n_fresh):
            values[fresh[k, 0], fresh[k, 1]] = fresh_values[k]
            known[fresh[k, 0], fresh[k, 1]] = True


def texel_centres(size: int) -> NDArray[np.float64]:
    """UV of each texel centre, size x size x 2 (u by column, v by row)."""
    centres = (np.arange(size) + 0.5) / size
    u, v = np.meshgrid(centres, centres)
    return np.stack([u, v], axis=-1)
