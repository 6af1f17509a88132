"""A software renderer: the same widgets, drawn with numpy instead of OpenGL.

For pygame games that do not use OpenGL (see `guikit.backends.pygame`) and for
tests that have no GL context. It rasterises the `Renderer` primitives the way
`GLRenderer`'s shader and blending do (`guikit.render.software.raster`), so the
same menu comes out the same to within rounding.

Retained, like the GL renderer: the canvas keeps what it shows, and a frame
repaints only where it changed (`guikit.render.software.display` finds where).
Draw lists replayed at the top of the frame are kept by reference, so a frame in
which nothing changed costs an identity check per list; a frame in which a slider
moved clears the rectangles its old and new thumb cover and redraws, clipped to
them, only the commands that touch them. `version` changes with every frame that
drew something, and `damage` says where, so a pygame overlay blits only that.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from guikit.render.base import CommandList, DrawList, Rect, Renderer, effected_command
from guikit.render.damage import TILE, cover_rects, merge_boxes
from guikit.render.software.display import Display, Replay, shift_command
from guikit.render.software.raster import ORDERS, Rasteriser, Span, clip_span
from guikit.theme import WHITE

if TYPE_CHECKING:
    from guikit.resources import Picture
    from guikit.text.font import Font
    from guikit.theme import Color, Theme

# Damage rectangles a frame repaints at most (more are merged into their bounding box).
MAX_DAMAGE_RECTS = 8
# Boxes closer than this (pixels) are repainted as one rectangle.
DAMAGE_SLACK = 4.0
# Damage over more than this share of the canvas repaints all of it.
REPAINT_ALL_SHARE = 0.5
# The cover an overlay blits: commands' boxes merged into at most this many rectangles
# (boxes closer than COVER_SLACK pixels join); more fall back to 32-pixel tiles.
COVER_RECTS = 32
COVER_SLACK = 8.0


@dataclass
class SoftwareStats:
    """What the last frame cost (reset by `begin_frame`).

    Attributes:
        quads: commands rasterised (0 on a frame that was the same as the last).
        skipped: 1 when the frame equalled the last one and nothing was drawn.
        commands: drawing commands the frame shows.
        repainted_pixels: canvas pixels cleared and drawn again.
        damage_rects: rectangles repainted (0 for none, or for a whole repaint).
    """

    quads: int = 0
    skipped: int = 0
    commands: int = 0
    repainted_pixels: int = 0
    damage_rects: int = 0


class SoftwareRenderer(Renderer):
    """Draws widgets into a uint8 numpy canvas, premultiplied like a GL framebuffer.

    Each frame: `begin_frame(width, height)`, draw, `end_frame()`; then
    `read_pixels()` holds the frame over a transparent background, and `damage` the
    rectangles that changed since the last frame. Given a `target` array,
    `begin_frame` draws over that array instead (a game frame you rendered
    yourself), with no caching.

    Args:
        theme: the widgets' theme (guikit's default theme if None).
        channel_order: the byte order of the canvas: "RGBA", or "BGRA" (what a
            little-endian pygame display surface holds). `read_pixels()` and targets
            are RGBA either way.

    Raises:
        ValueError: for another channel order.
    """

    def __init__(self, theme: Theme | None = None, *, channel_order: str = "RGBA") -> None:
        super().__init__(theme)
        self._raster = Rasteriser(channel_order)
        self._display = Display(self._raster)
        self._size = (1, 1)
        self._canvas = np.zeros((1, 1, 4), np.uint8)
        self._target: np.ndarray | None = None
        self._queue: list[Any] = []
        self._in_frame = False
        self._stats = SoftwareStats()
        self.version = 0
        self._damage: list[tuple[int, int, int, int]] = []
        self._cover: list[tuple[int, int, int, int]] | None = None
        self._box: tuple[int, int, int, int] | None = None

    # -- frame ----------------------------------------------------------------------------

    @property
    def size(self) -> tuple[int, int]:
        """(width, height) given to `begin_frame`."""
        return self._size

    @property
    def channel_order(self) -> str:
        """The canvas's byte order, "RGBA" or "BGRA"; setting another one redraws all."""
        return self._raster.order

    @channel_order.setter
    def channel_order(self, order: str) -> None:
        if order != self._raster.order:
            self._raster = Rasteriser(order)
            self._display = Display(self._raster)
            self._canvas = np.zeros((1, 1, 4), np.uint8)
            self._box = None
            self._cover = None

    @property
    def stats(self) -> SoftwareStats:
        """Counts for the frame in progress, or the last one after `end_frame`."""
        return self._stats

    @property
    def canvas(self) -> np.ndarray:
        """The renderer's own canvas (height, width, 4) uint8, premultiplied, in
        `channel_order`; do not write it."""
        return self._canvas

    @property
    def damage(self) -> list[tuple[int, int, int, int]]:
        """(x, y, width, height) of the canvas rectangles the last frame repainted (the
        whole canvas after a resize); empty when nothing changed."""
        return self._damage

    @property
    def cover(self) -> list[tuple[int, int, int, int]]:
        """(x, y, width, height) rectangles, none overlapping, holding every pixel the
        canvas has drawn on: what an overlay must put on screen (a little more)."""
        if self._cover is None:
            self._cover = cover_of(self._display.all_boxes(), self._size)
        return self._cover

    @property
    def drawn_box(self) -> tuple[int, int, int, int] | None:
        """(left, top, right, bottom) of the canvas pixels drawn on, or None for none."""
        if self._box is None:
            boxes = self._display.all_boxes()
            if len(boxes):
                self._box = (int(boxes[:, 0].min()), int(boxes[:, 1].min()),
                             int(boxes[:, 2].max()), int(boxes[:, 3].max()))
        return self._box

    def begin_frame(self, width: int, height: int, *, target: np.ndarray | None = None) -> None:
        """Start a frame of `width` x `height` pixels.

        Args:
            width: frame width in pixels.
            height: frame height in pixels.
            target: an RGBA uint8 array (height, width, 4) to draw over, in place,
                treated as premultiplied as a GL framebuffer is; None draws into
                the renderer's own canvas.

        Raises:
            ValueError: for a size that is not positive or a target of another shape.
        """
        if width <= 0 or height <= 0:
            raise ValueError(f"frame size must be positive, got {width}x{height}")
        if target is not None and (target.dtype != np.uint8 or target.shape != (height, width, 4)):
            raise ValueError(f"the target must be a uint8 array of shape ({height}, {width}, 4), "
                             f"got {target.dtype} {target.shape}")
        self._size = (int(width), int(height))
        self._target = target
        self._queue = []
        self._in_frame = True
        self._stats = SoftwareStats()
        self._damage = []
        if target is None and self._canvas.shape[:2] != (height, width):
            self._canvas = np.zeros((height, width, 4), np.uint8)
            self._display.forget()
            self._box = None

    def end_frame(self) -> None:
        """Draw what the frame queued.

        Raises:
            RuntimeError: when a recording is still open.
        """
        self.flush()
        self._in_frame = False
        if self._recordings:
            raise RuntimeError("end_frame() while a recording is still open")

    def flush(self) -> None:
        """Rasterise what is queued.

        Drawing into a target happens at once. The own canvas is repainted where the
        frame differs from what it shows: nowhere when nothing changed.
        """
        if self._target is not None:
            queue, self._queue = self._queue, []
            self._draw_all(self._target, _expand(queue), Rasteriser("RGBA")
                           if self._raster.order != "RGBA" else self._raster)
            return
        drawn = self._raster.commands_drawn
        damage = self._display.update(self._queue, self._size)
        self._stats.commands = sum(len(run.raw) for run in self._display.runs)
        if damage is not None and not len(damage):
            self._stats.skipped = 1
            return
        self._stats.skipped = 0
        self._repaint(damage)
        self._stats.quads += self._raster.commands_drawn - drawn
        self._box = None
        if self._cover is not None and not _inside(self._damage, self._cover):
            self._cover = None  # else what changed lies inside the cover: it stays
        self.version += 1

    def _repaint(self, damage: np.ndarray | None) -> None:
        width, height = self._size
        rects = None
        if damage is not None:
            boxes = merge_boxes(damage, MAX_DAMAGE_RECTS, slack=DAMAGE_SLACK)
            rects = [tuple(int(v) for v in box) for box in boxes]
            area = sum((x1 - x0) * (y1 - y0) for x0, y0, x1, y1 in rects)
            if area > REPAINT_ALL_SHARE * width * height:
                rects = None
        if rects is None:
            self._repaint_all()
            return
        canvas = self._canvas
        for x0, y0, x1, y1 in rects:
            canvas[y0:y1, x0:x1] = 0
            self._draw_touching((x0, x1, y0, y1))
        self._damage = [(x0, y0, x1 - x0, y1 - y0) for x0, y0, x1, y1 in rects]
        self._stats.damage_rects = len(rects)
        self._stats.repainted_pixels = sum(w * h for _, _, w, h in self._damage)

    def _repaint_all(self) -> None:
        canvas = self._canvas
        canvas[...] = 0
        self._cover = None
        draw = self._raster.draw
        for run in self._display.runs:
            live = np.flatnonzero((run.boxes[:, 2] > run.boxes[:, 0])
                                  & (run.boxes[:, 3] > run.boxes[:, 1]))
            commands, clips = run.commands, run.clips
            for index in live.tolist():
                draw(canvas, commands[index], clips[index])
        width, height = self._size
        self._damage = [(0, 0, width, height)]
        self._stats.repainted_pixels = width * height

    def _draw_touching(self, span: Span) -> None:
        """Redraw, clipped to `span`, every command whose box overlaps it."""
        c0, c1, r0, r1 = span
        draw = self._raster.draw
        canvas = self._canvas
        for run in self._display.runs:
            boxes = run.boxes
            hits = np.flatnonzero((boxes[:, 0] < c1) & (boxes[:, 2] > c0)
                                  & (boxes[:, 1] < r1) & (boxes[:, 3] > r0))
            commands, clips = run.commands, run.clips
            for index in hits.tolist():
                clip = clips[index]
                if clip is not None:
                    clip = (max(clip[0], c0), min(clip[1], c1), max(clip[2], r0),
                            min(clip[3], r1))
                else:
                    clip = span
                draw(canvas, commands[index], clip)

    def _draw_all(self, canvas: np.ndarray, commands: list[tuple[Any, ...]],
                  raster: Rasteriser) -> None:
        """Draw commands over a canvas in order, following their clips (no caching)."""
        clips: list[Span] = []
        drawn = raster.commands_drawn
        for command in commands:
            kind = command[0]
            if kind == "clip":
                span = clip_span(command[1])
                if clips:
                    top = clips[-1]
                    span = (max(span[0], top[0]), min(span[1], top[1]),
                            max(span[2], top[2]), min(span[3], top[3]))
                clips.append(span)
            elif kind == "unclip":
                if not clips:
                    raise RuntimeError("pop_clip() without push_clip()")
                clips.pop()
            else:
                raster.draw(canvas, command, clips[-1] if clips else None)
        self._stats.commands += len(commands)
        self._stats.quads += raster.commands_drawn - drawn

    def read_pixels(self) -> np.ndarray:
        """A copy of the frame: (height, width, 4) uint8, premultiplied RGBA, row 0 on top."""
        if self._target is None and self._in_frame:
            self.flush()
        if self._target is not None:
            return self._target.copy()
        if self._raster.order == "RGBA":
            return self._canvas.copy()
        return np.ascontiguousarray(self._canvas[..., list(ORDERS[self._raster.order])])

    def release(self) -> None:
        """Drop the canvas and caches (there is nothing else to free)."""
        self._canvas = np.zeros((1, 1, 4), np.uint8)
        self._display.forget()
        self._box = None
        self._cover = None
        self._raster.clear_caches()

    # -- the primitives queue commands; flush rasterises them --------------------------------

    def _draw_fill(self, rect: Rect, color: Color) -> None:
        self._queue.append(("fill", rect, color))

    def _draw_image(self, image: Picture, rect: Rect, source: Rect | None, tint: Color) -> None:
        self._queue.append(("image", image, rect, source, tint))

    def _draw_text(
        self, text: str, position: tuple[float, float], font: Font, size: int, color: Color
    ) -> None:
        self._queue.append(("text", text, position, font, size, color))

    def _push_clip(self, rect: Rect) -> None:
        self._queue.append(("clip", rect))

    def _pop_clip(self) -> None:
        self._queue.append(("unclip",))

    # -- 9-slices are one command (and one cached tile) -------------------------------------

    def nine_slice(
        self,
        image: Picture,
        rect: Rect,
        margins: tuple[int, int, int, int],
        *,
        tint: Color = WHITE,
    ) -> None:
        """A 9-slice quad, kept whole so that it is rasterised once per size and position."""
        command: tuple[Any, ...] = ("nine", image, rect, margins, tint)
        if self._effect is not None:
            command = effected_command(command, self._effect)
        if self._recordings:
            self._recordings[-1].commands.append(command)
        else:
            self._queue.append(command)

    # -- retained drawing: top-level replays are kept by reference --------------------------

    def replay(self, drawing: DrawList | None, offset: tuple[float, float] = (0.0, 0.0)) -> None:
        """Draw a recorded list, moved by `offset`: into the open recording, or into the
        frame by reference (a list that did not change is not looked at again)."""
        if drawing is None:
            return
        if not isinstance(drawing, CommandList):
            raise TypeError(f"{type(self).__name__} cannot replay a {type(drawing).__name__}")
        dx, dy = offset
        effect = self._effect
        if effect is not None and effect[0] == 1.0:
            # A move alone: the list is still kept by reference, at the sum of offsets.
            dx, dy, effect = dx + effect[1], dy + effect[2], None
        if effect is not None:
            faded = [effected_command(shift_command(command, dx, dy), effect)
                     for command in drawing.commands]
            (self._recordings[-1].commands if self._recordings else self._queue).extend(faded)
        elif self._recordings:
            self._recordings[-1].commands.extend(
                shift_command(command, dx, dy) for command in drawing.commands)
        elif len(drawing):
            self._queue.append(Replay(drawing, float(dx), float(dy)))


