"""Which parts of a cached UI layer a new frame's quads change (no GL here).

The GL renderer keeps each flush's UI in a texture and repaints only the
rectangles whose quads changed: a selection that moves between two buttons
repaints those two buttons, not the whole menu. On a software rasteriser that
is the difference between redrawing a screenful of small quads and two.
"""

from __future__ import annotations

import math

import numpy as np

from guikit.render.base import Rect

MAX_RECTS = 8


def damaged_rects(old: np.ndarray, new: np.ndarray, *, max_rects: int = MAX_RECTS
                  ) -> list[Rect] | None:
    """The rectangles to repaint so a layer drawn from `old` quads shows `new` ones.

    Args:
        old: the quads the layer holds, (n, k) with x, y, width, height first.
        new: the quads to show.
        max_rects: more rectangles than this are merged into their bounding box.

    Returns:
        Whole-pixel (x, y, width, height) rectangles, none overlapping; an empty
        list when nothing changed; None when the quads cannot be matched up (a
        different row width), so everything must be repainted.

    Quads are matched row for row when the counts agree. When they differ (a
    label's text got longer), the rows before and after the change still match:
    the old and new rows between that common prefix and suffix are what changed
    (two such changes in one frame make everything between them count as changed).
    """
    if old.ndim != 2 or old.shape[1:] != new.shape[1:]:
        return None
    if old.shape == new.shape:
        changed = np.flatnonzero((old != new).any(axis=1))
        if not len(changed):
            return []
        boxes = np.concatenate([old[changed, :4], new[changed, :4]])
    else:
        shortest = min(len(old), len(new))
        same_head = (old[:shortest] == new[:shortest]).all(axis=1)
        head = int(np.argmin(same_head)) if not same_head.all() else shortest
        same_tail = (old[len(old) - shortest:] == new[len(new) - shortest:]).all(axis=1)[::-1]
        tail = int(np.argmin(same_tail)) if not same_tail.all() else shortest
        tail = min(tail, shortest - head)
        boxes = np.concatenate([old[head:len(old) - tail, :4], new[head:len(new) - tail, :4]])
    if not len(boxes):
        return []
    edges = np.stack([np.floor(boxes[:, 0]), np.floor(boxes[:, 1]),
                      np.ceil(boxes[:, 0] + boxes[:, 2]), np.ceil(boxes[:, 1] + boxes[:, 3])],
                     axis=1)
    rects = [box for box in map(tuple, edges.tolist()) if box[2] > box[0] and box[3] > box[1]]
    merged = merge_boxes(rects, max_rects)
    return [(a, b, c - a, d - b) for a, b, c, d in merged]


def merge_boxes(boxes: list[tuple[float, float, float, float]], max_rects: int
                ) -> list[tuple[float, float, float, float]]:
    """Merge (x0, y0, x1, y1) boxes until none overlap; past `max_rects`, one bounding box.

    Largest first, so the glyph boxes inside a changed button fall into its skin's box
    at the cost of a containment test or two each.
    """
    unique = set(boxes)
    if len(unique) > 16 * max_rects:
        return [_union(list(unique))]
    result: list[tuple[float, float, float, float]] = []
    for box in sorted(unique, key=lambda b: (b[2] - b[0]) * (b[3] - b[1]), reverse=True):
        x0, y0, x1, y1 = box
        if any(o[0] <= x0 and o[1] <= y0 and x1 <= o[2] and y1 <= o[3] for o in result):
            continue
        grown = True
        while grown:
            grown = False
            for index, other in enumerate(result):
                if _overlap(box, other):
                    box = _union([box, other])
                    del result[index]
                    grown = True
                    break
        result.append(box)
    if len(result) > max_rects:
        return [_union(result)]
    return result


def _overlap(a: tuple[float, ...], b: tuple[float, ...]) -> bool:
    return a[0] < b[2] and b[0] < a[2] and a[1] < b[3] and b[1] < a[3]


def _union(boxes: list[tuple[float, float, float, float]]) -> tuple[float, float, float, float]:
    x0, y0, x1, y1 = boxes[0]
    for a, b, c, d in boxes[1:]:
        x0, y0, x1, y1 = min(x0, a), min(y0, b), max(x1, c), max(y1, d)
    return (x0, y0, x1, y1)


def quads_touching(quads: np.ndarray, rect: Rect) -> np.ndarray:
    """The quads that overlap `rect`, in their original order."""
    x, y, w, h = rect
    qx, qy = quads[:, 0], quads[:, 1]
    mask = (qx < x + w) & (qy < y + h) & (qx + quads[:, 2] > x) & (qy + quads[:, 3] > y)
    return quads[mask]


def area(rects: list[Rect]) -> float:
    """Total area of non-overlapping rectangles."""
    return math.fsum(r[2] * r[3] for r in rects)
