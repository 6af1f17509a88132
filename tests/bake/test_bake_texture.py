"""AO texture maps (guikit.bake.bake_texture_ao) against Embree, dilation, seeds, bad input."""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np
import pytest

# embreex is in the test extra: the reference must be there, never skipped.
from embreex import rtcore_scene
from embreex.mesh_construction import TriangleMesh

from guikit.bake import (
    ORIGIN_OFFSET,
    BakeWarning,
    Octree,
    bake_texture_ao,
    cached_texture_bake,
    hemisphere_directions,
    shapes,
    texture_cache_key,
)
from guikit.bake.octree import GATHER_REACH
from guikit.bake.texture import TexelSamples, image_to_map, map_to_image, texture_rays

FLOOR = shapes.uv_grid((-2.0, -2.0), (2.0, 2.0), cells=4)
BLOCK = shapes.box((-0.5, 0.0, -0.5), (0.5, 1.0, 0.5))  # stands on the floor's centre


def embree_occluded(positions, indices, origins, directions, tfar=np.inf) -> np.ndarray:
    scene = rtcore_scene.EmbreeScene()
    TriangleMesh(scene, np.asarray(positions, np.float32), np.asarray(indices, np.int32))
    dists = np.full(len(origins), tfar, np.float32)
    return scene.run(np.asarray(origins, np.float32), np.asarray(directions, np.float32),
                     dists=dists, query="OCCLUDED") == 0


def reference_map(positions, indices, corner_uv, size, rays, seed, occluders=None,
                  tfar=np.inf) -> tuple[np.ndarray, np.ndarray]:
    """Access per texel from texel centres found here and rays cast by Embree.

    Independent of guikit's texel code: for every texel centre, the first
    triangle whose UV triangle holds it gives the point by barycentrics.

    Returns:
        (access per covered texel, flat texel indices).
    """
    positions = np.asarray(positions, np.float64)
    centres = (np.arange(size) + 0.5) / size
    u, v = (g.ravel() for g in np.meshgrid(centres, centres))
    owner = np.full(size * size, -1)
    weights = np.zeros((size * size, 3))
    for t, (a, b, c) in enumerate(corner_uv):
        m = np.array([[b[0] - a[0], c[0] - a[0]], [b[1] - a[1], c[1] - a[1]]])
        w1, w2 = np.linalg.solve(m, np.stack([u - a[0], v - a[1]]))
        inside = (w1 >= -1e-9) & (w2 >= -1e-9) & (1 - w1 - w2 >= -1e-9) & (owner < 0)
        owner[inside] = t
        weights[inside] = np.stack([1 - w1 - w2, w1, w2], 1)[inside]
    texel = np.flatnonzero(owner >= 0)
    corners = positions[np.asarray(indices)[owner[texel]]]
    points = np.einsum("nk,nkj->nj", weights[texel], corners)
    n = np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])
    n /= np.linalg.norm(n, axis=1, keepdims=True)
    directions = hemisphere_directions(n, rays, np.random.default_rng(seed))
    origins = np.repeat(points + ORIGIN_OFFSET * n, rays, axis=0)
    scene_p, scene_i = (positions, indices) if occluders is None else shapes.merge(
        (positions, indices), occluders)
    blocked = embree_occluded(scene_p, scene_i, origins, directions.reshape(-1, 3), tfar)
    return 1.0 - blocked.reshape(-1, rays).mean(axis=1), texel


def assert_within_noise(ours: np.ndarray, theirs: np.ndarray, rays: int, rays_ref: int) -> None:
    """Texel by texel, the difference is what two independent estimates' noise allows."""
    p = np.clip(0.5 * (ours + theirs), 0.02, 0.98)
    sigma = np.sqrt(p * (1 - p) * (1 / rays + 1 / rays_ref))
    z = (ours - theirs) / sigma
    assert abs(np.mean(ours - theirs)) < 3 * np.sqrt(np.mean(sigma**2) / len(z)) + 1e-3
    assert np.mean(np.abs(z)) < 1.0  # 0.80 for normal noise
    assert np.mean(np.abs(z) > 4.5) < 0.002


