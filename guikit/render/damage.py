"""Which parts of a cached UI layer a new frame's quads change, and which parts of the
window the UI covers (no GL here).

The GL renderer keeps a flush's UI in a texture and repaints only the
rectangles whose quads changed: a selection that moves between two buttons
repaints those two buttons, not the whole menu. On a software rasteriser that
is the difference between redrawing a screenful of small quads and two.

The bookkeeping is bounded: boxes are merged in O(n log n) (a sort, then each
box against at most `max_rects` kept rectangles), and more boxes than
`BOX_LIMIT`, or more rectangles than `max_rects`, fall back to one bounding
rectangle, computed in numpy.
"""

from __future__ import annotations

import math

import numpy as np

from guikit.render.base import Rect

MAX_RECTS = 8
# Past this many boxes the merge is not worth its Python loop: one bounding box.
BOX_LIMIT = 512
# Boxes closer than this (pixels) merge: the glyphs of one word become one rectangle.
SLACK = 4.0
# Up to this many boxes are merged by the plain loop (numpy's set-up costs more than it
# saves: 28 boxes of a hover 80 -> 35 us).
_FEW_BOXES = 64
# Tiles of the coverage grid `cover_rects` builds.
TILE = 32

Box = tuple[float, float, float, float]
"""(x0, y0, x1, y1) in pixels."""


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
    boxes = changed_boxes(old, new)
    if boxes is None:
        return None
    return rects_of(boxes, max_rects=max_rects)


def rects_of(boxes: np.ndarray | list[Box], *, max_rects: int = MAX_RECTS) -> list[Rect]:
    """Changed (x0, y0, x1, y1) boxes as the non-overlapping rectangles to repaint."""
    merged = merge_boxes(boxes, max_rects, slack=SLACK)
    return [(a, b, c - a, d - b) for a, b, c, d in merged]


def changed_boxes(old: np.ndarray, new: np.ndarray) -> np.ndarray | None:
    """Whole-pixel (x0, y0, x1, y1) boxes of the quads that differ, as an (m, 4) array;
    None when the two arrays cannot be matched up (different row widths)."""
    if old.ndim != 2 or old.shape[1:] != new.shape[1:]:
        return None
    if old.shape == new.shape:
        changed = np.flatnonzero((old != new).any(axis=1))
        if not len(changed):
            return np.zeros((0, 4), np.float64)
        boxes = np.concatenate([old[changed, :4], new[changed, :4]])
    else:
        shortest = min(len(old), len(new))
        same_head = (old[:shortest] == new[:shortest]).all(axis=1)
        head = int(np.argmin(same_head)) if not same_head.all() else shortest
        same_tail = (old[len(old) - shortest:] == new[len(new) - shortest:]).all(axis=1)[::-1]
        tail = int(np.argmin(same_tail)) if not same_tail.all() else shortest
        tail = min(tail, shortest - head)
        boxes = np.concatenate([old[head:len(old) - tail, :4], new[head:len(new) - tail, :4]])
    return pixel_boxes(boxes)


def pixel_boxes(rects: np.ndarray) -> np.ndarray:
    """(x, y, w, h) rows as whole-pixel (x0, y0, x1, y1) boxes, empty ones dropped."""
    rects = np.asarray(rects, dtype=np.float64)
    if not len(rects):
        return np.zeros((0, 4), np.float64)
    # Both corners at once: half the numpy calls of a column at a time.
    low = np.floor(rects[:, :2])
    high = np.ceil(rects[:, :2] + rects[:, 2:4])
    return np.concatenate([low, high], axis=1)[(high > low).all(axis=1)]


def pixel_box_list(rects: list[list[float]]) -> list[Box]:
    """`pixel_boxes` of a few (x, y, w, h) rows given as lists, in plain Python: for a
    widget's or two's quads (a hover's 30 boxes) numpy's calls cost more than the work."""
    floor, ceil = math.floor, math.ceil
    boxes = []
    for x, y, w, h in rects:
        box = (float(floor(x)), float(floor(y)), float(ceil(x + w)), float(ceil(y + h)))
        if box[2] > box[0] and box[3] > box[1]:
            boxes.append(box)
    return boxes


