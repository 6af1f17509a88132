"""Small procedural meshes for tests, benchmarks and examples of the baker."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

Mesh = tuple[NDArray[np.float64], NDArray[np.int32]]


def icosphere(subdivisions: int = 2, radius: float = 1.0, center=(0.0, 0.0, 0.0)) -> Mesh:
    """A sphere made by splitting each icosahedron face into 4, `subdivisions` times.

    It has 20 * 4**subdivisions triangles, wound counter-clockwise seen from
    outside (normals point out), with shared vertices.
    """
    t = (1.0 + 5.0**0.5) / 2.0
    verts = [
        (-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0),
        (0, -1, t), (0, 1, t), (0, -1, -t), (0, 1, -t),
        (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1),
    ]
    faces = [
        (0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11),
        (1, 5, 9), (5, 11, 4), (11, 10, 2), (10, 7, 6), (7, 1, 8),
        (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9),
        (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1),
    ]
    points = [np.array(v, np.float64) / np.linalg.norm(v) for v in verts]
    for _ in range(subdivisions):
        midpoints: dict[tuple[int, int], int] = {}

        def midpoint(a: int, b: int, cache=midpoints) -> int:
            key = (min(a, b), max(a, b))
            if key not in cache:
                m = points[a] + points[b]
                points.append(m / np.linalg.norm(m))
                cache[key] = len(points) - 1
            return cache[key]

        refined = []
        for a, b, c in faces:
            ab, bc, ca = midpoint(a, b), midpoint(b, c), midpoint(c, a)
            refined += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        faces = refined
    positions = np.array(points) * radius + np.asarray(center, np.float64)
    return positions, np.array(faces, np.int32)


def box(lo=(0.0, 0.0, 0.0), hi=(1.0, 1.0, 1.0), inward: bool = False) -> Mesh:
    """An axis-aligned box of 12 triangles; normals point out, or in with `inward`."""
    lo = np.asarray(lo, np.float64)
    hi = np.asarray(hi, np.float64)
    corners = np.array(
        [[(hi if (i >> k) & 1 else lo)[k] for k in range(3)] for i in range(8)]
    )
    # Corner i has bit k set when it is on the high side of axis k.
    quads = [
        (0, 2, 6, 4), (1, 3, 7, 5),  # x = lo, x = hi
        (0, 4, 5, 1), (2, 6, 7, 3),  # y = lo, y = hi
        (0, 1, 3, 2), (4, 5, 7, 6),  # z = lo, z = hi
    ]
    faces = []
    for a, b, c, d in quads:
        faces += [(a, b, c), (a, c, d)]
    indices = np.array(faces, np.int32)
    # Wind every face so its normal points away from the centre.
    v = corners[indices]
    normals = np.cross(v[:, 1] - v[:, 0], v[:, 2] - v[:, 0])
    outward = np.einsum("ij,ij->i", normals, v.mean(axis=1) - 0.5 * (lo + hi)) > 0
    indices[~outward] = indices[~outward, ::-1]
    if inward:
        indices = indices[:, ::-1].copy()
    return corners, indices


def merge(*meshes: Mesh) -> Mesh:
    """One mesh holding all the given meshes' triangles."""
    positions, indices, offset = [], [], 0
    for p, i in meshes:
        positions.append(p)
        indices.append(np.asarray(i) + offset)
        offset += len(p)
    return np.concatenate(positions), np.concatenate(indices).astype(np.int32)


def sphere_scene(count: int = 20, subdivisions: int = 4, seed: int = 0) -> Mesh:
    """The benchmark scene: `count` icospheres, radii 0.3 to 1, centres in a 6-unit cube."""
    rng = np.random.default_rng(seed)
    unit = icosphere(subdivisions)
    spheres = []
    for _ in range(count):
        radius = rng.uniform(0.3, 1.0)
        centre = rng.uniform(-3.0, 3.0, 3)
        spheres.append((unit[0] * radius + centre, unit[1]))
    return merge(*spheres)


UVMesh = tuple[NDArray[np.float64], NDArray[np.int32], NDArray[np.float64]]


def uv_box(lo=(0.0, 0.0, 0.0), hi=(1.0, 1.0, 1.0), gutter: float = 0.02) -> UVMesh:
    """A box with its own 4 corners per face and a UV atlas of 3 x 2 cells, one per face.

    Each face fills its cell less `gutter` (in UV units) on every side, so a
    map's dilation has room between the charts. Normals point out.

    Returns:
        (positions 24 x 3, indices 12 x 3, uvs 24 x 2).
    """
    lo = np.asarray(lo, np.float64)
    hi = np.asarray(hi, np.float64)
    positions: list[np.ndarray] = []
    faces: list[tuple[int, int, int]] = []
    uvs: list[tuple[float, float]] = []
    for face in range(6):
        axis, high = divmod(face, 2)
        u_axis, v_axis = (axis + 1) % 3, (axis + 2) % 3
        cell_u, cell_v = face % 3, face // 3
        base = len(positions)
        for su, sv in ((0, 0), (1, 0), (1, 1), (0, 1)):
            p = lo.copy()
            p[axis] = hi[axis] if high else lo[axis]
            p[u_axis] = hi[u_axis] if su else lo[u_axis]
            p[v_axis] = hi[v_axis] if sv else lo[v_axis]
            positions.append(p)
            uvs.append((cell_u / 3 + gutter + su * (1 / 3 - 2 * gutter),
                        cell_v / 2 + gutter + sv * (1 / 2 - 2 * gutter)))
        quad = [(base, base + 1, base + 2), (base, base + 2, base + 3)]
        # (u, v, axis) is right-handed: counter-clockwise in (u, v) faces +axis.
        faces += quad if high else [t[::-1] for t in quad]
    return np.array(positions), np.array(faces, np.int32), np.array(uvs)


def uv_grid(lo=(-1.0, -1.0), hi=(1.0, 1.0), cells: int = 1, height: float = 0.0) -> UVMesh:
    """A floor at y = `height` facing +y, cells x cells quads, UV = its (x, z) in [0, 1].

    Returns:
        (positions, indices, uvs per vertex).
    """
    x = np.linspace(lo[0], hi[0], cells + 1)
    z = np.linspace(lo[1], hi[1], cells + 1)
    xx, zz = np.meshgrid(x, z)
    positions = np.stack([xx.ravel(), np.full(xx.size, height), zz.ravel()], axis=1)
    i, j = np.meshgrid(np.arange(cells), np.arange(cells), indexing="ij")
    a = (i * (cells + 1) + j).ravel()
    b, c, d = a + 1, a + cells + 1, a + cells + 2
    # Rows go up in z and columns in x: (a, c, b) winds counter-clockwise seen from +y.
    indices = np.concatenate([np.stack([a, c, b], 1), np.stack([b, c, d], 1)]).astype(np.int32)
    uvs = np.stack([(xx.ravel() - lo[0]) / (hi[0] - lo[0]),
                    (zz.ravel() - lo[1]) / (hi[1] - lo[1])], axis=1)
    return positions, indices, uvs
