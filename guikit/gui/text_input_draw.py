"""How a TextInput is drawn: where its text goes (scrolling, caret, selection) and the drawing.

Kept apart from `guikit.gui.text_input` (which holds the widget and its
events) so the widget module stays about behaviour. Everything here goes
through the renderer's primitives, so the GL and software renderers draw a
field alike.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from guikit.gui.text_input import TextInput, TextInputStyle
    from guikit.render.base import Renderer
    from guikit.text.font import Font
    from guikit.theme import Color


class FieldGeometry:
    """Where a field's shown text goes for one font: scroll, caret and prefix offsets.

    Making one also updates the field's scroll so the caret stays in view (and
    the text is never scrolled further than it needs).

    Attributes:
        shown: the text drawn (the committed text with the composition in it).
        comp_start: where the composition starts in `shown`.
        comp_length: the composition's length (0 when there is none).
        caret_offset: pixels from the text's left edge to the caret.
        text_left: window x of the text's left edge (scrolled).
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
        self._widths = prefix_widths(font, size, self.shown)
        metrics = font.metrics(size)
        self.line_height = metrics.box_height
        self.baseline = metrics.ascender
        width, height = field.size
        pad_x = style.padding[0]
        inner_w = max(1.0, width - 2 * pad_x - style.caret_width)
        caret = self._widths[caret_index]
        scroll = field.scroll
        if caret - scroll > inner_w:
            scroll = caret - inner_w
        if caret - scroll < 0:
            scroll = caret
        scroll = max(0.0, min(scroll, max(0.0, self._widths[-1] - inner_w)))
        field._scroll = scroll
        self.caret_offset = caret
        self.text_left = x + pad_x - scroll
        # Centre the capital letters, not the line box (as buttons do).
        self.top = round(y + (height + metrics.cap_height) / 2.0 - metrics.ascender)

    def offset(self, index: int) -> float:
        """Pixels from the text's left edge to caret position `index` of `shown`."""
        return float(self._widths[max(0, min(index, len(self._widths) - 1))])


def prefix_widths(font: Font, size: int, text: str) -> list[int]:
    """The advance width of every prefix of `text` (index i: text[:i]), kerning included."""
    key = (font.uid, size, text)
    widths = _WIDTHS_CACHE.get(key)
    if widths is None:
        if len(_WIDTHS_CACHE) >= 64:  # a few fields' worth: the one being typed in changes
            _WIDTHS_CACHE.clear()
        widths = _WIDTHS_CACHE[key] = font.caret_offsets(text, size)
    return widths


_WIDTHS_CACHE: dict[tuple[int, int, str], list[int]] = {}


def draw_field(field: TextInput, renderer: Renderer, style: TextInputStyle) -> FieldGeometry:
    """Draw `field` at its position: box, placeholder or text, selection, composition, caret.

    Returns the geometry it drew with (where the caret is, relative to the parent).
    """
    x, y = field.position
    width, height = field.size
    focused = field.has_focus
    enabled = field.enabled
    skin = style.skins.for_state("focused" if focused else "normal", enabled=enabled)
    skin.draw(renderer, (x, y, width, height))
    font, size = field.font or style.font, field.text_size or style.text_size
    geometry = FieldGeometry(field, style, font, size, x, y)
    pad_x = style.padding[0]
    renderer.push_clip((x + pad_x, y, max(0.0, width - 2 * pad_x), height))
    left, top = round(geometry.text_left), round(geometry.top)
    shown = geometry.shown
    if not shown and field.placeholder:
        renderer.text(field.placeholder, (round(x + pad_x), top), font=font, size=size,
                      color=style.placeholder if enabled else skin.text_color)
    start, end = field.selection
    selecting = focused and start != end and geometry.comp_length == 0
    if selecting:
        sx, ex = geometry.offset(start), geometry.offset(end)
        renderer.fill_rect((left + sx, top, ex - sx, geometry.line_height), style.selection)
    if shown:
        renderer.text(shown, (left, top), font=font, size=size, color=skin.text_color)
        if selecting and style.selection_text is not None:
            # The same glyphs again in the selection's text colour, clipped to it.
            renderer.push_clip((left + sx, top, ex - sx, geometry.line_height))
            renderer.text(shown, (left, top), font=font, size=size, color=style.selection_text)
            renderer.pop_clip()
    if geometry.comp_length:
        _draw_composition(field, renderer, style, geometry, (left, top), skin.text_color)
    if focused:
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
