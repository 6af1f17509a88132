"""HarfBuzz shaping, bidi order, fallback, carets in clusters, and what both renderers draw.

Shaping is checked against uharfbuzz itself on the same font bytes; the pixels
come from the GL renderer (llvmpipe through EGL) and the software renderer.
"""

from __future__ import annotations

import numpy as np
import pytest
import uharfbuzz as hb
from gallery_support import draw_with_gl, draw_with_software

from guikit import Container, Label, TextInput, VBox
from guikit.backends.text_service import MemoryTextService
from guikit.render.software import SoftwareRenderer
from guikit.testing import Driver
from guikit.text import shaping
from guikit.text.font import PACKAGED_FONTS, _packaged_bytes, default_font, packaged_font
from guikit.text.layout import InlineBox, TextStyle, layout

# (packaged font, text) for each script the issue names.
SCRIPTS = {
    "latin-ligatures": ("default", "office affine flow AVATAR"),
    "arabic": ("default", "مرحبا بالعالم"),
    "hebrew": ("default", "שָׁלוֹם עולם"),
    "devanagari": ("noto-devanagari", "नमस्ते दुनिया क्षत्रिय"),
    "japanese": ("noto-cjk-jp", "日本語のテキスト、スコア"),
}


def harfbuzz(name: str, text: str, size: int) -> list[tuple[int, int]]:
    """(glyph id, advance in 1/64 px) straight from uharfbuzz, in visual order."""
    font = hb.Font(hb.Face(_packaged_bytes(PACKAGED_FONTS[name])))
    font.scale = (size * 64, size * 64)
    buffer = hb.Buffer()
    buffer.add_str(text)
    buffer.guess_segment_properties()
    hb.shape(font, buffer, {})
    return [(info.codepoint, position.x_advance)
            for info, position in zip(buffer.glyph_infos, buffer.glyph_positions, strict=True)]


@pytest.mark.parametrize("script", sorted(SCRIPTS))
def test_shaping_gives_harfbuzzs_glyphs_and_advances(script: str) -> None:
    name, text = SCRIPTS[script]
    font = packaged_font(name)
    shaped = font.shape(text, 24)
    ours = [(glyph.glyph_id, round(glyph.advance * 64)) for glyph in shaped.glyphs]
    theirs = harfbuzz(name, text, 24)
    assert ours == theirs  # the same glyphs, advances and (visual) order
    assert all(glyph.font is font for glyph in shaped.glyphs), "no fallback was needed"
    assert shaped.width == pytest.approx(sum(advance for _gid, advance in theirs) / 64)


def test_ligatures_and_joining_happen() -> None:
    font = default_font()
    office = font.shape("office", 24)
    assert len(office.glyphs) == 4, "ffi is one glyph"
    assert [glyph.cluster for glyph in office.glyphs] == [0, 1, 4, 5]
    joined = font.shape("سلام", 24)
    separated = font.shape("\u0633\u200c\u0644\u200c\u0627\u200c\u0645", 24)
    assert [g.glyph_id for g in joined.glyphs] != [g.glyph_id for g in separated.glyphs]
    assert joined.direction == "rtl"


def test_bidi_order_of_a_mixed_paragraph() -> None:
    font = default_font()
    # a b c, a space, four Hebrew letters, a space, 1 2 3, a space, d e f: the Hebrew
    # reads right to left, its number left to right.
    shaped = font.shape("abc שלום 123 def", 20)
    assert [glyph.cluster for glyph in shaped.glyphs] == [
        0, 1, 2, 3, 9, 10, 11, 8, 7, 6, 5, 4, 12, 13, 14, 15]
    assert shaped.direction == "ltr"
    rtl = font.shape("שלום abc", 20)
    assert rtl.direction == "rtl"
    assert [glyph.cluster for glyph in rtl.glyphs] == [5, 6, 7, 4, 3, 2, 1, 0]
    assert font.shape("abc", 20, "rtl").direction == "rtl"
    # An override reverses Latin; an Arabic-digit number stays left to right.
    override = font.shape("\u202eabc\u202c", 20)
    assert [g.cluster for g in override.glyphs if g.cluster in (1, 2, 3)] == [3, 2, 1]
    digits = font.shape("العدد ١٢٣", 20)
    order = [g.cluster for g in digits.glyphs if g.cluster >= 6]
    assert order == [6, 7, 8]


