"""Game controllers through pysdl2: open them as they come, translate their events.

SDL sends a game controller's button and axis events only while it is open,
so `SDLControllers` opens each one on SDL_CONTROLLERDEVICEADDED (SDL sends one
for every controller already plugged in when its game controller subsystem
starts) and closes it on SDL_CONTROLLERDEVICEREMOVED: hot-plugging needs
nothing more. `translate_controller` turns the events into guikit's, with the
controller named by SDL's joystick instance id, sticks scaled to -1..1 and
triggers to 0..1.

This module imports pysdl2; see `guikit.backends.sdl`.
"""

from __future__ import annotations

import ctypes
import logging

import sdl2

from guikit import events as ev

log = logging.getLogger(__name__)

_AXIS_MAX = 32767.0
_TRIGGERS = (ev.ControllerAxis.TRIGGER_LEFT, ev.ControllerAxis.TRIGGER_RIGHT)

CONTROLLER_EVENT_TYPES = frozenset({
    sdl2.SDL_CONTROLLERDEVICEADDED, sdl2.SDL_CONTROLLERDEVICEREMOVED,
    sdl2.SDL_CONTROLLERBUTTONDOWN, sdl2.SDL_CONTROLLERBUTTONUP, sdl2.SDL_CONTROLLERAXISMOTION,
})
"""The SDL event types `translate_controller` reads."""


def axis_value(axis: ev.ControllerAxis, raw: int) -> float:
    """SDL's axis value (-32768..32767) as guikit's: -1..1, triggers 0..1."""
    value = max(-1.0, min(1.0, raw / _AXIS_MAX))
    return max(0.0, value) if axis in _TRIGGERS else value


def raw_axis_value(axis: ev.ControllerAxis, value: float) -> int:
    """guikit's axis value back as SDL's (the inverse of `axis_value`, within rounding)."""
    low = 0.0 if axis in _TRIGGERS else -1.0
    return round(max(low, min(1.0, float(value))) * _AXIS_MAX)


def translate_controller(event: sdl2.SDL_Event) -> ev.Event | None:
    """The guikit event for an SDL game controller event, or None for other kinds.

    SDL names a new controller by its device index; the event carries the
    instance id SDL gives it (or the index itself when SDL knows no such
    device, as for an event a test pushed).
    """
    kind = event.type
    if kind in (sdl2.SDL_CONTROLLERBUTTONDOWN, sdl2.SDL_CONTROLLERBUTTONUP):
        try:
            button = ev.ControllerButton(event.cbutton.button)
        except ValueError:  # paddles, touchpad, misc: no guikit button
            return None
        if kind == sdl2.SDL_CONTROLLERBUTTONDOWN:
            return ev.ControllerButtonPressed(button, int(event.cbutton.which))
        return ev.ControllerButtonReleased(button, int(event.cbutton.which))
    if kind == sdl2.SDL_CONTROLLERAXISMOTION:
        try:
            axis = ev.ControllerAxis(event.caxis.axis)
        except ValueError:
            return None
        return ev.ControllerAxisMoved(axis, axis_value(axis, event.caxis.value),
                                      int(event.caxis.which))
    if kind == sdl2.SDL_CONTROLLERDEVICEADDED:
        index = int(event.cdevice.which)
        instance = sdl2.SDL_JoystickGetDeviceInstanceID(index)
        return ev.ControllerAdded(int(instance) if instance >= 0 else index)
    if kind == sdl2.SDL_CONTROLLERDEVICEREMOVED:
        return ev.ControllerRemoved(int(event.cdevice.which))
    return None


def controller_event(event: ev.Event, out: sdl2.SDL_Event) -> bool:
    """Fill `out` with the SDL event `translate_controller` turns back into `event`.

    Returns:
        False when `event` is no controller event (then `out` is untouched).
    """
    if isinstance(event, ev.ControllerButtonPressed | ev.ControllerButtonReleased):
        pressed = isinstance(event, ev.ControllerButtonPressed)
        out.type = sdl2.SDL_CONTROLLERBUTTONDOWN if pressed else sdl2.SDL_CONTROLLERBUTTONUP
        out.cbutton.which = int(event.controller)
        out.cbutton.button = int(event.button)
        out.cbutton.state = sdl2.SDL_PRESSED if pressed else sdl2.SDL_RELEASED
    elif isinstance(event, ev.ControllerAxisMoved):
        out.type = sdl2.SDL_CONTROLLERAXISMOTION
        out.caxis.which = int(event.controller)
        out.caxis.axis = int(event.axis)
        out.caxis.value = raw_axis_value(ev.ControllerAxis(event.axis), event.value)
    elif isinstance(event, ev.ControllerAdded | ev.ControllerRemoved):
        added = isinstance(event, ev.ControllerAdded)
        out.type = sdl2.SDL_CONTROLLERDEVICEADDED if added else sdl2.SDL_CONTROLLERDEVICEREMOVED
        out.cdevice.which = int(event.controller)
    else:
        return False
    return True


class SDLControllers:
    """The game controllers open now, by instance id; opens and closes them as events say.

    Starting it starts SDL's game controller subsystem (and so its joystick
    one). Where that fails (no joystick support in this SDL build) gamepads are
    simply unavailable: `available` is False and one message is logged.
    """

    def __init__(self) -> None:
        self._open: dict[int, ctypes.c_void_p] = {}
        self.available = sdl2.SDL_InitSubSystem(sdl2.SDL_INIT_GAMECONTROLLER) == 0
        if not self.available:
            log.info("no gamepad support: SDL's game controller system did not start (%s)",
                     sdl2.SDL_GetError().decode("utf-8", "replace"))

    @property
    def ids(self) -> tuple[int, ...]:
        """The instance ids of the open controllers."""
        return tuple(self._open)

    def track(self, event: sdl2.SDL_Event) -> None:
        """Open a controller that was added, close one that was removed; others pass."""
        if not self.available:
            return
        if event.type == sdl2.SDL_CONTROLLERDEVICEADDED:
            self._open_device(int(event.cdevice.which))
        elif event.type == sdl2.SDL_CONTROLLERDEVICEREMOVED:
            handle = self._open.pop(int(event.cdevice.which), None)
            if handle:
                sdl2.SDL_GameControllerClose(handle)

    def _open_device(self, index: int) -> None:
        if not sdl2.SDL_IsGameController(index):
            return  # a pushed event, or a device that went away already
        handle = sdl2.SDL_GameControllerOpen(index)
        if not handle:
            log.info("gamepad %d could not be opened: %s", index,
                     sdl2.SDL_GetError().decode("utf-8", "replace"))
            return
        instance = int(sdl2.SDL_JoystickInstanceID(sdl2.SDL_GameControllerGetJoystick(handle)))
        if instance in self._open:
            sdl2.SDL_GameControllerClose(handle)  # opened twice: drop the extra reference
            return
        self._open[instance] = handle

    def close(self) -> None:
        """Close every controller and stop the subsystem; safe to call twice."""
        for handle in self._open.values():
            sdl2.SDL_GameControllerClose(handle)
        self._open.clear()
        if self.available:
            self.available = False
            sdl2.SDL_QuitSubSystem(sdl2.SDL_INIT_GAMECONTROLLER)


__all__ = ["CONTROLLER_EVENT_TYPES", "SDLControllers", "axis_value", "controller_event",
           "raw_axis_value", "translate_controller"]
