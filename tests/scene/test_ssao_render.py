"""The SSAO renderer against a real offscreen GL context, on small scenes."""

from __future__ import annotations

import math

import numpy as np
import pytest
from OpenGL import GL

from guikit.gl import Framebuffer, Texture2D
from guikit.scene import FlyCamera
from guikit.scene.geometry import box, grid, scaling, sphere, translation
from guikit.scene.params import AOParams
from guikit.scene.renderer import SceneRenderer
from guikit.scene.scene import TILE, Scene, SceneObject

SIZE = (160, 96)


def floor_scene(*extra: SceneObject) -> Scene:
    return Scene([SceneObject("floor", grid(20.0, 30.0, 60, 40), TILE), *extra])


def wall() -> SceneObject:
    """A wall whose front face is the plane z = -0.2, standing on the floor."""
    return SceneObject("wall", box().transformed(translation(0, 1.5, 0) @ scaling(8, 3, 0.4)),
                       TILE)


def corner_camera() -> FlyCamera:
    return FlyCamera(position=(0.0, 1.6, -4.0), pitch=-0.35)


def world_positions(renderer: SceneRenderer, camera: FlyCamera) -> np.ndarray:
    """World position of every pixel (H, W, 3) from the renderer's depth; NaN for sky."""
    distance = renderer.read_view_depth().astype(np.float64)
    h, w = distance.shape
    x = (np.arange(w) + 0.5) / w * 2 - 1
    y = 1 - (np.arange(h) + 0.5) / h * 2
    xx, yy = np.meshgrid(x, y)
    p = renderer.proj
    ray = np.stack([xx / p[0, 0], yy / p[1, 1], -np.ones_like(xx)], axis=-1)
    view_pos = ray * np.where(np.isfinite(distance), distance, np.nan)[..., None]
    inverse = np.linalg.inv(renderer.view.astype(np.float64))
    return view_pos @ inverse[:3, :3].T + inverse[:3, 3]


@pytest.fixture
def target(gl_context):
    colour = Texture2D(*SIZE, "rgba8")
    fbo = Framebuffer(colour)
    yield fbo
    fbo.release()
    colour.release()


@pytest.mark.parametrize("mode", ["ssao", "gtao", "crytek"])
def test_a_floor_meeting_a_wall_is_darker_in_the_corner(gl_context, target, mode):
    camera = corner_camera()
    with SceneRenderer(floor_scene(wall()), *SIZE) as renderer:
        renderer.set_mode(mode)
        renderer.render(camera, 0.0, target)
        access = renderer.read_access()
        world = world_positions(renderer, camera)
    on_floor = np.abs(world[..., 1]) < 1e-3
    gap = -0.2 - world[..., 2]  # distance in front of the wall
    near = access[on_floor & (gap > 0.0) & (gap < 0.12)]
    far = access[on_floor & (gap > 1.5)]
    assert near.size > 20 and far.size > 200
    assert far.mean() > 0.97, far.mean()
    # Crytek's depth-only test is the weakest (a sphere of samples, half of it
    # under any floor); the others darken the corner clearly.
    drop = 0.03 if mode == "crytek" else 0.08
    assert near.mean() < far.mean() - drop, (near.mean(), far.mean())


@pytest.mark.parametrize("mode", ["ssao", "gtao", "crytek"])
def test_a_flat_floor_does_not_occlude_itself(gl_context, mode):
    # The epsilon and angle terms at work. The size matters: at a few hundred
    # pixels a texel's depth step on a receding floor is already a few hundredths.
    camera = FlyCamera(position=(0.0, 2.0, -12.0), pitch=-0.3)
    with SceneRenderer(floor_scene(), 320, 192) as renderer:
        renderer.set_mode(mode)
        renderer.render(camera, 0.0)
        access = renderer.read_access()
        world = world_positions(renderer, camera)
    inside = np.isfinite(world[..., 0]) & (np.abs(world[..., 0]) < 8) & (world[..., 2] < 12)
    inside[:4], inside[-4:], inside[:, :4], inside[:, -4:] = False, False, False, False
    values = access[inside]
    assert values.size > 12000
    assert values.mean() > 0.99 and np.percentile(values, 1) > 0.95, \
        (values.mean(), np.percentile(values, 1))


