"""The demo app under whatever a window system or a test may send.

First the shortest reproductions the robustness probe found, in every state;
then a hypothesis fuzz run of random event batches through `demo.build_app`:
keys the game binds and random ones, mouse at sane, huge and non-finite
coordinates, wheel, text, controllers, and Resized with zero, negative, huge
and non-finite sizes. The default suite sends about a thousand events;
`pytest --fuzz-long tests/demo/test_fuzz_demo.py -s` sends 100,000 (or
GUIKIT_FUZZ_EVENTS) and prints the count.
"""

from __future__ import annotations

import logging
import math
import os

import numpy as np
from fuzz_support import fuzz_scale
from hypothesis import HealthCheck, Phase, given, settings
from hypothesis import strategies as st

from demo import build_app
from guikit import events as ev
from guikit.event_guard import MAX_WINDOW_SIDE
from guikit.events import Key, KeyPressed, KeyReleased

SIZE = (160, 90)
BATCH = 25
DEFAULT_EVENTS = 600
LONG_EVENTS = 100_000


def _tap(app, key, frames=2):
    app.post(KeyPressed(key))
    app.post(KeyReleased(key))
    app.run(frames=frames)


def _ids(app):
    return [state.state_id for state in app.stack.states]


def _assert_sane(app):
    width, height = app.context.window_size
    assert isinstance(width, int) and isinstance(height, int)
    assert 1 <= width <= MAX_WINDOW_SIDE and 1 <= height <= MAX_WINDOW_SIDE
    for state in app.stack.states:
        camera = getattr(state, "camera", None)
        if camera is not None:
            assert math.isfinite(camera.yaw) and math.isfinite(camera.pitch), state
            assert np.isfinite(camera.position).all(), state


REPRODUCTIONS = [
    ev.Resized(640, 0), ev.Resized(0, 0), ev.Resized(-5, 3), ev.Resized(200, 10250),
    ev.Resized(10**9, 10**9), ev.Resized(float("nan"), 100), ev.Resized(320, float("inf")),
    ev.MouseButtonPressed(10, 10, 1), ev.MouseMoved(float("inf"), 10),
    ev.MouseMoved(float("nan"), 10), ev.MouseMoved(1e300, -1e300), ev.MouseMoved(20, 20),
    ev.MouseButtonReleased(float("nan"), 10, 1), ev.MouseButtonReleased(20, 20, 1),
    ev.MouseWheel(float("inf"), 1e308), ev.ControllerAxisMoved(ev.ControllerAxis.LEFT_X,
                                                               float("nan")),
    ev.ControllerAxisMoved(ev.ControllerAxis.LEFT_Y, 1e9),
    # The stick back at rest, or the repeat timer goes on moving the next screen's focus.
    ev.ControllerAxisMoved(ev.ControllerAxis.LEFT_Y, 0.0), ev.Resized(*SIZE),
]


ROUTES = {
    "title": [],
    "menu": [Key.RETURN],
    "highscores": [Key.RETURN, Key.DOWN, Key.RETURN],
    "settings": [Key.RETURN, Key.DOWN, Key.DOWN, Key.RETURN],
    "loadout": [Key.RETURN, Key.RETURN],
    "game": [Key.RETURN, Key.RETURN, Key.RETURN, Key.ESCAPE],  # Escape: past the intro
    "pause": [Key.RETURN, Key.RETURN, Key.RETURN, Key.ESCAPE, Key.ESCAPE],
}
"""Keys from a fresh title screen to each state."""


def _go_to(app, target):
    app.context.intro_seen = False  # every route meets the intro, as a new session does
    app.stack.clear()
    app.stack.push("title")
    app.stack.apply_pending_changes()
    for key in ROUTES[target]:
        _tap(app, key)
    assert _ids(app)[-1] == target


def test_every_state_survives_the_probes_reproductions(tmp_path, caplog):
    # Resized(640, 0) in Game raised from the scene renderer and closed the app; a mouse
    # drag to x=inf raised in camera.turn, and nan turned the view black.
    app = build_app(headless=True, size=SIZE, config_dir=tmp_path)
    try:
        with caplog.at_level(logging.WARNING, logger="guikit.event_guard"):
            for target in ROUTES:
                _go_to(app, target)
                for event in REPRODUCTIONS:
                    app.post(event)
                    app.run(frames=1)
                    assert app.is_running, (target, event)
                    _assert_sane(app)
                # A click may lead on (any release leaves the title); nothing may close it.
                assert app.is_running and _ids(app), target
                frame = app.read_frame()
                assert frame[:, :, :3].std() > 3, target  # it still draws something
    finally:
        app.close()
    # Each kind of correction is logged once, not once per event or per state.
    lines = [record.getMessage() for record in caplog.records]
    kinds = [line.split("(")[0] for line in lines]
    assert len(kinds) == len(set(kinds)), lines
    assert any("Resized" in line for line in lines)


