"""Checked numbers, an Observable whose value the widget fits first (a slider clamps and
snaps), the skin state a focusable widget draws, and rounded boxes in theme colours."""

from __future__ import annotations

import math
from numbers import Real
from typing import TYPE_CHECKING, Any, TypeVar

from guikit.errors import shown
from guikit.gui.properties import Observable
from guikit.theme.raster import cached_box

T = TypeVar("T")

if TYPE_CHECKING:
    from guikit.gui.component import Component
    from guikit.render.base import Renderer
    from guikit.text.font import Font
    from guikit.theme import Color


MAX_TEXT_SIZE = 1024
"""The largest text size in pixels a font rasterises (guikit.text.font's limit)."""


def real(value: Any, name: str) -> float:
    """`value` as a finite float.

    Raises:
        TypeError: when it is not a real number (bool and str are not).
        ValueError: when it is NaN, infinite or too large for a float (10**400),
            naming `name` and the value.
    """
    if isinstance(value, bool) or not isinstance(value, Real):
        raise TypeError(f"{name} must be a number, got {shown(value)}")
    try:
        number = float(value)
    except OverflowError:
        number = math.inf
    if not math.isfinite(number):
        raise ValueError(f"{name} must be a finite number, got {shown(value)}")
    return number


def checked_text_size(value: Any, name: str = "text size") -> int:
    """`value` as a text size: whole pixels from 1 to `MAX_TEXT_SIZE` (a float is cut).

    Checked where it is given, not when a font first fails to rasterise it.

    Raises:
        TypeError: when it is not a number.
        ValueError: naming `name` and the value when it is out of range.
    """
    if isinstance(value, bool) or not isinstance(value, Real):
        raise TypeError(f"{name} must be a number of pixels, got {shown(value)}")
    try:
        number = value if isinstance(value, int) else int(float(value))
    except (OverflowError, ValueError):  # infinity, NaN, a float too large
        number = 0
    if not 1 <= number <= MAX_TEXT_SIZE:
        raise ValueError(f"{name} must be from 1 to {MAX_TEXT_SIZE} pixels, got {shown(value)}")
    return number


def whole(value: Any, name: str) -> int:
    """`value` as an int (bool is not one).

    Raises:
        TypeError: when it is not an int.
    """
    if isinstance(value, bool) or not isinstance(value, int):
        raise TypeError(f"{name} must be an int, got {value!r}")
    return int(value)


def checked_bool(value: Any, name: str) -> bool:
    """`value` if it is True or False (1 and None are not).

    Raises:
        TypeError: naming `name` and the value.
    """
    if not isinstance(value, bool):
        raise TypeError(f"{name} must be True or False, got {value!r}")
    return value


def checked_str(value: Any, name: str) -> str:
    """`value` if it is a str.

    Raises:
        TypeError: naming `name` and the value.
    """
    if not isinstance(value, str):
        raise TypeError(f"{name} must be a str, got {value!r}")
    return value


class FittedObservable(Observable[T]):
    """An Observable whose assigned value goes through `obj.<fit>(value)` first.

    The fit sees the widget (a slider's range and step, a selector's options), which
    `convert` cannot; equal results still change nothing and notify nobody.
    """

    def __init__(self, default: T, *, fit: str, **options: Any) -> None:
        super().__init__(default, **options)
        self.fit = fit

    def __set__(self, obj: Any, value: Any) -> None:
        super().__set__(obj, getattr(obj, self.fit)(value))


def skin_state(widget: Component, *, pressed: bool = False) -> str:
    """The skin a focusable widget shows: pressed, selected (focused or hovered), normal."""
    if pressed:
        return "pressed"
    if widget.is_selected or widget.hovered:
        return "selected"
    return "normal"


def caption_color(widget: Component, normal: Color, selected: Color, disabled: Color) -> Color:
    """The colour of a focusable widget's caption: `disabled` when disabled, `selected`
    when focused or hovered, else `normal`."""
    if not widget.enabled:
        return disabled
    if widget.is_selected or widget.hovered:
        return selected
    return normal


def draw_caption(renderer: Renderer, text: str, x: float, band: tuple[float, float],
                 font: Font, size: int, color: Color) -> None:
    """`text` from `x`, its capital letters centred on the band (top, height): it looks
    centred to people, as Button centres its caption."""
    top, height = band
    metrics = font.metrics(size)
    baseline = top + (height + metrics.cap_height) / 2.0
    renderer.text(text, (round(x), round(baseline - metrics.ascender)), font=font, size=size,
                  color=color)


def draw_box(renderer: Renderer, rect: tuple[float, float, float, float], fill: Color, *,
             border: Color | None = None, border_width: int = 0, radius: int = 4,
             fill_bottom: Color | None = None) -> None:
    """A rounded box in theme colours (drawn once per look, then 9-sliced to `rect`)."""
    width, height = rect[2], rect[3]
    if width <= 0 or height <= 0:
        return
    radius = max(0, min(radius, int(min(width, height) // 2)))
    image, margins = cached_box(fill, fill_bottom, border, border_width if border else 0,
                                radius, None, 0, 0.0)
    renderer.nine_slice(image, rect, margins)


__all__ = ["MAX_TEXT_SIZE", "FittedObservable", "caption_color", "checked_bool", "checked_str",
           "checked_text_size", "draw_box", "draw_caption", "real", "skin_state", "whole"]