def test_a_closed_cube_is_dark_inside_and_open_outside() -> None:
    positions, indices, uvs = shapes.uv_box()
    outside = bake_texture_ao(positions, indices, uvs, size=48, rays=16)
    inside = bake_texture_ao(positions, indices[:, ::-1], uvs, size=48, rays=16)
    covered = TexelSamples(positions, indices, uvs, 48).texel
    assert np.all(outside.ravel()[covered] == 1.0)
    assert np.all(inside.ravel()[covered] == 0.0)
    assert 0.7 * 48 * 48 < len(covered) < 0.95 * 48 * 48  # six charts and their gutters


def test_a_unit_cube_on_a_floor_matches_embree_within_noise() -> None:
    positions, indices, uvs = shapes.uv_box()
    floor = shapes.box((-3.0, -0.2, -3.0), (4.0, 0.0, 4.0))
    wall = shapes.box((1.05, 0.0, -1.0), (1.3, 2.0, 2.0))
    others = shapes.merge(floor, wall)
    ours = bake_texture_ao(positions, indices, uvs, size=48, rays=64, occluders=others)
    theirs, texel = reference_map(positions, indices, uvs[indices], 48, 256, seed=7,
                                  occluders=others)
    # The same texels (the bake walks them tile by tile, the reference row by row).
    assert np.array_equal(texel, np.sort(TexelSamples(positions, indices, uvs, 48).texel))
    assert theirs.min() < 0.3 and theirs.max() > 0.8  # shaded and open texels both
    assert_within_noise(ours.ravel()[texel], theirs, 64, 256)


SPHERES = shapes.sphere_scene(count=6, subdivisions=2, seed=2)


@pytest.mark.parametrize(
    ("max_distance", "occluders", "rays"),
    [(None, BLOCK, 32), (0.3, BLOCK, 32), (None, SPHERES, 32), (0.5, SPHERES, 32),
     (None, SPHERES, 33)],
    ids=["block, unlimited", "block, 0.3", "spheres, unlimited", "spheres, 0.5",
         "spheres, unlimited, odd ray count"],
)
def test_the_same_rays_give_embrees_answer_texel_for_texel(max_distance, occluders,
                                                           rays) -> None:
    # The kernel makes its rays itself and, for rays short against the scene
    # (0.3, 0.5), gathers the leaves they can reach first; Embree, given the
    # same rays (texture_rays), must agree. Near the spheres some texels have
    # too many leaves in reach and walk the tree instead; long rays always do,
    # two at a time (an odd count leaves one ray to walk alone).
    samples = TexelSamples(*FLOOR, 40)
    origins, directions = texture_rays(samples, rays, seed=3)
    scene = shapes.merge(FLOOR[:2], occluders)
    tree_map = bake_texture_ao(*FLOOR, size=40, rays=rays, seed=3, occluders=occluders,
                               padding=0, max_distance=max_distance)
    tfar = np.inf if max_distance is None else max_distance
    blocked = embree_occluded(*scene, origins, directions, tfar)
    embree_access = 1.0 - blocked.reshape(-1, rays).mean(axis=1)
    ours = tree_map.ravel()[samples.texel]
    assert np.ptp(embree_access) > 0.3  # dark and light texels both
    tree = Octree(*scene)
    gathers = max_distance is not None and max_distance < GATHER_REACH * tree._extent
    assert gathers == (max_distance is not None)
    assert np.mean(np.abs(ours - embree_access) < 1e-6) >= 0.999


@pytest.mark.parametrize(("weighting", "mean_cos"), [("uniform", 0.5), ("cosine", 2 / 3)])
def test_texel_directions_cover_the_hemisphere(weighting: str, mean_cos: float) -> None:
    positions, indices, uvs = shapes.uv_box()
    samples = TexelSamples(positions, indices, uvs, 24)
    _, directions = texture_rays(samples, 64, seed=1, weighting=weighting)
    normals = np.repeat(samples.normals, 64, axis=0)
    assert np.allclose(np.linalg.norm(directions, axis=1), 1.0, atol=1e-6)
    cos = np.einsum("ij,ij->i", directions, normals)
    assert cos.min() >= 0.0
    assert cos.mean() == pytest.approx(mean_cos, abs=0.005)  # stratified: close already
    # Each texel's lattice spreads over the whole hemisphere: its mean cosine is exact too.
    per_texel = cos.reshape(-1, 64).mean(axis=1)
    assert np.abs(per_texel - mean_cos).max() < 0.02


