"""Triangle meshes for the demo scene: grid, box, cylinder, sphere, and helpers.

Pure numpy; no GL. Every generator returns a `Mesh` with outward-facing
counter-clockwise triangles (OpenGL's default front face), unit vertex
normals and texture coordinates per triangle corner, each mesh laid out in
its own unit square without overlaps (for baking AO maps, see
`guikit.bake.bake_texture_ao`). UVs are kept per corner so that wrapped
meshes (the cylinder's side, the sphere) get a seam without new vertices:
positions, normals and indices are what they were before UVs existed.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

UV_GUTTER = 0.01
"""How far every generator's UV charts keep from the edges of their square (and of
each other), so an AO map's dilation has room between them."""


@dataclass(frozen=True)
class Mesh:
    """An indexed triangle mesh.

    Attributes:
        positions: float32 (V, 3).
        normals: float32 (V, 3), unit length.
        indices: uint32 (T, 3), counter-clockwise seen from outside.
        uvs: float32 (T, 3, 2) texture coordinates of each triangle corner in
            [0, 1], or None.
    """

    positions: np.ndarray
    normals: np.ndarray
    indices: np.ndarray
    uvs: np.ndarray | None = None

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
        if self.uvs is not None:
            object.__setattr__(self, "uvs", np.ascontiguousarray(self.uvs, np.float32))
            if self.uvs.shape != (len(self.indices), 3, 2):
                raise ValueError(f"uvs must be (T, 3, 2) = ({len(self.indices)}, 3, 2), got "
                                 f"{self.uvs.shape}")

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
        indices, uvs = self.indices, self.uvs
        if np.linalg.det(m[:3, :3]) < 0.0:  # a mirror flips the winding
            indices = indices[:, ::-1]
            uvs = None if uvs is None else uvs[:, ::-1]
        return Mesh(pos, nrm, indices, uvs)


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
    uvs = None
    if meshes and all(m.uvs is not None for m in meshes):
        uvs = np.concatenate([m.uvs for m in meshes])
    return Mesh(positions, normals, indices, uvs), starts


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
    indices = _grid_indices(rows, columns)
    # u along +x, v along +z: the map is the floor seen from above, the longer
    # side spanning [0, 1] and the other in proportion (square texels).
    longer = max(width, depth)
    planar = np.stack([(xx.ravel() + 0.5 * width) / longer,
                       (zz.ravel() + 0.5 * depth) / longer], axis=1)
    return Mesh(positions, normals, indices, planar[indices])


def _grid_indices(rows: int, columns: int, wrap_columns: bool = False) -> np.ndarray:
    """Two triangles per cell of a rows x columns vertex lattice (row-major).

    The winding is counter-clockwise seen from +y for `grid`'s layout (x to the
    right, z decreasing down the rows).
    """
    cells_x = columns if wrap_columns else columns - 1
    grid_i, grid_j = np.meshgrid(np.arange(rows - 1), np.arange(cells_x), indexing="ij")
    i, j = grid_i.ravel(), grid_j.ravel()
    j1 = (j + 1) % columns
    a = i * columns + j
    b = i * columns + j1
    c = (i + 1) * columns + j
    d = (i + 1) * columns + j1
    return np.concatenate([np.stack([a, b, c], 1), np.stack([b, d, c], 1)])


