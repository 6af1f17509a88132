"""Mode "aomap": the scene's baked AO atlas applied to the ambient term (real GL, llvmpipe)."""

from __future__ import annotations

import numpy as np
import pytest

from guikit.gl import Framebuffer, Texture2D
from guikit.scene import FlyCamera
from guikit.scene.aomap import bake_scene_aomap, scene_atlas
from guikit.scene.geometry import box, grid, scaling, translation
from guikit.scene.renderer import SceneRenderer
from guikit.scene.scene import TILE, Scene, SceneObject

SIZE = (160, 96)


def floor_and_wall() -> Scene:
    wall = box().transformed(translation(0, 1.5, 0) @ scaling(8, 3, 0.4))
    return Scene([SceneObject("floor", grid(8.0, 8.0, 9, 9), TILE),
                  SceneObject("wall", wall, TILE)])


def corner_camera() -> FlyCamera:
    return FlyCamera(position=(0.0, 1.6, -4.0), pitch=-0.35)


@pytest.fixture
def target(gl_context):
    colour = Texture2D(*SIZE, "rgba8")
    fbo = Framebuffer(colour)
    yield fbo
    fbo.release()
    colour.release()


def test_the_atlas_texture_reaches_the_ambient_term_through_the_uvs(gl_context, target):
    scene = floor_and_wall()
    uvs, _ = scene_atlas(scene, 64)
    # Paint each object's chart (its bounds, 2 texels wider for bilinear
    # taps) with its own value and leave the rest open: a pixel of an object
    # shows its object's value only if its UVs point into its chart.
    access_map = np.ones((64, 64), np.float32)
    start = 0
    for obj, value in zip(scene.objects, (0.25, 0.75), strict=True):
        part = uvs[start:start + obj.mesh.triangle_count].reshape(-1, 2) * 64
        start += obj.mesh.triangle_count
        (x0, y0), (x1, y1) = np.floor(part.min(0)) - 2, np.ceil(part.max(0)) + 2
        access_map[int(y0):int(y1), int(x0):int(x1)] = value
    with SceneRenderer(scene, *SIZE) as renderer:
        renderer.set_mode("off")
        renderer.render(corner_camera(), 0.0, target)
        lit = renderer.read_colour().astype(float)
        renderer.set_aomap(access_map, uvs)
        renderer.set_mode("aomap")
        renderer.render(corner_camera(), 0.0, target)
        access = renderer.read_access()
        darker = renderer.read_colour().astype(float)
        ground = np.isfinite(renderer.read_view_depth())
    assert set(np.unique(np.round(access[ground], 4))) == {0.25, 0.75}  # floor, wall
    drop = (lit - darker)[ground][:, :3]
    assert drop.min() >= -1 and drop.mean() > 1  # the ambient term dims, nothing brightens


def test_a_baked_atlas_darkens_the_floor_at_the_wall_foot(gl_context, target, tmp_path):
    scene = floor_and_wall()
    access_map = bake_scene_aomap(scene, 0.5, size=256, rays=32, cache_dir=tmp_path)
    with SceneRenderer(scene, *SIZE) as renderer:
        renderer.set_aomap(access_map, scene_atlas(scene, 256)[0])
        renderer.set_mode("aomap")
        camera = corner_camera()
        renderer.render(camera, 0.0, target)
        access = renderer.read_access()
        distance = renderer.read_view_depth()
    ground = np.isfinite(distance)
    # Lower rows of the frame are the floor far from the wall: open; the wall
    # foot (the floor just before z = -0.2) is where it darkens.
    assert access[-5:][ground[-5:]].min() > 0.9
    assert access[ground].min() < 0.75


def test_before_its_map_arrives_aomap_draws_no_ao(gl_context, target):
    with SceneRenderer(floor_and_wall(), *SIZE) as renderer:
        renderer.set_mode("aomap")
        renderer.render(corner_camera(), 0.0, target)
        assert np.allclose(renderer.read_access()[np.isfinite(renderer.read_view_depth())],
                           1.0)


def test_game_scene_bakes_the_atlas_in_the_background(gl_context, tmp_path, monkeypatch):
    from demo.game.game_scene import GameScene

    monkeypatch.setenv("GUIKIT_BAKE_CACHE", str(tmp_path / "bake"))
    game = GameScene(scene=floor_and_wall(), profile=False)
    game.set_mode("aomap")
    game.draw(*SIZE, corner_camera())
    if game.baking:
        assert game._gl.mode == "off"
    game.wait_for_bake(timeout=120)
    game.draw(*SIZE, corner_camera())
    assert game._gl.mode == "aomap" and not game.baking
    access = game._gl.read_access()
    ground = np.isfinite(game._gl.read_view_depth())
    assert access[ground].min() < 0.8 < access[ground].max()
    assert len(list((tmp_path / "bake").glob("*.npy"))) == 1
    game.release()
