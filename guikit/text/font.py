"""FreeType fonts: loading, metrics, HarfBuzz shaping, the fallback chain, glyph bitmaps.

Nothing here touches OpenGL. A renderer (the GL one, or a software one that
draws into a numpy array) asks a Font for a `TextLayout` -- where each glyph
goes, relative to the top-left corner of the text -- and for each glyph's
bitmap, which it packs into its own atlas. The layout itself is
`guikit.text.layout`'s (shared by every text widget); the glyphs come from
HarfBuzz shaping the same font bytes FreeType rasterises (`Font.shape`).

A character the font lacks is looked up in the font's own fallbacks (in order),
then in fonts found on the system, and finally drawn as a visible replacement
box. The default font (DejaVu Sans: Latin, Greek, Cyrillic, Arabic, Hebrew)
falls back on the shipped Noto Sans Devanagari, a Japanese subset of Noto Sans
CJK and OpenMoji's colour emoji (`packaged_fallbacks`). Colour glyphs (COLR
fonts, through FreeType's FT_LOAD_COLOR) come as premultiplied RGBA bitmaps.
Layout never raises for a character.
"""

from __future__ import annotations

import io
import itertools
import math
import os
from collections.abc import Sequence
from dataclasses import dataclass
from functools import cache
from importlib import resources
from pathlib import Path
from typing import TYPE_CHECKING, Any, NamedTuple

import freetype
import numpy as np

from guikit.text.bidi import check_direction
from guikit.text.layout import TextStyle, layout_line, layout_text
from guikit.text.lru import LRUCache
from guikit.text.shaping import (
    _INHERIT,
    _VS16,
    ITEMISE_CACHE_ENTRIES,
    RUN_CACHE_ENTRIES,
    OwnerCodes,
    char_owner,
    harfbuzz_shape,
    level_runs,
    shape_text,
)

if TYPE_CHECKING:
    from guikit.text.layout import TextBlock
    from guikit.text.shaping import ShapedText

_FONT_IDS = itertools.count(1)
# The per-string caches (see guikit.text.lru): enough for every string of a real screen
# at a few text sizes, while one-off strings (a timer, a frame-time readout) push each
# other out instead of growing memory. Glyph bitmaps are kept apart, per glyph.
LAYOUT_CACHE_ENTRIES = 1024
LAYOUT_CACHE_GLYPHS = 32768  # about 5 MB of GlyphPlacements at most
MEASURE_CACHE_ENTRIES = 2048
SHAPE_CACHE_ENTRIES = 1024
# FT_FACE_FLAG_COLOR: the face has colour glyphs (COLR, CBDT, sbix).
_FACE_FLAG_COLOR = 1 << 14

# Fonts looked up, in order, for characters that neither a font nor its own fallbacks have.
SYSTEM_FALLBACK_PATHS: tuple[str, ...] = (
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/truetype/noto/NotoSans-Regular.ttf",
    "/usr/share/fonts/opentype/noto/NotoSansCJK-Regular.ttc",
    "/usr/share/fonts/truetype/noto/NotoSansSymbols-Regular.ttf",
    "/usr/share/fonts/truetype/noto/NotoSansSymbols2-Regular.ttf",
    "/usr/share/fonts/truetype/freefont/FreeSans.ttf",
    "/usr/share/fonts/truetype/unifont/unifont.ttf",
    "/Library/Fonts/Arial Unicode.ttf",
    "C:/Windows/Fonts/seguisym.ttf",
    "C:/Windows/Fonts/arialuni.ttf",
)

PACKAGED_FONTS: dict[str, str] = {
    "default": "DejaVuSans.ttf",
    "default-bold": "DejaVuSans-Bold.ttf",
    "default-italic": "DejaVuSans-Oblique.ttf",
    "default-bold-italic": "DejaVuSans-BoldOblique.ttf",
    "noto-devanagari": "NotoSansDevanagari-Regular.ttf",
    "noto-cjk-jp": "NotoSansCJKjp-Subset.otf",
    "openmoji": "OpenMoji-Color-Subset.ttf",
}
"""The fonts inside guikit, by the names themes use for them."""

