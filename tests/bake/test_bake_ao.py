"""Per-vertex ambient occlusion: what the bake computes, and what it refuses."""

from __future__ import annotations

import warnings

import numpy as np
import pytest

from guikit.bake import BakeWarning, bake_vertex_ao, hemisphere_directions, shapes


def floor_grid(n: int = 20, size: float = 4.0, z: float = 0.0, up: bool = True):
    """An n x n grid of squares covering [0, size]^2 at height z, facing +z (or -z)."""
    xs, ys = np.meshgrid(np.linspace(0, size, n + 1), np.linspace(0, size, n + 1),
                         indexing="ij")
    positions = np.stack([xs.ravel(), ys.ravel(), np.full(xs.size, z)], axis=1)
    corner = (np.arange(n)[:, None] * (n + 1) + np.arange(n)[None, :]).ravel()
    a, b, c, d = corner, corner + n + 1, corner + n + 2, corner + 1
    indices = np.concatenate([np.stack([a, b, c], 1), np.stack([a, c, d], 1)])
    if not up:
        indices = indices[:, ::-1]
    return positions, indices


def wall(height: float = 2.0, size: float = 4.0):
    """A wall in the plane x = 0 from y = 0 to size, z = 0 to height, facing +x."""
    positions = np.array([[0, 0, 0], [0, size, 0], [0, size, height], [0, 0, height]],
                         float)
    return positions, np.array([[0, 1, 2], [0, 2, 3]])


def test_a_plane_alone_sees_the_whole_sky() -> None:
    access = bake_vertex_ao(*floor_grid(4))
    assert access.dtype == np.float32
    assert np.all(access == 1.0)


def test_inside_a_closed_box_nothing_is_open() -> None:
    access = bake_vertex_ao(*shapes.box(inward=True), rays=64)
    assert np.all(access == 0.0)
    outside = bake_vertex_ao(*shapes.box(), rays=64)  # a convex solid never shades itself
    assert np.all(outside == 1.0)


def test_a_floor_is_darker_next_to_a_wall() -> None:
    floor = floor_grid(20)
    positions, indices = shapes.merge(floor, wall())
    access = bake_vertex_ao(positions, indices, rays=64)[: len(floor[0])]
    x = floor[0][:, 0]
    middle = (floor[0][:, 1] > 1) & (floor[0][:, 1] < 3)  # away from the wall's ends
    near, far = access[middle & (x < 0.5)], access[middle & (x > 3.5)]
    assert near.mean() < 0.75
    assert far.mean() > near.mean() + 0.15
    # Access rises steadily with distance from the wall.
    bands = [access[middle & (x >= lo) & (x < lo + 1)].mean() for lo in range(4)]
    assert bands == sorted(bands)


def test_max_distance_ignores_far_occluders() -> None:
    floor = floor_grid(6, size=2.0)
    ceiling_positions, ceiling_indices = floor_grid(6, size=10.0, z=1.0, up=False)
    ceiling = (ceiling_positions - [4.0, 4.0, 0.0], ceiling_indices)  # overhangs the floor
    positions, indices = shapes.merge(floor, ceiling)
    covered = bake_vertex_ao(positions, indices)[: len(floor[0])]
    assert covered.mean() < 0.3
    short = bake_vertex_ao(positions, indices, max_distance=0.5)[: len(floor[0])]
    assert np.all(short == 1.0)
    with pytest.raises(ValueError, match="max_distance must be positive"):
        bake_vertex_ao(positions, indices, max_distance=0.0)


def test_the_same_seed_gives_the_same_result() -> None:
    mesh = shapes.merge(floor_grid(8), wall())
    first = bake_vertex_ao(*mesh, rays=16, seed=5)
    assert np.array_equal(first, bake_vertex_ao(*mesh, rays=16, seed=5))
    assert not np.array_equal(first, bake_vertex_ao(*mesh, rays=16, seed=6))


def test_cosine_weighting_favours_directions_near_the_normal() -> None:
    rng = np.random.default_rng(0)
    normals = np.tile([0.0, 0.0, 1.0], (2000, 1))
    uniform = hemisphere_directions(normals, 16, rng, "uniform")
    cosine = hemisphere_directions(normals, 16, rng, "cosine")
    assert np.allclose(np.linalg.norm(cosine, axis=-1), 1.0)
    assert uniform[..., 2].min() >= 0 and cosine[..., 2].min() >= 0
    assert uniform[..., 2].mean() == pytest.approx(0.5, abs=0.01)  # E[cos] uniform
    assert cosine[..., 2].mean() == pytest.approx(2 / 3, abs=0.01)  # E[cos] cosine
    # Next to a wall, the occluded directions are low: cosine weighting sees less of them.
    mesh = shapes.merge(floor_grid(12), wall())
    n_floor = len(floor_grid(12)[0])
    plain = bake_vertex_ao(*mesh, rays=64)[:n_floor]
    weighted = bake_vertex_ao(*mesh, rays=64, weighting="cosine")[:n_floor]
    assert weighted.mean() > plain.mean() + 0.02


