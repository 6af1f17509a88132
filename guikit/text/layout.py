"""guikit's one text-layout engine: styled runs in, lines of shaped glyphs and caret geometry out.

Label, TextInput and Tooltip lay their text out here, and so do RichText and
TextArea (built on it): one engine, so shaping, bidi, fallback, wrapping and
caret behaviour are the same everywhere. Nothing here touches GL or a widget.

Input
-----
A text is a sequence of *spans*, ``(content, TextStyle)``, where the content is
a string or an `InlineBox` (an image, an icon: a box the line makes room for)::

    from guikit.text.layout import InlineBox, TextStyle, layout

    body = TextStyle(font, 16)
    key = TextStyle(bold_font, 16, color=(1.0, 0.8, 0.2, 1.0))
    block = layout([("Press ", body), ("Space", key), (" to jump ", body),
                    (InlineBox(16, 16, key="jump-icon"), body)],
                   width=300, align="start", direction="auto")

`layout(spans, width=None, align="start", direction="auto")`:

* ``width``: wrap at words to this many pixels (None: lines break only at line
  breaks). Breaks go after spaces and between CJK characters (not before closing
  punctuation or after opening brackets); a word wider than a line breaks
  between clusters. Spaces at a wrap hang past the width and are not counted.
* ``align``: "start" (left in a left-to-right paragraph, right in a right-to-left
  one), "end", "left", "center" or "right", within ``width`` (or the widest line);
  or a sequence of these, one per paragraph (the last one goes on for the rest).
* ``direction``: "auto" (each paragraph from its first strong character), "ltr"
  or "rtl": the paragraph's base direction for the bidirectional algorithm.

"\\n" (and "\\r\\n", "\\r", U+2028, U+2029) ends a paragraph. `layout_text(text,
style, ...)` is the one-style shorthand.

Output: a `TextBlock`
---------------------
* ``block.lines``: `Line` objects top to bottom. A line knows its character
  range in the block's text (``start``, ``end``), its box (``x``, ``y``,
  ``width``, ``height``, ``ascent``: the baseline is at ``y + ascent``) and its
  `Piece` s in visual order (left to right). A piece is one font, one style and
  one bidi level: glyph ids with pen positions, or an inline box. A line's
  ascent, descent and pitch are the largest of its first style's font and of
  every font drawn on it (a fallback's: Noto Sans CJK stands taller than DejaVu),
  as browsers and Godot space lines, so lines of fallback text never overlap.
* ``block.width`` / ``block.height``: the extent of all lines (the width given,
  when wrapping).
* ``block.glyphs`` and ``block.glyph_styles``: every visible glyph as a
  `guikit.text.font.GlyphPlacement` (what the renderers draw) and, for each, the
  index of its style in ``block.styles`` (its colour). ``block.boxes`` lists the
  inline boxes with their rectangles.

Caret geometry and hit testing (indices are code points of ``block.text``, where
an inline box is one U+FFFC):

* ``caret_rect(index)`` -> (x, y, height): where a caret before ``text[index]``
  is drawn. Indices inside a cluster (a ligature, a base and its marks, an
  emoji sequence) snap to the cluster's start: a caret never splits one.
* ``index_at(x, y)``: the caret index nearest a point (clicks, drags).
* ``move(index, step)``: one caret stop left (-1) or right (+1) *on screen*: in
  right-to-left text Right moves towards the line's end on the right, and at a
  direction change the caret crosses over as it looks. ``move(..., visual=False)``
  goes by clusters in logical order. ``word_boundaries`` is left to the widget.
* ``selection_rects(start, end)``: the rectangles a selection covers, one or
  more per line (a selection across a direction change is not contiguous on
  screen).
* ``line_index(index)``, ``lines_between(top, bottom)``: what is visible.

Long texts
----------
Paragraphs are laid out and cached one by one (`layout_paragraph`, keyed by
their spans, width and direction), so an edit re-lays-out one paragraph; shaped
runs are cached per font (guikit.text.shaping). A widget that shows a window of
a long text lays out only that window: TextInput lays out at most
`WINDOW_CHARS` characters around the caret of a longer line, and a multi-line
widget can call `layout_paragraph` for the paragraphs in view and stack them
itself (``Paragraph.height`` tells how tall each is).
"""

from __future__ import annotations

import bisect
import itertools
import math
import re
import unicodedata
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from guikit.text.bidi import check_direction, paragraph_levels, visual_order
from guikit.text.lru import LRUCache
from guikit.text.shaping import Runs, ShapedRun, _boxes, clean, line_runs, shape_items

if TYPE_CHECKING:
    from guikit.text.font import Font, GlyphPlacement, LineMetrics

ALIGNMENTS = ("start", "end", "left", "center", "right")
OBJECT_REPLACEMENT = "\ufffc"
"""The character an inline box stands for in a block's text."""

PARAGRAPH_CACHE_ENTRIES = 1024
PARAGRAPH_CACHE_CHARS = 1 << 20  # about a megabyte of text's layouts at most

_PARAGRAPH_BREAK = re.compile("\r\n|[\n\r\u2028\u2029]")


