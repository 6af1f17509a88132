"""How a TextInput is drawn: where its text goes (scrolling, caret, selection) and the drawing.

Kept apart from `guikit.gui.text_input` (which holds the widget and its
events) so the widget module stays about behaviour. Everything here goes
through the renderer's primitives, so the GL and software renderers draw a
field alike.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from guikit.gui.kit.fade import state_look

if TYPE_CHECKING:
    from guikit.gui.text_input import TextInput, TextInputStyle
    from guikit.render.base import Renderer
    from guikit.text.font import Font
    from guikit.text.layout import TextBlock
    from guikit.theme import Color


LONG_TEXT = 2048
"""A shown text longer than this (in characters) is laid out only around the caret."""

WINDOW_CHARS = 512
"""How many characters on each side of the caret a long text lays out (far more than
the widest field shows; the window moves in steps of a quarter of it)."""


def text_window(length: int, caret: int) -> tuple[int, int]:
    """The [start, end) of a shown text of `length` characters that is laid out: all of it
    up to LONG_TEXT, else WINDOW_CHARS on either side of the caret (starts on a grid, so
    typing does not move the window with every key)."""
    if length <= LONG_TEXT:
        return 0, length
    step = WINDOW_CHARS // 4
    start = max(0, (caret - WINDOW_CHARS) // step * step)
    return start, min(length, start + 2 * WINDOW_CHARS + step)


def shown_block(field: TextInput, font: Font, size: int, shown: str, caret: int
                ) -> tuple[TextBlock, int]:
    """The laid-out window of the field's shown text, and where the window starts."""
    start, end = text_window(len(shown), caret)
    return font.block(shown[start:end], size, direction=field.paragraph_direction), start


class FieldGeometry:
    """Where a field's shown text goes for one font: scroll, caret and its layout.

    Making one also updates the field's scroll so the caret stays in view (and
    the text is never scrolled further than it needs). Only the window of the text
    around the caret is laid out (`text_window`): a megabyte costs what a line does.

    Attributes:
        shown: the text drawn (the committed text with the composition in it).
        comp_start: where the composition starts in `shown`.
        comp_length: the composition's length (0 when there is none).
        block: the laid-out window of `shown` (guikit.text.layout.TextBlock).
        window_start: where that window starts in `shown`.
        caret_offset: pixels from the window's left edge to the caret.
        text_left: window x of the laid-out window's left edge (scrolled).
        top: window y of the line box's top.
        line_height: the line box's height.
        baseline: pixels from `top` to the baseline.
    """

    def __init__(self, field: TextInput, style: TextInputStyle, font: Font, size: int,
                 x: float, y: float) -> None:
        model = field.model
        self.shown, self.comp_start, self.comp_length = model.display()
        composition = model.composition
        caret_index = model.caret if composition is None else self.comp_start + composition.start
        self.block, self.window_start = shown_block(field, font, size, self.shown, caret_index)
        metrics = font.metrics(size)
        self.line_height = metrics.box_height
        self.baseline = metrics.ascender
        width, height = field.size
        pad_x = style.padding[0]
        inner_w = max(1.0, width - 2 * pad_x - style.caret_width)
        stop = field.caret_stop_x(caret_index, self.window_start) if composition is None \
            else None
        caret = self.offset(caret_index) if stop is None else stop
        scroll = field.scroll
        if self.window_start != field._window_start:
            # The window moved: keep the caret where it was in the field.
            scroll = caret - field._caret_in_field
        if caret - scroll > inner_w:
            scroll = caret - inner_w
        if caret - scroll < 0:
            scroll = caret
        room = self.block.width - inner_w
        if self.block.direction == "rtl":  # a right-to-left text that fits sits on the right
            scroll = room if room <= 0 else max(0.0, min(scroll, room))
        else:
            scroll = max(0.0, min(scroll, max(0.0, room)))
        field._scroll = scroll
        field._window_start = self.window_start
        field._caret_in_field = caret - scroll
        self.caret_offset = caret
        self.text_left = x + pad_x - scroll
        # Centre the capital letters, not the line box (as buttons do).
        self.top = round(y + (height + metrics.cap_height) / 2.0 - metrics.ascender)

    def offset(self, index: int) -> float:
        """Pixels from the window's left edge to caret position `index` of `shown`."""
        return self.block.caret_x(index - self.window_start)

    def selection_rects(self, start: int, end: int) -> list[tuple[float, float]]:
        """(left, right) pixel spans (from the window's left edge) that start..end covers."""
        shift = self.window_start
        return [(rx, rx + rw) for rx, _ry, rw, _rh
                in self.block.selection_rects(start - shift, end - shift)]


