"""Which lines of a TextArea are in view, laid out by the shared engine, and where things are.

A text area may hold 100,000 lines, so nothing here ever walks the whole text:

* each line (a paragraph) is laid out on its own, when it is first shown, and the
  `TextBlock` kept in a small cache by its text and the layout settings;
* the scroll position is an *anchor*: the line at the top of the view and how
  many of its pixels are scrolled out. Scrolling walks the lines it crosses; a
  wrapped line's height is known once it is laid out, and no estimate of the lines
  above ever moves what is in view;
* the scroll bar counts lines (where the anchor is among them), so it needs no
  heights of lines that were never shown.

Positions are (line, column) as in `guikit.gui.text_area_model`; pixels are
relative to the view's top-left corner (inside the padding), x before the
horizontal scroll of an unwrapped text is taken off.
"""

from __future__ import annotations

from collections import OrderedDict
from collections.abc import Callable, Iterable
from typing import TYPE_CHECKING

from guikit.text.layout import InlineBox, TextBlock, TextStyle, layout

if TYPE_CHECKING:
    from guikit.gui.text_area_model import Position
    from guikit.text.font import Font

BLOCK_CACHE_LINES = 512
"""Laid-out lines kept: several screens of them, so scrolling back costs nothing."""

FAR_LINES = 400
"""A caret further than this many lines below the anchor is brought into view by
walking up from it, not down from the anchor."""

TAB_SPACES = 4
"""A tab is as wide as this many spaces."""

Visible = tuple[int, float, TextBlock]
"""(line number, top in view pixels, the line's layout)."""