def test_cosine_weighting_sees_less_of_a_wall() -> None:
    wall = shapes.box((0.8, 0.0, -2.0), (1.0, 2.0, 2.0))
    plain = bake_texture_ao(*FLOOR, size=32, rays=64, occluders=wall)
    weighted = bake_texture_ao(*FLOOR, size=32, rays=64, occluders=wall, weighting="cosine")
    near = (np.arange(32) + 0.5) / 32 * 4 - 2
    strip = (near > -1.5) & (near < 0.0)  # texel columns a metre or so before the wall
    assert weighted[:, strip].mean() > plain[:, strip].mean() + 0.03


def test_a_floor_with_a_box_matches_embree_and_shows_the_contact_shadow() -> None:
    ours = bake_texture_ao(*FLOOR, size=64, rays=64, occluders=BLOCK, max_distance=1.5)
    theirs, texel = reference_map(FLOOR[0], FLOOR[1], FLOOR[2][FLOOR[1]], 64, 256, seed=11,
                                  occluders=BLOCK, tfar=1.5)
    assert_within_noise(ours.ravel()[texel], theirs, 64, 256)
    # The floor under the box is closed, next to it dark, far from it open.
    centre = (np.arange(64) + 0.5) / 64 * 4 - 2  # texel centres in world x (and z)
    x, z = np.meshgrid(centre, centre)
    gap = np.maximum(np.abs(x), np.abs(z)) - 0.5
    assert ours[gap < -0.1].max() == 0.0
    assert ours[(gap > 0) & (gap < 0.1)].mean() < 0.75
    assert ours[gap > 1.2].mean() > 0.95
    near, far = ours[(gap > 0.05) & (gap < 0.3)].mean(), ours[(gap > 0.6) & (gap < 0.9)].mean()
    assert near < far


def roofed_triangle(size: int = 32):
    """One triangle in the middle of UV space, under a roof: access well below 1."""
    positions = np.array([[0, 0, 0], [1, 0, 0], [0, 0, 1.0]])
    indices = np.array([[0, 2, 1]])
    uvs = np.array([[0.3, 0.3], [0.7, 0.3], [0.3, 0.7]])
    roof = (np.array([[-10, 0.3, -10], [30, 0.3, -10], [-10, 0.3, 30.0]]), np.array([[0, 1, 2]]))
    return positions, indices, uvs, roof


def chebyshev_rings(known: np.ndarray, rings: int) -> np.ndarray:
    """Distance (in texels, 8-neighbourhood) of each texel to the known ones, up to rings+1."""
    distance = np.where(known, 0, rings + 1)
    grown = known.copy()
    for ring in range(1, rings + 1):
        padded = np.pad(grown, 1)
        near = np.zeros_like(grown)
        for di in (-1, 0, 1):
            for dj in (-1, 0, 1):
                near |= padded[1 + di: 1 + di + grown.shape[0], 1 + dj: 1 + dj + grown.shape[1]]
        distance[near & ~grown] = ring
        grown = near
    return distance


@pytest.mark.parametrize("padding", [0, 1, 3])
def test_dilation_fills_every_uncovered_texel_within_padding(padding: int) -> None:
    positions, indices, uvs, roof = roofed_triangle()
    access = bake_texture_ao(positions, indices, uvs, size=32, rays=32, padding=padding,
                             occluders=roof)
    known = np.zeros(32 * 32, bool)
    known[TexelSamples(positions, indices, uvs, 32).texel] = True
    known = known.reshape(32, 32)
    rings = chebyshev_rings(known, padding)
    covered = access[known]
    assert covered.max() < 0.9  # the roof shades every covered texel
    filled = access[(rings >= 1) & (rings <= padding)]
    assert len(filled) > 0 or padding == 0
    assert np.all((filled >= covered.min()) & (filled <= covered.max()))
    assert np.all(access[rings > padding] == 1.0)  # beyond the padding: open