def test_a_drag_to_infinity_leaves_the_game_camera_finite(tmp_path):
    app = build_app(headless=True, size=SIZE, config_dir=tmp_path)
    try:
        _go_to(app, "game")
        game = app.stack.top
        for x in (float("inf"), float("nan"), 1e300, -1e300):
            app.post(ev.MouseButtonPressed(10, 10, 1))
            app.post(ev.MouseMoved(x, 10))
            app.post(ev.MouseMoved(10, x))
            app.post(ev.MouseButtonReleased(10, 10, 1))
            app.run(frames=1)
            assert math.isfinite(game.camera.yaw) and math.isfinite(game.camera.pitch)
        yaw = game.camera.yaw
        app.post(ev.MouseButtonPressed(10, 10, 1))
        app.post(ev.MouseMoved(60, 10))  # and it still turns afterwards
        app.post(ev.MouseButtonReleased(60, 10, 1))
        app.run(frames=1)
        assert game.camera.yaw != yaw
        assert app.read_frame()[:, :, :3].std() > 3  # not the black frame of a nan view
    finally:
        app.close()


# ----------------------------------------------------------------------- the fuzz run
_GAME_KEYS = [Key.RETURN, Key.ESCAPE, Key.UP, Key.DOWN, Key.LEFT, Key.RIGHT, Key.SPACE,
              Key.TAB, Key.BACKSPACE, Key.W, Key.A, Key.S, Key.D, Key.E, Key.Q, Key.M, Key.V,
              Key.L, Key.J, Key.K, Key.P]
# Return three times as often as the other game keys, so the walk gets past the menus.
_keys = st.one_of(st.sampled_from([Key.RETURN] * 3 + _GAME_KEYS), st.sampled_from(list(Key)))
_extreme = st.one_of(st.floats(allow_nan=True, allow_infinity=True),
                     st.sampled_from([0.0, -1.0, 1e300, -1e300, float("inf"), float("nan")]))
_coordinate = st.one_of(st.floats(-20, 200), st.integers(-5, 200), _extreme)
_side = st.one_of(st.integers(1, 400), st.integers(-10, 2 * MAX_WINDOW_SIDE),
                  st.sampled_from([0, 10**12]), _extreme)
_controller_ids = st.integers(0, 3)

_press = st.builds(KeyPressed, _keys, st.integers(0, 0xFFFF), st.booleans())
_release = st.builds(KeyReleased, _keys, st.integers(0, 0xFFFF))
_tap_pair = st.builds(lambda key: [KeyPressed(key), KeyReleased(key)], _keys)

EVENTS = st.one_of(
    _press, _release, _press, _release,
    st.builds(ev.MouseMoved, _coordinate, _coordinate),
    st.builds(ev.MouseButtonPressed, _coordinate, _coordinate, st.integers(1, 5)),
    st.builds(ev.MouseButtonReleased, _coordinate, _coordinate, st.integers(1, 5)),
    st.builds(ev.MouseWheel, _coordinate, _coordinate),
    st.builds(ev.TextTyped, st.text(max_size=8)),
    st.builds(ev.TextEditing, st.text(max_size=8), st.integers(-2, 10), st.integers(-2, 10)),
    st.builds(ev.Resized, _side, _side),
    st.builds(ev.ControllerButtonPressed, st.sampled_from(list(ev.ControllerButton)),
              _controller_ids, st.booleans()),
    st.builds(ev.ControllerButtonReleased, st.sampled_from(list(ev.ControllerButton)),
              _controller_ids),
    st.builds(ev.ControllerAxisMoved, st.sampled_from(list(ev.ControllerAxis)),
              st.one_of(st.floats(-1, 1), _extreme), _controller_ids),
    st.builds(ev.ControllerAdded, _controller_ids),
    st.builds(ev.ControllerRemoved, _controller_ids),
)


def _event_budget() -> int:
    if os.environ.get("GUIKIT_FUZZ_EVENTS"):
        return int(os.environ["GUIKIT_FUZZ_EVENTS"])
    return LONG_EVENTS if fuzz_scale() > 1 else DEFAULT_EVENTS


def test_random_events_through_the_demo_app_raise_nothing(tmp_path):
    budget = _event_budget()
    holder = {"app": None, "builds": 0, "events": 0, "frames": 0, "states": set()}

    def live_app():
        app = holder["app"]
        if app is None or not app.is_running:  # Exit in the menu closes it: start again
            if app is not None:
                app.close()
            app = build_app(headless=True, size=SIZE, config_dir=tmp_path / "config")
            holder["app"], holder["builds"] = app, holder["builds"] + 1
        return app

    @settings(max_examples=-(-budget // BATCH), deadline=None, database=None,
              phases=[Phase.generate], derandomize=False,
              suppress_health_check=list(HealthCheck))
    @given(items=st.lists(st.one_of(EVENTS, _tap_pair, _tap_pair), min_size=BATCH,
                          max_size=BATCH),
           frames=st.integers(1, 2))
    def run(items, frames):
        batch = [event for item in items for event in (item if isinstance(item, list) else [item])]
        app = live_app()
        for event in batch:
            app.post(event)
        before = _ids(app)
        try:
            app.run(frames=frames)
        except Exception as error:
            raise AssertionError(f"in {before} the batch {batch} raised {error!r}") from error
        holder["events"] += len(batch)
        holder["frames"] += frames
        holder["states"].update(_ids(app))
        if app.is_running:
            _assert_sane(app)

    try:
        run()
    finally:
        if holder["app"] is not None:
            holder["app"].close()
    print(f"\nfuzz: {holder['events']} events, {holder['frames']} frames, "
          f"{holder['builds']} app(s), states seen {sorted(holder['states'])}")
    assert holder["events"] >= budget
    # Past the title screen: where it went next (the menu, or through it within one batch
    # to a game or settings) depends on the random draw.
    assert "title" in holder["states"] and holder["states"] - {"title"}
