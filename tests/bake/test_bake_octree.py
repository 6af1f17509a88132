"""The octree's ray queries against Embree (embreex), and its structure."""

from __future__ import annotations

import time

import numpy as np
import pytest

# embreex is in the test extra: without it these tests fail rather than skip,
# since a skipped agreement test would let a wrong ray caster pass.
from embreex import rtcore_scene
from embreex.mesh_construction import TriangleMesh

from guikit.bake import Octree, shapes
from guikit.bake._build import triangle_box_overlap
from guikit.bake.octree import DEFAULT_LEAF_SIZE

AGREEMENT = 0.999


class Embree:
    """Embree's answers for a mesh, the reference our octree must agree with."""

    def __init__(self, positions: np.ndarray, indices: np.ndarray) -> None:
        self.scene = rtcore_scene.EmbreeScene()
        self.mesh = TriangleMesh(self.scene, positions.astype(np.float32),
                                 indices.astype(np.int32))

    def occluded(self, origins, directions, tfar) -> np.ndarray:
        tfar = np.broadcast_to(np.asarray(tfar, np.float32), (len(origins),)).copy()
        result = self.scene.run(origins.astype(np.float32), directions.astype(np.float32),
                                dists=tfar, query="OCCLUDED")
        return result == 0

    def distance(self, origins, directions) -> np.ndarray:
        info = self.scene.run(origins.astype(np.float32), directions.astype(np.float32),
                              output=True)
        t = info["tfar"].astype(np.float64)
        t[info["primID"] < 0] = np.inf
        return t


def random_directions(rng: np.random.Generator, n: int) -> np.ndarray:
    d = rng.normal(size=(n, 3))
    return d / np.linalg.norm(d, axis=1, keepdims=True)


def check_agreement(positions, indices, origins, directions, tfar) -> None:
    tree = Octree(positions, indices)
    embree = Embree(positions, indices)
    ours = tree.intersects(origins, directions, tfar)
    theirs = embree.occluded(origins, directions, tfar)
    assert 0.02 < theirs.mean() < 0.98, "the rays must both hit and miss to test anything"
    assert np.mean(ours == theirs) >= AGREEMENT, f"{np.sum(ours != theirs)} of {len(ours)} differ"

    ours_t, ours_tri = tree.first_hit(origins, directions)
    theirs_t = embree.distance(origins, directions)
    both = np.isfinite(ours_t) & np.isfinite(theirs_t)
    assert np.mean(np.isfinite(ours_t) == np.isfinite(theirs_t)) >= AGREEMENT
    close = np.abs(ours_t[both] - theirs_t[both]) <= 1e-4 * np.maximum(theirs_t[both], 1e-6)
    assert np.mean(close) >= AGREEMENT
    assert np.all((ours_tri >= 0) == np.isfinite(ours_t))
    check_triangle_distance(positions, indices, origins, directions, ours_t, ours_tri)


def check_triangle_distance(positions, indices, origins, directions, t, tri) -> None:
    """The triangle first_hit names lies at the distance it gives (its plane does)."""
    hit = tri >= 0
    v = positions[indices[tri[hit]]]
    n = np.cross(v[:, 1] - v[:, 0], v[:, 2] - v[:, 0])
    point = origins[hit] + t[hit, None] * directions[hit]
    offset = np.einsum("ij,ij->i", point - v[:, 0], n) / np.linalg.norm(n, axis=1)
    scale = 1.0 + np.abs(point).max(axis=1)
    assert np.all(np.abs(offset) <= 1e-4 * scale)


def test_random_triangle_soup_agrees_with_embree() -> None:
    rng = np.random.default_rng(1)
    n_tri = 1500
    centres = rng.uniform(-1, 1, (n_tri, 1, 3))
    positions = (centres + rng.normal(scale=0.08, size=(n_tri, 3, 3))).reshape(-1, 3)
    indices = np.arange(3 * n_tri).reshape(-1, 3)
    origins = rng.uniform(-1.2, 1.2, (20000, 3))
    directions = random_directions(rng, 20000)
    tfar = rng.uniform(0.05, 3.0, 20000)
    check_agreement(positions, indices, origins, directions, tfar)


