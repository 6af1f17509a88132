"""What widgets with choices share (Dropdown, Dialog, Tabs): UI actions, checked options,
indices and labels, arrows, and text wrapped at words."""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

from guikit.i18n.message import Msg
from guikit.input.actions import UIAction
from guikit.text.layout import can_break

if TYPE_CHECKING:
    from guikit.gui.component import Component
    from guikit.render.base import Renderer
    from guikit.theme import Color


def action_of(widget: Component, event: object) -> UIAction | None:
    """The UI action an event means in `widget`'s tree (`Component.actions`)."""
    return widget.actions.action_for(event)


def enabled_in_tree(widget: Component) -> bool:
    """Whether the widget and every container above it are enabled."""
    node: Any = widget
    while node is not None:
        if not node.enabled:
            return False
        node = node.parent
    return True


def checked_index(value: Any, count: int, name: str = "index") -> int:
    """`value` as an index into `count` items.

    Raises:
        TypeError: when it is not an int (bool is not one).
        ValueError: when it is out of range, naming it.
    """
    if isinstance(value, bool) or not isinstance(value, int):
        raise TypeError(f"{name} must be an int, got {value!r}")
    if not 0 <= value < count:
        raise ValueError(f"{name} {value} is out of range (0 to {count - 1})")
    return int(value)


def checked_options(values: Any, name: str = "options") -> tuple[Any, ...]:
    """A non-empty sequence of any values (shown with `str`), not one string.

    Raises:
        TypeError: when it is not a sequence, or is a string.
        ValueError: when it is empty.
    """
    if isinstance(values, str | bytes) or not isinstance(values, Sequence):
        raise TypeError(f"{name} must be a sequence (a list or tuple), got {values!r}")
    options = tuple(values)
    if not options:
        raise ValueError(f"{name} must not be empty")
    return options


def checked_labels(values: Any, name: str) -> tuple[str | Msg, ...]:
    """A non-empty sequence of strings or `guikit.i18n.Msg`s (not one string).

    Raises:
        TypeError: when it is not a sequence, is a string, or holds something else.
        ValueError: when it is empty.
    """
    if isinstance(values, str | bytes) or not isinstance(values, Sequence):
        raise TypeError(f"{name} must be a sequence of strings, got {values!r}")
    labels = tuple(values)
    for label in labels:
        if not isinstance(label, str | Msg):
            raise TypeError(f"{name} must hold strings (or Msg), got {label!r}")
    if not labels:
        raise ValueError(f"{name} must not be empty")
    return labels


def draw_chevron(renderer: Renderer, center: tuple[float, float], size: int, color: Color, *,
                 pointing: str = "down") -> None:
    """A small solid triangle, as pixel rows (the same in every renderer)."""
    cx, cy = round(center[0]), round(center[1])
    rows = max(2, size // 2)
    for row in range(rows):
        half = max(1, rows - row)
        y = cy - rows // 2 + (row if pointing == "down" else rows - 1 - row)
        renderer.fill_rect((cx - half, y, 2 * half, 1), color)


def split_lines(text: str, width: float, measure: Any) -> list[str]:
    """`text` wrapped into lines no wider than `width` (measure(s) -> pixels); newlines kept.

    Lines break at spaces and, in Japanese and Chinese, between characters (as
    `guikit.text.layout.can_break` allows: a sentence without spaces wraps too). A
    single word wider than `width` gets a line of its own.
    """
    lines: list[str] = []
    for paragraph in text.split("\n"):
        line = ""
        for word in paragraph.split(" "):
            for index, piece in enumerate(_breakable_pieces(word)):
                joint = " " if index == 0 and line else ""
                candidate = f"{line}{joint}{piece}"
                if line and measure(candidate) > width:
                    lines.append(line)
                    line = piece
                else:
                    line = candidate
        lines.append(line)
    return lines


def fit_text_size(measure: Any, text: str, size: int, floor: int,
                  room: float) -> tuple[int, float]:
    """The text size `text` is drawn at within `room` pixels, and its width there.

    Args:
        measure: measure(text, size) -> its width in pixels.
        text: what is drawn.
        size: the size wanted (the style's).
        floor: the least size (a style's `min_text_size`); never above `size`.
        room: the pixels it has.

    Returns:
        `size` when the text fits at it, else the largest size from there down to
        `floor` that fits (the floor when none does: the caller cuts the text), with
        the text's width at that size.
    """
    width = measure(text, size)
    floor = min(size, floor)
    if width <= room or size <= floor:
        return size, width
    # A first guess in proportion (widths grow about linearly with the size), then down.
    size = max(floor, min(size - 1, math.floor(size * max(0.0, room) / width)))
    width = measure(text, size)
    while width > room and size > floor:
        size -= 1
        width = measure(text, size)
    return size, width


def _breakable_pieces(word: str) -> list[str]:
    """`word` (no spaces) cut where a line may break inside it (between CJK characters);
    [word] for a Latin word, [""] for an empty one."""
    cuts = [index for index in range(1, len(word)) if can_break(word, index)]
    return [word[start:end] for start, end in zip([0, *cuts], [*cuts, len(word)], strict=True)]


__all__ = ["action_of", "checked_index", "checked_labels", "checked_options", "draw_chevron",
           "enabled_in_tree", "split_lines"]
