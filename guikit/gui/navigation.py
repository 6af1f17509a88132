"""Keyboard and gamepad navigation: which inputs move the focus, and how containers move it.

`NavigationKeys` says which inputs a container reacts to and when (on the press, by
default; the book's release timing as an option). The functions here are a
container's reaction to what bubbles up to it (`react`, a Container's default
`on_event`): pack-order steps in a plain Container, moves by geometry in layout
boxes, explicit neighbours first, and the top's last word (Tab order, Home/End,
wrapping) through `fallback`. Like `guikit.gui.focus`, they read containers only
through their public API.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from functools import lru_cache
from typing import TYPE_CHECKING

from guikit.gui import focus
from guikit.input.actions import UIAction, is_press
from guikit.input.events import (
    ControllerButton,
    ControllerButtonPressed,
    ControllerButtonReleased,
    Key,
    KeyPressed,
    KeyReleased,
)

if TYPE_CHECKING:
    from guikit.gui.component import Component
    from guikit.gui.container import Container
    from guikit.input.events import Event

NavInput = Key | ControllerButton | UIAction

_INPUTS = (KeyPressed, KeyReleased, ControllerButtonPressed, ControllerButtonReleased)
_DIRECTION_OF = {UIAction.UP: "up", UIAction.DOWN: "down", UIAction.LEFT: "left",
                 UIAction.RIGHT: "right"}


@lru_cache(maxsize=256)
def _split(inputs: frozenset[NavInput]) -> tuple[frozenset[Key], frozenset[ControllerButton],
                                                  frozenset[UIAction]]:
    # Key and ControllerButton are IntEnums with overlapping values: compare each kind
    # only with events of its kind.
    return (frozenset(i for i in inputs if isinstance(i, Key)),
            frozenset(i for i in inputs if isinstance(i, ControllerButton)),
            frozenset(i for i in inputs if isinstance(i, UIAction)))


@dataclass(frozen=True)
class NavigationKeys:
    """Which inputs move a container's selection and activate its selected child.

    Each set holds keys, controller buttons or UI actions (`guikit.actions.UIAction`,
    resolved through the root's `UIActions`, so gamepad D-pad and rebinding work).
    The defaults are the book's through the actions: W or Up (D-pad up) selects the
    previous child, S or Down the next, Return or Space (A) activates.

    Attributes:
        previous: inputs that select the previous child (plain containers).
        next: inputs that select the next child (plain containers).
        activate: inputs whose tap activates the focused widget (on the release).
        on_release: the book's timing: navigate on the key release instead of the
            press (a press is then consumed and does nothing). By default navigation
            moves on each press, key repeats included.
        hover_focus: whether moving the pointer onto a widget also focuses it (the
            book's single cursor). The pointer only counts when it really moves: a
            pointer resting over a button when a screen opens, or a layout sliding a
            button under it, never takes the keyboard's selection. With False, hover
            only highlights (`Component.hovered`) and a click focuses.
        wrap: whether moves past the last widget start again at the first.
    """

    previous: frozenset[NavInput] = frozenset({UIAction.UP})
    next: frozenset[NavInput] = frozenset({UIAction.DOWN})
    activate: frozenset[NavInput] = frozenset({UIAction.ACCEPT})
    on_release: bool = False
    hover_focus: bool = True
    wrap: bool = True

    @classmethod
    def of(
        cls,
        *,
        previous: Iterable[NavInput] = (UIAction.UP,),
        next: Iterable[NavInput] = (UIAction.DOWN,),
        activate: Iterable[NavInput] = (UIAction.ACCEPT,),
        on_release: bool = False,
        hover_focus: bool = True,
        wrap: bool = True,
    ) -> NavigationKeys:
        """Build from any iterables of keys, controller buttons or UI actions."""
        return cls(frozenset(previous), frozenset(next), frozenset(activate), on_release,
                   hover_focus, wrap)

    @staticmethod
    def matches(inputs: frozenset[NavInput], event: Event, action: UIAction | None) -> bool:
        """Whether a key or controller button event is one of `inputs`."""
        keys, buttons, actions = _split(inputs)
        if action is not None and action in actions:
            return True
        if isinstance(event, KeyPressed | KeyReleased):
            return event.key in keys
        if isinstance(event, ControllerButtonPressed | ControllerButtonReleased):
            return event.button in buttons
        return False


DEFAULT_KEYS = NavigationKeys()


def react(container: Container, event: Event) -> bool:
    """A container's own reaction to an event a descendant did not consume (its default
    `on_event`): the NavigationKeys' inputs and the UI actions' directions.

    Returns:
        True when consumed.
    """
    if not (container.enabled and container.visible) or not isinstance(event, _INPUTS):
        return False
    found = intent(container, event)
    if found is None:
        return False
    kind, direction = found
    press = is_press(event)
    if kind == "activate":
        leaf = container.focused
        if leaf is None or not leaf.can_be_selected:
            return False
        if not press:
            leaf.activate()
        return True  # a press waits for its release: one action per tap
    if press == container.keys.on_release:
        # The book's timing consumes the press and moves on the release; otherwise the
        # release is not ours (the root consumes it as the press's other half).
        return press
    return navigate(container, kind, direction, wrap=False)


def is_activate_input(container: Container, event: Event) -> bool:
    """Whether `event` is one of the container's activate inputs (Return, Space, A)."""
    if not isinstance(event, _INPUTS):
        return False
    keys = container.keys
    return keys.matches(keys.activate, event, container.actions.action_for(event))


def intent(container: Container, event: Event) -> tuple[str, str | None] | None:
    """What an input means to `container`: ("activate", None), ("previous" | "next",
    direction or None) or ("move", direction); None when nothing."""
    keys = container.keys
    action = container.actions.action_for(event)
    direction = None if action is None else _DIRECTION_OF.get(action)
    if keys.matches(keys.activate, event, action):
        return "activate", None
    if container.sequential_navigation or direction is None:
        if keys.matches(keys.previous, event, action):
            return "previous", direction
        if keys.matches(keys.next, event, action):
            return "next", direction
    if direction is not None:
        return "move", direction
    return None


def navigate(container: Container, kind: str, direction: str | None, *, wrap: bool) -> bool:
    """Move the focus inside `container`: explicit neighbours first, then pack order
    ("previous" / "next") or geometry ("move"). True when the focus moved."""
    leaf = container.focused
    root = container.root
    if leaf is not None and direction is not None:
        neighbor = focus.explicit_neighbor(leaf, direction)
        if neighbor is not None and neighbor.root is root:
            focus_on(neighbor)
            return True
    if kind != "move":
        moved = container.step_focus(1 if kind == "next" else -1, wrap=wrap)
    else:
        assert direction is not None
        moved = move(container, leaf, direction, wrap=wrap)
    if moved and root is not None:
        root.clear_hover()
    return moved


def move(container: Container, leaf: Component | None, direction: str, *, wrap: bool) -> bool:
    """Move the focus by geometry among the focusable widgets under `container`."""
    # One walk that scores as it goes (focus.spatial_target's choice, then wrap_target's).
    first, found, target = container.directional_target(leaf, direction, wrap=wrap)
    if first is None:
        return False
    if not found:
        focus_on(first)
        return True
    if target is None:
        return False
    focus_on(target)
    return True


def focus_on(widget: Component) -> None:
    """Give `widget` its tree's focus (nothing when it is in no tree)."""
    root = widget.root
    if root is not None:
        root.focus(widget)


def fallback(top: Container, event: Event) -> bool:
    """The top container's last word on an input nobody took: Tab order, Home/End, and
    moves that wrap round."""
    if not isinstance(event, _INPUTS) or is_press(event) == top.keys.on_release:
        return False
    action = top.actions.action_for(event)
    root = top.root
    if action in (UIAction.FOCUS_NEXT, UIAction.FOCUS_PREVIOUS):
        step = 1 if action is UIAction.FOCUS_NEXT else -1
        leaf = top.focused
        neighbor = None
        if leaf is not None:
            neighbor = focus.explicit_neighbor(leaf, "next" if step > 0 else "previous")
        target = neighbor or focus.tab_target(top, leaf, step)
        if target is None:
            return False
        focus_on(target)
        if root is not None:
            root.clear_hover()
        return True
    if action in (UIAction.HOME, UIAction.END):
        order = [widget for widget, _ in focus.focusable_leaves(top)]
        if not order:
            return False
        focus_on(order[0] if action is UIAction.HOME else order[-1])
        if root is not None:
            root.clear_hover()
        return True
    found = intent(top, event)
    if found is None or found[0] == "activate":
        return False
    kind, direction = found
    if not top.keys.wrap:
        return kind != "move"
    moved = navigate(top, kind, direction, wrap=True)
    return moved or kind != "move"


__all__ = ["DEFAULT_KEYS", "NavigationKeys", "fallback", "focus_on", "intent",
           "is_activate_input", "move", "navigate", "react"]
