"""UI actions: one mapping from keys and controller buttons to what the GUI does.

Widgets never test raw keys for navigation: they ask `UIActions.action_for(event)`
which `UIAction` an input event means, so the keyboard and the gamepad drive
the same code, and a game can rebind either (Godot's `ui_*` actions).

An action is triggered by a *press* (KeyPressed, ControllerButtonPressed,
including their repeats); `action_for` also answers for the matching release
(KeyReleased, ControllerButtonReleased), so a widget that acted on a press can
consume its release too and the host game never sees half of a key.

The mapping is a `guikit.input.KeyBindings[UIAction]` (`UIActions.bindings`),
so menu keys and gamepad buttons are rebound, saved and loaded exactly as a
game's own actions are.
"""

from __future__ import annotations

import enum
import os
from collections.abc import Callable, Iterable, Mapping
from typing import Any

from guikit.input import KeyBindings
from guikit.input.events import (
    ControllerButton,
    ControllerButtonPressed,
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


UI_RESERVED_KEYS: frozenset[Key] = frozenset({Key.UNKNOWN})
"""The keys UI bindings refuse: only the one with no name (Escape is the UI's own cancel)."""

UI_RESERVED_BUTTONS: frozenset[ControllerButton] = frozenset({ControllerButton.GUIDE})
"""The controller buttons UI bindings refuse: the one the system takes."""


def _coerce_table(table: Mapping[Any, Iterable[Any]] | None,
                  parse: Callable[[str], Any]) -> dict[UIAction, tuple[Any, ...]]:
    """action -> inputs with actions and inputs given as members or names."""
    out: dict[UIAction, tuple[Any, ...]] = {}
    for action, inputs in (table or {}).items():
        if isinstance(inputs, str | int):
            inputs = (inputs,)
        out[UIAction.from_name(action)] = tuple(
            parse(code) if isinstance(code, str) else code for code in inputs)
    return out


def default_bindings(keys: Mapping[Any, Iterable[Any]] | None = None,
                     buttons: Mapping[Any, Iterable[Any]] | None = None,
                     ) -> dict[UIAction, tuple[Key | ControllerButton, ...]]:
    """Every UI action with its keys and buttons, in UIAction order: the defaults of `UIActions`.

    Args:
        keys: action -> keys instead of `DEFAULT_KEYS` (actions and keys may be names).
        buttons: action -> buttons instead of `DEFAULT_BUTTONS`.

    Raises:
        ValueError: naming an unknown action, key or controller button name.
    """
    key_table = _coerce_table(DEFAULT_KEYS if keys is None else keys, Key.from_name)
    button_table = _coerce_table(DEFAULT_BUTTONS if buttons is None else buttons,
                                 ControllerButton.from_name)
    return {action: (*key_table.get(action, ()), *button_table.get(action, ()))
            for action in UIAction}


class UIActions:
    """Which keys and controller buttons trigger each UI action, backed by `KeyBindings`.

    The mapping lives in `bindings`, a `guikit.input.KeyBindings[UIAction]`, so a
    game rebinds a menu key or gamepad button exactly as it rebinds its own
    actions (`assign` swaps with the action that had the input), and saves and
    loads it the same way. Every lookup reads the bindings as they are now.

    Args:
        keys: action -> keys (the defaults when omitted); names are accepted.
        buttons: action -> controller buttons (the defaults when omitted).
        bindings: use these bindings instead (then `keys` and `buttons` must be None).

    Raises:
        ValueError: naming an unknown action, key or controller button, or when
            two actions share an input.
    """

    def __init__(self, keys: Mapping[Any, Iterable[Any]] | None = None,
                 buttons: Mapping[Any, Iterable[Any]] | None = None, *,
                 bindings: KeyBindings[UIAction] | None = None) -> None:
        if bindings is not None and (keys is not None or buttons is not None):
            raise ValueError("give UIActions either bindings or keys/buttons, not both")
        if bindings is None:
            bindings = KeyBindings(default_bindings(keys, buttons),
                                   reserved_keys=UI_RESERVED_KEYS,
                                   reserved_buttons=UI_RESERVED_BUTTONS)
        self.bindings: KeyBindings[UIAction] = bindings
        # The last event asked about, its answer, and the bindings it was read from: every
        # container an event bubbles through asks again, so one lookup serves them all.
        self._last: tuple[object, KeyBindings[UIAction], int, UIAction | None] | None = None

    @classmethod
    def load(cls, path: str | os.PathLike[str]) -> UIActions:
        """UI bindings saved by `save` (the defaults for a missing or bad file; never raises)."""
        return cls(bindings=KeyBindings.load(path, default_bindings(),
                                             reserved_keys=UI_RESERVED_KEYS,
                                             reserved_buttons=UI_RESERVED_BUTTONS))

    def save(self, path: str | os.PathLike[str]) -> None:
        """Write the UI bindings atomically (see `KeyBindings.save`)."""
        self.bindings.save(path)

    @property
    def keys(self) -> dict[UIAction, tuple[Key, ...]]:
        """action -> its keys now (a copy)."""
        return {action: self.bindings.keys_for(action) for action in self.bindings.actions}

    @property
    def buttons(self) -> dict[UIAction, tuple[ControllerButton, ...]]:
        """action -> its controller buttons now (a copy)."""
        return {action: self.bindings.buttons_for(action) for action in self.bindings.actions}

    def action_for(self, event: object) -> UIAction | None:
        """The UI action a key or controller button event (press or release) means, or None."""
        bindings = self.bindings
        last = self._last
        if last is not None and last[0] is event and last[1] is bindings \
                and last[2] == bindings.version:
            return last[3]
        action = bindings.action_for_event(event)
        if (action is UIAction.FOCUS_NEXT and isinstance(event, KeyPressed | KeyReleased)
                and event.mods & KeyMod.SHIFT):
            action = UIAction.FOCUS_PREVIOUS
        self._last = (event, bindings, bindings.version, action)
        return action

    def keys_for(self, action: UIAction | str) -> tuple[Key, ...]:
        """The keys bound to `action` (for hints on screen); names like "ui_up" work too.

        Raises:
            ValueError: naming an unknown action name and the known ones.
        """
        return self.bindings.keys_for(UIAction.from_name(action))

    def buttons_for(self, action: UIAction | str) -> tuple[ControllerButton, ...]:
        """The controller buttons bound to `action`.

        Raises:
            ValueError: naming an unknown action name and the known ones.
        """
        return self.bindings.buttons_for(UIAction.from_name(action))

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, UIActions):
            return NotImplemented
        return self.bindings == other.bindings

    __hash__ = None  # type: ignore[assignment]  # mutable

    def __repr__(self) -> str:
        return f"UIActions({self.bindings!r})"


DEFAULT_ACTIONS = UIActions()
"""The shared default mapping; widgets use it unless their root is given another."""


def is_press(event: object) -> bool:
    """Whether the event is a key or controller button press (repeats included)."""
    return isinstance(event, KeyPressed | ControllerButtonPressed)


__all__ = [
    "DEFAULT_ACTIONS",
    "DEFAULT_BUTTONS",
    "DEFAULT_KEYS",
    "UI_RESERVED_BUTTONS",
    "UI_RESERVED_KEYS",
    "UIAction",
    "UIActions",
    "default_bindings",
    "is_press",
]
