"""Tweens: a property moved over time, and the steps that chain them.

Every step is a `Tween`: a property tween (`tween`), a pause (`wait`), a
callback (`call`), and the three that hold other steps (`sequence`,
`parallel`, `loop`). A step made by one of these functions runs at once on its
`Animator` (from its next `update`); handing it to `sequence`, `parallel` or
`loop` before any time has passed makes it part of that step instead.

Time: an Animator's `update(dt)` gives each running tween `dt` seconds. A step
that ends part-way through those seconds hands what is left to the next step in
the same update, so a sequence of a 0.1 s and a 0.2 s tween ends in exactly the
update a single 0.3 s tween would, and under a fixed dt every run is the same.
A step counts as ended when less than a nanosecond of it is left, so that
summing a fixed dt (1/60 is not exact in binary) ends it on the update its
duration names rather than one later.

Targets are held weakly: a tween whose target is freed, or whose target (a
widget) leaves the tree it was in, ends at its next update, cancelled, together
with the sequence, parallel or loop it belongs to (the rest of the steps were
about that widget).

Two tweens writing the same property of the same object do not fight: the one
that starts writing later wins, and the earlier one goes on timing (so the
sequence around it keeps its schedule) without writing.
"""

from __future__ import annotations

import math
import sys
import weakref
from collections.abc import Callable
from typing import TYPE_CHECKING, Any

from guikit.anim.easing import EASINGS, Easing
from guikit.anim.easing import ease as easing_for
from guikit.anim.values import Lerp, Write, as_end_value, lerper, writer

if TYPE_CHECKING:
    from guikit.anim.animator import Animator
    from guikit.gui.component import Component

_EPSILON = 1e-9
"""Seconds of a step left that still count as none (see the module docstring)."""

RUNNING = -1.0
CANCELLED = -2.0
# What `_step` returns instead of the leftover seconds while a step runs on, and when
# its target is gone; a finished step returns its leftover (>= 0).

_RUN, _DONE, _CANCELLED = 0, 1, 2

_writers: dict[tuple[int, str], PropertyTween] = {}
# (id(target), property name) -> the property tween writing it now.


def reduced_motion() -> bool:
    """Whether `guikit.anim.reduce_motion` is set (every tween then jumps to its end)."""
    package = sys.modules.get("guikit.anim")
    return bool(getattr(package, "reduce_motion", False))


def checked_seconds(value: float, what: str) -> float:
    """`value` as seconds: a finite number >= 0.

    Raises:
        ValueError: when it is negative, NaN or infinite.
        TypeError: when it is not a number.
    """
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise TypeError(f"{what} must be a number of seconds, got {value!r}")
    seconds = float(value)
    if not (math.isfinite(seconds) and seconds >= 0.0):
        raise ValueError(f"{what} must be a finite number of seconds >= 0, got {value!r}")
    return seconds


def _checked_callback(callback: Callable[[], object] | None, what: str
                      ) -> Callable[[], object] | None:
    if callback is not None and not callable(callback):
        raise TypeError(f"{what} must be callable or None, got {callback!r}")
    return callback