def merge_boxes(boxes: list[Box] | np.ndarray, max_rects: int, *, slack: float = 0.0
                ) -> list[Box]:
    """Merge (x0, y0, x1, y1) boxes until none overlap; past `max_rects`, one bounding box.

    Largest first, so the glyph boxes inside a changed button fall into its skin's
    box at the cost of a containment test or two each. Each box is compared with
    the kept rectangles only, never more than `max_rects + 1` of them, so the
    merge costs O(n log n) for the sort plus O(n * max_rects); more than
    `BOX_LIMIT` boxes skip it for their bounding box.

    Args:
        boxes: the boxes, as tuples or an (n, 4) array.
        max_rects: the most rectangles to return.
        slack: boxes less than this many pixels apart merge too.
    """
    candidates: list[Box] | list[list[float]]
    if isinstance(boxes, list) and len(boxes) <= _FEW_BOXES:
        # A widget or two changed (a hovered button's skin and glyphs, old and new: about
        # 30 boxes): the loop below alone, without numpy.
        candidates = sorted(boxes, key=_negative_area)
    else:
        array = np.asarray(boxes, dtype=np.float64).reshape(-1, 4)
        if len(array) > BOX_LIMIT:
            return [_bounding(array)]
        if len(array) <= _FEW_BOXES:
            candidates = sorted(array.tolist(), key=_negative_area)
        else:
            candidates = _without_contained(array, max_rects)
    result: list[Box] = []
    for x0, y0, x1, y1 in candidates:
        for o in result:
            if o[0] <= x0 and o[1] <= y0 and x1 <= o[2] and y1 <= o[3]:
                break  # inside a kept rectangle (a glyph inside its button's skin)
        else:
            result = _grown_into(result, x0, y0, x1, y1, slack)
            if len(result) > max_rects:
                return [_bounding(np.asarray(boxes, dtype=np.float64).reshape(-1, 4))]
    return result


def _negative_area(box: list[float] | Box) -> float:
    return (box[0] - box[2]) * (box[3] - box[1])


def _grown_into(result: list[Box], x0: float, y0: float, x1: float, y1: float,
                slack: float) -> list[Box]:
    """`result` with the box added, merged with every kept rectangle it comes near (and
    those the merged box then comes near), in plain comparisons: no call per pair."""
    grown = True
    while grown:
        grown = False
        for index, o in enumerate(result):
            if x0 < o[2] + slack and o[0] < x1 + slack and y0 < o[3] + slack \
                    and o[1] < y1 + slack:
                x0, y0 = min(x0, o[0]), min(y0, o[1])
                x1, y1 = max(x1, o[2]), max(y1, o[3])
                del result[index]
                grown = True
                break
    result.append((x0, y0, x1, y1))
    return result


def _without_contained(array: np.ndarray, max_rects: int) -> list[list[float]]:
    """The boxes largest first, without those inside one of the largest few."""
    order = np.argsort(-(array[:, 2] - array[:, 0]) * (array[:, 3] - array[:, 1]), kind="stable")
    array = array[order]
    # Boxes inside one of the largest few (a button's glyphs inside its skin) cannot
    # change the result: drop them in one numpy step before the loop.
    big = array[:max_rects]
    inside = ((big[None, :, 0] <= array[:, None, 0]) & (big[None, :, 1] <= array[:, None, 1])
              & (array[:, None, 2] <= big[None, :, 2]) & (array[:, None, 3] <= big[None, :, 3]))
    # Only an earlier (larger, or equal and first) box may swallow a later one.
    inside &= np.arange(len(big))[None, :] < np.arange(len(array))[:, None]
    keep = ~inside.any(axis=1)
    return array[keep].tolist()


def _bounding(array: np.ndarray) -> Box:
    x0, y0 = array[:, :2].min(axis=0).tolist()
    x1, y1 = array[:, 2:].max(axis=0).tolist()
    return (x0, y0, x1, y1)


def cover_rects(quads: np.ndarray, size: tuple[int, int], *, tile: int = TILE,
                max_rects: int = 16) -> list[Rect]:
    """Non-overlapping rectangles that cover every quad inside the viewport: `covering`'s
    tiles cut down to the quads inside each."""
    return covering(quads, size, tile=tile, max_rects=max_rects)[1]


