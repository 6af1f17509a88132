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

from collections.abc import Callable
from typing import TYPE_CHECKING

import numpy as np

from guikit.render.quads import EMPTY, QUAD_FLOATS, X, Y
from guikit.text.lru import LRUCache

if TYPE_CHECKING:
    from guikit.text.atlas import AtlasRegion
    from guikit.text.font import Font, GlyphPlacement

# Recent texts' finished quads, least recently used out (see guikit.text.lru): every
# string of a screen at a few sizes, but not one entry per one-off string for ever.
TEMPLATE_CACHE_ENTRIES = 1024
TEMPLATE_CACHE_BYTES = 4 * 1024 * 1024
_ARRAY_OVERHEAD = 112  # bytes of a small numpy array besides its data

_Template = tuple[np.ndarray, "np.ndarray | None"]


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
        self._templates: LRUCache[tuple[int, int, str], _Template] = LRUCache(
            TEMPLATE_CACHE_ENTRIES, max_weight=TEMPLATE_CACHE_BYTES,
            weigh=lambda entry: entry[0].nbytes + _ARRAY_OVERHEAD)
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
        glyphs = font.layout(text, size).glyphs
        if not glyphs:
            return EMPTY, None
        row_of = self._row_of
        rows = []
        for glyph in glyphs:
            row = row_of.get(glyph.key)
            if row is None:
                row = self._add_row(glyph)
            rows.append(row)
        if len(self._table) < len(self._rows):
            self._table = np.array(self._rows, np.float32).reshape(-1, QUAD_FLOATS)
        quads = self._table[rows]
        quads[:, X] = [glyph.x for glyph in glyphs]
        quads[:, Y] = [glyph.y for glyph in glyphs]
        colours = None
        if any(glyph.color for glyph in glyphs):
            colours = np.array([glyph.color for glyph in glyphs], bool)
        return quads, colours

    def _add_row(self, glyph: GlyphPlacement) -> int:
        region = self._glyph_region(glyph)
        self.rows_built += 1
        self._rows.append((0.0, 0.0, glyph.width, glyph.height,
                           region.x, region.y, region.x + glyph.width, region.y + glyph.height,
                           0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, region.page))
        row = self._row_of[glyph.key] = len(self._rows) - 1
        return row