def test_bilinear_lookups_at_a_chart_border_see_no_seam() -> None:
    positions, indices, uvs, roof = roofed_triangle(32)
    access = bake_texture_ao(positions, indices, uvs, size=32, rays=64, occluders=roof)
    interior = access[TexelSamples(positions, indices, uvs, 32).texel // 32,
                      TexelSamples(positions, indices, uvs, 32).texel % 32]
    # Points along the hypotenuse, just inside the triangle, looked up bilinearly.
    t = np.linspace(0.05, 0.95, 50)
    u, v = 0.7 - 0.4 * t - 0.002, 0.3 + 0.4 * t - 0.002
    x, y = u * 32 - 0.5, v * 32 - 0.5
    x0, y0 = np.floor(x).astype(int), np.floor(y).astype(int)
    fx, fy = x - x0, y - y0
    sample = ((1 - fx) * (1 - fy) * access[y0, x0] + fx * (1 - fy) * access[y0, x0 + 1]
              + (1 - fx) * fy * access[y0 + 1, x0] + fx * fy * access[y0 + 1, x0 + 1])
    assert sample.max() <= interior.max() + 1e-6  # no white (1.0) texel leaks in


def test_the_same_seed_gives_the_same_map_and_another_seed_another() -> None:
    first = bake_texture_ao(*FLOOR, size=32, rays=16, seed=5, occluders=BLOCK)
    again = bake_texture_ao(*FLOOR, size=32, rays=16, seed=5, occluders=BLOCK)
    other = bake_texture_ao(*FLOOR, size=32, rays=16, seed=6, occluders=BLOCK)
    assert first.dtype == np.float32 and first.shape == (32, 32)
    assert np.array_equal(first, again)
    assert not np.array_equal(first, other)


def test_per_corner_uvs_and_flat_normals_give_the_per_vertex_result() -> None:
    positions, indices, uvs = FLOOR
    per_vertex = bake_texture_ao(positions, indices, uvs, size=24, rays=16, occluders=BLOCK)
    per_corner = bake_texture_ao(positions, indices, uvs[indices], size=24, rays=16,
                                 occluders=BLOCK)
    up = np.tile([0.0, 1.0, 0.0], (len(positions), 1))
    normals = bake_texture_ao(positions, indices, uvs, size=24, rays=16, occluders=BLOCK,
                              normals=up)
    assert np.array_equal(per_vertex, per_corner)
    assert np.allclose(per_vertex, normals, atol=1e-6)


def test_progress_counts_texels() -> None:
    calls: list[tuple[int, int]] = []
    bake_texture_ao(*FLOOR, size=16, rays=4, progress=lambda d, t: calls.append((d, t)))
    assert calls[-1] == (256, 256)  # the grid covers every texel centre


def test_uv_overlaps_and_zero_area_uv_triangles_are_reported() -> None:
    positions, indices, uvs = shapes.uv_box()
    stacked = uvs.copy()
    stacked[4:8] = stacked[0:4]  # face 1 drawn onto face 0's chart
    with pytest.warns(BakeWarning, match=r"overlap in UV space on \d+ texel\(s\) \(first: "
                                         r"triangles \d+ and \d+\)"):
        bake_texture_ao(positions, indices, stacked, size=24, rays=4)
    flat = uvs.copy()
    flat[8:12] = [0.5, 0.5]
    with pytest.warns(BakeWarning, match=r"2 triangle\(s\) have zero area in UV space "
                                         r"\(first: triangle 4\)"):
        bake_texture_ao(positions, indices, flat, size=24, rays=4)
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # a clean layout, with shared edges: no report
        bake_texture_ao(*FLOOR, size=24, rays=4)
        bake_texture_ao(positions, indices, uvs, size=24, rays=4)


