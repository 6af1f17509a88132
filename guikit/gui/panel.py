"""Panel: a VBox with a themed background, padding and an optional title.

Written the way any new widget is: this one module, plus one line in
`guikit.gui.EXPORTS`. Its looks come from a `PanelStyle`, the theme's [panel]
section; a theme without one gets the defaults declared here.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from guikit.gui.layout import Insets, VBox
from guikit.gui.properties import Observable
from guikit.text.font import Font
from guikit.theme import Color, Style, fields

if TYPE_CHECKING:
    from guikit.i18n import Msg
    from guikit.render.base import Renderer
    from guikit.theme import Theme


@dataclass(frozen=True, eq=False)
class PanelStyle(Style):
    """How panels look: the theme's [panel] section (every key optional).

    Attributes:
        background: fill colour (straight alpha).
        border: border colour, or none.
        border_width: border thickness in pixels (0: none).
        padding: [x, y] between the edge and the content, unless the panel has its own.
        title_font: the title's font (the theme's bold default unless named).
        title_size: title text size in pixels.
        title_color: title colour.
        title_gap: pixels between the title and the first child.
    """

    section = "panel"

    background: Color = fields.color("@panel")
    border: Color | None = fields.color("@text_bright/0.1")
    border_width: int = fields.pixels(1, 0, 64)
    padding: tuple[int, int] = fields.padding((20, 16))
    title_font: Font = fields.font("default-bold")
    title_size: int = fields.text_size(24)
    title_color: Color = fields.color("@text_bright")
    title_gap: int = fields.pixels(12, 0, 256)


def panel_style(theme: Theme) -> PanelStyle:
    """The theme's panel style (its [panel] section, defaults for what it leaves out)."""
    return theme.style(PanelStyle)


class Panel(VBox):
    """A vertical box drawn on a themed background, with an optional title on top.

    Args:
        title: text drawn at the top ("" for none).
        padding: the inside margin; None takes the style's.
        style: a PanelStyle replacing the theme's for this panel.
        **options: as for VBox (spacing, align, justify, size, anchor, ...).
    """

    family = "layout"
    style_section = "panel"
    title = Observable("", convert=str, layout=True, localized=True,
                       doc="The title ('' for none; a str, or a guikit.i18n.Msg).")
    panel_style: Observable[PanelStyle | None] = Observable(
        None, identity=True, layout=True, doc="A PanelStyle replacing the theme's, or None.")
    # The values behind the Observables, which the widget reads directly.
    _title: str
    _panel_style: PanelStyle | None


    def style(self, theme: Theme) -> PanelStyle:
        """This panel's style in `theme` (its `style_section`)."""
        return theme.style_for(self, PanelStyle)

    def __init__(self, title: str | Msg = "", *, padding: float | tuple[float, ...] | None = None,
                 style: PanelStyle | None = None, **options: Any) -> None:
        self._own_padding = padding is not None
        super().__init__(padding=0.0 if padding is None else padding, **options)
        self.title = title
        self.panel_style = style

    @classmethod
    def example(cls) -> Panel:
        """A typical panel: a title over two labels."""
        from guikit.gui.label import Label

        panel = cls("Options", spacing=8)
        panel.pack(Label("Music"))
        panel.pack(Label("Effects"))
        return panel
    def _property_changed(self, name: str, value: Any) -> None:
        if name in ("title", "panel_style", "padding"):
            self.invalidate_background()
        super()._property_changed(name, value)

    def _style_in(self, theme: Theme) -> PanelStyle:
        return self._panel_style or panel_style(theme)

    def _title_font(self, theme: Theme, style: PanelStyle) -> Font:
        return style.title_font

    def content_insets(self, theme: Theme) -> Insets:
        """The padding (own or the style's), plus the title's line and gap on top."""
        style = self._style_in(theme)
        if self._own_padding:
            left, top, right, bottom = self._padding
        else:
            (left, top), (right, bottom) = style.padding, style.padding
        if self._title:
            font = self._title_font(theme, style)
            top += font.metrics(style.title_size).box_height + style.title_gap
        return left, top, right, bottom

    def measure(self, theme: Theme) -> tuple[float, float]:
        """The column's size, at least as wide as the title plus the padding."""
        width, height = super().measure(theme)
        if self._title:
            style = self._style_in(theme)
            left, _, right, _ = self.content_insets(theme)
            title_width, _ = self._title_font(theme, style).measure(self._title, style.title_size)
            width = max(width, title_width + left + right)
        return width, height

    def draw_background(self, renderer: Renderer) -> None:
        """The fill, the border and the title, in the panel's own coordinates."""
        style = self._style_in(renderer.theme)
        width, height = self._size
        renderer.fill_rect((0.0, 0.0, width, height), style.background)
        if style.border is not None and style.border_width > 0:
            renderer.border_rect((0.0, 0.0, width, height), style.border, style.border_width)
        if self._title:
            left = style.padding[0] if not self._own_padding else self._padding[0]
            top = style.padding[1] if not self._own_padding else self._padding[1]
            renderer.text(self._title, (left, top), font=self._title_font(renderer.theme, style),
                          size=style.title_size, color=style.title_color)

    def __repr__(self) -> str:
        return f"<Panel {self._title!r} with {len(self._children)} children>"


__all__ = ["Panel", "PanelStyle", "panel_style"]
