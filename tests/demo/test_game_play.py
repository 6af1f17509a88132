"""The game played through demo.build_app with guikit.testing.Driver, and its parts in a stack."""

from __future__ import annotations

import math
import time
from types import SimpleNamespace

import numpy as np
import pytest
from game_support import fly_to
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from demo import build_app
from demo.game.actions import DEFAULT_KEYS, Action
from demo.game.game_scene import GameScene, SharedBaker
from demo.game.highscores import HighScoreTable
from demo.game.objective import Round, place_orbs
from guikit import StateStack
from guikit.events import (
    ControllerAxis,
    ControllerAxisMoved,
    ControllerButton,
    ControllerButtonPressed,
    ControllerRemoved,
    Key,
    KeyPressed,
    KeyReleased,
    MouseMoved,
    Resized,
    TextTyped,
)
from guikit.input import KeyBindings
from guikit.scene.geometry import box, grid, scaling, translation
from guikit.scene.scene import TILE, Scene, SceneObject
from guikit.testing import Driver
from states import GAME, HIGHSCORES, PAUSE, RESULTS, register_states
from states.game import MOUSE_TURN
from states.hud import GameHud, covered_fraction, overlaps

SMALL = (320, 180)


def ids(app_or_stack) -> list[str]:
    stack = getattr(app_or_stack, "stack", app_or_stack)
    return [state.state_id for state in stack.states]


@pytest.fixture(autouse=True)
def quiet_audio(monkeypatch):
    # SDL's dummy driver: the mixer opens and plays into nothing, on any machine.
    monkeypatch.setenv("SDL_AUDIODRIVER", "dummy")


@pytest.fixture
def context(tmp_path):
    return SimpleNamespace(bindings=KeyBindings(DEFAULT_KEYS),
                           bindings_path=tmp_path / "keys.json", window_size=(1280, 720))


def game_stack(context) -> tuple[StateStack, object]:
    stack = StateStack(context)
    register_states(stack)
    stack.push(GAME)
    stack.apply_pending_changes()
    return stack, stack.top


def test_a_whole_game_collect_an_orb_run_out_the_clock_enter_a_name(tmp_path, monkeypatch):
    sound_file = tmp_path / "audio.raw"
    monkeypatch.setenv("SDL_AUDIODRIVER", "disk")  # what the game plays lands in a file
    monkeypatch.setenv("SDL_DISKAUDIOFILE", str(sound_file))
    app = build_app(headless=True, size=SMALL, config_dir=tmp_path)
    app.context.round_seconds = 20.0
    # The saved settings (context.preferences) hold the volumes: music off, so the only
    # sound is the pickup's.
    app.context.preferences.set("music_volume", 0.0)
    with app:
        drive = Driver(app)
        drive.tap("Return")  # title
        drive.tap("Return")  # Play
        drive.tap("Return")  # Start, on the Loadout
        drive.tap("Escape")  # past the intro
        assert ids(app) == [GAME]
        game = app.stack.top
        assert app.context.audio.available
        silence_until = sound_file.stat().st_size // 2
        orb = game.round.orbs[0]
        fly_to(drive, game, orb.position)
        assert game.round.collected == {0}
        assert game.round.score == orb.points
        assert game.hud.score_label.text == f"Score {orb.points}"
        assert game.hud.orbs_label.text == f"Orbs 1 / {len(game.round.orbs)}"
        assert game.hud.flash_label.text == f"+{orb.points}"
        time.sleep(1.0)  # the disk driver writes at the speed of a real device
        samples = np.frombuffer(sound_file.read_bytes(), "<i2")
        assert np.abs(samples[:silence_until]).max() == 0
        assert np.abs(samples[silence_until:]).max() > 3000  # the pickup chime
        game.round.time_left = 1.0  # skip to the last second
        drive.step(62)  # the clock runs out
        assert ids(app) == [RESULTS]
        results = app.stack.top
        assert results.entering_name and results.result.score == orb.points
        drive.type_text("Ada\x07 Lovelace, Countess of Lovelace")  # replaces "Player"
        assert results.field.text == "Ada Lovelace, Co"  # no bell, sixteen characters
        drive.tap("Return")
        assert not results.entering_name and results.rank == 0
        saved = HighScoreTable.load(tmp_path / "highscores.json").entries
        assert [(e.name, e.score, e.orbs) for e in saved] == [("Ada Lovelace, Co", orb.points, 1)]
        drive.tap("Down")
        drive.tap("Return")  # High Scores
        assert ids(app) == [RESULTS, HIGHSCORES]
        drive.settle()  # it slides in
        frame = drive.frame_pixels()
        scores = app.stack.top.list_view
        name = scores.children[0]  # the new row, selected; rows sit in the list's own tree
        x, y = (int(a + b) for a, b in zip(scores.absolute_position, name.position,
                                           strict=True))
        w, h = (int(v) for v in name.size)
        patch = frame[y:y + h, x:x + w, :3].astype(int)
        amber = (patch[..., 0] > 200) & (patch[..., 2] < 140)
        assert amber.mean() > 0.5, "the new row starts selected, on the amber fill"
        assert (patch.max(axis=2) < 80).any(), "its texts drawn dark on it"
        drive.tap("Down")  # to Back: the row keeps its accent text, off the fill
        frame = drive.frame_pixels()
        patch = frame[y:y + h, x:x + w, :3].astype(int)
        amber = (patch[..., 0] > 200) & (patch[..., 2] < 140)
        assert 0 < amber.mean() < 0.3, "the name and score in the accent colour"
        drive.tap("Escape")
        assert ids(app) == [RESULTS]

    # The next start reads the table back.
    again = build_app(headless=True, size=SMALL, config_dir=tmp_path)
    with again:
        again.stack.push(HIGHSCORES)  # the menu's High Scores button pushes this id
        again.stack.apply_pending_changes()
        Driver(again).step(2)
        row = list(again.stack.top.rows[0])
        assert row[:3] == ["1.", "Ada Lovelace, Co", str(orb.points)]


