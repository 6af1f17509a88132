"""A line of text that is never selectable (the book's GUI::Label)."""

from __future__ import annotations

from typing import TYPE_CHECKING

from guikit.gui.component import Component
from guikit.gui.kit import checked_text_size
from guikit.gui.properties import Observable
from guikit.text.bidi import check_direction
from guikit.theme import LabelStyle

if TYPE_CHECKING:
    from guikit.i18n.message import Msg
    from guikit.render.base import Renderer
    from guikit.text.font import Font
    from guikit.theme import Color, Theme




class Label(Component[LabelStyle]):
    """Text drawn at its position; not selectable.

    Args:
        text: the text (one line; newlines start new lines).
        font: the font, or None for the theme's label font.
        size: the text size in pixels (16, as in the book). `size` as a property
            is the component's (width, height), measured from the text; the text
            size is `text_size`.
        color: the text colour, or None for the theme's label colour.
        position: (x, y) relative to the parent.
        direction: the text's base direction for the bidirectional algorithm: "auto"
            (from its first strong character), "ltr" or "rtl".
    """

    family = "text"
    style_section = "label"
    text = Observable("", convert=str, layout=True, localized=True,
                      doc="The text (a str, or a guikit.i18n.Msg shown in the current language).")
    font: Observable[Font | None] = Observable(
        None, identity=True, layout=True, doc="The font, or None for the theme's.")
    text_size = Observable(16, convert=checked_text_size, layout=True,
                           doc="Text size in pixels, 1 to 1024 (ValueError otherwise).")
    color: Observable[Color | None] = Observable(
        None, doc="The text colour, or None for the theme's.")
    direction = Observable("auto", convert=check_direction, layout=True,
                           doc='The base direction: "auto", "ltr" or "rtl".')
    _drawn_style: tuple[Theme, str, LabelStyle] | None = None
    # The values behind the Observables, which the widget reads directly.
    _text: str
    _font: Font | None
    _text_size: int
    _color: Color | None
    _direction: str

    def __init__(
        self,
        text: str | Msg = "",
        *,
        font: Font | None = None,
        size: int = 16,
        color: Color | None = None,
        position: tuple[float, float] = (0.0, 0.0),
        direction: str = "auto",
        min_size: tuple[float, float] | None = None,
        max_size: tuple[float, float] | None = None,
    ) -> None:
        super().__init__(position=position, min_size=min_size, max_size=max_size)
        self.direction = direction
        self.text_size = size
        self.text = text
        self.font = font
        self.color = color

    @classmethod
    def example(cls) -> Label:
        """A typical label."""
        return cls("Main Menu", size=24)
    @property
    def is_selectable(self) -> bool:
        """Always False."""
        return False

    def measure(self, theme: Theme) -> tuple[float, float]:
        """The text's advance width and line boxes' height in the label's font."""
        font = self._font or self.style(theme).font
        width, height = font.measure(self._text, self._text_size, self._direction)
        return float(width), float(height)

    @property
    def size(self) -> tuple[float, float]:
        """(width, height) of the text, measured with the label's font (or the theme's)."""
        return self.preferred_size

    @size.setter
    def size(self, value: tuple[float, float]) -> None:
        raise AttributeError("a Label's size follows its text; set text or text_size instead")

    def _apply_rect(self, x: float, y: float, width: float, height: float) -> None:
        # A label keeps its measured size; layout only places it.
        super()._apply_rect(x, y, *self.preferred_size)

    def draw(self, renderer: Renderer) -> None:
        """Draw the text with its top-left corner at `position`."""
        if not self._text:
            return
        # The style of the theme drawn with, kept for the next draw (a theme's styles
        # never change once read): a changing label is drawn every frame.
        theme = renderer.theme
        drawn = self._drawn_style
        if drawn is None or drawn[0] is not theme or drawn[1] != self.style_section:
            drawn = self._drawn_style = (theme, self.style_section, theme.style_for(self))
        style = drawn[2]
        renderer.text(
            self._text,
            self._position,
            font=self._font or style.font,
            size=self._text_size,
            color=self._color or style.color,
            direction=self._direction,
        )

    def __repr__(self) -> str:
        return f"<Label {self._text!r}>"
