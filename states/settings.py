"""The "settings" state: rebind the player's keys and gamepad buttons, after the book's.

Each action has a toggle button with its name and two labels: its key and its
gamepad button. Activating a button waits for the next key or gamepad button
and binds it: a key to the keyboard column, a button to the gamepad column.
The binding is made on the *release* of a key (or button) pressed while
waiting, so the release of the very key that started the capture (Return, or
A on a gamepad, when buttons act on the press) is never captured. Unlike the
book: Escape or B while waiting cancels and keeps the old binding; reserved
inputs (Start, Guide) are refused with a notice and the wait goes on; and an
input that belonged to another action swaps the two (with a notice such as
"Move Left is now on D") instead of leaving the other action unbound. Every
change is saved at once.
"""

from __future__ import annotations

import logging
from pathlib import Path
from typing import Any

from guikit import Button, Container, Label, State, StateStack
from guikit.events import (
    ControllerButton,
    ControllerButtonPressed,
    ControllerButtonReleased,
    Event,
    Key,
    KeyPressed,
    KeyReleased,
    MouseButtonPressed,
    MouseButtonReleased,
    MouseMoved,
)
from guikit.input import KeyBindings

from . import look
from .actions import Action
from .common import weak_callback

logger = logging.getLogger(__name__)

NOTICE_SECONDS = 4.0
"""How long a notice ("Move Left is now on D") stays up."""

WAITING_TEXT = "press a key..."
WAITING_BUTTON_TEXT = "or a button..."
NO_BUTTON_TEXT = "-"
HINT = "W/S or Up/Down to move, Return to choose, Escape (or B) to go back"
CANCEL_KEY = Key.ESCAPE
CANCEL_BUTTON = ControllerButton.B