def covering(quads: np.ndarray, size: tuple[int, int], *, tile: int = TILE,
             max_rects: int = 16) -> tuple[list[Rect], list[Rect]]:
    """Rectangles of `tile`-pixel tiles that cover every quad inside the viewport, and the
    same rectangles shrunk to the quads inside each.

    What a layer composite has to touch: a HUD's corners, not the window. Linear in
    the number of quads (numpy), whatever their count: each quad marks the tiles it
    touches in a grid (a 2D difference array), and runs of covered tiles become
    rectangles, rows with the same runs joined. More than `max_rects` rectangles come
    back as their bounding rectangle. Each rectangle is then cut down to the bounding
    box of what the quads put inside it: a column of buttons is copied from its first
    button's edge, not its tile's (a fifth fewer pixels for the 30-row settings screen).

    Args:
        quads: (n, k) with x, y, width, height first.
        size: (width, height) of the viewport.

    Returns:
        (tiles, tight): the tile rectangles, and each one shrunk, in the same order.
    """
    width, height = size
    boxes = pixel_boxes(quads[:, :4]) if len(quads) else np.zeros((0, 4))
    if len(boxes):
        boxes = np.clip(boxes, 0, [width, height, width, height])
        boxes = boxes[(boxes[:, 2] > boxes[:, 0]) & (boxes[:, 3] > boxes[:, 1])]
    if not len(boxes):
        return [], []
    columns, rows = -(-width // tile), -(-height // tile)
    tiles = boxes.astype(np.int64)
    tx0, ty0 = tiles[:, 0] // tile, tiles[:, 1] // tile
    tx1, ty1 = (tiles[:, 2] - 1) // tile + 1, (tiles[:, 3] - 1) // tile + 1
    marks = np.zeros((rows + 1, columns + 1), np.int32)
    np.add.at(marks, (ty0, tx0), 1)
    np.add.at(marks, (ty0, tx1), -1)
    np.add.at(marks, (ty1, tx0), -1)
    np.add.at(marks, (ty1, tx1), 1)
    covered = marks.cumsum(axis=0).cumsum(axis=1)[:rows, :columns] > 0
    rects: list[list[int]] = []  # [x0, y0, x1, y1] in tiles
    open_runs: dict[tuple[int, int], list[int]] = {}
    for row in range(rows):
        line = covered[row]
        if not line.any():
            open_runs = {}
            continue
        padded = np.concatenate([[False], line, [False]])
        edges = np.flatnonzero(padded[1:] != padded[:-1])
        runs = list(zip(edges[::2].tolist(), edges[1::2].tolist(), strict=True))
        still_open: dict[tuple[int, int], list[int]] = {}
        for run in runs:
            rect = open_runs.get(run)
            if rect is not None and rect[3] == row:
                rect[3] = row + 1
            else:
                rect = [run[0], row, run[1], row + 1]
                rects.append(rect)
            still_open[run] = rect
        open_runs = still_open
        if len(rects) > max_rects:
            break
    if len(rects) > max_rects:
        ys, xs = np.nonzero(covered)
        rects = [[int(xs.min()), int(ys.min()), int(xs.max()) + 1, int(ys.max()) + 1]]
    spans = [(x0 * tile, y0 * tile, min(width, x1 * tile), min(height, y1 * tile))
             for x0, y0, x1, y1 in rects]
    return ([(x0, y0, x1 - x0, y1 - y0) for x0, y0, x1, y1 in spans],
            _shrunk(boxes, spans))


def _shrunk(boxes: np.ndarray, rects: list[tuple[int, int, int, int]]) -> list[Rect]:
    """Each (x0, y0, x1, y1) rectangle cut to the bounding box of the boxes' parts inside
    it (every rectangle holds a part of some box: it was made of the tiles they touch)."""
    x0, y0, x1, y1 = (np.ascontiguousarray(boxes[:, i]) for i in range(4))
    shrunk: list[Rect] = []
    for left, top, right, bottom in rects:
        inside = (x0 < right) & (x1 > left) & (y0 < bottom) & (y1 > top)
        a, b = max(left, int(x0[inside].min())), max(top, int(y0[inside].min()))
        c, d = min(right, int(x1[inside].max())), min(bottom, int(y1[inside].max()))
        shrunk.append((a, b, c - a, d - b))
    return shrunk


def grown_cover(tiles: list[Rect], tight: list[Rect], damage: list[Rect]) -> list[Rect] | None:
    """`tight` (the shrunk `tiles` of `covering`) grown to hold `damage`, when each damaged
    rectangle lies inside one of the tile rectangles (a selection moved, a caption
    changed its width within its tiles); None when one does not (work it out again).
    A shrunk rectangle grows only inside its tile rectangle, so none comes to overlap."""
    grown = list(tight)
    for x, y, w, h in damage:
        for index, (tx, ty, tw, th) in enumerate(tiles):
            if tx <= x and ty <= y and x + w <= tx + tw and y + h <= ty + th:
                gx, gy, gw, gh = grown[index]
                left, top = min(gx, int(x)), min(gy, int(y))
                right = max(gx + gw, math.ceil(x + w))
                bottom = max(gy + gh, math.ceil(y + h))
                grown[index] = (left, top, right - left, bottom - top)
                break
        else:
            return None
    return grown


def quads_touching(quads: np.ndarray, rect: Rect) -> np.ndarray:
    """The quads that overlap `rect`, in their original order."""
    x, y, w, h = rect
    qx, qy = quads[:, 0], quads[:, 1]
    mask = (qx < x + w) & (qy < y + h) & (qx + quads[:, 2] > x) & (qy + quads[:, 3] > y)
    return quads[mask]


def area(rects: list[Rect]) -> float:
    """Total area of non-overlapping rectangles."""
    return math.fsum(r[2] * r[3] for r in rects)
