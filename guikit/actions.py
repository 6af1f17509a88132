"""UI actions: one mapping from keys and controller buttons to what the GUI does.

Widgets never test raw keys for navigation: they ask `UIActions.action_for(event)`
which `UIAction` an input event means, so the keyboard and the gamepad drive
the same code, and a game can rebind either (Godot's `ui_*` actions).

An action is triggered by a *press* (KeyPressed, ControllerButtonPressed,
including their repeats); `action_for` also answers for the matching release
(KeyReleased, ControllerButtonReleased), so a widget that acted on a press can
consume its release too and the host game never sees half of a key.
"""

from __future__ import annotations

import enum
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field

from guikit.events import (
    ControllerButton,
    ControllerButtonPressed,
    ControllerButtonReleased,
    Key,
    KeyMod,
    KeyPressed,
    KeyReleased,
)


class UIAction(enum.StrEnum):
    """What an input means to the GUI."""

    UP = "ui_up"
    DOWN = "ui_down"
    LEFT = "ui_left"
    RIGHT = "ui_right"
    ACCEPT = "ui_accept"
    CANCEL = "ui_cancel"
    FOCUS_NEXT = "ui_focus_next"
    FOCUS_PREVIOUS = "ui_focus_previous"
    NEXT_TAB = "ui_next_tab"
    PREVIOUS_TAB = "ui_previous_tab"
    PAGE_UP = "ui_page_up"
    PAGE_DOWN = "ui_page_down"
    HOME = "ui_home"
    END = "ui_end"

    @classmethod
    def from_name(cls, text: str) -> UIAction:
        """The action called `text` ("ui_up" or "up").

        Raises:
            ValueError: naming the text and the known actions.
        """
        name = str(text).strip().lower()
        for action in cls:
            if name in (action.value, action.value.removeprefix("ui_")):
                return action
        known = ", ".join(action.value for action in cls)
        raise ValueError(f"unknown UI action {text!r}; known: {known}")


DEFAULT_KEYS: Mapping[UIAction, tuple[Key, ...]] = {
    UIAction.UP: (Key.UP, Key.W),
    UIAction.DOWN: (Key.DOWN, Key.S),
    UIAction.LEFT: (Key.LEFT,),
    UIAction.RIGHT: (Key.RIGHT,),
    UIAction.ACCEPT: (Key.RETURN, Key.SPACE, Key.KP_ENTER),
    UIAction.CANCEL: (Key.ESCAPE,),
    UIAction.FOCUS_NEXT: (Key.TAB,),
    UIAction.NEXT_TAB: (Key.E,),
    UIAction.PREVIOUS_TAB: (Key.Q,),
    UIAction.PAGE_UP: (Key.PAGEUP,),
    UIAction.PAGE_DOWN: (Key.PAGEDOWN,),
    UIAction.HOME: (Key.HOME,),
    UIAction.END: (Key.END,),
}
"""The keyboard's default UI keys. Shift+Tab means FOCUS_PREVIOUS (see `action_for`)."""

DEFAULT_BUTTONS: Mapping[UIAction, tuple[ControllerButton, ...]] = {
    UIAction.UP: (ControllerButton.DPAD_UP,),
    UIAction.DOWN: (ControllerButton.DPAD_DOWN,),
    UIAction.LEFT: (ControllerButton.DPAD_LEFT,),
    UIAction.RIGHT: (ControllerButton.DPAD_RIGHT,),
    UIAction.ACCEPT: (ControllerButton.A,),
    UIAction.CANCEL: (ControllerButton.B,),
    UIAction.NEXT_TAB: (ControllerButton.RIGHT_SHOULDER,),
    UIAction.PREVIOUS_TAB: (ControllerButton.LEFT_SHOULDER,),
}
"""The gamepad's default UI buttons (the left stick arrives as D-pad presses)."""


def _invert(table: Mapping[UIAction, Iterable[object]]) -> dict[object, UIAction]:
    lookup: dict[object, UIAction] = {}
    for action, inputs in table.items():
        for code in inputs:
            lookup.setdefault(code, action)
    return lookup


@dataclass
class UIActions:
    """Which keys and controller buttons trigger each UI action.

    Args:
        keys: action -> keys (the defaults when omitted).
        buttons: action -> controller buttons (the defaults when omitted).
    """

    keys: Mapping[UIAction, tuple[Key, ...]] = field(default_factory=lambda: dict(DEFAULT_KEYS))
    buttons: Mapping[UIAction, tuple[ControllerButton, ...]] = field(
        default_factory=lambda: dict(DEFAULT_BUTTONS)
    )

    def __post_init__(self) -> None:
        self._by_key = _invert(self.keys)
        self._by_button = _invert(self.buttons)

    def action_for(self, event: object) -> UIAction | None:
        """The UI action a key or controller button event (press or release) means, or None."""
        if isinstance(event, KeyPressed | KeyReleased):
            action = self._by_key.get(event.key)
            if action is UIAction.FOCUS_NEXT and event.mods & KeyMod.SHIFT:
                return UIAction.FOCUS_PREVIOUS
            return action
        if isinstance(event, ControllerButtonPressed | ControllerButtonReleased):
            return self._by_button.get(event.button)
        return None

    def keys_for(self, action: UIAction) -> tuple[Key, ...]:
        """The keys bound to `action` (for hints on screen)."""
        return tuple(self.keys.get(action, ()))

    def buttons_for(self, action: UIAction) -> tuple[ControllerButton, ...]:
        """The controller buttons bound to `action`."""
        return tuple(self.buttons.get(action, ()))


DEFAULT_ACTIONS = UIActions()
"""The shared default mapping; widgets use it unless their root is given another."""


def is_press(event: object) -> bool:
    """Whether the event is a key or controller button press (repeats included)."""
    return isinstance(event, KeyPressed | ControllerButtonPressed)


__all__ = [
    "DEFAULT_ACTIONS",
    "DEFAULT_BUTTONS",
    "DEFAULT_KEYS",
    "UIAction",
    "UIActions",
    "is_press",
]
