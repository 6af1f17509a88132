"""How a TextArea is drawn: the box, the lines in view, selection, composition, caret, bar.

Kept apart from `guikit.gui.text_area` (the widget and its keys) so that module
stays about behaviour. Only the lines overlapping the view are visited, each
drawn piece by piece (`guikit.gui.text_pieces`), so both renderers draw an area
alike and a 100,000-line text costs what a screenful does.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from guikit.gui.kit.choices import split_lines
from guikit.gui.kit.fade import state_look
from guikit.gui.scrollbar import draw_bar
from guikit.gui.text_pieces import draw_line

if TYPE_CHECKING:
    from guikit.gui.text_area import TextArea, TextAreaStyle
    from guikit.gui.text_area_view import Visible
    from guikit.render.base import Rect, Renderer
    from guikit.text.layout import TextBlock
    from guikit.theme import Color


def _draw_placeholder(area: TextArea, renderer: Renderer, style: TextAreaStyle,
                      where: tuple[float, float, float], text_color: Color) -> None:
    """The placeholder, wrapped at words to the inner width (a narrow window, a large
    text size: on one line it ran past the box's clip), one line a row."""
    left, top, inner_w = where
    font, size = area._font_and_size(renderer.theme)
    metrics = font.metrics(size)
    row = float(max(metrics.line_height, metrics.box_height))
    lines = split_lines(area.placeholder, inner_w,
                        lambda text: renderer.measure(text, font, size)[0])
    for index, line in enumerate(lines):
        renderer.text(line, (round(left), round(top + index * row)), font=font, size=size,
                      color=style.placeholder if area.enabled else text_color,
                      direction=area.direction)


def draw_area(area: TextArea, renderer: Renderer, style: TextAreaStyle) -> None:
    """Draw `area` at its position (its view laid out already)."""
    x, y = area.position
    width, height = area.size
    focused = area.has_focus
    # A style transition cross-fades the box and blends the text's colour.
    skin = state_look(area, style, "focused" if focused else "normal", area.enabled).skin(
        style.skins)
    skin.draw(renderer, (x, y, width, height))
    ax, ay = area.absolute_position
    left, top, inner_w, inner_h = area._inner()
    # Drawn relative to the parent, like every widget: the inner rectangle moves with it.
    left, top = left - ax + x, top - ay + y
    view = area.view
    shown = view.visible(inner_h)
    model = area.model
    text_color = skin.text_color
    clip = (left, top, inner_w + style.caret_width, inner_h)
    renderer.push_clip(clip)
    if model.store.length == 0 and model.composition is None and area.placeholder:
        _draw_placeholder(area, renderer, style, (left, top, inner_w), text_color)
    origin_x = left - view.scroll_x
    if focused and model.has_selection and model.composition is None:
        _draw_selection(renderer, area, shown, (origin_x, top), style.selection)
    renderer.pop_clip()
    _draw_text(renderer, area, shown, (origin_x, top), clip, text_color)
    renderer.push_clip(clip)
    if model.composition is not None:
        _draw_composition(renderer, area, shown, (origin_x, top), style, text_color)
    if area.caret_visible:
        _draw_caret(renderer, area, shown, (origin_x, top), style)
    renderer.pop_clip()
    if area._needs_bar():
        start, _ = view.scroll_fraction()
        lines = max(1.0, len(shown) - 1.0)
        draw_bar(renderer, (x, y), (width, height), lines, max(float(model.line_count), lines),
                 start, active=area._thumb.active, enabled=area.enabled)


def _draw_text(renderer: Renderer, area: TextArea, shown: list[Visible],
               origin: tuple[float, float], clip: Rect, color: Color) -> None:
    """The lines' text: the caret's line drawn, the lines above and below it replayed from
    what was recorded for them when nothing about them changed (typing redraws one line)."""
    caret_line = area.model.caret_position[0]
    groups = ([v for v in shown if v[0] < caret_line], [v for v in shown if v[0] > caret_line])
    for number, group in enumerate(groups):
        key = (renderer.cache_key, origin, clip, color,
               tuple((id(block), line_top) for _line, line_top, block in group))
        cached = area._row_drawings[number]
        if cached is None or cached[0] != key:
            renderer.begin_recording()
            try:
                _draw_rows(renderer, group, origin, clip, color, area.view.scroll_x)
            finally:
                cached = (key, renderer.end_recording())
            area._row_drawings[number] = cached
        renderer.replay(cached[1])
    _draw_rows(renderer, [v for v in shown if v[0] == caret_line], origin, clip, color,
               area.view.scroll_x)


def _draw_rows(renderer: Renderer, shown: list[Visible], origin: tuple[float, float],
               clip: Rect, color: Color, scroll_x: float) -> None:
    """Rows wholly inside the view unclipped (clipping cuts each glyph's quad on the CPU);
    only those at the view's edges, or a long unwrapped one, are clipped."""
    ox, oy = origin
    width, height = clip[2], clip[3]
    for _line, line_top, block in shown:
        for row in block.lines:
            row_top = line_top + row.y
            if row_top + row.height <= 0 or row_top >= height:
                continue
            inside = row_top >= 0 and row_top + row.height <= height and \
                scroll_x <= row.x and row.x + row.width - scroll_x <= width
            if not inside:
                renderer.push_clip(clip)
            draw_line(renderer, block, row, (ox, oy + line_top), color)
            if not inside:
                renderer.pop_clip()


def _draw_selection(renderer: Renderer, area: TextArea, shown: list[Visible],
                    origin: tuple[float, float], color: Color) -> None:
    (first_line, first_col), (last_line, last_col) = area.model.ordered()
    ox, oy = origin
    for line, line_top, block in shown:
        if line < first_line or line > last_line:
            continue
        start = first_col if line == first_line else 0
        end = last_col if line == last_line else len(block.text)
        for rx, ry, rw, rh in block.selection_rects(start, end):
            renderer.fill_rect((ox + rx, oy + line_top + ry, rw, rh), color)
        if line < last_line:
            # The line break is selected too: a space's width at the line's end shows it.
            x, y, h = block.caret_rect(len(block.text))
            mark = max(4.0, block.styles[0].size * 0.3)
            renderer.fill_rect((ox + x, oy + line_top + y, mark, h), color)


def _caret_line(area: TextArea, shown: list[Visible]) -> tuple[float, TextBlock] | None:
    line = area.model.caret_position[0]
    for number, line_top, block in shown:
        if number == line:
            return line_top, block
    return None


def _draw_caret(renderer: Renderer, area: TextArea, shown: list[Visible],
                origin: tuple[float, float], style: TextAreaStyle) -> None:
    found = _caret_line(area, shown)
    if found is None:
        return
    line_top, block = found
    column = area.model.caret_position[1]
    composition = area.model.composition
    if composition is not None:
        column += composition.start
    x, y, height = block.caret_rect(column)
    ox, oy = origin
    renderer.fill_rect((ox + x, oy + line_top + y, style.caret_width, height), style.caret)


def _draw_composition(renderer: Renderer, area: TextArea, shown: list[Visible],
                      origin: tuple[float, float], style: TextAreaStyle,
                      color: Color) -> None:
    """Underline the composition; the clause the input method marks gets a thicker line."""
    composition = area.model.composition
    found = _caret_line(area, shown)
    if composition is None or found is None:
        return
    line_top, block = found
    start = area.model.caret_position[1]
    ox, oy = origin
    thin = style.composition_underline
    for marked, (low, high) in ((False, (start, start + len(composition.text))),
                                (True, (start + composition.start,
                                        start + composition.start + composition.length))):
        if high <= low:
            continue
        for rx, ry, rw, rh in block.selection_rects(low, high):
            under = oy + line_top + ry + rh - thin - 2
            renderer.fill_rect((ox + rx, under, rw, thin + (1 if marked else 0)), color)


__all__ = ["draw_area"]