def test_clearing_every_orb_ends_the_round_with_a_time_bonus(context):
    stack, game = game_stack(context)
    for orb in game.round.orbs:
        game.camera.position = np.array(orb.position)
        stack.update(1 / 60)
    assert ids(stack) == [RESULTS]
    result = context.last_result
    assert result.cleared and result.collected == result.total == 11
    points = sum(o.points for o in game.round.orbs)
    assert result.bonus > 0 and result.score == points + result.bonus
    assert stack.top.heading == "All orbs collected!"


def test_a_score_that_does_not_enter_the_table_asks_no_name(context):
    table = HighScoreTable()
    for score in range(1000, 2000, 100):
        table.add("pro", score)
    context.highscores = table
    context.last_result = type(context)(score=100, seconds=90.0, collected=1, total=11,
                                        cleared=False, bonus=0)
    stack = StateStack(context)
    register_states(stack)
    stack.push(RESULTS)
    stack.apply_pending_changes()
    results = stack.top
    assert not results.entering_name
    assert results.detail_lines()[-1] == "Best: 1900 by pro"
    # A controller works the buttons too: down to High Scores, A, then B back.
    from guikit.events import ControllerButtonReleased

    def tap_button(button):
        stack.handle_event(ControllerButtonPressed(button))
        stack.handle_event(ControllerButtonReleased(button))

    tap_button(ControllerButton.DPAD_DOWN)
    tap_button(ControllerButton.A)
    assert ids(stack) == [RESULTS, HIGHSCORES]
    tap_button(ControllerButton.B)
    assert ids(stack) == [RESULTS]
    tap_button(ControllerButton.DPAD_UP)
    stack.handle_event(KeyPressed(Key.RETURN))
    stack.handle_event(KeyReleased(Key.RETURN))  # Play again
    assert ids(stack) == [GAME]


def test_the_hint_follows_rebinding_and_the_device_used_last(context):
    context.bindings.assign(Action.NEXT_AO_MODE, Key.K)
    stack, game = game_stack(context)
    assert "K AO mode" in game.hints()[0] and "M AO mode" not in game.hints()[0]
    assert game.hints()[0].startswith("WASD move")
    stack.handle_event(ControllerAxisMoved(ControllerAxis.LEFT_X, 0.9))
    assert game.hints()[0].startswith("Left stick move")
    stack.handle_event(KeyPressed(Key.J))
    assert game.hints()[0].startswith("WASD move")
    context.bindings.assign(Action.MOVE_FORWARD, Key.UP)
    assert game.hints()[0].startswith("Up/A/S/D move")


