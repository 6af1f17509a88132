"""The game's controls as a player meets them: each input does what it is bound to, the
mouse turns at a human speed, and the marks over the view say where to look.

Real application, offscreen GL, events posted through the Application so that its
repeat timer (the stick's D-pad emulation for the menus) is in the path.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from game_support import demo_app, start_game

from demo.game.actions import Action
from guikit.events import (
    ControllerAxis,
    ControllerAxisMoved,
    ControllerButton,
    ControllerButtonPressed,
    ControllerButtonReleased,
    MouseButtonPressed,
    MouseButtonReleased,
    MouseMoved,
)


@pytest.fixture
def app(tmp_path):
    yield from demo_app(tmp_path / "config", (320, 180))


def test_the_stick_moves_and_its_d_pad_emulation_does_not_reach_game_actions(app):
    app.context.bindings.assign(Action.NEXT_AO_MODE, ControllerButton.DPAD_UP)
    game = start_game(app)
    mode = game.scene_view.mode
    start = game.camera.position.copy()
    app.post(ControllerAxisMoved(ControllerAxis.LEFT_Y, -1.0))  # the stick held forward
    app.run(frames=40)  # 2/3 s: the repeat timer's D-pad press and its first repeats come too
    assert game.scene_view.mode == mode, "leaning the stick cycled the AO mode"
    moved = game.camera.position - start
    assert float(moved @ game.camera.forward) > 2.0, "the stick should fly the camera forward"
    app.post(ControllerAxisMoved(ControllerAxis.LEFT_Y, 0.0))
    app.post(ControllerButtonPressed(ControllerButton.DPAD_UP))  # the D-pad itself: bound
    app.post(ControllerButtonReleased(ControllerButton.DPAD_UP))
    app.run(frames=2)
    assert game.scene_view.mode != mode


def test_stick_made_d_pad_presses_are_marked_for_the_menus(app):
    made = app.repeat.feed(ControllerAxisMoved(ControllerAxis.LEFT_Y, -0.9))
    presses = [e for e in made if isinstance(e, ControllerButtonPressed)]
    assert presses == [ControllerButtonPressed(ControllerButton.DPAD_UP, from_stick=True)]
    repeats = app.repeat.update(1.0)
    assert repeats and all(e.from_stick and e.repeat for e in repeats)
    released = app.repeat.feed(ControllerAxisMoved(ControllerAxis.LEFT_Y, 0.0))
    assert released[-1] == ControllerButtonReleased(ControllerButton.DPAD_UP, from_stick=True)
    real = app.repeat.feed(ControllerButtonPressed(ControllerButton.DPAD_UP))
    assert real == [ControllerButtonPressed(ControllerButton.DPAD_UP)]


def test_a_600_pixel_drag_turns_the_view_by_about_72_degrees(app):
    game = start_game(app)
    yaw = game.camera.yaw
    app.post(MouseButtonPressed(100.0, 90.0))
    for step in range(1, 7):
        app.post(MouseMoved(100.0 + 100.0 * step, 90.0))
    app.post(MouseButtonReleased(700.0, 90.0))
    app.run(frames=1)
    turned = math.degrees(abs(math.remainder(game.camera.yaw - yaw, 2 * math.pi)))
    assert 60.0 <= turned <= 90.0, f"600 px turned {turned:.0f} degrees (0.1-0.15 deg/px wanted)"


def test_the_settings_slider_still_scales_the_mouse_turn(app):
    app.context.preferences.set("mouse_sensitivity", 2.0)
    game = start_game(app)
    yaw = game.camera.yaw
    app.post(MouseButtonPressed(10.0, 90.0))
    app.post(MouseMoved(110.0, 90.0))
    app.post(MouseButtonReleased(110.0, 90.0))
    app.run(frames=1)
    turned = math.degrees(abs(math.remainder(game.camera.yaw - yaw, 2 * math.pi)))
    assert turned == pytest.approx(100 * 0.12 * 2.0, rel=0.01)


def test_a_crosshair_marks_the_centre_of_the_view(app):
    game = start_game(app)
    width, height = app.size
    cross = game.hud.crosshair
    x, y = cross.absolute_position
    w, h = cross.size
    assert (x + w / 2, y + h / 2) == pytest.approx((width / 2, height / 2), abs=1.0)
    frame = app.read_frame()
    arm = frame[int(y + h / 2), int(x + 1): int(x + w * 0.3), :3].astype(int)
    assert arm.min(axis=1).max() > 200, "a white bar left of the centre"


def _face(game, point):
    direction = np.asarray(point, float) - game.camera.position
    game.camera.yaw = math.atan2(direction[0], direction[2])
    game.camera.pitch = math.atan2(direction[1], math.hypot(direction[0], direction[2]))


def test_an_arrow_points_toward_the_nearest_orb_while_it_is_out_of_view(app):
    game = start_game(app)
    orbs = [game.round.orbs[i].position for i in game.round.remaining]
    nearest = min(orbs, key=lambda p: float(((game.camera.position - p) ** 2).sum()))
    _face(game, nearest)
    app.run(frames=1)
    assert not game.hud.pointer.visible, "the nearest orb is in view: no arrow"
    # Turn right by a quarter turn: the orb is now to the left, out of view.
    game.camera.turn(-math.pi / 2, 0.0)
    app.run(frames=1)
    pointer = game.hud.pointer
    assert pointer.visible
    assert math.cos(pointer.direction) < -0.5, "the arrow points left, toward the orb"
    fx, fy, fw, fh = game.hud.arrow_bounds
    x, y = pointer.absolute_position
    w, h = pointer.size
    assert fx - 0.5 <= x and x + w <= fx + fw + 0.5
    assert fy - 0.5 <= y and y + h <= fy + fh + 0.5
    assert x < fx + w, "at the window's left edge, where the orb is"
    for px, py, pw, ph in game.hud.rects:
        assert not (x < px + pw and px < x + w and y < py + ph and py < y + h), "clear of panels"


def test_the_view_is_drawn_between_the_last_two_updates(app):
    game = start_game(app)
    app.fixed_step_per_frame = False  # follow the clock, as on screen
    # A frame slower than the catch-up cap (5 updates, 83 ms: a loaded CI machine drawing
    # the 3D view) drops its lag and leaves the fraction at 0; carry it all instead.
    app.max_updates_per_frame = 10_000
    app.post(ControllerAxisMoved(ControllerAxis.LEFT_Y, -1.0))
    fractions = []
    for _ in range(12):
        app.run(frames=3)  # a run's first frame starts its clock: the later ones update
        alpha = app.update_fraction
        drawn = game.view_camera()
        before, now = game.previous_position, game.camera.position
        assert drawn.position == pytest.approx(before + alpha * (now - before), abs=1e-9)
        fractions.append(alpha)
    assert any(0.0 < alpha < 1.0 for alpha in fractions), "frames fall between updates"
    assert float((game.camera.position - game.previous_position) @ game.camera.forward) > 0
