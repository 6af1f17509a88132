"""The editing model of a single-line text field, free of drawing and events.

`TextEditModel` holds the text, the caret, the selection anchor and an IME
composition, and knows every edit a field offers: inserting (typed or pasted),
deleting backwards and forwards (by character or by word, or the selection),
moving by character, by word and to either end, extending the selection with
Shift, selecting a word or everything. `guikit.TextInput` maps keys and clicks
onto it; tests drive it directly.

Positions are indices into `text` (code points), from 0 to `len(text)`; the
caret and the anchor always lie in that range, and the selection is the span
between them. Every edit goes through one gate that applies `max_length`
(in characters) and the `validate` callback: an edit either happens whole or
not at all, so the text is always one the field accepted.

The composition (SDL's TEXTEDITING, an input method's text in progress) is kept
beside the text, never in it: it only becomes text when the input method
commits it (a TextInput event, i.e. `insert`).
"""

from __future__ import annotations

import logging
import unicodedata
from collections.abc import Callable
from dataclasses import dataclass

log = logging.getLogger(__name__)

Validator = Callable[[str], object]
"""`validate(new_text)`: truthy lets the edit happen, falsy (or raising) refuses it."""

_LINE_BREAKS = "\r\n\v\f\x1c\x1d\x1e\x85\u2028\u2029"


def single_line(text: str) -> str:
    """What of `text` can go into a one-line field.

    Leading line breaks are dropped, then everything from the next line break
    on; tabs become spaces and other control characters are removed. So a
    pasted "name\\n" gives "name" and "first line\\nsecond" gives "first line".
    """
    stripped = text.lstrip(_LINE_BREAKS)
    for index, char in enumerate(stripped):
        if char in _LINE_BREAKS:
            stripped = stripped[:index]
            break
    stripped = stripped.replace("\t", " ")
    return "".join(char for char in stripped if unicodedata.category(char) != "Cc")


def char_class(char: str) -> int:
    """0 for whitespace, 1 for word characters (letters, digits, "_"), 2 for the rest."""
    if char.isspace():
        return 0
    if char.isalnum() or char == "_":
        return 1
    return 2


def previous_word_start(text: str, index: int) -> int:
    """Where Ctrl+Left goes from `index`: the start of the word before it.

    Whitespace before `index` is skipped, then the run of characters of one
    class (a word, or a run of punctuation).
    """
    index = max(0, min(index, len(text)))
    while index > 0 and char_class(text[index - 1]) == 0:
        index -= 1
    if index > 0:
        kind = char_class(text[index - 1])
        while index > 0 and char_class(text[index - 1]) == kind:
            index -= 1
    return index


def next_word_end(text: str, index: int) -> int:
    """Where Ctrl+Right goes from `index`: the end of the word after it."""
    index = max(0, min(index, len(text)))
    end = len(text)
    while index < end and char_class(text[index]) == 0:
        index += 1
    if index < end:
        kind = char_class(text[index])
        while index < end and char_class(text[index]) == kind:
            index += 1
    return index


def word_at(text: str, index: int) -> tuple[int, int]:
    """The (start, end) of the run of one character class at `index` (a double-click).

    At the end of the text (or between a word and a space) the run before the
    index counts when the one after it is whitespace, so double-clicking just
    past a word still selects the word.
    """
    if not text:
        return 0, 0
    index = max(0, min(index, len(text)))
    probe = index
    if probe == len(text) or (
        probe > 0 and char_class(text[probe]) == 0 and char_class(text[probe - 1]) != 0
    ):
        probe -= 1
    kind = char_class(text[probe])
    start = probe
    while start > 0 and char_class(text[start - 1]) == kind:
        start -= 1
    end = probe + 1
    while end < len(text) and char_class(text[end]) == kind:
        end += 1
    return start, end


def composition_of(text: str, start: int, length: int) -> Composition | None:
    """A composition of `text` (None for ""), `start` and `length` clamped into it."""
    if not text:
        return None
    start = max(0, min(int(start), len(text)))
    length = max(0, min(int(length), len(text) - start))
    return Composition(text, start, length)


@dataclass(frozen=True, slots=True)
class Composition:
    """An input method's text in progress, shown at the caret until committed.

    Attributes:
        text: the composed text so far.
        start: the caret inside it, in characters (0..len(text)).
        length: how many characters from `start` the input method marks.
    """

    text: str
    start: int = 0
    length: int = 0


