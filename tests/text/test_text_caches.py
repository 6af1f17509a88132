"""The per-string text caches stay bounded under one-off strings and keep a screen's strings.

A frame-time or timer readout makes a new string on every refresh (issue 14's soak
found the font's and the GL renderer's text caches growing by ~350 entries a minute);
these caches are least-recently-used with entry and weight bounds, while the glyphs
(digits included) stay in the glyph tables and the atlas.
"""

from __future__ import annotations

import tracemalloc
from importlib import resources

import pytest

from guikit.render.gl.atlas import AtlasTextures
from guikit.render.textquads import TEMPLATE_CACHE_BYTES, TEMPLATE_CACHE_ENTRIES, TextQuads
from guikit.text import Font
from guikit.text.font import LAYOUT_CACHE_ENTRIES, LAYOUT_CACHE_GLYPHS, MEASURE_CACHE_ENTRIES
from guikit.text.lru import LRUCache


def fresh_font() -> Font:
    """A font of its own, so other tests' strings are not in its caches."""
    return Font(str(resources.files("guikit") / "data" / "fonts" / "DejaVuSans.ttf"))


def test_a_million_distinct_keys_keep_the_cache_at_its_cap() -> None:
    cache: LRUCache[int, str] = LRUCache(1000, max_weight=5000, weigh=len)
    for key in range(1_000_000):
        cache.put(key, "x" * (key % 9))
        if key % 1000 == 0:
            assert len(cache) <= 1000 and cache.weight <= 5000
    assert len(cache) <= 1000 and cache.weight <= 5000
    assert len(cache) == 1000 or cache.weight > 5000 - 9
    assert 999_999 in cache and 0 not in cache


def test_least_recently_used_goes_first_and_an_oversized_entry_is_not_kept() -> None:
    cache: LRUCache[str, str] = LRUCache(3, max_weight=10, weigh=len)
    for key in "abc":
        cache.put(key, key)
    assert cache.get("a") == "a"  # now the most recently used
    cache.put("d", "d")
    assert "b" not in cache and {"a", "c", "d"} <= {k for k in "abcd" if k in cache}
    cache.put("e", "e" * 9)  # weight 12 > 10: the oldest go until it fits
    assert "e" in cache and cache.weight <= 10 and len(cache) <= 3
    cache.put("huge", "h" * 11)
    assert "huge" not in cache and "e" in cache
    cache.put("e", "ee")  # replacing an entry re-weighs it
    assert cache.weight == sum(len(cache.get(k)) for k in ["a", "c", "d", "e"] if k in cache)
    with pytest.raises(ValueError, match="max_entries"):
        LRUCache(0)
    with pytest.raises(ValueError, match="max_weight"):
        LRUCache(4, max_weight=-1)


def test_one_off_strings_keep_the_font_caches_at_their_caps_and_memory_flat() -> None:
    font = fresh_font()
    count = max(LAYOUT_CACHE_ENTRIES, MEASURE_CACHE_ENTRIES) + 100  # a full turnover

    def churn(start: int) -> None:
        for n in range(start, start + count):
            text = f"frame {n / 100:.2f} ms"
            font.measure(text, 14)
            font.layout(text, 14)

    churn(0)
    tracemalloc.start()  # counts only what is allocated while tracing: fill once more first
    try:
        churn(count)
        before = tracemalloc.get_traced_memory()[0]
        churn(2 * count)
        grown = tracemalloc.get_traced_memory()[0] - before
    finally:
        tracemalloc.stop()
    sizes = font.cache_sizes()
    assert sizes["measures"] == MEASURE_CACHE_ENTRIES
    assert 0 < sizes["layouts"] <= LAYOUT_CACHE_ENTRIES
    assert font._layouts.weight <= LAYOUT_CACHE_GLYPHS
    assert grown < 200_000, f"{count} more one-off strings grew memory by {grown} bytes"
    # The glyphs stay: each is rasterised once, whatever the strings were.
    assert len(font._bitmaps) <= len(set("frame 0123456789. msH"))