def test_the_left_stick_moves_and_the_right_stick_looks(context):
    stack, game = game_stack(context)
    start, yaw = game.camera.position.copy(), game.camera.yaw
    stack.handle_event(ControllerAxisMoved(ControllerAxis.LEFT_Y, -1.0))  # pushed forward
    for _ in range(30):
        stack.update(1 / 60)
    assert game.camera.position[2] - start[2] > 2.5
    stack.handle_event(ControllerAxisMoved(ControllerAxis.LEFT_Y, 0.1))  # inside the dead zone
    here = game.camera.position.copy()
    stack.update(1 / 60)
    assert np.array_equal(game.camera.position, here)
    stack.handle_event(ControllerAxisMoved(ControllerAxis.RIGHT_X, 1.0))
    stack.update(1 / 60)
    assert game.camera.yaw < yaw  # right turns right (a negative yaw)
    stack.handle_event(ControllerAxisMoved(ControllerAxis.RIGHT_X, 0.0))
    stack.handle_event(ControllerButtonPressed(ControllerButton.START))
    assert ids(stack) == [GAME, PAUSE]


def test_bound_buttons_move_and_act_and_a_stick_with_its_d_pad_is_not_double_speed(context):
    from demo.game.actions import DEFAULT_BINDINGS
    from guikit.events import ControllerButtonReleased

    context.bindings = KeyBindings(DEFAULT_BINDINGS)
    stack, game = game_stack(context)
    start = game.camera.position.copy()
    stack.handle_event(ControllerButtonPressed(ControllerButton.DPAD_UP))  # Move Forward
    for _ in range(30):
        stack.update(1 / 60)
    by_pad = game.camera.position - start
    assert by_pad[2] == pytest.approx(3.0 * math.cos(0.12), rel=1e-3)  # half a second, full speed
    # The stick leaning forward as well (the repeat timer's D-pad press is still down).
    here = game.camera.position.copy()
    stack.handle_event(ControllerAxisMoved(ControllerAxis.LEFT_Y, -1.0))
    for _ in range(30):
        stack.update(1 / 60)
    assert (game.camera.position - here)[2] == pytest.approx(by_pad[2], rel=1e-3)
    stack.handle_event(ControllerAxisMoved(ControllerAxis.LEFT_Y, 0.0))
    stack.handle_event(ControllerButtonReleased(ControllerButton.DPAD_UP))
    here = game.camera.position.copy()
    stack.update(1 / 60)
    assert np.array_equal(game.camera.position, here)
    stack.handle_event(ControllerButtonPressed(ControllerButton.Y))  # Next AO Mode
    assert game._view.mode != "ssao"
    assert game.hints()[0].startswith("Left stick move") and "LB/RB down/up" in game.hints()[0]


def test_unplugging_the_controller_mid_game_pauses_and_stops_the_drift(context):
    stack, game = game_stack(context)
    stack.handle_event(ControllerAxisMoved(ControllerAxis.LEFT_Y, -1.0))
    stack.update(1 / 60)
    stack.handle_event(ControllerRemoved(3))
    assert ids(stack) == [GAME, PAUSE]
    assert game.axes == {}
    clock = game.clock
    stack.update(1 / 60)
    assert game.clock == clock


def test_captured_mouse_look_turns_without_a_button(context):
    stack, game = game_stack(context)
    yaw = game.camera.yaw
    stack.handle_event(MouseMoved(100, 100))
    stack.handle_event(MouseMoved(140, 100))
    assert game.camera.yaw == yaw  # no button, no capture: the pointer just moves
    context.mouse_capture = True
    stack.update(1 / 60)
    stack.handle_event(MouseMoved(180, 100))
    assert game.camera.yaw == pytest.approx(yaw - MOUSE_TURN * 40)
    assert "mouse look" in game.hints()[0]
    stack.handle_event(MouseMoved(float("nan"), 100))
    stack.handle_event(MouseMoved(200, float("inf")))
    assert math.isfinite(game.camera.yaw) and math.isfinite(game.camera.pitch)


def test_f3_hides_and_shows_the_frame_time_readout(context):
    stack, game = game_stack(context)
    assert game._view.hud_lines() == [], "the readout starts hidden"
    stack.handle_event(KeyPressed(Key.F3))
    assert game._view.hud_lines()[0][0] == "AO mode: ssao"
    assert context.show_frame_time is True
    stack.handle_event(KeyPressed(Key.F3))
    assert game._view.hud_lines() == [] and context.show_frame_time is False
    stack.handle_event(KeyPressed(Key.TAB))  # the tuning panel shows whatever F3 says
    assert len(game._view.hud_lines()) > 6