DEFAULT_FALLBACKS: tuple[str, ...] = ("noto-devanagari", "noto-cjk-jp", "openmoji")
"""The packaged fonts the default fonts fall back on, in order."""


@dataclass(frozen=True, slots=True)
class LineMetrics:
    """Vertical metrics of a font at one size, in whole pixels.

    Attributes:
        ascender: from the top of the line box down to the baseline (positive).
        descender: from the baseline down to the bottom of the line box (positive).
        line_height: distance between the baselines of two lines.
        cap_height: height of a capital letter above the baseline.
    """

    ascender: int
    descender: int
    line_height: int
    cap_height: int

    @property
    def box_height(self) -> int:
        """Height of one line's box: ascender plus descender."""
        return self.ascender + self.descender


@dataclass(frozen=True, slots=True)
class GlyphBitmap:
    """A glyph's bitmap (rows top to bottom) and where it sits.

    Attributes:
        pixels: (height, width) uint8 coverage (255 = fully inside), or for a colour
            glyph (height, width, 4) uint8 premultiplied RGBA.
        left: pixels from the pen position to the bitmap's left edge.
        top: pixels from the baseline up to the bitmap's top edge.
        advance: pixels the pen moves after this glyph (FreeType's; layout uses HarfBuzz's).
    """

    pixels: np.ndarray
    left: int
    top: int
    advance: int

    @property
    def color(self) -> bool:
        """Whether this is a colour (RGBA) glyph, drawn in its own colours."""
        return self.pixels.ndim == 3


class GlyphPlacement(NamedTuple):
    """One glyph of a laid-out text.

    Attributes:
        key: hashable identity of the bitmap (font id, glyph index, size), for atlases.
        source: the font whose glyph this is, or None for the replacement box.
        glyph_index: the glyph in `source` (0 for the box).
        size: text size in pixels.
        x: left edge of the bitmap, pixels from the text's left edge.
        y: top edge of the bitmap, pixels from the text's top edge (the top of the line box).
        width: bitmap width in pixels.
        height: bitmap height in pixels.
        color: a colour glyph (RGBA bitmap, drawn untinted).
    """

    key: tuple[int, int, int]
    source: Font | None
    glyph_index: int
    size: int
    x: int
    y: int
    width: int
    height: int
    color: bool = False

    def bitmap(self) -> GlyphBitmap:
        """The bitmap to draw at (x, y)."""
        return glyph_bitmap(self.source, self.glyph_index, self.size)


class TextLayout:
    """Where every glyph of a text goes, relative to the text's top-left corner.

    Attributes:
        width: the advance width of the widest line (whole pixels, rounded up).
        height: the height of all lines' boxes.
        metrics: the font's line metrics at this size.
        block: the full layout (lines, carets, hit testing): see guikit.text.layout.
    """

    __slots__ = ("block", "height", "metrics", "width")

    def __init__(self, block: TextBlock, metrics: LineMetrics) -> None:
        self.block = block
        self.width = math.ceil(block.width - 1e-6)
        self.height = round(block.height)
        self.metrics = metrics

    @property
    def glyphs(self) -> tuple[GlyphPlacement, ...]:
        """The visible glyphs (spaces have none), in visual order, line by line (made on
        first use: measuring a text never places its glyphs)."""
        return self.block.glyphs


