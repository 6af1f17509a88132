"""Quad draw lists in numpy: what the GL renderer records, composes and uploads.

A quad is one row of 17 float32 values (68 bytes), drawn as one instance:

    x, y, width, height      destination rectangle, pixels, y down
    u0, v0, u1, v1           source rectangle in atlas pixels (top-left, bottom-right)
    left, top, right, bottom 9-slice margins in source pixels (all 0: a plain stretch)
    r, g, b, a               premultiplied colour / tint
    page                     atlas page

A 9-slice is one quad: the shader maps each pixel to its slice, so a button's
skin costs one quad instead of nine. Few, larger quads matter: a software
rasteriser (llvmpipe) pays per small triangle.

Nothing here calls GL; clipping and offsetting are vectorised so that a
container of 1,000 buttons composes in well under a millisecond.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from guikit.render.base import DrawList, Rect, nine_slice_parts

QUAD_FLOATS = 17
X, Y, W, H, U0, V0, U1, V1, ML, MT, MR, MB, R, G, B, A, PAGE = range(QUAD_FLOATS)
EMPTY = np.zeros((0, QUAD_FLOATS), np.float32)
EMPTY.setflags(write=False)


class QuadList(DrawList):
    """A recorded, composable array of quads.

    Attributes:
        quads: (n, 17) float32.
        part_offsets: for a composed list, where each part starts (n_parts + 1 entries).
    """

    __slots__ = ("part_offsets", "quads")

    def __init__(self, quads: np.ndarray, part_offsets: list[int] | None = None) -> None:
        super().__init__()
        self.quads = quads
        self.part_offsets = part_offsets

    def __len__(self) -> int:
        return len(self.quads)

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


def effected_quads(quads: np.ndarray, opacity: float, dx: float, dy: float) -> np.ndarray:
    """A copy moved by (dx, dy) with its (premultiplied) colours scaled by `opacity`
    (`Renderer.effect`); the array itself when there is nothing to change."""
    if opacity == 1.0:
        return offset_quads(quads, dx, dy)
    if not len(quads):
        return quads
    changed = quads.copy()
    if dx or dy:
        changed[:, X] += dx
        changed[:, Y] += dy
    changed[:, R:A + 1] *= opacity
    return changed


class EffectedTarget:
    """A QuadTarget seen through an effect: what is added is moved and faded first."""

    __slots__ = ("effect", "inner")

    def __init__(self, inner: QuadTarget, effect: tuple[float, float, float]) -> None:
        self.inner = inner
        self.effect = effect

    def add(self, quads: np.ndarray) -> None:
        """Append quads, moved and faded."""
        self.inner.add(effected_quads(quads, *self.effect))

    def push_clip(self, rect: Rect) -> None:
        """Clip to `rect`, moved."""
        _, dx, dy = self.effect
        self.inner.push_clip((rect[0] + dx, rect[1] + dy, rect[2], rect[3]))

    def pop_clip(self) -> None:
        """Undo the last push_clip."""
        self.inner.pop_clip()


def clip_quads(quads: np.ndarray, clip: Rect) -> np.ndarray:
    """Quads cut to a clip rectangle; texture coordinates shrink in proportion.

    Quads wholly outside are dropped, quads wholly inside come back unchanged. A
    9-slice quad that the clip cuts is first split into its plain parts.
    """
    if not len(quads):
        return quads
    cx0, cy0, cw, ch = clip
    cx1, cy1 = cx0 + cw, cy0 + ch
    x0 = quads[:, X]
    y0 = quads[:, Y]
    x1 = x0 + quads[:, W]
    y1 = y0 + quads[:, H]
    inside = (x0 >= cx0) & (y0 >= cy0) & (x1 <= cx1) & (y1 <= cy1)
    if inside.all():
        return quads
    outside = (x1 <= cx0) | (y1 <= cy0) | (x0 >= cx1) | (y0 >= cy1)
    cut = ~inside & ~outside
    sliced = cut & (quads[:, ML:MB + 1].sum(axis=1) > 0)
    if sliced.any():
        # Each cut 9-slice becomes its parts where it stood: painter's order is kept, so
        # a button's caption stays above its skin.
        pieces = []
        start = 0
        for index in np.flatnonzero(sliced).tolist():
            pieces.append(quads[start:index][~outside[start:index]])
            pieces.append(split_slices(quads[index:index + 1]))
            start = index + 1
        pieces.append(quads[start:][~outside[start:]])
        return clip_quads(np.concatenate(pieces), clip)
    out = quads[~outside].copy()
    if not len(out):
        return EMPTY
    ox0, oy0, ow, oh = out[:, X].copy(), out[:, Y].copy(), out[:, W].copy(), out[:, H].copy()
    kx0 = np.maximum(ox0, cx0)
    ky0 = np.maximum(oy0, cy0)
    kx1 = np.minimum(ox0 + ow, cx1)
    ky1 = np.minimum(oy0 + oh, cy1)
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


def split_slices(quads: np.ndarray) -> np.ndarray:
    """9-slice quads as up to nine plain quads each (for clipping)."""
    rows = []
    for quad in quads:
        u0, v0, u1, v1 = (float(v) for v in quad[U0:V1 + 1])
        ml, mt, mr, mb = (round(float(m)) for m in quad[ML:MB + 1])
        margins = (ml, mt, mr, mb)
        x, y, w, h = (float(v) for v in quad[X:H + 1])
        rect = (x, y, w, h)
        for (sx, sy, sw, sh), dst in nine_slice_parts((u1 - u0, v1 - v0), rect, margins):
            row = quad.copy()
            row[X:H + 1] = dst
            row[U0:V1 + 1] = (u0 + sx, v0 + sy, u0 + sx + sw, v0 + sy + sh)
            row[ML:MB + 1] = 0.0
            rows.append(row)
    return np.array(rows, np.float32).reshape(-1, QUAD_FLOATS)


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
        # Arrays; the GL renderer's frame target also keeps (list, version, dx, dy) replays.
        self.chunks: list[Any] = []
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
        # (A plain loop: this runs for every re-recorded widget, a label changing each frame.)
        for i in changed:
            part = parts[i]
            if (0 if part is None else len(part.quads)) != offsets[i + 1] - offsets[i]:
                break
        else:
            if changed:
                quads = previous.quads
                if not quads.flags.writeable:
                    quads = quads.copy()
                rows = []
                for i in changed:
                    part = parts[i]
                    start, stop = offsets[i], offsets[i + 1]
                    if part is not None and stop > start:
                        quads[start:stop] = part.quads
                        rows.append((start, stop))
                previous.quads = quads
                previous.note_patch(rows)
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