class SettingsState(State):
    """Key rebinding; the states below see no events.

    Attributes:
        binding_buttons: the toggle button of each action, in the bindings' order.
        key_labels: the label showing each action's key.
        button_labels: the label showing each action's gamepad button.
        notice: the text of the notice shown now ("" when none).
    """

    opaque = True

    def __init__(self, stack: StateStack, context: Any) -> None:
        super().__init__(stack, context)
        self.bindings: KeyBindings[Action] = context.bindings
        self.bindings_path: Path | None = getattr(context, "bindings_path", None)
        self.container = Container()
        self.binding_buttons: dict[Action, Button] = {}
        self.key_labels: dict[Action, Label] = {}
        self.button_labels: dict[Action, Label] = {}
        for action in self.bindings.actions:
            button = Button(action.label, toggle=True,
                            on_click=weak_callback(self._begin_rebind, action))
            self.binding_buttons[action] = self.container.pack(button)
            label = Label("", color=look.ACCENT_COLOR, font=look.font(self.context, bold=True))
            self.key_labels[action] = self.container.pack(label)
            pad = Label("", color=look.SUBTLE_COLOR, font=look.font(self.context, bold=True))
            self.button_labels[action] = self.container.pack(pad)
        self.reset_button = self.container.pack(
            Button("Reset to defaults", on_click=weak_callback(self._reset)))
        self.back_button = self.container.pack(
            Button("Back", on_click=weak_callback(self.request_stack_pop)))
        self.notice = ""
        self._notice_left = 0.0
        # What went down while waiting: only their releases bind (or cancel).
        self._keys_down: set[Key] = set()
        self._buttons_down: set[ControllerButton] = set()
        self._laid_out_for: tuple[int, int] | None = None
        self._update_labels()
        self._layout()

    # -- rebinding ----------------------------------------------------------------------------

    @property
    def waiting_action(self) -> Action | None:
        """The action waiting for its new key (its button is active), or None."""
        for action, button in self.binding_buttons.items():
            if button.is_active:
                return action
        return None

    def _begin_rebind(self, action: Action) -> None:
        self._keys_down.clear()
        self._buttons_down.clear()
        self.key_labels[action].text = WAITING_TEXT
        self.button_labels[action].text = WAITING_BUTTON_TEXT
        self._show_notice(f"Press the new key or gamepad button for {action.label} "
                          "(Escape or B cancels)")

    def _stop_waiting(self, action: Action) -> None:
        self.binding_buttons[action].deactivate()
        self._keys_down.clear()
        self._buttons_down.clear()

    def _finish_rebind(self, action: Action, key: Key) -> None:
        self._stop_waiting(action)
        if key == CANCEL_KEY:
            self._show_notice(f"{action.label} stays on {self._key_name(action)}")
        else:
            old_key = self.bindings.key_for(action)
            other = self.bindings.assign(action, key)
            if other is not None:
                self._show_notice(f"{other.label} is now on {_name(old_key)}")
            else:
                self._show_notice(f"{action.label} is now on {key.display_name}")
            self._save()
        self._update_labels()

    def _finish_button_rebind(self, action: Action, button: ControllerButton) -> None:
        self._stop_waiting(action)
        if button == CANCEL_BUTTON:
            self._show_notice(f"{action.label} stays on {self._button_name(action)}")
        else:
            old_button = self.bindings.button_for(action)
            other = self.bindings.assign(action, button)
            if other is None:
                self._show_notice(f"{action.label} is now on {button.display_name}")
            elif old_button is None:
                self._show_notice(f"{other.label} has no gamepad button now")
            else:
                self._show_notice(f"{other.label} is now on {old_button.display_name}")
            self._save()
        self._update_labels()

    def _cancel_by_mouse(self, action: Action) -> None:
        self._keys_down.clear()
        self._buttons_down.clear()
        self._show_notice(f"{action.label} stays on {self._key_name(action)}")
        self._update_labels()

    def _reset(self) -> None:
        self.bindings.reset()
        self._save()
        self._update_labels()
        self._show_notice("All keys and buttons are back to their defaults")

    def _save(self) -> None:
        if self.bindings_path is None:
            return
        try:
            self.bindings.save(self.bindings_path)
        except OSError as error:
            logger.warning("could not save key bindings to %s: %s", self.bindings_path, error)
            self._show_notice(f"Could not save the keys: {error.strerror or error}")

    def _key_name(self, action: Action) -> str:
        return _name(self.bindings.key_for(action))

    def _button_name(self, action: Action) -> str:
        button = self.bindings.button_for(action)
        return button.display_name if button is not None else "no button"

    def _update_labels(self) -> None:
        waiting = self.waiting_action
        for action, label in self.key_labels.items():
            label.text = WAITING_TEXT if action is waiting else self._key_name(action)
        for action, label in self.button_labels.items():
            button = self.bindings.button_for(action)
            label.text = (WAITING_BUTTON_TEXT if action is waiting else
                          button.display_name if button is not None else NO_BUTTON_TEXT)
        self._place_labels()

    def _show_notice(self, text: str) -> None:
        self.notice = text
        self._notice_left = NOTICE_SECONDS

    # -- the state ----------------------------------------------------------------------------

    def handle_event(self, event: Event) -> bool:
        """Bind, cancel, or let the buttons have the event; never passes it down."""
        self._layout()
        waiting = self.waiting_action
        if waiting is not None:
            self._handle_while_waiting(waiting, event)
        elif _is_back(event):
            self.request_stack_pop()
        else:
            self.container.handle_event(event)
        return False

    def _handle_while_waiting(self, action: Action, event: Event) -> None:
        if isinstance(event, KeyPressed | ControllerButtonPressed):
            self._note_press(event)
        elif isinstance(event, KeyReleased):
            if event.key in self._keys_down:  # not the release of the key that began the wait
                self._keys_down.discard(event.key)
                self._finish_rebind(action, event.key)
        elif isinstance(event, ControllerButtonReleased):
            if event.button in self._buttons_down:
                self._buttons_down.discard(event.button)
                self._finish_button_rebind(action, ControllerButton(event.button))
        elif isinstance(event, MouseMoved | MouseButtonPressed | MouseButtonReleased):
            # A click on the waiting button releases it: a mouse user's way to cancel.
            self.container.handle_event(event)
            if not self.binding_buttons[action].is_active:
                self._cancel_by_mouse(action)

    def _note_press(self, event: KeyPressed | ControllerButtonPressed) -> None:
        """Remember a fresh press; a reserved one is refused at once with a notice."""
        if event.repeat:
            return
        if isinstance(event, KeyPressed):
            code: Key | ControllerButton = event.key
            cancel = CANCEL_KEY
        else:
            code, cancel = ControllerButton(event.button), CANCEL_BUTTON
        if code != cancel and self.bindings.is_reserved(code):
            self._show_notice(f"{_name(code)} cannot be bound; press another "
                              "(Escape or B cancels)")
            return
        if isinstance(code, ControllerButton):
            self._buttons_down.add(code)
        else:
            self._keys_down.add(code)

    def update(self, dt: float) -> bool:
        """Let the notice time out."""
        if self._notice_left > 0.0:
            self._notice_left -= dt
            if self._notice_left <= 0.0 and self.waiting_action is None:
                self.notice = ""
        return True

    # -- layout and drawing -------------------------------------------------------------------

    def _layout(self) -> None:
        size = look.screen_size(self.context)
        if size == self._laid_out_for:
            return
        self._laid_out_for = size
        width, height = size
        s = height / look.DESIGN_HEIGHT
        self._row_height = round(36 * s)
        row_step = round(44 * s)
        button_width = round(300 * s)
        self._rows_top = round(128 * s)
        centre = width / 2
        self._button_left = round(centre - 330 * s)
        self._label_left = round(centre + 0 * s)
        self._pad_label_left = round(centre + 165 * s)
        text_size = look.scaled(17, height)
        for index, button in enumerate(self.binding_buttons.values()):
            button.position = (self._button_left, self._rows_top + index * row_step)
            button.size = (button_width, self._row_height)
            button.text_size = text_size
        for label in (*self.key_labels.values(), *self.button_labels.values()):
            label.text_size = look.scaled(19, height)
        self._rows_bottom = self._rows_top + len(self.binding_buttons) * row_step
        bottom_width, bottom_height = round(250 * s), round(44 * s)
        bottom_top = round(height - 92 * s)
        gap = round(20 * s)
        self.reset_button.position = (round(centre - gap / 2 - bottom_width), bottom_top)
        self.back_button.position = (round(centre + gap / 2), bottom_top)
        for button in (self.reset_button, self.back_button):
            button.size = (bottom_width, bottom_height)
            button.text_size = look.scaled(19, height)
        self._place_labels()

    def _place_labels(self) -> None:
        if self._laid_out_for is None:
            return
        for labels, left in ((self.key_labels, self._label_left),
                             (self.button_labels, self._pad_label_left)):
            for action, label in labels.items():
                _, top = self.binding_buttons[action].position
                label.position = (left, round(top + (self._row_height - label.size[1]) / 2))

    def draw(self, renderer: Any) -> None:
        """Background, heading, the panel of bindings, the notice and the buttons."""
        self._layout()
        width, height = look.screen_size(self.context)
        s = height / look.DESIGN_HEIGHT
        look.draw_background(renderer, width, height)
        look.text_centred(renderer, "Settings", width / 2, round(28 * s),
                          size=look.scaled(46, height), color=look.TITLE_COLOR,
                          font=look.font(self.context, bold=True))
        panel = (round(width / 2 - 350 * s), self._rows_top - round(14 * s), round(700 * s),
                 self._rows_bottom - self._rows_top + round(20 * s))
        look.fill(renderer, panel, look.PANEL_COLOR)
        heading_top = self._rows_top - round(36 * s)
        for heading, left in (("Key", self._label_left), ("Gamepad", self._pad_label_left)):
            renderer.text(heading, (left, heading_top), font=look.font(self.context),
                          size=look.scaled(15, height), color=look.SUBTLE_COLOR)
        self.container.draw(renderer)
        notice = self.notice or HINT
        color = look.ACCENT_COLOR if self.notice else look.SUBTLE_COLOR
        look.text_centred(renderer, notice, width / 2, self._rows_bottom + round(18 * s),
                          size=look.scaled(18, height), color=color,
                          font=look.font(self.context))


def _is_back(event: Event) -> bool:
    """Escape or B let go: leave the screen (on the release, so no half reaches the menu)."""
    if isinstance(event, KeyReleased):
        return event.key == CANCEL_KEY
    return isinstance(event, ControllerButtonReleased) and event.button == CANCEL_BUTTON


def _name(code: Key | ControllerButton | None) -> str:
    return code.display_name if code is not None else "Unknown"


__all__ = ["NOTICE_SECONDS", "WAITING_BUTTON_TEXT", "WAITING_TEXT", "SettingsState"]