def test_spheres_agree_with_embree_from_the_bake_origins() -> None:
    positions, indices = shapes.sphere_scene(count=6, subdivisions=3, seed=3)
    rng = np.random.default_rng(2)
    v = positions[indices]
    normal = np.cross(v[:, 1] - v[:, 0], v[:, 2] - v[:, 0])
    normal /= np.linalg.norm(normal, axis=1, keepdims=True)
    origins = np.repeat(v.mean(axis=1) + 0.001 * normal, 4, axis=0)
    directions = random_directions(rng, len(origins))
    flip = np.einsum("ij,ij->i", directions, np.repeat(normal, 4, axis=0)) < 0
    directions[flip] *= -1
    check_agreement(positions, indices, origins, directions, np.inf)


def test_boxes_agree_with_embree() -> None:
    rng = np.random.default_rng(3)
    boxes = []
    for _ in range(40):
        lo = rng.uniform(-2, 2, 3)
        boxes.append(shapes.box(lo, lo + rng.uniform(0.1, 1.0, 3)))
    positions, indices = shapes.merge(*boxes)
    origins = rng.uniform(-2.5, 2.5, (20000, 3))
    directions = random_directions(rng, 20000)
    check_agreement(positions, indices, origins, directions, rng.uniform(0.1, 4, 20000))


def test_closed_mesh_with_cavities_agrees_with_embree() -> None:
    # A solid box with three box-shaped holes inside, and rays from inside the holes.
    outer = shapes.box((-2, -2, -2), (2, 2, 2))
    holes = [shapes.box(lo, np.add(lo, 0.8), inward=True)
             for lo in ((-1.5, -1.5, -1.5), (0.2, -0.4, 0.1), (-1.0, 0.6, -0.3))]
    sphere = shapes.icosphere(2, radius=0.3, center=(0.6, 0.0, 0.5))  # floats in a hole
    positions, indices = shapes.merge(outer, *holes, sphere)
    rng = np.random.default_rng(4)
    starts = rng.uniform(0.05, 0.75, (15000, 3))
    corner = np.array([h[0].min(axis=0) for h in holes])[rng.integers(0, 3, 15000)]
    origins = corner + starts
    directions = random_directions(rng, 15000)
    check_agreement(positions, indices, origins, directions, rng.uniform(0.05, 1.5, 15000))


def grid(n: int) -> tuple[np.ndarray, np.ndarray]:
    """An n x n grid of unit squares in z = 0, two triangles each."""
    xs, ys = np.meshgrid(np.arange(n + 1.0), np.arange(n + 1.0), indexing="ij")
    positions = np.stack([xs.ravel(), ys.ravel(), np.zeros(xs.size)], axis=1)
    corner = (np.arange(n)[:, None] * (n + 1) + np.arange(n)[None, :]).ravel()
    a, b, c, d = corner, corner + n + 1, corner + n + 2, corner + 1
    indices = np.concatenate([np.stack([a, b, c], 1), np.stack([a, c, d], 1)])
    return positions, indices