@dataclass(frozen=True, slots=True)
class TextStyle:
    """How a span is drawn.

    Attributes:
        font: the font (its fallbacks draw what it lacks).
        size: text size in pixels.
        color: the colour (RGBA floats, 0..1), or None for the widget's own.
        extra: what the widget attaches to the span (RichText: the markup's format of
            the run), hashable; the engine only carries it to the span's pieces.
    """

    font: Font
    size: int
    color: tuple[float, float, float, float] | None = None
    extra: Any = None


@dataclass(frozen=True, slots=True)
class InlineBox:
    """A box a line makes room for (an inline image): it stands on the baseline.

    Attributes:
        width: pixels.
        height: pixels.
        ascent: pixels above the baseline (None: the whole height; less sinks it below).
        key: what the widget draws there (an image name); the engine only carries it.
    """

    width: float
    height: float
    ascent: float | None = None
    key: Any = None

    @property
    def above(self) -> float:
        """Pixels above the baseline."""
        return self.height if self.ascent is None else self.ascent


Span = tuple["str | InlineBox", TextStyle]


@dataclass(slots=True, eq=False)
class Piece:
    """A part of a line in one style, one font and one bidi level: glyphs, or a box.

    Indices (``start``, ``end``, ``clusters``) are relative to the paragraph; add
    the line's ``offset`` for the block's text.

    Attributes:
        start: first character.
        end: one past the last.
        level: bidi embedding level (odd: right to left).
        style: the span's style.
        font: the font of the glyphs (None: missing boxes, or an inline box).
        x: pixels from the line's left edge.
        width: pixels.
        ids: glyph ids, in visual order.
        clusters: per glyph, its cluster's first character.
        pens: per glyph, the pen's x in 1/64 pixels from the piece's left edge.
        advances: per glyph, 1/64 pixels.
        x_offsets: per glyph, 1/64 pixels.
        y_offsets: per glyph, 1/64 pixels up.
        box: the inline box, for a box piece.
        drawn: what a renderer keeps of the piece to draw it again (its glyphs' rows in
            `guikit.render.textquads`): not part of the layout, and gone with the piece.
    """

    start: int
    end: int
    level: int
    style: TextStyle
    font: Font | None
    x: float
    width: float
    ids: tuple[int, ...] = ()
    clusters: tuple[int, ...] = ()
    pens: tuple[int, ...] = ()
    advances: tuple[int, ...] = ()
    x_offsets: tuple[int, ...] = ()
    y_offsets: tuple[int, ...] = ()
    box: InlineBox | None = None
    drawn: Any = field(default=None, repr=False)

    @property
    def rtl(self) -> bool:
        """Whether it reads right to left."""
        return bool(self.level & 1)


@dataclass(slots=True, eq=False)
class Line:
    """One line of a block.

    Attributes:
        start: its first character in the block's text.
        end: one past its last (a wrap's hanging spaces included; the line break not).
        offset: where its paragraph starts in the block's text.
        x: pixels from the block's left edge to the line's (alignment).
        y: pixels from the block's top to the line's top.
        width: pixels the line's content takes (hanging spaces left out).
        ascent: pixels from the top to the baseline.
        descent: pixels from the baseline to the bottom.
        pitch: pixels from this line's top to the next's.
        level: its paragraph's base level (1: right to left).
        pieces: its pieces in visual order, left to right.
    """

    start: int
    end: int
    offset: int
    x: float
    y: float
    width: float
    ascent: float
    descent: float
    pitch: float
    level: int
    pieces: tuple[Piece, ...]
    _clusters: list[tuple[float, float, int, int, bool]] | None = field(default=None, repr=False)

    @property
    def height(self) -> float:
        """The line box's height: ascent plus descent."""
        return self.ascent + self.descent

    @property
    def baseline(self) -> float:
        """Pixels from the block's top to the baseline."""
        return self.y + self.ascent

    def clusters(self) -> list[tuple[float, float, int, int, bool]]:
        """(left, right, start, end, rtl) of every cluster, in visual order; x from the
        block's left edge, indices in the block's text."""
        if self._clusters is None:
            self._clusters = _line_clusters(self)
        return self._clusters

    def stops(self) -> list[tuple[float, int]]:
        """The caret stops, left to right: (x, index) at both edges of every cluster.

        Where two runs of different directions meet, one x has two indices (and one index
        may show at two places): `TextBlock.move_stop` keeps track of which is meant.
        """
        stops: list[tuple[float, int]] = []
        for left, right, start, end, rtl in self.clusters():
            for stop in ((left, end), (right, start)) if rtl else ((left, start), (right, end)):
                if not stops or stops[-1][1] != stop[1] or abs(stops[-1][0] - stop[0]) > 0.01:
                    stops.append(stop)
        if not stops:
            edge = self.x + (self.width if self.level & 1 else 0.0)
            stops.append((edge, self.start))
        return stops

    def caret_x(self, index: int) -> float:
        """Where a caret at `index` goes on this line: after the character before it (its
        trailing edge, as the caret sits after what was just typed), or before the first;
        an index inside a cluster goes to the cluster's start."""
        clusters = self.clusters()
        if not clusters:
            return self.x + (self.width if self.level & 1 else 0.0)
        for _left, _right, start, end, _rtl in clusters:
            if start < index < end:
                index = start  # never inside a ligature or a letter and its marks
                break
        if index > self.start:
            for left, right, _start, end, rtl in clusters:
                if end == index:
                    return left if rtl else right
        for left, right, start, _end, rtl in clusters:
            if start == index:
                return right if rtl else left
        # Past the line's characters: its logical end.
        return clusters[0][0] if self.level & 1 else clusters[-1][1]


