"""Shaping with HarfBuzz: a font's glyphs for a run of text, and the fonts a text falls back on.

HarfBuzz (through uharfbuzz) reads the same font bytes FreeType rasterises, so
the glyph ids it picks are the glyphs guikit draws: ligatures, GPOS kerning and
mark positioning, Arabic joining and Indic reordering all come from the font.

* `itemise` splits a paragraph into runs that one font draws at one bidi level:
  each character goes to the first font of the chain (the font, its fallbacks,
  then the fonts found on the system) that has it; combining marks, joiners,
  variation selectors and spaces stay with the run they are in, so a cluster
  is never split between fonts; an emoji followed by VS16 (U+FE0F) prefers a
  colour font. A character no font has gets `None` (the renderer's visible box).
* `line_runs` gives a one-line text's levels and runs, cached per font by the
  text with its digits read as 1 (a changing readout is one entry).
* `shape_run` shapes one such run (cached per font, size and direction; each
  real HarfBuzz call is counted in `stats`, so a test can check that an
  unchanged frame shapes nothing).
* `ShapedText` is what `Font.shape` returns: the glyphs of one line in visual
  order, with clusters as code point indices into the text.

Positions are in 26.6 fixed point (1/64 pixel) inside, and in pixels in the
public `ShapedGlyph`.
"""

from __future__ import annotations

import re
import unicodedata
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from guikit.text.bidi import digits_as_one, paragraph_levels, visual_order

if TYPE_CHECKING:
    from guikit.text.font import Font

RUN_CACHE_ENTRIES = 2048
"""Shaped runs a font keeps (least recently used out): every run of a real screen."""

ITEMISE_CACHE_ENTRIES = 512
"""Run splits a font keeps (by which font owns each character, and the levels)."""


class ShapeStats:
    """How much shaping happened (for tests and benches).

    Attributes:
        shape_calls: calls into HarfBuzz (cache misses of `shape_run`).
        shaped_chars: code points those calls shaped.
    """

    __slots__ = ("shape_calls", "shaped_chars")

    def __init__(self) -> None:
        self.shape_calls = 0
        self.shaped_chars = 0


stats = ShapeStats()
"""The process's shaping counters."""

_LONE_SURROGATE = re.compile("[\ud800-\udfff]")
# Characters that join the run they are in when its font has them (or, being
# default-ignorable, any font handles): combining marks, joiners, variation
# selectors, spaces; so "e" + U+0301 or an emoji ZWJ sequence stays in one font.
_INHERITING = frozenset({"Mn", "Me", "Mc", "Cf", "Zs"})
_INHERIT = object()
_VS16 = "\ufe0f"


def clean(text: str) -> str:
    """`text` with every lone surrogate replaced by U+FFFD (same length, so indices hold)."""
    if text.isascii() or _LONE_SURROGATE.search(text) is None:  # (isascii reads a flag)
        return text
    return _LONE_SURROGATE.sub("\ufffd", text)


@dataclass(frozen=True, slots=True)
class ShapedGlyph:
    """One glyph of shaped text.

    Attributes:
        glyph_id: the glyph in `font` (0: the font's .notdef, drawn as the missing box).
        cluster: the code point index in the text of the first character it draws.
        x_offset: pixels to move the glyph right from the pen (marks, kerning).
        y_offset: pixels to move the glyph up from the baseline.
        advance: pixels the pen moves after it.
        font: the font whose glyph it is, or None for a character no font has.
    """

    glyph_id: int
    cluster: int
    x_offset: float
    y_offset: float
    advance: float
    font: Font | None


@dataclass(slots=True, eq=False)
class ShapedRun:
    """One run of text shaped in one font at one bidi level; glyphs in visual order.

    Attributes:
        start: the run's first code point in the paragraph.
        end: one past its last.
        level: its bidi embedding level (odd: right to left).
        font: the font that shaped it, or None (every character is a missing box).
        size: text size in pixels.
        ids: glyph ids.
        clusters: per glyph, the paragraph index of its cluster's first character.
        advances: per glyph, the pen's advance in 1/64 pixels.
        x_offsets: per glyph, 1/64 pixels right of the pen.
        y_offsets: per glyph, 1/64 pixels up from the baseline.
        width: the sum of the advances, in 1/64 pixels.
        style: the layout engine's style for the run (guikit.text.layout), or None.
        box: for an inline box the layout engine placed, the box; None for text.
    """

    start: int
    end: int
    level: int
    font: Font | None
    size: int
    ids: tuple[int, ...]
    clusters: tuple[int, ...]
    advances: tuple[int, ...]
    x_offsets: tuple[int, ...]
    y_offsets: tuple[int, ...]
    width: int
    style: Any = None
    box: Any = None

    @property
    def rtl(self) -> bool:
        """Whether the run reads right to left."""
        return bool(self.level & 1)