class TextEditModel:
    """Text, caret, selection and composition of a one-line field, with its edits.

    Args:
        text: the starting text (made one line; cut to `max_length`).
        max_length: the most characters the text may hold, or None for no limit.
        validate: `validate(new_text)` decides whether an edit may happen; one
            that raises refuses the edit (the error is logged).

    Raises:
        TypeError: when `text` is not a str, `max_length` not an int or None, or
            `validate` not callable or None.
        ValueError: when `max_length` is negative.
    """

    def __init__(
        self,
        text: str = "",
        *,
        max_length: int | None = None,
        validate: Validator | None = None,
    ) -> None:
        if not isinstance(text, str):
            raise TypeError(f"text must be a str, got {type(text).__name__} {text!r}")
        self._max_length = check_max_length(max_length)
        self.validate = validate
        self._text = self._fit(single_line(text))
        self._caret = len(self._text)
        self._anchor = self._caret
        self._composition: Composition | None = None

    # -- state ----------------------------------------------------------------------------

    @property
    def text(self) -> str:
        """The committed text (never holds the composition)."""
        return self._text

    @property
    def caret(self) -> int:
        """Where typing goes: an index from 0 to len(text)."""
        return self._caret

    @property
    def anchor(self) -> int:
        """The fixed end of the selection; equal to `caret` when nothing is selected."""
        return self._anchor

    @property
    def selection(self) -> tuple[int, int]:
        """(start, end) of the selected span, start <= end (empty when equal)."""
        return (self._caret, self._anchor) if self._caret <= self._anchor else (
            self._anchor, self._caret)

    @property
    def has_selection(self) -> bool:
        """Whether any text is selected."""
        return self._caret != self._anchor

    @property
    def selected_text(self) -> str:
        """The selected part of the text ("" when nothing is selected)."""
        start, end = self.selection
        return self._text[start:end]

    @property
    def max_length(self) -> int | None:
        """The most characters the text may hold (None: no limit)."""
        return self._max_length

    @max_length.setter
    def max_length(self, value: int | None) -> None:
        self._max_length = check_max_length(value)
        if self._max_length is not None and len(self._text) > self._max_length:
            self._text = self._text[: self._max_length]
            self._clamp()

    @property
    def validate(self) -> Validator | None:
        """The edit gate, or None to accept every edit within `max_length`."""
        return self._validate

    @validate.setter
    def validate(self, value: Validator | None) -> None:
        if value is not None and not callable(value):
            raise TypeError(f"validate must be callable or None, got {value!r}")
        self._validate = value

    @property
    def composition(self) -> Composition | None:
        """The input method's text in progress, or None."""
        return self._composition

    def display(self) -> tuple[str, int, int]:
        """What the field shows: (text, where the composition starts, its length).

        A composition replaces the selection on screen (committing it will), and
        sits at the caret otherwise. Without one the length is 0 and the start is
        the caret.
        """
        composition = self._composition
        if composition is None:
            return self._text, self._caret, 0
        start, end = self.selection
        shown = self._text[:start] + composition.text + self._text[end:]
        return shown, start, len(composition.text)

    # -- setting the text -----------------------------------------------------------------

    def set_text(self, text: str) -> bool:
        """Replace the whole text (made one line, cut to max_length), caret at its end.

        Unlike edits, setting the text is not validated: code that sets it is
        trusted. Returns whether the text changed.

        Raises:
            TypeError: when `text` is not a str.
        """
        if not isinstance(text, str):
            raise TypeError(f"text must be a str, got {type(text).__name__} {text!r}")
        new = self._fit(single_line(text))
        changed = new != self._text
        self._text = new
        self._caret = self._anchor = len(new)
        return changed

    # -- edits ----------------------------------------------------------------------------

    def insert(self, text: str) -> bool:
        """Type or paste `text` at the caret, replacing the selection.

        The text is made one line (see `single_line`) and cut to the room
        `max_length` leaves; when nothing of it fits (and nothing is selected)
        the edit is refused. Ends any composition. Returns whether the text changed.
        """
        self._composition = None
        start, end = self.selection
        piece = single_line(str(text))
        if self._max_length is not None:
            room = self._max_length - (len(self._text) - (end - start))
            piece = piece[: max(0, room)]
        if not piece and start == end:
            return False
        return self._replace(start, end, piece)

    def delete_backward(self, *, word: bool = False) -> bool:
        """Backspace: delete the selection, or the character (word) before the caret."""
        if self.has_selection:
            return self.delete_selection()
        if self._caret == 0:
            return False
        start = previous_word_start(self._text, self._caret) if word else self._caret - 1
        return self._replace(start, self._caret, "")

    def delete_forward(self, *, word: bool = False, end: int | None = None) -> bool:
        """Delete: delete the selection, or the character (word) after the caret.

        `end` deletes up to that index instead (a field passes the end of the cluster
        after the caret, so a ligature or a letter and its accents go together).
        """
        if self.has_selection:
            return self.delete_selection()
        if self._caret == len(self._text):
            return False
        if end is None:
            end = next_word_end(self._text, self._caret) if word else self._caret + 1
        end = max(self._caret + 1, min(int(end), len(self._text)))
        return self._replace(self._caret, end, "")

    def delete_selection(self) -> bool:
        """Delete the selected text; returns whether anything was deleted."""
        start, end = self.selection
        if start == end:
            return False
        return self._replace(start, end, "")

    def cut(self) -> str:
        """Delete the selection and return it ("" and nothing deleted when refused or empty)."""
        taken = self.selected_text
        if taken and self.delete_selection():
            return taken
        return ""

    def _replace(self, start: int, end: int, piece: str) -> bool:
        new = self._text[:start] + piece + self._text[end:]
        if new == self._text:
            self._caret = self._anchor = start + len(piece)
            return False
        if not self._accepts(new):
            return False
        self._text = new
        self._caret = self._anchor = start + len(piece)
        return True

    def _accepts(self, new: str) -> bool:
        if self._max_length is not None and len(new) > self._max_length:
            return False
        if self._validate is None:
            return True
        try:
            return bool(self._validate(new))
        except Exception:
            log.exception("validate(%r) raised; the edit is refused", new)
            return False

    # -- caret and selection --------------------------------------------------------------

    def move_to(self, index: int, *, extend: bool = False) -> bool:
        """Put the caret at `index` (clamped); Shift (`extend`) keeps the anchor.

        Returns whether the caret or the selection changed.
        """
        before = (self._caret, self._anchor)
        self._caret = max(0, min(int(index), len(self._text)))
        if not extend:
            self._anchor = self._caret
        return (self._caret, self._anchor) != before

    def move_left(self, *, extend: bool = False, word: bool = False) -> bool:
        """Left (Ctrl: by word). Without Shift a selection collapses to its start."""
        if self.has_selection and not extend and not word:
            return self.move_to(self.selection[0])
        target = previous_word_start(self._text, self._caret) if word else self._caret - 1
        return self.move_to(target, extend=extend)

    def move_right(self, *, extend: bool = False, word: bool = False) -> bool:
        """Right (Ctrl: by word). Without Shift a selection collapses to its end."""
        if self.has_selection and not extend and not word:
            return self.move_to(self.selection[1])
        target = next_word_end(self._text, self._caret) if word else self._caret + 1
        return self.move_to(target, extend=extend)

    def home(self, *, extend: bool = False) -> bool:
        """Caret to the start (Shift: selecting up to it)."""
        return self.move_to(0, extend=extend)

    def end(self, *, extend: bool = False) -> bool:
        """Caret to the end (Shift: selecting up to it)."""
        return self.move_to(len(self._text), extend=extend)

    def select_all(self) -> bool:
        """Select the whole text, caret at its end."""
        before = (self._caret, self._anchor)
        self._anchor, self._caret = 0, len(self._text)
        return (self._caret, self._anchor) != before

    def select_word_at(self, index: int) -> bool:
        """Select the word (or run of spaces or punctuation) at `index`: a double-click."""
        before = (self._caret, self._anchor)
        self._anchor, self._caret = word_at(self._text, index)
        return (self._caret, self._anchor) != before

    # -- composition ----------------------------------------------------------------------

    def set_composition(self, text: str, start: int = 0, length: int = 0) -> bool:
        """Show an input method's text in progress ("" ends it); returns whether it changed.

        `start` and `length` are clamped into the composed text.
        """
        new = composition_of(single_line(str(text)), start, length)
        changed = new != self._composition
        self._composition = new
        return changed

    def clear_composition(self) -> bool:
        """Drop the composition (cancelled, or the field lost focus)."""
        changed = self._composition is not None
        self._composition = None
        return changed

    # -- helpers --------------------------------------------------------------------------

    def _fit(self, text: str) -> str:
        return text if self._max_length is None else text[: self._max_length]

    def _clamp(self) -> None:
        length = len(self._text)
        self._caret = min(self._caret, length)
        self._anchor = min(self._anchor, length)


def check_max_length(value: int | None) -> int | None:
    """`value` if it is a whole number >= 0 or None.

    Raises:
        TypeError: for anything else than an int or None (bools included).
        ValueError: for a negative number, naming it.
    """
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, int):
        raise TypeError(f"max_length must be an int or None, got {type(value).__name__} "
                        f"{value!r}")
    if value < 0:
        raise ValueError(f"max_length must be 0 or more, got {value}")
    return value