@pytest.mark.parametrize(
    ("change", "message"),
    [
        (lambda p, i, uv: (p, i, None), r"crate has no UVs"),
        (lambda p, i, uv: (p, i, uv[:, :1]), r"crate: uvs must have shape \(24, 2\)"),
        (lambda p, i, uv: (p, i, uv + np.array([0.0, 1.5])),
         r"crate: triangle 0 corner 0 has a UV outside \[0, 1\]: \(0\.31\d+, 1\.98\)"),
        (lambda p, i, uv: (p, i, np.where(np.arange(24)[:, None] == 5, np.nan, uv)),
         r"crate: triangle 2 corner 1 has no UV \(NaN\)"),
    ],
)
def test_bad_uvs_raise_value_errors_naming_the_mesh(change, message: str) -> None:
    with pytest.raises(ValueError, match=message):
        bake_texture_ao(*change(*shapes.uv_box()), size=8, rays=4, name="crate")


@pytest.mark.parametrize("size", [0, -4, 2.5, "512", True, None, 100_000])
def test_bad_sizes_raise_value_errors_naming_the_size(size) -> None:
    with pytest.raises(ValueError, match=r"size " + ("must be a positive integer, got "
                                                      if size != 100_000 else "")
                       + repr(size).replace(".", r"\.")):
        bake_texture_ao(*FLOOR, size=size)


def test_bad_rays_and_padding_are_refused_before_baking() -> None:
    with pytest.raises(ValueError, match="rays must be at most 65536 per point"):
        bake_texture_ao(*FLOOR, size=8, rays=1_000_000_000)
    with pytest.raises(ValueError, match="padding must be a non-negative integer, got -1"):
        bake_texture_ao(*FLOOR, size=8, padding=-1)


def test_png_images_of_a_map_round_trip_to_8_bits() -> None:
    access = np.linspace(0, 1, 64, dtype=np.float32).reshape(8, 8)
    image = map_to_image(access)
    assert image.shape == (8, 8, 3) and image.dtype == np.uint8
    assert image[0, 0, 0] == 255 * access[-1, 0] // 1 or image[0, 0, 0] == round(
        255 * float(access[-1, 0]))  # v = 1 on the top row
    assert np.abs(image_to_map(image) - access).max() <= 0.5 / 255 + 1e-6


class Counter:
    def __init__(self) -> None:
        self.bakes = 0

    def __call__(self, done: int, total: int) -> None:
        if done == total:
            self.bakes += 1


def test_cached_maps_load_and_corrupt_ones_are_kept_as_bad(tmp_path: Path) -> None:
    counter = Counter()
    options = dict(size=16, rays=8, occluders=BLOCK)
    first = cached_texture_bake(*FLOOR, cache_dir=tmp_path, progress=counter, **options)
    again = cached_texture_bake(*FLOOR, cache_dir=tmp_path, progress=counter, **options)
    assert counter.bakes == 1 and np.array_equal(first, again)
    assert np.array_equal(first, bake_texture_ao(*FLOOR, **options))
    key = texture_cache_key(*FLOOR, **options)
    path = tmp_path / f"{key}.npy"
    assert path.exists()
    assert key != texture_cache_key(*FLOOR, size=16, rays=8)  # the occluders count
    assert key != texture_cache_key(*FLOOR, size=16, rays=8, occluders=BLOCK, padding=2)
    path.write_bytes(b"\x93NUMPY garbage")
    with pytest.warns(BakeWarning, match="corrupt"):
        rebaked = cached_texture_bake(*FLOOR, cache_dir=tmp_path, progress=counter, **options)
    assert counter.bakes == 2 and np.array_equal(rebaked, first)
    assert (tmp_path / f"{key}.npy.bad").read_bytes() == b"\x93NUMPY garbage"
    np.save(path, np.zeros((8, 8), np.float32))  # a map of the wrong size
    with pytest.warns(BakeWarning, match="corrupt"):
        cached_texture_bake(*FLOOR, cache_dir=tmp_path, progress=counter, **options)
    assert counter.bakes == 3