def box(width: float = 1.0, height: float = 1.0, depth: float = 1.0) -> Mesh:
    """An axis-aligned box centred at the origin with flat-shaded faces (24 vertices).

    Its UVs put each face in a cell of a 3 x 2 grid, inset by UV_GUTTER.
    """
    hx, hy, hz = 0.5 * width, 0.5 * height, 0.5 * depth
    positions: list[np.ndarray] = []
    normals: list[np.ndarray] = []
    indices: list[tuple[int, int, int]] = []
    uvs: list[np.ndarray] = []
    for axis in range(3):
        for sign in (1.0, -1.0):
            cell = 2 * axis + (0 if sign > 0 else 1)
            corner = np.array([(cell % 3) / 3.0, (cell // 3) / 2.0])
            span = np.array([1.0 / 3.0, 0.5]) - 2.0 * UV_GUTTER
            n = np.zeros(3)
            n[axis] = sign
            u = np.zeros(3)
            u[(axis + 1) % 3] = 1.0
            v = np.cross(n, u)
            base = len(positions)
            for su, sv in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
                positions.append((n + su * u + sv * v) * (hx, hy, hz))
                normals.append(n)
                uvs.append(corner + UV_GUTTER + 0.5 * (np.array([su, sv]) + 1.0) * span)
            indices += [(base, base + 1, base + 2), (base, base + 2, base + 3)]
    index_array = np.array(indices)
    return Mesh(np.array(positions), np.array(normals), index_array,
                np.array(uvs)[index_array])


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
    # The side unrolled into the lower 60 % of the square, the caps above it.
    side_uv = _wrap_seam(np.stack([(tt / (2.0 * math.pi)).ravel(),
                                   (yy / height + 0.5).ravel()], axis=1)[side_idx])
    side_uv = UV_GUTTER + side_uv * [1.0 - 2.0 * UV_GUTTER, 0.6 - 2.0 * UV_GUTTER]
    parts = [Mesh(side_pos, side_nrm, side_idx, side_uv)]
    for yc, r, up in ((0.5 * height, top_radius, 1.0), (-0.5 * height, bottom_radius, -1.0)):
        ring = np.stack([r * np.cos(theta), np.full(slices, yc), r * np.sin(theta)], 1)
        pos = np.vstack([[0.0, yc, 0.0], ring])
        nrm = np.tile([0.0, up, 0.0], (slices + 1, 1))
        k = np.arange(slices)
        if up > 0:
            idx = np.stack([np.zeros(slices, int), 1 + (k + 1) % slices, 1 + k], 1)
        else:
            idx = np.stack([np.zeros(slices, int), 1 + k, 1 + (k + 1) % slices], 1)
        # Each cap a disc in its half of the top 40 %: the top cap on the left.
        disc = 0.2 - UV_GUTTER
        centre = np.array([0.25 if up > 0 else 0.75, 0.8])
        unit = np.vstack([[0.0, 0.0], np.stack([np.cos(theta), np.sin(theta)], 1)])
        parts.append(Mesh(pos, nrm, idx, (centre + disc * unit)[idx]))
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
    indices = indices[area > 1e-9]
    # Latitude and longitude, v = 1 at the top; a pole corner takes the u of
    # its triangle's other corners, so the pole's row of triangles is a fan.
    lat_long = np.stack([(tt / (2.0 * math.pi)).ravel(), 1.0 - (pp / math.pi).ravel()], 1)
    corners = lat_long[indices]
    pole = (indices < slices) | (indices >= stacks * slices)
    corners = _wrap_seam(corners, ignore=pole)
    other_u = np.where(pole, 0.0, corners[:, :, 0]).sum(axis=1) / np.maximum(
        (~pole).sum(axis=1), 1)
    corners[:, :, 0] = np.where(pole, other_u[:, None], corners[:, :, 0])
    corners = UV_GUTTER + corners * (1.0 - 2.0 * UV_GUTTER)
    return Mesh(normals * radius, normals, indices, corners)


def _wrap_seam(corners: np.ndarray, ignore: np.ndarray | None = None) -> np.ndarray:
    """Per-corner UVs of a mesh wrapped round in u, with the seam triangles fixed.

    A triangle that crosses the seam has corners at u near 1 and at u = 0;
    those at small u move to u + 1, so the triangle spans the last column
    instead of the whole square.

    Args:
        corners: (T, 3, 2) UVs with u in [0, 1).
        ignore: optional (T, 3) bools of corners whose u means nothing (poles).
    """
    fixed = np.array(corners, np.float64)
    u = fixed[:, :, 0]
    counted = np.ones(u.shape, bool) if ignore is None else ~ignore
    high = np.where(counted, u, -np.inf).max(axis=1)
    low = np.where(counted, u, np.inf).min(axis=1)
    crossing = (high - low > 0.5)[:, None] & (u < 0.5) & counted
    u[crossing] += 1.0
    return fixed


def lattice_uvs(indices: np.ndarray, rows: int, columns: int, aspect: float = 1.0
                ) -> np.ndarray:
    """Per-corner UVs of a mesh whose vertex r * columns + c sits at lattice (r, c).

    Both directions wrap round (a torus, like the demo's knot tube): u runs
    along the rows, v along the columns, and seam triangles are fixed as by
    a wrapped cylinder. `aspect` (v extent / u extent, at most 1) keeps the
    texel density even for a long thin tube.

    Returns:
        float32 (T, 3, 2) in [0, 1].
    """
    idx = np.asarray(indices, np.int64)
    uv = np.stack([(idx // columns) / rows, (idx % columns) / columns], axis=-1)
    uv = _wrap_seam(uv)
    uv = _wrap_seam(uv[:, :, ::-1])[:, :, ::-1]
    scale = np.array([1.0, min(1.0, aspect)]) - 2.0 * UV_GUTTER
    return (UV_GUTTER + uv * scale).astype(np.float32)


def translation(x: float, y: float, z: float) -> np.ndarray:
    """A 4x4 translation matrix (row-major)."""
    m = np.identity(4)
    m[:3, 3] = (x, y, z)
    return m


def scaling(x: float, y: float, z: float) -> np.ndarray:
    """A 4x4 scale matrix."""
    return np.diag([x, y, z, 1.0])


__all__ = ["UV_GUTTER", "Mesh", "box", "cylinder", "grid", "lattice_uvs", "merge", "scaling",
           "smooth_normals", "sphere", "translation"]
