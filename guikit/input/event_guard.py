"""Events made safe before a state sees them: finite numbers in sane ranges.

A window system, a driver or a test can send what no real device makes: a
zero-height Resized while the window is minimised, a 20,000-pixel one, a mouse
at (inf, nan). Any state doing arithmetic with those would fail in its own
way (a zero-sized framebuffer, text larger than a font can rasterise, a camera
turned by infinity), so the Application passes every event through one
`EventGuard` first: numbers are clamped into range, events whose numbers are
not numbers at all are dropped, and each kind of correction is logged once.
"""

from __future__ import annotations

import dataclasses
import logging
import math
from typing import Any, cast

from guikit.input import events as ev

# The name it logged under before the move into guikit.input (hosts may filter on it).
log = logging.getLogger("guikit.event_guard")

MAX_WINDOW_SIDE = 16384
"""The largest window side a Resized may report (most GL drivers' framebuffer limit)."""

MAX_COORDINATE = 1.0e6
"""The largest mouse position or wheel step, in pixels, either sign."""

_LIMITS: dict[type, dict[str, tuple[float, float]]] = {
    ev.Resized: {"width": (1, MAX_WINDOW_SIDE), "height": (1, MAX_WINDOW_SIDE)},
    ev.MouseMoved: {"x": (-MAX_COORDINATE, MAX_COORDINATE), "y": (-MAX_COORDINATE, MAX_COORDINATE)},
    ev.MouseButtonPressed: {"x": (-MAX_COORDINATE, MAX_COORDINATE),
                            "y": (-MAX_COORDINATE, MAX_COORDINATE)},
    ev.MouseButtonReleased: {"x": (-MAX_COORDINATE, MAX_COORDINATE),
                             "y": (-MAX_COORDINATE, MAX_COORDINATE)},
    ev.MouseWheel: {"dx": (-MAX_COORDINATE, MAX_COORDINATE),
                    "dy": (-MAX_COORDINATE, MAX_COORDINATE)},
    ev.ControllerAxisMoved: {"value": (-1.0, 1.0)},
}
"""For each event type, its numeric fields and their allowed range."""

_WHOLE = (ev.Resized,)
"""Event types whose numeric fields are whole numbers of pixels."""


def _is_number(value: object) -> bool:
    return isinstance(value, int | float) and not isinstance(value, bool)


class EventGuard:
    """Clamps or drops events with out-of-range or non-finite numbers, logging each kind once."""

    def __init__(self) -> None:
        self._logged: set[tuple[str, str]] = set()

    def check(self, event: ev.Event) -> ev.Event | None:
        """The event to deliver: `event` itself, a clamped copy, or None to drop it."""
        limits = _LIMITS.get(type(event))
        if limits is None:
            return event
        changes: dict[str, float] = {}
        for name, (low, high) in limits.items():
            value = getattr(event, name)
            if not _is_number(value) or not math.isfinite(value):
                self._log_once(event, "dropped", f"{name}={value!r} is not a finite number")
                return None
            fixed = min(max(value, low), high)
            if type(event) in _WHOLE:
                fixed = round(fixed)
            if fixed != value or type(fixed) is not type(value):
                changes[name] = fixed
        if not changes:
            return event
        described = ", ".join(f"{name}={getattr(event, name)!r}" for name in changes)
        self._log_once(event, "clamped", f"{described} out of range")
        # `event` is one dataclass of the union, the fields its own: mypy checks the keyword
        # arguments against every member of the union at once, so it goes as Any.
        fixed_event: ev.Event = dataclasses.replace(cast(Any, event), **changes)
        return fixed_event

    def _log_once(self, event: ev.Event, action: str, reason: str) -> None:
        key = (type(event).__name__, action)
        if key in self._logged:
            return
        self._logged.add(key)
        log.warning("%s %s: %s (logged once)", action, event, reason)


__all__ = ["MAX_COORDINATE", "MAX_WINDOW_SIDE", "EventGuard"]