@dataclass(frozen=True, slots=True, eq=False)
class Paragraph:
    """One paragraph laid out: lines relative to its own top and first character.

    Attributes:
        text: its text (inline boxes as U+FFFC).
        lines: its lines (``start``/``end`` relative to the paragraph, ``x`` not aligned).
        level: its base level (1: right to left).
        height: pixels from its top to the bottom of its last line.
        pitch: pixels from its top to the next paragraph's top.
        width: its widest line in pixels.
    """

    text: str
    lines: tuple[Line, ...]
    level: int
    height: float
    pitch: float
    width: float


@dataclass(frozen=True, slots=True, eq=False)
class PlacedBox:
    """An inline box where the block put it: rectangle from the block's top-left corner."""

    box: InlineBox
    index: int
    x: float
    y: float


class TextBlock:
    """Text laid out in lines: what to draw, and where carets and selections go.

    Attributes:
        text: the laid-out text (inline boxes as U+FFFC).
        lines: the lines, top to bottom.
        styles: the styles of the spans, in order.
        width: pixels (the wrap width when wrapping, else the widest line).
        height: pixels from the top of the first line box to the bottom of the last.
        direction: the first paragraph's base direction, "ltr" or "rtl".
    """

    def __init__(self, text: str, lines: Sequence[Line], styles: Sequence[TextStyle],
                 width: float, height: float, direction: str) -> None:
        self.text = text
        self.lines = tuple(lines)
        self.styles = tuple(styles)
        self.width = width
        self.height = height
        self.direction = direction
        self._glyphs: tuple[tuple[GlyphPlacement, ...], tuple[int, ...]] | None = None
        self._starts: list[int] | None = None  # the lines' starts, for line_index

    def __repr__(self) -> str:
        return f"<TextBlock {len(self.lines)} lines {self.width:.0f}x{self.height:.0f}>"

    # -- drawing --------------------------------------------------------------------------

    @property
    def glyphs(self) -> tuple[GlyphPlacement, ...]:
        """Every visible glyph, placed from the block's top-left corner (whole pixels)."""
        return self._placed()[0]

    @property
    def glyph_styles(self) -> tuple[int, ...]:
        """For each of `glyphs`, the index of its style in `styles`."""
        return self._placed()[1]

    @property
    def boxes(self) -> list[PlacedBox]:
        """The inline boxes and where they go."""
        placed = []
        for line in self.lines:
            for piece in line.pieces:
                if piece.box is not None:
                    placed.append(PlacedBox(piece.box, line.offset + piece.start,
                                            line.x + piece.x,
                                            line.baseline - piece.box.above))
        return placed

    def _placed(self) -> tuple[tuple[GlyphPlacement, ...], tuple[int, ...]]:
        if self._glyphs is None:
            style_index = {style: index for index, style in enumerate(self.styles)}
            glyphs: list[GlyphPlacement] = []
            owners: list[int] = []
            for line in self.lines:
                for piece in line.pieces:
                    if piece.box is not None:
                        continue
                    placed = _place_piece(piece, line)
                    glyphs.extend(placed)
                    owners.extend([style_index.get(piece.style, 0)] * len(placed))
            self._glyphs = (tuple(glyphs), tuple(owners))
        return self._glyphs

    # -- lines ----------------------------------------------------------------------------

    def line_index(self, index: int) -> int:
        """The line a caret at `index` is on (a wrap's end goes to the next line)."""
        if not self.lines:
            return 0
        starts = self._starts
        if starts is None:
            starts = self._starts = [line.start for line in self.lines]
        return max(0, bisect.bisect_right(starts, index) - 1)

    def lines_between(self, top: float, bottom: float) -> range:
        """The indices of the lines that overlap the band top..bottom (pixels)."""
        first = 0
        while first < len(self.lines) and self.lines[first].y + self.lines[first].height <= top:
            first += 1
        last = first
        while last < len(self.lines) and self.lines[last].y < bottom:
            last += 1
        return range(first, last)

    # -- carets ---------------------------------------------------------------------------

    def caret_rect(self, index: int) -> tuple[float, float, float]:
        """(x, y, height) of a caret at `index` (clamped to the text)."""
        index = max(0, min(int(index), len(self.text)))
        if not self.lines:
            return 0.0, 0.0, 0.0
        line = self.lines[self.line_index(index)]
        return line.caret_x(index), line.y, line.height

    def caret_x(self, index: int) -> float:
        """The x of a caret at `index`."""
        return self.caret_rect(index)[0]

    def index_at(self, x: float, y: float = 0.0) -> int:
        """The caret index nearest the point (x, y), pixels from the block's top-left."""
        if not self.lines:
            return 0
        line = self.lines[-1]
        for candidate in self.lines:
            if y < candidate.y + candidate.pitch:
                line = candidate
                break
        stops = line.stops()
        return min(stops, key=lambda stop: abs(stop[0] - x))[1]

    def move(self, index: int, step: int, *, visual: bool = True) -> int:
        """The caret index one stop left (step -1) or right (+1) of `index`.

        Visual moves go as the line looks (right-to-left text included); logical ones
        (`visual=False`) go to the previous or next cluster boundary in the text. A caret
        at either end stays there. See `move_stop` to keep where a caret is drawn.
        """
        index = max(0, min(int(index), len(self.text)))
        if not visual:
            return self._logical_move(index, step)
        return self.move_stop(index, step)[0]

    def move_stop(self, index: int, step: int, x: float | None = None) -> tuple[int, float]:
        """A visual move that says where the caret lands: (index, x).

        Where runs of both directions meet, one index shows at two places; `x` (where the
        caret was drawn, from the last move) says which one the caret is at, so that
        repeated moves walk every stop of the line once.
        """
        index = max(0, min(int(index), len(self.text)))
        if not self.lines:
            return index, 0.0
        number = self.line_index(index)
        stops = self.lines[number].stops()
        here_x = self.lines[number].caret_x(index) if x is None else x
        candidates = [i for i, stop in enumerate(stops) if stop[1] == index] or \
            list(range(len(stops)))
        here = min(candidates, key=lambda i: abs(stops[i][0] - here_x))
        target = here
        while 0 <= target < len(stops) and abs(stops[target][0] - stops[here][0]) < 0.01:
            target += 1 if step > 0 else -1
        if 0 <= target < len(stops):
            return stops[target][1], stops[target][0]
        neighbour = number + (1 if step > 0 else -1)
        if 0 <= neighbour < len(self.lines):
            other = self.lines[neighbour].stops()
            landing = other[0] if step > 0 else other[-1]
            return landing[1], landing[0]
        return index, stops[here][0]

    def _logical_move(self, index: int, step: int) -> int:
        bounds = self.boundaries()
        if step > 0:
            found = bisect.bisect_right(bounds, index)
            return bounds[found] if found < len(bounds) else len(self.text)
        found = bisect.bisect_left(bounds, index) - 1
        return bounds[found] if found >= 0 else 0

    def boundaries(self) -> list[int]:
        """Every caret position in logical order: cluster edges and line ends."""
        points = {0, len(self.text)}
        for line in self.lines:
            points.add(line.start)
            points.add(line.end)
            for _left, _right, start, end, _rtl in line.clusters():
                points.add(start)
                points.add(end)
        return sorted(points)

    def snap(self, index: int) -> int:
        """`index` moved back to the start of the cluster it is inside (if any)."""
        bounds = self.boundaries()
        found = bisect.bisect_right(bounds, index) - 1
        return bounds[max(0, found)]

    def selection_rects(self, start: int, end: int) -> list[tuple[float, float, float, float]]:
        """(x, y, width, height) rectangles covering the characters start..end on screen."""
        start, end = sorted((max(0, start), min(end, len(self.text))))
        rects: list[tuple[float, float, float, float]] = []
        if start == end:
            return rects
        for line in self.lines:
            if line.end < start or line.start > end:
                continue
            span: list[float] | None = None
            for left, right, cstart, cend, _rtl in line.clusters():
                inside = cstart < end and cend > start
                if inside and span is not None and abs(span[1] - left) < 0.5:
                    span[1] = right
                elif inside:
                    if span is not None:
                        rects.append((span[0], line.y, span[1] - span[0], line.height))
                    span = [left, right]
            if span is not None:
                rects.append((span[0], line.y, span[1] - span[0], line.height))
        return rects


