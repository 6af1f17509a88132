"""UVs of the demo scene's meshes and the scene's AO atlas (guikit.scene.geometry, .aomap)."""

from __future__ import annotations

import warnings

import numpy as np
import pytest

from guikit.bake.texture import TexelSamples
from guikit.scene.aomap import bake_scene_aomap, scene_atlas, split_uv_seams
from guikit.scene.geometry import (
    Mesh,
    box,
    cylinder,
    grid,
    lattice_uvs,
    merge,
    scaling,
    sphere,
    translation,
)
from guikit.scene.scene import TILE, Scene, SceneObject, demo_scene

MESHES = {
    "floor": grid(20.0, 30.0, 60, 40),
    "box": box(2.0, 1.0, 2.0),
    "column": cylinder(0.5, 0.5, 3.0, slices=24, stacks=6),
    "sphere": sphere(0.5, slices=20, stacks=14),
}


def uv_areas(uvs: np.ndarray) -> np.ndarray:
    e1, e2 = uvs[:, 1] - uvs[:, 0], uvs[:, 2] - uvs[:, 0]
    return 0.5 * (e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0])


@pytest.mark.parametrize("name", sorted(MESHES))
def test_every_generator_lays_its_mesh_out_in_the_unit_square(name: str) -> None:
    mesh = MESHES[name]
    assert mesh.uvs is not None and mesh.uvs.shape == (mesh.triangle_count, 3, 2)
    assert mesh.uvs.min() >= 0.0 and mesh.uvs.max() <= 1.0
    area = np.abs(uv_areas(mesh.uvs))
    assert area.min() > 1e-7  # no triangle collapsed (the seams are fixed)
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # no overlap, no zero-area UV triangle
        samples = TexelSamples(mesh.positions, mesh.indices.astype(np.int64), mesh.uvs, 128)
    # A layout without overlaps covers as many texels as its UV area says.
    assert len(samples) == pytest.approx(area.sum() * 128 * 128, rel=0.05)


def test_uvs_follow_the_surface_without_stretching_across_a_seam() -> None:
    # A wrapped mesh's seam triangles span one column of the unrolled
    # surface, not the whole square (as they would if the seam were not fixed).
    side = MESHES["column"].uvs[: 2 * 6 * 24]  # the caps come after the side
    for uvs, columns in ((side, 24), (MESHES["sphere"].uvs, 20)):
        span = np.ptp(uvs[:, :, 0], axis=1)
        assert span.max() <= 1.0 / columns + 1e-6


def test_transformed_and_merged_meshes_keep_their_uvs() -> None:
    mesh = MESHES["box"]
    moved = mesh.transformed(translation(1, 2, 3) @ scaling(2, 1, 1))
    assert np.array_equal(moved.uvs, mesh.uvs)
    mirrored = mesh.transformed(scaling(-1, 1, 1))
    assert np.array_equal(mirrored.uvs, mesh.uvs[:, ::-1])  # follows the flipped winding
    both, _ = merge([mesh, moved])
    assert np.array_equal(both.uvs, np.concatenate([mesh.uvs, moved.uvs]))
    plain = Mesh(mesh.positions, mesh.normals, mesh.indices)
    assert merge([mesh, plain])[0].uvs is None
    with pytest.raises(ValueError, match=r"uvs must be \(T, 3, 2\) = \(12, 3, 2\)"):
        Mesh(mesh.positions, mesh.normals, mesh.indices, np.zeros((3, 3, 2)))


def test_lattice_uvs_unroll_a_torus() -> None:
    rows, columns = 8, 5
    i, j = np.meshgrid(np.arange(rows), np.arange(columns), indexing="ij")
    a = (i * columns + j).ravel()
    b = (i * columns + (j + 1) % columns).ravel()
    c = (((i + 1) % rows) * columns + j).ravel()
    uvs = lattice_uvs(np.stack([a, b, c], 1), rows, columns, aspect=0.5)
    assert uvs[:, :, 1].max() <= 0.5 and uvs.min() >= 0.0
    assert np.allclose(np.abs(uv_areas(uvs)), np.abs(uv_areas(uvs))[0])  # all cells alike


def test_the_demo_scene_has_uvs_on_every_object_and_the_knot_loads_them() -> None:
    scene = demo_scene()
    assert all(o.mesh.uvs is not None for o in scene.objects)
    knot = next(o for o in scene.objects if o.name == "knot")
    assert np.ptp(knot.mesh.uvs[:, :, 0]) > 0.9  # the tube unrolled along u


def test_the_atlas_packs_every_object_apart_with_the_floor_largest() -> None:
    scene = demo_scene()
    uvs, charts = scene_atlas(scene, 1024)
    assert uvs.shape == (scene.triangle_count, 3, 2)
    assert uvs.min() > 0.0 and uvs.max() < 1.0
    assert [c.name for c in charts] == [o.name for o in scene.objects]
    start, boxes = 0, []
    for obj in scene.objects:
        part = uvs[start:start + obj.mesh.triangle_count].reshape(-1, 2)
        boxes.append((part.min(axis=0), part.max(axis=0)))
        start += obj.mesh.triangle_count
    gutter = 4 / 1024
    for k, (lo, hi) in enumerate(boxes):
        for lo2, hi2 in boxes[k + 1:]:
            apart = (lo >= hi2 + gutter) | (lo2 >= hi + gutter)
            assert apart.any(), "two charts overlap or touch"
    floor_area = np.prod(boxes[0][1] - boxes[0][0])
    assert floor_area > 0.3 and floor_area == max(np.prod(h - lo) for lo, h in boxes)
    with pytest.raises(ValueError, match="scene object 'bare' has no UVs"):
        bare = Mesh(box().positions, box().normals, box().indices)
        scene_atlas(Scene([SceneObject("bare", bare, TILE)]))


def test_split_uv_seams_gives_one_vertex_per_position_and_uv() -> None:
    mesh = MESHES["column"]
    source, uv, indices = split_uv_seams(mesh, mesh.uvs)
    assert np.array_equal(uv[indices], mesh.uvs)  # every corner keeps its UV
    assert np.array_equal(mesh.positions[source][indices], mesh.positions[mesh.indices])
    # The side's seam column is doubled; nothing else is.
    assert len(mesh.positions) < len(source) <= len(mesh.positions) + 3 * 7


def test_a_small_scene_map_shows_a_contact_shadow_on_the_floor(tmp_path) -> None:
    post = box().transformed(translation(0, 1.0, 0) @ scaling(0.6, 2.0, 0.6))
    scene = Scene([SceneObject("floor", grid(4.0, 4.0, 5, 5), TILE),
                   SceneObject("post", post, TILE)])
    access = bake_scene_aomap(scene, 0.5, size=64, rays=32, cache_dir=tmp_path)
    again = bake_scene_aomap(scene, 0.5, size=64, rays=32, cache_dir=tmp_path)
    assert np.array_equal(access, again) and len(list(tmp_path.glob("*.npy"))) == 1
    uvs, _ = scene_atlas(scene, 64)
    floor = uvs[:scene.objects[0].mesh.triangle_count].reshape(-1, 2)
    lo, hi = (floor.min(axis=0) * 64).astype(int) + 1, (floor.max(axis=0) * 64).astype(int) - 1
    part = access[lo[1]:hi[1], lo[0]:hi[0]]
    # The floor's map: open at its edges, dark in a band around the post.
    assert part[:2].mean() > 0.95 and part.min() < 0.6
