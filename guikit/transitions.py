"""State transitions: how the StateStack draws two pictures while one becomes the other.

A transition runs between what the stack showed before a batch of changes (a
push, a pop, a clear and push) and what it shows after. The states that stay
visible throughout are drawn as they are; the others move:

- a **forward** change (the new top state is one the change brought) draws the
  states it hides or removes underneath, then the new ones on top, coming in;
- a **backward** change (a pop: the new top was already there) draws the
  states it uncovers, then the ones leaving on top, going out.

The kinds:

| kind | coming in (forward, on top) | going out (backward, on top) | underneath |
|---|---|---|---|
| "fade" | opacity 0 -> 1 | opacity 1 -> 0 | still |
| "slide_left" | from one window width to the right | to one width to the left | the same way |
| "slide_right" | from one width to the left | to one width to the right | the same way |
| "slide_up" | from one window height below | to one height above | the same way |
| "none" | no transition: the change shows at once | | |

So with "slide_left" everything on screen travels left, whether a screen is
pushed or popped, and a translucent screen (a pause panel) slides over the
game beneath it, which stays put.

A state that draws with GL itself (a 3D view: `State.draws_directly`) cannot
be faded or moved: it is always drawn still, and when it is the one coming in
(or going out) on top, the layers swap: it is drawn underneath and the other
screen goes out (or comes in) over it, which looks the same for two opaque
screens. A state is drawn moved or faded through the
renderer's `effect(opacity=, offset=)` (both guikit renderers have it); a
renderer without one draws it in place.
"""

from __future__ import annotations

import math
from contextlib import nullcontext
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from guikit.states import State

TRANSITIONS = ("none", "fade", "slide_left", "slide_right", "slide_up")
"""The transition kinds a push, pop or clear takes."""

DEFAULT_DURATION = 0.25
"""Seconds a transition takes unless told otherwise."""

EASES = {"fade": "in_out_quad", "slide_left": "out_cubic", "slide_right": "out_cubic",
         "slide_up": "out_cubic"}
"""The easing of each kind's progress: fades even, slides fast then settling."""

_DIRECTIONS = {"slide_left": (-1.0, 0.0), "slide_right": (1.0, 0.0), "slide_up": (0.0, -1.0)}


@dataclass(frozen=True, slots=True)
class TransitionSpec:
    """What a push, pop or clear asked for: a kind and a duration in seconds."""

    kind: str = "none"
    duration: float = DEFAULT_DURATION

    @classmethod
    def checked(cls, kind: str, duration: float) -> TransitionSpec:
        """A spec from user input.

        Raises:
            ValueError: for an unknown kind (naming the known ones) or a duration that is
                negative, NaN or infinite.
        """
        if kind not in TRANSITIONS:
            raise ValueError(f"unknown transition {kind!r}; known: {', '.join(TRANSITIONS)}")
        if isinstance(duration, bool) or not isinstance(duration, int | float):
            raise ValueError(f"a transition's duration is a number of seconds, got {duration!r}")
        seconds = float(duration)
        if not (math.isfinite(seconds) and seconds >= 0.0):
            raise ValueError(f"a transition's duration must be a finite number of seconds "
                             f">= 0, got {duration!r}")
        return cls(kind, seconds)

    @property
    def is_instant(self) -> bool:
        """True when nothing is animated (kind "none" or no time)."""
        return self.kind == "none" or self.duration <= 0.0