def cover_of(boxes: np.ndarray, size: tuple[int, int]) -> list[tuple[int, int, int, int]]:
    """Non-overlapping (x, y, w, h) rectangles holding every (x0, y0, x1, y1) box: the boxes
    merged, tight around a screen of widgets; for boxes too many or too scattered for
    that, the 32-pixel tiles they touch."""
    if not len(boxes):
        return []
    merged = merge_boxes(boxes, COVER_RECTS, slack=COVER_SLACK)
    rects = [(int(x0), int(y0), int(x1 - x0), int(y1 - y0)) for x0, y0, x1, y1 in merged]
    if len(rects) == 1 and len(boxes) > 1:
        xywh = np.stack([boxes[:, 0], boxes[:, 1], boxes[:, 2] - boxes[:, 0],
                         boxes[:, 3] - boxes[:, 1]], axis=1)
        tiles = [(int(x), int(y), int(w), int(h)) for x, y, w, h in
                 cover_rects(xywh, size, tile=TILE)]
        if sum(w * h for *_, w, h in tiles) < rects[0][2] * rects[0][3]:
            return tiles
    return rects


def _inside(rects: list[tuple[int, int, int, int]], cover: list[tuple[int, int, int, int]]
            ) -> bool:
    """Whether every (x, y, w, h) rectangle lies inside one of the cover rectangles."""
    return all(any(c[0] <= r[0] and c[1] <= r[1] and r[0] + r[2] <= c[0] + c[2]
                   and r[1] + r[3] <= c[1] + c[3] for c in cover) for r in rects)


def _expand(queue: list[Any]) -> list[tuple[Any, ...]]:
    """The frame's commands with top-level replays expanded, in canvas coordinates."""
    commands: list[tuple[Any, ...]] = []
    for item in queue:
        if isinstance(item, Replay):
            commands.extend(shift_command(c, item.dx, item.dy) for c in item.drawing.commands)
        else:
            commands.append(item)
    return commands


__all__ = ["SoftwareRenderer", "SoftwareStats"]