# -- laying out ---------------------------------------------------------------------------


def layout_text(text: str, style: TextStyle, *, width: float | None = None,
                align: str = "start", direction: str = "auto") -> TextBlock:
    """`layout` of one string in one style."""
    return layout([(text, style)], width=width, align=align, direction=direction)


def layout_line(text: str, style: TextStyle, direction: str = "auto") -> TextBlock:
    """`layout_text` of one line (no line break in `text`, no wrapping), the short way:
    what a Label or a HUD readout takes, so a changing score costs little."""
    if direction != "auto":
        check_direction(direction)
    cleaned = clean(text)
    base, levels, runs = line_runs(style.font, cleaned, direction)
    if not cleaned:
        paragraph = _layout_paragraph([(text, style)], None, direction)
        line = paragraph.lines[0]
        return TextBlock(text, [line], [style], paragraph.width, paragraph.height,
                         "rtl" if base & 1 else "ltr")
    if cleaned[-1].isspace() and runs[-1][2] != base:
        # Rule L1 moves the trailing spaces to the base level: the general path splits them.
        items = shape_items(style.font, cleaned, style.size, levels, base)
        for item in items:
            item.style = style
        line = _build_line(cleaned, items, 0, len(cleaned), base, None, True, style)
    else:
        line = _run_line(cleaned, runs, base, style)
    if base & 1:
        line.x = 0.0  # right-aligned in its own width: the same place
    return TextBlock(text, [line], [style], line.width, line.height,
                     "rtl" if base & 1 else "ltr")


