"""The Controls tab of Settings: rebind the player's keys and gamepad buttons, after the book's.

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
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, Any

from guikit import Button, Label, VBox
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
from guikit.gui.layout import FormRow
from guikit.i18n import N_, Msg, tr
from guikit.input import KeyBindings

from . import look
from .common import weak_callback
from .key_names import key_name
from .logic import actions

if TYPE_CHECKING:
    from .base import DemoScreen

Action = actions.Action

logger = logging.getLogger(__name__)

WAITING_TEXT = N_("press a key...")
WAITING_BUTTON_TEXT = N_("or a button...")
NO_BUTTON_TEXT = "-"
CANCEL_KEY = Key.ESCAPE
CANCEL_BUTTON = ControllerButton.B


class ControlsPage:
    """The rebinding list: rows of (action button, key, gamepad button), and Reset.

    Args:
        context: the demo's context (`bindings`, `bindings_path`, fonts).
        show_notice: called with a line for the player ("Move Left is now on D").

    Attributes:
        widget: the page's root (a VBox of the rows).
        grid: the column of rows (a header row, then one row per action).
        rows: the rows (FormRows of three cells), the header first.
        binding_buttons: the toggle button of each action, in the bindings' order.
        key_labels: the label showing each action's key.
        button_labels: the label showing each action's gamepad button.
        reset_button: "Reset to defaults" (not in `widget`: the screen places it).
    """

    def __init__(self, context: Any, show_notice: Callable[[str], None]) -> None:
        self.bindings: KeyBindings[Action] = context.bindings
        self.bindings_path: Path | None = getattr(context, "bindings_path", None)
        self._show_notice = show_notice
        self.widget = VBox(align="center")
        self.grid = self.widget.pack(VBox(align="start"))
        bold = look.font(context, bold=True)
        header = self.grid.pack(FormRow(align="center"))
        self.headings = [header.pack(look.role(Label(text, font=look.font(context)), "subtle"))
                         for text in (Msg("Action"), Msg("Key"), Msg("Gamepad"))]
        self.rows = [header]
        self.binding_buttons: dict[Action, Button] = {}
        self.key_labels: dict[Action, Label] = {}
        self.button_labels: dict[Action, Label] = {}
        for action in self.bindings.actions:
            row = self.grid.pack(FormRow(align="center"))
            self.rows.append(row)
            self.binding_buttons[action] = row.pack(Button(
                action.message, toggle=True, on_click=weak_callback(self._begin_rebind, action)))
            self.key_labels[action] = row.pack(look.role(Label("", font=bold), "key"))
            self.button_labels[action] = row.pack(look.role(Label("", font=bold), "gamepad"))
        # Packed by the screen, in its footer beside Back (shown with this page).
        self.reset_button = Button(Msg("Reset to defaults"), on_click=weak_callback(self._reset))
        # What went down while waiting: only their releases bind (or cancel).
        self._keys_down: set[Key] = set()
        self._buttons_down: set[ControllerButton] = set()
        self.update_labels()

    # -- layout -------------------------------------------------------------------------------

    def fit(self, screen: DemoScreen, width: int) -> None:
        """Size the rows for `screen`'s window, the page `width` pixels wide."""
        row_height = screen.px(31)
        gap = screen.px(18)
        self.grid.spacing = screen.px(4)
        self.widget.spacing = screen.px(12)
        self.widget.padding = (0, screen.px(4))
        text_size = screen.text_px(17)
        button_width = max(screen.px(240), round(width * 0.36))
        for button in self.binding_buttons.values():
            button.text_size = text_size
            need_width, need_height = button.measure(button.layout_theme)
            button.size = (max(button_width, need_width), max(row_height, need_height))
        for label in self.headings:
            label.text_size = screen.text_px(14)
        key_width, pad_width = self._size_columns(screen.text_px(18))
        # Too narrow for the three columns (a small window, a long language): each action
        # above its key and button, which keep their two columns.
        room = width - screen.px(20)  # a vertical scroll bar may take its width
        widest = max(button.size[0] for button in self.binding_buttons.values())
        stacked = widest + key_width + pad_width + 2 * gap > room
        if stacked:  # more room between the actions than inside one: the pairs read as such
            self.grid.spacing = screen.px(12)
            key_width, pad_width = self._fit_stacked(screen, room, gap, row_height)
        widths = (0 if stacked else button_width, key_width, pad_width)
        for row in self.rows:
            row.spacing = gap
            row.line_gap = screen.px(2)
            row.stacked = stacked
            for cell, cell_width in zip(row.children, widths, strict=True):
                cell.min_size = (cell_width, 0)

    def _size_columns(self, text_size: int) -> tuple[float, float]:
        """The key and gamepad labels at `text_size`; the widths of their columns (the
        key column fits "press a key...", so the rows do not move while waiting)."""
        for label in (*self.key_labels.values(), *self.button_labels.values()):
            label.text_size = text_size
        key_width = max(label.font.measure(tr(WAITING_TEXT), label.text_size)[0]
                        for label in self.key_labels.values())
        pad_width = max(label.font.measure(name, label.text_size)[0]
                        for label in self.button_labels.values()
                        for name in (tr(WAITING_BUTTON_TEXT), tr("Right Shoulder")))
        return key_width, pad_width

    def _fit_stacked(self, screen: DemoScreen, room: float, gap: float,
                     row_height: float) -> tuple[float, float]:
        """Stacked rows within `room`: the action buttons no wider than it, and the key
        and gamepad line too, their text a pixel smaller at a time (down to
        `look.MIN_TEXT_SIZE`) while either is wider, as `look.fit_width` shrinks a label
        (a portrait window, or pseudo at a text size of 200%, ran them off the page)."""
        for button in self.binding_buttons.values():
            need_width, need_height = button.measure(button.layout_theme)
            while need_width > room and button.text_size > look.MIN_TEXT_SIZE:
                button.text_size -= 1
                need_width, need_height = button.measure(button.layout_theme)
            button.size = (max(need_width, min(button.size[0], room)),
                           max(row_height, need_height))
        size = screen.text_px(18)
        key_width, pad_width = self._size_columns(size)
        while key_width + gap + pad_width > room and size > look.MIN_TEXT_SIZE:
            size -= 1
            key_width, pad_width = self._size_columns(size)
        action, key, pad = self.headings  # each within its column, as the labels under it
        look.fit_width([action], room)
        look.fit_width([key], key_width)
        look.fit_width([pad], pad_width)
        return key_width, pad_width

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
        self.key_labels[action].text = Msg(WAITING_TEXT)
        self.button_labels[action].text = Msg(WAITING_BUTTON_TEXT)
        # Short enough for one line at 320 pixels wide.
        self._show_notice(Msg("{action}: press a key or button (Esc/B cancels)",
                              action=action.message))

    def _stop_waiting(self, action: Action) -> None:
        self.binding_buttons[action].deactivate()
        self._keys_down.clear()
        self._buttons_down.clear()

    def _finish_rebind(self, action: Action, key: Key) -> None:
        self._stop_waiting(action)
        if key == CANCEL_KEY:
            self._show_notice(Msg("{action} stays on {key}", action=action.message,
                                  key=self._key_name(action)))
        else:
            old_key = self.bindings.key_for(action)
            other = self.bindings.assign(action, key)
            if other is not None:
                self._show_notice(Msg("{action} is now on {key}", action=other.message,
                                      key=_name(old_key)))
            else:
                self._show_notice(Msg("{action} is now on {key}", action=action.message,
                                      key=key_name(key)))
            self._save()
        self.update_labels()

    def _finish_button_rebind(self, action: Action, button: ControllerButton) -> None:
        self._stop_waiting(action)
        if button == CANCEL_BUTTON:
            self._show_notice(Msg("{action} stays on {key}", action=action.message,
                                  key=self._button_name(action)))
        else:
            old_button = self.bindings.button_for(action)
            other = self.bindings.assign(action, button)
            if other is None:
                self._show_notice(Msg("{action} is now on {key}", action=action.message,
                                      key=key_name(button)))
            elif old_button is None:
                self._show_notice(Msg("{action} has no gamepad button now", action=other.message))
            else:
                self._show_notice(Msg("{action} is now on {key}", action=other.message,
                                      key=key_name(old_button)))
            self._save()
        self.update_labels()

    def _cancel_by_mouse(self, action: Action) -> None:
        self._keys_down.clear()
        self._buttons_down.clear()
        self._show_notice(Msg("{action} stays on {key}", action=action.message,
                              key=self._key_name(action)))
        self.update_labels()

    def _reset(self) -> None:
        self.bindings.reset()
        self._save()
        self.update_labels()
        self._show_notice(Msg("All keys and buttons are back to their defaults"))

    def _save(self) -> None:
        if self.bindings_path is None:
            return
        try:
            self.bindings.save(self.bindings_path)
        except OSError as error:
            logger.warning("could not save key bindings to %s: %s", self.bindings_path, error)
            self._show_notice(Msg("Could not save the keys: {reason}",
                                  reason=error.strerror or str(error)))

    def _key_name(self, action: Action) -> str | Msg:
        return _name(self.bindings.key_for(action))

    def _button_name(self, action: Action) -> str | Msg:
        button = self.bindings.button_for(action)
        return key_name(button) if button is not None else Msg("no button")

    def update_labels(self) -> None:
        """Show each action's key and button (or the waiting text)."""
        waiting = self.waiting_action
        for action, label in self.key_labels.items():
            label.text = Msg(WAITING_TEXT) if action is waiting else self._key_name(action)
        for action, label in self.button_labels.items():
            button = self.bindings.button_for(action)
            label.text = (Msg(WAITING_BUTTON_TEXT) if action is waiting else
                          key_name(button) if button is not None else NO_BUTTON_TEXT)

    # -- input while waiting ------------------------------------------------------------------

    def handle_while_waiting(self, event: Event, root: Any) -> None:
        """Everything goes here while an action waits for its key; `root` gets the mouse."""
        action = self.waiting_action
        if action is None:
            return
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
            root.handle_event(event)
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
            self._show_notice(Msg("{key} cannot be bound; press another (Esc/B cancels)",
                                  key=_name(code)))
            return
        if isinstance(code, ControllerButton):
            self._buttons_down.add(code)
        else:
            self._keys_down.add(code)


def _name(code: Key | ControllerButton | None) -> str | Msg:
    return key_name(code) if code is not None else Msg("Unknown")


__all__ = ["CANCEL_BUTTON", "CANCEL_KEY", "NO_BUTTON_TEXT", "WAITING_BUTTON_TEXT",
           "WAITING_TEXT", "ControlsPage"]