def test_cached_and_shortcut_bidi_levels_are_the_algorithms() -> None:
    # paragraph_levels reads levels from a cache by the text's stand-ins (one character of
    # the same bidi class each), and gives a right-to-left paragraph of letters, marks and
    # spaces level 1 without the algorithm: both must be what python-bidi says of the text.
    import random

    from guikit.text import bidi

    pieces = ["مرحبا", "שלום", "abc", "12", "١٢٣", " ", "  ", ":", ".", "(", ")", "\u064e",
              "\u05b8", "-", "\u200f", "\u202b", "\u202c", "\u2067", "\u2069", "!"]
    chooser = random.Random(23)
    for _ in range(300):
        text = "".join(chooser.choice(pieces) for _ in range(chooser.randint(1, 9)))
        for direction in ("auto", "ltr", "rtl"):
            base, levels = bidi.paragraph_levels(text, direction)
            wanted_base, wanted = bidi._levels(text, direction)  # the algorithm on the text
            assert (base, tuple(levels or (0,) * len(text))) == (wanted_base, wanted), \
                (text, direction)


@pytest.mark.parametrize("template", ["النقاط: {n}  الوقت: 01:{n}", "スコア: {n} 時間 {n}",
                                      "שלום {n} abc", "ok 😀 {n}", "\u202b{n} ناقص\u202c"])
def test_a_readouts_runs_from_the_line_cache_are_what_itemise_makes(template: str) -> None:
    # One-line non-Latin texts are itemised once per pattern of non-digits (the digits read
    # as 1): every value must get the levels and runs the text itself has.
    font = default_font()
    for n in (0, 7, 1234, 99999, 5, 7):
        text = template.format(n=n)
        base, levels, runs = shaping.line_runs(font, text, "auto")
        fresh = default_font().with_fallbacks(font.fallbacks)  # no caches of its own yet
        wanted_base, wanted_levels = shaping.paragraph_levels(text, "auto")
        wanted = [(start, end, level, None if owner is None else owner.name)
                  for start, end, level, owner in shaping.itemise(fresh, text, wanted_levels,
                                                                  wanted_base)]
        assert (base, levels) == (wanted_base, wanted_levels)
        assert [(start, end, level, None if owner is None else owner.name)
                for start, end, level, owner in runs] == wanted
    assert font.digits_alike


def test_caret_moves_over_a_ligature_in_one_step_and_never_lands_inside() -> None:
    block = default_font().block("office", 24)
    assert block.move(1, 1) == 4 and block.move(4, -1) == 1
    assert block.caret_x(2) == block.caret_x(3) == block.caret_x(1)
    assert {block.index_at(x) for x in np.linspace(0, block.width, 200)} == {0, 1, 4, 5, 6}
    rects = block.selection_rects(2, 3)  # inside the ligature: the whole cluster shows
    assert len(rects) == 1 and rects[0][2] > 10


def test_caret_and_selection_across_a_direction_change() -> None:
    block = default_font().block("abc שלום", 24)
    # Right from the start walks every stop once, left to right on screen.
    index, x, seen = 0, None, []
    for _ in range(12):
        index, x = block.move_stop(index, 1, x)
        seen.append((index, x))
    xs = [x for _index, x in seen]
    assert xs == sorted(xs)
    assert [index for index, _x in seen[:8]] == [1, 2, 3, 4, 7, 6, 5, 4]
    # Selecting "c ש" (2..5) covers two separate spans on screen: "c " and the ש at the right.
    rects = block.selection_rects(2, 5)
    assert len(rects) == 2
    (left, _y, _w, _h), (right, _y2, width, _h2) = rects
    assert left < right and right + width == pytest.approx(block.width, abs=0.01)


