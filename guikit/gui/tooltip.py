"""Tooltips: a small bubble of text shown over a widget after a hover delay.

Any widget gets a tooltip from its `tooltip` text: the value widgets take a
``tooltip="..."`` argument, and any other component takes the attribute
(``button.tooltip = "Starts a new game"``). A `TooltipLayer` wraps the GUI's root
and shows them::

    gui = TooltipLayer(menu, delay=0.5, show_on_focus=True)
    gui.handle_event(event)      # instead of menu.handle_event: passes everything on
    gui.update(dt)               # the hover clock (Overlay.update and Driver.step call it)
    gui.draw(renderer)           # the menu, then the bubble above everything

The layer is the hook the core lacks: widgets have no clock, and a bubble must be
drawn after (above) every container, unclipped. It sees the pointer moves and the
focus as they pass through it, and draws the bubble directly after the root, kept
inside the window.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from guikit.gui.component import Component
from guikit.gui.kit import draw_box, real
from guikit.gui.properties import Observable
from guikit.input.events import (
    ControllerButtonPressed,
    KeyPressed,
    MouseButtonPressed,
    MouseMoved,
    MouseWheel,
)
from guikit.text.bidi import check_direction
from guikit.text.font import Font
from guikit.theme import Color, Style, fields

if TYPE_CHECKING:
    from guikit.gui.root import Ticker
    from guikit.input.events import Event
    from guikit.render.base import Renderer
    from guikit.theme import Theme

DEFAULT_DELAY = 0.5
"""Seconds the pointer rests on a widget before its tooltip shows."""


@dataclass(frozen=True, eq=False)
class TooltipStyle(Style):
    """How tooltips look: a small rounded bubble of text."""

    section = "tooltip"

    font: Font = fields.font()
    text_size: int = fields.text_size(15)
    padding: tuple[int, int] = fields.padding((10, 6))
    fill: Color = fields.color("@inverse")
    border: Color | None = fields.color("@inverse_border")
    text: Color = fields.color("@inverse_text")
    corner_radius: int = fields.pixels(6, 0, 64)
    border_width: int = fields.pixels(1, 0, 16)
    offset: int = fields.pixels(22, 0, 256)
    margin: int = fields.pixels(4, 0, 256)


class Tooltip(Component[TooltipStyle]):
    """The bubble: text on a rounded box (a `TooltipLayer` places and draws one).

    Args:
        text: what it says (newlines start new lines).
    """

    family = "text"
    style_section = "tooltip"
    text = Observable("", convert=str, layout=True, localized=True,
                      doc="What the bubble says (a str, or a guikit.i18n.Msg).")
    max_width = Observable(math.inf, convert=float, layout=True,
                           doc="The widest the bubble may be: longer text wraps at words.")
    direction = Observable("auto", convert=check_direction, layout=True,
                           doc='The base direction: "auto", "ltr" or "rtl".')
    # The values behind the Observables, which the widget reads directly.
    _text: str
    _max_width: float
    _direction: str

    def __init__(self, text: str = "", *, min_size: tuple[float, float] | None = None,
                 max_size: tuple[float, float] | None = None) -> None:
        super().__init__(min_size=min_size, max_size=max_size)
        self.text = text
        self.max_width = math.inf
        self.direction = "auto"

    @classmethod
    def example(cls) -> Tooltip:
        """A typical bubble."""
        return cls("Starts a new game")
    def shown_text(self, style: TooltipStyle) -> str:
        """The text as drawn: wrapped at words (guikit.text.layout's line breaking) to fit
        `max_width` less the padding."""
        room = self._max_width - 2 * style.padding[0]
        if not math.isfinite(room):
            return self._text
        block = style.font.block(self._text, style.text_size, width=max(1.0, room),
                                 direction=self._direction)
        return "\n".join(block.text[line.start:line.end].rstrip() for line in block.lines)

    @property
    def is_selectable(self) -> bool:
        """Always False."""
        return False

    def measure(self, theme: Theme) -> tuple[float, float]:
        """The text's size plus the padding."""
        style = theme.style_for(self, TooltipStyle)
        width, height = style.font.measure(self.shown_text(style), style.text_size,
                                           self._direction)
        pad_x, pad_y = style.padding
        return float(width) + 2 * pad_x, float(height) + 2 * pad_y

    def draw(self, renderer: Renderer) -> None:
        """The box and the text, at `position` with the measured size."""
        style = renderer.theme.style_for(self, TooltipStyle)
        x, y = self._position
        width, height = self.measure(renderer.theme)
        draw_box(renderer, (x, y, width, height), style.fill, border=style.border,
                 border_width=style.border_width, radius=style.corner_radius)
        pad_x, pad_y = style.padding
        renderer.text(self.shown_text(style), (round(x + pad_x), round(y + pad_y)),
                      font=style.font, size=style.text_size, color=style.text,
                      direction=self._direction)


def tooltip_of(widget: Component | None) -> tuple[Component, str] | None:
    """The nearest widget from `widget` up its parents with tooltip text, and the text."""
    node = widget
    while node is not None:
        text = getattr(node, "tooltip", "")
        if isinstance(text, str) and text:
            return node, text
        node = node.parent
    return None


def widget_at(root: Component, x: float, y: float) -> Component | None:
    """The deepest visible component under window pixel (x, y) (disabled ones too)."""
    if not root.visible or (not root.contains_point(x, y) and not _has_children(root)):
        return None
    for child in reversed(list(getattr(root, "children", ()))):
        if not child.visible:
            continue
        found = widget_at(child, x, y) if _has_children(child) else (
            child if child.contains_point(x, y) else None)
        if found is not None:
            return found
    return root if root.contains_point(x, y) else None


def _has_children(component: Component) -> bool:
    return bool(getattr(component, "children", ()))


def bubble_position(size: tuple[float, float], anchor: tuple[float, float, float, float],
                    window: tuple[float, float], *, gap: float, margin: float
                    ) -> tuple[float, float]:
    """Where a bubble of `size` goes: below `anchor` (x, y, w, h), else above; in the window.

    Args:
        size: the bubble's (width, height).
        anchor: the rectangle it belongs to (the pointer is a 0x0 one).
        window: the window's (width, height).
        gap: pixels between the anchor's bottom (or top) and the bubble.
        margin: pixels kept free along the window's edges.
    """
    width, height = size
    ax, ay, _width, ah = anchor
    win_w, win_h = window
    y = ay + ah + gap
    if y + height > win_h - margin:
        y = ay - gap - height  # no room below: above it
    x = min(max(margin, ax), win_w - margin - width)
    y = min(max(margin, y), win_h - margin - height)
    return round(max(0.0, x)), round(max(0.0, y))


class TooltipLayer:
    """Wraps a GUI root: passes its events on and shows the tooltip of what is hovered.

    A widget's tooltip shows once the pointer has rested on it for `delay` seconds
    (counted by `update(dt)`), and with `show_on_focus` also when keyboard or gamepad
    navigation focuses it. A click, a key press or the wheel hides it until the
    pointer moves onto another widget. The bubble sits below the pointer (or the
    focused widget), above it when there is no room, and always inside the window.

    Args:
        root: the GUI root (a Container, or anything with handle_event and draw).
        delay: seconds of hovering before a tooltip shows.
        show_on_focus: also show the focused widget's tooltip after a focus move made
            with the keyboard or gamepad.

    Raises:
        TypeError: when root cannot handle events and draw, or delay is not a number.
        ValueError: when delay is negative.
    """

    def __init__(self, root: Any, *, delay: float = DEFAULT_DELAY,
                 show_on_focus: bool = False) -> None:
        if not callable(getattr(root, "handle_event", None)) or not callable(
                getattr(root, "draw", None)):
            raise TypeError(f"a TooltipLayer wraps a GUI root with handle_event and draw, "
                            f"got {root!r}")
        delay = real(delay, "delay")
        if delay < 0:
            raise ValueError(f"delay must not be negative, got {delay!r}")
        self.root = root
        self.delay = delay
        self.show_on_focus = bool(show_on_focus)
        self.bubble = Tooltip()
        self._target: Component | None = None
        self._from_focus = False
        self._waited = 0.0
        self._shown = False
        self._pointer: tuple[float, float] | None = None
        self._dismissed: Component | None = None
        self._focused: Component | None = getattr(root, "focused", None)
        # The hover clock runs on the tree's time (`Root.update`), so whoever advances
        # the GUI root's time (an overlay, a Driver, a State) runs it too.
        tree = root.root if isinstance(root, Component) else None
        self._ticker: Ticker | None = None if tree is None else tree.add_ticker(self._tick)

    # -- what is shown --------------------------------------------------------------------

    @property
    def target(self) -> Component | None:
        """The widget whose tooltip is waiting or shown, or None."""
        return self._target

    @property
    def text(self) -> str | None:
        """The tooltip text on screen now, or None when none is shown."""
        target = self._target
        if not self._shown or target is None or not target.visible:
            return None
        if isinstance(self.root, Component) and target.top is not self.root.top \
                and target.top is not self._input_root():
            return None  # removed from the GUI since it was hovered
        found = tooltip_of(target)
        return None if found is None else found[1]

    def show(self, widget: Component | None = None) -> bool:
        """Show a tooltip now, without the delay: `widget`'s, or the focused widget's.

        Returns:
            False when that widget (or its parents) has no tooltip text.
        """
        widget = widget if widget is not None else getattr(self._input_root(), "focused", None)
        found = tooltip_of(widget)
        if found is None:
            return False
        self._target, self._from_focus = found[0], True  # placed at the widget
        self._shown = True
        return True

    def hide(self) -> None:
        """Hide the tooltip (the pointer must move onto another widget to bring one back)."""
        self._dismissed = self._target
        self._target = None
        self._shown = False
        self._waited = 0.0

    # -- events and time ------------------------------------------------------------------

    def handle_event(self, event: Event) -> bool:
        """Pass the event to the root, then follow the pointer and the focus."""
        consumed = bool(self.root.handle_event(event))
        if isinstance(event, MouseMoved):
            self._pointer = (event.x, event.y)
            self._hover(widget_at(self._input_root(), event.x, event.y))
        elif isinstance(event, MouseButtonPressed | MouseWheel):
            self.hide()
        elif isinstance(event, KeyPressed | ControllerButtonPressed):
            self._after_input()
        return consumed

    def _hover(self, widget: Component | None) -> None:
        found = tooltip_of(widget)
        target = None if found is None else found[0]
        if target is self._dismissed and target is not None:
            return  # hidden by a click: stays hidden while the pointer stays on it
        self._dismissed = None
        if target is not self._target or self._from_focus:
            self._target, self._from_focus = target, False
            self._waited = 0.0
            self._shown = False

    def _input_root(self) -> Any:
        # Under a modal popup (a Dialog, an open Dropdown list) only it is hovered and
        # focused: the widgets it covers show no tooltips (guikit.gui.popup).
        tree = self.root.root if isinstance(self.root, Component) else None
        top = tree.popups.top if tree is not None and tree.has_popups else None
        return top.content if top is not None and top.modal else self.root

    def _after_input(self) -> None:
        focused = getattr(self._input_root(), "focused", None)
        moved = focused is not self._focused
        self._focused = focused
        if moved and self.show_on_focus:
            found = tooltip_of(focused)
            self._target = None if found is None else found[0]
            self._from_focus = True
            self._waited = 0.0
            self._shown = False
        elif not self._from_focus or moved:
            self.hide()

    def update(self, dt: float) -> None:
        """Advance the root's time by `dt` seconds, and so the hover clock.

        For a GUI root with a `guikit.gui.Root` the clock is one of its tickers (so
        `root.update(dt)` alone runs it too); for any other root it runs here.
        """
        update = getattr(self.root, "update", None)
        if callable(update):
            update(dt)
        if self._ticker is None or not self._ticker.active:
            self._tick(dt)

    def _tick(self, dt: float) -> None:
        if self._target is not None and not self._shown:
            self._waited += dt
            if self._waited >= self.delay:
                self._shown = True

    # -- drawing --------------------------------------------------------------------------

    def bubble_rect(self, theme: Theme, window: tuple[float, float]
                    ) -> tuple[float, float, float, float] | None:
        """Where the bubble is drawn in a window of that size, or None when hidden."""
        text = self.text
        if text is None or self._target is None:
            return None
        self.bubble.text = text
        style = theme.style_for(self.bubble, TooltipStyle)
        # Never wider than the window: a long tip on a small screen wraps instead.
        self.bubble.max_width = max(1.0, window[0] - 2 * style.margin)
        size = self.bubble.measure(theme)
        if self._from_focus or self._pointer is None:
            anchor = (*self._target.absolute_position, *self._target.size)
            gap = 6.0
        else:
            anchor = (*self._pointer, 0.0, 0.0)
            gap = float(style.offset)
        x, y = bubble_position(size, anchor, window, gap=gap, margin=float(style.margin))
        return x, y, size[0], size[1]

    def draw(self, renderer: Renderer) -> None:
        """Draw the root, then the bubble (if one is shown) above it."""
        self.root.draw(renderer)
        rect = self.bubble_rect(renderer.theme, renderer.size)
        if rect is None:
            return
        self.bubble.position = rect[:2]
        self.bubble.draw(renderer)


__all__ = ["DEFAULT_DELAY", "Tooltip", "TooltipLayer", "TooltipStyle", "bubble_position",
           "tooltip_of", "widget_at"]
