"""guikit's repeat timer: held controller buttons repeat, the left stick is a D-pad."""

from __future__ import annotations

import itertools

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from guikit.events import (
    ControllerAxis,
    ControllerAxisMoved,
    ControllerButton,
    ControllerButtonPressed,
    ControllerButtonReleased,
    ControllerRemoved,
    Key,
    KeyPressed,
)
from guikit.repeat import REPEAT_DELAY, REPEAT_INTERVAL, RepeatTimer, stick_direction

DOWN, UP = ControllerButton.DPAD_DOWN, ControllerButton.DPAD_UP
LEFT, RIGHT = ControllerButton.DPAD_LEFT, ControllerButton.DPAD_RIGHT
FRAME = 1 / 60


def run_frames(timer: RepeatTimer, frames: int) -> list[int]:
    """The frame numbers (1-based) on which a repeat came out."""
    return [frame for frame in range(1, frames + 1) if timer.update(FRAME)]


def test_a_held_button_repeats_after_the_delay_then_at_the_interval():
    assert (REPEAT_DELAY, REPEAT_INTERVAL) == (0.35, 0.08)
    timer = RepeatTimer()
    press = ControllerButtonPressed(DOWN, 3)
    assert timer.feed(press) == [press]
    repeats = run_frames(timer, 60)
    assert repeats[0] == 21  # 0.35 s at 60 frames a second
    assert all(b - a in (4, 5) for a, b in itertools.pairwise(repeats))  # ~0.08 s
    assert len(repeats) == 9
    assert timer.update(FRAME * 5) == [ControllerButtonPressed(DOWN, 3, repeat=True)]
    release = ControllerButtonReleased(DOWN, 3)
    assert timer.feed(release) == [release]
    assert run_frames(timer, 60) == []


def test_delay_interval_and_buttons_are_configurable():
    timer = RepeatTimer(delay=0.1, interval=0.5, buttons={DOWN})
    timer.feed(ControllerButtonPressed(DOWN))
    timer.feed(ControllerButtonPressed(ControllerButton.A))
    out = [timer.update(0.1), timer.update(0.4), timer.update(0.1)]
    assert out == [[ControllerButtonPressed(DOWN, repeat=True)], [],
                   [ControllerButtonPressed(DOWN, repeat=True)]]
    timer.delay, timer.interval = 0.0, 0.2
    assert timer.delay == 0.0
    for bad in (dict(delay=-1), dict(interval=0), dict(interval=float("nan")),
                dict(dead_zone=1.5), dict(delay=float("inf"))):
        with pytest.raises(ValueError):
            RepeatTimer(**bad)


def test_a_stall_brings_one_repeat_not_a_burst():
    timer = RepeatTimer()
    timer.feed(ControllerButtonPressed(DOWN))
    assert len(timer.update(5.0)) == 1
    assert timer.update(float("nan")) == [] and timer.update(-1.0) == []


def test_the_stick_presses_and_releases_dpad_directions_past_the_dead_zone():
    timer = RepeatTimer()
    moved = ControllerAxisMoved(ControllerAxis.LEFT_Y, 0.3, 1)
    assert timer.feed(moved) == [moved]  # inside the dead zone: only the axis itself
    deep = ControllerAxisMoved(ControllerAxis.LEFT_Y, 0.9, 1)
    assert timer.feed(deep) == [deep, ControllerButtonPressed(DOWN, 1, from_stick=True)]
    assert run_frames(timer, 21)[-1] == 21  # and it repeats like a held button
    # Hysteresis: 0.45 is below the dead zone but above the release zone.
    assert timer.feed(ControllerAxisMoved(ControllerAxis.LEFT_Y, 0.45, 1))[1:] == []
    back = ControllerAxisMoved(ControllerAxis.LEFT_Y, 0.1, 1)
    assert timer.feed(back) == [back, ControllerButtonReleased(DOWN, 1, from_stick=True)]
    up = ControllerAxisMoved(ControllerAxis.LEFT_Y, -1.0, 1)
    assert timer.feed(up)[1:] == [ControllerButtonPressed(UP, 1, from_stick=True)]
    # Round the rim to the right: up holds through the diagonal, then hands over.
    assert timer.feed(ControllerAxisMoved(ControllerAxis.LEFT_X, 1.0, 1))[1:] == []
    assert timer.feed(ControllerAxisMoved(ControllerAxis.LEFT_Y, 0.0, 1))[1:] == [
        ControllerButtonReleased(UP, 1, from_stick=True),
        ControllerButtonPressed(RIGHT, 1, from_stick=True)]
    assert timer.held == {(1, RIGHT)}


