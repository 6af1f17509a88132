"""The scene's maths without GL: camera conventions, meshes, parameters, SSAO constants."""

from __future__ import annotations

import math
import subprocess
import sys

import numpy as np
import pytest

from demo.game.actions import Action
from demo.game.game_scene import DEBUG_CYCLE, GameScene
from guikit.scene import FlyCamera
from guikit.scene.geometry import Mesh, box, cylinder, grid, merge, sphere, translation
from guikit.scene.params import MODES, SPECS, AOParams
from guikit.scene.scene import LIGHTS, Scene, demo_scene, load_detail_mesh
from guikit.scene.ssao import blur_weights, offset_vectors, random_vector_map, texture_matrix


def clip(matrix: np.ndarray, point: tuple[float, float, float]) -> np.ndarray:
    return matrix @ np.array([*point, 1.0])


# -- camera -------------------------------------------------------------------------------------

def test_camera_defaults_and_yaw_zero_faces_plus_z():
    camera = FlyCamera()
    assert camera.position.dtype == np.float64 and camera.position.shape == (3,)
    assert np.allclose(camera.position, (0.0, 2.0, -15.0))
    assert np.allclose(camera.forward, (0.0, 0.0, 1.0))
    assert (camera.fov_y, camera.near, camera.far) == (0.25 * math.pi, 1.0, 1000.0)


def test_view_space_looks_down_minus_z_and_projection_maps_near_far_to_minus_one_one():
    camera = FlyCamera()
    view = camera.view_matrix()
    assert view.dtype == np.float32 and view.shape == (4, 4)
    ahead = clip(view, (0.0, 2.0, -5.0))  # 10 units in front of the camera
    assert np.allclose(ahead[:3], (0.0, 0.0, -10.0), atol=1e-5)
    right = clip(view, tuple(camera.position + camera.right))
    assert right[0] == pytest.approx(1.0, abs=1e-6)
    projection = camera.projection_matrix(16 / 9)
    near, far = clip(projection, (0, 0, -1.0)), clip(projection, (0, 0, -1000.0))
    assert near[2] / near[3] == pytest.approx(-1.0, abs=1e-6)
    assert far[2] / far[3] == pytest.approx(1.0, abs=1e-5)
    top = clip(projection, (0.0, math.tan(0.125 * math.pi) * 10.0, -10.0))
    assert top[1] / top[3] == pytest.approx(1.0, abs=1e-5)


def test_move_follows_the_camera_axes_and_turn_clamps_pitch():
    camera = FlyCamera()
    camera.turn(math.pi / 2, 0.0)
    assert np.allclose(camera.forward, (1.0, 0.0, 0.0), atol=1e-12)
    camera.move(2.0, 0.0, 0.0)
    assert np.allclose(camera.position, (2.0, 2.0, -15.0))
    camera.move(0.0, 1.0, 1.0)
    assert np.allclose(camera.position, (2.0, 3.0, -14.0))  # right of +x is +z
    camera.turn(0.0, 10.0)
    assert camera.pitch == pytest.approx(math.radians(89.0))
    camera.turn(0.0, -20.0)
    assert camera.pitch == pytest.approx(-math.radians(89.0))


def test_bad_camera_settings_are_refused_by_name():
    with pytest.raises(ValueError, match="near"):
        FlyCamera(near=0.0)
    with pytest.raises(ValueError, match="aspect"):
        FlyCamera().projection_matrix(0.0)