def test_one_off_texts_keep_the_template_cache_bounded_and_a_screen_keeps_its_entries() -> None:
    font = fresh_font()
    atlas = AtlasTextures()
    quads = TextQuads(atlas.glyph_region)
    screen = [(f"Menu entry {n}", size) for n in range(150) for size in (16, 24, 32)]
    first = {key: quads.template(key[0], font, key[1]) for key in screen}
    rows, glyphs = quads.rows_built, len(atlas.atlas)
    for frame in range(3 * TEMPLATE_CACHE_ENTRIES):
        quads.template(f"{frame * 7919 % 100000:05d} fps", font, 16)  # the one-off readout
        for text, size in screen[frame % 9::9]:  # the screen's labels are drawn too
            assert quads.template(text, font, size) is first[(text, size)]
        assert quads.cached_texts <= TEMPLATE_CACHE_ENTRIES
        assert quads._templates.weight <= TEMPLATE_CACHE_BYTES
    # Every label still hits; digits were packed once (no glyph rows or atlas regions
    # past the ones "0123456789 fps" added once).
    assert all(quads.template(text, font, size) is first[(text, size)] for text, size in screen)
    assert quads.cached_texts == TEMPLATE_CACHE_ENTRIES
    assert quads.rows_built - rows <= len(set("0123456789fps"))
    assert len(atlas.atlas) - glyphs <= len(set("0123456789fps"))


def test_a_changing_many_piece_readout_gathers_its_unchanged_pieces_once() -> None:
    # An Arabic readout is several pieces (words, digits): the unchanged ones keep their
    # glyphs on the piece, and the quads are where the layout places the glyphs.
    font = fresh_font()
    quads = TextQuads(AtlasTextures().glyph_region)
    gathered = []
    quads_gather = quads._gather
    quads._gather = lambda *args: gathered.append(args[1]) or quads_gather(*args)
    for number in range(700):
        text = f"النقاط: {number:05d}  الوقت: 01:{number % 60:02d}"
        built = quads.template(text, font, 18)
        assert built[:, :4].tolist() == [[g.x, g.y, g.width, g.height]
                                         for g in font.layout(text, 18).glyphs]
    line = font.layout(text, 18).block.lines[0]
    assert len(line.pieces) > 2
    assert all(piece.drawn is not None and piece.drawn[0] is quads._token
               for piece in line.pieces)
    # One new piece a change (the score's digits) and the clock's 60 values, once each.
    assert len(gathered) <= 700 + 60 + len(line.pieces)
    assert len({id(piece) for piece in gathered}) == len(gathered)


@pytest.mark.parametrize("text", [
    "Score: 01234  Time: 01:23.4", "النقاط: 01234  الوقت: 01:23", "مَرْحَبًا بِكُمْ",
    "שָׁלוֹם עולם", "नमस्ते क्षत्रिय", "スコア: 01234  時間", "ok 😀 ok ✨", "abc אבג 12 def",
    "two\nlines \u05d0", "e\u0301 \ue000 x", "\n".join(f"line {n} مَرْ" for n in range(12))])
def test_text_quads_are_the_layouts_glyph_placements(text: str) -> None:
    # The quads are gathered from per-glyph rows made on each line's baseline (one piece at
    # once, many-piece lines piece by piece, kept on the pieces; a text of more lines than
    # MAX_BASELINES adds their y): they must be where the layout places each glyph.
    from guikit.text.font import default_font

    font = default_font()
    quads = TextQuads(AtlasTextures().glyph_region)
    for _ in range(2):  # the second time: the many-piece lines' pieces from the cache
        template, colours = quads._build(text, font, 18)
        glyphs = font.layout(text, 18).glyphs
        assert template[:, :4].tolist() == [[g.x, g.y, g.width, g.height] for g in glyphs]
        wanted = [g.color for g in glyphs]
        assert (colours.tolist() if colours is not None else [False] * len(glyphs)) == wanted
    assert any(g.color for g in glyphs) == ("😀" in text)