def test_the_dominant_axis_wins_a_diagonal():
    assert stick_direction(0.6, 0.8, None, 0.5, 0.375) is DOWN
    assert stick_direction(-0.9, 0.8, None, 0.5, 0.375) is LEFT
    assert stick_direction(0.2, -0.3, None, 0.5, 0.375) is None
    assert stick_direction(0.6, 0.55, DOWN, 0.5, 0.375) is RIGHT  # no longer leaning down most


def test_the_right_stick_and_triggers_are_not_directions():
    timer = RepeatTimer()
    for axis in (ControllerAxis.RIGHT_Y, ControllerAxis.TRIGGER_LEFT):
        moved = ControllerAxisMoved(axis, 1.0)
        assert timer.feed(moved) == [moved]
    assert timer.held == frozenset()


def test_stick_and_dpad_holding_one_direction_press_and_release_it_once():
    timer = RepeatTimer()
    assert timer.feed(ControllerButtonPressed(DOWN)) == [ControllerButtonPressed(DOWN)]
    assert timer.feed(ControllerAxisMoved(ControllerAxis.LEFT_Y, 1.0))[1:] == []
    assert timer.feed(ControllerButtonReleased(DOWN)) == []  # the stick still holds it
    assert timer.feed(ControllerAxisMoved(ControllerAxis.LEFT_Y, 0.0))[1:] == [
        ControllerButtonReleased(DOWN, from_stick=True)]


def test_unplugging_releases_what_the_controller_held():
    timer = RepeatTimer()
    timer.feed(ControllerButtonPressed(ControllerButton.A, 4))
    timer.feed(ControllerAxisMoved(ControllerAxis.LEFT_X, -1.0, 4))
    timer.feed(ControllerButtonPressed(ControllerButton.A, 5))
    out = timer.feed(ControllerRemoved(4))
    assert set(out[:-1]) == {ControllerButtonReleased(ControllerButton.A, 4),
                             ControllerButtonReleased(LEFT, 4)}
    assert out[-1] == ControllerRemoved(4)
    assert timer.held == {(5, ControllerButton.A)}


def test_other_events_pass_unchanged():
    timer = RepeatTimer()
    key = KeyPressed(Key.DOWN, repeat=True)
    assert timer.feed(key) == [key]
    already = ControllerButtonPressed(DOWN, repeat=True)
    assert timer.feed(already) == [already] and timer.held == frozenset()


# -- random streams: what comes out is always a well-formed press/release story ---------------

_CONTROLLERS = st.integers(0, 2)
_BUTTONS = st.sampled_from([DOWN, UP, LEFT, RIGHT, ControllerButton.A])
_events = st.one_of(
    st.builds(ControllerButtonPressed, _BUTTONS, _CONTROLLERS),
    st.builds(ControllerButtonReleased, _BUTTONS, _CONTROLLERS),
    st.builds(ControllerAxisMoved, st.sampled_from([ControllerAxis.LEFT_X, ControllerAxis.LEFT_Y,
                                                    ControllerAxis.RIGHT_X]),
              st.floats(-1.0, 1.0) | st.just(float("nan")), _CONTROLLERS),
    st.builds(ControllerRemoved, _CONTROLLERS),
    st.floats(0.0, 0.5).map(lambda dt: ("tick", dt)),
)


@settings(max_examples=300, deadline=None)
@given(st.lists(_events, max_size=60))
def test_any_stream_gives_presses_and_releases_that_pair_up(stream):
    timer = RepeatTimer()
    down: set[tuple[int, ControllerButton]] = set()
    for item in stream:
        out = timer.update(item[1]) if isinstance(item, tuple) else timer.feed(item)
        for event in out:
            if isinstance(event, ControllerButtonPressed):
                held = (event.controller, event.button)
                if event.repeat:
                    assert held in down, "a repeat of a button that is not down"
                else:
                    assert held not in down, "pressed twice without a release"
                    down.add(held)
            elif isinstance(event, ControllerButtonReleased):
                held = (event.controller, event.button)
                assert held in down, "released without a press"
                down.discard(held)
        assert timer.held == down