def test_the_blur_smooths_noise_but_keeps_a_depth_edge_sharp(gl_context):
    params = AOParams(blur_count=3)
    with SceneRenderer(floor_scene(), 64, 32, params) as renderer:
        aw, ah = renderer.ao_size
        rng = np.random.default_rng(3)
        access = np.where(np.arange(aw) < aw // 2, 0.3, 0.9)[None, :].repeat(ah, 0)
        noisy = access + rng.uniform(-0.1, 0.1, (ah, aw))
        guide = np.zeros((ah, aw, 4), np.float32)
        guide[..., 2] = 1.0  # every normal faces the camera
        guide[..., 3] = np.where(np.arange(aw) < aw // 2, 5.0, 9.0)[None, :]
        blurred = renderer.blur_map(noisy, guide)
        # Same guide everywhere: the edge between the halves is smeared out.
        guide[..., 3] = 5.0
        smeared = renderer.blur_map(noisy, guide)
    edge = aw // 2
    assert np.abs(blurred - access).max() < 0.05  # noise gone, edge kept
    assert np.allclose(blurred[:, edge - 1], 0.3, atol=0.04)
    assert np.allclose(blurred[:, edge], 0.9, atol=0.04)
    assert np.abs(smeared[:, edge - 1] - 0.3).min() > 0.1


def test_the_equal_pass_shades_every_pixel_exactly_once(gl_context, target):
    # Overlapping, touching objects: a sphere resting in a box, a box through the floor.
    scene = floor_scene(
        SceneObject("box", box().transformed(translation(0, 0.3, 0) @ scaling(2, 1, 2)), TILE),
        SceneObject("ball", sphere(0.8).transformed(translation(0, 1.2, 0)), TILE))
    camera = FlyCamera(position=(0.0, 2.5, -5.0), pitch=-0.35)
    with SceneRenderer(scene, *SIZE) as renderer:
        renderer.overdraw_probe = True  # every shaded fragment adds 1/8 to the colour
        renderer.render(camera, 0.0, target)
        colour = renderer.read_colour()
        distance = renderer.read_view_depth()
    counts = np.round(colour[..., 0] / (255 / 8)).astype(int)
    assert np.isfinite(distance).mean() > 0.5  # plenty of geometry in view
    assert np.all(counts == 1), np.unique(counts, return_counts=True)


def test_resizing_keeps_every_pass_working(gl_context):
    params = AOParams()
    camera = corner_camera()
    with SceneRenderer(floor_scene(wall()), *SIZE, params, profile=True) as renderer:
        for size, scale in (((160, 96), 0.5), ((200, 120), 0.5), ((200, 120), 0.25),
                            ((97, 61), 1.0)):
            params.resolution_scale = scale
            renderer.resize(*size)
            for mode in ("ssao", "crytek", "gtao", "baked", "off"):
                with Texture2D(*size, "rgba8") as colour, Framebuffer(colour) as fbo:
                    renderer.set_mode(mode)
                    renderer.render(camera, 0.3, fbo)
                    image = fbo.read()
                access = renderer.read_access()
                assert GL.glGetError() == GL.GL_NO_ERROR
                assert image.shape == (size[1], size[0], 4) and access.shape == size[::-1]
                assert renderer.ao_size == (math.ceil(size[0] * scale), math.ceil(size[1] * scale))
                assert image[..., :3].std() > 5  # a scene, not a cleared screen
                if mode in ("ssao", "gtao"):
                    assert access.min() < 0.9 < access.max(), (size, mode)  # the corner shows
                elif mode == "crytek":
                    assert access.min() < 0.99 < access.max(), (size, mode)
                else:
                    assert np.allclose(access, 1.0, atol=1e-5)
            assert all(ms >= 0.0 for ms in renderer.pass_ms.values())
            assert renderer.pass_cpu_ms["normals"] > 0.0  # CPU time beside the wall time
            assert all(ms >= 0.0 for ms in renderer.pass_cpu_ms.values())


def test_baked_mode_applies_per_vertex_access_to_the_ambient_term_only(gl_context, target):
    scene = floor_scene()
    camera = FlyCamera(position=(0.0, 2.0, -12.0), pitch=-0.3)
    with SceneRenderer(scene, *SIZE) as renderer:
        renderer.set_mode("off")
        renderer.render(camera, 0.0, target)
        lit = renderer.read_colour().astype(float)
        renderer.set_baked_access(np.full(len(scene.merged.positions), 0.25))
        renderer.set_mode("baked")
        renderer.render(camera, 0.0, target)
        access = renderer.read_access()
        darker = renderer.read_colour().astype(float)
        ground = np.isfinite(renderer.read_view_depth())
    assert np.allclose(access[ground], 0.25, atol=1e-3)
    drop = (lit - darker)[ground][:, :3]
    # ambient = access * (0.4, 0.4, 0.6) * albedo: only that term shrinks, by 3/4.
    expected = 0.75 * np.array([0.4, 0.4, 0.6]) * np.array(TILE.albedo) * 255
    assert np.allclose(np.median(drop, axis=0), expected, atol=2.5)


def test_debug_views_cover_the_corner_or_the_screen(gl_context, target):
    camera = corner_camera()
    with SceneRenderer(floor_scene(wall()), *SIZE) as renderer:
        renderer.render(camera, 0.0, target)
        plain = target.read()
        shots = {}
        for view in ("ambient", "normals", "depth"):
            for corner in (True, False):
                renderer.debug_view, renderer.debug_corner = view, corner
                renderer.render(camera, 0.0, target)
                shots[view, corner] = target.read()
    w, h = SIZE
    top_right = (slice(8, h // 3), slice(w - w // 3 - 8 + 2, w - 10))
    for (_view, corner), image in shots.items():
        changed = np.any(image != plain, axis=2)
        if corner:
            assert changed[top_right].mean() > 0.5 and not changed[h // 2:, : w // 2].any()
        else:
            assert changed.mean() > 0.5
    normals = shots["normals", False]
    assert normals[h - 4, w // 2, 1] > 200  # the floor's view normal points up: green
    ambient = shots["ambient", False]
    assert np.all(ambient[..., 0] == ambient[..., 1])  # grey


def test_shadows_follow_the_lights_and_the_map_is_redrawn_only_when_they_turn(gl_context, target):
    scene = floor_scene(SceneObject("box", box().transformed(
        translation(0, 1.0, 0) @ scaling(1, 2, 1)), TILE))
    camera = FlyCamera(position=(0.0, 8.0, -8.0), pitch=-0.8)
    with SceneRenderer(scene, *SIZE, profile=True) as renderer:
        renderer.set_mode("off")
        renderer.render(camera, 0.0, target)
        first = target.read().astype(int)
        assert renderer.pass_ms["shadow"] > 0.0
        renderer.render(camera, 0.0, target)
        assert renderer.pass_ms["shadow"] == 0.0  # lights did not move: map kept
        assert renderer.pass_cpu_ms["shadow"] == 0.0
        assert np.array_equal(target.read().astype(int), first)
        renderer.render(camera, math.pi, target)  # the main light from the other side
        turned = target.read().astype(int)
    changed = np.abs(turned - first).max(axis=2) > 20
    assert changed.mean() > 0.02  # the box's shadow moved across the floor


def test_game_scene_bakes_in_the_background_and_then_shows_the_bake(gl_context, tmp_path,
                                                                     monkeypatch):
    from demo.game.game_scene import GameScene

    monkeypatch.setenv("GUIKIT_BAKE_CACHE", str(tmp_path / "bake"))
    game = GameScene(scene=floor_scene(wall()), profile=False)
    game.readout_visible = True  # the readout says "baking..." (it starts hidden)
    game.set_mode("baked")
    game.draw(*SIZE, corner_camera())
    if game.baking:  # a frame drawn while the bake runs uses no AO and says so
        assert game._gl.mode == "off"
        assert "baking" in game.hud_lines()[0][0]
    game.wait_for_bake(timeout=60)
    game.draw(*SIZE, corner_camera())
    assert game._gl.mode == "baked"
    assert not game.baking and "baking" not in game.hud_lines()[0][0]
    access = game._gl.read_access()
    ground = np.isfinite(game._gl.read_view_depth())
    assert access[ground].min() < 0.9 < access[ground].max()  # the wall's foot is darker
    assert list((tmp_path / "bake").iterdir())  # the bake was cached, so it runs once
    game.release()


def test_the_shadow_map_drawn_in_its_casters_rectangle_equals_a_fully_cleared_one(gl_context):
    # The shadow pass clears and draws only the rectangle the casters can reach
    # (now and last time); texels they left must be back at the far depth.
    scene = floor_scene(*(SceneObject(f"column {x}", box().transformed(
        translation(x, 1.5, 0) @ scaling(0.5, 3, 0.5)), TILE) for x in (-4.0, 0.0, 4.0)))
    camera = FlyCamera(position=(0.0, 8.0, -8.0), pitch=-0.8)
    with SceneRenderer(scene, *SIZE) as moving, SceneRenderer(scene, *SIZE) as fresh:
        for angle in (0.0, 0.4, 1.2, 2.5):
            moving.render(camera, angle)
            fresh._shadow_rect = None  # as if nothing had been drawn yet: a full clear
            fresh.render(camera, angle)
            rect = moving._shadow_rect
            assert 0 < rect[2] - rect[0] < 2048 and 0 < rect[3] - rect[1] < 2048
            moved, full = moving.shadow_texture.read(), fresh.shadow_texture.read()
            assert np.array_equal(moved, full), angle
            assert (full < 1.0).any()  # the casters are in the map


@pytest.mark.parametrize("mode", ["ssao", "off"])
def test_deferred_lighting_draws_the_old_forward_image(gl_context, mode):
    # The deferred pass shades each geometry pixel once from the normal pass's
    # targets; the old shader drew the scene again with depth test EQUAL. Same
    # picture: within 2/255 on all but a few silhouette pixels (the RGBA16F
    # normal against the interpolated one), none over 16/255 (docs/ssao.md).
    from guikit.scene.renderer import LIGHTING
    from guikit.scene.scene import demo_scene

    assert LIGHTING == ("deferred", "forward")
    with SceneRenderer(demo_scene(), 320, 180) as renderer:
        assert renderer.lighting == "deferred"  # the default
        renderer.set_mode(mode)
        images = {}
        for lighting in ("forward", "deferred"):
            renderer.lighting = lighting
            renderer.render(FlyCamera(), 0.3)
            images[lighting] = renderer.read_colour()[..., :3].astype(int)
    diff = np.abs(images["forward"] - images["deferred"]).max(axis=2)
    assert diff.max() <= 16
    assert np.count_nonzero(diff > 2) <= 0.001 * diff.size
    assert np.mean(diff) < 0.05
    assert images["deferred"].std() > 20  # a scene, not a blank frame


def _fragment_uniforms(program) -> dict[str, int]:
    """Name -> GL type of the uniforms a program's fragment shader reads."""
    names = {}
    count = GL.glGetProgramInterfaceiv(program.id, GL.GL_UNIFORM, GL.GL_ACTIVE_RESOURCES)
    props = (GL.GL_TYPE, GL.GL_REFERENCED_BY_FRAGMENT_SHADER, GL.GL_BLOCK_INDEX)
    for index in range(int(count)):
        values = (GL.GLint * 3)()
        GL.glGetProgramResourceiv(program.id, GL.GL_UNIFORM, index, 3,
                                  (GL.GLenum * 3)(*props), 3, None, values)
        gl_type, in_fragment, block = values
        if in_fragment and block == -1:
            buffer = (GL.GLchar * 64)()
            GL.glGetProgramResourceName(program.id, GL.GL_UNIFORM, index, 64, None, buffer)
            names[bytes(buffer).split(b"\0")[0].decode()] = gl_type
    return names


def test_the_per_pixel_lighting_and_blur_shaders_read_no_uniforms_but_samplers(gl_context):
    # llvmpipe reloads a fragment-shader uniform lane by lane for every 8
    # pixels (about a third of a millisecond per float per 1280x720 pass):
    # the deferred lighting gets its per-frame values as flat and
    # noperspective inputs, and the blur and edge test their constants as
    # #defines. A uniform creeping back in would cost that again.
    samplers = {GL.GL_SAMPLER_2D, GL.GL_SAMPLER_2D_SHADOW}
    from guikit.scene.scene import demo_scene

    with SceneRenderer(demo_scene(), 64, 36) as renderer:
        programs = [*renderer._deferred_programs.values(), renderer._mask_program,
                    *(p for s in renderer._blur_programs.values() for p in s.values())]
        assert len(programs) >= 2 + 1 + 4
        for program in programs:
            uniforms = _fragment_uniforms(program)
            assert uniforms, program.name  # the query works: every one samples something
            assert set(uniforms.values()) <= samplers, (program.name, uniforms)
