"""Motion: tweens on any property, chained into sequences, parallels and loops.

    from guikit import anim

    anim.tween(button, "opacity", 0.0, 0.25, ease="in_quad")
    anim.sequence(
        anim.tween(panel, "offset", (0, 0), 0.3, ease="out_back"),
        anim.wait(1.0),
        anim.call(panel_shown),
    )

`tween(target, name, to, duration)` moves ``target.<name>`` (an Observable
widget property or a plain attribute holding a number, a tuple of numbers or a
Color) from its value when the tween starts to `to`. `sequence`, `parallel`,
`wait`, `call` and `loop` build the rest; each returns a `Tween` (`cancel()`,
`finish()`, `done`). Easings are Penner's set under Godot's names
(`guikit.anim.easing`). Time comes from an `Animator`: the Root of the target's
tree, else `default_animator` (see `guikit.anim.animator`).

Set ``guikit.anim.reduce_motion = True`` (a player's "reduce motion" setting)
and every tween jumps to its end at its next update: the values still arrive
and the callbacks still run, nothing moves in between.

See docs/motion.md.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from guikit.anim.animator import Animator, animator_for, default_animator, is_animating
from guikit.anim.easing import EASINGS, FAMILIES, KINDS, Easing, ease
from guikit.anim.tween import Call, Loop, Parallel, PropertyTween, Sequence, Tween, Wait

reduce_motion: bool = False
"""When True, every tween jumps to its end (an accessibility setting; see the module doc)."""

Callback = Callable[[], object]


def tween(target: Any, name: str, to: Any, duration: float, *, ease: str | Easing = "out_cubic",
          delay: float = 0.0, start: Any = None, on_done: Callback | None = None,
          animator: Animator | None = None) -> PropertyTween:
    """Move ``target.<name>`` to `to` over `duration` seconds.

    The start value is read when the tween starts moving (after `delay`, and in a
    sequence when its turn comes), so chained tweens of one property follow on.

    Args:
        target: the object (a widget or any object); held weakly.
        name: the property or attribute; it holds a number, a tuple of numbers or a
            Color (an int stays an int, rounded).
        to: the end value, of the same kind (and length).
        duration: seconds, finite and >= 0 (0 sets the end value on the next update).
        ease: an easing name (`guikit.anim.EASINGS`) or a function of t in [0, 1].
        delay: seconds to wait before moving.
        start: the value to start from (None: the property's value when it starts); the
            property jumps to it when the tween starts moving.
        on_done: called when the tween completes (not when cancelled).
        animator: the clock; None picks it from the target (`animator_for`).

    Raises:
        TypeError: when the property does not hold a number, tuple or Color, or `to`
            is not the same kind of value (the message names the property).
        ValueError: for a negative, NaN or infinite duration or delay, a non-finite
            `to`, or an unknown easing name.
        AttributeError: when the target has no such property.
    """
    step = PropertyTween(target, name, to, duration, ease=ease, delay=delay, on_done=on_done,
                         start=start)
    return (animator if animator is not None else animator_for(target))._add(step)  # type: ignore[return-value]


def sequence(*steps: Tween, on_done: Callback | None = None,
             animator: Animator | None = None) -> Sequence:
    """Run `steps` one after the other; the time one leaves over goes to the next.

    Raises:
        TypeError: when a step is not a Tween.
        ValueError: when a step has started or already belongs to another one.
    """
    clock = animator if animator is not None else _clock_of(steps)
    return clock._add(Sequence(steps, on_done))  # type: ignore[return-value]


def parallel(*steps: Tween, on_done: Callback | None = None,
             animator: Animator | None = None) -> Parallel:
    """Run `steps` at the same time; the parallel ends with the longest.

    Raises:
        TypeError: when a step is not a Tween.
        ValueError: when a step has started or already belongs to another one.
    """
    clock = animator if animator is not None else _clock_of(steps)
    return clock._add(Parallel(steps, on_done))  # type: ignore[return-value]


def wait(seconds: float, *, on_done: Callback | None = None,
         animator: Animator | None = None) -> Wait:
    """A pause of `seconds` (in a sequence: the time between two steps).

    Raises:
        ValueError: for a negative, NaN or infinite number of seconds.
    """
    return (animator if animator is not None else default_animator)._add(Wait(seconds, on_done))  # type: ignore[return-value]


def call(function: Callback, *, animator: Animator | None = None) -> Call:
    """Call `function()` when the step's turn comes; it takes no time.

    Raises:
        TypeError: when function is not callable.
    """
    return (animator if animator is not None else default_animator)._add(Call(function))  # type: ignore[return-value]


def loop(step: Tween, times: int | None = None, *, on_done: Callback | None = None,
         animator: Animator | None = None) -> Loop:
    """Run `step` `times` times (None: until cancelled).

    Each run of a property tween starts from the value it started from the first
    time, so ``loop(tween(x, "a", 1, 0.5))`` rises from the same start every run.

    Raises:
        ValueError: when times is not a whole number >= 1 or None, when an endless
            loop's step takes no time, or when the step has started or belongs to
            another one.
    """
    clock = animator if animator is not None else _clock_of((step,))
    return clock._add(Loop(step, times, on_done))  # type: ignore[return-value]


def _clock_of(steps: tuple[Tween, ...]) -> Animator:
    """The animator of the first step that moves a property (else the first step's)."""
    for step in steps:
        found = _property_clock(step)
        if found is not None:
            return found
    for step in steps:
        if isinstance(step, Tween) and step.animator is not None:
            return step.animator
    return default_animator


def _property_clock(step: object) -> Animator | None:
    if isinstance(step, PropertyTween):
        return step.animator
    if isinstance(step, Sequence | Parallel | Loop) and any(
            _property_clock(inner) is not None for inner in step.steps):
        return step.animator
    return None


__all__ = ["EASINGS", "FAMILIES", "KINDS", "Animator", "Call", "Easing", "Loop", "Parallel",
           "PropertyTween", "Sequence", "Tween", "Wait", "animator_for", "call",
           "default_animator", "ease", "is_animating", "loop", "parallel", "reduce_motion",
           "sequence", "tween", "wait"]