def draw_field(field: TextInput, renderer: Renderer, style: TextInputStyle) -> FieldGeometry:
    """Draw `field` at its position: box, placeholder or text, selection, composition, caret.

    Returns the geometry it drew with (where the caret is, relative to the parent).
    """
    x, y = field.position
    width, height = field.size
    focused = field.has_focus
    enabled = field.enabled
    # A style transition cross-fades the box and blends the text's colour.
    skin = state_look(field, style, "focused" if focused else "normal", enabled).skin(
        style.skins)
    skin.draw(renderer, (x, y, width, height))
    font, size = field.font or style.font, field.text_size or style.text_size
    geometry = FieldGeometry(field, style, font, size, x, y)
    pad_x = style.padding[0]
    renderer.push_clip((x + pad_x, y, max(0.0, width - 2 * pad_x), height))
    left, top = round(geometry.text_left), round(geometry.top)
    shown = geometry.shown
    direction = field.paragraph_direction
    if not shown and field.placeholder:
        hint_x = x + pad_x
        if direction == "rtl":  # the hint starts where typing will: on the right
            hint_x = x + width - pad_x - font.measure(field.placeholder, size, "rtl")[0]
        renderer.text(field.placeholder, (round(hint_x), top), font=font, size=size,
                      color=style.placeholder if enabled else skin.text_color,
                      direction=direction)
    start, end = field.selection
    selecting = focused and start != end and geometry.comp_length == 0
    spans = geometry.selection_rects(start, end) if selecting else []
    for sx, ex in spans:
        renderer.fill_rect((left + sx, top, ex - sx, geometry.line_height), style.selection)
    window = geometry.block.text
    if window:
        renderer.text(window, (left, top), font=font, size=size, color=skin.text_color,
                      direction=direction)
        if spans and style.selection_text is not None:
            # The same glyphs again in the selection's text colour, clipped to it.
            for sx, ex in spans:
                renderer.push_clip((left + sx, top, ex - sx, geometry.line_height))
                renderer.text(window, (left, top), font=font, size=size,
                              color=style.selection_text, direction=direction)
                renderer.pop_clip()
    if geometry.comp_length:
        _draw_composition(field, renderer, style, geometry, (left, top), skin.text_color)
    if field.caret_visible:
        renderer.fill_rect((left + geometry.caret_offset, top, style.caret_width,
                            geometry.line_height), style.caret)
    renderer.pop_clip()
    return geometry


def _draw_composition(field: TextInput, renderer: Renderer, style: TextInputStyle,
                      geometry: FieldGeometry, origin: tuple[int, int], color: Color) -> None:
    """Underline the composition; the clause the input method marks gets a thicker line."""
    composition = field.composition
    if composition is None:
        return
    left, top = origin
    start = geometry.comp_start
    thin = style.composition_underline
    # At the foot of the line box: below the baseline's diacritics (the dot of "ệ").
    under_y = top + geometry.line_height - thin - 2
    x0, x1 = geometry.offset(start), geometry.offset(start + geometry.comp_length)
    renderer.fill_rect((left + x0, under_y, x1 - x0, thin), color)
    if composition.length:
        mark0 = geometry.offset(start + composition.start)
        mark1 = geometry.offset(start + composition.start + composition.length)
        renderer.fill_rect((left + mark0, under_y, mark1 - mark0, thin + 1), color)
