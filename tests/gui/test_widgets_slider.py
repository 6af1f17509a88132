"""Slider: keyboard, gamepad, mouse and wheel through a root, on_change, bad input, invariants.

No GL: widgets work (and are laid out) without a context; drawing is in
tests/gui/test_widgets_render.py.
"""

from __future__ import annotations

import gc
import math
import weakref

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from guikit import Button, Slider, VBox
from guikit.events import ControllerAxis, ControllerButton, Key, KeyMod, KeyPressed
from guikit.testing import Driver


def screen(slider: Slider) -> tuple[VBox, Button, Driver]:
    """A column: the slider (focused), then a button below it."""
    root = VBox(spacing=10, position=(20, 20))
    root.pack(slider)
    below = root.pack(Button("Back"))
    root.layout()
    slider.grab_focus()
    return root, below, Driver(root)


def centre_y(widget) -> float:
    return widget.absolute_position[1] + widget.size[1] / 2


def test_left_right_step_home_end_jump_and_up_down_still_move_focus() -> None:
    changes: list[float] = []
    slider = Slider(0, 10, 5, step=1, on_change=changes.append)
    root, below, drive = screen(slider)
    drive.tap(Key.RIGHT)
    drive.tap(Key.RIGHT)
    drive.tap(Key.LEFT)
    assert slider.value == 6 and changes == [6, 7, 6]
    drive.tap(Key.END)
    drive.tap(Key.RIGHT)  # already at the end: no change, no call
    assert slider.value == 10 and changes == [6, 7, 6, 10]
    drive.tap(Key.HOME)
    assert slider.value == 0 and changes[-1] == 0
    drive.tap(Key.DOWN)
    assert root.focused is below
    drive.tap(Key.UP)
    assert root.focused is slider


def test_held_keys_repeat_and_shift_or_page_keys_take_big_steps() -> None:
    slider = Slider(0, 100, 0, step=1)
    _, _, drive = screen(slider)
    drive.press(Key.RIGHT)
    drive.send(*[KeyPressed(Key.RIGHT, repeat=True)] * 4)
    drive.release(Key.RIGHT)
    assert slider.value == 5
    drive.tap(Key.RIGHT, KeyMod.LSHIFT)
    assert slider.value == 15
    drive.tap(Key.PAGEDOWN)
    drive.tap(Key.LEFT, KeyMod.RSHIFT)
    assert slider.value == 0


def test_step_zero_moves_a_twentieth_of_the_range() -> None:
    slider = Slider(-1.0, 1.0, 0.0)
    _, _, drive = screen(slider)
    drive.tap(Key.RIGHT)
    assert slider.value == pytest.approx(0.1)
    assert slider.big_step == pytest.approx(0.2)


def test_gamepad_dpad_shoulders_held_button_and_stick() -> None:
    changes: list[float] = []
    slider = Slider(0, 20, 10, step=1, on_change=changes.append)
    root, below, drive = screen(slider)
    drive.tap_button(ControllerButton.DPAD_RIGHT)
    drive.tap_button(ControllerButton.DPAD_LEFT)
    drive.tap_button(ControllerButton.DPAD_LEFT)
    assert slider.value == 9 and changes == [11, 10, 9]
    drive.tap_button(ControllerButton.RIGHT_SHOULDER)  # big step: 2 of 20
    assert slider.value == 11
    drive.tap_button(ControllerButton.LEFT_SHOULDER)
    assert slider.value == 9
    # A held D-pad repeats (the driver's repeat timer, as an app's).
    drive.hold_button(ControllerButton.DPAD_RIGHT, 60)
    assert slider.value > 11
    # The stick arrives as D-pad presses.
    before = slider.value
    drive.move_axis(ControllerAxis.LEFT_X, -1.0)
    drive.move_axis(ControllerAxis.LEFT_X, 0.0)
    assert slider.value == before - 1
    drive.tap_button(ControllerButton.DPAD_DOWN)
    assert root.focused is below


def test_click_on_the_track_jumps_and_dragging_follows_the_pointer_anywhere() -> None:
    changes: list[float] = []
    slider = Slider(0, 100, 0, step=1, on_change=changes.append, size=(222, 28))
    root, _, drive = screen(slider)
    x, _ = slider.absolute_position
    y = centre_y(slider)
    thumb = 22  # the default theme's thumb
    travel = 222 - thumb
    drive.click(x + thumb / 2 + travel * 0.5, y)
    assert slider.value == 50 and changes == [50]
    # Press on the thumb (a little off its centre): the value does not jump.
    grab = x + thumb / 2 + travel * 0.5 + 4
    drive.send(*_press_at(grab, y))
    assert slider.value == 50 and slider.dragging
    drive.move_mouse(grab + travel * 0.25, y + 80)  # below the slider: still captured
    assert slider.value == 75
    drive.move_mouse(x + 5000, y)
    assert slider.value == 100
    drive.send(*_release_at(x + 5000, y))
    assert not slider.dragging and root.pointer_capture is None
    drive.move_mouse(x, y)  # no longer dragging
    assert slider.value == 100
    assert changes == [50, 75, 100]


def _press_at(x: float, y: float):
    from guikit.events import MouseButtonPressed, MouseMoved

    return MouseMoved(x, y), MouseButtonPressed(x, y, 1)


