"""FreeType font loading, layout, kerning, fallbacks and the replacement box (no GL)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from guikit.text import Font, default_font, replacement_box
from guikit.text import font as font_module

MISSING = "\U0010fffd"  # the last private-use code point: in no shipped font


def test_default_font_ships_inside_the_package() -> None:
    font = default_font()
    assert font.name == "DejaVuSans.ttf"
    assert default_font() is font
    assert default_font(bold=True).name == "DejaVuSans-Bold.ttf"


@pytest.mark.parametrize("char", ["é", "ß", "Ж", "→", "A"])
def test_default_font_has_the_glyphs_the_issue_names(char: str) -> None:
    font = default_font()
    assert font.has_glyph(char)
    (glyph,) = font.layout(char, 24).glyphs
    assert glyph.source is font
    assert glyph.bitmap().pixels.max() == 255


def test_layout_positions_are_monotonic_and_inside_the_box() -> None:
    font = default_font()
    layout = font.layout("Hello, World", 20)
    xs = [glyph.x for glyph in layout.glyphs]
    assert xs == sorted(xs)
    assert layout.width > 0 and layout.height == layout.metrics.box_height
    for glyph in layout.glyphs:
        assert glyph.y >= 0 and glyph.y + glyph.height <= layout.height
        assert glyph.x + glyph.width <= layout.width + 2


def test_measure_grows_with_text_and_size() -> None:
    font = default_font()
    assert font.measure("abc", 16)[0] < font.measure("abcdef", 16)[0]
    assert font.measure("abc", 16)[0] < font.measure("abc", 32)[0]
    assert font.measure("", 16) == (0, font.metrics(16).box_height)
    two_lines = font.measure("a\nb", 16)[1]
    assert two_lines == font.metrics(16).line_height + font.metrics(16).box_height


def test_kerning_is_applied() -> None:
    # HarfBuzz kerns with the font's GPOS (or kern) table: "AV" is narrower than "A" + "V".
    font = default_font()
    size = 40
    alone = font.shape("A", size).width + font.shape("V", size).width
    assert font.shape("AV", size).width < alone - 1
    assert font.measure("AV", size)[0] < font.measure("A", size)[0] + font.measure("V", size)[0]


def test_missing_glyph_becomes_a_visible_box_never_an_error() -> None:
    font = default_font()
    layout = font.layout("a" + MISSING + "b", 24)
    box = [glyph for glyph in layout.glyphs if glyph.source is None]
    assert len(box) == 1
    pixels = box[0].bitmap().pixels
    assert pixels[0].min() == 255 and pixels[:, 0].min() == 255, "the outline is drawn"
    assert pixels[pixels.shape[0] // 2, pixels.shape[1] // 2] == 0, "the box is hollow"
    assert box[0].bitmap() is replacement_box(24)


def test_fallback_chain_is_consulted_before_the_box(tmp_path: Path) -> None:
    bold = Font(font_module.resources.files("guikit").joinpath(
        "data", "fonts", "DejaVuSans-Bold.ttf").read_bytes())
    font = default_font()
    # DejaVu Sans has a few private-use glyphs at U+F000.. that the bold face lacks.
    char = next(c for c in map(chr, range(0xE000, 0xF900))
                if font.has_glyph(c) and not bold.has_glyph(c))
    bold.fallbacks = [font]
    (glyph,) = bold.layout(char, 20).glyphs
    assert glyph.source is font


def test_loading_errors_name_the_file(tmp_path: Path) -> None:
    with pytest.raises(FileNotFoundError, match=r"nope\.ttf"):
        Font(tmp_path / "nope.ttf")
    bad = tmp_path / "bad.ttf"
    bad.write_bytes(b"this is not a font")
    with pytest.raises(ValueError, match=r"bad\.ttf"):
        Font(bad)


def test_bad_sizes_are_rejected() -> None:
    with pytest.raises(ValueError, match="size"):
        default_font().layout("a", 0)


def test_glyph_bitmaps_are_coverage_arrays() -> None:
    (glyph,) = default_font().layout("Ж", 32).glyphs
    pixels = glyph.bitmap().pixels
    assert pixels.dtype == np.uint8 and pixels.shape == (glyph.height, glyph.width)
    assert 0 < (pixels > 128).mean() < 0.8


def _ft_bitmap(data: bytes, rows: int, width: int, pitch: int, mode: int):
    """A FreeType FT_Bitmap over `data`, as freetype-py hands a glyph slot's (the data is
    returned too: it must outlive the bitmap)."""
    import ctypes

    import freetype
    from freetype.ft_structs import FT_Bitmap

    store = (ctypes.c_ubyte * len(data)).from_buffer_copy(data)
    raw = FT_Bitmap(rows=rows, width=width, pitch=pitch,
                    buffer=ctypes.cast(store, ctypes.POINTER(ctypes.c_ubyte)), num_grays=256,
                    pixel_mode=mode)
    return freetype.Bitmap(raw), store


def test_a_glyph_bitmap_is_read_by_its_pitch_without_its_row_padding() -> None:
    import freetype

    rows = bytes([1, 2, 3, 0, 4, 5, 6, 0])  # two rows of three, each padded to four bytes
    bitmap, store = _ft_bitmap(rows, 2, 3, 4, freetype.FT_PIXEL_MODE_GRAY)
    pixels = font_module._bitmap_pixels(bitmap)
    assert pixels.tolist() == [[1, 2, 3], [4, 5, 6]] and pixels.flags["C_CONTIGUOUS"]
    store[0] = 99  # FreeType renders the next glyph into the same buffer: a copy is kept
    assert pixels[0, 0] == 1
    # A negative pitch stores the bottom row first (freetype-py's list came out empty).
    flipped, _store = _ft_bitmap(rows, 2, 3, -4, freetype.FT_PIXEL_MODE_GRAY)
    assert font_module._bitmap_pixels(flipped).tolist() == [[4, 5, 6], [1, 2, 3]]
    # Colour glyphs are BGRA: the atlases take RGBA.
    bgra = bytes([10, 20, 30, 255, 40, 50, 60, 128, 0, 0, 0, 0])  # two pixels, padding
    colour, _store = _ft_bitmap(bgra, 1, 2, 12, freetype.FT_PIXEL_MODE_BGRA)
    assert font_module._bitmap_pixels(colour).tolist() == [[[30, 20, 10, 255],
                                                            [60, 50, 40, 128]]]


def test_kerning_uses_the_pairs_the_font_defines() -> None:
    # DejaVu Sans's kern table (read with fontTools) has A-V -131 and T-o -348
    # font units of 2048, and no pair for i-t or k-i: HarfBuzz applies exactly those.
    font = default_font()
    size = 48

    def kern(pair: str) -> float:
        return font.shape(pair, size).width - sum(font.shape(c, size).width for c in pair)

    assert kern("AV") == pytest.approx(-131 * size / 2048, abs=1 / 64)
    assert kern("To") == pytest.approx(-348 * size / 2048, abs=1 / 64)
    assert kern("it") == 0 and kern("ki") == 0


@pytest.mark.parametrize("text", ["AVATAR To Wa, yes.", "Score 00012345  Time 001.23s",
                                  "é ß Ж → " + MISSING + "x", "", "   ", "fi\u00a0ff"])
@pytest.mark.parametrize("size", [9, 16, 40])
def test_layout_places_the_shaped_glyphs(text: str, size: int) -> None:
    font = default_font()
    layout = font.layout(text, size)
    shaped = font.shape(text, size)
    pen = 0.0
    expected = []
    for glyph in shaped.glyphs:
        bitmap = glyph.font.glyph_bitmap(glyph.glyph_id, size) if glyph.font else \
            replacement_box(size)
        if bitmap.pixels.size:
            expected.append(int(np.floor(pen + glyph.x_offset + 0.5)) + bitmap.left)
        pen += glyph.advance
    assert [g.x for g in layout.glyphs] == expected
    assert layout.width == int(np.ceil(shaped.width - 1e-6))
    assert font.measure(text, size) == (layout.width, layout.height)


def test_shaping_rasterises_each_glyph_once() -> None:
    font = Font(font_module.resources.files("guikit").joinpath(
        "data", "fonts", "DejaVuSans.ttf").read_bytes())
    font.layout("0123456789 Score:", 20)
    bitmaps = len(font._bitmaps)
    for number in range(0, 100000, 7919):
        font.layout(f"Score: {number:09d}", 20)
    assert len(font._bitmaps) == bitmaps, "no digit is rasterised again"