def layout(spans: Iterable[Span], *, width: float | None = None,
           align: str | Sequence[str] = "start", direction: str = "auto") -> TextBlock:
    """Lay styled spans out in lines (see the module's docstring).

    Raises:
        ValueError: for an unknown align or direction, or a width that is not positive.
    """
    check_direction(direction)
    aligns = (align,) if isinstance(align, str) else tuple(align) or ("start",)
    for one in aligns:
        if one not in ALIGNMENTS:
            raise ValueError(f"align must be one of {', '.join(ALIGNMENTS)}, got {one!r}")
    if width is not None and not (width > 0 and math.isfinite(width)):
        raise ValueError(f"width must be a positive number of pixels or None, got {width!r}")
    spans = list(spans)
    styles = list(dict.fromkeys(style for _content, style in spans))
    if not styles:
        raise ValueError("layout needs at least one span (use ('', style) for no text)")
    paragraphs = _split_paragraphs(spans)
    laid: list[tuple[int, Paragraph]] = []
    offset = 0
    for pieces, separator in paragraphs:
        paragraph = layout_paragraph(pieces, width=width, direction=direction)
        laid.append((offset, paragraph))
        offset += len(paragraph.text) + separator
    text = "".join(_content_text(content) for content, _style in spans)
    box_width = width if width is not None else max(
        (paragraph.width for _offset, paragraph in laid), default=0.0)
    lines: list[Line] = []
    top = 0.0
    height = 0.0
    for number, (paragraph_offset, paragraph) in enumerate(laid):
        paragraph_align = aligns[min(number, len(aligns) - 1)]
        for line in paragraph.lines:
            shift = _align_shift(paragraph_align, paragraph.level, box_width, line.width)
            lines.append(Line(line.start + paragraph_offset, line.end + paragraph_offset,
                              paragraph_offset, shift, top + line.y, line.width, line.ascent,
                              line.descent, line.pitch, line.level, line.pieces))
        height = top + paragraph.height
        top += paragraph.pitch
    first_level = laid[0][1].level if laid else 0
    return TextBlock(text, lines, styles, box_width, height,
                     "rtl" if first_level & 1 else "ltr")


def _content_text(content: str | InlineBox) -> str:
    return OBJECT_REPLACEMENT if isinstance(content, InlineBox) else content


def _split_paragraphs(spans: list[Span]) -> list[tuple[tuple[Span, ...], int]]:
    """The spans of each paragraph, with the length of the break that ends it."""
    paragraphs: list[tuple[tuple[Span, ...], int]] = []
    current: list[Span] = []
    for content, style in spans:
        if isinstance(content, InlineBox):
            current.append((content, style))
            continue
        position = 0
        for match in _PARAGRAPH_BREAK.finditer(content):
            current.append((content[position:match.start()], style))
            paragraphs.append((tuple(current), match.end() - match.start()))
            current = []
            position = match.end()
        current.append((content[position:], style))
    paragraphs.append((tuple(current), 0))
    return paragraphs


def _align_shift(align: str, level: int, box_width: float, line_width: float) -> float:
    room = box_width - line_width
    if align == "center":
        return room / 2.0
    rtl = bool(level & 1)
    right = align == "right" or (align == "start" and rtl) or (align == "end" and not rtl)
    return room if right else 0.0


_PARAGRAPHS: LRUCache[tuple[Any, ...], Paragraph] = LRUCache(
    PARAGRAPH_CACHE_ENTRIES, max_weight=PARAGRAPH_CACHE_CHARS,
    weigh=lambda paragraph: len(paragraph.text) + 16)


def layout_paragraph(spans: Sequence[Span], *, width: float | None = None,
                     direction: str = "auto") -> Paragraph:
    """One paragraph (no line breaks inside) laid out in lines, cached.

    Lines come back unaligned, relative to the paragraph's top and first character.
    """
    key = (tuple((content, style) for content, style in spans), width, direction)
    cached = _PARAGRAPHS.get(key)
    if cached is None:
        cached = _layout_paragraph(list(spans), width, direction)
        _PARAGRAPHS.put(key, cached)
    return cached


def _layout_paragraph(spans: list[Span], width: float | None, direction: str) -> Paragraph:
    text = clean("".join(_content_text(content) for content, _style in spans))
    base, levels = paragraph_levels(text, direction)
    items: list[ShapedRun] = []
    position = 0
    for content, style in spans:
        if isinstance(content, InlineBox):
            level = base if levels is None else levels[position]
            items.append(ShapedRun(position, position + 1, level, None, style.size, (), (), (),
                                   (), (), round(content.width * 64), style, content))
            position += 1
            continue
        piece = text[position:position + len(content)]
        if piece:
            sub_levels = None if levels is None else levels[position:position + len(piece)]
            for run in shape_items(style.font, piece, style.size, sub_levels, base, position):
                run.style = style
                items.append(run)
        position += len(piece)
    first_style = spans[0][1]
    if not text:
        metrics = first_style.font.metrics(first_style.size)
        line = Line(0, 0, 0, 0.0, 0.0, 0.0, metrics.ascender, metrics.descender,
                    max(metrics.line_height, metrics.box_height), base, ())
        return Paragraph(text, (line,), base, metrics.box_height, line.pitch, 0.0)
    advance = _char_advances(text, items)
    ranges = _break_lines(text, advance, width)
    lines: list[Line] = []
    top = 0.0
    widest = 0.0
    for number, (start, end) in enumerate(ranges):
        last = number == len(ranges) - 1
        line = _build_line(text, items, start, end, base, advance, last, first_style)
        line.y = top
        lines.append(line)
        widest = max(widest, line.width)
        top += line.pitch
    height = lines[-1].y + lines[-1].height
    return Paragraph(text, tuple(lines), base, height, top, widest)


