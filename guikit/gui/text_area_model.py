"""The editing model of a multi-line text area, free of drawing and events.

`LineStore` keeps the text as lines in chunks of a few hundred, so an edit, a
lookup of a line and a conversion between a character index and (line, column)
cost about the same in a 100,000-line text as in a short one: a typed character
changes one line of one chunk.

`TextAreaModel` holds the caret and the selection anchor as (line, column)
positions and offers every edit a text area needs: insert (typed or pasted,
newlines included), delete backwards and forwards (by character or word, or the
selection), and moves by character, word, line end and document end. Moves that
depend on how the text is laid out (up and down a wrapped line, a cluster, the
visual line's ends, a page) are the widget's; they end in `move_to`.

Undo: every edit is recorded; edits of one kind that continue each other
(typing a word, backspacing through it) form one undo step, which ends at a
caret move, a change of kind, a typed space that ends a word, or a pause of
`UNDO_GROUP_SECONDS`. Pastes, cuts and newlines are steps of their own.
`undo()` puts back the text and the selection from before a step, `redo()`
does it again.

Positions exposed as `caret`, `anchor` and `selection` are character indices
into `text` (where a line break is one character), as in TextInput.
"""

from __future__ import annotations

import time
import unicodedata
from collections.abc import Callable, Iterator
from dataclasses import dataclass

from guikit.gui.text_edit import (
    Composition,
    composition_of,
    next_word_end,
    previous_word_start,
    word_at,
)

CHUNK_LINES = 256
"""Lines per chunk of a LineStore (a chunk splits at twice this)."""

UNDO_GROUP_SECONDS = 1.0
"""Typing after a pause this long starts a new undo step."""

UNDO_STEPS = 1000
"""Undo steps kept (the oldest go first)."""

_BREAKS = str.maketrans({"\r": "\n", "\v": "\n", "\f": "\n", "\x85": "\n", "\u2028": "\n",
                         "\u2029": "\n"})

Position = tuple[int, int]
"""(line, column): a line number from 0 and a character index in that line."""


def normalise(text: str) -> str:
    """`text` as a text area holds it: every line break one "\\n", no other control
    characters but tabs."""
    text = text.replace("\r\n", "\n").translate(_BREAKS)
    if text.isprintable() or all(char in "\n\t" or unicodedata.category(char) != "Cc"
                                 for char in text):
        return text
    return "".join(char for char in text
                   if char in "\n\t" or unicodedata.category(char) != "Cc")