def field_form(text: str, **options) -> tuple[TextInput, Driver]:
    box = VBox(padding=10)
    box.text_service = MemoryTextService()
    field = box.pack(TextInput(text, **options))
    box.layout()
    drive = Driver(box)
    drive.box = box
    return field, drive


def test_text_input_arrows_step_over_clusters_and_delete_takes_a_whole_cluster() -> None:
    field, drive = field_form("office e\u0301")
    drive.tap("Home")
    drive.tap("Right")
    drive.tap("Right")
    assert field.caret == 4, "Right crossed the ffi ligature at once"
    drive.tap("End")
    drive.tap("Left")
    assert field.caret == 7, "Left crossed e + combining acute at once"
    drive.tap("Delete")
    assert field.text == "office ", "Delete took the letter and its accent"


def test_text_input_right_walks_a_mixed_line_as_it_looks() -> None:
    field, drive = field_form("ab שלום")
    drive.tap("Home")
    seen = []
    for _ in range(8):
        drive.tap("Right")
        seen.append(field.caret)
    # a b _ then the Hebrew from its right-hand end (index 7 sits where index 3 does).
    assert seen == [1, 2, 3, 6, 5, 4, 3, 3]


def test_a_long_text_keystroke_lays_out_only_a_window_and_the_default_is_bounded() -> None:
    assert TextInput().max_length == 10_000
    field, drive = field_form("", max_length=None)
    field.text = "lorem ipsum " * 90_000  # about a megabyte
    field.model.move_to(500_000)
    renderer = SoftwareRenderer()
    renderer.begin_frame(400, 100)
    drive.box.draw(renderer)
    renderer.end_frame()
    before = shaping.stats.shaped_chars
    drive.type_text("x")
    renderer.begin_frame(400, 100)
    drive.box.draw(renderer)
    renderer.end_frame()
    shaped = shaping.stats.shaped_chars - before
    assert 0 < shaped <= 4 * 1024, f"one keystroke shaped {shaped} characters"
    assert field.text[500_000] == "x"
    pasted, _ = field_form("")
    pasted.text = "y" * 1_000_000
    assert len(pasted.text) == 10_000


def test_an_unchanged_frame_shapes_nothing() -> None:
    root = Container()
    for index, text in enumerate(["Score 120", "النقاط ١٢٠", "スコア 120", "नमस्ते", "😀 ok"]):
        root.pack(Label(text, position=(10, 10 + 30 * index)))
    renderer = SoftwareRenderer()
    for _ in range(2):
        renderer.begin_frame(300, 200)
        root.draw(renderer)
        renderer.end_frame()
    calls = shaping.stats.shape_calls
    for _ in range(5):
        renderer.begin_frame(300, 200)
        root.draw(renderer)
        renderer.end_frame()
    assert shaping.stats.shape_calls == calls


def test_fallback_chain_and_missing_box() -> None:
    font = default_font()
    shaped = font.shape("A日😀नa\U0010fffd", 20)
    names = [glyph.font.name if glyph.font else None for glyph in shaped.glyphs]
    assert names == ["DejaVuSans.ttf", "NotoSansCJKjp-Subset.otf", "OpenMoji-Color-Subset.ttf",
                     "NotoSansDevanagari-Regular.ttf", "DejaVuSans.ttf", None]
    assert font.layout("\U0010fffd", 20).glyphs[0].source is None


def test_layout_engine_wraps_aligns_and_places_inline_boxes() -> None:
    font = default_font()
    style = TextStyle(font, 16)
    block = layout([("The quick brown fox jumps over the lazy dog ", style),
                    (InlineBox(20, 12, key="icon"), style), (" end", style)],
                   width=120, align="center")
    assert len(block.lines) >= 3
    assert all(line.width <= 120 + 0.01 for line in block.lines)
    assert all(block.text[line.start - 1] == " " for line in block.lines[1:]
               if block.text[line.start - 1] != "\ufffc")
    assert any(line.x > 0 for line in block.lines), "short lines are centred"
    (box,) = block.boxes
    assert box.box.key == "icon" and 0 <= box.x <= 120
    japanese = font.block("日本語のテキストを折り返します。", 16, width=60)
    assert len(japanese.lines) > 1, "CJK breaks between characters"
    assert not any(japanese.text[line.start] in "、。" for line in japanese.lines)