class Tween:
    """One step of an animation, running on an `Animator`.

    A step inside a sequence, parallel or loop is part of that tween: its
    `cancel()` and `finish()` act on the whole (the outermost one).

    Attributes:
        on_done: called with no arguments when the step completes (at its end, or by
            `finish()`); not when it is cancelled.
    """

    __slots__ = ("__weakref__", "_animator", "_elapsed", "_parent", "_paused", "_state",
                 "on_done")

    def __init__(self, on_done: Callable[[], object] | None) -> None:
        self._animator: weakref.ref[Animator] | None = None
        self._parent: Tween | None = None
        self._paused = False
        self._state = _RUN
        self._elapsed = 0.0
        self.on_done = _checked_callback(on_done, "on_done")

    # -- what users ask -------------------------------------------------------------------

    @property
    def duration(self) -> float:
        """How long the step runs, in seconds (delays included; inf for an endless loop)."""
        raise NotImplementedError

    @property
    def elapsed(self) -> float:
        """Seconds of the step run so far."""
        return self._elapsed

    @property
    def done(self) -> bool:
        """True once the step runs no more: completed, finished or cancelled."""
        return self._state != _RUN

    @property
    def cancelled(self) -> bool:
        """True when it was cancelled (by `cancel()`, or because its target went away)."""
        return self._state == _CANCELLED

    @property
    def animator(self) -> Animator | None:
        """The clock this step runs on (the outermost step's), or None once that is gone."""
        top = self._outermost()
        return None if top._animator is None else top._animator()

    @property
    def paused(self) -> bool:
        """True while the (outermost) tween is paused: its updates pass it by."""
        return self._outermost()._paused

    def pause(self) -> None:
        """Hold the tween where it is until `resume()` (a step inside pauses the whole)."""
        self._outermost()._paused = True

    def resume(self) -> None:
        """Let a paused tween run on from where it was."""
        self._outermost()._paused = False

    def cancel(self) -> None:
        """Stop now, leaving every property where it is; `on_done` is not called.

        Safe to call twice, or after the tween ended.
        """
        top = self._outermost()
        if top._state == _RUN:
            top._cancel_tree()

    def finish(self) -> None:
        """Jump to the end now: every property takes its end value, the callbacks still
        due run in order, and `on_done` is called. An endless loop ends after the
        iteration it is in. Nothing happens when the tween already ended."""
        top = self._outermost()
        if top._state == _RUN:
            top._jump()

    # -- the stepping protocol (for the steps in this module) -----------------------------

    def _outermost(self) -> Tween:
        node = self
        while node._parent is not None:
            node = node._parent
        return node

    def _step(self, dt: float) -> float:
        """Run for `dt` seconds: the leftover seconds when the step ended, else RUNNING
        (or CANCELLED when its target is gone)."""
        raise NotImplementedError

    def _jump(self) -> None:
        """Go to the end at once (`finish`, reduced motion)."""
        raise NotImplementedError

    def _running_leaf(self) -> Tween | None:
        """The innermost step running now, when stepping it alone does what stepping
        this one would while that step runs on: true through sequences and loops, which
        only hand their time to their running step. None where a step must be stepped
        as a whole (a parallel steps several)."""
        return None

    def _after_step(self, left: float) -> float:
        """For a step holding others: its running step just ended, `left` seconds over
        (>= 0); go on exactly as `_step` goes on after that, and return what `_step`
        would return. The Animator steps a running leaf directly and calls this up its
        parents when the leaf ends."""
        raise NotImplementedError

    def _rewind(self) -> None:
        """Make the step ready to run again (a loop's next iteration)."""
        self._state = _RUN
        self._elapsed = 0.0

    def _complete(self) -> None:
        self._state = _DONE
        callback = self.on_done
        if callback is not None:
            callback()

    def _cancel_tree(self) -> None:
        self._state = _CANCELLED

    def _adopt(self, parent: Tween) -> None:
        if self._parent is not None:
            raise ValueError(f"{self!r} is already part of {self._parent!r}")
        if self._state != _RUN or self._elapsed > 0.0 or self._begun():
            raise ValueError(f"{self!r} has already started: steps go into a sequence, "
                             "parallel or loop before any time passes")
        animator = None if self._animator is None else self._animator()
        if animator is not None:
            animator._forget(self)
        self._animator = None
        self._parent = parent

    def _begun(self) -> bool:
        return False


