"""FreeType fonts: loading, metrics, layout with kerning, fallback chain, glyph bitmaps.

Nothing here touches OpenGL. A renderer (the GL one, or a software one that
draws into a numpy array) asks a Font for a `TextLayout` -- where each glyph
goes, relative to the top-left corner of the text -- and for each glyph's
coverage bitmap, which it packs into its own atlas.

A character the font lacks is looked up in the font's own fallbacks, then in
fonts found on the system (DejaVu, Noto, FreeFont), and finally drawn as a
visible replacement box. Layout never raises for a character.
"""

from __future__ import annotations

import ctypes
import io
import itertools
import os
from collections.abc import Sequence
from dataclasses import dataclass
from functools import cache
from importlib import resources
from pathlib import Path

import freetype
import numpy as np

from guikit.text.lru import LRUCache

_FONT_IDS = itertools.count(1)
# The per-string caches (see guikit.text.lru): enough for every string of a real screen
# at a few text sizes, while one-off strings (a timer, a frame-time readout) push each
# other out instead of growing memory. Glyphs are kept apart, in the glyph tables.
LAYOUT_CACHE_ENTRIES = 1024
LAYOUT_CACHE_GLYPHS = 32768  # about 5 MB of GlyphPlacements at most
MEASURE_CACHE_ENTRIES = 2048
_UNKNOWN = np.iinfo(np.int64).min
# Kerning is kept as a matrix while a glyph table has at most this many rows.
_KERN_MATRIX_ROWS = 256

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
    """A glyph's coverage bitmap (uint8, rows top to bottom) and where it sits.

    Attributes:
        pixels: (height, width) uint8 coverage, 255 = fully inside.
        left: pixels from the pen position to the bitmap's left edge.
        top: pixels from the baseline up to the bitmap's top edge.
        advance: pixels the pen moves after this glyph.
    """

    pixels: np.ndarray
    left: int
    top: int
    advance: int


