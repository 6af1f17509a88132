"""Screens as a stack of states, after the SFML Game Development book's StateStack.

A game is a stack of `State` objects (title, menu, game, pause...). Events and
updates walk the stack from the top down until a state returns False; drawing
goes from the bottom up, so a translucent pause screen shows the frozen game
beneath it.

A state never changes the stack while the stack is walking it: `push`, `pop`
and `clear` only record a pending change, and the stack applies the pending
changes, in the order they were asked for, at the end of `handle_event` and
`update` (or when `apply_pending_changes` is called). Changes asked for outside
those calls, for instance while drawing, wait for the next one.

A change may come with a transition (`push(id, transition="fade",
duration=0.25)`, and the same for pop and clear; see guikit.transitions): the
stack changes at once, as always, and for `duration` seconds of `update` it
draws the old picture and the new one together, the new one fading or sliding
in (or the old one out). Input goes to the new top state at once
(`input_during_transition="new"`, the default), or is held and handed over, in
order, when the transition ends (`"hold"`); window events (Resized, Quit,
controllers plugged in or out) are never held. The states a change removes are
drawn until the transition ends and get their `on_destroy` then. A change
asked for while a transition runs first ends it (as if it had run its course).
With `guikit.anim.reduce_motion` set, every change shows at once.

guikit closes the book's two holes: pushing an id that was never registered
raises KeyError at the request (the book only asserted, much later), and a pop
on an empty stack logs a warning instead of undefined behaviour.

Ownership: the stack owns its states; a state holds its stack only through a
weak reference, so dropping the stack frees the states without the cycle
collector.
"""

from __future__ import annotations

import enum
import logging
import weakref
from collections.abc import Callable, Hashable
from dataclasses import dataclass, field
from typing import Any, ClassVar

from guikit import events as ev
from guikit.anim import Animator, is_animating, tween
from guikit.events import Event
from guikit.transitions import DEFAULT_DURATION, EASES, Transition, TransitionSpec

logger = logging.getLogger(__name__)

StateId = Hashable
"""What a state is registered under: usually a string, or an Enum member."""

StateFactory = Callable[..., "State"]
"""`factory(stack, context, **kwargs)` builds a state; a State subclass is one."""


class State:
    """One screen of the game: override `handle_event`, `update` and `draw`.

    Args:
        stack: the stack the state lives on (held weakly).
        context: what the states share (window size, fonts, key bindings...).

    Attributes:
        opaque: class attribute; True when the state covers the whole view, so the
            states below it are not drawn.
        draws_directly: class attribute; True when the state draws with GL itself,
            outside the renderer (a 3D view): transitions then draw it still, never
            faded or moved (see guikit.transitions).
        state_id: the id the state was registered under (None when it was built
            outside a stack).
        context: the shared context given at construction.
    """

    opaque: ClassVar[bool] = False
    draws_directly: ClassVar[bool] = False

    def __init__(self, stack: StateStack, context: Any) -> None:
        self._stack_ref = weakref.ref(stack)
        self.context = context
        # The stack tells a state being built its id, so the constructor can use it.
        self.state_id: StateId | None = getattr(stack, "_building_id", None)

    @property
    def stack(self) -> StateStack:
        """The stack this state lives on.

        Raises:
            RuntimeError: when the stack has already been freed.
        """
        stack = self._stack_ref()
        if stack is None:
            raise RuntimeError(f"the stack of state {self.state_id!r} no longer exists")
        return stack

    def request_stack_push(self, state_id: StateId, transition: str = "none",
                           duration: float = DEFAULT_DURATION) -> None:
        """Ask the stack to push the state registered as `state_id` (deferred).

        Args:
            state_id: what to push.
            transition: "none", "fade", "slide_left", "slide_right" or "slide_up".
            duration: seconds the transition takes.

        Raises:
            KeyError: when no state is registered under `state_id`.
            ValueError: for an unknown transition or a bad duration.
        """
        self.stack.push(state_id, transition=transition, duration=duration)

    def request_stack_pop(self, transition: str = "none",
                          duration: float = DEFAULT_DURATION) -> None:
        """Ask the stack to pop its top state (deferred), with an optional transition."""
        self.stack.pop(transition=transition, duration=duration)

    def request_state_clear(self, transition: str = "none",
                            duration: float = DEFAULT_DURATION) -> None:
        """Ask the stack to remove every state (deferred), with an optional transition."""
        self.stack.clear(transition=transition, duration=duration)

    def handle_event(self, event: Event) -> bool:
        """React to an input event.

        Returns:
            True to let the state below see the event too, False to stop it here.
        """
        return True

    def update(self, dt: float) -> bool:
        """Advance the state by `dt` seconds.

        Returns:
            True to let the state below update too, False to freeze it.
        """
        return True

    def draw(self, renderer: Any) -> None:
        """Draw the state; the stack calls it from the bottom state up."""

    def needs_redraw(self) -> bool:
        """Whether the state's picture changed by itself since it was last drawn.

        An Application redraws every frame an event came, the stack changed, the window
        or the theme changed; in other frames it asks the drawn states, and when none
        needs a redraw the frame is not drawn (the window keeps showing the last one), so
        an idle menu leaves the CPU alone. True, the default, redraws every frame: a state
        that animates (a clock, a blinking caret) needs nothing more. A still screen
        returns False, or True only when its own clock moved something.
        """
        return True

    def on_activate(self) -> None:
        """Called when a pop makes this state the top one again."""

    def on_destroy(self) -> None:
        """Called when the state is popped, or removed by a clear."""


