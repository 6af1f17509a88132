"""guikit's own repeat for held controller buttons, and the left stick as a D-pad.

SDL repeats held *keys* itself (KeyPressed with ``repeat=True``), but not
controller buttons, and a stick is an axis, not a button. `RepeatTimer` sits
between a backend and the GUI: every event goes through `feed`, which passes it
on and turns the left stick's direction into D-pad presses and releases (with a
dead zone, and hysteresis so a stick resting on the edge does not chatter);
once a frame `update(dt)` gives the repeats that are due, as
``ControllerButtonPressed(repeat=True)``. Widgets only ever see presses and
releases, whichever the source; those the stick made carry ``from_stick=True``,
so a game that reads the stick as an axis can leave them to the menus. The
Application and both overlays drive one.

The defaults follow pygame-menu and Godot: the first repeat after 0.35 s, then
one every 0.08 s.
"""

from __future__ import annotations

from collections.abc import Collection, Iterable
from dataclasses import dataclass

from guikit.input import events as ev

REPEAT_DELAY = 0.35
"""Seconds a button is held before its first repeat."""

REPEAT_INTERVAL = 0.08
"""Seconds between the repeats after the first."""

DEAD_ZONE = 0.5
"""How far (0..1) the stick must lean before it counts as a D-pad direction."""

_EPSILON = 1e-6  # seconds: 21 frames of 1/60 s make 0.35 s, give or take float rounding

_Held = tuple[int, ev.ControllerButton]  # (controller, button)

_UP, _DOWN = ev.ControllerButton.DPAD_UP, ev.ControllerButton.DPAD_DOWN
_LEFT, _RIGHT = ev.ControllerButton.DPAD_LEFT, ev.ControllerButton.DPAD_RIGHT


@dataclass
class _Stick:
    x: float = 0.0
    y: float = 0.0
    direction: ev.ControllerButton | None = None


def stick_direction(x: float, y: float, current: ev.ControllerButton | None,
                    press_zone: float, release_zone: float) -> ev.ControllerButton | None:
    """The D-pad direction a stick at (x, y) means (y down positive, as SDL gives it).

    The dominant axis wins, so a slightly diagonal push moves one way only. The
    `current` direction is kept while the stick still leans that way past
    `release_zone` and no other way more, so the stick must clearly let go.

    Args:
        x, y: the stick's position, each in -1..1.
        current: the direction held now, or None.
        press_zone: the lean that starts a direction.
        release_zone: the lean below which the current direction ends.
    """
    if current is not None:
        vertical = current in (_UP, _DOWN)
        along = y if vertical else x
        if current in (_UP, _LEFT):
            along = -along
        across = abs(x) if vertical else abs(y)
        if along >= release_zone and along >= across:
            return current
    if max(abs(x), abs(y)) < press_zone:
        return None
    if abs(y) >= abs(x):
        return _DOWN if y > 0 else _UP
    return _RIGHT if x > 0 else _LEFT