class Transition:
    """One running transition: what was visible, what is visible, and how far along.

    Attributes:
        kind: one of TRANSITIONS (never "none").
        duration: seconds it lasts.
        progress: 0 at the start to 1 at the end, eased (a tween moves it).
        leaving: the states the change removed; they are drawn until it ends and
            destroyed then.
    """

    def __init__(self, spec: TransitionSpec, before: tuple[State, ...],
                 after: tuple[State, ...], leaving: list[State], stacked_before: set[int],
                 top_after: State | None) -> None:
        self.kind = spec.kind
        self.duration = spec.duration
        self.progress = 0.0
        self.leaving = leaving
        self._before = before
        self._after = after
        before_ids = {id(s) for s in before}
        after_ids = {id(s) for s in after}
        self._gone = tuple(s for s in before if id(s) not in after_ids)
        self._new = {id(s) for s in after if id(s) not in before_ids}
        # Forward when the top is a state this change pushed (not one it uncovered).
        self.forward = top_after is not None and id(top_after) not in stacked_before

    def __repr__(self) -> str:
        way = "forward" if self.forward else "backward"
        return f"<Transition {self.kind} {way} at {self.progress:.2f} of {self.duration:g} s>"

    def draw(self, renderer: Any) -> None:
        """Draw both pictures at the current progress."""
        p = min(1.0, max(0.0, self.progress))
        if self.forward:
            arriving = [s for s in self._after if id(s) in self._new]
            if any(s.draws_directly for s in arriving):
                # The new top draws with GL itself and cannot be moved or faded: it is
                # drawn still, underneath, and what it covers goes out over it.
                self._draw_all(self._after, renderer, None)
                self._draw_all(self._gone, renderer, self._top_out(p, renderer))
                return
            self._draw_all(self._gone, renderer, self._under_out(p, renderer))
            for state in self._after:
                moving = id(state) in self._new
                self._draw(state, renderer, self._top_in(p, renderer) if moving else None)
        else:
            if any(s.draws_directly for s in self._gone):
                self._draw_all(self._gone, renderer, None)
                for state in self._after:
                    moving = id(state) in self._new
                    self._draw(state, renderer, self._top_in(p, renderer) if moving else None)
                return
            for state in self._after:
                moving = id(state) in self._new
                self._draw(state, renderer, self._under_in(p, renderer) if moving else None)
            self._draw_all(self._gone, renderer, self._top_out(p, renderer))

    def _draw_all(self, states: tuple[State, ...] | list[State], renderer: Any,
                  look: tuple[float, tuple[float, float]] | None) -> None:
        for state in states:
            self._draw(state, renderer, None if state.draws_directly else look)

    # -- the four roles -------------------------------------------------------------------

    def _slide(self, renderer: Any, amount: float) -> tuple[float, float]:
        dx, dy = _DIRECTIONS[self.kind]
        width, height = renderer.size
        return (dx * amount * width, dy * amount * height)

    def _top_in(self, p: float, renderer: Any) -> tuple[float, tuple[float, float]]:
        if self.kind == "fade":
            return p, (0.0, 0.0)
        return 1.0, self._slide(renderer, p - 1.0)

    def _top_out(self, p: float, renderer: Any) -> tuple[float, tuple[float, float]]:
        if self.kind == "fade":
            return 1.0 - p, (0.0, 0.0)
        return 1.0, self._slide(renderer, p)

    def _under_out(self, p: float, renderer: Any) -> tuple[float, tuple[float, float]] | None:
        return None if self.kind == "fade" else (1.0, self._slide(renderer, p))

    def _under_in(self, p: float, renderer: Any) -> tuple[float, tuple[float, float]] | None:
        return None if self.kind == "fade" else (1.0, self._slide(renderer, p - 1.0))

    @staticmethod
    def _draw(state: State, renderer: Any,
              look: tuple[float, tuple[float, float]] | None) -> None:
        if look is None or state.draws_directly:
            state.draw(renderer)
            return
        opacity, offset = look
        if opacity <= 0.0:
            return
        with _effect(renderer, opacity, offset):
            state.draw(renderer)


def _effect(renderer: Any, opacity: float, offset: tuple[float, float]) -> Any:
    effect = getattr(renderer, "effect", None)
    if effect is None:
        return nullcontext()
    return effect(opacity=opacity, offset=offset)


__all__ = ["DEFAULT_DURATION", "EASES", "TRANSITIONS", "Transition", "TransitionSpec"]
