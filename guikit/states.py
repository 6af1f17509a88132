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

from guikit.events import Event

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
        state_id: the id the state was registered under (None when it was built
            outside a stack).
        context: the shared context given at construction.
    """

    opaque: ClassVar[bool] = False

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

    def request_stack_push(self, state_id: StateId) -> None:
        """Ask the stack to push the state registered as `state_id` (deferred).

        Raises:
            KeyError: when no state is registered under `state_id`.
        """
        self.stack.push(state_id)

    def request_stack_pop(self) -> None:
        """Ask the stack to pop its top state (deferred)."""
        self.stack.pop()

    def request_state_clear(self) -> None:
        """Ask the stack to remove every state (deferred)."""
        self.stack.clear()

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


@dataclass(frozen=True, slots=True)
class _PendingChange:
    change: _Change
    state_id: StateId | None = None


@dataclass(slots=True)
class _Registration:
    factory: StateFactory
    kwargs: dict[str, Any] = field(default_factory=dict)


class StateStack:
    """The stack of states a game runs.

    Args:
        context: handed to every state the stack builds.
    """

    def __init__(self, context: Any = None) -> None:
        self.context = context
        self._states: list[State] = []
        self._pending: list[_PendingChange] = []
        self._factories: dict[StateId, _Registration] = {}
        self._building_id: StateId | None = None
        self._drawn: tuple[weakref.ref[State], ...] = ()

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

    def push(self, state_id: StateId) -> None:
        """Ask for the state registered as `state_id` to be pushed (deferred).

        Raises:
            KeyError: at once, naming the id and the registered ones, when nothing is
                registered under `state_id`.
        """
        if state_id not in self._factories:
            registered = ", ".join(repr(i) for i in self._factories) or "none"
            raise KeyError(f"no state registered as {state_id!r} (registered: {registered})")
        self._pending.append(_PendingChange(_Change.PUSH, state_id))

    def pop(self) -> None:
        """Ask for the top state to be popped (deferred)."""
        self._pending.append(_PendingChange(_Change.POP))

    def clear(self) -> None:
        """Ask for every state to be removed (deferred)."""
        self._pending.append(_PendingChange(_Change.CLEAR))

    # -- the loop -----------------------------------------------------------------------------

    def handle_event(self, event: Event) -> None:
        """Give the event to the states from the top down, then apply pending changes.

        The walk stops at the first state whose `handle_event` returns False.
        """
        for state in reversed(tuple(self._states)):
            if not state.handle_event(event):
                break
        self.apply_pending_changes()

    def update(self, dt: float) -> None:
        """Update the states from the top down, then apply pending changes.

        The walk stops at the first state whose `update` returns False (a pause
        screen freezes the game beneath it this way).
        """
        for state in reversed(tuple(self._states)):
            if not state.update(dt):
                break
        self.apply_pending_changes()

    def draw(self, renderer: Any) -> None:
        """Draw the states bottom to top, starting at the topmost opaque one."""
        states = tuple(self._states)
        first = 0
        for index in range(len(states) - 1, -1, -1):
            if states[index].opaque:
                first = index
                break
        for state in states[first:]:
            state.draw(renderer)
        self._drawn = tuple(weakref.ref(state) for state in states)

    def needs_redraw(self) -> bool:
        """Whether a frame drawn now would differ from the last one drawn (events aside).

        True when the states changed since that draw, else when a drawn state says so
        (`State.needs_redraw`).
        """
        states = tuple(self._states)
        if tuple(ref() for ref in self._drawn) != states:
            return True
        first = max((i for i, state in enumerate(states) if state.opaque), default=0)
        return any(state.needs_redraw() for state in states[first:])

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
        """
        pending, self._pending = self._pending, []
        for index, change in enumerate(pending):
            try:
                self._apply(change)
            except BaseException:
                dropped = len(pending) - index - 1
                if dropped:
                    logger.warning("dropped %d state change(s) after a failed %s",
                                   dropped, change.change.value)
                raise

    def close(self) -> None:
        """Destroy every state now, top to bottom, and drop pending changes.

        For shutting down (the Application calls it when it closes): unlike a
        clear, it is immediate, and an `on_destroy` that raises is logged and does
        not stop the others from being destroyed.
        """
        self._pending.clear()
        while self._states:
            state = self._states.pop()
            try:
                state.on_destroy()
            except Exception:
                logger.exception("error in on_destroy of state %r while closing", state.state_id)

    def _apply(self, change: _PendingChange) -> None:
        if change.change is _Change.PUSH:
            self._states.append(self._build(change.state_id))
        elif change.change is _Change.POP:
            self._apply_pop()
        else:
            self._apply_clear()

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

    def _apply_pop(self) -> None:
        if not self._states:
            logger.warning("pop on an empty state stack ignored")
            return
        self._states[-1].on_destroy()
        self._states.pop()
        if self._states:
            self._states[-1].on_activate()

    def _apply_clear(self) -> None:
        # Destroy top-down, the order a series of pops would use; the list is only
        # emptied once every state has agreed.
        for state in reversed(self._states):
            state.on_destroy()
        self._states.clear()


__all__ = ["State", "StateFactory", "StateId", "StateStack"]
