"""A line of text that is never selectable (the book's GUI::Label)."""

from __future__ import annotations

from typing import TYPE_CHECKING

from guikit.gui.component import Component

if TYPE_CHECKING:
    from guikit.render.base import Renderer
    from guikit.text.font import Font
    from guikit.theme import Color


class Label(Component):
    """Text drawn at its position; not selectable.

    Args:
        text: the text (one line; newlines start new lines).
        font: the font, or None for the theme's label font.
        size: the text size in pixels (16, as in the book). `size` as a property
            is the component's (width, height), measured from the text; the text
            size is `text_size`.
        color: the text colour, or None for the theme's label colour.
        position: (x, y) relative to the parent.
    """

    style_section = "label"

    def __init__(
        self,
        text: str = "",
        *,
        font: Font | None = None,
        size: int = 16,
        color: Color | None = None,
        position: tuple[float, float] = (0.0, 0.0),
    ) -> None:
        super().__init__(position=position)
        if size <= 0:
            raise ValueError(f"text size must be positive, got {size!r}")
        self._text = str(text)
        self._font = font
        self._text_size = int(size)
        self._color = color
        self._measured: tuple[float, float] | None = None

    @property
    def is_selectable(self) -> bool:
        """Always False."""
        return False

    @property
    def text(self) -> str:
        """The text; setting it redraws the label."""
        return self._text

    @text.setter
    def text(self, value: str) -> None:
        value = str(value)
        if value != self._text:
            self._text = value
            self._measured = None
            self.invalidate()

    @property
    def font(self) -> Font | None:
        """The font, or None for the theme's."""
        return self._font

    @font.setter
    def font(self, value: Font | None) -> None:
        if value is not self._font:
            self._font = value
            self._measured = None
            self.invalidate()

    @property
    def text_size(self) -> int:
        """Text size in pixels."""
        return self._text_size

    @text_size.setter
    def text_size(self, value: int) -> None:
        if value <= 0:
            raise ValueError(f"text size must be positive, got {value!r}")
        if int(value) != self._text_size:
            self._text_size = int(value)
            self._measured = None
            self.invalidate()

    @property
    def color(self) -> Color | None:
        """The text colour, or None for the theme's."""
        return self._color

    @color.setter
    def color(self, value: Color | None) -> None:
        if value != self._color:
            self._color = value
            self.invalidate()

    @property
    def size(self) -> tuple[float, float]:
        """(width, height) of the text, measured with the label's font (or the default font)."""
        if self._measured is None:
            from guikit.text.font import default_font

            font = self._font or default_font()
            self._measured = font.measure(self._text, self._text_size)
        return self._measured

    @size.setter
    def size(self, value: tuple[float, float]) -> None:
        raise AttributeError("a Label's size follows its text; set text or text_size instead")

    def draw(self, renderer: Renderer) -> None:
        """Draw the text with its top-left corner at `position`."""
        if not self._text:
            return
        style = renderer.theme.style_for(self)
        renderer.text(
            self._text,
            self._position,
            font=self._font or style.font,
            size=self._text_size,
            color=self._color or style.color,
        )

    def __repr__(self) -> str:
        return f"<Label {self._text!r}>"
