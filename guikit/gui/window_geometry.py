"""Where a window may go and how big it may be: the arithmetic of moving and resizing.

Rectangles are (x, y, width, height) in window pixels. The rules, which
`guikit.gui.window` applies to every move, resize and window resize:

- a window stays inside the screen: a drag by the title bar stops at the
  edges, and a screen that shrinks pushes windows back inside;
- its size stays between its `min_size` and the screen's size; when the screen
  is smaller than `min_size`, `min_size` wins and the window sits at the
  screen's top-left corner, so its title bar (and close button) stay reachable;
- resizing moves only the edges being dragged: dragging the left edge past the
  point where the window reaches `min_size` stops the edge there, it does not
  push the right edge.
"""

from __future__ import annotations

import math

Rect = tuple[float, float, float, float]
Size = tuple[float, float]

GRIP = 6.0
"""How many pixels inside a window's border grab an edge for resizing (corners: both)."""

EDGES = ("left", "right", "top", "bottom", "top_left", "top_right", "bottom_left",
         "bottom_right")
"""The parts of a window's border that resize it."""


def edge_at(rect: Rect, x: float, y: float, grip: float = GRIP) -> str | None:
    """The edge or corner of `rect` that window pixel (x, y) grabs, or None.

    A point grabs an edge when it lies inside the rectangle, within `grip` pixels
    of that side; within `grip` of two sides it grabs their corner.
    """
    left, top, width, height = rect
    if not (left <= x < left + width and top <= y < top + height):
        return None
    near_left = x < left + grip
    near_right = x >= left + width - grip
    near_top = y < top + grip
    near_bottom = y >= top + height - grip
    vertical = "top" if near_top else "bottom" if near_bottom else ""
    horizontal = "left" if near_left else "right" if near_right else ""
    if vertical and horizontal:
        return f"{vertical}_{horizontal}"
    return vertical or horizontal or None


def clamp_size(size: Size, min_size: Size, screen: Size) -> Size:
    """`size` no smaller than `min_size` and no larger than the screen (min_size wins)."""
    return (max(min_size[0], min(size[0], screen[0])),
            max(min_size[1], min(size[1], screen[1])))


def kept_on_screen(rect: Rect, screen: Size, min_size: Size) -> Rect:
    """`rect` shrunk to fit the screen (not below `min_size`) and moved inside it.

    What a window becomes after the screen changed size; with a screen smaller
    than `min_size`, the window keeps `min_size` at the top-left corner.
    """
    x, y, width, height = rect
    width, height = clamp_size((width, height), min_size, screen)
    return (_inside(x, width, screen[0]), _inside(y, height, screen[1]), width, height)


def moved(rect: Rect, dx: float, dy: float, screen: Size) -> Rect:
    """`rect` moved by (dx, dy), stopped at the screen's edges."""
    x, y, width, height = rect
    return (_inside(x + dx, width, screen[0]), _inside(y + dy, height, screen[1]), width,
            height)


def resized(rect: Rect, edge: str, dx: float, dy: float, min_size: Size, screen: Size) -> Rect:
    """`rect` with the sides named by `edge` dragged by (dx, dy).

    The dragged sides stop where the window would get smaller than `min_size`, and
    at the screen's edges; the other sides do not move.

    Raises:
        ValueError: for an edge not in EDGES.
    """
    if edge not in EDGES:
        raise ValueError(f"unknown edge {edge!r}; known: {', '.join(EDGES)}")
    x, y, width, height = rect
    x0, x1 = _drag_sides(x, x + width, dx, "left" in edge, "right" in edge, min_size[0],
                         screen[0])
    y0, y1 = _drag_sides(y, y + height, dy, "top" in edge, "bottom" in edge, min_size[1],
                         screen[1])
    return (x0, y0, x1 - x0, y1 - y0)


def _drag_sides(low: float, high: float, delta: float, drag_low: bool, drag_high: bool,
                smallest: float, extent: float) -> tuple[float, float]:
    if drag_low:
        low = min(max(0.0, low + delta), high - smallest)
    elif drag_high:
        high = max(min(extent, high + delta), low + smallest)
    return low, high


def _inside(start: float, length: float, extent: float) -> float:
    """The start of a span of `length`, moved so it lies within 0..extent (0 if too long)."""
    if not math.isfinite(start):
        start = 0.0
    return max(0.0, min(start, extent - length))


__all__ = ["EDGES", "GRIP", "clamp_size", "edge_at", "kept_on_screen", "moved", "resized"]
