"""Text as quads: cached per text, built from per-glyph rows (no GL here).

A label whose text changes every frame (a score, a timer) must cost little:

* every glyph (font, glyph id, size) gets one quad row at the origin, with its
  atlas coordinates, when it is first seen: a digit is rasterised and packed into
  the atlas once, ever;
* a new text is `Font.layout` (HarfBuzz shaping, cached per run) plus one gather
  from the rows and two column additions: no per-glyph work past a dict lookup;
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
# A piece's glyphs: rows, x, y (None: all at the baseline that follows), baseline.
_Gathered = tuple[list[int], list[int], "list[int] | None", int]


class TextQuads:
    """Builds the (uncoloured) quads of a text at the origin.

    Args:
        glyph_region: packs a glyph's bitmap into the atlas (once) and returns its region.
    """

    def __init__(self, glyph_region: Callable[[GlyphPlacement], AtlasRegion]) -> None:
        self._glyph_region = glyph_region
        self._row_of: dict[tuple[int, int, int], int] = {}
        self._rows: list[tuple[float, ...]] = []
        self._table = np.zeros((0, QUAD_FLOATS), np.float32)
        self._colour_rows: set[int] = set()
        self._gid_rows: dict[tuple[int, int], dict[int, int]] = {}
        self._templates: LRUCache[tuple[int, int, str], _Template] = LRUCache(
            TEMPLATE_CACHE_ENTRIES, max_weight=TEMPLATE_CACHE_BYTES,
            weigh=lambda entry: entry[0].nbytes + _ARRAY_OVERHEAD)
        # Marks the glyphs this builder keeps on the pieces of many-piece lines (see
        # `_gather_kept`): its rows are its own.
        self._token = object()
        self.rows_built = 0

    def template(self, text: str, font: Font, size: int) -> np.ndarray:
        """The quads of `text` with its top-left corner at (0, 0); colour left at 0.

        The array is shared: copy it before changing it.
        """
        return self.template_and_colours(text, font, size)[0]

    def template_and_colours(self, text: str, font: Font, size: int) -> _Template:
        """`template`, and a boolean mask of its colour-glyph rows (None when it has none)."""
        key = (font.uid, size, text)
        entry = self._templates.get(key)
        if entry is None:
            entry = self._build(text, font, size)
            entry[0].setflags(write=False)
            self._templates.put(key, entry)
        return entry

    @property
    def cached_texts(self) -> int:
        """How many texts' quads are kept now."""
        return len(self._templates)

    def _build(self, text: str, font: Font, size: int) -> _Template:
        lines = font.layout(text, size).block.lines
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
        y: int | None = None
        for line in lines:
            for piece in line.pieces:
                if piece.box is not None or not piece.ids:
                    continue
                piece_rows, piece_xs, piece_ys, piece_y = self._gather_kept(line, piece, size)
                if not piece_rows:
                    continue
                if ys is None and piece_ys is None and y in (None, piece_y):
                    y = piece_y  # every glyph so far on one baseline, none offset
                elif ys is None:
                    ys = [piece_y if y is None else y] * len(rows)  # (none yet while y is None)
                if ys is not None:
                    ys += piece_ys if piece_ys is not None else [piece_y] * len(piece_rows)
                rows += piece_rows
                xs += piece_xs
        return self._quads(rows, xs, ys, 0 if y is None else y)

    def _quads(self, rows: list[int], xs: list[int], ys: list[int] | None, y: int) -> _Template:
        """The glyphs `rows` at `xs` and `ys` (or all at `y`), as quads: one take from the
        glyph rows and one addition per column (the quads) and the mask of their colour
        glyphs (None when there is none)."""
        if not rows:
            return EMPTY, None
        if len(self._table) < len(self._rows):
            self._table = np.array(self._rows, np.float32).reshape(-1, QUAD_FLOATS)
        # Lists made arrays explicitly first: numpy's indexing with a list takes a slow path.
        count = len(rows)
        quads = self._table.take(np.fromiter(rows, np.intp, count), axis=0)
        quads[:, X] += np.fromiter(xs, np.float32, count)
        quads[:, Y] += y if ys is None else np.fromiter(ys, np.float32, count)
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
        """A piece's visible glyphs: their rows, whole-pixel x, and whole-pixel y (None
        when none is offset up or down: then all are at the returned baseline). Plain
        Python: for a short text, fewer numpy calls cost less."""
        source = piece.font
        uid = 0 if source is None else source.uid
        table = self._gid_rows.get((uid, size))
        if table is None:
            table = self._gid_rows[(uid, size)] = {}
        get = table.get
        left = line.x + piece.x + 0.5  # + 0.5: rounding to whole pixels by floor
        baseline = line.baseline + 0.5
        floor = math.floor
        rows: list[int] = []
        xs: list[int] = []
        ys: list[int] | None = None
        if any(piece.y_offsets):
            ys = []
            for gid, pen, dx, dy in zip(piece.ids, piece.pens, piece.x_offsets,
                                        piece.y_offsets, strict=True):
                row = get(gid)
                if row is None:
                    row = self._new_row(table, source, gid, size)
                if row >= 0:  # (a glyph without pixels, a space, has none)
                    rows.append(row)
                    xs.append(floor(left + (pen + dx) / 64.0))
                    ys.append(floor(baseline - dy / 64.0))
        else:
            for gid, pen, dx in zip(piece.ids, piece.pens, piece.x_offsets, strict=True):
                row = get(gid)
                if row is None:
                    row = self._new_row(table, source, gid, size)
                if row >= 0:
                    rows.append(row)
                    xs.append(floor(left + (pen + dx) / 64.0))
        return rows, xs, ys, floor(baseline)

    def _new_row(self, table: dict[int, int], source: Font | None, gid: int, size: int) -> int:
        row = table[gid] = self._box_row(size) if source is None or gid == 0 else \
            self._add_glyph(source, gid, size)
        return row

    def _box_row(self, size: int) -> int:
        row = self._row_of.get((0, 0, size))
        return self._add_glyph(None, 0, size) if row is None else row

    def _add_glyph(self, source: Font | None, gid: int, size: int) -> int:
        """The row of a glyph (-1 for one without pixels), made once: its bitmap packed
        into the atlas, its rectangle relative to the pen on the baseline."""
        from guikit.text.font import GlyphPlacement, glyph_bitmap

        bitmap = glyph_bitmap(source, gid if source is not None else 0, size)
        height, width = bitmap.pixels.shape[:2]
        key = (source.uid, gid, size) if source is not None else (0, 0, size)
        if not (height and width):
            self._row_of[key] = -1
            return -1
        glyph = GlyphPlacement(key, source, gid if source is not None else 0, size,
                               bitmap.left, -bitmap.top, width, height, bitmap.color)
        row = self._add_row(glyph)
        if bitmap.color:
            self._colour_rows.add(row)
        return row

    def _add_row(self, glyph: GlyphPlacement) -> int:
        region = self._glyph_region(glyph)
        self.rows_built += 1
        self._rows.append((glyph.x, glyph.y, glyph.width, glyph.height,
                           region.x, region.y, region.x + glyph.width, region.y + glyph.height,
                           0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, region.page))
        row = self._row_of[glyph.key] = len(self._rows) - 1
        return row