class ShapedText:
    """One line of text shaped with HarfBuzz, as `Font.shape` gives it.

    Attributes:
        text: the text that was shaped.
        size: text size in pixels.
        runs: the runs in logical order.
        order: indices into `runs` in visual order (left to right).
        base_level: the paragraph's bidi level (1: right to left).
    """

    __slots__ = ("_glyphs", "base_level", "order", "runs", "size", "text")

    def __init__(self, text: str, size: int, runs: Sequence[ShapedRun], base_level: int) -> None:
        self.text = text
        self.size = size
        self.runs = tuple(runs)
        self.base_level = base_level
        self.order = tuple(visual_order([run.level for run in self.runs]))
        self._glyphs: tuple[ShapedGlyph, ...] | None = None

    @property
    def direction(self) -> str:
        """"ltr" or "rtl": the paragraph's base direction."""
        return "rtl" if self.base_level & 1 else "ltr"

    @property
    def width(self) -> float:
        """The advance width of the line in pixels."""
        return sum(run.width for run in self.runs) / 64.0

    @property
    def glyphs(self) -> tuple[ShapedGlyph, ...]:
        """Every glyph in visual order (left to right)."""
        if self._glyphs is None:
            glyphs = []
            for index in self.order:
                run = self.runs[index]
                for gid, cluster, advance, dx, dy in zip(run.ids, run.clusters, run.advances,
                                                         run.x_offsets, run.y_offsets,
                                                         strict=True):
                    glyphs.append(ShapedGlyph(gid, cluster, dx / 64.0, dy / 64.0,
                                              advance / 64.0, run.font))
            self._glyphs = tuple(glyphs)
        return self._glyphs

    def __repr__(self) -> str:
        return f"<ShapedText {self.text!r} {self.direction} {self.width:.1f}px>"


def shape_text(font: Font, text: str, size: int, direction: str = "auto") -> ShapedText:
    """Shape one line: bidi levels, fallback runs, HarfBuzz (see `Font.shape`)."""
    text = clean(text)
    base, levels = paragraph_levels(text, direction)
    return ShapedText(text, size, shape_items(font, text, size, levels, base), base)


def shape_items(font: Font, text: str, size: int, levels: Sequence[int] | None, base: int,
                offset: int = 0) -> list[ShapedRun]:
    """Every run of `text` (one paragraph, one style) shaped, in logical order; clusters are
    offset by `offset` (where `text` starts in its paragraph)."""
    return [shape_run(run_font, text[start:end], size, level, offset + start)
            for start, end, level, run_font in itemise(font, text, levels, base)]


def itemise(font: Font, text: str, levels: Sequence[int] | None, base: int = 0
            ) -> list[tuple[int, int, int, Font | None]]:
    """Split `text` into (start, end, level, font) runs: one bidi level and one font each.

    The list is cached (shared): do not change it.
    """
    if not text:
        return []
    if levels is not None and not isinstance(levels, tuple):
        levels = tuple(levels)
    if font.draws_alone(text):
        if levels is None:
            return [(0, len(text), base, font)]
        return font.level_runs(levels)
    # The runs depend only on which font owns each character (and on the characters that
    # inherit one) and on the levels: a readout whose digits change is one cache entry.
    # The font's owner table says that in one str.translate (its owners as private-use
    # code points, inheriting characters as themselves).
    resolved: list[Any] | None = None
    if _VS16 in text:
        resolved = _resolved_owners(font, text)
        key: tuple[Any, ...] = (tuple([owner if owner is not _INHERIT else char
                                       for owner, char in zip(resolved, text, strict=True)]),
                                levels, base)
    else:
        key = (text.translate(font.owner_codes), levels, base)
    cache = font.itemised
    found = cache.get(key)
    if found is None:
        if resolved is None:
            resolved = _resolved_owners(font, text)
        found = Runs(_itemise_owners(font, text, resolved, levels, base))
        cache.put(key, found)
    return found


