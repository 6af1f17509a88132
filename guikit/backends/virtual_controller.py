"""A game controller made in software by SDL's virtual joystick API, for tests and demos.

`VirtualController` plugs a controller with every standard button and axis
into an SDL (pysdl2's, or the one inside pygame), so SDL itself sends the
device-added event, the button and axis events while its state changes, and the
device-removed event when it goes: the whole real event path runs, with no
hardware and nothing mocked. It talks to SDL through ctypes, so the same code
reaches pygame's bundled SDL, which pysdl2 must never load next to.

    with VirtualController() as pad:
        window.poll_events()          # ControllerAdded(pad.instance_id)
        pad.press(ControllerButton.A) # the next poll gives ControllerButtonPressed(A)
"""

from __future__ import annotations

import ctypes
import sys
from types import TracebackType
from typing import Literal, Self

from guikit import events as ev

_SDL_INIT_GAMECONTROLLER = 0x00002000
_SDL_JOYSTICK_TYPE_GAMECONTROLLER = 1
_SDL_VIRTUAL_JOYSTICK_DESC_VERSION = 1
_TRIGGERS = (ev.ControllerAxis.TRIGGER_LEFT, ev.ControllerAxis.TRIGGER_RIGHT)

Library = Literal["auto", "pysdl2", "pygame"]


class _VirtualJoystickDesc(ctypes.Structure):
    """SDL_VirtualJoystickDesc of SDL 2.24 and later (version 1)."""

    _fields_ = [
        ("version", ctypes.c_uint16),
        ("type", ctypes.c_uint16),
        ("naxes", ctypes.c_uint16),
        ("nbuttons", ctypes.c_uint16),
        ("nhats", ctypes.c_uint16),
        ("vendor_id", ctypes.c_uint16),
        ("product_id", ctypes.c_uint16),
        ("padding", ctypes.c_uint16),
        ("button_mask", ctypes.c_uint32),
        ("axis_mask", ctypes.c_uint32),
        ("name", ctypes.c_char_p),
        ("userdata", ctypes.c_void_p),
        ("Update", ctypes.c_void_p),
        ("SetPlayerIndex", ctypes.c_void_p),
        ("Rumble", ctypes.c_void_p),
        ("RumbleTriggers", ctypes.c_void_p),
        ("SetLED", ctypes.c_void_p),
        ("SendEffect", ctypes.c_void_p),
    ]


def _choose(library: Library) -> Literal["pysdl2", "pygame"]:
    if library != "auto":
        return library
    return "pygame" if "pygame" in sys.modules and "sdl2" not in sys.modules else "pysdl2"


def sdl_library(library: Library = "auto") -> ctypes.CDLL:
    """The SDL2 shared library already in use by pysdl2 or by pygame, through ctypes.

    Raises:
        RuntimeError: when pygame's SDL cannot be reached this way (off Linux,
            where the extension module does not re-export SDL's symbols).
    """
    if _choose(library) == "pysdl2":
        import sdl2.dll

        return ctypes.CDLL(sdl2.dll.get_dll_file())
    import pygame.base

    # dlsym on the extension's handle searches its dependencies: pygame's own SDL.
    lib = ctypes.CDLL(pygame.base.__file__)
    try:
        lib.SDL_JoystickAttachVirtualEx  # noqa: B018 - probe for the symbol
    except AttributeError:
        raise RuntimeError("pygame's SDL library is not reachable through ctypes here") from None
    return lib


def _bind(lib: ctypes.CDLL) -> None:
    lib.SDL_InitSubSystem.argtypes = [ctypes.c_uint32]
    lib.SDL_QuitSubSystem.argtypes = [ctypes.c_uint32]
    lib.SDL_JoystickAttachVirtualEx.argtypes = [ctypes.POINTER(_VirtualJoystickDesc)]
    lib.SDL_JoystickAttachVirtualEx.restype = ctypes.c_int
    lib.SDL_JoystickDetachVirtual.argtypes = [ctypes.c_int]
    lib.SDL_JoystickOpen.argtypes = [ctypes.c_int]
    lib.SDL_JoystickOpen.restype = ctypes.c_void_p
    lib.SDL_JoystickClose.argtypes = [ctypes.c_void_p]
    lib.SDL_JoystickInstanceID.argtypes = [ctypes.c_void_p]
    lib.SDL_JoystickInstanceID.restype = ctypes.c_int32
    lib.SDL_JoystickGetDeviceInstanceID.argtypes = [ctypes.c_int]
    lib.SDL_JoystickGetDeviceInstanceID.restype = ctypes.c_int32
    lib.SDL_NumJoysticks.restype = ctypes.c_int
    lib.SDL_JoystickSetVirtualButton.argtypes = [ctypes.c_void_p, ctypes.c_int, ctypes.c_uint8]
    lib.SDL_JoystickSetVirtualAxis.argtypes = [ctypes.c_void_p, ctypes.c_int, ctypes.c_int16]
    lib.SDL_GetError.restype = ctypes.c_char_p
    lib.SDL_SetHint.argtypes = [ctypes.c_char_p, ctypes.c_char_p]