class LineStore:
    """A text's lines in chunks: edits and lookups that stay cheap however long it is.

    Args:
        text: the text ("\\n" between lines).
    """

    def __init__(self, text: str = "") -> None:
        lines = text.split("\n")
        self._chunks: list[list[str]] = [lines[i:i + CHUNK_LINES]
                                         for i in range(0, len(lines), CHUNK_LINES)]
        self._chars = [sum(map(len, chunk)) + len(chunk) for chunk in self._chunks]
        self._count = len(lines)
        self._starts: list[int] | None = None
        self._text: str | None = text
        self.version = 0

    @property
    def line_count(self) -> int:
        """How many lines (an empty text has one)."""
        return self._count

    @property
    def length(self) -> int:
        """Characters in the text, line breaks included."""
        return sum(self._chars) - 1

    @property
    def text(self) -> str:
        """The whole text (joined once per change, then kept)."""
        if self._text is None:
            self._text = "\n".join(line for chunk in self._chunks for line in chunk)
        return self._text

    def _first_lines(self) -> list[int]:
        starts = self._starts
        if starts is None:
            starts, total = [], 0
            for chunk in self._chunks:
                starts.append(total)
                total += len(chunk)
            self._starts = starts
        return starts

    def _locate(self, line: int) -> tuple[int, int]:
        """(chunk, index in it) of a line number (clamped)."""
        line = max(0, min(line, self._count - 1))
        starts = self._first_lines()
        low, high = 0, len(starts) - 1
        while low < high:  # the last chunk starting at or before `line`
            middle = (low + high + 1) // 2
            if starts[middle] <= line:
                low = middle
            else:
                high = middle - 1
        return low, line - starts[low]

    def line(self, number: int) -> str:
        """The text of line `number` (clamped into the text)."""
        chunk, index = self._locate(number)
        return self._chunks[chunk][index]

    def lines(self, first: int, stop: int) -> Iterator[str]:
        """Lines first..stop-1 (clamped)."""
        first = max(0, first)
        stop = min(stop, self._count)
        if first >= stop:
            return
        chunk, index = self._locate(first)
        remaining = stop - first
        while remaining > 0 and chunk < len(self._chunks):
            part = self._chunks[chunk][index:index + remaining]
            yield from part
            remaining -= len(part)
            chunk += 1
            index = 0

    def index_of(self, position: Position) -> int:
        """The character index of (line, column), both clamped."""
        line, column = position
        chunk, index = self._locate(line)
        lines = self._chunks[chunk]
        before = sum(self._chars[:chunk]) + sum(map(len, lines[:index])) + index
        return before + max(0, min(column, len(lines[index])))

    def position(self, index: int) -> Position:
        """(line, column) of a character index (clamped)."""
        index = max(0, min(index, self.length))
        line = 0
        for chunk, chars in enumerate(self._chars):
            if index < chars or chunk == len(self._chars) - 1:
                for text in self._chunks[chunk]:
                    if index <= len(text):
                        return line, index
                    index -= len(text) + 1
                    line += 1
                return line - 1, len(self._chunks[chunk][-1])
            index -= chars
            line += len(self._chunks[chunk])
        return self._count - 1, len(self.line(self._count - 1))  # pragma: no cover

    def replace(self, first: int, count: int, new: list[str]) -> None:
        """Lines first..first+count-1 become `new` (at least one line stays in the text)."""
        self.version += 1
        self._text = None
        chunk, index = self._locate(first)
        lines = self._chunks[chunk]
        if index + count <= len(lines):
            before = sum(map(len, lines[index:index + count])) + count
            lines[index:index + count] = new
            self._chars[chunk] += sum(map(len, new)) + len(new) - before
            if count != len(new):
                self._count += len(new) - count
                self._starts = None
                self._rebalance(chunk)
            return
        # The lines span chunks: splice the chunks they touch as one list.
        last, _ = self._locate(first + count - 1)
        merged = [line for part in self._chunks[chunk:last + 1] for line in part]
        merged[index:index + count] = new
        parts = [merged[i:i + CHUNK_LINES] for i in range(0, len(merged), CHUNK_LINES)]
        self._chunks[chunk:last + 1] = parts
        self._chars[chunk:last + 1] = [sum(map(len, part)) + len(part) for part in parts]
        self._count += len(new) - count
        self._starts = None
        self._ensure_a_line()

    def _rebalance(self, chunk: int) -> None:
        lines = self._chunks[chunk]
        if len(lines) > 2 * CHUNK_LINES:
            parts = [lines[i:i + CHUNK_LINES] for i in range(0, len(lines), CHUNK_LINES)]
            self._chunks[chunk:chunk + 1] = parts
            self._chars[chunk:chunk + 1] = [sum(map(len, part)) + len(part) for part in parts]
        elif not lines and len(self._chunks) > 1:
            del self._chunks[chunk]
            del self._chars[chunk]
        self._ensure_a_line()

    def _ensure_a_line(self) -> None:
        self._chunks = [chunk for chunk in self._chunks if chunk] or [[""]]
        self._chars = [sum(map(len, chunk)) + len(chunk) for chunk in self._chunks] \
            if len(self._chars) != len(self._chunks) else self._chars
        self._count = sum(map(len, self._chunks))
        self._starts = None


@dataclass(slots=True)
class _Step:
    """One undo step: the spans it replaced, in order, and the selection around it."""

    kind: str
    edits: list[tuple[int, str, str]]  # (start index, removed, inserted)
    before: tuple[int, int]  # (caret, anchor) indices before
    after: tuple[int, int]
    when: float