@pytest.mark.parametrize("size", [(320, 180), (640, 360), (1280, 720), (2560, 1440),
                                  (3840, 2160), (720, 1280)])
def test_the_hud_fits_any_window_and_leaves_the_middle_free(context, size):
    context.window_size = size
    hud = GameHud(context)
    arena_round = Round(place_orbs(_arena()), duration=90.0)
    from states.hud import hint_texts

    hud.update(arena_round, size, hint_texts(context.bindings))
    width, height = size
    rects = hud.rects
    for rect in rects:
        x, y, w, h = rect
        assert x >= 0 and y >= 0 and x + w <= width and y + h <= height, (rect, size)
    for index, a in enumerate(rects):
        for b in rects[index + 1:]:
            assert not overlaps(a, b), (a, b)
    middle = (width * 0.25, height * 0.25, width * 0.5, height * 0.5)
    assert not any(overlaps(rect, middle) for rect in rects)
    assert covered_fraction(rects, size) < 0.12
    for label in hud.labels:
        assert label.text_size >= 8


def _arena():
    from demo.game.collision import arena_for_scene
    from demo.game.game_scene import shared_demo_scene

    return arena_for_scene(shared_demo_scene())


def _project(camera, point, size) -> tuple[int, int]:
    clip = camera.projection_matrix(size[0] / size[1]) @ camera.view_matrix() @ [*point, 1.0]
    ndc = clip[:3] / clip[3]
    return round((ndc[0] + 1) / 2 * size[0]), round((1 - ndc[1]) / 2 * size[1])


def test_orbs_glow_in_the_view_and_hide_behind_columns(tmp_path):
    size = (320, 180)
    app = build_app(headless=True, size=size, config_dir=tmp_path)
    with app:
        drive = Driver(app)
        drive.tap("Return")
        drive.tap("Return")
        drive.tap("Return")  # Start, on the Loadout
        drive.tap("Escape")  # past the intro
        drive.settle()  # the loadout fades out over the game
        game = app.stack.top
        game.camera.position = np.array([0.0, 1.6, -14.0])
        orb = game.round.orbs[3]
        # Face the orb, from in the open.
        direction = np.array(orb.position) - game.camera.position
        game.camera.yaw = math.atan2(direction[0], direction[2])
        game.camera.pitch = math.asin(direction[1] / np.linalg.norm(direction))
        drive.step(2)
        x, y = _project(game.camera, orb.position, size)
        assert 0 <= x < size[0] and 0 <= y < size[1]

        def pixel_with_and_without_orbs():
            drive.step(1)
            lit = drive.frame_pixels()[y, x, :3].astype(int)
            game.round.collected = set(range(len(game.round.orbs)))
            drive.step(1)
            dark = drive.frame_pixels()[y, x, :3].astype(int)
            game.round.collected = set()
            return lit, dark

        lit, dark = pixel_with_and_without_orbs()
        assert (lit - dark).sum() > 150  # a bright core where the orb is
        # Now put a column between the camera and an orb beside it.
        column = np.array([-5.0, 0.0, 0.0])
        target = np.array(game.round.orbs[1].position)  # the orb near the column at x -5, z 0
        away = (column - target) * np.array([1, 0, 1])
        away /= np.linalg.norm(away)
        game.camera.position = np.array([*(column + away * 3.0)[:1], target[1],
                                         (column + away * 3.0)[2]])
        direction = target - game.camera.position
        game.camera.yaw = math.atan2(direction[0], direction[2])
        game.camera.pitch = 0.0
        x, y = _project(game.camera, target, size)
        assert 0 <= x < size[0] and 0 <= y < size[1]  # in view, so only the column can hide it
        lit, dark = pixel_with_and_without_orbs()
        assert np.abs(lit - dark).max() <= 6  # hidden by the column


