"""Game controllers in a pygame-ce game: open them as they come, translate their events.

pygame-ce passes SDL's game controller events on as CONTROLLERDEVICEADDED,
CONTROLLERBUTTONDOWN/UP, CONTROLLERAXISMOTION and CONTROLLERDEVICEREMOVED
(with SDL's raw values), but SDL sends button and axis events only for an open
controller: `PygameControllers` opens each one on CONTROLLERDEVICEADDED with
``pygame._sdl2.controller`` and closes it when it goes, so hot-plugging works.
The guikit events are the same as `guikit.backends.sdl` makes: the controller
is SDL's instance id, sticks are -1..1 and triggers 0..1.

This module imports pygame; never import it next to pysdl2.
"""

from __future__ import annotations

import logging
from typing import Any

import pygame

from guikit import events as ev

log = logging.getLogger(__name__)

_AXIS_MAX = 32767.0
_TRIGGERS = (ev.ControllerAxis.TRIGGER_LEFT, ev.ControllerAxis.TRIGGER_RIGHT)

CONTROLLER_EVENT_TYPES = frozenset({
    pygame.CONTROLLERDEVICEADDED, pygame.CONTROLLERDEVICEREMOVED, pygame.CONTROLLERBUTTONDOWN,
    pygame.CONTROLLERBUTTONUP, pygame.CONTROLLERAXISMOTION,
})
"""The pygame event types `translate_controller` reads."""


def _axis_value(axis: ev.ControllerAxis, raw: float) -> float:
    value = max(-1.0, min(1.0, float(raw) / _AXIS_MAX))
    return max(0.0, value) if axis in _TRIGGERS else value


class PygameControllers:
    """The controllers open now, by SDL instance id, opened and closed as pygame's events say.

    Where ``pygame._sdl2.controller`` is missing or does not start, gamepads
    are unavailable: `available` is False and one message is logged.
    """

    def __init__(self) -> None:
        self._open: dict[int, Any] = {}
        self._module: Any = None
        try:
            import pygame._sdl2.controller as controller

            if not controller.get_init():
                controller.init()
        except (ImportError, pygame.error) as error:
            log.info("no gamepad support in this pygame: %s", error)
            return
        self._module = controller

    @property
    def available(self) -> bool:
        """Whether controllers can be opened."""
        return self._module is not None

    @property
    def ids(self) -> tuple[int, ...]:
        """The instance ids of the open controllers."""
        return tuple(self._open)

    def open(self, device_index: int) -> int | None:
        """Open the controller at `device_index`; its instance id, or None when it cannot be."""
        if self._module is None:
            return None
        try:
            if not self._module.is_controller(device_index):
                return None
            handle = self._module.Controller(device_index)
            instance = int(handle.as_joystick().get_instance_id())
        except (pygame.error, ValueError, IndexError) as error:
            log.info("gamepad %d could not be opened: %s", device_index, error)
            return None
        self._open.setdefault(instance, handle)
        return instance

    def forget(self, instance: int) -> None:
        """Close the controller with this instance id, if open."""
        handle = self._open.pop(instance, None)
        if handle is not None:
            handle.quit()

    def close(self) -> None:
        """Close every controller this object opened; safe to call twice."""
        for instance in list(self._open):
            self.forget(instance)


def translate_controller(event: pygame.event.Event,
                         controllers: PygameControllers | None = None) -> ev.Event | None:
    """The guikit event for a pygame controller event, or None for other kinds.

    With `controllers`, an added controller is opened (so its buttons arrive)
    and a removed one closed. An added event names the controller by the
    ``instance_id`` it carries (posted events) or, failing that, by the
    instance id opening it gave, or its device index.
    """
    kind = event.type
    if kind in (pygame.CONTROLLERBUTTONDOWN, pygame.CONTROLLERBUTTONUP):
        try:
            button = ev.ControllerButton(int(event.button))
        except ValueError:  # paddles, touchpad, misc: no guikit button
            return None
        made = (ev.ControllerButtonPressed if kind == pygame.CONTROLLERBUTTONDOWN
                else ev.ControllerButtonReleased)
        return made(button, int(event.instance_id))
    if kind == pygame.CONTROLLERAXISMOTION:
        try:
            axis = ev.ControllerAxis(int(event.axis))
        except ValueError:
            return None
        return ev.ControllerAxisMoved(axis, _axis_value(axis, event.value), int(event.instance_id))
    if kind == pygame.CONTROLLERDEVICEADDED:
        index = int(event.device_index)
        opened = controllers.open(index) if controllers is not None else None
        given = getattr(event, "instance_id", None)
        return ev.ControllerAdded(int(given) if given is not None else
                                  opened if opened is not None else index)
    if kind == pygame.CONTROLLERDEVICEREMOVED:
        if controllers is not None:
            controllers.forget(int(event.instance_id))
        return ev.ControllerRemoved(int(event.instance_id))
    return None


def to_pygame_controller_event(event: ev.Event) -> pygame.event.Event | None:
    """The pygame event `translate_controller` turns back into `event`, or None."""
    make = pygame.event.Event
    if isinstance(event, ev.ControllerButtonPressed | ev.ControllerButtonReleased):
        kind = (pygame.CONTROLLERBUTTONDOWN if isinstance(event, ev.ControllerButtonPressed)
                else pygame.CONTROLLERBUTTONUP)
        return make(kind, instance_id=int(event.controller), button=int(event.button))
    if isinstance(event, ev.ControllerAxisMoved):
        axis = ev.ControllerAxis(event.axis)
        low = 0.0 if axis in _TRIGGERS else -1.0
        raw = round(max(low, min(1.0, float(event.value))) * _AXIS_MAX)
        return make(pygame.CONTROLLERAXISMOTION, instance_id=int(event.controller),
                    axis=int(axis), value=raw)
    if isinstance(event, ev.ControllerAdded):
        # A posted event names no real device: -1, with the instance id carried along.
        return make(pygame.CONTROLLERDEVICEADDED, device_index=-1,
                    instance_id=int(event.controller), guid="")
    if isinstance(event, ev.ControllerRemoved):
        return make(pygame.CONTROLLERDEVICEREMOVED, instance_id=int(event.controller))
    return None


__all__ = ["CONTROLLER_EVENT_TYPES", "PygameControllers", "to_pygame_controller_event",
           "translate_controller"]