class _OnBlack:
    """A label over a black backdrop (both renderers then start from the same pixels)."""

    def __init__(self, label: Label) -> None:
        self.label = label

    def draw(self, renderer) -> None:
        renderer.fill_rect((0, 0, 400, 80), (0.0, 0.0, 0.0, 1.0))
        self.label.draw(renderer)


@pytest.fixture(params=["software", "gl"])
def draw_label(request, gl_context):
    draw_with = draw_with_software if request.param == "software" else draw_with_gl

    def draw(text: str, size: int = 32, color=(1.0, 1.0, 1.0, 1.0)) -> np.ndarray:
        label = Label(text, size=size, color=color, position=(10, 10))
        return draw_with(None, _OnBlack(label), (400, 80))

    return draw


def test_joined_arabic_differs_from_the_letters_apart(draw_label) -> None:
    joined = draw_label("سلام")
    apart = draw_label("\u0633\u200c\u0644\u200c\u0627\u200c\u0645")
    assert (joined[..., :3] > 128).any()
    assert np.abs(joined.astype(int) - apart.astype(int)).sum() > 255 * 50


def test_an_emoji_is_drawn_in_colour(draw_label) -> None:
    pixels = draw_label("😀", size=40, color=(1.0, 1.0, 1.0, 1.0))[..., :3].astype(int)
    lit = pixels.max(axis=2) > 60
    chroma = pixels.max(axis=2) - pixels.min(axis=2)
    assert lit.sum() > 200
    assert (chroma[lit] > 80).mean() > 0.3, "coloured, not white coverage"
    yellow = (pixels[..., 0] > 180) & (pixels[..., 1] > 140) & (pixels[..., 2] < 90)
    assert yellow.sum() > 100, "OpenMoji's grinning face is yellow"


def test_cjk_glyphs_are_not_missing_boxes(draw_label) -> None:
    kanji = draw_label("日本語")
    boxes = draw_label("\U0010fffd\U0010fffd\U0010fffd")
    assert (kanji[..., 0] > 128).sum() > 100
    assert np.abs(kanji.astype(int) - boxes.astype(int)).sum() > 255 * 100
    for glyph in default_font().layout("日本語のテキスト", 24).glyphs:
        assert glyph.source is not None and glyph.source.name == "NotoSansCJKjp-Subset.otf"


@pytest.mark.parametrize("text", ["a\ud800b\udfffc", "\u202eevil\u202c \u2067x\u2069 \u202d",
                                  "e" + "\u0301" * 5000, "\u200f\u200e\u061c", "\x00\t\x7f"])
def test_hostile_text_draws_without_an_exception(draw_label, text: str) -> None:
    pixels = draw_label(text, size=16)
    assert pixels.shape[:2] == (80, 400)
    default_font().block(text, 16, width=50).caret_rect(len(text))


