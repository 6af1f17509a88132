"""Captured-mouse look: SDL's relative mouse mode, for the Game state.

In relative mode SDL hides the pointer, keeps it in the window and reports
motion without the window's edges stopping it. guikit's MouseMoved carries
positions only, so while the mode is on the game reads the motion with
SDL_GetRelativeMouseState each step. Where the mode cannot be had (the
offscreen driver, no window) the game turns by the difference between
successive MouseMoved positions instead, and says so once in the log.
"""

from __future__ import annotations

import ctypes
import logging
from typing import Any

log = logging.getLogger(__name__)

_told = False


def set_relative_mode(context: Any, enabled: bool) -> bool:
    """Turn SDL's relative mouse mode on or off; True when it is on now."""
    global _told
    app = getattr(context, "app", None)
    window = getattr(app, "window", None)
    if window is None or getattr(window, "headless", False):
        return False
    import sdl2

    if sdl2.SDL_SetRelativeMouseMode(sdl2.SDL_TRUE if enabled else sdl2.SDL_FALSE) != 0:
        if enabled and not _told:
            _told = True
            log.warning("captured mouse look is not available here (%s); "
                        "moving the mouse turns the view instead",
                        sdl2.SDL_GetError().decode(errors="replace"))
        return False
    if enabled:
        relative_motion()  # drop the motion gathered before the capture
    return bool(enabled)


def relative_motion() -> tuple[int, int]:
    """Mouse motion since the last call, in window pixels (relative mode)."""
    import sdl2

    dx, dy = ctypes.c_int(0), ctypes.c_int(0)
    sdl2.SDL_GetRelativeMouseState(ctypes.byref(dx), ctypes.byref(dy))
    return dx.value, dy.value


__all__ = ["relative_motion", "set_relative_mode"]