@dataclass(frozen=True, slots=True)
class GlyphPlacement:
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
    """

    key: tuple[int, int, int]
    source: Font | None
    glyph_index: int
    size: int
    x: int
    y: int
    width: int
    height: int

    def bitmap(self) -> GlyphBitmap:
        """The coverage bitmap to draw at (x, y)."""
        return glyph_bitmap(self.source, self.glyph_index, self.size)


@dataclass(frozen=True, slots=True)
class TextLayout:
    """Where every glyph of a text goes, relative to the text's top-left corner.

    Attributes:
        glyphs: the visible glyphs (spaces have none), in text order.
        width: the advance width of the widest line.
        height: the height of all lines' boxes.
        metrics: the font's line metrics at this size.
    """

    glyphs: tuple[GlyphPlacement, ...]
    width: int
    height: int
    metrics: LineMetrics


@dataclass(frozen=True, slots=True)
class GlyphRun:
    """One line of text laid out as arrays, for renderers that place glyphs in bulk.

    Attributes:
        rows: for each visible glyph, its row in `Font.glyph_table(size)`.
        pen: for each visible glyph, the pen position (whole pixels from the text's
            left edge, int64) it is drawn at; the glyph's own placement adds its bearing.
        width: the advance width of the text.
    """

    rows: np.ndarray
    pen: np.ndarray
    width: int


class GlyphTable:
    """Every character a font has drawn at one size, placed at pen position 0.

    Rows never change once added, so a renderer can keep its own per-row data
    (atlas texture coordinates) alongside and only add rows for new characters.

    Attributes:
        placements: per row, the glyph placed with its pen at 0 on the first line.
        advances: per row, the advance in pixels (an int64 array, grown as rows are added).
        visible: per row, whether the glyph has pixels (a space has none).
    """

    __slots__ = ("_advance_list", "_index", "_kern_matrix", "_kerning", "_latin", "_sources",
                 "_visible_list", "advances", "placements", "visible")

    def __init__(self) -> None:
        self._index: dict[str, int] = {}
        self._sources: list[tuple[Font | None, int]] = []
        self._kerning: dict[tuple[int, int], int] = {}
        self._advance_list: list[int] = []
        self._visible_list: list[bool] = []
        # Latin-1 characters straight to rows (-1: not placed yet), and kerning between
        # the first rows as a matrix (_UNKNOWN: not looked up yet): a line of digits and
        # letters is laid out without a Python loop.
        self._latin = np.full(256, -1, np.int64)
        self._kern_matrix = np.full((0, 0), _UNKNOWN, np.int64)
        self.placements: list[GlyphPlacement] = []
        self.advances = np.zeros(0, np.int64)
        self.visible = np.zeros(0, bool)

    def __len__(self) -> int:
        return len(self.placements)

    def kern_matrix(self, rows: int) -> np.ndarray:
        """The kerning matrix, grown to cover at least `rows` rows."""
        matrix = self._kern_matrix
        if len(matrix) < rows:
            side = max(64, 2 * rows)
            grown = np.full((side, side), _UNKNOWN, np.int64)
            grown[:len(matrix), :len(matrix)] = matrix
            self._kern_matrix = matrix = grown
        return matrix


class Font:
    """A FreeType typeface that can be used at any pixel size.

    Args:
        source: a path to a TrueType / OpenType file, or the file's bytes.
        fallbacks: fonts to look in for characters this one lacks.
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
        self.name = label
        self.uid = next(_FONT_IDS)
        self.fallbacks: list[Font] = list(fallbacks)
        self._current_size = 0
        self._has_kerning = bool(self._face.has_kerning)
        self._char_glyphs: dict[str, int] = {}
        self._advances: dict[tuple[int, int], int] = {}
        self._kerning: dict[tuple[int, int, int], int] = {}
        self._metrics: dict[int, LineMetrics] = {}
        self._bitmaps: dict[tuple[int, int], GlyphBitmap] = {}
        self._layouts: LRUCache[tuple[str, int], TextLayout] = LRUCache(
            LAYOUT_CACHE_ENTRIES, max_weight=LAYOUT_CACHE_GLYPHS,
            weigh=lambda layout: len(layout.glyphs) + 1)
        self._tables: dict[int, GlyphTable] = {}
        self._measures: LRUCache[tuple[str, int], tuple[int, int]] = LRUCache(
            MEASURE_CACHE_ENTRIES)

    def __repr__(self) -> str:
        return f"<Font {self.name}>"

    def cache_sizes(self) -> dict[str, int]:
        """Entries in this font's per-string caches (for soak and leak checks)."""
        return {"layouts": len(self._layouts), "measures": len(self._measures)}

    # -- FreeType access ------------------------------------------------------------------

    def _use_size(self, size: int) -> None:
        if size != self._current_size:
            self._face.set_pixel_sizes(0, size)
            self._current_size = size

    def glyph_index(self, char: str) -> int:
        """This font's glyph index for a character, 0 when it has none."""
        index = self._char_glyphs.get(char)
        if index is None:
            index = self._face.get_char_index(ord(char))
            self._char_glyphs[char] = index
        return index

    def has_glyph(self, char: str) -> bool:
        """Whether this font itself (not its fallbacks) has a glyph for the character."""
        return self.glyph_index(char) != 0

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

    def _advance(self, glyph: int, size: int) -> int:
        key = (glyph, size)
        advance = self._advances.get(key)
        if advance is None:
            advance = self._bitmap(glyph, size).advance
            self._advances[key] = advance
        return advance

    def _kern(self, left: int, right: int, size: int) -> int:
        if not self._has_kerning:
            return 0
        key = (left, right, size)
        value = self._kerning.get(key)
        if value is None:
            self._use_size(size)
            value = round(_glyph_kerning(self._face, left, right) / 64)
            self._kerning[key] = value
        return value

    def _bitmap(self, glyph: int, size: int) -> GlyphBitmap:
        key = (glyph, size)
        bitmap = self._bitmaps.get(key)
        if bitmap is None:
            bitmap = self._rasterise(glyph, size)
            self._bitmaps[key] = bitmap
        return bitmap

    def _rasterise(self, glyph: int, size: int) -> GlyphBitmap:
        self._use_size(size)
        self._face.load_glyph(glyph, freetype.FT_LOAD_RENDER | freetype.FT_LOAD_TARGET_LIGHT)
        slot = self._face.glyph
        source = slot.bitmap
        rows, width, pitch = source.rows, source.width, source.pitch
        if rows and width:
            flat = np.frombuffer(bytes(source.buffer), dtype=np.uint8)
            pixels = flat.reshape(rows, abs(pitch))[:, :width].copy()
            if pitch < 0:
                pixels = pixels[::-1].copy()
        else:
            pixels = np.zeros((0, 0), dtype=np.uint8)
        return GlyphBitmap(pixels, slot.bitmap_left, slot.bitmap_top, round(slot.advance.x / 64))

    # -- layout ---------------------------------------------------------------------------

    def _resolve(self, char: str) -> tuple[Font | None, int]:
        """Which font draws the character: this, a fallback, a system font, or None (box)."""
        index = self.glyph_index(char)
        if index:
            return self, index
        for font in itertools.chain(self.fallbacks, system_fallbacks()):
            if font is not self:
                index = font.glyph_index(char)
                if index:
                    return font, index
        return None, 0

    def layout(self, text: str, size: int) -> TextLayout:
        """Place every glyph of `text` at a pixel size, with kerning and fallbacks.

        Args:
            text: any Unicode text; newlines start new lines.
            size: text size in pixels (the em size).

        Returns:
            A TextLayout whose coordinates are relative to the text's top-left corner.
        """
        key = (text, size)
        cached = self._layouts.get(key)
        if cached is not None:
            return cached
        layout = self._layout(text, _check_size(size))
        self._layouts.put(key, layout)
        return layout

    def _layout(self, text: str, size: int) -> TextLayout:
        metrics = self.metrics(size)
        glyphs: list[GlyphPlacement] = []
        pen_x = 0
        line_top = 0
        width = 0
        previous: tuple[Font | None, int] = (None, 0)
        for char in text:
            if char == "\n":
                width = max(width, pen_x)
                pen_x = 0
                line_top += metrics.line_height
                previous = (None, 0)
                continue
            if char == "\r":
                continue
            source, index = self._resolve(char)
            if source is None:
                bitmap = replacement_box(size)
                key = (0, 0, size)
            else:
                if previous[0] is source and previous[1]:
                    pen_x += source._kern(previous[1], index, size)
                bitmap = source._bitmap(index, size)
                key = (source.uid, index, size)
            height, glyph_width = bitmap.pixels.shape
            if height and glyph_width:
                glyphs.append(GlyphPlacement(
                    key, source, index, size,
                    pen_x + bitmap.left,
                    line_top + metrics.ascender - bitmap.top,
                    glyph_width, height,
                ))
            pen_x += bitmap.advance
            previous = (source, index)
        width = max(width, pen_x)
        return TextLayout(tuple(glyphs), width, line_top + metrics.box_height, metrics)

    def caret_offsets(self, text: str, size: int) -> list[int]:
        """The pen's x before every character of one line and after the last.

        Entry i is where a caret between ``text[:i]`` and ``text[i:]`` goes: the
        advance width of ``text[:i]`` as `measure` gives it (kerning and fallbacks
        included), for all len(text) + 1 positions in one pass. Text fields use it
        for carets, selections and hit testing. Line breaks count as nothing.
        """
        offsets = [0]
        pen_x = 0
        previous: tuple[Font | None, int] = (None, 0)
        _check_size(size)
        for char in text:
            if char not in "\r\n":
                source, index = self._resolve(char)
                if source is None:
                    pen_x += replacement_box(size).advance
                else:
                    if previous[0] is source and previous[1]:
                        pen_x += source._kern(previous[1], index, size)
                    pen_x += source._bitmap(index, size).advance
                previous = (source, index)
            offsets.append(pen_x)
        return offsets

    def measure(self, text: str, size: int) -> tuple[int, int]:
        """(width, height) of `text` at a pixel size: advance width and line boxes."""
        key = (text, size)
        measured = self._measures.get(key)
        if measured is None:
            if "\n" in text or "\r" in text:
                layout = self.layout(text, size)
                measured = (layout.width, layout.height)
            else:
                measured = (self.glyph_run(text, size).width, self.metrics(size).box_height)
            self._measures.put(key, measured)
        return measured

    # -- bulk layout (one line) -----------------------------------------------------------

    def glyph_table(self, size: int) -> GlyphTable:
        """The rows `glyph_run` refers to at a pixel size."""
        table = self._tables.get(size)
        if table is None:
            table = self._tables[_check_size(size)] = GlyphTable()
        return table

    def glyph_run(self, text: str, size: int) -> GlyphRun:
        """Lay out one line of text as arrays: the same places as `layout`, without making
        a GlyphPlacement per character (a changing score costs a few dict lookups and
        numpy operations; glyphs already seen are never looked up in FreeType again).

        Raises:
            ValueError: when the text holds a line break (use `layout`), or for a bad size.
        """
        if "\n" in text or "\r" in text:
            raise ValueError("glyph_run lays out one line; use layout() for line breaks")
        table = self.glyph_table(size)
        index = self._rows_of(table, text, size)
        if not len(index):
            return GlyphRun(np.zeros(0, np.int64), np.zeros(0, np.int64), 0)
        if len(table.advances) != len(table.placements):
            table.advances = np.array(table._advance_list, np.int64)
            table.visible = np.array(table._visible_list, bool)
        steps = table.advances[index]
        pen = np.zeros(len(index), np.int64)
        if len(index) > 1:
            moves = steps[:-1]
            if self._has_kerning:
                moves = moves + self._kerning_of(table, index, size)
            np.cumsum(moves, out=pen[1:])
        width = int(pen[-1] + steps[-1])
        visible = table.visible[index]
        return GlyphRun(index[visible], pen[visible], width)

    def _rows_of(self, table: GlyphTable, text: str, size: int) -> np.ndarray:
        """The table row of every character, adding rows for characters not seen yet."""
        try:
            codes = np.frombuffer(text.encode("latin-1"), np.uint8)
        except UnicodeEncodeError:
            get = table._index.get
            rows = [get(char) for char in text]
            if None in rows:
                rows = [row if row is not None else self._add_row(table, char, size)
                        for row, char in zip(rows, text, strict=True)]
            return np.array(rows, np.int64)
        index = table._latin[codes]
        if len(index) and index.min() < 0:
            for char in {text[i] for i in np.flatnonzero(index < 0).tolist()}:
                self._add_row(table, char, size)
            index = table._latin[codes]
        return index

    def _kerning_of(self, table: GlyphTable, index: np.ndarray, size: int) -> np.ndarray:
        """Kerning between each pair of neighbouring rows (0 across fonts or after a box):
        a matrix gather for the first rows a table holds, dict lookups past them."""
        left, right = index[:-1], index[1:]
        if len(table.placements) > _KERN_MATRIX_ROWS:
            get = table._kerning.get
            pairs = list(zip(left.tolist(), right.tolist(), strict=True))
            values = np.array([get(pair, _UNKNOWN) for pair in pairs], np.int64)
        else:
            matrix = table.kern_matrix(len(table.placements))
            values = matrix[left, right]
        if values.min() > _UNKNOWN:
            return values
        values = values.astype(np.int64)
        for i in np.flatnonzero(values == _UNKNOWN).tolist():
            a, b = int(left[i]), int(right[i])
            values[i] = value = self._pair_kerning(table, a, b, size)
            if len(table.placements) > _KERN_MATRIX_ROWS:
                table._kerning[(a, b)] = value
            else:
                table._kern_matrix[a, b] = value
        return values

    @staticmethod
    def _pair_kerning(table: GlyphTable, left: int, right: int, size: int) -> int:
        (left_font, left_glyph), (right_font, right_glyph) = (table._sources[left],
                                                              table._sources[right])
        if right_font is not None and left_font is right_font and left_glyph:
            return right_font._kern(left_glyph, right_glyph, size)
        return 0

    def _add_row(self, table: GlyphTable, char: str, size: int) -> int:
        row = table._index.get(char)
        if row is not None:
            return row
        metrics = self.metrics(size)
        source, index = self._resolve(char)
        if source is None:
            bitmap = replacement_box(size)
            key = (0, 0, size)
        else:
            bitmap = source._bitmap(index, size)
            key = (source.uid, index, size)
        height, width = bitmap.pixels.shape
        table.placements.append(GlyphPlacement(key, source, index, size, bitmap.left,
                                               metrics.ascender - bitmap.top, width, height))
        table._sources.append((source, index))
        table._advance_list.append(bitmap.advance)
        table._visible_list.append(bool(height and width))
        row = table._index[char] = len(table.placements) - 1
        if ord(char) < 256:
            table._latin[ord(char)] = row
        return row


