"""Lines are spaced by the tallest font drawn on them, a fallback's included (issue 23).

Japanese in DejaVu Sans is drawn by its fallback, Noto Sans CJK, whose ascender and
descender are taller than DejaVu's: a line box taken from DejaVu alone is shorter
than the text drawn on it, so wrapped lines' boxes overlap (as the player's-eye
check found on the intro).
"""

from __future__ import annotations

import numpy as np
import pytest

from guikit import Container, Label, RichText, TextArea
from guikit.screencheck import ProbeRenderer, intersect
from guikit.text.font import default_font, packaged_font
from guikit.text.layout import TextStyle, layout_line, layout_text

JAPANESE = ("薄明かりの中、オーブが柱のあいだを光りながら漂っています。"
            "時間切れになる前に飛び込みましょう。シアンは百点、マゼンタは二百五十点。")
SIZE = (320, 240)


def _cjk() -> object:
    return packaged_font("noto-cjk-jp")


@pytest.mark.parametrize("size", [11, 16, 24])
def test_wrapped_japanese_lines_take_the_fallback_fonts_height(size):
    block = layout_text(JAPANESE, TextStyle(default_font(), size), width=150)
    cjk = _cjk().metrics(size)
    assert len(block.lines) >= 3 and cjk.box_height > default_font().metrics(size).box_height
    for line, below in zip(block.lines, block.lines[1:], strict=False):
        assert line.ascent >= cjk.ascender and line.descent >= cjk.descender
        assert line.y + line.height <= below.y  # the boxes do not overlap
    for line in block.lines:  # each piece's drawn box (its font's) lies in its line's
        for piece in line.pieces:
            metrics = (piece.font or piece.style.font).metrics(size)
            assert line.y <= line.baseline - metrics.ascender
            assert line.baseline + metrics.descender <= line.y + line.height


def test_a_latin_line_keeps_its_own_height_and_a_japanese_one_takes_the_fallbacks():
    font = default_font()
    style = TextStyle(font, 16)
    assert layout_line("Score 120", style).height == font.metrics(16).box_height
    assert layout_line("スコア 120", style).height == _cjk().metrics(16).box_height
    mixed = layout_text("Score\nスコア", style)
    assert mixed.lines[0].height == font.metrics(16).box_height
    assert mixed.lines[1].height == _cjk().metrics(16).box_height


def test_one_text_at_two_sizes_takes_each_sizes_fallback_height():
    # A one-line layout keeps its runs' visual order and line metrics on the cached runs
    # (the same for every size of a text): a second size must not get the first's.
    font = default_font()
    styles = [TextStyle(font, 16), TextStyle(font, 30)]
    for style in styles + styles:
        line = layout_line("スコア: 01 時間", style).lines[0]
        assert line.height == _cjk().metrics(style.size).box_height
        assert [piece.font for piece in line.pieces] == [_cjk(), font, _cjk()]


def _texts_drawn(root: Container) -> list[tuple[str, tuple[float, float, float, float]]]:
    probe = ProbeRenderer(SIZE)
    probe.begin_frame(*SIZE)
    root.window_size = SIZE
    root.draw(probe)
    return [(item.text, item.rect) for item in probe.texts() if item.text.strip()]


def _placed(widget, position=(10, 10)):
    root = Container()
    widget.position = position
    root.pack(widget)
    return root


@pytest.mark.parametrize("make", [
    lambda: RichText(f"[b]見出し[/b]\n{JAPANESE}", width=200),
    lambda: TextArea(JAPANESE, size=(220, 200), wrap=True),
], ids=["rich_text", "text_area"])
def test_wrapped_japanese_widgets_draw_no_line_over_another(make):
    drawn = _texts_drawn(_placed(make()))
    assert len({rect[1] for _text, rect in drawn}) >= 3  # several lines
    for index, (text, rect) in enumerate(drawn):
        for other, other_rect in drawn[index + 1:]:
            common = intersect(rect, other_rect)
            assert common is None or common[3] < 0.5, f"{other!r} over {text!r}"


def _frame(gl_context, root: Container) -> np.ndarray:
    from guikit.gl import Framebuffer, Texture2D
    from guikit.render.gl import GLRenderer

    width, height = SIZE
    root.window_size = SIZE
    with Texture2D(width, height, "rgba8") as texture, Framebuffer(texture) as target, \
            GLRenderer() as renderer:
        target.clear((0.0, 0.0, 0.0, 1.0))
        renderer.begin_frame(width, height)
        root.draw(renderer)
        renderer.end_frame()
        return target.read()


def _ink_bands(frame: np.ndarray) -> list[tuple[int, int]]:
    """(first, last) rows of each run of rows holding drawn text, top to bottom."""
    rows = np.flatnonzero(frame[:, :, :3].max(axis=(1, 2)) > 40)
    bands: list[tuple[int, int]] = []
    for row in rows.tolist():
        if bands and row == bands[-1][1] + 1:
            bands[-1] = (bands[-1][0], row)
        else:
            bands.append((row, row))
    return bands


@pytest.mark.parametrize("make", [
    lambda: RichText(JAPANESE, width=200),
    lambda: Label("薄明かりの中\n光りながら漂う\n飛び込みましょう", size=16),
], ids=["rich_text", "label"])
def test_drawn_japanese_rows_stay_apart_and_in_their_line_boxes(gl_context, make):
    root = _placed(make())
    boxes = sorted({(rect[1], rect[1] + rect[3]) for _text, rect in _texts_drawn(root)})
    if len(boxes) == 1:  # a Label draws its lines as one text: its lines' boxes then
        top, bottom = boxes[0]
        pitch = (bottom - top) / 3
        boxes = [(top + pitch * row, top + pitch * (row + 1)) for row in range(3)]
    bands = _ink_bands(_frame(gl_context, root))
    assert len(bands) == len(boxes) >= 3  # one band of glyphs per line, apart
    for (first, last), (top, bottom) in zip(bands, boxes, strict=True):
        assert top <= first and last < bottom
