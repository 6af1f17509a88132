"""The walk behind a directional move: `focus.spatial_target`'s choice in one pass.

`guikit.gui.focus` chooses among a list of (widget, rectangle) candidates, which
`Container.focus_candidates` builds. A key press in a layout box does not need the
list: this walks the container's tree as `focus_candidates` does (the same order,
the same rectangles, the same float expressions for centres and gaps, so ties fall
the same way) and scores each focusable widget where its rectangle is made, with no
list, closure or score tuple per candidate. It is the container's own walk (it reads
the tree's private state, as `focus_candidates` does); `Container.directional_target`
is its public face.
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from typing import TYPE_CHECKING, Any

from guikit.gui.focus import DIRECTIONS

if TYPE_CHECKING:
    from guikit.gui.component import Component
    from guikit.gui.container import Container


def directional_target(container: Container, current: Component | None, direction: str, *,
                       wrap: bool) -> tuple[Component | None, bool, Component | None]:
    """One walk of `container`'s focusable widgets that chooses a directional move.

    The same choice as `spatial_target` (then, with `wrap`, `wrap_target`) over
    `container.focus_candidates()`, without building the candidate list, a closure
    or a score tuple per candidate: a key press costs one pass over the tree.

    Returns:
        (the first candidate in tab order or None when there is none, whether
        `current` is among the candidates, the target or None: None too when
        `current` is not a candidate).
    """
    dx, dy = DIRECTIONS[direction]
    x0, y0 = (0.0, 0.0) if current is None else current.absolute_position
    w0, h0 = (0.0, 0.0) if current is None else current._size
    # The same float expressions as _centre and _gaps, so ties fall the same way.
    cx, cy = x0 + w0 / 2.0, y0 + h0 / 2.0
    right0, bottom0 = x0 + w0, y0 + h0
    horizontal = bool(dx)
    first: Component | None = None
    found = False
    best: Component | None = None
    best_score = best_distance = math.inf
    behind: Component | None = None
    behind_across = behind_ahead = math.inf
    ox, oy = container.absolute_position
    # The walk of Container.focus_candidates (depth first, pack order), each rectangle
    # scored where it is made; a container's iterator waits on the stack while its
    # child container is walked.
    children: Iterator[Any] = iter(container._children)
    stack: list[tuple[Iterator[Any], float, float]] = []
    while True:
        for child in children:
            if not (child._visible and child._enabled):
                continue
            if child.is_container:
                left, top = child._position
                stack.append((children, ox, oy))
                children, ox, oy = iter(child._children), ox + left, oy + top
                break
            if not child.is_selectable:
                continue
            left, top = child._position
            if first is None:
                if current is None:
                    return child, False, None
                first = child
            if child is current:
                found = True
                continue
            x1, y1 = ox + left, oy + top
            w1, h1 = child._size
            mx, my = x1 + w1 / 2.0, y1 + h1 / 2.0
            ahead = (mx - cx) * dx + (my - cy) * dy
            if ahead > 0.5:
                # The gaps of _gaps (max(0, ...) as comparisons), the one along the move
                # first: a candidate farther along than the best score cannot win or tie.
                if horizontal:
                    along, other = x1 - right0, x0 - (x1 + w1)
                else:
                    along, other = y1 - bottom0, y0 - (y1 + h1)
                if other > along:
                    along = other
                if along > best_score:
                    continue
                if along < 0.0:
                    along = 0.0
                if horizontal:
                    across, other = y1 - bottom0, y0 - (y1 + h1)
                else:
                    across, other = x1 - right0, x0 - (x1 + w1)
                if other > across:
                    across = other
                if across < 0.0:
                    across = 0.0
                score = along + 2.0 * across
                if score < best_score:
                    best, best_score = child, score
                    best_distance = math.hypot(mx - cx, my - cy)
                elif score == best_score:
                    distance = math.hypot(mx - cx, my - cy)
                    if distance < best_distance:
                        best, best_distance = child, distance
            elif wrap and best is None and ahead < -0.5:
                # Only needed while nothing lies ahead: the far side, same column first.
                across = (max(0.0, y1 - bottom0, y0 - (y1 + h1)) if horizontal
                          else max(0.0, x1 - right0, x0 - (x1 + w1)))
                if across < behind_across or (across == behind_across
                                              and ahead < behind_ahead):
                    behind, behind_across, behind_ahead = child, across, ahead
        else:
            if not stack:
                break
            children, ox, oy = stack.pop()
    if not found:  # a move starts from a candidate; navigation focuses `first` instead
        return first, False, None
    return first, True, best if best is not None else behind


__all__ = ["directional_target"]
