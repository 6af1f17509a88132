"""The "< High >" cycler of game menus: Left/Right (or the arrows) step through options."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from guikit.gui._glyphs import arrow
from guikit.gui.component import Component
from guikit.gui.kit import FittedObservable, fit_text_size, skin_state, state_look, whole
from guikit.gui.properties import Observable
from guikit.gui.weak import CallbackSlot
from guikit.i18n import live
from guikit.input.actions import UIAction
from guikit.input.events import (
    ControllerButtonPressed,
    KeyPressed,
    MouseButton,
    MouseButtonPressed,
    MouseButtonReleased,
)
from guikit.text.font import Font
from guikit.theme import Skins, Style, fields
from guikit.theme.color import fade

if TYPE_CHECKING:
    from collections.abc import Callable

    from guikit.i18n.message import Msg
    from guikit.input.events import Event
    from guikit.render.base import Renderer
    from guikit.theme import Theme


@dataclass(frozen=True, eq=False)
class SelectorStyle(Style):
    """How selectors look: a button-like box, the option centred, an arrow at each side.

    Skins ([selector.normal], [selector.selected], [selector.pressed], optional
    [selector.disabled]) fall back to the button's; arrows use the skin's text colour,
    faded at an end that does not wrap. An option wider than the room between the arrows
    (a box given less than it measured: a narrow page, a long language) is drawn smaller,
    down to `min_text_size`.
    """

    section = "selector"
    fallback = ("button",)

    font: Font = fields.font()
    text_size: int = fields.text_size()
    padding: tuple[int, int] = fields.padding((14, 10))
    arrow_size: int = fields.pixels(14, 4, 128)
    min_width: int = fields.pixels(200, 0, 4096)
    min_text_size: int = fields.text_size(10)
    """The smallest an option too wide for the box is drawn (scaled with the theme, and
    never below its smallest text): an option still too wide at it is cut at the arrows."""
    skins: Skins = fields.skins(("normal", "selected", "pressed"))
    transition: float = fields.number(0.0, 0.0, 5.0)
    """Seconds a change of state takes to fade in; 0 snaps (guikit.gui.kit.fade)."""


class Selector(Component[SelectorStyle]):
    """One of `options`, stepped through with Left/Right, the D-pad or the arrows.

    Args:
        options: the choices (any values; shown with `str`); at least one.
        index: the selected option's index.
        wrap: whether stepping past an end goes round to the other end.
        on_change: called with the selected option (`value`) after every change of
            `index` (held weakly when a bound method).
        size: (width, height); None: the widest option plus arrows and padding.
        enabled: a disabled selector is dimmed and ignores input.
        tooltip: text the `TooltipLayer` shows over it.

    Raises:
        ValueError: for an empty options list, or an index out of range (named).
        TypeError: when options is not a sequence (a str is not one) or index not an int.
    """

    family = "value"
    style_section = "selector"
    on_change = CallbackSlot()
    options: FittedObservable[tuple[Any, ...]] = FittedObservable(
        (), fit="_fit_options", layout=True, localized=True, notify="_options_changed",
        doc="The choices, a tuple; setting it keeps the selected value when the new list has "
            "it, else selects the first.")
    index: FittedObservable[int] = FittedObservable(
        0, fit="_fit_index", notify="_index_changed", doc="The selected option's index.")
    wrap = Observable(True, convert=bool, redraw=True,
                      doc="Whether stepping past an end goes round.")
    tooltip = Observable("", convert=str, redraw=False, localized=True,
                         doc="The tooltip text ('' for none; a guikit.i18n.Msg too).")
    # The values behind the Observables, which the widget reads directly.
    _options: tuple[Any, ...]
    _index: int
    _wrap: bool
    _tooltip: str

    def __init__(
        self,
        options: Sequence[Any],
        index: int = 0,
        *,
        wrap: bool = True,
        on_change: Callable[[Any], object] | None = None,
        size: tuple[float, float] | None = None,
        enabled: bool = True,
        tooltip: str | Msg = "",
        min_size: tuple[float, float] | None = None,
        max_size: tuple[float, float] | None = None,
    ) -> None:
        super().__init__(size=size, enabled=enabled, min_size=min_size, max_size=max_size)
        self.options = options
        self.index = index
        self.wrap = wrap
        self.tooltip = tooltip
        self.on_change = on_change
        self._armed: int = 0  # -1, +1: the arrow a left press went down on

    @classmethod
    def example(cls) -> Selector:
        """A typical selector."""
        return cls(["Low", "Medium", "High", "Ultra"], 2)
    @property
    def is_selectable(self) -> bool:
        """Always True."""
        return True

    @property
    def value(self) -> Any:
        """The selected option; setting it selects that option (ValueError if absent)."""
        return self._options[self._index]

    @value.setter
    def value(self, option: Any) -> None:
        try:
            self.index = self._options.index(option)
        except ValueError:
            raise ValueError(f"{option!r} is not one of the options {list(self._options)!r}") \
                from None

    # -- fitting --------------------------------------------------------------------------

    def _fit_options(self, options: Any) -> tuple[Any, ...]:
        if isinstance(options, str | bytes) or not isinstance(options, Sequence):
            raise TypeError(f"options must be a sequence (list or tuple), got {options!r}")
        values = tuple(options)
        if not values:
            raise ValueError("a Selector needs at least one option, got an empty list")
        # Remember the selected option: the new list keeps it selected when it has it.
        self._kept = self.value if "_index" in self.__dict__ else None
        # The same messages again (the language changed): the selection stays as it is.
        self._relocalized = "_index" in self.__dict__ and live.message_of(self, "options") == values
        return values

    def _options_changed(self, options: tuple[Any, ...]) -> None:
        if self._relocalized:
            return
        kept = self._kept
        index = options.index(kept) if kept in options else 0
        if index != self._index:
            self.index = index
        elif self.value != kept:
            self._index_changed(index)  # same index, another option under it

    def _fit_index(self, index: Any) -> int:
        number = whole(index, "index")
        count = len(self._options)
        if not 0 <= number < count:
            raise ValueError(f"index {index!r} is out of range for {count} options")
        return number

    def _index_changed(self, _index: int) -> None:
        callback = self.on_change
        if callback is not None:
            callback(self.value)

    # -- stepping -------------------------------------------------------------------------

    def can_step(self, direction: int) -> bool:
        """Whether stepping by `direction` (-1 or +1) changes anything."""
        if len(self._options) < 2:
            return False
        if self._wrap:
            return True
        target = self._index + direction
        return 0 <= target < len(self._options)

    def step(self, direction: int) -> bool:
        """Select the previous (-1) or next (+1) option, wrapping when `wrap`.

        Returns:
            Whether the selection changed.
        """
        if not self.can_step(direction):
            return False
        self.index = (self._index + direction) % len(self._options)
        return True

    # -- events ---------------------------------------------------------------------------

    def activate(self) -> None:
        """Accept (Return, Space, A) steps to the next option."""
        super().activate()
        if not self._is_active:
            return
        try:
            self.step(1)
        finally:
            self.deactivate()  # even when on_change raises

    def handle_event(self, event: Event) -> bool:
        """Left/Right step; a click on the left or right half steps back or on."""
        if not self._enabled:
            return False
        if isinstance(event, KeyPressed | ControllerButtonPressed):
            action = self.actions.action_for(event)
            if action in (UIAction.LEFT, UIAction.RIGHT):
                self.step(1 if action is UIAction.RIGHT else -1)
                return True  # at a stopping end too: Left/Right never leave the selector
            return False
        if not isinstance(event, MouseButtonPressed | MouseButtonReleased):
            return False
        if event.button != MouseButton.LEFT:
            return False
        inside = self.contains_point(event.x, event.y)
        side = self._side_at(event.x)
        if isinstance(event, MouseButtonPressed):
            self._set_armed(side if inside else 0)
            return inside
        armed = self._armed
        self._set_armed(0)
        if armed and inside and side == armed:
            self.step(armed)
        return bool(armed)

    def _side_at(self, x: float) -> int:
        left = self.absolute_position[0]
        return -1 if x < left + self._size[0] / 2.0 else 1

    def _set_armed(self, side: int) -> None:
        if side != self._armed:
            self._armed = side
            self.invalidate()

    # -- layout and drawing ---------------------------------------------------------------

    def measure(self, theme: Theme) -> tuple[float, float]:
        """The widest option between two arrows, plus the padding (at least `min_width`)."""
        style = theme.style_for(self, SelectorStyle)
        pad_x, pad_y = style.padding
        widest = max(style.font.measure(str(option), style.text_size)[0]
                     for option in self._options)
        width = widest + 2 * (style.arrow_size + pad_x) + 2 * pad_x
        height = max(style.font.metrics(style.text_size).box_height, style.arrow_size)
        return max(float(style.min_width), width), height + 2 * pad_y

    def draw(self, renderer: Renderer) -> None:
        """The box in its state's skin, the option centred, the two arrows."""
        style = renderer.theme.style_for(self, SelectorStyle)
        x, y = self._position
        width, height = self._size
        look = state_look(self, style, skin_state(self, pressed=bool(self._armed)),
                          self._enabled)  # eased by style.transition
        skin = look.skin(style.skins)
        skin.draw(renderer, (x, y, width, height))
        size = style.arrow_size
        pad_x = style.padding[0]
        top = round(y + (height - size) / 2.0)
        for state, enabled in look.passes(renderer):  # an arrow image per colour, faded
            shade = style.skins.for_state(state, enabled=enabled).text_color
            for direction, left in ((-1, x + pad_x), (1, x + width - pad_x - size)):
                color = shade if self.can_step(direction) else fade(shade, 0.3)
                renderer.image(arrow(size, color, "left" if direction < 0 else "right"),
                               (round(left), top, size, size))
        text = str(self.value)
        font = style.font
        room = width - 2 * (2 * pad_x + size)
        text_size, text_width = _fitted(renderer, text, style, room)
        metrics = font.metrics(text_size)
        baseline = y + (height + metrics.cap_height) / 2.0
        left = x + (width - text_width) / 2.0
        clipped = text_width > room
        if clipped:
            left = x + 2 * pad_x + size
            renderer.push_clip((left, y, max(0.0, room), height))
        renderer.text(text, (round(left), round(baseline - metrics.ascender)), font=font,
                      size=text_size, color=skin.text_color)
        if clipped:
            renderer.pop_clip()

    def __repr__(self) -> str:
        return f"<Selector {self.value!r} ({self._index + 1}/{len(self._options)})>"


def _fitted(renderer: Renderer, text: str, style: SelectorStyle,
            room: float) -> tuple[int, float]:
    """The text size `text` is drawn at within `room` pixels, and its width there: the
    style's, else the largest from there down to `min_text_size` that fits (the floor
    when none does; the caller cuts it)."""
    return fit_text_size(lambda shown, size: renderer.measure(shown, style.font, size)[0],
                         text, style.text_size, style.min_text_size, room)


__all__ = ["Selector", "SelectorStyle"]