def test_importing_the_scene_package_does_not_import_opengl():
    code = ("import sys, guikit.scene, guikit.scene.scene, guikit.scene.params, "
            "guikit.scene.ssao, guikit.scene.geometry; print('OpenGL' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"


# -- meshes and scene ---------------------------------------------------------------------------

@pytest.mark.parametrize("mesh", [box(2, 1, 2), cylinder(0.5, 0.5, 3.0), sphere(0.5)],
                         ids=["box", "cylinder", "sphere"])
def test_closed_meshes_wind_counter_clockwise_outwards(mesh: Mesh):
    tris = mesh.triangles().astype(np.float64)
    face = np.cross(tris[:, 1] - tris[:, 0], tris[:, 2] - tris[:, 0])
    assert np.all(np.einsum("ij,ij->i", face, tris.mean(axis=1)) > 0)
    assert np.allclose(np.linalg.norm(mesh.normals, axis=1), 1.0, atol=1e-5)


def test_lunas_grid_is_60_by_40_vertices_facing_up():
    floor = grid(20.0, 30.0, 60, 40)
    assert len(floor.positions) == 2400 and floor.triangle_count == 2 * 59 * 39
    tris = floor.triangles().astype(np.float64)
    assert np.all(np.cross(tris[:, 1] - tris[:, 0], tris[:, 2] - tris[:, 0])[:, 1] > 0)
    assert np.ptp(floor.positions[:, 0]) == pytest.approx(20.0)
    assert np.ptp(floor.positions[:, 2]) == pytest.approx(30.0)


def test_merge_offsets_indices_and_bad_meshes_are_refused():
    a, b = box(), box().transformed(translation(3, 0, 0))
    merged, starts = merge([a, b])
    assert list(starts) == [0, 24, 48]
    assert np.allclose(merged.positions[merged.indices[12:]], b.positions[b.indices])
    with pytest.raises(ValueError, match="out of range"):
        Mesh(np.zeros((3, 3)), np.zeros((3, 3)), [[0, 1, 3]])


def test_demo_scene_follows_lunas_layout():
    scene = demo_scene()
    names = [o.name for o in scene.objects]
    assert sum(n.startswith("column") for n in names) == 10
    assert sum(n.startswith("sphere") for n in names) == 10
    knot = next(o for o in scene.objects if o.name == "knot")
    assert knot.mesh.triangle_count >= 20_000
    assert knot.mesh.positions[:, 1].min() == pytest.approx(1.0, abs=1e-4)  # on the box top
    spheres = [o.mesh.positions for o in scene.objects if o.name.startswith("sphere")]
    centres = sorted(tuple(np.round(p.mean(axis=0), 3)) for p in spheres)
    assert centres[0] == pytest.approx((-5.0, 3.5, -10.0), abs=1e-3)
    assert scene.lights[0].direction == (0.57735, -0.57735, 0.57735)


def test_lights_turn_about_y_and_the_shadow_box_holds_the_scene():
    scene = Scene([])
    turned = scene.lights_at(math.pi / 2)[0]
    assert turned.direction[1] == LIGHTS[0].direction[1]
    assert np.allclose(turned.direction, (0.57735, -0.57735, -0.57735), atol=1e-6)
    view, proj = scene.shadow_matrices(LIGHTS[0])
    corners = [(x, y, z) for x in (-10, 10) for y in (0, 4) for z in (-15, 15)]
    ndc = np.array([clip(proj @ view, c)[:3] for c in corners])
    assert np.all(np.abs(ndc) <= 1.0)


def test_a_bad_obj_names_its_line(tmp_path):
    path = tmp_path / "bad.obj"
    path.write_text("v 0 0 0\nv 1 0 0\nv 0 1 zero\nf 1 2 3\n", encoding="utf-8")
    with pytest.raises(ValueError, match=r"bad\.obj:3"):
        load_detail_mesh(path)


# -- parameters and SSAO constants --------------------------------------------------------------

def test_defaults_are_lunas_and_every_parameter_clamps_to_its_range():
    p = AOParams()
    assert (p.radius, p.fade_start, p.fade_end, p.epsilon, p.sample_count, p.power,
            p.blur_count, p.resolution_scale) == (0.5, 0.2, 1.0, 0.05, 14, 6.0, 3, 0.5)
    for name, spec in SPECS.items():
        p.step(name, 10_000)
        assert getattr(p, name) == spec.high
        p.step(name, -10_000)
        assert getattr(p, name) >= spec.low
    with pytest.raises(KeyError, match="bogus"):
        p.set("bogus", 1.0)


def test_fade_end_stays_above_fade_start():
    p = AOParams()
    p.set("fade_start", 2.0)
    assert p.fade_end > p.fade_start


def test_offsets_alternate_opposite_directions_with_lengths_in_range():
    offsets = offset_vectors().astype(np.float64)
    assert offsets.shape == (14, 3)
    lengths = np.linalg.norm(offsets, axis=1)
    assert np.all((lengths >= 0.25) & (lengths <= 1.0))
    unit = offsets / lengths[:, None]
    for k in range(0, 14, 2):
        assert np.dot(unit[k], unit[k + 1]) == pytest.approx(-1.0)
    assert np.allclose(np.abs(unit[:8]), 1 / math.sqrt(3))  # cube corners first


def test_blur_weights_and_maps():
    w = blur_weights()
    assert len(w) == 11 and w.sum() == pytest.approx(1.0) and np.allclose(w, w[::-1])
    assert w[5] / w[4] == pytest.approx(math.exp(1 / (2 * 2.5**2)))
    assert random_vector_map().shape == (256, 256, 4)
    assert np.allclose(texture_matrix() @ [-1, -1, -1, 1], [0, 0, 0, 1])


# -- the game's scene controls (no GL until drawn) ----------------------------------------------

def test_game_scene_actions_cycle_modes_views_and_lights():
    scene = GameScene()
    seen = [scene.mode]
    for _ in MODES:
        assert scene.handle_action(Action.NEXT_AO_MODE)
        seen.append(scene.mode)
    assert seen == [*MODES, MODES[0]]
    views = []
    for _ in DEBUG_CYCLE:
        scene.handle_action(Action.DEBUG_VIEW)
        views.append(scene.debug_view)
    assert views[-1] == (None, True) and ("depth", False) in views
    scene.handle_action(Action.PAUSE_LIGHTS)
    scene.update(1.0)
    assert scene.light_angle == 0.0
    scene.handle_action(Action.PAUSE_LIGHTS)
    scene.update(1.0)
    assert scene.light_angle == pytest.approx(0.1)
    assert not scene.handle_action(Action.MOVE_FORWARD)


def test_tuning_keys_work_only_with_the_panel_open():
    from guikit.events import Key, KeyMod

    scene = GameScene()
    assert not scene.handle_key(Key.RIGHT)
    scene.handle_action(Action.TOGGLE_PANEL)
    assert scene.handle_key(Key.RIGHT)
    assert scene.params.radius == pytest.approx(0.55)
    scene.handle_key(Key.DOWN)
    scene.handle_key(Key.LEFT, KeyMod.LSHIFT)  # ten steps down: clamped at the low end
    assert scene.params.fade_start == 0.0
    text = [line for line, _ in scene.hud_lines()]
    assert text[0] == "AO mode: ssao"
    assert any(line.startswith("> fade_start = 0.00") for line in text)


def test_a_missing_or_corrupt_centre_mesh_does_not_stop_the_scene(tmp_path, caplog):
    bad = tmp_path / "knot.obj"
    bad.write_text("v 0 0 0\nf 1 2 3\n", encoding="utf-8")
    scene = demo_scene(mesh_path=bad)
    assert "knot.obj:2" in caplog.text
    assert demo_scene(mesh_path=tmp_path / "missing.obj").triangle_count > 4000
    assert any(o.name == "knot" and o.mesh.triangle_count > 1000 for o in scene.objects)


def test_dragging_the_mouse_turns_the_game_camera():
    from types import SimpleNamespace

    from demo.game.actions import DEFAULT_KEYS
    from guikit import StateStack
    from guikit.events import MouseButtonPressed, MouseButtonReleased, MouseMoved
    from guikit.input import KeyBindings
    from states.game import GameState

    stack = StateStack(SimpleNamespace(bindings=KeyBindings(DEFAULT_KEYS)))
    game = GameState(stack, stack.context)
    yaw, pitch = game.camera.yaw, game.camera.pitch
    game.handle_event(MouseMoved(100, 100))  # no button: no turn
    assert (game.camera.yaw, game.camera.pitch) == (yaw, pitch)
    game.handle_event(MouseButtonPressed(100, 100))
    game.handle_event(MouseMoved(140, 90))  # right and up
    game.handle_event(MouseButtonReleased(140, 90))
    game.handle_event(MouseMoved(300, 300))
    assert game.camera.yaw < yaw and game.camera.pitch > pitch
    assert game.camera.forward[0] < 0.0  # turned to its right, which is -x at the start


@pytest.mark.parametrize("bad", [math.inf, -math.inf, math.nan])
def test_non_finite_turns_and_moves_are_ignored_and_logged_once(bad, caplog):
    from guikit.scene import camera as camera_module

    camera_module._warned.clear()
    camera = FlyCamera()
    yaw, pitch, position = camera.yaw, camera.pitch, camera.position.copy()
    for _ in range(3):
        camera.turn(bad, 0.1)
        camera.turn(0.1, bad)
    camera.move(bad, 0.0, 0.0)
    camera.move(1e308, 0.0, 0.0)  # past the float32 view matrix's range: ignored too
    assert np.array_equal(camera.position, position)
    assert (camera.yaw, camera.pitch) == (yaw, pitch)
    assert math.isfinite(camera.yaw) and math.isfinite(camera.pitch)
    assert np.all(np.isfinite(camera.view_matrix()))
    assert caplog.text.count("FlyCamera.turn ignored") == 1
    camera.turn(0.2, 0.1)  # ordinary input still works
    assert camera.pitch == pytest.approx(pitch + 0.1)
    camera.turn(1e300, 1e300)  # huge but finite: yaw wraps, pitch clamps
    assert abs(camera.yaw) <= math.pi and camera.pitch == pytest.approx(math.radians(89))


def test_mouse_moves_to_infinity_do_not_break_the_game_camera():
    from types import SimpleNamespace

    from demo.game.actions import DEFAULT_KEYS
    from guikit import StateStack
    from guikit.events import MouseButtonPressed, MouseMoved
    from guikit.input import KeyBindings
    from states.game import GameState

    stack = StateStack(SimpleNamespace(bindings=KeyBindings(DEFAULT_KEYS)))
    game = GameState(stack, stack.context)
    game.handle_event(MouseButtonPressed(10, 10, 1))
    for x, y in ((math.inf, 10), (math.nan, 10), (10, -math.inf), (20, 15)):
        game.handle_event(MouseMoved(x, y))
        assert math.isfinite(game.camera.yaw) and math.isfinite(game.camera.pitch)
    assert np.all(np.isfinite(game.camera.forward))


def frame_time_model(fixed: float, per_pixel: float, noise: float, seed: int = 0):
    """Frame seconds of a raster-bound renderer: a fixed part plus one that goes
    with the pixel count (scale squared), with multiplicative noise."""
    rng = np.random.default_rng(seed)
    return lambda scale: (fixed + per_pixel * scale * scale) * rng.uniform(1 - noise, 1 + noise)


@pytest.mark.parametrize(("fixed", "per_pixel", "mode", "expected_fps"), [
    (0.015, 0.070, "gtao", 30.0),   # 1.0 gives 12 fps: must come down
    (0.020, 0.060, "ssao", 25.0),   # needs 0.42 for 30 fps; ssao's floor is 0.5
    (0.005, 0.020, "off", 30.0),    # fast enough at full scale: stays there
    (0.040, 0.200, "gtao", 15.0),   # even 0.25 misses: stays at the floor
])
def test_auto_scale_converges_within_seconds_stays_in_range_and_does_not_flicker(
        fixed, per_pixel, mode, expected_fps):
    from guikit.scene.autoscale import AutoScale

    frame = frame_time_model(fixed, per_pixel, noise=0.15)
    auto = AutoScale(target_fps=30.0)
    clock, history = 0.0, []
    for _ in range(1500):
        seconds = frame(auto.scale)
        clock += seconds
        history.append((clock, auto.update(seconds, mode)))
    scales = [s for _, s in history]
    assert min(scales) >= (0.5 if mode == "ssao" else 0.25) and max(scales) <= 1.0
    settled = scales[-1]
    last_change = max((t for (t, s), (_, before) in zip(history[1:], history, strict=False)
                       if s != before), default=0.0)
    assert last_change < 4.0, last_change  # settled within four seconds of frames
    assert auto.changes <= 4  # a few steps down, no back and forth
    fps = 1.0 / (fixed + per_pixel * settled ** 2)
    assert fps >= expected_fps * 0.97, (settled, fps)
    if mode != "ssao" and fps >= 30 and settled < 1.0:
        # The highest scale that holds the target, to within two steps.
        assert 1.0 / (fixed + per_pixel * (settled + 0.1) ** 2) < 30.0 * 1.05


def test_auto_scale_follows_a_load_change_and_rejects_bad_targets():
    from guikit.scene.autoscale import AutoScale

    auto = AutoScale(target_fps=30.0)
    heavy, light = frame_time_model(0.01, 0.08, 0.1), frame_time_model(0.005, 0.02, 0.1, 1)
    for _ in range(300):
        auto.update(heavy(auto.scale), "gtao")
    low = auto.scale
    assert low < 0.7
    for _ in range(600):
        auto.update(light(auto.scale), "gtao")
    assert auto.scale == 1.0  # back up once the load is gone
    for _ in range(50):
        auto.update(heavy(auto.scale), "ssao")
    assert auto.scale >= 0.5
    for bad in (0, -30, math.nan, math.inf, "fast", True):
        with pytest.raises(ValueError, match="target_fps"):
            AutoScale(target_fps=bad)
    auto.set_target_fps(60)
    assert auto.target_fps == 60.0
    before = auto.scale
    for bad in (math.nan, math.inf, -1.0, 0.0):
        assert auto.update(bad, "ssao") == before  # ignored


def test_auto_scale_does_not_keep_retrying_a_scale_on_a_noisy_machine():
    # A frame cost right at the edge of the target with 30 % noise and spikes
    # (a shared machine): a few changes at most, not one every few seconds.
    from guikit.scene.autoscale import AutoScale

    rng = np.random.default_rng(4)
    auto = AutoScale(target_fps=30.0)
    clock = 0.0
    for _ in range(3000):  # about 100 s of frames
        seconds = (0.012 + 0.035 * auto.scale ** 2) * rng.uniform(0.7, 1.3)
        if rng.random() < 0.03:
            seconds *= 4.0
        clock += seconds
        auto.update(seconds, "off")
        assert 0.25 <= auto.scale <= 1.0
    assert clock > 80 and auto.changes <= 10, auto.changes  # one per 8 s at most