def test_vertices_average_their_triangles_and_unused_vertices_get_one() -> None:
    # Two triangles share vertices 1 and 2; a roof over the first ends at their
    # shared edge (x + y = 1), so vertex 0 is darker than vertex 3.
    positions = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0], [9, 9, 9]], float)
    indices = np.array([[0, 1, 2], [1, 3, 2]])
    roof = (np.array([[-5, -5, 0.1], [6, -5, 0.1], [-5, 6, 0.1]]), [[0, 2, 1]])
    all_positions, all_indices = shapes.merge((positions, indices), roof)
    access = bake_vertex_ao(all_positions, all_indices, rays=256)
    assert access[4] == 1.0  # in no triangle
    covered, open_ = access[0], access[3]  # each in one triangle only
    assert covered < 0.5 < open_ < 1.0
    assert access[1] == pytest.approx((covered + open_) / 2, abs=1e-6)  # in both
    assert access[2] == access[1]


def test_zero_area_triangles_are_skipped_with_one_warning() -> None:
    positions = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [2, 0, 0], [5, 5, 5]], float)
    indices = np.array([[0, 1, 2], [0, 1, 3], [1, 1, 2], [4, 4, 4]])
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        access = bake_vertex_ao(positions, indices)
    assert len(caught) == 1
    assert issubclass(caught[0].category, BakeWarning)
    assert "3 zero-area" in str(caught[0].message)
    assert access[4] == 1.0 and access[3] == 1.0  # only in skipped triangles
    assert np.all(access == 1.0)


def test_empty_meshes_give_empty_or_open_results() -> None:
    assert bake_vertex_ao(np.zeros((0, 3)), np.zeros((0, 3), int)).shape == (0,)
    assert bake_vertex_ao([], []).shape == (0,)
    assert bake_vertex_ao(np.zeros((3, 3)), np.zeros((0, 3), int)).tolist() == [1, 1, 1]


@pytest.mark.parametrize(
    ("positions", "indices", "message"),
    [
        (np.zeros((3, 3)), [[0, 1, 3]], r"indices\[0, 2\] = 3 is out of range for 3 vertices"),
        (np.zeros((3, 3)), [[0, 1, 2], [0, -1, 2]], r"indices\[1, 1\] = -1 is out of range"),
        ([[0, 0, 0], [1, 0, 0], [0, np.nan, 0]], [[0, 1, 2]], r"positions\[2, 1\] is nan"),
        ([[0, 0, 0], [np.inf, 0, 0], [0, 1, 0]], [[0, 1, 2]], r"positions\[1, 0\] is inf"),
        (np.zeros((3, 2)), [[0, 1, 2]], r"positions must have shape \(N, 3\), got \(3, 2\)"),
        (np.zeros((3, 3)), [[0, 1]], r"indices must have shape \(N, 3\), got \(1, 2\)"),
        (np.zeros((3, 3)), [[0.0, 1.0, 2.0]], "indices must be integers, got dtype float64"),
        (np.array([["a", "b", "c"]] * 3), [[0, 1, 2]], "positions must be a real numeric"),
    ],
)
def test_bad_meshes_raise_value_errors_naming_the_element(positions, indices, message) -> None:
    with pytest.raises(ValueError, match=message):
        bake_vertex_ao(positions, indices)


def test_bad_parameters_raise_value_errors() -> None:
    mesh = floor_grid(2)
    with pytest.raises(ValueError, match="rays must be a positive integer"):
        bake_vertex_ao(*mesh, rays=0)
    with pytest.raises(ValueError, match="weighting must be one of"):
        bake_vertex_ao(*mesh, weighting="gaussian")
    with pytest.raises(ValueError, match="max_distance must be a number"):
        bake_vertex_ao(*mesh, max_distance="far")


def test_progress_reports_triangles_done() -> None:
    calls = []
    bake_vertex_ao(*floor_grid(4), progress=lambda done, total: calls.append((done, total)))
    assert calls and calls[-1] == (32, 32)
    assert [done for done, _ in calls] == sorted(done for done, _ in calls)
