"""The "settings" state: rebind the player's keys, after the book's SettingsState.

Each action has a toggle button with its name and a label with its key.
Activating a button waits for the next key release and binds that key. Unlike
the book: Escape while waiting cancels and keeps the old key, and a key that
belonged to another action swaps the two (with a notice such as "Move Left is
now on D") instead of leaving the other action unbound. Every change is saved
at once.
"""

from __future__ import annotations

import logging
from pathlib import Path
from typing import Any

from guikit import Button, Container, Label, State, StateStack
from guikit.events import (
    Event,
    Key,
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
HINT = "W/S or Up/Down to move, Return to choose, Escape to go back"


class SettingsState(State):
    """Key rebinding; the states below see no events.

    Attributes:
        binding_buttons: the toggle button of each action, in the bindings' order.
        key_labels: the label showing each action's key.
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
        for action in self.bindings.actions:
            button = Button(action.label, toggle=True,
                            on_click=weak_callback(self._begin_rebind, action))
            self.binding_buttons[action] = self.container.pack(button)
            label = Label("", color=look.ACCENT_COLOR, font=look.font(self.context, bold=True))
            self.key_labels[action] = self.container.pack(label)
        self.reset_button = self.container.pack(
            Button("Reset to defaults", on_click=weak_callback(self._reset)))
        self.back_button = self.container.pack(
            Button("Back", on_click=weak_callback(self.request_stack_pop)))
        self.notice = ""
        self._notice_left = 0.0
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
        self.key_labels[action].text = WAITING_TEXT
        self._show_notice(f"Press the new key for {action.label} (Escape cancels)")

    def _finish_rebind(self, action: Action, key: Key) -> None:
        self.binding_buttons[action].deactivate()
        if key == Key.ESCAPE:
            self._show_notice(f"{action.label} stays on {self._key_name(action)}")
        else:
            old_key = self.bindings.key_for(action)
            other = self.bindings.assign(action, key)
            if other is not None:
                self._show_notice(f"{other.label} is now on {old_key.display_name}")
            else:
                self._show_notice(f"{action.label} is now on {key.display_name}")
            self._save()
        self._update_labels()

    def _cancel_by_mouse(self, action: Action) -> None:
        self._show_notice(f"{action.label} stays on {self._key_name(action)}")
        self._update_labels()

    def _reset(self) -> None:
        self.bindings.reset()
        self._save()
        self._update_labels()
        self._show_notice("All keys are back to their defaults")

    def _save(self) -> None:
        if self.bindings_path is None:
            return
        try:
            self.bindings.save(self.bindings_path)
        except OSError as error:
            logger.warning("could not save key bindings to %s: %s", self.bindings_path, error)
            self._show_notice(f"Could not save the keys: {error.strerror or error}")

    def _key_name(self, action: Action) -> str:
        key = self.bindings.key_for(action)
        return key.display_name if key is not None else "Unknown"

    def _update_labels(self) -> None:
        waiting = self.waiting_action
        for action, label in self.key_labels.items():
            label.text = WAITING_TEXT if action is waiting else self._key_name(action)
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
        elif isinstance(event, KeyReleased) and event.key == Key.ESCAPE:
            self.request_stack_pop()
        else:
            self.container.handle_event(event)
        return False

    def _handle_while_waiting(self, action: Action, event: Event) -> None:
        if isinstance(event, KeyReleased):
            if event.key != Key.UNKNOWN:  # a key guikit cannot name cannot be saved either
                self._finish_rebind(action, event.key)
        elif isinstance(event, MouseMoved | MouseButtonPressed | MouseButtonReleased):
            # A click on the waiting button releases it: a mouse user's way to cancel.
            self.container.handle_event(event)
            if not self.binding_buttons[action].is_active:
                self._cancel_by_mouse(action)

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
        self._rows_top = round(112 * s)
        centre = width / 2
        self._button_left = round(centre - 290 * s)
        self._label_left = round(centre + 50 * s)
        text_size = look.scaled(17, height)
        for index, button in enumerate(self.binding_buttons.values()):
            button.position = (self._button_left, self._rows_top + index * row_step)
            button.size = (button_width, self._row_height)
            button.text_size = text_size
        for label in self.key_labels.values():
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
        for action, label in self.key_labels.items():
            _, top = self.binding_buttons[action].position
            label.position = (self._label_left, round(top + (self._row_height - label.size[1]) / 2))

    def draw(self, renderer: Any) -> None:
        """Background, heading, the panel of bindings, the notice and the buttons."""
        self._layout()
        width, height = look.screen_size(self.context)
        s = height / look.DESIGN_HEIGHT
        look.draw_background(renderer, width, height)
        look.text_centred(renderer, "Settings", width / 2, round(28 * s),
                          size=look.scaled(46, height), color=look.TITLE_COLOR,
                          font=look.font(self.context, bold=True))
        panel = (round(width / 2 - 310 * s), self._rows_top - round(14 * s), round(620 * s),
                 self._rows_bottom - self._rows_top + round(20 * s))
        look.fill(renderer, panel, look.PANEL_COLOR)
        self.container.draw(renderer)
        notice = self.notice or HINT
        color = look.ACCENT_COLOR if self.notice else look.SUBTLE_COLOR
        look.text_centred(renderer, notice, width / 2, self._rows_bottom + round(18 * s),
                          size=look.scaled(18, height), color=color,
                          font=look.font(self.context))


__all__ = ["NOTICE_SECONDS", "WAITING_TEXT", "SettingsState"]