def line_runs(font: Font, text: str, direction: str
              ) -> tuple[int, Sequence[int] | None, list[tuple[int, int, int, Font | None]]]:
    """A one-line paragraph's base level, levels and runs (`paragraph_levels`, then
    `itemise`): cached per font by the text with its digits read as 1 when the font's ten
    digits are one font's (they then own the same runs and have the same levels), so a
    changing non-Latin readout looks up one key instead of standing in and owning each of
    its characters again. (ASCII text is cheap to do again; a VS16 may make a digit an
    emoji's.)"""
    key = None
    if text.isascii():
        if direction != "rtl" and font.draws_printable_ascii and text.isprintable():
            # Printable ASCII the font has every glyph of: one left-to-right run of it.
            return 0, None, [(0, len(text), 0, font)] if text else []
    elif font.digits_alike and _VS16 not in text:
        key = (digits_as_one(text), direction)
        found = font.line_runs_cache.get(key)
        if found is not None:
            return found
    base, levels = paragraph_levels(text, direction)
    made = (base, levels, itemise(font, text, levels, base))
    if key is not None:
        font.line_runs_cache.put(key, made)
    return made


def _resolved_owners(font: Font, text: str) -> list[Any]:
    """Per character of `text`, the font that draws it (or _INHERIT), with an emoji before
    VS16 given to a colour font."""
    owners = font.char_owners(text, cached=True)
    resolved = [owners[char] for char in text]
    if _VS16 in owners:
        for index in range(len(text) - 1):
            if text[index + 1] == _VS16 and resolved[index] is not _INHERIT:
                resolved[index] = font.colour_owner(text[index]) or resolved[index]
    return resolved


class Runs(list[tuple[int, int, int, "Font | None"]]):
    """`itemise`'s cached runs, with a slot for what a one-line layout works out from them
    once (their visual order and line metrics: guikit.text.layout)."""

    __slots__ = ("line_plan",)

    def __init__(self, runs: Sequence[tuple[int, int, int, Font | None]] = ()) -> None:
        super().__init__(runs)
        self.line_plan: Any = None


def level_runs(font: Font, levels: tuple[int, ...]) -> Runs:
    """The runs of a text that `font` draws alone: one per stretch of equal levels."""
    cuts = [index for index in range(1, len(levels)) if levels[index] != levels[index - 1]]
    return Runs([(start, end, levels[start], font)
                 for start, end in zip([0, *cuts], [*cuts, len(levels)], strict=True)])


class OwnerCodes(dict[int, str]):
    """A font's `str.translate` table from a character to who draws it: a private-use
    code point per owner (a font of its chain, or None for the missing box), or the
    character itself for one that inherits its run's font (see `char_owner`). Filled as
    characters are first seen."""

    def __init__(self, font: Font) -> None:
        super().__init__()
        self._font = font
        self._codes: dict[int, str] = {}

    def __missing__(self, code: int) -> str:
        char = chr(code)
        owner = self._font.char_owners(char)[char]
        if owner is _INHERIT:
            found = char
        else:
            # Inheriting characters (marks, joiners, spaces) are never private-use ones.
            key = id(owner)  # the font's chain (held by it) keeps every owner alive
            found = self._codes.get(key) or self._codes.setdefault(
                key, chr(0xF0000 + len(self._codes)))
        if len(self) < 65536:
            self[code] = found
        return found


def _itemise_owners(font: Font, text: str, resolved: list[Any], levels: Sequence[int] | None,
                    base: int) -> list[tuple[int, int, int, Font | None]]:
    """The runs of `text` whose characters `resolved` says which font owns."""
    # Whole groups of one owner and one level at a time: a line of three scripts is a
    # handful of steps, not one per character.
    count = len(text)
    if levels is None:
        cuts = [i for i in range(1, count) if resolved[i] is not resolved[i - 1]]
    else:
        cuts = [i for i in range(1, count)
                if resolved[i] is not resolved[i - 1] or levels[i] != levels[i - 1]]
    runs: list[tuple[int, int, int, Font | None]] = []
    start = 0
    current: Font | None = None
    current_level = base
    have_current = False
    for first, stop in zip([0, *cuts], [*cuts, count], strict=True):
        owner = resolved[first]
        level = base if levels is None else levels[first]
        owned = (owner,) if owner is not _INHERIT else [
            _inherited(font, text[index], current if have_current else None)
            for index in range(first, stop)]
        for offset, char_owner in enumerate(owned):
            if have_current and char_owner is current and level == current_level:
                continue
            if have_current:
                runs.append((start, first + offset, current_level, current))
            start, current, current_level, have_current = (first + offset, char_owner, level,
                                                           True)
    runs.append((start, count, current_level, current))
    return runs