class _Change(enum.Enum):
    PUSH = "push"
    POP = "pop"
    CLEAR = "clear"


_INSTANT = TransitionSpec()

_HELD_EVENTS = (ev.KeyPressed, ev.KeyReleased, ev.TextInput, ev.TextEditing, ev.MouseMoved,
                ev.MouseButtonPressed, ev.MouseButtonReleased, ev.MouseWheel,
                ev.ControllerButtonPressed, ev.ControllerButtonReleased,
                ev.ControllerAxisMoved)
"""What `input_during_transition="hold"` holds: the player's input, not window events."""

INPUT_POLICIES = ("new", "hold")
"""Where input goes while a transition runs: the new top state, or held until the end."""


@dataclass(frozen=True, slots=True)
class _PendingChange:
    change: _Change
    state_id: StateId | None = None
    transition: TransitionSpec = _INSTANT


@dataclass(slots=True)
class _Registration:
    factory: StateFactory
    kwargs: dict[str, Any] = field(default_factory=dict)


class StateStack:
    """The stack of states a game runs.

    Args:
        context: handed to every state the stack builds.
        input_during_transition: "new" (input goes to the new top state at once) or
            "hold" (held until the transition ends, then handed over in order).

    Raises:
        ValueError: for another input policy.
    """

    def __init__(self, context: Any = None, *, input_during_transition: str = "new") -> None:
        self.context = context
        self._states: list[State] = []
        self._pending: list[_PendingChange] = []
        self._factories: dict[StateId, _Registration] = {}
        self._building_id: StateId | None = None
        self._transition: Transition | None = None
        self._clock = Animator()
        self._held: list[Event] = []
        self._input_policy = "new"
        self.input_during_transition = input_during_transition
        self._drawn: tuple[weakref.ref[State], ...] = ()
        # The last frame drawn showed a transition that has ended since.
        self._drawn_mid_transition = False

    # -- registration and requests ------------------------------------------------------------

    def register(self, state_id: StateId, factory: StateFactory, **kwargs: Any) -> None:
        """Make `state_id` pushable; registering an id again replaces its factory.

        Args:
            state_id: the id states ask for (a string or an Enum member).
            factory: called as `factory(stack, context, **kwargs)` to build the state;
                a State subclass is a factory.
            **kwargs: extra arguments for the factory (the book's registerState param).

        Raises:
            TypeError: when `factory` is not callable.
        """
        if not callable(factory):
            raise TypeError(f"the factory for state {state_id!r} is not callable: {factory!r}")
        self._factories[state_id] = _Registration(factory, dict(kwargs))

    @property
    def registered_ids(self) -> tuple[StateId, ...]:
        """The ids that can be pushed, in registration order."""
        return tuple(self._factories)

    def push(self, state_id: StateId, *, transition: str = "none",
             duration: float = DEFAULT_DURATION) -> None:
        """Ask for the state registered as `state_id` to be pushed (deferred).

        Args:
            state_id: what to push.
            transition: one of guikit.transitions.TRANSITIONS ("none": at once).
            duration: seconds the transition takes.

        Raises:
            KeyError: at once, naming the id and the registered ones, when nothing is
                registered under `state_id`.
            ValueError: for an unknown transition or a negative, NaN or infinite duration.
        """
        if state_id not in self._factories:
            registered = ", ".join(repr(i) for i in self._factories) or "none"
            raise KeyError(f"no state registered as {state_id!r} (registered: {registered})")
        spec = TransitionSpec.checked(transition, duration)
        self._pending.append(_PendingChange(_Change.PUSH, state_id, spec))

    def pop(self, *, transition: str = "none", duration: float = DEFAULT_DURATION) -> None:
        """Ask for the top state to be popped (deferred), with an optional transition.

        Raises:
            ValueError: for an unknown transition or a bad duration.
        """
        spec = TransitionSpec.checked(transition, duration)
        self._pending.append(_PendingChange(_Change.POP, None, spec))

    def clear(self, *, transition: str = "none", duration: float = DEFAULT_DURATION) -> None:
        """Ask for every state to be removed (deferred), with an optional transition.

        Raises:
            ValueError: for an unknown transition or a bad duration.
        """
        spec = TransitionSpec.checked(transition, duration)
        self._pending.append(_PendingChange(_Change.CLEAR, None, spec))

    # -- transitions --------------------------------------------------------------------------

    @property
    def transition(self) -> Transition | None:
        """The transition running now, or None."""
        return self._transition

    @property
    def input_during_transition(self) -> str:
        """"new": input goes to the new top state at once; "hold": it waits for the end."""
        return self._input_policy

    @input_during_transition.setter
    def input_during_transition(self, value: str) -> None:
        if value not in INPUT_POLICIES:
            raise ValueError(f"input_during_transition must be one of "
                             f"{', '.join(map(repr, INPUT_POLICIES))}, got {value!r}")
        self._input_policy = value

    def finish_transition(self) -> None:
        """End the running transition now, as if it had run its course (if one runs)."""
        transition = self._transition
        if transition is None:
            return
        self._transition = None
        self._clock.cancel_all()
        try:
            _destroy_all(transition.leaving)
        finally:
            self._release_held()

    def _release_held(self) -> None:
        held, self._held = self._held, []
        for event in held:
            self.handle_event(event)

    # -- the loop -----------------------------------------------------------------------------

    def handle_event(self, event: Event) -> None:
        """Give the event to the states from the top down, then apply pending changes.

        The walk stops at the first state whose `handle_event` returns False. While a
        transition runs with `input_during_transition="hold"`, input events wait.
        """
        if (self._transition is not None and self._input_policy == "hold"
                and isinstance(event, _HELD_EVENTS)):
            self._held.append(event)
            return
        for state in reversed(tuple(self._states)):
            if not state.handle_event(event):
                break
        self.apply_pending_changes()

    def update(self, dt: float) -> None:
        """Update the states from the top down, then apply pending changes.

        The walk stops at the first state whose `update` returns False (a pause
        screen freezes the game beneath it this way). A running transition moves on
        by `dt` afterwards, and ends when its time is up.
        """
        for state in reversed(tuple(self._states)):
            if not state.update(dt):
                break
        if self._transition is not None:
            self._clock.update(dt)
        self.apply_pending_changes()

    def draw(self, renderer: Any) -> None:
        """Draw the states bottom to top, starting at the topmost opaque one.

        While a transition runs, the old picture and the new one both draw.
        """
        self._drawn = tuple(weakref.ref(state) for state in self._states)
        self._drawn_mid_transition = self._transition is not None
        if self._transition is not None:
            self._transition.draw(renderer)
            return
        for state in self._visible():
            state.draw(renderer)

    def _visible(self) -> tuple[State, ...]:
        """The states drawn: from the topmost opaque one up."""
        states = tuple(self._states)
        for index in range(len(states) - 1, -1, -1):
            if states[index].opaque:
                return states[index:]
        return states

    def needs_redraw(self) -> bool:
        """Whether a frame drawn now would differ from the last one drawn (events aside).

        True when the states changed since that draw, while a transition runs (and once
        after it ended), when a tween moved something since the last ask
        (`guikit.anim.is_animating`), else when a drawn state says so
        (`State.needs_redraw`).
        """
        moved = is_animating()  # asked every time: it forgets what it answered
        states = tuple(self._states)
        if moved or tuple(ref() for ref in self._drawn) != states:
            return True
        if self._transition is not None or self._drawn_mid_transition:
            return True
        return any(state.needs_redraw() for state in self._visible())

    # -- inspection ---------------------------------------------------------------------------

    @property
    def states(self) -> tuple[State, ...]:
        """The states, bottom to top."""
        return tuple(self._states)

    @property
    def top(self) -> State | None:
        """The top state, or None when the stack is empty."""
        return self._states[-1] if self._states else None

    @property
    def is_empty(self) -> bool:
        """True when no state is on the stack (pending pushes do not count)."""
        return not self._states

    @property
    def has_pending_changes(self) -> bool:
        """True when changes wait to be applied."""
        return bool(self._pending)

    # -- applying changes ---------------------------------------------------------------------

    def apply_pending_changes(self) -> None:
        """Apply the pending changes in the order they were asked for.

        Changes that states ask for while these are applied (from a constructor,
        `on_destroy` or `on_activate`) wait for the next call.

        Each change is all or nothing for the stack: a push whose factory raises,
        a pop whose `on_destroy` raises, or a clear where any `on_destroy` raises
        leaves the stack as it was before that change. The exception propagates and
        the changes after the failed one are dropped, since they were asked for
        assuming it would happen. `on_activate` runs after its pop is complete, so an
        exception from it propagates with the pop applied.

        A batch where a change asked for a transition starts one (the last such
        change's kind and duration), after ending one still running. The states the
        batch removes then get their `on_destroy` when it ends, not here.
        """
        pending, self._pending = self._pending, []
        if not pending:
            return
        self.finish_transition()
        spec = _batch_transition(pending)
        leaving: list[State] | None = None if spec is None else []
        before, stacked = self._visible(), {id(state) for state in self._states}
        try:
            for index, change in enumerate(pending):
                try:
                    self._apply(change, leaving)
                except BaseException:
                    dropped = len(pending) - index - 1
                    if dropped:
                        logger.warning("dropped %d state change(s) after a failed %s",
                                       dropped, change.change.value)
                    raise
        finally:
            if spec is not None and leaving is not None:
                self._start_transition(spec, before, stacked, leaving)

    def _start_transition(self, spec: TransitionSpec, before: tuple[State, ...],
                          stacked: set[int], leaving: list[State]) -> None:
        transition = Transition(spec, before, self._visible(), leaving, stacked, self.top)
        self._transition = transition
        tween(transition, "progress", 1.0, spec.duration, ease=EASES[spec.kind],
              animator=self._clock, on_done=self.finish_transition)

    def close(self) -> None:
        """Destroy every state now, top to bottom, and drop pending changes.

        For shutting down (the Application calls it when it closes): unlike a
        clear, it is immediate, and an `on_destroy` that raises is logged and does
        not stop the others from being destroyed.
        """
        self._pending.clear()
        self._held.clear()
        transition, self._transition = self._transition, None
        self._clock.cancel_all()
        if transition is not None:
            self._states.extend(reversed(transition.leaving))  # destroyed below, top first
        while self._states:
            state = self._states.pop()
            try:
                state.on_destroy()
            except Exception:
                logger.exception("error in on_destroy of state %r while closing", state.state_id)

    def _apply(self, change: _PendingChange, leaving: list[State] | None) -> None:
        if change.change is _Change.PUSH:
            self._states.append(self._build(change.state_id))
        elif change.change is _Change.POP:
            self._apply_pop(leaving)
        else:
            self._apply_clear(leaving)

    def _build(self, state_id: StateId) -> State:
        registration = self._factories[state_id]
        self._building_id = state_id
        try:
            state = registration.factory(self, self.context, **registration.kwargs)
        finally:
            self._building_id = None
        if not isinstance(state, State):
            raise TypeError(f"the factory for state {state_id!r} returned {state!r}, not a State")
        state.state_id = state_id
        return state

    def _apply_pop(self, leaving: list[State] | None) -> None:
        if not self._states:
            logger.warning("pop on an empty state stack ignored")
            return
        if leaving is None:
            self._states[-1].on_destroy()
            self._states.pop()
        else:
            leaving.append(self._states.pop())  # destroyed when the transition ends
        if self._states:
            self._states[-1].on_activate()

    def _apply_clear(self, leaving: list[State] | None) -> None:
        # Destroy top-down, the order a series of pops would use; the list is only
        # emptied once every state has agreed.
        if leaving is not None:
            leaving.extend(reversed(self._states))
        else:
            for state in reversed(self._states):
                state.on_destroy()
        self._states.clear()


def _batch_transition(pending: list[_PendingChange]) -> TransitionSpec | None:
    """The transition a batch of changes runs: its last animated one (None: at once)."""
    from guikit import anim

    if anim.reduce_motion:
        return None
    for change in reversed(pending):
        if not change.transition.is_instant:
            return change.transition
    return None


def _destroy_all(states: list[State]) -> None:
    """`on_destroy` every state, in order; the first exception propagates after the rest."""
    failure: BaseException | None = None
    for state in states:
        try:
            state.on_destroy()
        except Exception as error:
            if failure is None:
                failure = error
            else:
                logger.exception("error in on_destroy of state %r after a transition",
                                 state.state_id)
    if failure is not None:
        raise failure


__all__ = ["INPUT_POLICIES", "State", "StateFactory", "StateId", "StateStack"]