def _glyph_kerning(face: freetype.Face, left: int, right: int) -> int:
    """The unfitted horizontal kerning, in 26.6 pixels, between two glyph INDICES.

    freetype-py's `Face.get_kerning` takes characters and maps them to glyphs
    itself, so handing it glyph indices kerns the wrong pair; this calls
    FT_Get_Kerning with the indices directly.
    """
    vector = freetype.FT_Vector(0, 0)
    error = freetype.FT_Get_Kerning(face._FT_Face, left, right,
                                    freetype.FT_KERNING_UNFITTED, ctypes.byref(vector))
    return 0 if error else int(vector.x)


def _check_size(size: int) -> int:
    if not isinstance(size, int | np.integer) or size <= 0 or size > 1024:
        raise ValueError(f"text size must be a whole number of pixels in 1..1024, got {size!r}")
    return int(size)


def glyph_bitmap(source: Font | None, glyph_index: int, size: int) -> GlyphBitmap:
    """A glyph's coverage bitmap; `source` None gives the replacement box.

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


def _packaged_font(file_name: str) -> Font:
    data = resources.files("guikit").joinpath("data", "fonts", file_name).read_bytes()
    return Font(data, name=file_name)


@cache
def default_font(bold: bool = False) -> Font:
    """The DejaVu Sans that ships inside guikit (loaded once; works after pip install).

    Args:
        bold: DejaVu Sans Bold instead of the regular weight.
    """
    if bold:
        return _packaged_font("DejaVuSans-Bold.ttf")
    return _packaged_font("DejaVuSans.ttf")