def _inherited(font: Font, char: str, current: Font | None) -> Font | None:
    """The font of an inheriting character: the current run's, if that font can draw it."""
    ignorable = unicodedata.category(char) == "Cf" or "\ufe00" <= char <= "\ufe0f"
    if current is not None and (ignorable or current.has_glyph(char)):
        return current
    # HarfBuzz hides default-ignorable characters (marks of direction, joiners) in any
    # font: they never become a missing box.
    return font if ignorable else font.resolve(char)


def char_owner(font: Font, char: str) -> object:
    """Which font draws `char` in `font`'s chain, or _INHERIT for characters that stay
    with their run (see `itemise`)."""
    if unicodedata.category(char) in _INHERITING:
        return _INHERIT
    if _emoji_presentation(char):
        return font.colour_owner(char) or font.resolve(char)
    return font.resolve(char)


def _emoji_presentation(char: str) -> bool:
    """Whether `char` shows as a colour emoji by default (the pictographs of the
    supplementary plane; the older symbols do so only with VS16)."""
    return 0x1F000 <= ord(char) <= 0x1FAFF


def shape_run(font: Font | None, text: str, size: int, level: int, offset: int) -> ShapedRun:
    """One run shaped by HarfBuzz in `font` (cached), with clusters offset to the paragraph."""
    rtl = bool(level & 1)
    if font is None:
        ids, clusters, advances, dx, dy = _boxes(text, size, rtl)
    else:
        ids, clusters, advances, dx, dy = font.shaped_run(text, size, rtl)
    if offset:
        clusters = tuple([cluster + offset for cluster in clusters])
    return ShapedRun(offset, offset + len(text), level, font, size, ids, clusters, advances,
                     dx, dy, sum(advances))


def _boxes(text: str, size: int, rtl: bool) -> tuple[tuple[int, ...], ...]:
    """A run of characters no font has: one missing box per character (marks ride along)."""
    from guikit.text.font import replacement_box

    advance = replacement_box(size).advance * 64
    clusters = [index for index, char in enumerate(text)
                if unicodedata.category(char) not in ("Mn", "Me")] or [0]
    if rtl:
        clusters.reverse()
    count = len(clusters)
    zeros = (0,) * count
    return zeros, tuple(clusters), (advance,) * count, zeros, zeros


_FEATURES: dict[str, bool] = {}
"""The features every text is shaped with: HarfBuzz's defaults (one dict, not one a call)."""
_ZEROS: dict[int, tuple[int, ...]] = {}
_hb: Any = None  # uharfbuzz, imported on the first shaping (not with guikit.text)


def harfbuzz_shape(hb_font: object, text: str, rtl: bool) -> tuple[tuple[int, ...], ...]:
    """Call HarfBuzz: (glyph ids, clusters, advances, x offsets, y offsets), 26.6 units."""
    global _hb
    if _hb is None:
        import uharfbuzz

        _hb = uharfbuzz
    hb = _hb
    stats.shape_calls += 1
    stats.shaped_chars += len(text)
    buffer = hb.Buffer()
    buffer.add_str(text)
    buffer.guess_segment_properties()
    buffer.direction = "rtl" if rtl else "ltr"
    hb.shape(hb_font, buffer, _FEATURES)
    infos = buffer.glyph_infos
    positions = buffer.glyph_positions
    x_offsets = [position.x_offset for position in positions]
    y_offsets = [position.y_offset for position in positions]
    return (tuple([info.codepoint for info in infos]), tuple([info.cluster for info in infos]),
            tuple([position.x_advance for position in positions]),
            tuple(x_offsets) if any(x_offsets) else _zeros(len(x_offsets)),
            tuple(y_offsets) if any(y_offsets) else _zeros(len(y_offsets)))


def _zeros(count: int) -> tuple[int, ...]:
    """`count` zeros, one shared tuple per length (most runs have no glyph offsets)."""
    zeros = _ZEROS.get(count)
    if zeros is None:
        zeros = (0,) * count
        if len(_ZEROS) < 4096:
            _ZEROS[count] = zeros
    return zeros


__all__ = ["ITEMISE_CACHE_ENTRIES", "RUN_CACHE_ENTRIES", "OwnerCodes", "Runs", "ShapeStats",
           "ShapedGlyph", "ShapedRun", "ShapedText", "clean", "itemise", "level_runs", "line_runs",
           "shape_items", "shape_run", "shape_text", "stats"]
