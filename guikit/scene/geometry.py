"""Triangle meshes for the demo scene: grid, box, cylinder, sphere, and helpers.

Pure numpy; no GL. Every generator returns a `Mesh` with outward-facing
counter-clockwise triangles (OpenGL's default front face) and unit vertex
normals.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Mesh:
    """An indexed triangle mesh.

    Attributes:
        positions: float32 (V, 3).
        normals: float32 (V, 3), unit length.
        indices: uint32 (T, 3), counter-clockwise seen from outside.
    """

    positions: np.ndarray
    normals: np.ndarray
    indices: np.ndarray

    def __post_init__(self) -> None:
        object.__setattr__(self, "positions", np.ascontiguousarray(self.positions, np.float32))
        object.__setattr__(self, "normals", np.ascontiguousarray(self.normals, np.float32))
        object.__setattr__(self, "indices", np.ascontiguousarray(self.indices, np.uint32))
        if self.positions.ndim != 2 or self.positions.shape[1] != 3:
            raise ValueError(f"positions must be (V, 3), got {self.positions.shape}")
        if self.normals.shape != self.positions.shape:
            raise ValueError(f"normals {self.normals.shape} must match positions "
                             f"{self.positions.shape}")
        if self.indices.ndim != 2 or self.indices.shape[1] != 3:
            raise ValueError(f"indices must be (T, 3), got {self.indices.shape}")
        if len(self.indices) and int(self.indices.max()) >= len(self.positions):
            raise ValueError(f"index {int(self.indices.max())} out of range for "
                             f"{len(self.positions)} vertices")

    @property
    def triangle_count(self) -> int:
        """Number of triangles."""
        return len(self.indices)

    def transformed(self, matrix: np.ndarray) -> Mesh:
        """This mesh moved by a 4x4 affine `matrix` (row-major, M @ v).

        Normals go through the inverse transpose, so non-uniform scales stay correct.
        """
        m = np.asarray(matrix, dtype=np.float64)
        pos = self.positions.astype(np.float64) @ m[:3, :3].T + m[:3, 3]
        normal_matrix = np.linalg.inv(m[:3, :3]).T
        nrm = self.normals.astype(np.float64) @ normal_matrix.T
        nrm /= np.maximum(np.linalg.norm(nrm, axis=1, keepdims=True), 1e-12)
        indices = self.indices
        if np.linalg.det(m[:3, :3]) < 0.0:  # a mirror flips the winding
            indices = indices[:, ::-1]
        return Mesh(pos, nrm, indices)

    def triangles(self) -> np.ndarray:
        """Corner positions of every triangle, float32 (T, 3, 3)."""
        return self.positions[self.indices]


def merge(meshes: list[Mesh]) -> tuple[Mesh, np.ndarray]:
    """One mesh holding all of `meshes`, and the first vertex of each part.

    Returns:
        (mesh, starts): starts has len(meshes) + 1 entries, the vertex offsets.
    """
    starts = np.zeros(len(meshes) + 1, dtype=np.int64)
    for i, mesh in enumerate(meshes):
        starts[i + 1] = starts[i] + len(mesh.positions)
    positions = np.concatenate([m.positions for m in meshes])
    normals = np.concatenate([m.normals for m in meshes])
    pairs = zip(meshes, starts[:-1], strict=True)
    indices = np.concatenate([m.indices.astype(np.int64) + s for m, s in pairs])
    return Mesh(positions, normals, indices), starts


def smooth_normals(positions: np.ndarray, indices: np.ndarray) -> np.ndarray:
    """Area-weighted vertex normals, float32 (V, 3)."""
    p = np.asarray(positions, np.float64)
    idx = np.asarray(indices, np.int64)
    face = np.cross(p[idx[:, 1]] - p[idx[:, 0]], p[idx[:, 2]] - p[idx[:, 0]])
    normals = np.zeros_like(p)
    for k in range(3):
        np.add.at(normals, idx[:, k], face)
    length = np.linalg.norm(normals, axis=1, keepdims=True)
    fallback = np.array([0.0, 1.0, 0.0])
    normals = np.where(length > 1e-20, normals / np.maximum(length, 1e-20), fallback)
    return normals.astype(np.float32)


def grid(width: float, depth: float, rows: int, columns: int) -> Mesh:
    """A flat grid in the xz plane centred at the origin, facing +y.

    Args:
        width: extent along x.
        depth: extent along z.
        rows: vertex rows (along z), >= 2.
        columns: vertex columns (along x), >= 2.
    """
    if rows < 2 or columns < 2:
        raise ValueError(f"grid needs at least 2x2 vertices, got {rows}x{columns}")
    x = np.linspace(-0.5 * width, 0.5 * width, columns)
    z = np.linspace(0.5 * depth, -0.5 * depth, rows)
    xx, zz = np.meshgrid(x, z)
    positions = np.stack([xx.ravel(), np.zeros(xx.size), zz.ravel()], axis=1)
    normals = np.tile([0.0, 1.0, 0.0], (len(positions), 1))
    return Mesh(positions, normals, _grid_indices(rows, columns))


def _grid_indices(rows: int, columns: int, wrap_columns: bool = False) -> np.ndarray:
    """Two triangles per cell of a rows x columns vertex lattice (row-major).

    The winding is counter-clockwise seen from +y for `grid`'s layout (x to the
    right, z decreasing down the rows).
    """
    cells_x = columns if wrap_columns else columns - 1
    i, j = np.meshgrid(np.arange(rows - 1), np.arange(cells_x), indexing="ij")
    i, j = i.ravel(), j.ravel()
    j1 = (j + 1) % columns
    a = i * columns + j
    b = i * columns + j1
    c = (i + 1) * columns + j
    d = (i + 1) * columns + j1
    return np.concatenate([np.stack([a, b, c], 1), np.stack([b, d, c], 1)])


def box(width: float = 1.0, height: float = 1.0, depth: float = 1.0) -> Mesh:
    """An axis-aligned box centred at the origin with flat-shaded faces (24 vertices)."""
    hx, hy, hz = 0.5 * width, 0.5 * height, 0.5 * depth
    positions, normals, indices = [], [], []
    for axis in range(3):
        for sign in (1.0, -1.0):
            n = np.zeros(3)
            n[axis] = sign
            u = np.zeros(3)
            u[(axis + 1) % 3] = 1.0
            v = np.cross(n, u)
            base = len(positions)
            for su, sv in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
                positions.append((n + su * u + sv * v) * (hx, hy, hz))
                normals.append(n)
            indices += [(base, base + 1, base + 2), (base, base + 2, base + 3)]
    return Mesh(np.array(positions), np.array(normals), np.array(indices))


def cylinder(bottom_radius: float, top_radius: float, height: float,
             slices: int = 24, stacks: int = 4) -> Mesh:
    """A capped cylinder (or truncated cone) along y, centred at the origin."""
    if slices < 3 or stacks < 1:
        raise ValueError(f"cylinder needs slices >= 3 and stacks >= 1, got {slices}, {stacks}")
    theta = np.linspace(0.0, 2.0 * math.pi, slices, endpoint=False)
    y = np.linspace(-0.5 * height, 0.5 * height, stacks + 1)
    radius = np.linspace(bottom_radius, top_radius, stacks + 1)
    # The side normal tilts by the cone's slope.
    slope = (bottom_radius - top_radius) / height
    tt, yy = np.meshgrid(theta, y)
    rr = np.broadcast_to(radius[:, None], tt.shape)
    side_pos = np.stack([rr * np.cos(tt), yy, rr * np.sin(tt)], -1).reshape(-1, 3)
    side_nrm = np.stack([np.cos(tt), np.full_like(tt, slope), np.sin(tt)], -1).reshape(-1, 3)
    side_nrm /= np.linalg.norm(side_nrm, axis=1, keepdims=True)
    # Rows go up in y, columns go round counter-clockwise seen from above
    # (+x towards +z); the lattice's triangles, turned round, face outwards.
    side_idx = _grid_indices(stacks + 1, slices, wrap_columns=True)[:, [0, 2, 1]]
    parts = [Mesh(side_pos, side_nrm, side_idx)]
    for yc, r, up in ((0.5 * height, top_radius, 1.0), (-0.5 * height, bottom_radius, -1.0)):
        ring = np.stack([r * np.cos(theta), np.full(slices, yc), r * np.sin(theta)], 1)
        pos = np.vstack([[0.0, yc, 0.0], ring])
        nrm = np.tile([0.0, up, 0.0], (slices + 1, 1))
        k = np.arange(slices)
        if up > 0:
            idx = np.stack([np.zeros(slices, int), 1 + (k + 1) % slices, 1 + k], 1)
        else:
            idx = np.stack([np.zeros(slices, int), 1 + k, 1 + (k + 1) % slices], 1)
        parts.append(Mesh(pos, nrm, idx))
    return merge(parts)[0]


def sphere(radius: float, slices: int = 20, stacks: int = 20) -> Mesh:
    """A UV sphere centred at the origin."""
    if slices < 3 or stacks < 2:
        raise ValueError(f"sphere needs slices >= 3 and stacks >= 2, got {slices}, {stacks}")
    phi = np.linspace(0.0, math.pi, stacks + 1)  # from the top (+y) down
    theta = np.linspace(0.0, 2.0 * math.pi, slices, endpoint=False)
    pp, tt = np.meshgrid(phi, theta, indexing="ij")
    normals = np.stack([np.sin(pp) * np.cos(tt), np.cos(pp), np.sin(pp) * np.sin(tt)], -1)
    normals = normals.reshape(-1, 3)
    indices = _grid_indices(stacks + 1, slices, wrap_columns=True)
    # Drop the degenerate triangles at the poles.
    p = normals[indices]
    area = np.linalg.norm(np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]), axis=1)
    return Mesh(normals * radius, normals, indices[area > 1e-9])


def translation(x: float, y: float, z: float) -> np.ndarray:
    """A 4x4 translation matrix (row-major)."""
    m = np.identity(4)
    m[:3, 3] = (x, y, z)
    return m


def scaling(x: float, y: float, z: float) -> np.ndarray:
    """A 4x4 scale matrix."""
    return np.diag([x, y, z, 1.0])


__all__ = ["Mesh", "box", "cylinder", "grid", "merge", "scaling", "smooth_normals", "sphere",
           "translation"]
