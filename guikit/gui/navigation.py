"""Keyboard and gamepad navigation: which inputs move the focus, and how containers move it.

`NavigationKeys` says which inputs a container reacts to and when (on the press, by
default; the book's release timing as an option). `Navigation` is the container's
reaction to what bubbles up to it: pack-order steps in a plain Container, moves by
geometry in layout boxes, explicit neighbours first, and the root's last word
(Tab order, Home/End, wrapping) through `_fallback`.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from functools import lru_cache
from typing import TYPE_CHECKING

from guikit.actions import UIAction, is_press
from guikit.events import (
    ControllerButton,
    ControllerButtonPressed,
    ControllerButtonReleased,
    Key,
    KeyPressed,
    KeyReleased,
)
from guikit.gui import focus

if TYPE_CHECKING:
    from guikit.events import Event
    from guikit.gui.component import Component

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


class Navigation:
    """The navigation half of Container (a mixin: it uses the container's focus path).

    Its attributes come from Container: `keys`, `actions`, `focused`, `_step`,
    `_clear_hover`, `_enabled`, `_visible`, `sequential_navigation`.
    """

    keys: NavigationKeys
    sequential_navigation: bool

    def on_event(self, event: Event) -> bool:
        """This container's own reaction to an event a descendant did not consume.

        The default navigates: the NavigationKeys' inputs and the UI actions' directions.
        Subclasses (a scroll box taking the wheel, a dialog trapping Tab) override it
        and call `super().on_event(event)` for the rest.

        Returns:
            True when consumed.
        """
        if not (self._enabled and self._visible) or not isinstance(event, _INPUTS):
            return False
        intent = self._intent(event)
        if intent is None:
            return False
        kind, direction = intent
        press = is_press(event)
        if kind == "activate":
            leaf = self.focused
            if leaf is None or not leaf.can_be_selected:
                return False
            if not press:
                leaf.activate()
            return True  # a press waits for its release: one action per tap
        if press == self.keys.on_release:
            # The book's timing consumes the press and moves on the release; otherwise the
            # release is not ours (the root consumes it as the press's other half).
            return press
        return self._navigate(kind, direction, wrap=False)

    def _is_activate_input(self, event: Event) -> bool:
        if not isinstance(event, _INPUTS):
            return False
        return self.keys.matches(self.keys.activate, event, self.actions.action_for(event))

    def _intent(self, event: Event) -> tuple[str, str | None] | None:
        keys = self.keys
        action = self.actions.action_for(event)
        direction = _DIRECTION_OF.get(action)  # type: ignore[arg-type]
        if keys.matches(keys.activate, event, action):
            return "activate", None
        if self.sequential_navigation or direction is None:
            if keys.matches(keys.previous, event, action):
                return "previous", direction
            if keys.matches(keys.next, event, action):
                return "next", direction
        if direction is not None:
            return "move", direction
        return None

    def _navigate(self, kind: str, direction: str | None, *, wrap: bool) -> bool:
        leaf = self.focused
        if leaf is not None and direction is not None:
            neighbor = focus.explicit_neighbor(leaf, direction)
            if neighbor is not None and neighbor.root is self.root:
                self._focus_to(neighbor)
                return True
        if kind != "move":
            moved = self._step(1 if kind == "next" else -1, wrap=wrap)
        else:
            assert direction is not None
            moved = self._move(leaf, direction, wrap=wrap)
        if moved:
            self._clear_hover()
        return moved

    def _move(self, leaf: Component | None, direction: str, *, wrap: bool) -> bool:
        candidates = list(focus.focusable_leaves(self))
        if not candidates:
            return False
        if leaf is None or all(widget is not leaf for widget, _ in candidates):
            self._focus_to(candidates[0][0])
            return True
        x, y = leaf.absolute_position
        rect = (x, y, *leaf._size)
        target = focus.spatial_target(candidates, leaf, rect, direction)
        if target is None and wrap:
            target = focus.wrap_target(candidates, leaf, rect, direction)
        if target is None:
            return False
        self._focus_to(target)
        return True

    def _focus_to(self, widget: Component) -> None:
        root = widget.root
        if hasattr(root, "_focus_descendant"):
            root._focus_descendant(widget)

    def _fallback(self, event: Event) -> bool:
        """The root's last word on an input nobody took: Tab order, and wrapping moves."""
        if not isinstance(event, _INPUTS) or is_press(event) == self.keys.on_release:
            return False
        action = self.actions.action_for(event)
        if action in (UIAction.FOCUS_NEXT, UIAction.FOCUS_PREVIOUS):
            step = 1 if action is UIAction.FOCUS_NEXT else -1
            leaf = self.focused
            neighbor = None
            if leaf is not None:
                neighbor = focus.explicit_neighbor(leaf, "next" if step > 0 else "previous")
            target = neighbor or focus.tab_target(self, leaf, step)
            if target is None:
                return False
            self._focus_to(target)
            self._clear_hover()
            return True
        if action in (UIAction.HOME, UIAction.END):
            order = [widget for widget, _ in focus.focusable_leaves(self)]  # type: ignore[arg-type]
            if not order:
                return False
            self._focus_to(order[0] if action is UIAction.HOME else order[-1])
            self._clear_hover()  # type: ignore[attr-defined]
            return True
        intent = self._intent(event)
        if intent is None or intent[0] == "activate":
            return False
        kind, direction = intent
        if not self.keys.wrap:
            return kind != "move"
        moved = self._navigate(kind, direction, wrap=True)
        return moved or kind != "move"


__all__ = ["DEFAULT_KEYS", "Navigation", "NavigationKeys"]
