"""Text as quads: cached per text, built from per-glyph rows (no GL here).

A label whose text changes every frame (a score, a timer) must cost little:

* each (font, size) keeps a table of quad rows, one per character the font has
  placed at that size (`guikit.text.font.GlyphTable`), with the glyph's atlas
  coordinates filled in once, when the glyph is first seen. A digit is
  rasterised and packed into the atlas once, ever;
* a new text is `Font.glyph_run` (dict lookups and a cumulative sum) plus one
  gather from that table: no per-character Python objects;
* the finished quads of recent texts are kept too, so a text seen again is a
  dict lookup.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING

import numpy as np

from guikit.render.quads import EMPTY, QUAD_FLOATS, X
from guikit.text.lru import LRUCache

if TYPE_CHECKING:
    from guikit.text.atlas import AtlasRegion
    from guikit.text.font import Font, GlyphPlacement

# Recent texts' finished quads, least recently used out (see guikit.text.lru): every
# string of a screen at a few sizes, but not one entry per one-off string for ever.
TEMPLATE_CACHE_ENTRIES = 1024
TEMPLATE_CACHE_BYTES = 4 * 1024 * 1024
_ARRAY_OVERHEAD = 112  # bytes of a small numpy array besides its data


class TextQuads:
    """Builds the (uncoloured) quads of a text at the origin.

    Args:
        glyph_region: packs a glyph's bitmap into the atlas (once) and returns its region.
    """

    def __init__(self, glyph_region: Callable[[GlyphPlacement], AtlasRegion]) -> None:
        self._glyph_region = glyph_region
        self._tables: dict[tuple[int, int], np.ndarray] = {}
        self._templates: LRUCache[tuple[int, int, str], np.ndarray] = LRUCache(
            TEMPLATE_CACHE_ENTRIES, max_weight=TEMPLATE_CACHE_BYTES,
            weigh=lambda quads: quads.nbytes + _ARRAY_OVERHEAD)
        self.rows_built = 0

    def template(self, text: str, font: Font, size: int) -> np.ndarray:
        """The quads of `text` with its top-left corner at (0, 0); colour left at 0.

        The array is shared: copy it before changing it.
        """
        key = (font.uid, size, text)
        template = self._templates.get(key)
        if template is None:
            if "\n" in text or "\r" in text:
                template = self._from_layout(text, font, size)
            else:
                template = self._from_run(text, font, size)
            template.setflags(write=False)
            self._templates.put(key, template)
        return template

    @property
    def cached_texts(self) -> int:
        """How many texts' quads are kept now."""
        return len(self._templates)

    def _from_run(self, text: str, font: Font, size: int) -> np.ndarray:
        run = font.glyph_run(text, size)
        if not len(run.rows):
            return EMPTY
        table = self._table(font, size)
        quads = table[run.rows]
        quads[:, X] += run.pen
        return quads

    def _table(self, font: Font, size: int) -> np.ndarray:
        """The quad rows of every glyph in the font's table at `size` (extended as it grows)."""
        glyphs = font.glyph_table(size)
        key = (font.uid, size)
        table = self._tables.get(key)
        if table is None or len(table) < len(glyphs):
            start = 0 if table is None else len(table)
            rows = [self._row(placement) for placement in glyphs.placements[start:]]
            new = np.array(rows, np.float32).reshape(-1, QUAD_FLOATS)
            table = new if table is None else np.concatenate([table, new])
            self._tables[key] = table
        return table

    def _row(self, glyph: GlyphPlacement) -> tuple[float, ...]:
        if not (glyph.width and glyph.height):
            return (0.0,) * QUAD_FLOATS
        region = self._glyph_region(glyph)
        self.rows_built += 1
        return (glyph.x, glyph.y, glyph.width, glyph.height,
                region.x, region.y, region.x + glyph.width, region.y + glyph.height,
                0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, region.page)

    def _from_layout(self, text: str, font: Font, size: int) -> np.ndarray:
        rows = [self._row(glyph) for glyph in font.layout(text, size).glyphs]
        return np.array(rows, np.float32).reshape(-1, QUAD_FLOATS) if rows else EMPTY
