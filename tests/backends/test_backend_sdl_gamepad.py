"""Game controllers through pysdl2: a virtual controller made by SDL, real SDL events.

SDL's virtual joystick API (SDL_JoystickAttachVirtualEx) plugs in a controller
with every standard button and axis; SDL itself then sends the device, button
and axis events through its own game controller code, exactly as for a
controller on a USB port. Nothing here is mocked.
"""

from __future__ import annotations

import ctypes
from types import SimpleNamespace

import pytest
import sdl2

from guikit import State
from guikit import events as ev
from guikit.backends.sdl import SDLWindow, push_event, to_sdl_event, translate
from guikit.backends.sdl_gamepad import axis_value, raw_axis_value
from guikit.testing import Driver, VirtualController

A, B = ev.ControllerButton.A, ev.ControllerButton.B
DOWN, UP = ev.ControllerButton.DPAD_DOWN, ev.ControllerButton.DPAD_UP


@pytest.fixture
def window():
    window = SDLWindow("gamepads", (64, 64), headless=True, vsync=False)
    window.poll_events()
    yield window
    window.close()


def controller_events(window: SDLWindow) -> list[ev.Event]:
    kinds = (ev.ControllerButtonPressed, ev.ControllerButtonReleased, ev.ControllerAxisMoved,
             ev.ControllerAdded, ev.ControllerRemoved)
    return [event for event in window.poll_events() if isinstance(event, kinds)]


def test_a_plugged_controller_is_opened_and_its_buttons_arrive(window):
    with VirtualController("pysdl2") as pad:
        pad_id = pad.instance_id
        assert controller_events(window) == [ev.ControllerAdded(pad_id)]
        assert window.controllers.ids == (pad_id,)
        pad.press(A)
        pad.press("dpad_down")
        assert controller_events(window) == [ev.ControllerButtonPressed(A, pad_id),
                                             ev.ControllerButtonPressed(DOWN, pad_id)]
        pad.release(A)
        assert controller_events(window) == [ev.ControllerButtonReleased(A, pad_id)]
    assert ev.ControllerRemoved(pad_id) in controller_events(window)
    assert window.controllers.ids == ()


def test_axes_are_scaled_sticks_to_minus_one_one_triggers_to_zero_one(window):
    with VirtualController("pysdl2") as pad:
        controller_events(window)
        pad.move(ev.ControllerAxis.LEFT_X, -1.0)
        pad.move(ev.ControllerAxis.RIGHT_Y, 0.5)
        pad.move(ev.ControllerAxis.TRIGGER_LEFT, 1.0)
        got = {event.axis: event.value for event in controller_events(window)}
        assert got[ev.ControllerAxis.LEFT_X] == -1.0
        assert got[ev.ControllerAxis.RIGHT_Y] == pytest.approx(0.5, abs=1e-4)
        assert got[ev.ControllerAxis.TRIGGER_LEFT] == 1.0
        pad.move(ev.ControllerAxis.TRIGGER_LEFT, 0.0)
        assert controller_events(window) == [
            ev.ControllerAxisMoved(ev.ControllerAxis.TRIGGER_LEFT, 0.0, pad.instance_id)]


def test_hot_plugging_two_controllers_keeps_them_apart(window):
    first = VirtualController("pysdl2")
    second = VirtualController("pysdl2")
    try:
        assert controller_events(window) == [ev.ControllerAdded(first.instance_id),
                                             ev.ControllerAdded(second.instance_id)]
        second.press(B)
        first.press(A)
        assert set(controller_events(window)) == {
            ev.ControllerButtonPressed(B, second.instance_id),
            ev.ControllerButtonPressed(A, first.instance_id)}
        first.close()  # SDL lets go of what an unplugged controller held, then removes it
        assert controller_events(window) == [ev.ControllerButtonReleased(A, first.instance_id),
                                             ev.ControllerRemoved(first.instance_id)]
        assert window.controllers.ids == (second.instance_id,)
        third = VirtualController("pysdl2")
        assert controller_events(window) == [ev.ControllerAdded(third.instance_id)]
        third.close()
    finally:
        first.close()
        second.close()


def test_axis_scaling_limits():
    assert axis_value(ev.ControllerAxis.LEFT_X, -32768) == -1.0
    assert axis_value(ev.ControllerAxis.LEFT_X, 32767) == 1.0
    assert axis_value(ev.ControllerAxis.TRIGGER_RIGHT, -5) == 0.0
    assert raw_axis_value(ev.ControllerAxis.LEFT_Y, -2.0) == -32767
    assert raw_axis_value(ev.ControllerAxis.TRIGGER_LEFT, -1.0) == 0