def _char_advances(text: str, items: list[ShapedRun]) -> list[int]:
    """Per character, the 1/64-pixel advance of the cluster it starts (0 inside one)."""
    advance = [0] * len(text)
    for item in items:
        if item.box is not None:
            advance[item.start] = round(item.box.width * 64)
            continue
        for cluster, step in zip(item.clusters, item.advances, strict=True):
            advance[cluster] += step
    return advance


def _cluster_starts(text: str, items: list[ShapedRun]) -> set[int]:
    starts: set[int] = set()
    for item in items:
        if item.box is not None:
            starts.add(item.start)
        else:
            starts.update(item.clusters)
    return starts


def _break_lines(text: str, advance: list[int], width: float | None) -> list[tuple[int, int]]:
    if width is None:
        return [(0, len(text))]
    limit = width * 64
    length = len(text)
    if sum(advance) <= limit:
        return [(0, length)]  # the common case, a paragraph that fits: no per-character work
    ranges: list[tuple[int, int]] = []
    start = 0
    while start < length:
        # The first character past the width (spaces hang past it and never overflow)...
        pen = 0
        index = start
        while index < length:
            step = advance[index]
            if pen + step > limit and index > start and not text[index].isspace():
                break
            pen += step
            index += 1
        else:
            ranges.append((start, length))
            break
        # ...then the last break opportunity at or before it.
        best = index
        while best > start and (text[best].isspace() or not can_break(text, best)):
            best -= 1
        if best <= start:
            best = _emergency_break(text, advance, start, index)
        ranges.append((start, best))
        start = best
    return ranges or [(0, 0)]


def _emergency_break(text: str, advance: list[int], start: int, over: int) -> int:
    """Where a word wider than the line breaks: before the cluster that overflowed (after
    at least one cluster)."""
    end = over
    while end > start + 1 and advance[end] == 0 and end < len(text):
        end -= 1  # never inside a cluster (its later characters have no advance)
    return max(start + 1, end)


# Japanese line-breaking rules (kinsoku), the common part: no break before closing
# punctuation, small kana and the long-vowel mark, nor after an opening bracket.
_CLOSING = frozenset(
    "\u3001\u3002\uff0c\uff0e\u30fb\uff1a\uff1b\uff1f\uff01\u30fc\uff09\u300d\u300f\u3011\u3015\u3009\u300b\uff5d\u3019\u3017\u301f\u2019\u201d\u309d"
    "\u309e\u30fd\u30fe\u3041\u3043\u3045\u3047\u3049\u3063\u3083\u3085\u3087\u308e\u30a1\u30a3\u30a5\u30a7\u30a9\u30c3\u30e3\u30e5\u30e7\u30ee\u30f5\u30f6"
    ")]}.,!?:;%")
_OPENING = frozenset("\uff08\u300c\u300e\u3010\u3014\u3008\u300a\uff5b\u3018\u3016\u301d"
                     "\u2018\u201c([{")


def _is_cjk(char: str) -> bool:
    code = ord(char)
    return (0x3040 <= code <= 0x30FF or 0x3400 <= code <= 0x9FFF or 0xF900 <= code <= 0xFAFF
            or 0xFF00 <= code <= 0xFFEF or 0x20000 <= code <= 0x3FFFF or 0x3000 <= code <= 0x303F)


def can_break(text: str, index: int) -> bool:
    """Whether a line may break before ``text[index]`` (index > 0): after a space, and
    between CJK characters except before closing punctuation or small kana and after an
    opening bracket (kinsoku)."""
    before, after = text[index - 1], text[index]
    if before.isspace() and not after.isspace():
        return True
    if after in _CLOSING or before in _OPENING:
        return False
    if unicodedata.category(after) in ("Mn", "Me", "Mc") or after in "\u200d\ufe0f":
        return False
    return _is_cjk(after) or _is_cjk(before)