class Font:
    """A FreeType typeface that can be used at any pixel size.

    Args:
        source: a path to a TrueType / OpenType file, or the file's bytes.
        fallbacks: fonts to look in, in order, for characters this one lacks.
        name: a name for messages; the file name by default.

    Raises:
        FileNotFoundError: naming the path when there is no such file.
        ValueError: naming the file when it is not a font FreeType can read.
    """

    def __init__(
        self,
        source: str | os.PathLike[str] | bytes,
        *,
        fallbacks: Sequence[Font] = (),
        name: str | None = None,
    ) -> None:
        if isinstance(source, bytes):
            data, label = source, name or "<font bytes>"
            self.path: Path | None = None
        else:
            path = Path(source)
            if not path.is_file():
                raise FileNotFoundError(f"font file not found: {path}")
            data, label = path.read_bytes(), name or path.name
            self.path = path
        try:
            # From memory, so the file may be replaced on disk and packaged fonts work.
            self._face = freetype.Face(io.BytesIO(data))
        except freetype.FT_Exception as error:
            where = self.path or label
            raise ValueError(f"{where}: not a font FreeType can read ({error})") from None
        if not self._face.is_scalable:
            raise ValueError(f"{self.path or label}: not a scalable (outline) font")
        self._data = data
        self.name = label
        self.uid = next(_FONT_IDS)
        self.is_colour = bool(self._face.face_flags & _FACE_FLAG_COLOR)
        self._current_size = 0
        self._char_glyphs: dict[str, int] = {}
        self._metrics: dict[int, LineMetrics] = {}
        self._bitmaps: dict[tuple[int, int], GlyphBitmap] = {}
        self._infos: dict[tuple[int, int], tuple[int, int, int, int, bool]] = {}
        self._styles: dict[int, TextStyle] = {}
        self._hb_face: object | None = None
        self._hb_fonts: dict[int, object] = {}
        self._fallbacks: tuple[Font, ...] = ()
        self._reset_caches()
        self.fallbacks = fallbacks

    def _reset_caches(self) -> None:
        self._owners: dict[str, object] = {}
        self.owner_codes = OwnerCodes(self)
        """`str.translate` table: who draws each character (see shaping.itemise)."""
        self.itemised: LRUCache[tuple[Any, ...], list[tuple[int, int, int, Font | None]]] = \
            LRUCache(ITEMISE_CACHE_ENTRIES)
        """shaping.itemise's runs of this font's texts (cleared with the fallbacks)."""
        self._level_runs: LRUCache[tuple[int, ...], list[tuple[int, int, int, Font | None]]] = \
            LRUCache(ITEMISE_CACHE_ENTRIES)
        self.line_runs_cache: LRUCache[tuple[bytes, str], Any] = LRUCache(ITEMISE_CACHE_ENTRIES)
        """shaping.line_runs's levels and runs of one-line texts (cleared with the fallbacks)."""
        self._digits_alike: bool | None = None
        self._printable_ascii: bool | None = None
        self._alone: set[str] = set()
        self._not_alone: set[str] = set()
        self._layouts: LRUCache[tuple[str, int, str], TextLayout] = LRUCache(
            LAYOUT_CACHE_ENTRIES, max_weight=LAYOUT_CACHE_GLYPHS,
            weigh=lambda layout: len(layout.block.text) + 1)
        self._measures: LRUCache[tuple[str, int, str], tuple[int, int]] = LRUCache(
            MEASURE_CACHE_ENTRIES)
        self._shaped: LRUCache[tuple[str, int, str], ShapedText] = LRUCache(SHAPE_CACHE_ENTRIES)
        self._runs: LRUCache[tuple[str, int, bool], tuple[tuple[int, ...], ...]] = LRUCache(
            RUN_CACHE_ENTRIES, max_weight=1 << 18, weigh=lambda run: len(run[0]) + 1)

    def __repr__(self) -> str:
        return f"<Font {self.name}>"

    @property
    def fallbacks(self) -> tuple[Font, ...]:
        """The fonts looked in, in order, for characters this one lacks."""
        return self._fallbacks

    @fallbacks.setter
    def fallbacks(self, fonts: Sequence[Font]) -> None:
        fonts = tuple(fonts)
        for font in fonts:
            if not isinstance(font, Font):
                raise TypeError(f"a fallback must be a Font, got {font!r}")
        self._fallbacks = fonts
        self._reset_caches()  # which font draws a character may change

    def with_fallbacks(self, fallbacks: Sequence[Font]) -> Font:
        """This typeface with another fallback list (a new Font sharing the file's bytes)."""
        return Font(self._data, fallbacks=fallbacks, name=self.name)

    def chain(self) -> tuple[Font, ...]:
        """Every font looked in for a character: this, its fallbacks, the system's."""
        seen: dict[int, Font] = {}
        for font in itertools.chain((self,), self._fallbacks, system_fallbacks()):
            seen.setdefault(font.uid, font)
        return tuple(seen.values())

    def cache_sizes(self) -> dict[str, int]:
        """Entries in this font's per-string caches (for soak and leak checks)."""
        return {"layouts": len(self._layouts), "measures": len(self._measures),
                "shaped": len(self._shaped), "runs": len(self._runs)}

    # -- FreeType access ------------------------------------------------------------------

    def _use_size(self, size: int) -> None:
        if size != self._current_size:
            self._face.set_pixel_sizes(0, size)
            self._current_size = size

    def glyph_index(self, char: str) -> int:
        """This font's glyph index for a character, 0 when it has none."""
        index = self._char_glyphs.get(char)
        if index is None:
            code = ord(char)
            index = 0 if 0xD800 <= code <= 0xDFFF else self._face.get_char_index(code)
            self._char_glyphs[char] = index
        return index

    def has_glyph(self, char: str) -> bool:
        """Whether this font itself (not its fallbacks) has a glyph for the character."""
        return self.glyph_index(char) != 0

    def resolve(self, char: str) -> Font | None:
        """The first font of `chain()` that has the character, or None (a missing box)."""
        for font in self.chain():
            if font.glyph_index(char):
                return font
        return None

    def colour_owner(self, char: str) -> Font | None:
        """The first colour font of `chain()` that has the character (emoji + VS16)."""
        for font in self.chain():
            if font.is_colour and font.glyph_index(char):
                return font
        return None

    def draws_alone(self, text: str) -> bool:
        """Whether this font draws every character of `text` itself (no fallback, no
        emoji presentation selector): the one-run case, decided with one set test."""
        alone = self._alone
        if alone.issuperset(text):
            return True
        if not self._not_alone.isdisjoint(text):
            return False
        owners = self.char_owners(text)
        others = {char for char, owner in owners.items()
                  if (owner is not self and owner is not _INHERIT) or char == _VS16}
        if len(alone) < 65536:
            alone.update(set(owners) - others)
            self._not_alone.update(others)
        return not others

    @property
    def draws_printable_ascii(self) -> bool:
        """Whether this font draws every printable ASCII character itself (then a printable
        ASCII text is one run of it, known without looking at its characters)."""
        if self._printable_ascii is None:
            self._printable_ascii = self.draws_alone("".join(map(chr, range(0x20, 0x7F))))
        return self._printable_ascii

    @property
    def digits_alike(self) -> bool:
        """Whether one font of the chain draws all ten ASCII digits (then which digits a
        text has changes none of its runs)."""
        if self._digits_alike is None:
            owners = self.char_owners("0123456789")
            self._digits_alike = len({id(owner) for owner in owners.values()}) == 1
        return self._digits_alike

    def level_runs(self, levels: tuple[int, ...]) -> list[tuple[int, int, int, Font | None]]:
        """The (start, end, level, font) runs of a text this font draws alone, at `levels`
        (cached: a readout's levels are one tuple, whatever its digits)."""
        runs = self._level_runs.get(levels)
        if runs is None:
            runs = level_runs(self, levels)
            self._level_runs.put(levels, runs)
        return runs

    def char_owners(self, text: str, *, cached: bool = False) -> dict[str, object]:
        """For each character of `text`, which font draws it (see shaping.itemise).

        With `cached`, the font's whole table is returned when it holds every character
        of `text` already (it then has more keys than `text` has characters)."""
        owners = self._owners
        if cached and len(owners) < 65536 and owners.keys() >= set(text):
            return owners
        found = {}
        for char in set(text):
            owner = owners.get(char, owners)
            if owner is owners:
                owner = char_owner(self, char)
                if len(owners) < 65536:
                    owners[char] = owner
            found[char] = owner
        return found

    def metrics(self, size: int) -> LineMetrics:
        """Line metrics at a pixel size."""
        metrics = self._metrics.get(size)
        if metrics is None:
            metrics = self._compute_metrics(_check_size(size))
            self._metrics[size] = metrics
        return metrics

    def _compute_metrics(self, size: int) -> LineMetrics:
        self._use_size(size)
        scaled = self._face.size
        ascender = round(scaled.ascender / 64)
        descender = round(-scaled.descender / 64)
        cap_index = self.glyph_index("H")
        cap_height = self._bitmap(cap_index, size).top if cap_index else round(ascender * 0.7)
        return LineMetrics(ascender, descender, round(scaled.height / 64), cap_height)

    def glyph_info(self, glyph: int, size: int) -> tuple[int, int, int, int, bool]:
        """(left, top, width, height, colour) of a glyph's bitmap at a size (cached)."""
        key = (glyph, size)
        info = self._infos.get(key)
        if info is None:
            bitmap = self._bitmap(glyph, size)
            height, width = bitmap.pixels.shape[:2]
            info = self._infos[key] = (bitmap.left, bitmap.top, width, height, bitmap.color)
        return info

    def glyph_bitmap(self, glyph: int, size: int) -> GlyphBitmap:
        """The bitmap of glyph `glyph` at a pixel size (rasterised once)."""
        return self._bitmap(glyph, size)

    def _bitmap(self, glyph: int, size: int) -> GlyphBitmap:
        key = (glyph, size)
        bitmap = self._bitmaps.get(key)
        if bitmap is None:
            bitmap = self._rasterise(glyph, size)
            self._bitmaps[key] = bitmap
        return bitmap

    def _rasterise(self, glyph: int, size: int) -> GlyphBitmap:
        self._use_size(size)
        flags = freetype.FT_LOAD_RENDER | freetype.FT_LOAD_TARGET_LIGHT
        if self.is_colour:
            flags |= freetype.FT_LOAD_COLOR
        try:
            self._face.load_glyph(glyph, flags)
        except freetype.FT_Exception:
            return replacement_box(size)  # a glyph FreeType cannot load: the visible box
        slot = self._face.glyph
        source = slot.bitmap
        rows, width = source.rows, source.width
        advance = round(slot.advance.x / 64)
        if not (rows and width):
            return GlyphBitmap(np.zeros((0, 0), dtype=np.uint8), slot.bitmap_left,
                               slot.bitmap_top, advance)
        return GlyphBitmap(_bitmap_pixels(source), slot.bitmap_left, slot.bitmap_top, advance)

    # -- shaping --------------------------------------------------------------------------

    def _hb_font(self, size: int) -> object:
        hb_font = self._hb_fonts.get(size)
        if hb_font is None:
            import uharfbuzz as hb

            if self._hb_face is None:
                self._hb_face = hb.Face(self._data)
            hb_font = hb.Font(self._hb_face)
            hb_font.scale = (size * 64, size * 64)  # positions in 26.6 pixels
            self._hb_fonts[size] = hb_font
        return hb_font

    def shaped_run(self, text: str, size: int, rtl: bool, *, keep: bool = True
                   ) -> tuple[tuple[int, ...], ...]:
        """HarfBuzz's (glyph ids, clusters, advances, x offsets, y offsets) for a run of
        text this font draws, in 1/64 pixels, cached (with `keep` False it is shaped now,
        neither looked up nor kept: the caller's own cache keeps what it makes of it, as a
        one-run line's layout is the font's layout cache's)."""
        if not keep:
            return harfbuzz_shape(self._hb_fonts.get(size) or self._hb_font(_check_size(size)),
                                  text, rtl)
        key = (text, size, rtl)
        run = self._runs.get(key)
        if run is None:
            hb_font = self._hb_fonts.get(size) or self._hb_font(_check_size(size))
            run = harfbuzz_shape(hb_font, text, rtl)
            self._runs.put(key, run)
        return run

    def shape(self, text: str, size: int, direction: str = "auto") -> ShapedText:
        """Shape one line of text with HarfBuzz: bidi runs, fallback fonts, glyphs.

        Args:
            text: the text (one line: line breaks are shaped as nothing).
            size: text size in pixels.
            direction: "auto" (from the first strong character), "ltr" or "rtl".

        Returns:
            A ShapedText: `.glyphs` in visual order (glyph id, cluster as a code point
            index into `text`, offsets and advance in pixels, the font), `.width` and
            `.direction`. Cached: shaping the same text again costs a dict lookup.
        """
        key = (text, size, direction)
        shaped = self._shaped.get(key)
        if shaped is None:
            check_direction(direction)
            shaped = shape_text(self, text, _check_size(size), direction)
            self._shaped.put(key, shaped)
        return shaped

    # -- layout ---------------------------------------------------------------------------

    def block(self, text: str, size: int, *, direction: str = "auto", width: float | None = None,
              align: str = "start") -> TextBlock:
        """`guikit.text.layout.layout_text` of `text` in this font: lines, carets, hits."""
        style = self._styles.get(size)
        if style is None:
            style = self._styles[size] = TextStyle(self, _check_size(size))
        if width is None and not _has_line_break(text):
            return layout_line(text, style, direction)
        return layout_text(text, style, width=width, align=align, direction=direction)

    def layout(self, text: str, size: int, direction: str = "auto", *,
               keep: bool = True) -> TextLayout:
        """Place every glyph of `text` at a pixel size: shaped, bidi-ordered, with fallbacks.

        Args:
            text: any Unicode text; newlines start new lines.
            size: text size in pixels (the em size).
            direction: the paragraphs' base direction: "auto", "ltr" or "rtl".
            keep: whether a layout made now is kept in the font's cache (False for a
                caller that keeps what it makes of it, as the GL renderer keeps a text's
                quads: a hand-placed HUD label, never measured, then costs one cache
                entry a change, not two). A layout already held is returned either way.

        Returns:
            A TextLayout whose coordinates are relative to the text's top-left corner.
        """
        key = (text, size, direction)
        cached = self._layouts.get(key)
        if cached is not None:
            return cached
        style = self._styles.get(size)
        if style is None or _has_line_break(text):
            block = self.block(text, size, direction=direction)
        else:
            block = layout_line(text, style, direction)  # what block() does, one call less
        layout = TextLayout(block, self.metrics(size))
        if keep:
            self._layouts.put(key, layout)
        return layout

    def caret_offsets(self, text: str, size: int, direction: str = "auto") -> list[float]:
        """Where a caret goes at every index of one line: entry i is the x of a caret
        between ``text[:i]`` and ``text[i:]`` (indices inside a cluster get its start's).

        In left-to-right text these grow with i (the advance of ``text[:i]``); in bidi text
        they follow the screen. Line breaks count as nothing.
        """
        block = self.layout(text, size, direction).block
        if block is None:  # pragma: no cover - layouts always carry their block
            return [0.0] * (len(text) + 1)
        return [block.caret_x(index) for index in range(len(text) + 1)]

    def measure(self, text: str, size: int, direction: str = "auto") -> tuple[int, int]:
        """(width, height) of `text` at a pixel size: advance width and line boxes."""
        key = (text, size, direction)
        measured = self._measures.get(key)
        if measured is None:
            layout = self.layout(text, size, direction)
            measured = (layout.width, layout.height)
            self._measures.put(key, measured)
        return measured