class VirtualController:
    """A standard game controller (15 buttons, 6 axes) plugged into SDL in software.

    It sets SDL's hint SDL_JOYSTICK_ALLOW_BACKGROUND_EVENTS, since SDL ignores
    controller presses while no window has keyboard focus, and a hidden or
    offscreen test window never has it.

    Args:
        library: which SDL: "pysdl2", "pygame", or "auto" (pygame when pygame is
            loaded and pysdl2 is not).
        name: the name SDL reports for it.

    Raises:
        RuntimeError: when SDL refuses to start its controllers or to attach one.
    """

    def __init__(self, library: Library = "auto", name: str = "guikit virtual controller"):
        self._lib = lib = sdl_library(library)
        _bind(lib)
        # SDL drops controller presses while no window has keyboard focus, and a
        # hidden or offscreen test window never has it.
        lib.SDL_SetHint(b"SDL_JOYSTICK_ALLOW_BACKGROUND_EVENTS", b"1")
        if lib.SDL_InitSubSystem(_SDL_INIT_GAMECONTROLLER) != 0:
            raise RuntimeError(f"SDL's game controllers did not start: {self._error()}")
        self._name = name.encode("utf-8")  # SDL copies it, but keep it alive anyway
        desc = _VirtualJoystickDesc(
            version=_SDL_VIRTUAL_JOYSTICK_DESC_VERSION, type=_SDL_JOYSTICK_TYPE_GAMECONTROLLER,
            naxes=len(ev.ControllerAxis), nbuttons=len(ev.ControllerButton),
            button_mask=(1 << len(ev.ControllerButton)) - 1,
            axis_mask=(1 << len(ev.ControllerAxis)) - 1, name=self._name)
        index = lib.SDL_JoystickAttachVirtualEx(ctypes.byref(desc))
        if index < 0:
            lib.SDL_QuitSubSystem(_SDL_INIT_GAMECONTROLLER)
            raise RuntimeError(f"SDL would not attach a virtual controller: {self._error()}")
        self._joystick = lib.SDL_JoystickOpen(index)
        if not self._joystick:
            lib.SDL_JoystickDetachVirtual(index)
            lib.SDL_QuitSubSystem(_SDL_INIT_GAMECONTROLLER)
            raise RuntimeError(f"SDL would not open the virtual controller: {self._error()}")
        self.instance_id = int(lib.SDL_JoystickInstanceID(self._joystick))
        """SDL's instance id: the `controller` of the events this controller makes."""

    def _error(self) -> str:
        message = self._lib.SDL_GetError()
        return message.decode("utf-8", "replace") if message else "unknown SDL error"

    @property
    def is_attached(self) -> bool:
        """True until `close` (unplugging it)."""
        return self._joystick is not None

    def _handle(self) -> int:
        if self._joystick is None:
            raise RuntimeError("the virtual controller is unplugged (closed)")
        return self._joystick

    def set_button(self, button: ev.ControllerButton | str, down: bool) -> None:
        """Put a button down or up; SDL sends the event on its next event poll.

        Raises:
            ValueError: naming an unknown button name.
        """
        if isinstance(button, str):
            button = ev.ControllerButton.from_name(button)
        self._lib.SDL_JoystickSetVirtualButton(self._handle(), int(ev.ControllerButton(button)),
                                               1 if down else 0)

    def press(self, button: ev.ControllerButton | str) -> None:
        """Hold `button` down."""
        self.set_button(button, True)

    def release(self, button: ev.ControllerButton | str) -> None:
        """Let `button` up."""
        self.set_button(button, False)

    def move(self, axis: ev.ControllerAxis | str, value: float) -> None:
        """Move an axis to `value`: -1..1 for sticks (y down positive), 0..1 for triggers.

        Raises:
            ValueError: naming an unknown axis name.
        """
        if isinstance(axis, str):
            axis = ev.ControllerAxis.from_name(axis)
        axis = ev.ControllerAxis(axis)
        value = float(value)
        if axis in _TRIGGERS:  # SDL reads a trigger's whole joystick range as 0..1
            raw = round(max(0.0, min(1.0, value)) * 65535.0) - 32768
        else:
            raw = round(max(-1.0, min(1.0, value)) * 32767.0)
        self._lib.SDL_JoystickSetVirtualAxis(self._handle(), int(axis), raw)

    def close(self) -> None:
        """Unplug it (SDL sends the device-removed event); safe to call twice."""
        if self._joystick is None:
            return
        lib = self._lib
        lib.SDL_JoystickClose(self._joystick)
        self._joystick = None
        for index in range(lib.SDL_NumJoysticks()):
            if lib.SDL_JoystickGetDeviceInstanceID(index) == self.instance_id:
                lib.SDL_JoystickDetachVirtual(index)
                break
        lib.SDL_QuitSubSystem(_SDL_INIT_GAMECONTROLLER)

    def __enter__(self) -> Self:
        return self

    def __exit__(self, exc_type: type[BaseException] | None, exc: BaseException | None,
                 traceback: TracebackType | None) -> None:
        self.close()


__all__ = ["VirtualController", "sdl_library"]