class PropertyTween(Tween):
    """Moves `target.name` from its value when the step starts to `to` (see `tween`)."""

    __slots__ = ("_claimed", "_delay", "_duration", "_ease", "_generation", "_key", "_lerp",
                 "_muted", "_name", "_start", "_started", "_target", "_to", "_tree", "_write")

    def __init__(self, target: Any, name: str, to: Any, duration: float, *,
                 ease: str | Easing, delay: float,
                 on_done: Callable[[], object] | None, start: Any = None) -> None:
        super().__init__(on_done)
        if not isinstance(name, str) or not name:
            raise TypeError(f"the property to tween is named by a string, got {name!r}")
        where = f"{type(target).__name__}.{name}"
        try:
            current = getattr(target, name)
        except AttributeError:
            raise AttributeError(f"cannot tween {where}: there is no such property") from None
        self._lerp: Lerp = lerper(current, to, where)
        self._to = as_end_value(current, to)
        self._duration = checked_seconds(duration, f"the duration of the tween of {where}")
        self._delay = checked_seconds(delay, f"the delay of the tween of {where}")
        self._ease = easing_for(ease)
        self._name = name
        self._target = _weak(target)
        self._key = (id(target), name)
        self._start: Any = None
        if start is not None:
            lerper(start, self._to, f"the start value of the tween of {where}")
            lerper(current, as_end_value(current, start), where)
            self._start = as_end_value(current, start)
        self._claimed = False
        self._started = False
        self._muted = False
        # Made when the tween starts writing (its start value known); see `_claim`.
        self._write: Write = _unstarted
        # The tree the target (a widget) was last seen in; leaving it ends the tween.
        # While that tree's top keeps the generation it had then, nothing joined or left
        # it, and the check needs no walk up (see Component._tree_generation).
        self._tree: Callable[[], Any] | None = _NO_TREE_CHECK
        self._generation = 0
        if _is_component(target):
            tree = _tree_of(target)
            if tree is not None:
                self._tree = weakref.ref(tree)
                self._generation = tree._tree_generation
            else:
                self._tree = None

    def __repr__(self) -> str:
        target = self._target()
        owner = "a freed object" if target is None else type(target).__name__
        return (f"<tween of {owner}.{self._name} to {self._to!r} over "
                f"{self._duration:g} s>")

    @property
    def duration(self) -> float:
        """The delay plus the time the value moves."""
        return self._delay + self._duration

    @property
    def target(self) -> Any:
        """The object whose property moves, or None once it was freed."""
        return self._target()

    @property
    def name(self) -> str:
        """The property moved."""
        return self._name

    @property
    def end_value(self) -> Any:
        """The value the property has at the end."""
        return self._to

    def _begun(self) -> bool:
        return self._started

    def _running_leaf(self) -> Tween | None:
        return self

    def _live_target(self) -> Any:
        """The target, or None when it was freed or left its tree."""
        target = self._target()
        if target is None or self._tree is _NO_TREE_CHECK or self._in_tree(target):
            return target
        return None

    def _in_tree(self, target: Any) -> bool:
        """Whether the target (a widget) is still in the tree it was last seen in."""
        tree = self._tree
        seen = None if tree is None else tree()
        if seen is not None and seen._tree_generation == self._generation:
            return True  # nothing joined or left that tree since it was last looked at
        now = _tree_of(target)
        if seen is None:
            if now is not None:  # packed since: from now on it must stay in that tree
                self._tree = weakref.ref(now)
                self._generation = now._tree_generation
            return True
        if now is not seen:
            return False
        self._generation = now._tree_generation
        return True

    def _claim(self, target: Any) -> None:
        """Start writing: capture the start value (once), and mute an older writer."""
        if self._start is None:
            current = getattr(target, self._name)
            self._lerp = lerper(current, self._to, f"{type(target).__name__}.{self._name}")
            self._start = current
        if self._write is _unstarted:
            self._write = writer(self._name, self._start, self._to, self._lerp,
                                 self._trusted_store(target))
        previous = _writers.get(self._key)
        if previous is not None and previous is not self:
            previous._muted = True
        _writers[self._key] = self
        self._muted = False
        self._claimed = True
        self._started = True

    def _trusted_store(self, target: Any) -> Callable[[Any, Any], None] | None:
        """The widget's trusted setter for this property, when the values mixed are sure
        to be plain floats (a named easing's amounts); else None (setattr)."""
        if self._ease not in _NAMED_EASINGS or not _is_component(target):
            return None
        store: Callable[[Any, Any], None] | None = type(target)._mixed_setter(self._name)
        return store

    def _release(self) -> None:
        self._claimed = False
        if _writers.get(self._key) is self:
            del _writers[self._key]

    def _step(self, dt: float) -> float:
        target = self._target()
        if target is None:
            return CANCELLED
        tree = self._tree
        if tree is not _NO_TREE_CHECK:
            # `_in_tree`'s first test, inline: it answers every step of an unchanged tree.
            seen = None if tree is None else tree()
            if (seen is None or seen._tree_generation != self._generation) \
                    and not self._in_tree(target):
                return CANCELLED
        time = self._elapsed + dt
        delay = self._delay
        if time < delay - _EPSILON:
            self._elapsed = time
            return RUNNING
        if not self._claimed:
            self._claim(target)
        moved = time - delay
        duration = self._duration
        if moved >= duration - _EPSILON:
            self._elapsed = delay + duration
            self._end(target)
            return max(0.0, moved - duration)
        self._elapsed = time
        if not self._muted:
            self._write(target, self._ease(moved / duration))
        return RUNNING

    def _end(self, target: Any) -> None:
        if not self._muted:
            setattr(target, self._name, self._to)
        self._release()
        self._complete()

    def _jump(self) -> None:
        if self._state != _RUN:
            return
        target = self._live_target()
        if target is None:
            self._cancel_tree()
            return
        if not self._muted:
            self._claim(target)
        self._elapsed = self.duration
        self._end(target)

    def _rewind(self) -> None:
        super()._rewind()
        self._release()

    def _cancel_tree(self) -> None:
        super()._cancel_tree()
        self._release()