def test_leaving_the_game_while_it_bakes_reuses_the_bake(monkeypatch, tmp_path):
    # Issue 14.6: three quick exits ran four bake threads. Now every request for
    # the same scene and radius shares one bake on one worker thread.
    monkeypatch.setenv("GUIKIT_BAKE_CACHE", str(tmp_path / "bake"))
    scene = Scene([SceneObject("floor", grid(20.0, 30.0, 20, 20), TILE),
                   SceneObject("box", box().transformed(translation(0, 0.5, 0)
                                                        @ scaling(2, 1, 2)), TILE)])
    baker = SharedBaker()
    radius = GameScene().params.radius
    futures = []
    for _ in range(4):
        game = GameScene(scene=scene, profile=False)
        game.baker = baker
        game.set_mode("baked")
        futures.append(game.request_bake())
        game.release()  # the player leaves at once
    assert all(future is futures[0] for future in futures)
    assert baker.submitted == 1
    # (A cold checkout compiles the bake's numba kernels first: over two minutes on a
    # loaded 2-core machine, so the wait is long; a hang still ends.)
    access = futures[0].result(timeout=600)
    assert access.shape == (len(scene.merged.positions),)
    assert len(baker._executor._threads) == 1
    # A new radius is a new bake; asking again for the first one still reuses it.
    other = GameScene(scene=scene, profile=False)
    other.baker = baker
    other.params.radius = 1.5
    other.request_bake().result(timeout=600)
    other.params.radius = radius
    assert other.request_bake() is futures[0]
    assert baker.submitted == 2 and len(baker._executor._threads) == 1


def test_a_drag_to_a_non_finite_pointer_position_leaves_the_view_intact(context):
    # Issue 14.1: MouseMoved(inf) while dragging raised a math domain error; nan
    # turned the yaw into nan and the frame black.
    from guikit.events import MouseButtonPressed

    stack, game = game_stack(context)
    stack.handle_event(MouseButtonPressed(10, 10, 1))
    for x, y in ((float("inf"), 10), (float("nan"), 10), (10, float("-inf"))):
        stack.handle_event(MouseMoved(x, y))
    stack.handle_event(MouseMoved(30, 10))
    assert math.isfinite(game.camera.yaw) and math.isfinite(game.camera.pitch)
    assert game.camera.yaw == pytest.approx(-MOUSE_TURN * 20)  # the drag goes on from (10, 10)


_EVENTS = st.one_of(
    st.builds(KeyPressed, st.sampled_from(list(Key))),
    st.builds(KeyReleased, st.sampled_from(list(Key))),
    st.builds(TextTyped, st.text(max_size=4)),
    st.builds(ControllerButtonPressed, st.sampled_from(list(ControllerButton))),
    st.builds(ControllerAxisMoved, st.sampled_from(list(ControllerAxis)),
              st.floats(allow_nan=True, allow_infinity=True)),
    st.builds(MouseMoved, st.floats(-1e6, 1e6), st.floats(-1e6, 1e6)),
    st.just(ControllerRemoved(0)),
)


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(start=st.sampled_from([RESULTS, HIGHSCORES, GAME]),
       size=st.sampled_from([(320, 180), (1, 1), (3840, 2160), (200, 10000)]),
       events=st.lists(_EVENTS, max_size=40))
def test_random_input_on_the_game_screens_raises_nothing(tmp_path_factory, start, size, events):
    from guikit.render.software import SoftwareRenderer

    folder = tmp_path_factory.mktemp("fuzz")
    context = SimpleNamespace(bindings=KeyBindings(DEFAULT_KEYS),
                              bindings_path=folder / "keys.json", window_size=size)
    stack = StateStack(context)
    register_states(stack)
    stack.push(start)
    stack.apply_pending_changes()
    renderer = SoftwareRenderer()
    for event in events:
        stack.handle_event(event)
        stack.update(1 / 60)
        if stack.is_empty:
            break
        top = stack.top
        renderer.begin_frame(min(size[0], 400), min(size[1], 400))
        if top.state_id in (RESULTS, HIGHSCORES):
            top.draw(renderer)
        elif top.state_id == GAME:  # its 3D view needs GL; its HUD is 2D
            top.hud.update(top.round, size, top.hints())
            top.hud.draw(renderer)
    game = next((s for s in stack.states if s.state_id == GAME), None)
    if game is not None:
        assert np.all(np.isfinite(game.camera.position))
        assert math.isfinite(game.camera.yaw) and math.isfinite(game.camera.pitch)


def test_every_orb_of_the_default_round_can_be_flown_to_with_the_movement_keys(context):
    # Reachability through the real movement and collision, not just free space at
    # each orb: a greedy pilot holding keys clears the round well inside its time.
    from demo.game.autopilot import key_holds, nearest_orb

    stack, game = game_stack(context)
    frames = 0
    for _ in range(40):
        target = nearest_orb(game)
        if target is None or stack.top is not game:
            break
        for key, count in key_holds(game, target):
            stack.handle_event(KeyPressed(key))
            for _ in range(count):
                if stack.top is not game:
                    break
                stack.update(1 / 60)
                frames += 1
            stack.handle_event(KeyReleased(key))
    assert ids(stack) == [RESULTS]
    assert context.last_result.cleared and frames < 40 * 60