def _build_line(text: str, items: list[ShapedRun], start: int, end: int, base: int,
                advance: list[int] | None, last: bool, first_style: TextStyle) -> Line:
    # Rule L1: whitespace at the end of a line takes the paragraph's level.
    content_end = end
    while content_end > start and text[content_end - 1].isspace():
        content_end -= 1
    parts: list[tuple[ShapedRun, int, int, int]] = []
    for item in items:
        lo, hi = max(item.start, start), min(item.end, end)
        if lo >= hi:
            continue
        if hi > content_end and item.level != base:
            if lo < content_end:
                parts.append((item, lo, content_end, item.level))
            parts.append((item, max(lo, content_end), hi, base))
        else:
            parts.append((item, lo, hi, item.level))
    order = visual_order([level for _item, _lo, _hi, level in parts])
    pieces: list[Piece] = []
    pen = 0.0
    ascent, descent, pitch = _line_metrics(first_style)
    for index in order:
        item, lo, hi, level = parts[index]
        piece = _make_piece(item, lo, hi, level, pen)
        pieces.append(piece)
        pen += piece.width
        if item.box is not None:
            ascent = max(ascent, item.box.above)
            descent = max(descent, item.box.height - item.box.above)
        elif item.style is not first_style or item.font is not first_style.font:
            # The font that draws the piece (a fallback's taller CJK metrics included),
            # as browsers and Godot space a line by the tallest font on it.
            a, d, p = _line_metrics(item.style, item.font)
            ascent, descent, pitch = max(ascent, a), max(descent, d), max(pitch, p)
    width = pen
    if not last and advance is not None:
        # A wrap's hanging spaces are not part of the line's width.
        width -= sum(advance[content_end:end]) / 64.0
    pitch = max(pitch, ascent + descent)
    return Line(start, end, 0, 0.0, 0.0, max(0.0, width), ascent, descent, pitch, base,
                tuple(pieces))


# One-line layouts (a Label, a HUD readout) take their pieces from here: a piece is
# keyed by its run's text, font, level, place in the line and pen, so the runs of a
# readout that did not change (its words, the digits before the one that moved) are
# the same pieces as last frame, and only the changed run is shaped and assembled.
# Whole texts seen again are the font's layout cache's: this one only has to outlast
# a few frames of the readouts on screen.
_PIECES: LRUCache[tuple[Any, ...], Piece] = LRUCache(512)


def _run_line(text: str, runs: list[tuple[int, int, int, Font | None]], base: int,
              style: TextStyle) -> Line:
    """The one line of `text` (no break, no wrap) from its runs, in visual order."""
    if len(runs) == 1:
        # One run: its piece is the whole layout, which the font's layout cache keeps (a
        # piece cache entry would only repeat it).
        _start, _end, level, font = runs[0]
        alone = _run_piece(font, text, style.size, level, 0, 0.0, style, keep=False)
        ascent, descent, pitch = _line_metrics(style)
        if font is not style.font and font is not None:
            a, d, p = _line_metrics(style, font)
            ascent, descent, pitch = max(ascent, a), max(descent, d), max(pitch, p)
        return Line(0, len(text), 0, 0.0, 0.0, max(0.0, alone.width), ascent, descent,
                    max(pitch, ascent + descent), base, (alone,))
    # The runs' visual order and the line's metrics (a fallback's taller ones, as above)
    # depend on the runs and the style only: kept on itemise's cached runs, with the
    # pieces the last line of these runs was made of (a readout's unchanged runs are the
    # same text at the same pen: their pieces again, without a cache lookup).
    plan = getattr(runs, "line_plan", None)
    if plan is None or plan[0] is not style:
        made: list[tuple[str, float, Piece] | None] = [None] * len(runs)
        plan = (style, visual_order([level for _start, _end, level, _font in runs]),
                *_runs_metrics(runs, style), made)
        if isinstance(runs, Runs):
            runs.line_plan = plan
    _style, order, ascent, descent, pitch, last = plan
    pieces: list[Piece] = []
    pen = 0.0
    size = style.size
    style_id = id(style)
    get_piece, put_piece = _PIECES.get, _PIECES.put
    for place, index in enumerate(order):
        start, end, level, font = runs[index]
        chunk = text[start:end]
        before = last[place]
        if before is not None and before[1] == pen and before[0] == chunk:
            found = before[2]
        else:
            # ids, not the objects' hashes (a frozen dataclass hashes its fields each time):
            # a cached piece holds its style and font, so their ids stay theirs.
            key = (chunk, start, level, pen, style_id, id(font))
            found = get_piece(key)
            if found is None:
                # The font's run cache keeps what may be drawn again elsewhere: a run new to
                # this line, or one that was here and moved; a run whose text changed where
                # the last line of these runs had another (a score) is shaped and not kept:
                # a one-off there, or a value this piece cache holds.
                keep = before is None or before[0] == chunk
                found = _run_piece(font, chunk, size, level, start, pen, style, keep=keep)
                put_piece(key, found)
            last[place] = (chunk, pen, found)
        pieces.append(found)
        pen += found.width
    return Line(0, len(text), 0, 0.0, 0.0, max(0.0, pen), ascent, descent,
                max(pitch, ascent + descent), base, tuple(pieces))


def _runs_metrics(runs: Sequence[tuple[int, int, int, Font | None]],
                  style: TextStyle) -> tuple[float, float, float]:
    """(ascent, descent, line height) of a line of `runs` in `style`: the largest of the
    style's font and of every font drawing a run."""
    ascent, descent, pitch = _line_metrics(style)
    own = style.font
    for _start, _end, _level, font in runs:
        if font is not own and font is not None:
            a, d, p = _line_metrics(style, font)
            ascent, descent, pitch = max(ascent, a), max(descent, d), max(pitch, p)
    return ascent, descent, pitch