class RepeatTimer:
    """Repeats held controller buttons and turns the left stick into D-pad presses.

    Args:
        delay: seconds before the first repeat of a held button.
        interval: seconds between later repeats.
        dead_zone: the stick lean (0..1) that presses a D-pad direction.
        release_zone: the lean below which it is released (default: 0.75 x dead_zone).
        buttons: the buttons that repeat (all when None); give e.g. the D-pad
            alone to repeat navigation only.
        stick: turn the left stick into D-pad presses.

    Raises:
        ValueError: for a negative or non-finite time, or zones outside 0..1.
    """

    def __init__(self, delay: float = REPEAT_DELAY, interval: float = REPEAT_INTERVAL, *,
                 dead_zone: float = DEAD_ZONE, release_zone: float | None = None,
                 buttons: Collection[ev.ControllerButton] | None = None,
                 stick: bool = True) -> None:
        self.delay = delay
        self.interval = interval
        self.dead_zone = dead_zone
        self.release_zone = dead_zone * 0.75 if release_zone is None else release_zone
        self.buttons = None if buttons is None else frozenset(buttons)
        self.stick = stick
        self._due: dict[_Held, float] = {}  # held button -> seconds to its next repeat
        self._pressed: set[_Held] = set()  # held on the controller itself
        self._sticks: dict[int, _Stick] = {}

    @property
    def delay(self) -> float:
        """Seconds before the first repeat."""
        return self._delay

    @delay.setter
    def delay(self, seconds: float) -> None:
        self._delay = _seconds(seconds, "delay")

    @property
    def interval(self) -> float:
        """Seconds between the repeats after the first."""
        return self._interval

    @interval.setter
    def interval(self, seconds: float) -> None:
        self._interval = _seconds(seconds, "interval", positive=True)

    @property
    def dead_zone(self) -> float:
        """The stick lean that presses a direction."""
        return self._dead_zone

    @dead_zone.setter
    def dead_zone(self, value: float) -> None:
        self._dead_zone = _zone(value, "dead_zone")

    @property
    def release_zone(self) -> float:
        """The stick lean below which a direction is released."""
        return self._release_zone

    @release_zone.setter
    def release_zone(self, value: float) -> None:
        self._release_zone = _zone(value, "release_zone")

    @property
    def held(self) -> frozenset[tuple[int, ev.ControllerButton]]:
        """(controller, button) pairs held now, from the buttons or the stick."""
        return frozenset(self._due)

    # -- events in --------------------------------------------------------------------------

    def feed(self, event: ev.Event) -> list[ev.Event]:
        """What the GUI should get for `event`: itself, plus presses and releases it implies.

        A D-pad press that the stick already holds (or the reverse) is not sent
        twice, and its release waits until neither holds it.
        """
        if isinstance(event, ev.ControllerButtonPressed) and not event.repeat:
            held = (event.controller, ev.ControllerButton(event.button))
            self._pressed.add(held)
            return [event] if self._start(held) else []
        if isinstance(event, ev.ControllerButtonReleased):
            held = (event.controller, ev.ControllerButton(event.button))
            self._pressed.discard(held)
            return [event] if self._stop(held) else []
        if isinstance(event, ev.ControllerAxisMoved) and self.stick:
            return [event, *self._move_stick(event)]
        if isinstance(event, ev.ControllerRemoved):
            return [*self._let_go(event.controller), event]
        return [event]

    def feed_all(self, events: Iterable[ev.Event]) -> list[ev.Event]:
        """`feed` for many events, in order."""
        return [out for event in events for out in self.feed(event)]

    def update(self, dt: float) -> list[ev.Event]:
        """Advance the clock by `dt` seconds; the repeat presses now due.

        A held button repeats at most once per call, so a stalled frame brings
        one repeat, not a burst that would race through a menu.
        """
        if not dt > 0.0:  # also refuses nan
            return []
        out: list[ev.Event] = []
        for held, left in list(self._due.items()):
            left -= dt
            if left <= _EPSILON:
                out.append(ev.ControllerButtonPressed(held[1], held[0], repeat=True,
                                                      from_stick=held not in self._pressed))
                left = max(left + self._interval, 0.0) or self._interval
            self._due[held] = left
        return out

    def clear(self) -> None:
        """Forget every held button and stick (e.g. when the window loses focus)."""
        self._due.clear()
        self._pressed.clear()
        self._sticks.clear()

    # -- plumbing ---------------------------------------------------------------------------

    def _repeats(self, button: ev.ControllerButton) -> bool:
        return self.buttons is None or button in self.buttons

    def _start(self, held: _Held) -> bool:
        """Start holding; False when it was held already (by the other source)."""
        if held in self._due or held in self._stick_held():
            return False
        self._due[held] = self._delay if self._repeats(held[1]) else float("inf")
        return True

    def _stop(self, held: _Held) -> bool:
        """Stop holding unless the other source still holds it; True when it stopped."""
        if held in self._pressed or held in self._stick_held():
            return False
        return self._due.pop(held, None) is not None

    def _stick_held(self) -> set[_Held]:
        return {(c, s.direction) for c, s in self._sticks.items() if s.direction is not None}

    def _move_stick(self, event: ev.ControllerAxisMoved) -> list[ev.Event]:
        if event.axis not in (ev.ControllerAxis.LEFT_X, ev.ControllerAxis.LEFT_Y):
            return []
        stick = self._sticks.setdefault(event.controller, _Stick())
        value = float(event.value)
        if value != value:  # nan: a broken driver; keep the last good position
            return []
        if event.axis == ev.ControllerAxis.LEFT_X:
            stick.x = value
        else:
            stick.y = value
        new = stick_direction(stick.x, stick.y, stick.direction, self._dead_zone,
                              self._release_zone)
        old, stick.direction = stick.direction, new
        if new == old:
            return []
        out: list[ev.Event] = []
        if old is not None and self._stop((event.controller, old)):
            out.append(ev.ControllerButtonReleased(old, event.controller, from_stick=True))
        if new is not None:
            stick.direction = None  # so _start does not see the stick holding it already
            started = self._start((event.controller, new))
            stick.direction = new
            if started:
                out.append(ev.ControllerButtonPressed(new, event.controller, from_stick=True))
        return out

    def _let_go(self, controller: int) -> list[ev.Event]:
        """Releases for everything an unplugged controller held."""
        self._sticks.pop(controller, None)
        self._pressed = {held for held in self._pressed if held[0] != controller}
        gone = [held for held in self._due if held[0] == controller]
        for held in gone:
            del self._due[held]
        return [ev.ControllerButtonReleased(button, controller) for _, button in gone]


def _seconds(value: float, what: str, positive: bool = False) -> float:
    seconds = float(value)
    if not (seconds > 0.0 if positive else seconds >= 0.0) or seconds == float("inf"):
        bound = "positive" if positive else "zero or more"
        raise ValueError(f"{what} must be a finite number of seconds, {bound}; got {value!r}")
    return seconds


def _zone(value: float, what: str) -> float:
    zone = float(value)
    if not 0.0 <= zone <= 1.0:
        raise ValueError(f"{what} must be in 0..1, got {value!r}")
    return zone


__all__ = ["DEAD_ZONE", "REPEAT_DELAY", "REPEAT_INTERVAL", "RepeatTimer", "stick_direction"]
