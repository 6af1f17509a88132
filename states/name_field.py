"""A one-line name entry built on a Label, for the Results screen's new high score.

It takes TextInput events (so the platform's keyboard layout and input methods
decide the characters), Backspace deletes, and the text is kept clean as it is
typed: no control characters, at most NAME_LENGTH characters. The name it
starts with is shown selected, so the first character typed replaces it. The
TextInput widget of guikit's widget set replaces this once it lands.
"""

from __future__ import annotations

import unicodedata
from typing import Any

from guikit.events import Event, Key, KeyPressed, TextInput
from guikit.gui.component import Component
from guikit.gui.label import Label

from .highscores import NAME_LENGTH, clean_name

FIELD_COLOR = (0.07, 0.09, 0.16, 0.92)
FIELD_BORDER = (0.98, 0.76, 0.35, 1.0)
SELECTION = (0.98, 0.76, 0.35, 0.35)


def _printable(text: str) -> str:
    return "".join(ch for ch in text if unicodedata.category(ch)[0] != "C")


class NameField(Component):
    """The text typed so far, drawn in a box with a caret; laid out like any widget.

    Args:
        initial: the name shown at first, selected.
        font: the label's font.

    Attributes:
        text: the name as typed (cleaned on every change).
        label: the Label that shows it.
    """

    def __init__(self, initial: str = "", font: Any = None) -> None:
        super().__init__(size=(200.0, 30.0))
        self.text = _printable(initial)[:NAME_LENGTH]
        self.label = Label(self.text, font=font)
        self.selected_all = bool(self.text)
        self.caret_on = True

    @property
    def is_selectable(self) -> bool:
        """False: the Results screen gives it every key while the name is asked for."""
        return False

    def handle_event(self, event: Event) -> bool:
        """Typing and Backspace; True when the event changed or belonged to the field."""
        if isinstance(event, TextInput):
            typed = _printable(event.text)
            if not typed:
                return True
            base = "" if self.selected_all else self.text
            self.text = (base + typed)[:NAME_LENGTH]
            self.selected_all = False
        elif isinstance(event, KeyPressed) and event.key == Key.BACKSPACE:
            self.text = "" if self.selected_all else self.text[:-1]
            self.selected_all = False
        else:
            return False
        self.label.text = self.text
        self.invalidate()
        return True

    @property
    def name(self) -> str:
        """The name to save: cleaned, or the default name when nothing was typed."""
        return clean_name(self.text)

    def fit(self, width: float, text_size: int) -> None:
        """Size the box for `text_size` px text, `width` pixels wide."""
        self.label.text_size = text_size
        self.size = (round(width), round(text_size * 1.6))

    def blink(self, caret_on: bool) -> None:
        """Show or hide the caret."""
        if caret_on != self.caret_on:
            self.caret_on = caret_on
            self.invalidate()

    def draw(self, renderer: Any) -> None:
        """The box, its border, the text (highlighted while selected) and the caret."""
        x, y = self._position
        w, h = self._size
        border = max(1, round(h / 18))
        renderer.fill_rect((x - border, y - border, w + 2 * border, h + 2 * border), FIELD_BORDER)
        renderer.fill_rect((x, y, w, h), FIELD_COLOR)
        text_size = self.label.text_size
        lw, lh = self.label.size
        lx, ly = x + round(text_size * 0.5), y + round((h - lh) / 2)
        self.label.position = (lx, ly)
        if self.selected_all and self.text:
            renderer.fill_rect((lx - 1, ly, lw + 2, lh), SELECTION)
        self.label.draw(renderer)
        if self.caret_on and not self.selected_all:
            renderer.fill_rect((lx + lw + 1, y + h * 0.2, max(1, border), h * 0.6), FIELD_BORDER)


__all__ = ["NameField"]
