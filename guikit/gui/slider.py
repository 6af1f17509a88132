"""A horizontal slider: a value between two ends, optionally on a step grid.

Keyboard and gamepad: Left/Right (D-pad, the stick) move one step, held keys repeat
(repeats arrive as presses), Shift+Left/Right, Page Up/Down or the shoulder buttons
move a big step, Home/End go to the ends; Up/Down are left to focus navigation.
Mouse: a press on the track jumps there, dragging the thumb follows the pointer
(the root captures it until the release), the wheel steps.
"""

from __future__ import annotations

import math
import sys
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from guikit.errors import shown
from guikit.gui.component import Component
from guikit.gui.kit import FittedObservable, draw_box, real, skin_state, state_look
from guikit.gui.properties import Observable
from guikit.gui.weak import CallbackSlot
from guikit.input.actions import UIAction
from guikit.input.events import (
    ControllerButtonPressed,
    KeyMod,
    KeyPressed,
    MouseButton,
    MouseButtonPressed,
    MouseButtonReleased,
    MouseMoved,
    MouseWheel,
)
from guikit.theme import Color, Skins, Style, fields
from guikit.theme.color import fade

if TYPE_CHECKING:
    from collections.abc import Callable

    from guikit.i18n.message import Msg
    from guikit.input.events import Event
    from guikit.render.base import Renderer
    from guikit.theme import Theme

SMALL_STEPS = 20
"""With step 0, one key press moves 1/20 of the range."""
BIG_STEPS = 10
"""A big step (Shift, Page Up/Down, a shoulder button) moves about 1/10 of the range."""
FINEST_GRID = 1e12
"""A step that cuts the range into more points than this is finer than floats resolve:
the value is then continuous (no snapping, which would overflow for a step like 1e-320)."""


def _checked_range(minimum: Any, maximum: Any) -> tuple[float, float]:
    """(minimum, maximum) as floats: finite, in order, and not further apart than a float holds.

    Raises:
        TypeError, ValueError: naming the end or the range that is wrong.
    """
    low, high = real(minimum, "minimum"), real(maximum, "maximum")
    if low > high:
        raise ValueError(f"minimum {shown(minimum)} is greater than maximum {shown(maximum)}")
    _check_span(low, high)
    return low, high


def _check_span(low: float, high: float) -> None:
    # An end of the default -inf/inf (a setter before both ends exist) is not a span.
    if math.isfinite(low) and math.isfinite(high) and not math.isfinite(high - low):
        raise ValueError(f"the range {low:g} to {high:g} is wider than a float holds "
                         f"(maximum - minimum must be at most {sys.float_info.max:g})")


@dataclass(frozen=True, eq=False)
class SliderStyle(Style):
    """How sliders look: a rounded track, the filled part up to the value, and a thumb.

    The thumb's skins come from [slider.normal], [slider.selected] (focused or
    hovered), [slider.pressed] (dragged) and the optional [slider.disabled], falling
    back to the button's, so a slider's thumb matches the buttons beside it.
    """

    section = "slider"
    fallback = ("button",)

    track: Color = fields.color("@field")
    track_border: Color | None = fields.color("@field_border")
    value_fill: Color = fields.color("@accent")
    value_fill_disabled: Color = fields.color("@disabled")
    track_height: int = fields.pixels(8, 1, 64)
    thumb_size: int = fields.pixels(22, 4, 128)
    width: int = fields.pixels(240, 16, 4096)
    skins: Skins = fields.skins(("normal", "selected", "pressed"))
    transition: float = fields.number(0.0, 0.0, 5.0)
    """Seconds a change of state takes to fade in; 0 snaps (guikit.gui.kit.fade)."""


