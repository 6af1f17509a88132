"""Dynamic resolution, odd frame sizes, and AO quality against ray tracing, on a real GL context."""

from __future__ import annotations

import importlib.util
import logging
import math
from pathlib import Path

import numpy as np
import pytest
from OpenGL import GL

from guikit.gl import Framebuffer, Texture2D, read_pixels
from guikit.scene import FlyCamera
from guikit.scene.geometry import box, cylinder, grid, scaling, translation
from guikit.scene.params import AOParams
from guikit.scene.renderer import MAX_RENDER_SIZE, SceneRenderer
from guikit.scene.scene import STONE, TILE, Scene, SceneObject

ROOT = Path(__file__).resolve().parents[2]


def column_scene() -> Scene:
    """A floor with a column and a low box on it: contact shadows all round."""
    return Scene([
        SceneObject("floor", grid(20.0, 30.0, 60, 40), TILE, casts_shadow=False),
        SceneObject("column", cylinder(0.5, 0.5, 3.0, 24, 6).transformed(
            translation(-0.9, 1.5, 0.0)), STONE),
        SceneObject("box", box().transformed(translation(1.0, 0.4, 0.3) @ scaling(1.2, 0.8, 1.2)),
                    STONE),
    ])


def low_camera() -> FlyCamera:
    return FlyCamera(position=(0.0, 1.4, -4.5), pitch=-0.22)


def render_image(renderer: SceneRenderer, size: tuple[int, int], camera: FlyCamera) -> np.ndarray:
    with Texture2D(*size, "rgba8") as colour, Framebuffer(colour) as fbo:
        renderer.render(camera, 0.2, fbo)
        return fbo.read()[..., :3].astype(np.float64)


def test_the_3d_passes_draw_at_the_render_scale_and_are_upscaled(gl_context):
    size = (160, 96)
    camera = low_camera()
    with SceneRenderer(column_scene(), *size) as renderer:
        renderer.set_mode("gtao")
        full = render_image(renderer, size, camera)
        renderer.render_scale = 0.5
        assert renderer.render_size == (80, 48) and renderer.ao_size == (40, 24)
        assert renderer.shadow_size == 1024  # the shadow pass scales too
        half = render_image(renderer, size, camera)
        renderer.render_scale = 0.1  # clamped
        assert renderer.render_scale == 0.25 and renderer.render_size == (40, 24)
        assert renderer.shadow_size == 512
        quarter = render_image(renderer, size, camera)
        for bad in (math.nan, math.inf, "half"):
            with pytest.raises(ValueError, match="render_scale"):
                renderer.render_scale = bad
        assert GL.glGetError() == GL.GL_NO_ERROR
    assert half.shape == full.shape == quarter.shape == (96, 160, 3)
    # The same picture, softer: close on average, further apart the lower the scale.
    error_half, error_quarter = (np.abs(img - full).mean() for img in (half, quarter))
    assert 0.0 < error_half < error_quarter < 12.0, (error_half, error_quarter)