@pytest.mark.parametrize("event", [
    ev.ControllerButtonPressed(ev.ControllerButton.RIGHT_SHOULDER, 7),
    ev.ControllerButtonReleased(ev.ControllerButton.START, 2),
    ev.ControllerAxisMoved(ev.ControllerAxis.LEFT_Y, 1.0, 3),
    ev.ControllerAxisMoved(ev.ControllerAxis.TRIGGER_RIGHT, 0.0, 3),
    ev.ControllerAdded(41),
    ev.ControllerRemoved(41),
])
def test_pushed_controller_events_come_back_as_made(window, event):
    push_event(event)
    assert controller_events(window) == [event]


def test_buttons_guikit_has_no_name_for_are_dropped(window):
    made = to_sdl_event(ev.ControllerButtonPressed(A, 1))
    made.cbutton.button = 16  # SDL_CONTROLLER_BUTTON_PADDLE1
    assert sdl2.SDL_PushEvent(ctypes.byref(made)) == 1
    out = sdl2.SDL_Event()
    assert sdl2.SDL_PollEvent(ctypes.byref(out)) == 1
    assert translate(out) is None


class Recording(State):
    def __init__(self, stack, context) -> None:
        super().__init__(stack, context)
        context.events = []

    def handle_event(self, event: ev.Event) -> bool:
        if not isinstance(event, ev.Resized | ev.MouseMoved):
            self.context.events.append(event)
        return True


@pytest.fixture
def app(gl_context):
    from guikit import Application

    application = Application("pad", (160, 120), headless=True, vsync=False,
                              fixed_step_per_frame=True)
    sdl2.SDL_FlushEvents(sdl2.SDL_FIRSTEVENT, sdl2.SDL_LASTEVENT)  # nothing from other tests
    application.stack.register("recording", Recording)
    application.stack.push("recording")
    application.stack.apply_pending_changes()
    yield application, application.context
    application.close()
    gl_context.make_current()


def presses(events: list[ev.Event]) -> list[tuple[ev.ControllerButton, bool]]:
    return [(e.button, e.repeat) for e in events if isinstance(e, ev.ControllerButtonPressed)]


def test_an_application_repeats_a_held_virtual_button(app):
    application, context = app
    with VirtualController("pysdl2") as pad:
        application.run(frames=1)
        assert context.events == [ev.ControllerAdded(pad.instance_id)]
        pad.press(DOWN)
        application.run(frames=60)  # one second at the fixed 1/60 s step
        pad.release(DOWN)
        application.run(frames=30)
    application.run(frames=1)
    got = presses(context.events)
    assert got[0] == (DOWN, False)
    assert got[1:] == [(DOWN, True)] * 9  # at 0.35 s, then every 0.08 s until 1 s
    assert context.events[-2:] == [ev.ControllerButtonReleased(DOWN, pad.instance_id),
                                   ev.ControllerRemoved(pad.instance_id)]


def test_an_application_turns_the_virtual_stick_into_dpad_presses(app):
    application, context = app
    application.repeat.delay = 0.5
    with VirtualController("pysdl2") as pad:
        application.run(frames=1)
        pad.move("left_y", -0.9)
        application.run(frames=31)  # 31 frames: 0.5 s later the first repeat
        pad.move("left_y", 0.0)
        application.run(frames=1)
    assert presses(context.events) == [(UP, False), (UP, True)]
    assert ev.ControllerButtonReleased(UP, pad.instance_id, from_stick=True) in context.events


@pytest.mark.parametrize("through_sdl", [False, True])
def test_the_driver_presses_and_holds_buttons_in_an_application(app, through_sdl):
    application, context = app
    with Driver(application, through_sdl=through_sdl, controller=77) as drive:
        drive.plug_controller()
        drive.tap_button("a")
        drive.hold_button(ev.ControllerButton.DPAD_RIGHT, 25)
        drive.move_axis("trigger_right", 1.0)
        drive.unplug_controller()
    assert context.events[:3] == [ev.ControllerAdded(77), ev.ControllerButtonPressed(A, 77),
                                  ev.ControllerButtonReleased(A, 77)]
    right = ev.ControllerButton.DPAD_RIGHT
    assert presses(context.events)[1:] == [(right, False), (right, True)]
    assert context.events[-2:] == [
        ev.ControllerAxisMoved(ev.ControllerAxis.TRIGGER_RIGHT, 1.0, 77), ev.ControllerRemoved(77)]