class Slider(Component[SliderStyle]):
    """A value from `minimum` to `maximum`, on a grid of `step` when step > 0.

    Setting `value` clamps it into the range and snaps it to the grid; `on_change`
    is called with the new value once per change, never when a set leaves it as it was.

    Args:
        minimum: the left end.
        maximum: the right end (not below `minimum`).
        value: the start value (None: `minimum`), clamped and snapped.
        step: the grid's spacing; 0 for a continuous value (keys then move 1/20 of
            the range).
        on_change: called with the value after every change (a bound method is held
            weakly).
        size: (width, height); None measures it from the theme.
        enabled: a disabled slider is drawn dimmed and ignores input.
        tooltip: text the `TooltipLayer` shows over it.

    Raises:
        TypeError: for numbers that are not numbers (str, bool, None where one is needed).
        ValueError: for minimum > maximum, a range wider than a float holds
            (-1e308 to 1e308), a negative step, NaN, infinity or a number too large
            for a float (10**400), naming the argument.
    """

    family = "value"
    style_section = "slider"
    on_change = CallbackSlot()
    minimum: FittedObservable[float] = FittedObservable(
        0.0, fit="_fit_minimum", notify="_refit",
        doc="The left end; setting it above `maximum` is a ValueError.")
    maximum: FittedObservable[float] = FittedObservable(
        1.0, fit="_fit_maximum", notify="_refit",
        doc="The right end; setting it below `minimum` is a ValueError.")
    step: FittedObservable[float] = FittedObservable(
        0.0, fit="_fit_step", notify="_refit", doc="The grid spacing (0: continuous).")
    value: FittedObservable[float] = FittedObservable(
        0.0, fit="_fit_value", notify="_value_changed",
        doc="The value, always in [minimum, maximum] and on the grid.")
    tooltip = Observable("", convert=str, redraw=False, localized=True,
                         doc="The tooltip text ('' for none; a guikit.i18n.Msg too).")
    # The values behind the Observables, which the widget reads directly.
    _minimum: float
    _maximum: float
    _step: float
    _value: float
    _tooltip: str

    def __init__(
        self,
        minimum: float = 0.0,
        maximum: float = 1.0,
        value: float | None = None,
        *,
        step: float = 0.0,
        on_change: Callable[[float], object] | None = None,
        size: tuple[float, float] | None = None,
        enabled: bool = True,
        tooltip: str | Msg = "",
        min_size: tuple[float, float] | None = None,
        max_size: tuple[float, float] | None = None,
    ) -> None:
        super().__init__(size=size, enabled=enabled, min_size=min_size, max_size=max_size)
        self._spanning = False
        low, high = _checked_range(minimum, maximum)
        self.minimum = low
        self.maximum = high
        self.step = step
        self.value = low if value is None else value
        self.tooltip = tooltip
        self.on_change = on_change
        self._dragging = False
        self._grab = 0.0  # pointer x minus the thumb's centre when the drag began

    @classmethod
    def example(cls) -> Slider:
        """A typical slider."""
        return cls(0, 100, 65, step=5)
    @property
    def is_selectable(self) -> bool:
        """Always True (a disabled slider is still not focusable: `can_be_selected`)."""
        return True

    @property
    def dragging(self) -> bool:
        """Whether the thumb is being dragged with the pointer."""
        return self._dragging

    def set_range(self, minimum: float, maximum: float) -> None:
        """Change both ends at once (the value is clamped and snapped again).

        Raises:
            ValueError: when minimum > maximum or the range is wider than a float holds.
        """
        low, high = _checked_range(minimum, maximum)
        # The range between the two assignments is neither the old nor the new one; its
        # span may overflow where neither does.
        self._spanning = True
        try:
            if low > self._maximum:
                self.maximum = high
                self.minimum = low
            else:
                self.minimum = low
                self.maximum = high
        finally:
            self._spanning = False

    # -- fitting values -------------------------------------------------------------------

    def _fit_minimum(self, value: Any) -> float:
        low = real(value, "minimum")
        high = getattr(self, "_maximum", math.inf)
        if low > high:
            raise ValueError(f"minimum {shown(value)} is greater than maximum {high!r}")
        if not self._spanning:
            _check_span(low, high)
        return low

    def _fit_maximum(self, value: Any) -> float:
        high = real(value, "maximum")
        low = getattr(self, "_minimum", -math.inf)
        if high < low:
            raise ValueError(f"maximum {shown(value)} is less than minimum {low!r}")
        if not self._spanning:
            _check_span(low, high)
        return high

    def _fit_step(self, value: Any) -> float:
        step = real(value, "step")
        if step < 0:
            raise ValueError(f"step must not be negative, got {value!r}")
        return step

    def _fit_value(self, value: Any) -> float:
        number = real(value, "value")
        low, high, step = self._minimum, self._maximum, self._grid
        number = min(max(number, low), high)
        if step > 0:
            steps = round((number - low) / step)
            if low + steps * step > high:
                steps = math.floor((high - low) / step + 1e-9)
            number = min(low + steps * step, high)
        return number

    def _refit(self, _value: float) -> None:
        if hasattr(self, "_value"):
            self.value = self._value

    def _value_changed(self, value: float) -> None:
        callback = self.on_change
        if callback is not None:
            callback(value)

    # -- steps ----------------------------------------------------------------------------

    @property
    def _grid(self) -> float:
        """The step values snap to: `step`, or 0 when there is none (or it is too fine)."""
        step = self._step
        if step > 0 and (self._maximum - self._minimum) / step <= FINEST_GRID:
            return step
        return 0.0

    @property
    def small_step(self) -> float:
        """What one key press moves: `step`, or 1/20 of the range when step is 0."""
        grid = self._grid
        return grid if grid > 0 else (self._maximum - self._minimum) / SMALL_STEPS

    @property
    def big_step(self) -> float:
        """What Shift, Page Up/Down or a shoulder button moves: about 1/10 of the range."""
        span = (self._maximum - self._minimum) / BIG_STEPS
        grid = self._grid
        if grid > 0:
            return grid * max(1, round(span / grid))
        return span

    def _nudge(self, steps: float) -> None:
        if math.isnan(steps):
            return  # a wheel event of NaN notches moves nothing
        target = self._value + steps
        if not math.isfinite(target):  # past the largest float: the end it was heading for
            target = self._maximum if steps > 0 else self._minimum
        self.value = target

    # -- events ---------------------------------------------------------------------------

    def handle_event(self, event: Event) -> bool:
        """Keys, controller buttons, the pointer and the wheel, as the module says."""
        if not self._enabled:
            return False
        if isinstance(event, KeyPressed | ControllerButtonPressed):
            return self._on_press(event)
        if isinstance(event, MouseButtonPressed | MouseMoved | MouseButtonReleased):
            return self._on_pointer(event)
        if isinstance(event, MouseWheel):
            notches = event.dy if event.dy else event.dx
            self._nudge(notches * self.small_step)
            return True
        return False

    def _on_press(self, event: KeyPressed | ControllerButtonPressed) -> bool:
        action = self.actions.action_for(event)
        shift = isinstance(event, KeyPressed) and bool(event.mods & KeyMod.SHIFT)
        if action in (UIAction.LEFT, UIAction.RIGHT):
            # Left and Right follow the screen: right to left, the value grows leftwards.
            sign = 1 if (action is UIAction.RIGHT) != self.is_layout_rtl else -1
            self._nudge(sign * (self.big_step if shift else self.small_step))
        elif action in (UIAction.PAGE_UP, UIAction.PAGE_DOWN):
            self._nudge((1 if action is UIAction.PAGE_UP else -1) * self.big_step)
        elif isinstance(event, ControllerButtonPressed) and action in (
                UIAction.NEXT_TAB, UIAction.PREVIOUS_TAB):
            # The shoulder buttons: big steps (Q/E on a keyboard still switch tabs).
            self._nudge((1 if action is UIAction.NEXT_TAB else -1) * self.big_step)
        elif action is UIAction.HOME:
            self.value = self._minimum
        elif action is UIAction.END:
            self.value = self._maximum
        else:
            return False
        return True

    def _on_pointer(self, event: MouseButtonPressed | MouseMoved | MouseButtonReleased) -> bool:
        if isinstance(event, MouseMoved):
            if not self._dragging:
                return False
            self.value = self._value_at(event.x - self._grab)
            return True
        if event.button != MouseButton.LEFT:
            return False
        if isinstance(event, MouseButtonReleased):
            dragging = self._dragging
            self._set_dragging(False)
            return dragging
        if not self.contains_point(event.x, event.y):
            return False
        style = self.style(self.layout_theme)
        centre = self._thumb_centre(style)
        half = style.thumb_size / 2.0
        self._grab = event.x - centre if abs(event.x - centre) <= half else 0.0
        if self._grab == 0.0:
            self.value = self._value_at(event.x)
        self._set_dragging(True)
        return True

    def on_removed(self) -> None:
        """A drag ends when the slider leaves its tree (packed again, it does not follow
        the pointer until the next press)."""
        self._set_dragging(False)

    def _set_dragging(self, value: bool) -> None:
        if value != self._dragging:
            self._dragging = value
            self.invalidate()

    # -- geometry -------------------------------------------------------------------------

    def _fraction(self) -> float:
        span = self._maximum - self._minimum
        return 0.0 if span <= 0 else (self._value - self._minimum) / span

    def _screen_fraction(self) -> float:
        """How far along the track from its left end the thumb sits (from the right end in
        a right-to-left layout, where the minimum is on the right)."""
        fraction = self._fraction()
        return 1.0 - fraction if self.is_layout_rtl else fraction

    def _travel(self, style: SliderStyle) -> tuple[float, float]:
        """The window x of the thumb's centre at the two ends."""
        left = self.absolute_position[0] + style.thumb_size / 2.0
        return left, max(left, self.absolute_position[0] + self._size[0] - style.thumb_size / 2.0)

    def _thumb_centre(self, style: SliderStyle) -> float:
        start, end = self._travel(style)
        return start + (end - start) * self._screen_fraction()

    def _value_at(self, x: float) -> float:
        start, end = self._travel(self.style(self.layout_theme))
        fraction = 0.0 if end <= start else min(1.0, max(0.0, (x - start) / (end - start)))
        if self.is_layout_rtl:
            fraction = 1.0 - fraction
        return self._fit_value(self._minimum + fraction * (self._maximum - self._minimum))

    def measure(self, theme: Theme) -> tuple[float, float]:
        """The theme's slider width, and the thumb's height plus a little room."""
        style = theme.style_for(self, SliderStyle)
        return float(style.width), float(style.thumb_size + 6)

    # -- drawing --------------------------------------------------------------------------

    def draw(self, renderer: Renderer) -> None:
        """The track, the filled part up to the value, and the thumb in its state's skin."""
        style = renderer.theme.style_for(self, SliderStyle)
        x, y = self._position
        width, height = self._size
        thumb = style.thumb_size
        track_h = min(style.track_height, height)
        track_y = y + (height - track_h) / 2.0
        look = state_look(self, style, skin_state(self, pressed=self._dragging),
                          self._enabled)  # eased by style.transition
        radius = int(track_h // 2)
        centre = x + thumb / 2.0 + max(0.0, width - thumb) * self._screen_fraction()
        for _state, enabled in look.passes(renderer):  # the track dims when disabled
            track = style.track if enabled else fade(style.track, 0.6)
            draw_box(renderer, (x, track_y, width, track_h), track, border=style.track_border,
                     border_width=1, radius=radius)
            fill = style.value_fill if enabled else style.value_fill_disabled
            if self.is_layout_rtl:  # filled from the right end to the thumb
                filled = max(track_h, x + width - centre)
                draw_box(renderer, (x + width - filled, track_y, filled, track_h), fill,
                         radius=radius)
            else:
                draw_box(renderer, (x, track_y, max(track_h, centre - x), track_h), fill,
                         radius=radius)
        skin = look.skin(style.skins)
        size = min(thumb, height)
        skin.draw(renderer, (round(centre - size / 2.0), round(y + (height - size) / 2.0),
                             size, size))

    def __repr__(self) -> str:
        return f"<Slider {self._value:g} in [{self._minimum:g}, {self._maximum:g}]>"


__all__ = ["Slider", "SliderStyle"]