def _has_line_break(text: str) -> bool:
    return "\n" in text or "\r" in text or "\u2028" in text or "\u2029" in text


def _check_size(size: int) -> int:
    if not isinstance(size, int | np.integer) or size <= 0 or size > 1024:
        raise ValueError(f"text size must be a whole number of pixels in 1..1024, got {size!r}")
    return int(size)


def _bitmap_pixels(source: Any) -> np.ndarray:
    """A copy of the glyph FreeType rendered into `source` (its slot's FT_Bitmap, rows and
    width not 0), top row first: rows x width coverage, or rows x width x 4 RGBA.

    Read through a numpy view of FreeType's own buffer (freetype-py's `buffer` builds a
    Python list of every byte: a third of the time of drawing big text the first time),
    `abs(pitch)` bytes a row (its padding cut off); a negative pitch stores the bottom
    row first. The copy is needed: the next glyph the face loads reuses the buffer.
    """
    rows, width, pitch = source.rows, source.width, source.pitch
    stride = abs(pitch)
    buffer = np.ctypeslib.as_array(source._FT_Bitmap.buffer, shape=(rows * stride,))
    if source.pixel_mode == freetype.FT_PIXEL_MODE_BGRA:
        # FreeType's colour glyphs are premultiplied BGRA; the atlases hold RGBA.
        view = buffer.reshape(rows, stride // 4, 4)[:, :width, [2, 1, 0, 3]]
    else:
        view = buffer.reshape(rows, stride)[:, :width]
    return np.array(view[::-1] if pitch < 0 else view, dtype=np.uint8, order="C")


def glyph_bitmap(source: Font | None, glyph_index: int, size: int) -> GlyphBitmap:
    """A glyph's bitmap; `source` None gives the replacement box.

    Args:
        source: the font whose glyph it is (a GlyphPlacement's `source`).
        glyph_index: the glyph index in that font.
        size: text size in pixels.
    """
    if source is None:
        return replacement_box(size)
    return source._bitmap(glyph_index, size)


@cache
def replacement_box(size: int) -> GlyphBitmap:
    """The visible hollow box drawn for a character no font has."""
    width = max(4, round(size * 0.55))
    height = max(6, round(size * 0.72))
    line = max(1, round(size / 14))
    pixels = np.zeros((height, width), dtype=np.uint8)
    pixels[:line, :] = 255
    pixels[-line:, :] = 255
    pixels[:, :line] = 255
    pixels[:, -line:] = 255
    bearing = max(1, round(size * 0.08))
    return GlyphBitmap(pixels, bearing, height, width + 2 * bearing)


@cache
def system_fallbacks() -> tuple[Font, ...]:
    """Fonts found on this system to fall back on, in SYSTEM_FALLBACK_PATHS order."""
    fonts = []
    for candidate in SYSTEM_FALLBACK_PATHS:
        try:
            fonts.append(Font(candidate))
        except (OSError, ValueError):
            continue
    return tuple(fonts)


def _packaged_bytes(file_name: str) -> bytes:
    return resources.files("guikit").joinpath("data", "fonts", file_name).read_bytes()


@cache
def packaged_font(name: str) -> Font:
    """A font inside guikit by its theme name (see PACKAGED_FONTS), without fallbacks.

    Raises:
        ValueError: for a name that is not one of PACKAGED_FONTS.
    """
    file_name = PACKAGED_FONTS.get(name)
    if file_name is None:
        raise ValueError(f"no packaged font {name!r} (known: {', '.join(PACKAGED_FONTS)})")
    return Font(_packaged_bytes(file_name), name=file_name)


@cache
def packaged_fallbacks() -> tuple[Font, ...]:
    """The default fallback fonts (DEFAULT_FALLBACKS), loaded once."""
    return tuple(packaged_font(name) for name in DEFAULT_FALLBACKS)


@cache
def default_font(bold: bool = False, italic: bool = False) -> Font:
    """The DejaVu Sans that ships inside guikit, falling back on the packaged Devanagari,
    Japanese and emoji fonts (loaded once; works after pip install).

    Args:
        bold: DejaVu Sans Bold instead of the regular weight.
        italic: DejaVu Sans Oblique (with `bold`: Bold Oblique), the real slanted files.
    """
    name = "default" + ("-bold" if bold else "") + ("-italic" if italic else "")
    file_name = PACKAGED_FONTS[name]
    return Font(_packaged_bytes(file_name), name=file_name, fallbacks=packaged_fallbacks())
