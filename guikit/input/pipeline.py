"""`InputPipeline`: what every event goes through before a GUI or a state sees it.

One pipeline, used by the Application and by every overlay (pygame and pysdl2), so an
embedded GUI gets exactly what an Application's states get:

1. the event guard (`guikit.input.event_guard`): numbers out of range are clamped and
   events whose numbers are not numbers at all are dropped, each kind logged once;
2. the repeat timer (`guikit.input.repeat`): held controller buttons repeat, and the
   left stick presses and releases the D-pad.

    pipeline = InputPipeline()
    for event in pipeline.feed(translated):    # zero, one or more events
        gui.handle_event(event)
    for event in pipeline.update(dt):          # once a frame: the repeats due
        gui.handle_event(event)
"""

from __future__ import annotations

from collections.abc import Iterable

from guikit.input import events as ev
from guikit.input.event_guard import EventGuard
from guikit.input.repeat import RepeatTimer


class InputPipeline:
    """The event guard, then the repeat timer.

    Args:
        guard: the guard to use (a new EventGuard by default).
        repeat: the repeat timer to use (a new RepeatTimer by default).

    Attributes:
        guard: clamps or drops events with impossible numbers.
        repeat: repeats held controller buttons; set its `delay`, `interval` and
            `dead_zone` to taste.
    """

    def __init__(self, *, guard: EventGuard | None = None,
                 repeat: RepeatTimer | None = None) -> None:
        self.guard = guard if guard is not None else EventGuard()
        self.repeat = repeat if repeat is not None else RepeatTimer()

    def feed(self, event: ev.Event) -> list[ev.Event]:
        """The events to deliver for one incoming event: none (dropped), the event (or its
        clamped copy), and any D-pad presses or releases the stick made."""
        checked = self.guard.check(event)
        return [] if checked is None else self.repeat.feed(checked)

    def feed_all(self, events: Iterable[ev.Event]) -> list[ev.Event]:
        """`feed` for each event, in order."""
        out: list[ev.Event] = []
        for event in events:
            out.extend(self.feed(event))
        return out

    def update(self, dt: float) -> list[ev.Event]:
        """Advance the repeat clock by `dt` seconds: the repeats that are due."""
        return self.repeat.update(dt)


__all__ = ["InputPipeline"]
