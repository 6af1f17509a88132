"""The vertical scroll bar that ScrollView and ListView share: style, geometry, dragging.

A scroll bar here is not a widget of its own: the scrolling widget owns the offset
and asks this module where the track and thumb are, which offset a dragged thumb
means, and draws it. Its looks are the theme's [scroll_bar] section.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

from guikit.theme import Color, Style, fields

if TYPE_CHECKING:
    from guikit.render.base import Rect, Renderer
    from guikit.theme import Theme


@dataclass(frozen=True, eq=False)
class ScrollBarStyle(Style):
    """How scroll bars look.

    Attributes:
        width: the bar's thickness in pixels.
        margin: pixels between the bar and the widget's edges.
        min_thumb: the shortest the thumb gets, however long the content.
        track: the track's colour, or None for no track.
        thumb: the thumb's colour.
        thumb_active: the thumb's colour while hovered, dragged or its widget focused.
        disabled_alpha: how much of its alpha a disabled widget's bar keeps.
    """

    section = "scroll_bar"

    width: int = fields.pixels(8, 2, 64)
    margin: int = fields.pixels(3, 0, 32)
    min_thumb: int = fields.pixels(24, 4, 512)
    track: Color | None = fields.color("@text_bright/0.07")
    thumb: Color = fields.color("@text/0.6")
    thumb_active: Color = fields.color("@accent")
    disabled_alpha: float = fields.number(0.35, 0.0, 1.0)


def bar_style(theme: Theme) -> ScrollBarStyle:
    """The theme's scroll bar style (the defaults when the file has no [scroll_bar])."""
    return theme.style(ScrollBarStyle)


def reserved_width(style: ScrollBarStyle) -> float:
    """Pixels a widget keeps free at its right edge for the bar."""
    return float(style.width + 2 * style.margin)


def track_rect(size: tuple[float, float], style: ScrollBarStyle) -> Rect:
    """The track in the widget's own coordinates: along the right edge."""
    width, height = size
    return (width - style.width - style.margin, float(style.margin), float(style.width),
            max(0.0, height - 2.0 * style.margin))


def thumb_rect(track: Rect, view: float, content: float, offset: float,
               style: ScrollBarStyle) -> Rect | None:
    """The thumb within `track` for a `view`-long window on `content`, or None when all fits."""
    if content <= view or track[3] <= 0:
        return None
    x, y, width, length = track
    thumb = min(length, max(float(style.min_thumb), length * view / content))
    travel = length - thumb
    fraction = min(1.0, max(0.0, offset / (content - view)))
    # Whole pixels: a long list's thumb stays put (and costs no repaint) until it moves one.
    return (x, round(y + travel * fraction), width, round(thumb))


def offset_for_thumb(thumb_top: float, track: Rect, thumb_length: float, view: float,
                     content: float) -> float:
    """The offset that puts the thumb's top at `thumb_top` (clamped to the content)."""
    travel = track[3] - thumb_length
    if travel <= 0 or content <= view:
        return 0.0
    fraction = min(1.0, max(0.0, (thumb_top - track[1]) / travel))
    return fraction * (content - view)


class ThumbDrag:
    """A drag of the thumb in progress: where on the thumb the pointer took hold."""

    __slots__ = ("grab",)

    def __init__(self) -> None:
        self.grab: float | None = None

    @property
    def active(self) -> bool:
        """Whether the thumb is being dragged."""
        return self.grab is not None

    def start(self, pointer_y: float, thumb: Rect) -> None:
        """Take hold of the thumb at `pointer_y` (the widget's own coordinates)."""
        self.grab = pointer_y - thumb[1]

    def offset(self, pointer_y: float, track: Rect, thumb: Rect, view: float,
               content: float) -> float:
        """The offset the pointer at `pointer_y` drags the content to."""
        grab = 0.0 if self.grab is None else self.grab
        return offset_for_thumb(pointer_y - grab, track, thumb[3], view, content)

    def stop(self) -> bool:
        """Let go; True when a drag was in progress."""
        was = self.grab is not None
        self.grab = None
        return was


def _faded(color: Color, alpha: float) -> Color:
    return (color[0], color[1], color[2], color[3] * alpha)


def draw_bar(renderer: Renderer, origin: tuple[float, float], size: tuple[float, float],
             view: float, content: float, offset: float, *, active: bool,
             enabled: bool) -> None:
    """Draw the track and thumb at `origin` (the widget's position), nothing when all fits."""
    style = bar_style(renderer.theme)
    track = track_rect(size, style)
    thumb = thumb_rect(track, view, content, offset, style)
    if thumb is None:
        return
    ox, oy = origin
    alpha = 1.0 if enabled else style.disabled_alpha
    if style.track is not None:
        renderer.fill_rect((ox + track[0], oy + track[1], track[2], track[3]),
                           _faded(style.track, alpha))
    color = style.thumb_active if active and enabled else style.thumb
    renderer.fill_rect((ox + thumb[0], oy + thumb[1], thumb[2], thumb[3]), _faded(color, alpha))


__all__ = ["ScrollBarStyle", "ThumbDrag", "bar_style", "draw_bar", "offset_for_thumb",
           "reserved_width", "thumb_rect", "track_rect"]