def test_the_hud_stays_crisp_at_native_resolution_while_the_3d_view_is_scaled(gl_context):
    from demo.game.game_scene import GameScene
    from guikit.render.gl import GLRenderer

    width, height = gl_context.size if hasattr(gl_context, "size") else (256, 256)
    game = GameScene(scene=column_scene(), profile=False)
    game.set_render_scale(0.5)
    white = (1.0, 1.0, 1.0, 1.0)
    with GLRenderer() as ui:
        Framebuffer.use_default(width, height)
        ui.begin_frame(width, height)
        game.draw(width, height, low_camera())
        ui.fill_rect((20, 101, 200, 1), white)   # a 1-pixel line across the scene
        ui.fill_rect((133, 40, 1, 150), white)   # and a vertical one
        ui.end_frame()
        image = read_pixels(0, 0, width, height)[..., :3].astype(int)
    assert game._gl.render_size == (width // 2, height // 2) and game.render_scale == 0.5
    line, above, below = image[101, 20:220], image[100, 20:220], image[102, 20:220]
    assert np.all(line == 255)  # every pixel of the line at full white, none blurred
    assert (above < 250).any(axis=1).mean() > 0.9 and (below < 250).any(axis=1).mean() > 0.9
    column = image[40:190, 133]
    assert np.all(column == 255) and (image[40:190, 132] < 250).any(axis=1).mean() > 0.9
    game.release()


@pytest.mark.parametrize("size", [(640, 0), (0, 480), (-5, 3), (200, -1)])
def test_a_size_with_no_area_skips_frames_in_game_and_logs_once(gl_context, caplog, size):
    from demo.game.game_scene import GameScene
    from guikit.scene import renderer as renderer_module

    renderer_module._size_warnings.clear()
    game = GameScene(scene=column_scene(), profile=False)
    camera = low_camera()
    with caplog.at_level(logging.WARNING):
        game.draw(64, 48, camera)  # a real frame first
        for _ in range(3):
            game.draw(*size, camera)  # Resized(640, 0) and friends: no exception
        game._gl.resize(math.nan, 10)
        game._gl.resize(float("inf"), 10)
    assert caplog.text.count("has no area") == 1
    game.draw(80, 40, camera)  # and back to a real size
    assert game._gl.size == (80, 40) and game._gl.render_size == (80, 40)
    assert GL.glGetError() == GL.GL_NO_ERROR
    game.release()


def test_a_huge_size_renders_at_the_limit_and_upscales(gl_context, caplog):
    from guikit.scene import renderer as renderer_module

    renderer_module._size_warnings.clear()
    with caplog.at_level(logging.WARNING), SceneRenderer(column_scene(), 16, 12) as renderer:
        renderer.set_mode("off")
        renderer.resize(8, 10250)
        renderer.resize(8, 10**12)
        assert renderer.render_size == (8, MAX_RENDER_SIZE)
        with Texture2D(8, 64, "rgba8") as colour, Framebuffer(colour) as fbo:
            renderer.render(low_camera(), 0.0, fbo, (8, 64))
            assert fbo.read()[..., :3].std() > 1  # a picture
    assert caplog.text.count("past 8192") == 1


def load_bench(name: str):
    spec = importlib.util.spec_from_file_location(name, ROOT / "bench" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_gtao_matches_the_ray_traced_contact_shadows_better_than_the_old_sampling(gl_context):
    # The old gtao (6 steps per side spaced t^2, no thickness, the wide blur) against
    # the new defaults, on a small frame of a column and a box on the floor,
    # scored against ray-traced cosine AO of the same pixels (guikit's octree).
    quality = load_bench("ao_quality")
    scene, camera, size = column_scene(), low_camera(), (192, 108)
    old = AOParams(gtao_steps=6, gtao_step_power=2.0, gtao_blur_sigma=2.5, gtao_thickness=0.0)
    access = {}
    with SceneRenderer(scene, *size) as renderer:
        renderer.set_mode("gtao")
        for name, params in (("old", old), ("new", AOParams())):
            renderer.params = params
            renderer.render(camera, 0.0)
            access[name] = renderer.read_access()
        view = renderer.view.astype(np.float64)
        reference = quality.trace_reference(
            renderer.read_view_depth(), renderer.read_normals(), renderer.proj,
            scene.triangles(view), "cosine", rays=64, radius=0.5, refine_rays=256,
            tracer="octree")
    assert (reference < quality.OCCLUDED_BELOW).sum() > 500  # contact shadows in view
    scores = {name: quality.occluded_errors(a, reference) for name, a in access.items()}
    (old_mae, old_bias, old_open), (new_mae, new_bias, new_open) = scores["old"], scores["new"]
    assert new_mae < 0.7 * old_mae and new_bias < 0.6 * old_bias, scores
    assert new_open <= max(0.02, old_open), scores  # the open floor stays right


def test_the_demo_in_game_survives_sizes_without_area_and_infinite_mouse_moves(tmp_path):
    # The reproductions, through the real application: Resized(640, 0)
    # used to close the app from SceneRenderer.resize, MouseMoved(inf) raised
    # in camera.turn and nan made the yaw nan.
    from demo import build_app
    from guikit.events import MouseButtonPressed, MouseMoved, Resized

    app = build_app(headless=True, size=(160, 90), config_dir=tmp_path / "config")
    try:
        app.stack.push("game")
        app.run(frames=2)
        game = app.stack.states[-1]
        assert game.state_id == "game"
        for event in (Resized(640, 0), Resized(0, 0), Resized(-5, 3), Resized(160, 90)):
            app.post(event)
            app.run(frames=2)
        app.post(MouseButtonPressed(10, 10, 1))
        for x in (math.inf, math.nan, 20.0):
            app.post(MouseMoved(x, 10))
        app.run(frames=2)
        assert math.isfinite(game.camera.yaw) and math.isfinite(game.camera.pitch)
        assert [s.state_id for s in app.stack.states][-1] == "game"
    finally:
        app.close()
