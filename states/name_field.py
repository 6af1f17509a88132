"""The Results screen's name entry: a guikit TextInput that keeps a name clean.

Text comes as TextInput events (the platform's keyboard layout and input
methods decide the characters); the field holds at most NAME_LENGTH
characters and refuses any edit that would put a control or format character
into the name. The name it starts with is selected, so the first character
typed replaces it.
"""

from __future__ import annotations

import math
import unicodedata
from collections.abc import Callable
from typing import Any

from guikit.gui.text_input import TextInput

from .logic import highscores

DEFAULT_NAME, NAME_LENGTH = highscores.DEFAULT_NAME, highscores.NAME_LENGTH
clean_name = highscores.clean_name

FIELD_HEIGHT = 1.8
"""The field's height for its text size: one line with room above and below."""
WIDEST = "W"
"""The widest letter a name may hold: the field has room for NAME_LENGTH of them."""


def printable(text: str) -> bool:
    """True when `text` has no control or format characters (bell, escape, bidi overrides)."""
    return all(unicodedata.category(ch)[0] != "C" for ch in text)


def _printable_part(text: str) -> str:
    return "".join(ch for ch in text if unicodedata.category(ch)[0] != "C")


class NameField(TextInput):
    """A TextInput for a high-score name: NAME_LENGTH characters, nothing unprintable.

    Args:
        initial: the name shown at first, selected.
        font: the text's font (the theme's when None).
        on_submit: called with the text when Return (or a controller's A) is pressed.
    """

    def __init__(self, initial: str = "", font: Any = None,
                 on_submit: Callable[[str], object] | None = None) -> None:
        super().__init__(_printable_part(initial)[:NAME_LENGTH], placeholder=DEFAULT_NAME,
                         max_length=NAME_LENGTH, validate=printable, font=font,
                         on_submit=on_submit)
        self.select_all()

    @property
    def name(self) -> str:
        """The name to save: cleaned, or the default name when nothing was typed."""
        return clean_name(self.text)

    def fit(self, width: float, text_size: int, min_text_size: int = 9) -> None:
        """Size the field for the longest name at `text_size` px, at most `width` wide.

        The field is as wide as NAME_LENGTH of the widest letter needs (so no name the
        player can type is cut), and its text shrinks (not below `min_text_size`) when
        that is wider than `width`.
        """
        style = self._style(self.layout_theme)
        font = self._font or style.font
        # Both sides' padding, and the caret past the last letter (both scale with the theme).
        room = 2 * style.padding[0] + style.caret_width
        size = max(1, int(text_size))
        while size > min_text_size and self._need(font, size, room) > width:
            size -= 1
        self.text_size = size
        self.size = (math.ceil(min(max(1.0, width), self._need(font, size, room))),
                     round(size * FIELD_HEIGHT))

    @staticmethod
    def _need(font: Any, size: int, room: float) -> float:
        return font.measure(WIDEST * NAME_LENGTH, size)[0] + room


__all__ = ["FIELD_HEIGHT", "NameField", "printable"]
