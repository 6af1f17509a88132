"""Sizes that stay readable on small windows, for the Results and High Scores screens.

`look.scaled` shrinks everything with the window's height (a quarter at 180 px),
which leaves menu text a few pixels high on a 320x180 window. These helpers
scale the same way but never below a readable minimum. guikit's layout
containers take this over once they land.
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import Any

from . import look

MIN_TEXT = 9
"""The smallest text size these screens draw, in pixels."""


def readable(value: float, height: int, minimum: int = MIN_TEXT) -> int:
    """`value` designed at 720 px high, scaled to `height`, at least `minimum`."""
    return max(minimum, look.scaled(value, height))


def button_column(buttons: Iterable[Any], size: tuple[int, int], top: float) -> float:
    """Stack buttons centred, the first one's top at `top`; returns the column's bottom."""
    width, height = size
    button_size = (max(1, min(width - 8, readable(300, height, 120))), readable(52, height, 18))
    spacing = readable(14, height, 6)
    text_size = readable(21, height, MIN_TEXT)
    buttons = list(buttons)
    look.column(buttons, centre_x=width / 2, top=top, button_size=button_size,
                spacing=spacing, text_size=text_size)
    return top + len(buttons) * (button_size[1] + spacing) - spacing


def column_height(count: int, height: int) -> float:
    """How tall `button_column` makes a column of `count` buttons."""
    return count * (readable(52, height, 18) + readable(14, height, 6)) - readable(14, height, 6)


__all__ = ["MIN_TEXT", "button_column", "column_height", "readable"]
