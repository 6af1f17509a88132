"""Quad draw lists in numpy: what the GL renderer records, composes and uploads.

A quad is one row of 13 float32 values (52 bytes), drawn as one instance:

    x, y, width, height      destination rectangle, pixels, y down
    u0, v0, u1, v1           source rectangle in atlas pixels (top-left, bottom-right)
    r, g, b, a               premultiplied colour / tint
    texture                  kind + 2 * page: kind 0 = RGBA skin atlas, 1 = glyph coverage

Nothing here calls GL; clipping and offsetting are vectorised so that a
container of 1,000 buttons composes in well under a millisecond.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from guikit.render.base import DrawList, Rect

QUAD_FLOATS = 13
X, Y, W, H, U0, V0, U1, V1, R, G, B, A, TEX = range(QUAD_FLOATS)
EMPTY = np.zeros((0, QUAD_FLOATS), np.float32)
EMPTY.setflags(write=False)


class QuadList(DrawList):
    """A recorded, composable array of quads.

    Attributes:
        quads: (n, 13) float32.
        part_offsets: for a composed list, where each part starts (n_parts + 1 entries).
    """

    __slots__ = ("part_offsets", "quads")

    def __init__(self, quads: np.ndarray, part_offsets: list[int] | None = None) -> None:
        super().__init__()
        self.quads = quads
        self.part_offsets = part_offsets

    def __len__(self) -> int:
        return int(self.quads.shape[0])

    def __repr__(self) -> str:
        return f"<QuadList {len(self)} quads v{self.version}>"


def offset_quads(quads: np.ndarray, dx: float, dy: float) -> np.ndarray:
    """A copy moved by (dx, dy), or the array itself when there is nothing to move."""
    if not (dx or dy) or not len(quads):
        return quads
    moved = quads.copy()
    moved[:, X] += dx
    moved[:, Y] += dy
    return moved


def clip_quads(quads: np.ndarray, clip: Rect) -> np.ndarray:
    """Quads cut to a clip rectangle; texture coordinates shrink in proportion.

    Quads wholly outside are dropped, quads wholly inside come back unchanged.
    """
    if not len(quads):
        return quads
    cx0, cy0, cw, ch = clip
    cx1, cy1 = cx0 + cw, cy0 + ch
    x0 = quads[:, X]
    y0 = quads[:, Y]
    x1 = x0 + quads[:, W]
    y1 = y0 + quads[:, H]
    if x0.min() >= cx0 and y0.min() >= cy0 and x1.max() <= cx1 and y1.max() <= cy1:
        return quads
    nx0 = np.maximum(x0, cx0)
    ny0 = np.maximum(y0, cy0)
    nx1 = np.minimum(x1, cx1)
    ny1 = np.minimum(y1, cy1)
    keep = (nx1 > nx0) & (ny1 > ny0)
    out = quads[keep].copy()
    if not len(out):
        return EMPTY
    ox0, oy0, ow, oh = x0[keep], y0[keep], quads[keep, W], quads[keep, H]
    kx0, ky0, kx1, ky1 = nx0[keep], ny0[keep], nx1[keep], ny1[keep]
    du = out[:, U1] - out[:, U0]
    dv = out[:, V1] - out[:, V0]
    u0, v0 = out[:, U0].copy(), out[:, V0].copy()
    out[:, U0] = u0 + du * (kx0 - ox0) / ow
    out[:, U1] = u0 + du * (kx1 - ox0) / ow
    out[:, V0] = v0 + dv * (ky0 - oy0) / oh
    out[:, V1] = v0 + dv * (ky1 - oy0) / oh
    out[:, X] = kx0
    out[:, Y] = ky0
    out[:, W] = kx1 - kx0
    out[:, H] = ky1 - ky0
    return out


def intersect(a: Rect, b: Rect) -> Rect:
    """The overlap of two rectangles (zero-sized when they do not overlap)."""
    x0 = max(a[0], b[0])
    y0 = max(a[1], b[1])
    x1 = min(a[0] + a[2], b[0] + b[2])
    y1 = min(a[1] + a[3], b[1] + b[3])
    return (x0, y0, max(0.0, x1 - x0), max(0.0, y1 - y0))


class QuadTarget:
    """Where commands go: a recording or the frame; gathers arrays in order, clips them."""

    __slots__ = ("chunks", "clips")

    def __init__(self) -> None:
        self.chunks: list[np.ndarray] = []
        self.clips: list[Rect] = []

    def add(self, quads: np.ndarray) -> None:
        """Append quads (clipped to the current clip rectangle)."""
        if self.clips:
            quads = clip_quads(quads, self.clips[-1])
        if len(quads):
            self.chunks.append(quads)

    def push_clip(self, rect: Rect) -> None:
        """Clip what follows to `rect`, within the current clip."""
        self.clips.append(intersect(self.clips[-1], rect) if self.clips else rect)

    def pop_clip(self) -> None:
        """Undo the last push_clip.

        Raises:
            RuntimeError: when no clip is in force.
        """
        if not self.clips:
            raise RuntimeError("pop_clip() without push_clip()")
        self.clips.pop()

    def take(self) -> np.ndarray:
        """Everything added, as one array; the target is empty afterwards."""
        chunks, self.chunks = self.chunks, []
        if not chunks:
            return EMPTY
        if len(chunks) == 1:
            return chunks[0]
        return np.concatenate(chunks)


def compose_quads(
    parts: Sequence[QuadList | None],
    previous: QuadList | None = None,
    changed: Sequence[int] | None = None,
) -> QuadList:
    """Join parts into one list, reusing `previous` in place when only sizes-preserving
    parts changed (the common case: a selection moved)."""
    if previous is not None and changed is not None and previous.part_offsets is not None \
            and len(previous.part_offsets) == len(parts) + 1:
        offsets = previous.part_offsets
        if all(
            len(parts[i] or ()) == offsets[i + 1] - offsets[i] for i in changed
        ):
            if changed:
                quads = previous.quads
                if not quads.flags.writeable:
                    quads = quads.copy()
                for i in changed:
                    part = parts[i]
                    if part is not None and len(part):
                        quads[offsets[i]:offsets[i + 1]] = part.quads
                previous.quads = quads
                previous.version += 1
            return previous
    arrays = []
    offsets = [0]
    for part in parts:
        if part is not None and len(part):
            arrays.append(part.quads)
        offsets.append(offsets[-1] + (len(part) if part is not None else 0))
    if not arrays:
        quads = EMPTY
    elif len(arrays) == 1:
        quads = arrays[0].copy()
    else:
        quads = np.concatenate(arrays)
    return QuadList(quads, offsets)