def _run_piece(font: Font | None, chunk: str, size: int, level: int, start: int, x: float,
               style: TextStyle, *, keep: bool = True) -> Piece:
    """The piece of one whole run (`chunk`, at `start` in its line) shaped in `font`:
    what `shape_run` and `_make_piece` give, without the ShapedRun in between. `keep`:
    whether the font's run cache keeps the shaped run."""
    rtl = bool(level & 1)
    if font is None:
        ids, clusters, advances, x_offsets, y_offsets = _boxes(chunk, size, rtl)
    else:
        ids, clusters, advances, x_offsets, y_offsets = font.shaped_run(chunk, size, rtl,
                                                                        keep=keep)
    if start:
        clusters = tuple([cluster + start for cluster in clusters])
    pens = tuple(itertools.accumulate(advances, initial=0))
    return Piece(start, start + len(chunk), level, style, font, x, pens[-1] / 64.0, ids,
                 clusters, pens[:-1], advances, x_offsets, y_offsets)


def _line_metrics(style: TextStyle, font: Font | None = None) -> tuple[float, float, float]:
    """(ascent, descent, line height) of `font` (None: the style's, as a missing-glyph box
    is drawn in it) at the style's size."""
    metrics: LineMetrics = (font or style.font).metrics(style.size)
    return float(metrics.ascender), float(metrics.descender), float(metrics.line_height)


def _make_piece(item: ShapedRun, lo: int, hi: int, level: int, x: float) -> Piece:
    if item.box is not None:
        return Piece(lo, hi, level, item.style, None, x, item.box.width, box=item.box)
    keep = [] if lo <= item.start and hi >= item.end else \
        [i for i, cluster in enumerate(item.clusters) if lo <= cluster < hi]
    if not keep or len(keep) == len(item.clusters):
        ids, clusters, advances = item.ids, item.clusters, item.advances
        x_offsets, y_offsets = item.x_offsets, item.y_offsets
    else:
        ids = tuple(item.ids[i] for i in keep)
        clusters = tuple(item.clusters[i] for i in keep)
        advances = tuple(item.advances[i] for i in keep)
        x_offsets = tuple(item.x_offsets[i] for i in keep)
        y_offsets = tuple(item.y_offsets[i] for i in keep)
    pens = (0, *itertools.accumulate(advances))
    return Piece(lo, hi, level, item.style, item.font, x, pens[-1] / 64.0, ids, clusters,
                 pens[:-1], advances, x_offsets, y_offsets)


def _line_clusters(line: Line) -> list[tuple[float, float, int, int, bool]]:
    clusters: list[tuple[float, float, int, int, bool]] = []
    offset = line.offset
    for piece in line.pieces:
        left_edge = line.x + piece.x
        if piece.box is not None or not piece.ids:
            clusters.append((left_edge, left_edge + piece.width, offset + piece.start,
                             offset + piece.end, piece.rtl))
            continue
        starts = sorted(set(piece.clusters))
        ends = dict(zip(starts, [*starts[1:], piece.end], strict=True))
        group_start = None
        group_left = 0.0
        group_right = 0.0
        for cluster, pen, step in zip(piece.clusters, piece.pens, piece.advances, strict=True):
            left = left_edge + pen / 64.0
            if cluster != group_start:
                if group_start is not None:
                    clusters.append((group_left, group_right, offset + group_start,
                                     offset + ends[group_start], piece.rtl))
                group_start, group_left = cluster, left
            group_right = left + step / 64.0
        if group_start is not None:
            clusters.append((group_left, group_right, offset + group_start,
                             offset + ends[group_start], piece.rtl))
    return clusters


def _place_piece(piece: Piece, line: Line) -> list[GlyphPlacement]:
    from guikit.text.font import GlyphPlacement, replacement_box

    size = piece.style.size
    font = piece.font
    placed: list[GlyphPlacement] = []
    left = line.x + piece.x + 0.5  # + 0.5: rounding to whole pixels by floor
    baseline = line.baseline + 0.5
    floor = math.floor
    box = replacement_box(size)
    box_info = (box.left, box.top, box.pixels.shape[1], box.pixels.shape[0], False)
    for gid, pen, dx, dy in zip(piece.ids, piece.pens, piece.x_offsets, piece.y_offsets,
                                strict=True):
        if font is None or gid == 0:
            bearing, top, width, height, colour = box_info
            key: tuple[int, int, int] = (0, 0, size)
            source = None
        else:
            bearing, top, width, height, colour = font.glyph_info(gid, size)
            key = (font.uid, gid, size)
            source = font
        if height and width:
            placed.append(GlyphPlacement(
                key, source, gid if source is not None else 0, size,
                floor(left + (pen + dx) / 64.0) + bearing, floor(baseline - dy / 64.0) - top,
                width, height, colour))
    return placed


__all__ = ["ALIGNMENTS", "OBJECT_REPLACEMENT", "InlineBox", "Line", "Paragraph", "Piece",
           "PlacedBox", "Span", "TextBlock", "TextStyle", "can_break", "layout", "layout_line",
           "layout_paragraph", "layout_text"]