def test_a_virtual_controller_flies_the_camera_and_pauses_the_game(tmp_path):
    # SDL's own virtual joystick: SDL makes the events, the backend translates them.
    import sdl2

    from guikit.backends.virtual_controller import VirtualController

    app = build_app(headless=True, size=SMALL, config_dir=tmp_path)
    with app:
        sdl2.SDL_FlushEvents(sdl2.SDL_FIRSTEVENT, sdl2.SDL_LASTEVENT)
        drive = Driver(app)
        drive.tap("Return")
        drive.tap("Return")
        drive.tap("Return")  # Start, on the Loadout
        drive.tap("Escape")  # past the intro
        game = app.stack.top
        with VirtualController("pysdl2") as pad:
            app.run(frames=2)
            start, yaw = game.camera.position.copy(), game.camera.yaw
            pad.move("left_y", -1.0)  # stick forward
            app.run(frames=30)
            pad.move("left_y", 0.0)
            pad.move("right_x", 1.0)  # look right
            app.run(frames=10)
            pad.move("right_x", 0.0)
            app.run(frames=2)
            moved = game.camera.position - start
            assert 2.0 < moved[2] < 3.2  # about half a second at full speed, never double
            assert game.camera.yaw < yaw - 0.2
            assert game.last_device == "gamepad"
            pad.press("start")
            app.run(frames=2)
            assert ids(app) == [GAME, PAUSE]
            pad.release("start")
            drive.tap("Escape")  # resume
            assert ids(app) == [GAME]
        app.run(frames=2)  # the controller is gone: the game pauses itself
        assert ids(app) == [GAME, PAUSE]


def test_the_players_settings_reach_the_game_and_changes_apply_on_resume(context):
    from demo.game.preferences import Preferences

    context.preferences = Preferences(ao_mode="gtao", ao_quality="low", render_scale=0.5,
                                      fov=70.0, mouse_capture=True, show_frame_time=False,
                                      mouse_sensitivity=2.0)
    stack, game = game_stack(context)
    view = game.scene_view
    assert view.mode == "gtao" and view.params.gtao_steps == 4
    assert view.render_scale_setting == 0.5
    assert game.camera.fov_y == pytest.approx(math.radians(70.0))
    assert not view.readout_visible and game.captured_mouse
    stack.update(1 / 60)
    stack.handle_event(MouseMoved(100, 100))
    yaw = game.camera.yaw
    stack.handle_event(MouseMoved(110, 100))
    assert game.camera.yaw == pytest.approx(yaw - MOUSE_TURN * 2.0 * 10)
    # Paused, the player changes the settings; back in the game they hold.
    stack.handle_event(KeyPressed(Key.ESCAPE))
    context.preferences.set("ao_mode", "off")
    context.preferences.set("show_frame_time", True)
    context.preferences.set("fov", 90.0)
    stack.handle_event(KeyPressed(Key.ESCAPE))
    assert ids(stack) == [GAME]
    assert view.mode == "off" and view.readout_visible
    assert game.camera.fov_y == pytest.approx(math.radians(90.0))
    stack.handle_event(KeyPressed(Key.F3))
    assert context.preferences.show_frame_time is False  # F3 writes the setting back


def test_results_buttons_take_the_design_size_after_resizes_while_hidden(context, tmp_path):
    """The column is hidden while a name is typed; the window changes size meanwhile."""
    from states import look

    context.highscores = HighScoreTable()
    context.highscores_path = tmp_path / "scores.json"
    context.last_result = SimpleNamespace(score=500, seconds=90.0, collected=1, total=11,
                                          cleared=False, bonus=0)
    stack = StateStack(context)
    register_states(stack)
    stack.push(RESULTS)
    stack.apply_pending_changes()
    results = stack.top
    assert results.entering_name
    for size in [(640, 360), (1920, 1080)]:
        context.window_size = size
        stack.handle_event(Resized(*size))
    results.skip_name()
    for size in [(1920, 1080), (640, 360)]:
        context.window_size = size
        stack.handle_event(Resized(*size))
        want = look.scaled_size(look.MENU_BUTTON, size[1])
        for button in results.container.children:
            assert button.size[0] >= want[0] - 0.5 and button.size[1] >= want[1] - 0.5, size