def test_a_theme_declares_ordered_fallbacks_for_all_fonts_and_per_font() -> None:
    from guikit.theme import Theme, ThemeError
    from guikit.theme.widget_styles import LabelStyle

    theme = Theme.from_toml(
        '[font]\nfont = "default"\nfallbacks = ["noto-cjk-jp", "openmoji"]\n'
        '[title]\nfont = { file = "default-bold", fallbacks = ["openmoji"] }\n', file="t.toml")
    assert [font.name for font in theme.font.fallbacks] == [
        "NotoSansCJKjp-Subset.otf", "OpenMoji-Color-Subset.ttf"]
    title = theme.style(LabelStyle, "title").font
    assert [font.name for font in title.fallbacks] == ["OpenMoji-Color-Subset.ttf"]
    assert title.shape("日", 16).glyphs[0].font is None or \
        title.shape("日", 16).glyphs[0].font.name != "NotoSansCJKjp-Subset.otf"
    assert theme.font.shape("日", 16).glyphs[0].font.name == "NotoSansCJKjp-Subset.otf"
    assert Theme.builtin("default").font is default_font(), "no list: guikit's own"
    with pytest.raises(ThemeError, match=r"font\.fallbacks\[1\].*nope\.ttf"):
        Theme.from_toml('[font]\nfallbacks = ["openmoji", "nope.ttf"]\n', file="bad.toml")


def test_shipped_fonts_are_package_data_with_their_licences_and_modest_sizes() -> None:
    from importlib import resources

    fonts = resources.files("guikit").joinpath("data", "fonts")
    for name in ("LICENSE-DejaVu.txt", "LICENSE-Noto.txt", "LICENSE-OpenMoji.txt",
                 "cjk-strings.txt"):
        assert fonts.joinpath(name).is_file()
    sizes = {name: len(fonts.joinpath(file).read_bytes()) for name, file in
             PACKAGED_FONTS.items()}
    assert sizes["noto-cjk-jp"] < 4_000_000 and sizes["openmoji"] < 3_000_000
    assert sum(sizes.values()) < 8_000_000
    # The subset holds every string the game's Japanese needs (the strings file).
    cjk = packaged_font("noto-cjk-jp")
    text = fonts.joinpath("cjk-strings.txt").read_text(encoding="utf-8")
    wanted = {char for line in text.splitlines() if not line.startswith("#") for char in line}
    missing = {char for char in wanted - {" "} if not cjk.has_glyph(char)
               and not default_font().has_glyph(char)}
    assert not missing


@pytest.mark.parametrize("text", ["Score: 01234  Time: 01:23.4", "النقاط: 01234  الوقت: 01:23",
                                  "スコア: 01234  時間: 01:23.4", "abc אבג 12 def", "ok 😀 ok"])
def test_the_one_line_path_places_what_the_general_layout_places(text: str) -> None:
    style = TextStyle(packaged_font("default"), 18)
    for number in (1, 2, 1):  # the second 1: the pieces from the one-line cache
        changed = text.replace("01234", f"0123{number}")
        quick = style.font.block(changed, 18)
        general = layout([(changed, style)])
        assert [(g.key, g.x, g.y) for g in quick.glyphs] == \
            [(g.key, g.x, g.y) for g in general.glyphs]
        assert quick.width == pytest.approx(general.width)
        assert quick.lines[0].clusters() == general.lines[0].clusters()


def test_a_run_moved_by_a_growing_number_is_shaped_once() -> None:
    # The number's run is new text each time; the Hebrew after it only moves, further each
    # time: shaped where it first stood, then taken from the font's run cache, however far
    # the number pushes it. A changing value in place is a one-off, not kept.
    font = default_font()
    font.block("ab 7 שלום", 18)
    calls = shaping.stats.shape_calls
    for number in (17, 170, 1700, 17000, 170000):
        font.block(f"ab {number} שלום", 18)
    assert shaping.stats.shape_calls - calls == 5  # the numbers only
    held = len(font._runs)
    for number in range(100, 200):
        font.block(f"ab {number} שלום", 18)
    assert len(font._runs) == held  # the same runs, 100 values: none kept


def test_a_changing_arabic_readout_shapes_only_its_changed_run() -> None:
    font = packaged_font("default")
    font.block("النقاط: 00000  الوقت: 01:23", 18)
    calls = shaping.stats.shape_calls
    for number in range(1, 11):
        font.block(f"النقاط: {number:05d}  الوقت: 01:23", 18)
    # One HarfBuzz call a frame, for the digits that moved: the words and the clock's
    # run are the pieces already laid out.
    assert shaping.stats.shape_calls - calls == 10