def test_rays_through_edges_and_vertices_agree_with_embree() -> None:
    # Rays aimed exactly at the grid's vertices and at points on its shared
    # edges and diagonals, where a leaky test misses both triangles.
    positions, indices = grid(8)
    rng = np.random.default_rng(5)
    n = 20000
    targets = rng.integers(0, 9, (n, 3)).astype(np.float64)
    targets[:, 2] = 0.0
    along = rng.integers(0, 3, n)
    s = rng.integers(1, 16, n) / 16.0
    targets[along == 1, 0] += s[along == 1] * (targets[along == 1, 0] < 8)  # on x edges
    diag = (along == 2) & (targets[:, 0] < 8) & (targets[:, 1] < 8)
    targets[diag, :2] += s[diag, None]  # on the diagonals
    origins = targets + rng.normal(size=(n, 3)) * [3.0, 3.0, 0.0] + [0, 0, 1.0]
    origins[: n // 2, 2] *= -1  # half from below
    directions = targets - origins
    # Off the grid's border (rounding may carry a ray just past it there).
    inside = np.all((targets[:, :2] > 0) & (targets[:, :2] < 8), axis=1)
    tfar = np.where(rng.random(n) < 0.5, 2.0, 0.5)  # directions reach the target at t = 1
    tree = Octree(positions, indices)
    ours = tree.intersects(origins, directions, tfar)
    theirs = Embree(positions, indices).occluded(origins, directions, tfar)
    assert np.mean(ours == theirs) >= AGREEMENT
    # Watertight where it matters: every ray at an interior target, long enough, hits.
    reach = inside & (tfar == 2.0)
    assert np.mean(ours[reach]) >= AGREEMENT


def test_rays_grazing_along_box_edges_agree_with_embree() -> None:
    # Rays lying in a face's plane, running along its edges and across it.
    positions, indices = shapes.box((0, 0, 0), (1, 1, 1))
    rng = np.random.default_rng(6)
    n = 8000
    origins = np.zeros((n, 3))
    directions = np.zeros((n, 3))
    axis = rng.integers(0, 3, n)
    for k in range(3):
        rows = axis == k
        origins[rows] = rng.integers(0, 2, (rows.sum(), 3)).astype(float)
        origins[rows, k] = -1.0
        directions[rows, k] = 1.0
    tilt = rng.random(n) < 0.5  # half of them cross a face plane at an edge
    directions[tilt] += rng.normal(scale=1e-3, size=(tilt.sum(), 3))
    tree = Octree(positions, indices)
    ours = tree.intersects(origins, directions, 3.0)
    theirs = Embree(positions, indices).occluded(origins, directions, 3.0)
    assert np.mean(ours == theirs) >= AGREEMENT
    assert ours[~tilt].all(), "a ray along an edge of the box meets the faces at its end"


def test_max_distance_is_inclusive_and_per_ray() -> None:
    positions = np.array([[0, 0, 1], [1, 0, 1], [0, 1, 1.0]])
    tree = Octree(positions, [[0, 1, 2]])
    origins = np.array([[0.25, 0.25, 0.0]] * 3)
    directions = np.array([[0, 0, 1.0]] * 3)
    assert tree.intersects(origins, directions, np.array([1.0, 0.999, np.inf])).tolist() == [
        True, False, True]
    assert not tree.intersects(origins[:1], -directions[:1]).any()  # behind: t < 0
    t, tri = tree.first_hit(origins[:1], 2 * directions[:1])
    assert t[0] == pytest.approx(0.5) and tri[0] == 0  # in units of the direction


def test_first_hit_reports_the_nearest_triangle_index() -> None:
    # Three parallel squares at z = 1, 2, 3 listed out of order; the nearest is index 2 or 3.
    squares = [shapes.merge((np.array([[0, 0, z], [1, 0, z], [1, 1, z], [0, 1, z]]),
                             np.array([[0, 1, 2], [0, 2, 3]]))) for z in (3.0, 2.0, 1.0)]
    positions, indices = shapes.merge(*squares)
    tree = Octree(positions, indices)
    t, tri = tree.first_hit([[0.7, 0.2, 0.0], [0.2, 0.7, 0.0], [5, 5, 0]], [[0, 0, 1.0]] * 3)
    assert t[:2] == pytest.approx([1.0, 1.0])
    assert tri[0] == 4 and tri[1] == 5  # triangle (0,1,2) holds x > y, (0,2,3) y > x
    assert t[2] == np.inf and tri[2] == -1


def test_octree_structure_and_stats() -> None:
    positions, indices = shapes.sphere_scene(count=4, subdivisions=4, seed=1)
    tree = Octree(positions, indices)
    stats = tree.stats
    assert stats.triangles == len(indices)
    assert stats.max_triangles_per_leaf < DEFAULT_LEAF_SIZE or stats.depth == 12
    assert stats.node_count > stats.leaf_count > 1
    assert stats.depth >= 2
    assert stats.triangle_refs >= len(indices)
    assert stats.mean_triangles_per_leaf == pytest.approx(stats.triangle_refs / stats.leaf_count)
    small = Octree(positions, indices, leaf_size=8)
    assert small.stats.max_triangles_per_leaf < 8 or small.stats.depth == 12
    assert small.stats.node_count > stats.node_count


def test_a_big_leaf_is_packed_into_compact_blocks_that_rays_skip_by_their_boxes() -> None:
    # One leaf of 2 x 24 x 24 triangles in random order (144 blocks of eight,
    # 18 rows of block boxes): each block is a compact patch, its box holds its
    # triangles, and rays that test only the blocks they enter still agree
    # with Embree.
    positions, indices = grid(24)
    indices = indices[np.random.default_rng(11).permutation(len(indices))]
    tree = Octree(positions, indices, leaf_size=2000)
    assert tree.stats.leaf_count == 1
    blocks = tree._tri.shape[0]
    assert blocks == len(indices) // 8 and tree._lbox.shape[0] == blocks // 8
    lo = tree._lbox[:, :3, :].transpose(0, 2, 1).reshape(-1, 3)
    hi = tree._lbox[:, 3:, :].transpose(0, 2, 1).reshape(-1, 3)
    slot_tri = tree._slot_ids.reshape(-1, 8)
    corners = positions[indices[slot_tri]]  # blocks x 8 x 3 corners x 3
    assert np.all(corners >= lo[:, None, None, :]) and np.all(corners <= hi[:, None, None, :])
    area = np.prod((hi - lo)[:, :2], axis=1)
    assert area.mean() < 10  # eight triangles cover four unit squares (random: about 300)
    rng = np.random.default_rng(12)
    origins = np.column_stack([rng.uniform(-1, 25, 20000), rng.uniform(-1, 25, 20000),
                               rng.uniform(-2, 2, 20000)])
    directions = random_directions(rng, 20000)
    ours = tree.intersects(origins, directions)
    embree = Embree(positions, indices)
    assert np.mean(ours == embree.occluded(origins, directions, np.inf)) >= AGREEMENT
    t, tri = tree.first_hit(origins, directions)
    theirs = embree.distance(origins, directions)
    assert np.mean(np.isfinite(t) == np.isfinite(theirs)) >= AGREEMENT
    check_triangle_distance(positions, indices, origins, directions, t, tri)


def test_each_ray_gets_its_own_answer_whatever_ray_walks_beside_it() -> None:
    # Any-hit rays walk two at a time: a ray that hits at once beside one that
    # walks the whole tree, in both orders, and an odd ray at the end of a
    # block and of the batch, must each get the answer they get alone.
    positions, indices = shapes.sphere_scene(count=6, subdivisions=2, seed=5)
    tree = Octree(positions, indices)
    rng = np.random.default_rng(6)
    n = 1025  # two blocks of 512 rays and one ray left over
    origins = rng.uniform(-4, 4, (n, 3))
    directions = random_directions(rng, n)
    # Every other ray aimed at a vertex: hits and misses side by side.
    aimed = positions[rng.integers(0, len(positions), n)] - origins
    directions[::2] = aimed[::2] / np.linalg.norm(aimed[::2], axis=1, keepdims=True)
    together = tree.intersects(origins, directions)
    assert 0.2 < together.mean() < 0.8
    alone = np.array([tree.intersects(origins[i:i + 1], directions[i:i + 1])[0]
                      for i in range(0, n, 7)])
    assert np.array_equal(together[::7], alone)
    reversed_order = tree.intersects(origins[::-1], directions[::-1])[::-1]
    assert np.array_equal(together, reversed_order)
    shifted = tree.intersects(origins[1:], directions[1:])  # every pair split differently
    assert np.array_equal(together[1:], shifted)
    embree = Embree(positions, indices)
    assert np.mean(together == embree.occluded(origins, directions, np.inf)) >= AGREEMENT


def test_a_triangle_goes_into_every_child_it_overlaps() -> None:
    # One big triangle over four octants: every leaf that holds it shares its area.
    positions = np.array([[-1, -1, 0.0], [1, -1, 0.0], [0, 1, 0.0]])
    many = shapes.merge((positions, [[0, 1, 2]]), *[
        (positions * 0.01 + [x, y, 0.5], [[0, 1, 2]])
        for x in np.linspace(-0.9, 0.9, 9) for y in np.linspace(-0.9, 0.9, 9)])
    tree = Octree(*many, leaf_size=4)
    rng = np.random.default_rng(7)
    points = rng.uniform(-1, 1, (4000, 3)) * [1, 1, 0]
    inside = (points[:, 1] >= -1) & (np.abs(points[:, 0]) <= (1 - points[:, 1]) / 2)
    origins = points[inside] + [0, 0, -1.0]
    t, tri = tree.first_hit(origins, np.tile([0, 0, 1.0], (len(origins), 1)))
    assert np.all(tri == 0) and t == pytest.approx(1.0)


def test_triangle_box_overlap_is_exact() -> None:
    centre, half = np.zeros(3), np.ones(3)
    # Bounding boxes overlap, triangle passes by the box's corner: separated.
    near_corner = np.array([[1.5, 0.0, 1.5], [0.0, 1.5, 1.5], [1.5, 1.5, 0.0]]) + 0.6
    assert not triangle_box_overlap(centre, half, *near_corner)
    assert triangle_box_overlap(centre, half, *(near_corner - 0.7))
    # Touching a face counts: it goes into both neighbours.
    face = np.array([[1.0, -0.5, -0.5], [1.0, 0.5, -0.5], [1.0, 0.0, 0.5]])
    assert triangle_box_overlap(centre, half, *face)
    # A triangle cutting through the box with all corners outside it.
    big = np.array([[-5.0, -5.0, 0.2], [5.0, -5.0, 0.2], [0.0, 5.0, 0.2]])
    assert triangle_box_overlap(centre, half, *big)
    rng = np.random.default_rng(8)
    for _ in range(200):  # against a brute-force test: sample the triangle densely
        tri = rng.uniform(-2, 2, (3, 3))
        w = rng.dirichlet([1, 1, 1], 4000)
        sampled = np.any(np.all(np.abs(w @ tri) <= 1.0, axis=1))
        if sampled:
            assert triangle_box_overlap(centre, half, *tri)


def test_empty_and_degenerate_meshes() -> None:
    empty = Octree(np.zeros((0, 3)), np.zeros((0, 3), int))
    assert empty.stats.node_count == 0
    assert not empty.intersects([[0, 0, 0.0]], [[1, 0, 0.0]]).any()
    t, tri = empty.first_hit([[0, 0, 0.0]], [[1, 0, 0.0]])
    assert t[0] == np.inf and tri[0] == -1
    flat = Octree([[0, 0, 0], [1, 0, 0], [2, 0, 0.0]], [[0, 1, 2]])  # zero area
    assert flat.stats.triangles == 0
    assert Octree(np.zeros((3, 3)), [[0, 1, 2]]).intersects(np.zeros((0, 3)),
                                                            np.zeros((0, 3))).shape == (0,)


def test_ray_arguments_are_checked() -> None:
    tree = Octree(*shapes.box())
    with pytest.raises(ValueError, match="shape"):
        tree.intersects(np.zeros((4, 3)), np.zeros((5, 3)))
    with pytest.raises(ValueError, match=r"origins must have shape \(N, 3\)"):
        tree.first_hit(np.zeros((4, 2)), np.zeros((4, 2)))
    with pytest.raises(ValueError, match="max_distance"):
        tree.intersects(np.zeros((4, 3)), np.ones((4, 3)), np.ones(3))
    with pytest.raises(ValueError, match=r"max_distance\[1\] is nan"):
        tree.intersects(np.zeros((2, 3)), np.ones((2, 3)), [1.0, np.nan])
    with pytest.raises(ValueError, match="leaf_size"):
        Octree(*shapes.box(), leaf_size=0)


def test_a_deep_tree_is_walked_correctly() -> None:
    # Triangles halving in size towards the origin: each split separates the
    # largest from the rest, so the tree goes down to max_depth there.
    k = np.arange(26)
    corner, side = 0.5**k, 0.25 * 0.5**k
    flat = np.zeros_like(corner)
    positions = np.stack([np.stack([corner, corner, flat], 1),
                          np.stack([corner + side, corner, flat], 1),
                          np.stack([corner, corner + side, flat], 1)], 1).reshape(-1, 3)
    indices = np.arange(len(positions)).reshape(-1, 3)
    tree = Octree(positions, indices, leaf_size=2, max_depth=22)
    assert tree.stats.depth == 22
    # Straight down onto each triangle, from as high above it as it is wide.
    origins = np.stack([corner + side / 4, corner + side / 4, corner], 1)
    t, tri = tree.first_hit(origins, np.tile([0.0, 0.0, -1.0], (len(k), 1)))
    assert tri.tolist() == k.tolist()
    assert np.allclose(t, corner, rtol=1e-5)
    rng = np.random.default_rng(9)
    origins = rng.uniform(-0.2, 1.4, (5000, 3)) * [1, 1, 0.1]
    directions = random_directions(rng, 5000)
    ours = tree.intersects(origins, directions)
    theirs = Embree(positions, indices).occluded(origins, directions, np.inf)
    assert np.mean(ours == theirs) >= AGREEMENT


def stacked_quads(copies: int) -> tuple[np.ndarray, np.ndarray]:
    """One unit quad in the y = 0 plane repeated `copies` times: 2 * copies triangles."""
    quad = np.array([[0, 0, 0], [1, 0, 0], [1, 0, 1], [0, 0, 1]], float)
    positions = np.tile(quad, (copies, 1))
    base = 4 * np.arange(copies)[:, None]
    indices = np.concatenate([base + np.array([0, 2, 1]), base + np.array([0, 3, 2])])
    return positions, indices


def test_identical_stacked_triangles_build_fast_into_a_small_tree() -> None:
    # No plane separates identical triangles: the old build copied 60 of them
    # into every octant down to max_depth (98,089 nodes, 2.9 M references).
    positions, indices = stacked_quads(100)
    Octree(*stacked_quads(2), leaf_size=60)  # (the kernels compiled or loaded, untimed)
    started = time.perf_counter()
    tree = Octree(positions, indices, leaf_size=60)
    assert time.perf_counter() - started < 0.5
    stats = tree.stats
    assert stats.triangles == 200
    assert stats.node_count <= 16 and stats.triangle_refs <= 4 * 200
    rng = np.random.default_rng(3)
    origins = np.column_stack([rng.uniform(-0.5, 1.5, 2000), np.ones(2000),
                               rng.uniform(-0.5, 1.5, 2000)])
    directions = np.tile([0.0, -1.0, 0.0], (2000, 1))
    inside = (origins[:, 0] > 0.01) & (origins[:, 0] < 0.99) & (origins[:, 2] > 0.01) & (
        origins[:, 2] < 0.99)
    hit = tree.intersects(origins, directions)
    assert np.array_equal(hit[inside | ~hit], inside[inside | ~hit])
    assert hit[inside].all() and 0.2 < inside.mean() < 0.5
    assert np.mean(hit == Embree(positions, indices).occluded(origins, directions, np.inf)) \
        >= AGREEMENT
    t, tri = tree.first_hit(origins[inside], directions[inside])
    assert np.allclose(t, 1.0) and np.all(tri >= 0)


@pytest.mark.parametrize("copies", [30, 60])
def test_stacked_geometry_beside_other_triangles_stays_bounded(copies: int) -> None:
    # Stacked quads in a scene: separated from the rest, then no more splits.
    stack = stacked_quads(copies)
    ball = shapes.icosphere(2, radius=0.5, center=(3.0, 0.5, 0.5))
    positions, indices = shapes.merge(stack, ball)
    tree = Octree(positions, indices, leaf_size=60)
    assert tree.stats.triangle_refs <= 8 * len(indices)
    assert tree.stats.build_seconds < 0.5
    rng = np.random.default_rng(4)
    origins = rng.uniform(-1, 4, (3000, 3))
    directions = random_directions(rng, 3000)
    ours = tree.intersects(origins, directions)
    assert np.mean(ours == Embree(positions, indices).occluded(origins, directions, np.inf)) \
        >= AGREEMENT


def test_many_triangles_meeting_at_a_point_stop_splitting() -> None:
    # A fan of 300 thin triangles around one vertex: the cells around it keep
    # all of their parent's triangles, so the no-progress rule ends the
    # subdivision long before max_depth, and rays still agree with Embree.
    angles = np.linspace(0, 2 * np.pi, 301)
    rim = np.stack([np.cos(angles), np.sin(angles), np.full(301, 0.3)], axis=1)
    positions = np.vstack([[0, 0, 0], rim])
    indices = np.stack([np.zeros(300, int), np.arange(1, 301), np.arange(2, 302)], axis=1)
    tree = Octree(positions, indices, leaf_size=8, max_depth=40)
    assert tree.stats.depth < 12
    assert tree.stats.triangle_refs < 100 * 300
    rng = np.random.default_rng(9)
    origins = rng.uniform(-1.2, 1.2, (5000, 3))
    directions = random_directions(rng, 5000)
    ours = tree.intersects(origins, directions)
    theirs = Embree(positions, indices).occluded(origins, directions, np.inf)
    assert np.mean(ours == theirs) >= AGREEMENT
    below = np.tile([0.0, 0.0, -1.0], (50, 1))
    t, tri = tree.first_hit(below, np.tile([1e-4, 0.0, 1.0], (50, 1)))  # just by the apex
    assert np.all(tri >= 0) and np.allclose(t, 1.0, atol=1e-3)


def test_positions_beyond_float32_are_refused() -> None:
    # 1e39 is finite in float64 but inf in the float32 ray tests: its
    # triangle would silently miss every ray.
    with pytest.raises(ValueError, match=r"positions\[1, 0\] = 1e\+39 overflows float32"):
        Octree([[0, 0, 0], [1e39, 0, 0], [0, 1, 0]], [[0, 1, 2]])
    Octree([[0, 0, 0], [3e38, 0, 0], [0, 1, 0]], [[0, 1, 2]])  # the largest still works