def test_the_driver_refuses_unknown_buttons_and_axes(app):
    application, _ = app
    drive = Driver(application)
    with pytest.raises(ValueError, match="unknown controller button 'trigger'; known: a, b"):
        drive.press_button("trigger")
    with pytest.raises(ValueError, match="known: left_x"):
        drive.move_axis("wheel", 0.0)
    with pytest.raises(ValueError, match=r"-1\.\.1"):
        drive.move_axis("left_x", float("nan"))
    with pytest.raises(ValueError, match="99"):
        drive.press_button(99)


def test_a_driven_container_gets_repeats_from_the_drivers_timer():
    recorder = SimpleNamespace(events=[])
    recorder.handle_event = lambda event: recorder.events.append(event) or True
    drive = Driver(recorder)
    drive.hold_button("dpad_down", 30)
    assert presses(recorder.events) == [(DOWN, False), (DOWN, True), (DOWN, True)]
    assert recorder.events[-1] == ev.ControllerButtonReleased(DOWN)


class Root:
    def __init__(self) -> None:
        self.events: list[ev.Event] = []

    def handle_event(self, event: ev.Event) -> bool:
        self.events.append(event)
        return isinstance(event, ev.ControllerButtonPressed | ev.ControllerButtonReleased)

    def draw(self, renderer) -> None:
        pass


def overlay_takes(overlay) -> list[bool]:
    taken = []
    event = sdl2.SDL_Event()
    while sdl2.SDL_PollEvent(ctypes.byref(event)):
        taken.append(overlay.handle_event(event))
    return taken


def test_the_pysdl2_overlay_opens_controllers_and_repeats_their_buttons(gl_context):
    from guikit.backends.sdl import GLOverlay

    sdl2.SDL_FlushEvents(sdl2.SDL_FIRSTEVENT, sdl2.SDL_LASTEVENT)
    root = Root()
    overlay = GLOverlay(root)
    try:
        with VirtualController("pysdl2") as pad:
            overlay_takes(overlay)
            assert root.events == [ev.ControllerAdded(pad.instance_id)]
            assert overlay.controllers.ids == (pad.instance_id,)
            pad.press(B)
            assert overlay_takes(overlay).count(True) == 1  # the joystick echo is not taken
            overlay.update(0.2)
            overlay.update(0.2)
            assert root.events[-1] == ev.ControllerButtonPressed(B, pad.instance_id, repeat=True)
            pad.move(ev.ControllerAxis.LEFT_Y, 1.0)
            overlay_takes(overlay)
            assert root.events[-2:] == [
                ev.ControllerAxisMoved(ev.ControllerAxis.LEFT_Y, 1.0, pad.instance_id),
                ev.ControllerButtonPressed(DOWN, pad.instance_id, from_stick=True)]
        overlay_takes(overlay)
        assert root.events[-1] == ev.ControllerRemoved(pad.instance_id)
        assert overlay.controllers.ids == ()
    finally:
        overlay.release()


def test_sdl_key_repeats_reach_the_stack_as_repeats_and_the_timer_leaves_keys_alone(app):
    application, context = app
    with Driver(application, through_sdl=True) as drive:
        drive.send(ev.KeyPressed(ev.Key.DOWN))
        drive.send(ev.KeyPressed(ev.Key.DOWN, repeat=True), ev.KeyPressed(ev.Key.DOWN, repeat=True))
        drive.step(40)  # no controller held: the repeat timer makes nothing
        drive.release("Down")
    keys = [e for e in context.events if isinstance(e, ev.KeyPressed | ev.KeyReleased)]
    assert [(type(e).__name__, getattr(e, "repeat", None)) for e in keys] == [
        ("KeyPressed", False), ("KeyPressed", True), ("KeyPressed", True), ("KeyReleased", None)]


def test_module_level_button_shortcuts():
    from guikit import testing

    recorder = SimpleNamespace(events=[])
    recorder.handle_event = lambda event: recorder.events.append(event) or True
    testing.tap_button(recorder, "x")
    testing.hold_button(recorder, "dpad_left", 22)  # 0.35 s and one frame: one repeat
    left = ev.ControllerButton.DPAD_LEFT
    assert recorder.events == [
        ev.ControllerButtonPressed(ev.ControllerButton.X), ev.ControllerButtonReleased(
            ev.ControllerButton.X),
        ev.ControllerButtonPressed(left), ev.ControllerButtonPressed(left, repeat=True),
        ev.ControllerButtonReleased(left)]