class Wait(Tween):
    """A pause of `seconds` (see `wait`)."""

    __slots__ = ("_seconds",)

    def __init__(self, seconds: float, on_done: Callable[[], object] | None) -> None:
        super().__init__(on_done)
        self._seconds = checked_seconds(seconds, "a wait")

    def __repr__(self) -> str:
        return f"<wait of {self._seconds:g} s>"

    @property
    def duration(self) -> float:
        """The seconds waited."""
        return self._seconds

    def _running_leaf(self) -> Tween | None:
        return self

    def _step(self, dt: float) -> float:
        time = self._elapsed + dt
        if time >= self._seconds - _EPSILON:
            self._elapsed = self._seconds
            self._complete()
            return max(0.0, time - self._seconds)
        self._elapsed = time
        return RUNNING

    def _jump(self) -> None:
        if self._state == _RUN:
            self._elapsed = self._seconds
            self._complete()


class Call(Tween):
    """Calls a function and ends, taking no time (see `call`)."""

    __slots__ = ("_function",)

    def __init__(self, function: Callable[[], object]) -> None:
        super().__init__(None)
        if not callable(function):
            raise TypeError(f"call() needs a callable, got {function!r}")
        self._function = function

    def __repr__(self) -> str:
        return f"<call of {self._function!r}>"

    @property
    def duration(self) -> float:
        """No time at all."""
        return 0.0

    def _step(self, dt: float) -> float:
        self._jump()
        return dt

    def _jump(self) -> None:
        if self._state == _RUN:
            self._complete()  # first: a function that raises is not called again
            self._function()


class _Group(Tween):
    """A step made of steps."""

    __slots__ = ("_steps",)

    def __init__(self, steps: tuple[Tween, ...], on_done: Callable[[], object] | None,
                 what: str) -> None:
        super().__init__(on_done)
        for step in steps:
            if not isinstance(step, Tween):
                raise TypeError(f"{what}() takes tweens (made by tween, wait, call, sequence, "
                                f"parallel or loop), got {step!r}")
        if len({id(step) for step in steps}) != len(steps):
            raise ValueError(f"{what}() was given the same step twice")
        for step in steps:
            step._adopt(self)
        self._steps = steps

    @property
    def steps(self) -> tuple[Tween, ...]:
        """The steps, in the order given."""
        return self._steps

    def _rewind(self) -> None:
        super()._rewind()
        for step in self._steps:
            step._rewind()

    def _cancel_tree(self) -> None:
        super()._cancel_tree()
        for step in self._steps:
            if step._state == _RUN:
                step._cancel_tree()


class Sequence(_Group):
    """Runs its steps one after the other (see `sequence`)."""

    __slots__ = ("_index",)

    def __init__(self, steps: tuple[Tween, ...], on_done: Callable[[], object] | None) -> None:
        super().__init__(steps, on_done, "sequence")
        self._index = 0

    def __repr__(self) -> str:
        return f"<sequence of {len(self._steps)} steps>"

    @property
    def duration(self) -> float:
        """The sum of the steps' durations."""
        return math.fsum(step.duration for step in self._steps)

    @property
    def elapsed(self) -> float:
        """The seconds run by the steps so far."""
        return math.fsum(step.elapsed for step in self._steps)

    def _step(self, dt: float) -> float:
        steps = self._steps
        while self._index < len(steps):
            left = steps[self._index]._step(dt)
            if left < 0.0:
                return left
            dt = left
            self._index += 1
        self._complete()
        return dt

    def _after_step(self, left: float) -> float:
        self._index += 1
        return self._step(left)

    def _running_leaf(self) -> Tween | None:
        steps = self._steps
        return steps[self._index]._running_leaf() if self._index < len(steps) else None

    def _jump(self) -> None:
        while self._index < len(self._steps):
            step = self._steps[self._index]
            step._jump()
            if step.cancelled:
                self._cancel_tree()
                return
            self._index += 1
        if self._state == _RUN:
            self._complete()

    def _rewind(self) -> None:
        super()._rewind()
        self._index = 0


