"""Where focus goes: tab order and directional (spatial) moves, as pure functions.

Directional moves follow Godot's `_get_focus_neighbor` and Dear ImGui's
NavScoreItem: among the focusable widgets whose centre lies beyond the current
one's in the direction asked, take the one with the smallest box distance,
counting the sideways gap twice (so the widget straight below beats a nearer
one off to the side), ties going to the nearest centre. When nothing lies that
way, `wrap_target` starts again from the far side, preferring the same column
(or row).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator
from typing import TYPE_CHECKING, cast

if TYPE_CHECKING:
    from guikit.gui.component import Component
    from guikit.gui.container import Container

Rect = tuple[float, float, float, float]

DIRECTIONS = {"up": (0, -1), "down": (0, 1), "left": (-1, 0), "right": (1, 0)}
"""Direction name -> unit step (x, y), y down."""


def focusable_leaves(root: Component) -> Iterator[tuple[Component, Rect]]:
    """Every widget under `root` that can take focus, depth-first in pack order, with its
    window rectangle; hidden or disabled containers are skipped with all they hold."""

    if not root.is_container:
        if root.can_be_selected:
            x, y = root.absolute_position
            yield root, (x, y, *root.size)
        return
    yield from cast("Container", root).focus_candidates()


def tab_target(root: Component, current: Component | None, step: int) -> Component | None:
    """The widget after (step=+1) or before (-1) `current` in tab order, wrapping."""
    order = [leaf for leaf, _ in focusable_leaves(root)]
    if not order:
        return None
    if current is None or current not in order:
        return order[0 if step > 0 else -1]
    return order[(order.index(current) + step) % len(order)]


def _centre(rect: Rect) -> tuple[float, float]:
    return rect[0] + rect[2] / 2.0, rect[1] + rect[3] / 2.0


def _gaps(rect: Rect, other: Rect, dx: int) -> tuple[float, float]:
    """(gap along the move, gap across it) between two boxes; 0 where they overlap."""
    x0, y0, w0, h0 = rect
    x1, y1, w1, h1 = other
    gap_x = max(0.0, x1 - (x0 + w0), x0 - (x1 + w1))
    gap_y = max(0.0, y1 - (y0 + h0), y0 - (y1 + h1))
    return (gap_x, gap_y) if dx else (gap_y, gap_x)


def spatial_target(candidates: list[tuple[Component, Rect]], current: Component,
                   current_rect: Rect, direction: str) -> Component | None:
    """The nearest candidate beyond `current` in `direction`, or None.

    Distance along the move counts once and distance across it twice (ImGui's
    NavScoreItem idea), so the widget straight ahead beats a nearer one off to
    the side; the centres' distance breaks ties.
    """
    dx, _ = DIRECTIONS[direction]

    def score(rect: Rect, ahead: float, distance: float) -> tuple[float, float] | None:
        if ahead <= 0.5:
            return None
        along, across = _gaps(current_rect, rect, dx)
        return along + 2.0 * across, distance

    return _best(candidates, current, current_rect, direction, score)


def wrap_target(candidates: list[tuple[Component, Rect]], current: Component,
                current_rect: Rect, direction: str) -> Component | None:
    """Where a move that found nothing continues: the far side, same column or row first."""
    dx, _ = DIRECTIONS[direction]

    def score(rect: Rect, ahead: float, distance: float) -> tuple[float, float] | None:
        if ahead >= -0.5:
            return None
        _, across = _gaps(current_rect, rect, dx)
        return across, ahead  # the farthest behind: `ahead` is negative there

    return _best(candidates, current, current_rect, direction, score)


def _best(candidates: list[tuple[Component, Rect]], current: Component, current_rect: Rect,
          direction: str,
          score: Callable[[Rect, float, float], tuple[float, float] | None]) -> Component | None:
    """The candidate other than `current` with the lowest score (None scores drop out)."""
    dx, dy = DIRECTIONS[direction]
    cx, cy = _centre(current_rect)
    best: Component | None = None
    best_score = (math.inf, math.inf)
    for widget, rect in candidates:
        if widget is current:
            continue
        ox, oy = _centre(rect)
        ahead = (ox - cx) * dx + (oy - cy) * dy
        value = score(rect, ahead, math.hypot(ox - cx, oy - cy))
        if value is not None and value < best_score:
            best, best_score = widget, value
    return best


def explicit_neighbor(widget: Component, direction: str) -> Component | None:
    """Follow `widget.focus_neighbors[direction]` to the first one that can take focus.

    A neighbour that cannot (gone, hidden, disabled) hands on to its own neighbour in the
    same direction; a cycle of such neighbours ends at the first repeat.
    """
    seen = {id(widget)}
    target = widget.focus_neighbor(direction)
    while target is not None:
        if id(target) in seen:
            return None
        seen.add(id(target))
        if target.focusable:
            return target
        target = target.focus_neighbor(direction)
    return None


__all__ = ["DIRECTIONS", "explicit_neighbor", "focusable_leaves", "spatial_target",
           "tab_target", "wrap_target"]
