"""Text without GL: FreeType fonts, layout with kerning and fallbacks, glyph atlases."""

from __future__ import annotations

from guikit.text.atlas import Atlas, AtlasPage, AtlasRegion
from guikit.text.font import (
    Font,
    GlyphBitmap,
    GlyphPlacement,
    LineMetrics,
    TextLayout,
    default_font,
    glyph_bitmap,
    replacement_box,
    system_fallbacks,
)

__all__ = [
    "Atlas",
    "AtlasPage",
    "AtlasRegion",
    "Font",
    "GlyphBitmap",
    "GlyphPlacement",
    "LineMetrics",
    "TextLayout",
    "default_font",
    "glyph_bitmap",
    "replacement_box",
    "system_fallbacks",
]