class Parallel(_Group):
    """Runs its steps together, ending with the longest (see `parallel`)."""

    __slots__ = ()

    def __init__(self, steps: tuple[Tween, ...], on_done: Callable[[], object] | None) -> None:
        super().__init__(steps, on_done, "parallel")

    def __repr__(self) -> str:
        return f"<parallel of {len(self._steps)} steps>"

    @property
    def duration(self) -> float:
        """The longest step's duration."""
        return max((step.duration for step in self._steps), default=0.0)

    @property
    def elapsed(self) -> float:
        """The seconds run by the longest-running step so far."""
        return max((step.elapsed for step in self._steps), default=0.0)

    def _step(self, dt: float) -> float:
        left_over = dt
        running = False
        for step in self._steps:
            if step._state != _RUN:
                continue
            left = step._step(dt)
            if left == CANCELLED:
                return CANCELLED
            if left < 0.0:
                running = True
            elif left < left_over:
                left_over = left
        if running:
            return RUNNING
        self._complete()
        return left_over

    def _jump(self) -> None:
        for step in self._steps:
            step._jump()
            if step.cancelled:
                self._cancel_tree()
                return
        if self._state == _RUN:
            self._complete()


class Loop(_Group):
    """Runs one step `times` times, or until cancelled when `times` is None (see `loop`)."""

    __slots__ = ("_count", "_times")

    def __init__(self, step: Tween, times: int | None,
                 on_done: Callable[[], object] | None) -> None:
        if times is not None and (isinstance(times, bool) or not isinstance(times, int)
                                  or times < 1):
            raise ValueError(f"loop times must be a whole number >= 1 or None, got {times!r}")
        if times is None and isinstance(step, Tween) and step.duration <= _EPSILON:
            raise ValueError(f"an endless loop of {step!r}, which takes no time, would never "
                             "let an update end: give it a duration or a number of times")
        super().__init__((step,), on_done, "loop")
        self._times = times
        self._count = 0

    def __repr__(self) -> str:
        times = "forever" if self._times is None else f"{self._times} times"
        return f"<loop of {self._steps[0]!r} {times}>"

    @property
    def times(self) -> int | None:
        """How many times the step runs (None: until cancelled)."""
        return self._times

    @property
    def count(self) -> int:
        """How many times the step has run to its end so far."""
        return self._count

    @property
    def duration(self) -> float:
        """The step's duration times `times` (inf when endless)."""
        if self._times is None:
            return math.inf
        return self._steps[0].duration * self._times

    @property
    def elapsed(self) -> float:
        """The seconds run so far, over every iteration."""
        body = self._steps[0]
        return body.duration * self._count + (0.0 if body.done else body.elapsed)

    def _step(self, dt: float) -> float:
        return self._after_step(self._steps[0]._step(dt))

    def _after_step(self, left: float) -> float:
        body = self._steps[0]
        while left >= 0.0:  # the body ended, `left` seconds over: count it, run it again
            self._count += 1
            if self._times is not None and self._count >= self._times:
                self._complete()
                return left
            body._rewind()
            left = body._step(left)
        return left

    def _running_leaf(self) -> Tween | None:
        return self._steps[0]._running_leaf()

    def _jump(self) -> None:
        body = self._steps[0]
        if self._state != _RUN:
            return
        if not body.done:
            body._jump()
            self._count += 1
        # A bounded loop runs its remaining iterations (their callbacks included) at
        # once; an endless one stops after the iteration it was in.
        while self._times is not None and self._count < self._times and not body.cancelled:
            body._rewind()
            body._jump()
            self._count += 1
        if body.cancelled:
            self._cancel_tree()
        elif self._state == _RUN:
            self._complete()

    def _rewind(self) -> None:
        super()._rewind()
        self._count = 0


def _unstarted(target: Any, amount: float) -> None:
    """`PropertyTween._write` until the tween starts: nothing writes before `_claim`."""
    raise RuntimeError("a tween wrote before it started")


_NAMED_EASINGS = frozenset(EASINGS.values())
"""The named curves: their amounts are plain floats, which a widget's trusted setters take."""

_NO_TREE_CHECK: Any = object()
"""`PropertyTween._tree` for a target that is not a widget (it has no tree to leave)."""


def _weak(target: Any) -> Callable[[], Any]:
    try:
        return weakref.ref(target)
    except TypeError:
        # An object that cannot be held weakly (a class with __slots__ and no
        # __weakref__) is held strongly: it cannot tell us it was freed anyway.
        return lambda: target


def _is_component(target: Any) -> bool:
    from guikit.gui.component import Component

    return isinstance(target, Component)


def _tree_of(widget: Any) -> Component | None:
    """The tree a widget is in (the container at its top), or None when it is in none.

    A widget alone, or under no container, is in no tree (it can still be packed later).
    The top container names the tree: `Component.root` would also look up, or make, its
    Root, and every step of every tween asks this.
    """
    top = widget.top
    return top if top.is_container else None


__all__ = ["CANCELLED", "RUNNING", "Call", "Loop", "Parallel", "PropertyTween", "Sequence",
           "Tween", "Wait", "checked_seconds", "reduced_motion"]
