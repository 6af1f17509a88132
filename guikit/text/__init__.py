"""Text without GL: FreeType fonts, HarfBuzz shaping, bidi, fallbacks, layout, glyph atlases.

* `guikit.text.font`: `Font` (metrics, `shape`, `layout`, `measure`, glyph bitmaps),
  the packaged fonts and their fallback order.
* `guikit.text.shaping`: HarfBuzz runs, `ShapedText`, the shaping counters.
* `guikit.text.bidi`: the Unicode bidirectional algorithm for a paragraph.
* `guikit.text.layout`: the one layout engine every text widget uses (its `layout`
  and `layout_text` stay in that module, so `guikit.text.layout` is the module).
"""

from __future__ import annotations

from guikit.text.atlas import Atlas, AtlasPage, AtlasRegion
from guikit.text.font import (
    DEFAULT_FALLBACKS,
    PACKAGED_FONTS,
    Font,
    GlyphBitmap,
    GlyphPlacement,
    LineMetrics,
    TextLayout,
    default_font,
    glyph_bitmap,
    packaged_fallbacks,
    packaged_font,
    replacement_box,
    system_fallbacks,
)
from guikit.text.layout import InlineBox, Line, Piece, TextBlock, TextStyle
from guikit.text.shaping import ShapedGlyph, ShapedText

__all__ = [
    "DEFAULT_FALLBACKS",
    "PACKAGED_FONTS",
    "Atlas",
    "AtlasPage",
    "AtlasRegion",
    "Font",
    "GlyphBitmap",
    "GlyphPlacement",
    "InlineBox",
    "Line",
    "LineMetrics",
    "Piece",
    "ShapedGlyph",
    "ShapedText",
    "TextBlock",
    "TextLayout",
    "TextStyle",
    "default_font",
    "glyph_bitmap",
    "packaged_fallbacks",
    "packaged_font",
    "replacement_box",
    "system_fallbacks",
]
