"""A progress bar: a fraction from 0 to 1 shown as a filled track (not focusable)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from guikit.gui.component import Component
from guikit.gui.kit import draw_box, real
from guikit.gui.properties import Observable
from guikit.text.font import Font
from guikit.theme import Color, Style, fields
from guikit.theme.color import fade

if TYPE_CHECKING:
    from guikit.render.base import Renderer
    from guikit.theme import Theme


def _fraction(value: Any) -> float:
    return min(1.0, max(0.0, real(value, "value")))


@dataclass(frozen=True, eq=False)
class ProgressBarStyle(Style):
    """How progress bars look: a rounded track, the fill, an optional percentage.

    The percentage is drawn in `text` over the fill and in `text_track` over the rest,
    so it reads wherever the fill's edge crosses it.
    """

    section = "progress_bar"

    track: Color = fields.color("@field")
    border: Color | None = fields.color("@field_border")
    fill: Color = fields.color("@accent")
    fill_bottom: Color | None = fields.color(None)
    fill_disabled: Color = fields.color("@disabled")
    corner_radius: int = fields.pixels(7, 0, 64)
    border_width: int = fields.pixels(1, 0, 16)
    width: int = fields.pixels(240, 1, 4096)
    height: int = fields.pixels(16, 1, 512)
    font: Font = fields.font("default-bold")
    text_size: int = fields.text_size(13)
    text: Color = fields.color("@accent_text")
    text_track: Color = fields.color("@text")


class ProgressBar(Component[ProgressBarStyle]):
    """Shows `value` (0 to 1, clamped) as the filled part of a track.

    Args:
        value: the fraction done; values outside 0..1 are clamped.
        show_text: draw the percentage ("42 %") centred on the bar.
        size: (width, height); None: the theme's.
        enabled: a disabled bar is drawn greyed.
        tooltip: text the `TooltipLayer` shows over it.

    Raises:
        TypeError: when value is not a number.
        ValueError: when value is NaN.
    """

    family = "value"
    style_section = "progress_bar"
    value = Observable(0.0, convert=_fraction, doc="The fraction done, clamped to 0..1.")
    show_text = Observable(False, convert=bool, doc="Whether the percentage is drawn on it.")
    tooltip = Observable("", convert=str, redraw=False, doc="The tooltip text ('' for none).")
    # The values behind the Observables, which the widget reads directly.
    _value: float
    _show_text: bool
    _tooltip: str

    def __init__(self, value: float = 0.0, *, show_text: bool = False,
                 size: tuple[float, float] | None = None, enabled: bool = True,
                 tooltip: str = "", min_size: tuple[float, float] | None = None,
                 max_size: tuple[float, float] | None = None) -> None:
        super().__init__(size=size, enabled=enabled, min_size=min_size, max_size=max_size)
        self.value = value
        self.show_text = show_text
        self.tooltip = tooltip

    @classmethod
    def example(cls) -> ProgressBar:
        """A typical progress bar."""
        return cls(0.42, show_text=True)
    @property
    def is_selectable(self) -> bool:
        """Always False: a progress bar only shows."""
        return False

    @property
    def percent_text(self) -> str:
        """The percentage as drawn, e.g. "42 %"."""
        return f"{round(self._value * 100)} %"

    def measure(self, theme: Theme) -> tuple[float, float]:
        """The theme's width and height."""
        style = theme.style_for(self, ProgressBarStyle)
        return float(style.width), float(style.height)

    def draw(self, renderer: Renderer) -> None:
        """The track, the filled part (at least its rounded ends once started), the text."""
        style = renderer.theme.style_for(self, ProgressBarStyle)
        x, y = self._position
        width, height = self._size
        enabled = self._enabled
        radius = min(style.corner_radius, int(height // 2))
        track = style.track if enabled else fade(style.track, 0.6)
        draw_box(renderer, (x, y, width, height), track, border=style.border,
                 border_width=style.border_width, radius=radius)
        inset = style.border_width
        inner_w, inner_h = width - 2 * inset, height - 2 * inset
        filled = inner_w * self._value
        rtl = self.is_layout_rtl  # filled from the right end
        left = x + inset + (inner_w - filled if rtl else 0.0)
        if filled > 0:
            fill = style.fill if enabled else style.fill_disabled
            bottom = style.fill_bottom if enabled else None
            # Below the rounded ends' width the bar clips a full-round fill instead of
            # squashing it.
            least = min(inner_w, 2.0 * max(0, radius - inset))
            renderer.push_clip((left, y + inset, filled, inner_h))
            shown = max(filled, least)
            draw_box(renderer, (left + filled - shown if rtl else left, y + inset, shown,
                                inner_h), fill, fill_bottom=bottom, radius=max(0, radius - inset))
            renderer.pop_clip()
        if self._show_text:
            self._draw_text(renderer, style, left if rtl else left + filled, rtl)

    def _draw_text(self, renderer: Renderer, style: ProgressBarStyle, split: float,
                   rtl: bool = False) -> None:
        x, y = self._position
        width, height = self._size
        text = self.percent_text
        text_width, _ = renderer.measure(text, style.font, style.text_size)
        metrics = style.font.metrics(style.text_size)
        baseline = y + (height + metrics.cap_height) / 2.0
        where = (round(x + (width - text_width) / 2.0), round(baseline - metrics.ascender))
        filled, track = (style.text_track, style.text) if rtl else (style.text, style.text_track)
        for left, right, color in ((x, split, filled), (split, x + width, track)):
            if right <= left:
                continue
            renderer.push_clip((left, y, right - left, height))
            renderer.text(text, where, font=style.font, size=style.text_size,
                          color=color if self._enabled else fade(color, 0.5))
            renderer.pop_clip()

    def __repr__(self) -> str:
        return f"<ProgressBar {self.percent_text}>"


__all__ = ["ProgressBar", "ProgressBarStyle"]