class TextAreaModel:
    """Lines, caret, selection, composition and undo of a multi-line text.

    Args:
        text: the starting text (line breaks made "\\n").
        max_length: the most characters (line breaks count) the text may hold, or None.
        read_only: refuse every edit (moves and selection still work).
        clock: seconds for grouping undo steps (time.monotonic by default).
    """

    def __init__(self, text: str = "", *, max_length: int | None = None,
                 read_only: bool = False, clock: Callable[[], float] = time.monotonic) -> None:
        self.max_length = max_length
        self.read_only = read_only
        self._clock = clock
        text = normalise(text)
        if max_length is not None:
            text = text[:max_length]
        self.store = LineStore(text)
        self._caret: Position = (0, 0)
        self._anchor: Position = (0, 0)
        self._undo: list[_Step] = []
        self._redo: list[_Step] = []
        self._open = False  # whether the last step may take the next edit
        self._composition: Composition | None = None

    # -- state ----------------------------------------------------------------------------

    @property
    def text(self) -> str:
        """The text."""
        return self.store.text

    @property
    def line_count(self) -> int:
        """How many lines."""
        return self.store.line_count

    @property
    def caret_position(self) -> Position:
        """The caret as (line, column)."""
        return self._caret

    @property
    def anchor_position(self) -> Position:
        """The selection's fixed end as (line, column)."""
        return self._anchor

    @property
    def caret(self) -> int:
        """The caret as a character index."""
        return self.store.index_of(self._caret)

    @property
    def anchor(self) -> int:
        """The selection's fixed end as a character index."""
        return self.store.index_of(self._anchor)

    @property
    def has_selection(self) -> bool:
        """Whether any text is selected."""
        return self._caret != self._anchor

    def ordered(self) -> tuple[Position, Position]:
        """(start, end) of the selection as positions, start first."""
        return (self._caret, self._anchor) if self._caret <= self._anchor else (
            self._anchor, self._caret)

    @property
    def selection(self) -> tuple[int, int]:
        """(start, end) character indices of the selection (equal when empty)."""
        start, end = self.ordered()
        return self.store.index_of(start), self.store.index_of(end)

    @property
    def selected_text(self) -> str:
        """The selected text ("" when none)."""
        start, end = self.ordered()
        return self._slice(start, end)

    def _slice(self, start: Position, end: Position) -> str:
        if start[0] == end[0]:
            return self.store.line(start[0])[start[1]:end[1]]
        lines = list(self.store.lines(start[0], end[0] + 1))
        lines[0] = lines[0][start[1]:]
        lines[-1] = lines[-1][:end[1]]
        return "\n".join(lines)

    @property
    def composition(self) -> Composition | None:
        """The input method's text in progress, or None."""
        return self._composition

    @property
    def can_undo(self) -> bool:
        """Whether there is a step to undo."""
        return bool(self._undo)

    @property
    def can_redo(self) -> bool:
        """Whether there is an undone step to do again."""
        return bool(self._redo)

    # -- setting --------------------------------------------------------------------------

    def set_text(self, text: str) -> bool:
        """Replace the whole text (caret at its start), forgetting the undo history.

        Returns whether the text changed.
        """
        text = normalise(text)
        if self.max_length is not None:
            text = text[:self.max_length]
        changed = text != self.store.text
        self.store = LineStore(text)
        self._caret = self._anchor = (0, 0)
        self._undo.clear()
        self._redo.clear()
        self._open = False
        self._composition = None
        return changed

    # -- edits ----------------------------------------------------------------------------

    def insert(self, text: str, *, kind: str = "type") -> bool:
        """Type or paste `text` at the caret, replacing the selection.

        Cut to the room `max_length` leaves. `kind` "type" groups with the typing
        before it; "paste" and "newline" are undo steps of their own.
        Returns whether the text changed.
        """
        self._composition = None
        if self.read_only:
            return False
        piece = normalise(str(text))
        if not piece:
            return False
        start, end = self.ordered()
        if self.max_length is not None:
            removed = self.store.index_of(end) - self.store.index_of(start)
            room = self.max_length - (self.store.length - removed)
            piece = piece[:max(0, room)]
        if not piece and start == end:
            return False
        if "\n" in piece and kind == "type":
            kind = "newline"
        return self._edit(start, end, piece, kind)

    def delete_backward(self, *, word: bool = False, start: int | None = None) -> bool:
        """Backspace: the selection, or the character (word) before the caret.

        `start` deletes from that column of the caret's line instead (the widget passes
        a cluster's start for a character the layout draws as one).
        """
        if self.has_selection:
            return self.delete_selection()
        line, column = self._caret
        if column == 0:
            if line == 0:
                return False
            target = (line - 1, len(self.store.line(line - 1)))
        elif word:
            target = (line, previous_word_start(self.store.line(line), column))
        else:
            target = (line, column - 1 if start is None else max(0, min(start, column - 1)))
        return self._edit(target, self._caret, "", "backspace")

    def delete_forward(self, *, word: bool = False, end: int | None = None) -> bool:
        """Delete: the selection, or the character (word) after the caret (`end`: up to
        that column, a cluster's end)."""
        if self.has_selection:
            return self.delete_selection()
        line, column = self._caret
        text = self.store.line(line)
        if column >= len(text):
            if line >= self.store.line_count - 1:
                return False
            target = (line + 1, 0)
        elif word:
            target = (line, next_word_end(text, column))
        else:
            target = (line, column + 1 if end is None else max(column + 1, min(end, len(text))))
        return self._edit(self._caret, target, "", "delete")

    def delete_selection(self, *, kind: str = "cut") -> bool:
        """Delete the selected text; returns whether anything was deleted."""
        start, end = self.ordered()
        if start == end:
            return False
        return self._edit(start, end, "", kind)

    def _edit(self, start: Position, end: Position, piece: str, kind: str) -> bool:
        if self.read_only:
            return False
        removed = self._slice(start, end)
        if removed == piece:
            self._caret = self._anchor = self._after(start, piece)
            return False
        before = (self.caret, self.anchor)
        index = self.store.index_of(start)
        self._replace(start, end, piece)
        self._record(kind, index, removed, piece, before)
        return True

    def _replace(self, start: Position, end: Position, piece: str) -> None:
        """Put `piece` where start..end was; the caret goes after it."""
        first, last = start[0], end[0]
        head = self.store.line(first)[:start[1]]
        tail = self.store.line(last)[end[1]:]
        new = (head + piece + tail).split("\n")
        self.store.replace(first, last - first + 1, new)
        self._caret = self._anchor = self._after(start, piece)

    @staticmethod
    def _after(start: Position, piece: str) -> Position:
        breaks = piece.count("\n")
        if not breaks:
            return start[0], start[1] + len(piece)
        return start[0] + breaks, len(piece) - piece.rfind("\n") - 1

    # -- undo -----------------------------------------------------------------------------

    def _record(self, kind: str, index: int, removed: str, inserted: str,
                before: tuple[int, int]) -> None:
        now = self._clock()
        after = (self.caret, self.anchor)
        self._redo.clear()
        last = self._undo[-1] if self._undo else None
        if last is not None and self._open and self._continues(last, kind, index, removed,
                                                                inserted, now):
            last.edits.append((index, removed, inserted))
            last.after = after
            last.when = now
        else:
            self._undo.append(_Step(kind, [(index, removed, inserted)], before, after, now))
            del self._undo[:-UNDO_STEPS]
        self._open = kind in ("type", "backspace", "delete")

    @staticmethod
    def _continues(last: _Step, kind: str, index: int, removed: str, inserted: str,
                   now: float) -> bool:
        if kind != last.kind or now - last.when > UNDO_GROUP_SECONDS:
            return False
        previous_index, _removed, previous_inserted = last.edits[-1]
        if kind == "type":
            if removed or index != previous_index + len(previous_inserted):
                return False
            # A word and the spaces after it are one step; the next word starts another.
            ended_word = previous_inserted[-1:].isspace() and not inserted[:1].isspace()
            return not ended_word
        if kind == "backspace":
            return index + len(removed) == previous_index
        return index == previous_index  # delete: the text comes to the caret

    def undo(self) -> bool:
        """Undo the last step; returns whether there was one."""
        if not self._undo:
            return False
        step = self._undo.pop()
        for index, removed, inserted in reversed(step.edits):
            start = self.store.position(index)
            end = self.store.position(index + len(inserted))
            self._replace(start, end, removed)
        self._set_indices(*step.before)
        self._redo.append(step)
        self._open = False
        return True

    def redo(self) -> bool:
        """Do the last undone step again; returns whether there was one."""
        if not self._redo:
            return False
        step = self._redo.pop()
        for index, removed, inserted in step.edits:
            start = self.store.position(index)
            end = self.store.position(index + len(removed))
            self._replace(start, end, inserted)
        self._set_indices(*step.after)
        self._undo.append(step)
        self._open = False
        return True

    def _set_indices(self, caret: int, anchor: int) -> None:
        self._caret = self.store.position(caret)
        self._anchor = self.store.position(anchor)

    # -- caret and selection --------------------------------------------------------------

    def move_to(self, position: Position, *, extend: bool = False) -> bool:
        """Put the caret at (line, column) (clamped); `extend` keeps the anchor.

        Ends the undo step being typed. Returns whether anything changed.
        """
        line = max(0, min(position[0], self.store.line_count - 1))
        column = max(0, min(position[1], len(self.store.line(line))))
        before = (self._caret, self._anchor)
        self._caret = (line, column)
        if not extend:
            self._anchor = self._caret
        changed = (self._caret, self._anchor) != before
        if changed:
            self._open = False
        return changed

    def move_to_index(self, index: int, *, extend: bool = False) -> bool:
        """`move_to` a character index."""
        return self.move_to(self.store.position(index), extend=extend)

    def select(self, start: int, end: int) -> bool:
        """Select from index `start` to `end` (the caret goes to `end`)."""
        changed = self.move_to_index(start)
        return self.move_to_index(end, extend=True) or changed

    def select_all(self) -> bool:
        """Select everything, the caret at the end."""
        last = self.store.line_count - 1
        before = (self._caret, self._anchor)
        self._anchor = (0, 0)
        self._caret = (last, len(self.store.line(last)))
        self._open = False
        return (self._caret, self._anchor) != before

    def step(self, direction: int, *, extend: bool = False) -> bool:
        """One character left (-1) or right (+1) in the text's order, across line breaks."""
        if self.has_selection and not extend:
            start, end = self.ordered()
            return self.move_to(start if direction < 0 else end)
        line, column = self._caret
        if direction < 0:
            target = (line, column - 1) if column > 0 else (
                (line - 1, len(self.store.line(line - 1))) if line > 0 else (0, 0))
        else:
            length = len(self.store.line(line))
            target = (line, column + 1) if column < length else (
                (line + 1, 0) if line < self.store.line_count - 1 else (line, length))
        return self.move_to(target, extend=extend)

    def word_step(self, direction: int, *, extend: bool = False) -> bool:
        """Ctrl+Left / Ctrl+Right: to the start of the word before, the end of the one after
        (a line's edge is a stop of its own)."""
        line, column = self._caret
        text = self.store.line(line)
        if direction < 0:
            if column == 0:
                return self.step(-1, extend=extend)
            return self.move_to((line, previous_word_start(text, column)), extend=extend)
        if column >= len(text):
            return self.step(1, extend=extend)
        return self.move_to((line, next_word_end(text, column)), extend=extend)

    def document_edge(self, end: bool, *, extend: bool = False) -> bool:
        """Ctrl+Home / Ctrl+End."""
        if not end:
            return self.move_to((0, 0), extend=extend)
        last = self.store.line_count - 1
        return self.move_to((last, len(self.store.line(last))), extend=extend)

    def select_word_at(self, position: Position) -> bool:
        """Select the word (or run of spaces, or punctuation) at a position: a double click."""
        line, column = position
        text = self.store.line(line)
        start, end = word_at(text, column)
        before = (self._caret, self._anchor)
        self._anchor, self._caret = (line, start), (line, end)
        self._open = False
        return (self._caret, self._anchor) != before

    def select_line(self, line: int) -> bool:
        """Select a whole line with its line break (a triple click)."""
        line = max(0, min(line, self.store.line_count - 1))
        before = (self._caret, self._anchor)
        self._anchor = (line, 0)
        if line < self.store.line_count - 1:
            self._caret = (line + 1, 0)
        else:
            self._caret = (line, len(self.store.line(line)))
        self._open = False
        return (self._caret, self._anchor) != before

    # -- composition ----------------------------------------------------------------------

    def set_composition(self, text: str, start: int = 0, length: int = 0) -> bool:
        """Show an input method's text in progress ("" ends it); whether it changed."""
        new = composition_of(normalise(str(text)).replace("\n", " "), start, length)
        changed = new != self._composition
        self._composition = new
        return changed

    def clear_composition(self) -> bool:
        """Drop the composition; whether there was one."""
        changed = self._composition is not None
        self._composition = None
        return changed


__all__ = ["CHUNK_LINES", "UNDO_GROUP_SECONDS", "UNDO_STEPS", "LineStore", "Position",
           "TextAreaModel", "normalise"]
