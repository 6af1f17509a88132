"""Text as quads: cached per text, built from per-glyph rows (no GL here).

A label whose text changes every frame (a score, a timer) must cost little:

* every glyph (font, glyph id, size) gets one quad row on a line's baseline, with
  its atlas coordinates, when it is first seen: a digit is rasterised and packed
  into the atlas once, ever;
* a new text is `Font.layout` (HarfBuzz shaping, cached per run) plus one pass
  over its glyphs (a dict lookup and a shift each), one gather from the rows and
  one column addition (two when glyphs sit above or below the baseline);
* the finished quads of recent texts are kept too, so a text seen again is a
  dict lookup.

Colour glyphs (emoji) are packed as premultiplied RGBA and drawn untinted: each
template says which of its rows they are (`colour_rows`), and the renderer gives
those rows the text colour's alpha only.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import TYPE_CHECKING

import numpy as np

from guikit.render.quads import EMPTY, QUAD_FLOATS, X, Y
from guikit.text.lru import LRUCache

if TYPE_CHECKING:
    from guikit.text.atlas import AtlasRegion
    from guikit.text.font import Font, GlyphPlacement
    from guikit.text.layout import Line, Piece

# Recent texts' finished quads, least recently used out (see guikit.text.lru): every
# string of a screen at a few sizes, but not one entry per one-off string for ever.
TEMPLATE_CACHE_ENTRIES = 1024
TEMPLATE_CACHE_BYTES = 4 * 1024 * 1024
_ARRAY_OVERHEAD = 112  # bytes of a small numpy array besides its data

_Template = tuple[np.ndarray, "np.ndarray | None"]
# A piece's glyphs: rows (on their line's baseline), x, and what to add to y (None: 0).
_Gathered = tuple[list[int], list[int], "list[int] | None"]
MAX_BASELINES = 8
"""Baselines a font's glyph rows are made on, per size: the lines of a taller text past
that many take the rows on 0 and add their y."""


class TextQuads:
    """Builds the (uncoloured) quads of a text at the origin.

    Args:
        glyph_region: packs a glyph's bitmap into the atlas (once) and returns its region.
    """

    def __init__(self, glyph_region: Callable[[GlyphPlacement], AtlasRegion]) -> None:
        self._glyph_region = glyph_region
        self._row_of: dict[tuple[tuple[int, int, int], int], int] = {}
        self._rows: list[tuple[float, ...]] = []
        self._table = np.zeros((0, QUAD_FLOATS), np.float32)
        self._colour_rows: set[int] = set()
        # Glyph id -> row, per font, size and the baseline the rows are made on (so a line's
        # glyphs need no y added when none is offset up or down).
        self._gid_rows: dict[tuple[int, int, int], dict[int, int]] = {}
        self._baselines: dict[tuple[int, int], int] = {}
        self._templates: LRUCache[tuple[int, int, str], _Template] = LRUCache(
            TEMPLATE_CACHE_ENTRIES, max_weight=TEMPLATE_CACHE_BYTES,
            weigh=lambda entry: entry[0].nbytes + _ARRAY_OVERHEAD)
        # Marks the glyphs this builder keeps on the pieces of many-piece lines (see
        # `_gather_kept`): its rows are its own.
        self._token = object()
        self.rows_built = 0

    def template(self, text: str, font: Font, size: int) -> np.ndarray:
        """The quads of `text` with its top-left corner at (0, 0); colour left at 0.

        The array is shared (kept for the next draw of the text): copy it before changing
        it. (It is not made read-only: numpy's flag costs a label change 2 us, and nothing
        here writes into it: the renderer adds its place and colour into a new array.)
        """
        return self.template_and_colours(text, font, size)[0]

    def template_and_colours(self, text: str, font: Font, size: int) -> _Template:
        """`template`, and a boolean mask of its colour-glyph rows (None when it has none)."""
        key = (font.uid, size, text)
        entry = self._templates.get(key)
        if entry is None:
            entry = self._build(text, font, size)
            self._templates.put(key, entry)
        return entry

    @property
    def cached_texts(self) -> int:
        """How many texts' quads are kept now."""
        return len(self._templates)

    def _build(self, text: str, font: Font, size: int) -> _Template:
        # The quads are kept (the template cache): the layout is kept only if measuring
        # made it (a label in a layout pass); a hand-placed label's text is laid out once.
        lines = font.layout(text, size, keep=False).block.lines
        if len(lines) == 1 and len(lines[0].pieces) == 1:
            # One piece (a Label, a Latin readout): its glyphs are the text's.
            line = lines[0]
            piece = line.pieces[0]
            if piece.box is not None or not piece.ids:
                return EMPTY, None
            return self._quads(*self._gather(line, piece, size))
        rows: list[int] = []
        xs: list[int] = []
        ys: list[int] | None = None
        for line in lines:
            for piece in line.pieces:
                if piece.box is not None or not piece.ids:
                    continue
                piece_rows, piece_xs, piece_ys = self._gather_kept(line, piece, size)
                if piece_ys is not None and ys is None:
                    ys = [0] * len(rows)
                if ys is not None:
                    ys += piece_ys if piece_ys is not None else [0] * len(piece_rows)
                rows += piece_rows
                xs += piece_xs
        return self._quads(rows, xs, ys)

    def _quads(self, rows: list[int], xs: list[int], ys: list[int] | None) -> _Template:
        """The glyphs `rows` at `xs` (and moved down by `ys`), as quads: one take from the
        glyph rows and one addition for x (and one for y), and the mask of their colour
        glyphs (None when there is none)."""
        if not rows:
            return EMPTY, None
        if len(self._table) < len(self._rows):
            self._table = np.array(self._rows, np.float32).reshape(-1, QUAD_FLOATS)
        # Lists made arrays explicitly first: numpy's indexing with a list takes a slow path.
        count = len(rows)
        quads = self._table.take(np.fromiter(rows, np.intp, count), axis=0)
        quads[:, X] += np.fromiter(xs, np.float32, count)
        if ys is not None:
            quads[:, Y] += np.fromiter(ys, np.float32, count)
        colours = None
        if self._colour_rows and not self._colour_rows.isdisjoint(rows):
            colours = np.array([row in self._colour_rows for row in rows], bool)
        return quads, colours

    def _gather_kept(self, line: Line, piece: Piece, size: int) -> _Gathered:
        """`_gather`, kept on the piece (its `drawn`) for this builder and place: a changing
        readout's layout reuses its unchanged runs' pieces (guikit.text.layout), so their
        glyphs are found once, not on every change."""
        kept = piece.drawn
        if kept is not None and kept[0] is self._token and kept[1] == line.x \
                and kept[2] == line.baseline:
            return kept[3]
        gathered = self._gather(line, piece, size)
        piece.drawn = (self._token, line.x, line.baseline, gathered)
        return gathered

    def _gather(self, line: Line, piece: Piece, size: int) -> _Gathered:
        """A piece's visible glyphs: their rows (made on the line's baseline), whole-pixel
        x, and what to add to their y (None when nothing: no glyph offset up or down).
        Plain Python: for a short text, fewer numpy calls cost less."""
        source = piece.font
        left = line.x + piece.x + 0.5  # + 0.5: rounding to whole pixels by floor
        baseline = line.baseline + 0.5
        floor = math.floor
        base = floor(baseline)
        table, on = self._rows_on(0 if source is None else source.uid, size, base)
        get = table.get
        rows: list[int] = []
        xs: list[int] = []
        ys: list[int] | None = None
        if any(piece.y_offsets):
            ys = []
            for gid, pen, dx, dy in zip(piece.ids, piece.pens, piece.x_offsets,
                                        piece.y_offsets, strict=True):
                row = get(gid)
                if row is None:
                    row = self._new_row(table, source, gid, size, on)
                if row >= 0:  # (a glyph without pixels, a space, has none)
                    rows.append(row)
                    xs.append(floor(left + (pen + dx) / 64.0))
                    ys.append(floor(baseline - dy / 64.0) - on)
            return rows, xs, ys
        add_row, add_x = rows.append, xs.append
        left64 = left * 64.0
        if left64 != int(left64):  # (a line placed at a fraction of 1/64 pixel)
            for gid, pen, dx in zip(piece.ids, piece.pens, piece.x_offsets, strict=True):
                row = get(gid)
                if row is None:
                    row = self._new_row(table, source, gid, size, on)
                if row >= 0:
                    add_row(row)
                    add_x(floor(left + (pen + dx) / 64.0))
        else:
            # The pen in whole 1/64 pixels: floor((left64 + pen) / 64) is a shift, exactly
            # what the float sum gives (every term is a whole number of 1/64 pixels).
            start = int(left64)
            pens = piece.pens if not any(piece.x_offsets) else \
                [pen + dx for pen, dx in zip(piece.pens, piece.x_offsets, strict=True)]
            for gid, pen in zip(piece.ids, pens, strict=True):
                row = get(gid)
                if row is None:
                    row = self._new_row(table, source, gid, size, on)
                if row >= 0:
                    add_row(row)
                    add_x((start + pen) >> 6)
        return rows, xs, None if on == base else [base - on] * len(rows)

    def _rows_on(self, uid: int, size: int, base: int) -> tuple[dict[int, int], int]:
        """The glyph id -> row table of a font and size on the baseline `base`, and the
        baseline its rows are on: `base`, or 0 once the font and size have MAX_BASELINES
        tables (a long multi-line text: its later lines add their y)."""
        table = self._gid_rows.get((uid, size, base))
        if table is not None:
            return table, base
        made = self._baselines.get((uid, size), 0)
        if made >= MAX_BASELINES:
            base = 0
            table = self._gid_rows.get((uid, size, 0))
            if table is not None:
                return table, 0
        else:
            self._baselines[(uid, size)] = made + 1
        table = self._gid_rows[(uid, size, base)] = {}
        return table, base

    def _new_row(self, table: dict[int, int], source: Font | None, gid: int, size: int,
                 base: int) -> int:
        row = table[gid] = self._box_row(size, base) if source is None or gid == 0 else \
            self._add_glyph(source, gid, size, base)
        return row

    def _box_row(self, size: int, base: int) -> int:
        row = self._row_of.get(((0, 0, size), base))
        return self._add_glyph(None, 0, size, base) if row is None else row

    def _add_glyph(self, source: Font | None, gid: int, size: int, base: int) -> int:
        """The row of a glyph on the baseline `base` (-1 for one without pixels), made once:
        its bitmap packed into the atlas (once for every baseline), its rectangle relative
        to the pen."""
        from guikit.text.font import GlyphPlacement, glyph_bitmap

        bitmap = glyph_bitmap(source, gid if source is not None else 0, size)
        height, width = bitmap.pixels.shape[:2]
        key = (source.uid, gid, size) if source is not None else (0, 0, size)
        if not (height and width):
            self._row_of[(key, base)] = -1
            return -1
        glyph = GlyphPlacement(key, source, gid if source is not None else 0, size,
                               bitmap.left, base - bitmap.top, width, height, bitmap.color)
        row = self._add_row(glyph, base)
        if bitmap.color:
            self._colour_rows.add(row)
        return row

    def _add_row(self, glyph: GlyphPlacement, base: int) -> int:
        region = self._glyph_region(glyph)
        self.rows_built += 1
        self._rows.append((glyph.x, glyph.y, glyph.width, glyph.height,
                           region.x, region.y, region.x + glyph.width, region.y + glyph.height,
                           0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, region.page))
        row = self._row_of[(glyph.key, base)] = len(self._rows) - 1
        return row