def _release_at(x: float, y: float):
    from guikit.events import MouseButtonReleased

    return (MouseButtonReleased(x, y, 1),)


def test_the_wheel_over_it_steps() -> None:
    slider = Slider(0, 10, 5, step=1)
    _, _, drive = screen(slider)
    drive.move_mouse(slider.absolute_position[0] + 5, centre_y(slider))
    drive.scroll(dy=1)
    drive.scroll(dy=1)
    drive.scroll(dy=-1)
    assert slider.value == 6


def test_disabled_slider_ignores_input_and_cannot_take_focus() -> None:
    changes: list[float] = []
    slider = Slider(0, 10, 5, step=1, on_change=changes.append, enabled=False)
    root, below, drive = screen(slider)
    assert root.focused is below
    drive.click(slider.absolute_position[0] + 2, centre_y(slider))
    drive.scroll(dy=3)
    drive.tap(Key.RIGHT)
    assert slider.value == 5 and changes == []
    assert not slider.grab_focus()


def test_setting_clamps_and_snaps_and_an_unchanged_set_calls_nothing() -> None:
    changes: list[float] = []
    slider = Slider(0, 1, 0.5, step=0.25, on_change=changes.append)
    slider.value = 0.6
    assert slider.value == 0.5 and changes == []
    slider.value = 0.63
    slider.value = 7
    slider.value = -3
    assert changes == [0.75, 1.0, 0.0]
    slider.step = 0.3  # the end 1.0 is off the grid: the last grid point is 0.9
    slider.value = 1.0
    assert slider.value == pytest.approx(0.9)
    slider.set_range(2, 3)
    assert slider.value == 2 and (slider.minimum, slider.maximum) == (2, 3)


def test_bad_input_is_named() -> None:
    with pytest.raises(ValueError, match=r"minimum 5 is greater than maximum 1"):
        Slider(5, 1)
    with pytest.raises(TypeError, match=r"value must be a number, got '3'"):
        Slider(0, 10, "3")  # type: ignore[arg-type]
    with pytest.raises(TypeError, match=r"minimum must be a number, got True"):
        Slider(True, 10)  # type: ignore[arg-type]
    with pytest.raises(ValueError, match=r"step must not be negative, got -1"):
        Slider(0, 10, step=-1)
    with pytest.raises(ValueError, match=r"finite number, got nan"):
        Slider(0, 10, math.nan)
    slider = Slider(0, 10)
    with pytest.raises(ValueError, match=r"maximum -1 is less than minimum 0"):
        slider.maximum = -1
    with pytest.raises(TypeError, match="callable"):
        slider.on_change = 3  # type: ignore[assignment]
    assert slider.maximum == 10


def test_on_change_holds_a_bound_method_weakly() -> None:
    class Screen:
        def __init__(self) -> None:
            self.seen: list[float] = []

        def changed(self, value: float) -> None:
            self.seen.append(value)

    owner = Screen()
    slider = Slider(0, 10, on_change=owner.changed, step=1)
    slider.value = 3
    assert owner.seen == [3]
    ref = weakref.ref(owner)
    del owner
    gc.collect()
    assert ref() is None and slider.on_change is None
    slider.value = 4  # nothing to call, nothing breaks


def test_bind_observes_value_and_a_layout_measures_it_without_gl() -> None:
    slider = Slider(0, 10, step=2)
    seen: list[float] = []
    slider.bind("value", seen.append)
    slider.value = 4
    slider.value = 4.4
    assert seen == [4]
    width, height = slider.preferred_size
    assert width == 240 and height >= 22


@settings(max_examples=200, deadline=None)
@given(
    low=st.floats(-1e6, 1e6, allow_nan=False),
    span=st.floats(0, 1e6, allow_nan=False),
    step=st.one_of(st.just(0.0), st.floats(1e-3, 1e5, allow_nan=False)),
    moves=st.lists(st.one_of(
        st.tuples(st.just("set"), st.floats(-2e6, 2e6, allow_nan=False)),
        st.tuples(st.just("key"), st.sampled_from([Key.LEFT, Key.RIGHT, Key.HOME, Key.END,
                                                   Key.PAGEUP, Key.PAGEDOWN])),
        st.tuples(st.just("step"), st.floats(0, 1e5, allow_nan=False)),
    ), max_size=25),
)
def test_the_value_is_always_in_range_and_on_the_grid(low, span, step, moves) -> None:
    slider = Slider(low, low + span, step=step)
    root = VBox()
    root.pack(slider)
    slider.grab_focus()
    calls: list[float] = []
    slider.on_change = calls.append
    for kind, argument in moves:
        before = slider.value
        count = len(calls)
        if kind == "set":
            slider.value = argument
        elif kind == "key":
            root.handle_event(KeyPressed(argument))
        else:
            slider.step = argument
        value = slider.value
        assert slider.minimum <= value <= slider.maximum
        low, high, step = slider.minimum, slider.maximum, slider.step
        if step > 0 and (high - low) / step <= 1e12:
            # On the grid up to float rounding of low + k * step.
            nearest = low + round((value - low) / step) * step
            magnitude = max(abs(low), abs(high), abs(value))
            assert abs(value - nearest) <= max(1e-8 * step, 64 * math.ulp(magnitude))
        # on_change: once per real change, never for an unchanged value.
        assert len(calls) == count + (value != before)