class TextAreaView:
    """The laid-out lines of a text area near its view, and its scroll position.

    Args:
        line_text: returns the text of a line (what is shown: a composition included).
        line_count: returns how many lines there are.
    """

    def __init__(self, line_text: Callable[[int], str], line_count: Callable[[], int],
                 line_texts: Callable[[int, int], Iterable[str]] | None = None) -> None:
        self._line_text = line_text
        self._line_count = line_count
        self._line_texts = line_texts or (lambda first, stop: map(line_text,
                                                                  range(first, stop)))
        # (text, settings) -> (layout, height): a line's height is looked up far more often
        # than its layout is made.
        self._blocks: OrderedDict[tuple[str, object], tuple[TextBlock, float]] = OrderedDict()
        self._shown: tuple[tuple[object, ...], list[Visible]] | None = None
        self.revision = 0  # bumped by the widget when what the lines show changed
        self._settings: tuple[object, ...] = ()
        self._style: TextStyle | None = None
        self._wrap: float | None = None
        self._direction = "auto"
        self._tab: InlineBox | None = None
        self.anchor_line = 0
        self.anchor_offset = 0.0
        self.scroll_x = 0.0
        self.goal_x: float | None = None  # Up/Down keep to this x
        self.laid_out = 0  # lines laid out (not found in the cache), for tests and benches

    # -- settings ---------------------------------------------------------------------------

    def configure(self, font: Font, size: int, wrap: float | None, direction: str) -> bool:
        """Lay lines out with this font, size, wrap width (None: no wrap) and direction.

        Returns whether anything changed (every line is then laid out again).
        """
        settings = (font, size, wrap, direction)
        if settings == self._settings:
            return False
        self._settings = settings
        self._style = TextStyle(font, size)
        self._wrap = wrap
        self._direction = direction
        space = font.measure(" ", size)[0]
        self._tab = InlineBox(float(space * TAB_SPACES), 0.0, 0.0, key="tab")
        self._blocks.clear()
        return True

    @property
    def pitch(self) -> float:
        """Pixels from one line's top to the next's, for a line of one style."""
        assert self._style is not None, "configure() first"
        metrics = self._style.font.metrics(self._style.size)
        return float(max(metrics.line_height, metrics.box_height))

    # -- lines ------------------------------------------------------------------------------

    def block(self, line: int, text: str | None = None) -> TextBlock:
        """Line `line` laid out (its shown text unless `text` is given), cached."""
        return self._entry(line, text)[0]

    def _entry(self, line: int, text: str | None = None) -> tuple[TextBlock, float]:
        if text is None:
            text = self._line_text(line)
        key = (text, self._settings)
        cached = self._blocks.get(key)
        if cached is not None:
            self._blocks.move_to_end(key)
            return cached
        block = self._layout(text)
        last = block.lines[-1]
        entry = (block, max(last.y + last.pitch, self.pitch))
        self.laid_out += 1
        self._blocks[key] = entry
        if len(self._blocks) > BLOCK_CACHE_LINES:
            self._blocks.popitem(last=False)
        return entry

    def _layout(self, text: str) -> TextBlock:
        style = self._style
        assert style is not None and self._tab is not None, "configure() first"
        if "\t" in text:
            spans: list[tuple[str | InlineBox, TextStyle]] = []
            for number, part in enumerate(text.split("\t")):
                if number:
                    spans.append((self._tab, style))
                spans.append((part, style))
        else:
            spans = [(text, style)]
        return layout(spans, width=self._wrap, direction=self._direction)

    def height(self, line: int) -> float:
        """Pixels line `line` takes (its visual lines' pitches)."""
        return self._entry(line)[1]

    def visible(self, view_height: float) -> list[Visible]:
        """The lines that overlap the view, top down, from the anchor (kept until the
        scroll, the view's height, the settings or `revision` change)."""
        key = (self.anchor_line, self.anchor_offset, view_height, self.revision,
               self._settings)
        if self._shown is not None and self._shown[0] == key:
            return self._shown[1]
        shown: list[Visible] = []
        line = self.anchor_line
        top = -self.anchor_offset
        count = self._line_count()
        # Lines are read in batches (a store walks its chunk once, not once per line).
        batch = max(8, int(view_height // max(1.0, self.pitch)) + 2)
        while line < count and top < view_height:
            for text in self._line_texts(line, min(count, line + batch)):
                block, height = self._entry(line, text)
                shown.append((line, top, block))
                top += height
                line += 1
                if top >= view_height:
                    break
        self._shown = (key, shown)
        return shown

    # -- scrolling --------------------------------------------------------------------------

    def scroll_by(self, pixels: float, view_height: float) -> bool:
        """Scroll down by `pixels` (up when negative), within the text; whether it moved."""
        before = (self.anchor_line, self.anchor_offset)
        offset = self.anchor_offset + pixels
        line = self.anchor_line
        count = self._line_count()
        while offset < 0 and line > 0:
            line -= 1
            offset += self.height(line)
        offset = max(0.0, offset)
        while line < count - 1 and offset >= self.height(line):
            offset -= self.height(line)
            line += 1
        self.anchor_line, self.anchor_offset = line, offset
        self.clamp(view_height)
        return (self.anchor_line, self.anchor_offset) != before

    def clamp(self, view_height: float) -> None:
        """Keep the view filled: the last line's bottom never rises above the view's."""
        count = self._line_count()
        self.anchor_line = max(0, min(self.anchor_line, count - 1))
        shown = self.visible(view_height)
        line, top, _block = shown[-1]
        if line < count - 1 or top + self.height(line) >= view_height:
            return
        if self.anchor_line == 0 and self.anchor_offset == 0:
            return  # it all fits
        self.anchor_to_bottom(count - 1, self.height(count - 1), view_height)

    def anchor_to_bottom(self, line: int, bottom: float, view_height: float) -> None:
        """Scroll so that `bottom` pixels into line `line` sit at the view's bottom (or the
        text's top at the view's top, when there is not that much above)."""
        room = view_height - bottom
        while room > 0 and line > 0:
            line -= 1
            room -= self.height(line)
        if room > 0:
            self.anchor_line, self.anchor_offset = 0, 0.0
        else:
            self.anchor_line, self.anchor_offset = line, -room

    def top_of(self, line: int, limit: int = FAR_LINES) -> float | None:
        """Pixels from the view's top to line `line`'s top, or None when it is above the
        anchor or more than `limit` lines below it."""
        if line < self.anchor_line:
            return None
        if line - self.anchor_line > limit:
            return None
        top = -self.anchor_offset
        for number in range(self.anchor_line, line):
            top += self.height(number)
        return top

    def reveal(self, line: int, y: float, height: float, view_height: float) -> bool:
        """Scroll just enough to show `height` pixels from `y` within line `line` (a caret);
        whether it scrolled."""
        before = (self.anchor_line, self.anchor_offset)
        top = self.top_of(line)
        if (top is None and line < self.anchor_line) or (top is not None and top + y < 0):
            self.anchor_line, self.anchor_offset = line, max(0.0, y)
        elif top is None:
            self.anchor_to_bottom(line, y + height, view_height)
        elif top + y + height > view_height:
            self.scroll_by(top + y + height - view_height, view_height)
        return (self.anchor_line, self.anchor_offset) != before

    def scroll_fraction(self) -> tuple[float, float]:
        """(where the view starts, how much it shows), in lines: for the scroll bar."""
        height = self.height(self.anchor_line)
        start = self.anchor_line + (self.anchor_offset / height if height else 0.0)
        return start, 0.0

    def jump_to_line(self, line: float, view_height: float) -> None:
        """Put a (fractional) line number at the view's top (the scroll bar's thumb)."""
        count = self._line_count()
        whole = max(0, min(int(line), count - 1))
        self.anchor_line = whole
        self.anchor_offset = max(0.0, (line - whole) * self.height(whole))
        self.clamp(view_height)

    # -- positions --------------------------------------------------------------------------

    def hit(self, x: float, y: float, view_height: float) -> Position:
        """The (line, column) nearest view pixel (x, y); above or below the view, the
        first or last line in view."""
        shown = self.visible(view_height)
        if not shown:
            return 0, 0
        x += self.scroll_x
        for line, top, block in shown:
            if y < top + self.height(line) or line == shown[-1][0]:
                return line, block.index_at(x, y - top)
        return shown[-1][0], 0  # pragma: no cover

    def caret_rect(self, position: Position, block: TextBlock | None = None
                   ) -> tuple[float, float, float]:
        """(x, y, height) of a caret at `position` within its line's block (x not scrolled)."""
        line, column = position
        return (block or self.block(line)).caret_rect(column)

    def vertical(self, position: Position, step: int) -> Position:
        """One visual line up (-1) or down (+1), keeping to `goal_x` (set from the caret
        on the first move of a run)."""
        line, column = position
        block = self.block(line)
        visual = block.line_index(column)
        if self.goal_x is None:
            self.goal_x = block.caret_x(column)
        goal = self.goal_x
        target = visual + step
        if 0 <= target < len(block.lines):
            return line, block.index_at(goal, block.lines[target].y + 1.0)
        other = line + step
        if other < 0:
            return 0, 0
        if other >= self._line_count():
            return line, len(block.text)
        neighbour = self.block(other)
        row = neighbour.lines[0 if step > 0 else -1]
        return other, neighbour.index_at(goal, row.y + 1.0)

    def line_edge(self, position: Position, end: bool) -> int:
        """Home / End: the column where the caret's visual line starts or ends (before a
        wrap's hanging space, so the caret stays on that line)."""
        line, column = position
        block = self.block(line)
        row = block.lines[block.line_index(column)]
        if not end:
            return row.start
        if row is block.lines[-1]:
            return len(block.text)
        stop = row.end
        while stop > row.start and block.text[stop - 1].isspace():
            stop -= 1
        return stop


__all__ = ["BLOCK_CACHE_LINES", "FAR_LINES", "TAB_SPACES", "TextAreaView", "Visible"]
