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

`Screen` is the State most screens are: a widget tree (its `root` container)
laid out when the window changes size, drawn over a background in a theme of
its own scaled to the window, with the Dialog it asks questions in.
"""

from __future__ import annotations

import enum
import logging
import weakref
from collections.abc import Callable, Hashable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, ClassVar

from guikit.anim import Animator, is_animating, tween
from guikit.input import events as ev
from guikit.input.events import Event
from guikit.transitions import DEFAULT_DURATION, EASES, Transition, TransitionSpec

if TYPE_CHECKING:
    from guikit.gui.component import Component
    from guikit.gui.container import Container
    from guikit.gui.dialog import Dialog
    from guikit.gui.root import Root
    from guikit.gui.tooltip import TooltipLayer
    from guikit.theme import Theme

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

_HELD_EVENTS = (ev.KeyPressed, ev.KeyReleased, ev.TextTyped, ev.TextEditing, ev.MouseMoved,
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
        # Weak: the stack holds its clock, the clock the tween; a strong callback would make
        # a cycle that keeps a dropped stack's states (and their live messages) until a
        # collection.
        from guikit.gui.weak import weak_callback

        tween(transition, "progress", 1.0, spec.duration, ease=EASES[spec.kind],
              animator=self._clock, on_done=weak_callback(self.finish_transition))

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



DEFAULT_WINDOW_SIZE = (1280, 720)
"""The window a Screen lays out for until it knows the real one (the Application's default)."""


class Screen(State):
    """A State that shows a widget tree: a menu, a settings page, a pause screen.

    Everything a screen repeats is done here once:

    - **layout on resize only.** `layout_for(size)` (yours) sizes the widgets for a
      window `size` pixels; the screen calls it when built, on each Resized, and when
      its theme changes, then lays the tree out. Events and draws never lay out.
    - **its own theme.** `theme` is `base_theme` scaled to the window with
      `guikit.theme.Theme.scaled` (exact: each style field says whether it scales), by
      `scale`: the window's height over `design_height`, within `min_scale` ..
      `max_scale` (override `scale_for`, and `text_factor_for` for the text alone, to
      add a player's UI scale and text size). The tree is measured and drawn in it,
      and so are its popups. The base is the one given, else the theme the screen is
      drawn with (the Application's: `--theme`, a watched theme file): a new one is
      noticed on the next draw and lays the screen out again.
    - **drawing.** `draw` paints `draw_background` (the theme's background colour when
      `opaque`; nothing otherwise, so the states below show), then the tree and its
      popups, then `draw_overlay`; in the screen's theme, putting the renderer's own
      back afterwards.
    - **events.** `handle_event` gives every event to the tree (through a
      TooltipLayer when `tooltips` is True) and stops it there (returns False), but a
      Resized goes on to the states below too. `update(dt)` advances the tree's time.
    - **a question.** `open_dialog(dialog)` opens a `guikit.gui.Dialog` over the tree
      and keeps it as `dialog`; `dialog_open` says whether it still asks.

    Build the widgets in `build()` (called once, from the constructor, before the
    first layout), into `root`: a centred VBox unless `make_root` gives another.

    Example::

        class PauseScreen(Screen):
            opaque = False
            design_height = 720

            def build(self) -> None:
                self.title = self.root.pack(Label("Paused"))
                self.resume = self.root.pack(Button("Resume", on_click=self.request_stack_pop))

            def layout_for(self, size: tuple[int, int]) -> None:
                self.title.text_size = self.px(64)
                self.root.spacing = self.px(24)

    Args:
        stack: the stack the screen lives on (held weakly).
        context: what the states share; `context.window_size` (the Application keeps
            it) is the window laid out for first, else `DEFAULT_WINDOW_SIZE`.
        theme: the base theme (None: the theme the screen is drawn with).

    Attributes:
        root: the top container of the screen's widgets.
        gui: its `guikit.gui.Root` (focus, hover, popups, time).
        dialog: the last Dialog opened with `open_dialog`, or None.
        tooltips: the TooltipLayer events and drawing go through, or None.
        layouts: how many times the screen has been laid out (`layout_for` calls).
    """

    opaque: ClassVar[bool] = True
    design_height: ClassVar[float | None] = None
    """The window height the screen is designed at (its sizes are in pixels at that
    height); None: the theme is not scaled (`scale` is 1)."""
    min_scale: ClassVar[float] = 0.5
    """The least the theme shrinks (a tiny window keeps legible widgets)."""
    max_scale: ClassVar[float] = 8.0
    """The most it grows."""
    scale_step: ClassVar[float] = 1 / 40
    """`scale` is rounded to a multiple of this, so a window dragged through many sizes
    builds a few scaled themes, not one per pixel."""
    min_text_size: ClassVar[int] = 1
    """No text of the scaled theme is smaller than this (pixels)."""
    max_text_size: ClassVar[int] = 1024
    """... and none larger than this."""
    tooltips_enabled: ClassVar[bool] = False
    """Make a TooltipLayer: hovering a widget with a `tooltip` explains it."""

    def __init__(self, stack: StateStack, context: Any, *, theme: Theme | None = None) -> None:
        from guikit.gui.root import Root

        super().__init__(stack, context)
        self._base_given = theme
        self._base: Theme = theme if theme is not None else _drawing_theme(context)
        self._theme: Theme = self._base
        self._scale = 1.0
        self.window_size: tuple[int, int] = _window_size(context)
        self.root: Container = self.make_root()
        self.gui: Root = Root(self.root, theme=self._base, window_size=self.window_size)
        self.dialog: Dialog | None = None
        self.tooltips: TooltipLayer | None = None
        if self.tooltips_enabled:
            from guikit.gui.tooltip import TooltipLayer

            self.tooltips = TooltipLayer(self.root)
        self.layouts = 0
        self.build()
        self.relayout()

    # -- what subclasses give ------------------------------------------------------------------

    def make_root(self) -> Container:
        """The screen's top container: a VBox centred in the window, its children centred."""
        from guikit.gui.layout import VBox

        return VBox(anchor="center", align="center")

    def build(self) -> None:
        """Hook: make the screen's widgets (into `root`); called once, before the first
        layout."""

    def layout_for(self, size: tuple[int, int]) -> None:
        """Hook: size the widgets for a window `size` (width, height) pixels.

        Called when the screen is built, on each Resized, and when the theme changes
        (`theme` and `scale` are already the new ones); the tree is laid out after it.
        """

    def draw_background(self, renderer: Any) -> None:
        """Hook: what goes under the tree. An opaque screen fills the window with its
        theme's background colour; a see-through one draws nothing."""
        if self.opaque:
            width, height = renderer.size
            renderer.fill_rect((0, 0, width, height), self._theme.background)

    def draw_overlay(self, renderer: Any) -> None:
        """Hook: what goes over the tree and its popups (nothing by default)."""

    # -- theme and scale -------------------------------------------------------------------

    @property
    def base_theme(self) -> Theme:
        """The theme the screen scales: the one given, else the one it was last drawn
        with. Setting one keeps it (None: follow the drawing theme again)."""
        return self._base

    @base_theme.setter
    def base_theme(self, value: Theme | None) -> None:
        self._base_given = value
        if value is not None and value is not self._base:
            self._base = value
            self.relayout()

    @property
    def theme(self) -> Theme:
        """The theme the tree is measured and drawn in: `base_theme` scaled by `scale`."""
        return self._theme

    @property
    def scale(self) -> float:
        """How much the theme is scaled for the window (1 without `design_height`)."""
        return self._scale

    def px(self, design_pixels: float) -> int:
        """A length designed at `design_height`, for this window: scaled, at least 1."""
        return max(1, round(design_pixels * self._scale))

    def scale_for(self, size: tuple[int, int]) -> float:
        """The theme's scale for a window `size` pixels (see `design_height`)."""
        if not self.design_height:
            return 1.0
        factor = min(max(size[1] / self.design_height, self.min_scale), self.max_scale)
        step = self.scale_step
        # Rounded again: a multiple of 1/40 in floating point is 1.0250000000000001.
        return round(round(factor / step) * step, 9) if step > 0 else factor

    def text_factor_for(self, size: tuple[int, int]) -> float:
        """What the theme's text sizes are multiplied by on top of `scale_for(size)` (1:
        the text scales as everything else; a player's text-size setting is more)."""
        return 1.0

    # -- layout ----------------------------------------------------------------------------

    def relayout(self) -> None:
        """Scale the theme for the window, call `layout_for`, and lay the tree out.

        The screen does this itself when needed; call it after changing what
        `layout_for` reads.
        """
        self._scale = self.scale_for(self.window_size)
        self._theme = self._base.scaled(self._scale,
                                        text_factor=self.text_factor_for(self.window_size),
                                        min_text_size=self.min_text_size,
                                        max_text_size=self.max_text_size)
        self.gui.window_size = self.window_size
        self.gui.theme = self._theme
        self.layouts += 1
        self.layout_for(self.window_size)
        self.gui.layout()

    def _resized(self, width: int, height: int) -> None:
        size = (max(1, int(width)), max(1, int(height)))
        if size != self.window_size:
            self.window_size = size
            self.relayout()

    # -- the dialog ------------------------------------------------------------------------

    def open_dialog(self, dialog: Dialog, *, focus: object | None = None) -> Dialog:
        """Open `dialog` over the screen's tree and keep it as `dialog`.

        Args:
            dialog: a closed Dialog (its `on_choice` says what the answer does).
            focus: the label of the button to focus first (for instance the harmless
                answer of a question whose first button loses something), as shown (a
                str, or a `guikit.i18n.Msg`: its text now); None: the dialog's first
                button.

        Returns:
            The dialog.

        Raises:
            ValueError: when a dialog opened here is still open, or `focus` is not one of
                the dialog's buttons.
        """
        if self.dialog_open:
            raise ValueError(f"{self.dialog!r} is still open; close it (close_dialog) first")
        shown = None if focus is None else str(focus)
        if shown is not None and shown not in dialog.labels:
            raise ValueError(f"focus {focus!r} is not one of the buttons {list(dialog.labels)!r}")
        dialog.open(over=self.root)
        self.dialog = dialog
        if shown is not None:
            dialog.buttons[dialog.labels.index(shown)].grab_focus()
        return dialog

    @property
    def dialog_open(self) -> bool:
        """Whether the dialog opened with `open_dialog` is still asking."""
        return self.dialog is not None and self.dialog.is_open

    def close_dialog(self) -> None:
        """Close the open dialog without an answer (nothing when none is open)."""
        if self.dialog is not None:
            self.dialog.close()

    # -- the state -------------------------------------------------------------------------

    def handle_event(self, event: Event) -> bool:
        """A Resized lays the screen out (and goes on to the states below); every event
        goes to the tree (through `tooltips`, when there are), and no other reaches the
        states below."""
        from guikit.events import Resized

        if isinstance(event, Resized):
            self._resized(event.width, event.height)
            self.route(event)
            return True
        self.route(event)
        return False

    def route(self, event: Event) -> bool:
        """Give `event` to the tree (through `tooltips` when there are); True when consumed."""
        if self.tooltips is not None:
            return self.tooltips.handle_event(event)
        return self.gui.handle_event(event)

    def update(self, dt: float) -> bool:
        """Advance the tree's time (tooltips, and whatever asked for time)."""
        self.gui.update(dt)
        return True

    def on_activate(self) -> None:
        """Back on top: lay out again if the window changed while a state above kept the
        Resized to itself."""
        size = getattr(self.context, "window_size", None)
        if size:
            self._resized(*size)

    def widget_roots(self) -> list[Component]:
        """The tops of what the screen shows (`root`; a screen that draws another tree
        adds it): `guikit.screencheck.layers_of` checks them and their popups."""
        return [self.root]

    def draw(self, renderer: Any) -> None:
        """The background, the tree and its popups, and the overlay, in `theme`."""
        if self._base_given is None and renderer.theme is not self._base \
                and renderer.theme is not self._theme:
            self._base = renderer.theme
            self.relayout()
        drawing = renderer.theme
        renderer.theme = self._theme
        try:
            self.draw_background(renderer)
            if self.tooltips is not None:
                self.tooltips.draw(renderer)
            else:
                self.root.draw(renderer)
            self.draw_overlay(renderer)
        finally:
            renderer.theme = drawing


def _window_size(context: Any) -> tuple[int, int]:
    size = getattr(context, "window_size", None) or DEFAULT_WINDOW_SIZE
    return max(1, int(size[0])), max(1, int(size[1]))


def _drawing_theme(context: Any) -> Theme:
    """The theme the Application draws with (``context.app.renderer.theme``), else the
    default one."""
    renderer = getattr(getattr(context, "app", None), "renderer", None)
    theme = getattr(renderer, "theme", None)
    if theme is None:
        from guikit.theme import Theme

        theme = Theme.default()
    return theme


__all__ = ["DEFAULT_WINDOW_SIZE", "INPUT_POLICIES", "Screen", "State", "StateFactory", "StateId",
           "StateStack"]
