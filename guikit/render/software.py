"""A software renderer: the same widgets, drawn with numpy instead of OpenGL.

For pygame games that do not use OpenGL (see `guikit.backends.pygame`) and for
tests that have no GL context. It implements the `Renderer` primitives the way
`GLRenderer`'s shader and blending do, so the same menu comes out the same to
within rounding:

* a quad covers the pixels whose centres lie inside it (GL's rasterisation rule);
* images are sampled bilinearly at the pixel centre, clamped to their edge (the
  GL atlas repeats each image's edge pixels around it); glyph coverage is
  sampled the same way with empty pixels around it (the glyph atlas's padding);
* colours are premultiplied and blended ONE, ONE_MINUS_SRC_ALPHA into an 8-bit
  RGBA canvas, quantised after every quad as an 8-bit framebuffer is;
* glyphs come from the same FreeType rasterisation and layout (guikit.text).

Retained: a frame whose commands equal the last frame's is not drawn again;
the canvas already holds it, and `version` stays the same, so a pygame overlay
can skip its conversion too.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from guikit.render.base import Rect, Renderer, nine_slice_parts
from guikit.render.quads import intersect
from guikit.theme import WHITE

if TYPE_CHECKING:
    from guikit.resources import Image
    from guikit.text.font import Font
    from guikit.theme import Color, Theme

_CLAMP, _ZERO = "clamp", "zero"
_TILE_CACHE_LIMIT = 256
_TILE_CACHE_BYTES = 64 * 1024 * 1024


@dataclass
class SoftwareStats:
    """What the last frame cost (reset by `begin_frame`).

    Attributes:
        quads: quads rasterised (0 on a frame that was the same as the last).
        skipped: 1 when the frame equalled the last one and was not redrawn.
        commands: drawing commands the frame queued.
    """

    quads: int = 0
    skipped: int = 0
    commands: int = 0


class SoftwareRenderer(Renderer):
    """Draws widgets into an RGBA uint8 numpy array, premultiplied like a GL framebuffer.

    Each frame: `begin_frame(width, height)`, draw, `end_frame()`; then
    `read_pixels()` (or `canvas`) holds the frame over a transparent background.
    Given a `target` array, `begin_frame` draws over that array instead (a game
    frame you rendered yourself), with no caching.

    Args:
        theme: the widgets' theme (guikit's default theme if None).
    """

    def __init__(self, theme: Theme | None = None) -> None:
        super().__init__(theme)
        self._size = (1, 1)
        self._canvas = np.zeros((1, 1, 4), np.uint8)
        self._target: np.ndarray | None = None
        self._queue: list[tuple[Any, ...]] = []
        self._drawn: list[tuple[Any, ...]] | None = None  # what the canvas holds
        self._clips: list[Rect] = []
        self._in_frame = False
        self._stats = SoftwareStats()
        self.version = 0
        self._premultiplied: dict[int, np.ndarray] = {}
        self._tiles: dict[tuple[Any, ...], np.ndarray] = {}
        self._tile_bytes = 0
        self._box: tuple[int, int, int, int] | None = None  # what the canvas has drawn on

    # -- frame ----------------------------------------------------------------------------

    @property
    def size(self) -> tuple[int, int]:
        """(width, height) given to `begin_frame`."""
        return self._size

    @property
    def stats(self) -> SoftwareStats:
        """Counts for the frame in progress, or the last one after `end_frame`."""
        return self._stats

    @property
    def drawn_box(self) -> tuple[int, int, int, int] | None:
        """(left, top, right, bottom) of the canvas pixels drawn on, or None for none."""
        return self._box

    @property
    def canvas(self) -> np.ndarray:
        """The renderer's own canvas (height, width, 4) uint8, premultiplied; do not write it."""
        return self._canvas

    def begin_frame(self, width: int, height: int, *, target: np.ndarray | None = None) -> None:
        """Start a frame of `width` x `height` pixels.

        Args:
            width: frame width in pixels.
            height: frame height in pixels.
            target: an RGBA uint8 array (height, width, 4) to draw over, in place,
                treated as premultiplied as a GL framebuffer is; None draws into
                the renderer's own canvas, cleared to transparent.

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
        self._clips = []
        self._in_frame = True
        self._stats = SoftwareStats()
        if target is None and self._canvas.shape[:2] != (height, width):
            self._canvas = np.zeros((height, width, 4), np.uint8)
            self._drawn = None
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

        Drawing into a target happens at once. The own canvas is redrawn from
        scratch, and only when the frame's commands differ from those it holds.
        """
        if self._target is not None:
            queue, self._queue = self._queue, []
            self._stats.commands += len(queue)
            self._rasterise(queue, self._target)
            return
        self._stats.commands = len(self._queue)
        if self._drawn == self._queue:
            self._stats.skipped = 1
            return
        if self._box is not None:
            left, top, right, bottom = self._box
            self._canvas[top:bottom, left:right] = 0
            self._box = None
        self._rasterise(self._queue, self._canvas)
        self._drawn = list(self._queue)
        self._stats.skipped = 0
        self.version += 1

    def read_pixels(self) -> np.ndarray:
        """A copy of the frame: (height, width, 4) uint8, premultiplied RGBA, row 0 on top."""
        if self._target is None and self._in_frame:
            self.flush()
        return (self._target if self._target is not None else self._canvas).copy()

    def release(self) -> None:
        """Drop the canvas and caches (there is nothing else to free)."""
        self._canvas = np.zeros((1, 1, 4), np.uint8)
        self._drawn = None
        self._box = None
        self._premultiplied.clear()
        self._tiles.clear()
        self._tile_bytes = 0

    # -- the primitives queue commands; flush rasterises them --------------------------------

    def _draw_fill(self, rect: Rect, color: Color) -> None:
        self._queue.append(("fill", rect, color))

    def _draw_image(self, image: Image, rect: Rect, source: Rect | None, tint: Color) -> None:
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
        image: Image,
        rect: Rect,
        margins: tuple[int, int, int, int],
        *,
        tint: Color = WHITE,
    ) -> None:
        """A 9-slice quad, kept whole so that it is rasterised once per size and position."""
        command = ("nine", image, rect, margins, tint)
        if self._recordings:
            self._recordings[-1].commands.append(command)
        else:
            self._queue.append(command)

    def _replay_command(self, command: tuple[Any, ...], dx: float, dy: float) -> None:
        if command[0] != "nine":
            super()._replay_command(command, dx, dy)
            return
        _, image, (x, y, w, h), margins, tint = command
        self.nine_slice(image, (x + dx, y + dy, w, h), margins, tint=tint)

    # -- rasterising ----------------------------------------------------------------------

    def _rasterise(self, commands: list[tuple[Any, ...]], canvas: np.ndarray) -> None:
        clips: list[Rect] = []
        for command in commands:
            kind = command[0]
            clip = clips[-1] if clips else None
            if kind == "fill":
                self._fill(canvas, command[1], _premultiply(command[2]), clip)
            elif kind == "image":
                _, image, rect, source, tint = command
                texels = self._premultiplied_pixels(image)
                src = source if source is not None else (0, 0, image.width, image.height)
                self._quad(canvas, texels, _CLAMP, rect, src, _premultiply(tint), clip)
            elif kind == "nine":
                _, image, rect, margins, tint = command
                tile = self._nine_tile(image, rect, margins)
                self._blend_tile(canvas, tile, rect, _premultiply(tint), clip)
            elif kind == "text":
                _, text, (x, y), font, size, color = command
                tile = self._text_tile(text, x, y, font, size)
                rgba = _premultiply(color)
                self._blend_tile(canvas, tile, (x, y, 0.0, 0.0), rgba, clip)
                colour = self._text_tile(text, x, y, font, size, colour=True)
                if colour.size:  # emoji: their own colours, faded by the text's alpha
                    self._blend_tile(canvas, colour, (x, y, 0.0, 0.0), (rgba[3],) * 4, clip)
            elif kind == "clip":
                clips.append(intersect(clips[-1], command[1]) if clips else command[1])
            elif kind == "unclip":
                if not clips:
                    raise RuntimeError("pop_clip() without push_clip()")
                clips.pop()

    def _premultiplied_pixels(self, image: Image) -> np.ndarray:
        texels = self._premultiplied.get(image.key)
        if texels is None:
            texels = image.premultiplied().astype(np.float32) / 255.0
            self._premultiplied[image.key] = texels
        return texels

    # -- tiles: a whole 9-slice or text rasterised once, then blended as one ---------------------

    def _cached_tile(self, key: tuple[Any, ...], build: Any) -> np.ndarray:
        tile = self._tiles.pop(key, None)
        if tile is None:
            tile = build()
            self._tile_bytes += tile.nbytes
            # Least recently used first out, by count and by memory (animated sizes and
            # positions would otherwise fill the cache with tiles that never come back).
            while self._tiles and (len(self._tiles) >= _TILE_CACHE_LIMIT
                                   or self._tile_bytes > _TILE_CACHE_BYTES):
                self._tile_bytes -= self._tiles.pop(next(iter(self._tiles))).nbytes
        self._tiles[key] = tile  # most recently used last
        return tile

    def _nine_tile(self, image: Image, rect: Rect, margins: tuple[int, int, int, int]
                   ) -> np.ndarray:
        """The 9-slice drawn at its fractional offset into a tile whose (0, 0) is the
        pixel (floor(x), floor(y)); untinted, premultiplied, float."""
        x, y, w, h = rect
        fx, fy = x - math.floor(x), y - math.floor(y)

        def build() -> np.ndarray:
            texels = self._premultiplied_pixels(image)
            tile = np.zeros((max(_first_row(fy + h), 0), max(_first_column(fx + w), 0), 4),
                            np.float32)
            for source, part in nine_slice_parts(image.size, (fx, fy, w, h), margins):
                _paint(tile, texels, _CLAMP, part, source)
            return tile

        return self._cached_tile(("nine", image.key, w, h, margins, fx, fy), build)

    def _text_tile(self, text: str, x: float, y: float, font: Font, size: int, *,
                   colour: bool = False) -> np.ndarray:
        """The text's coverage at its fractional offset, in a tile whose (0, 0) is the
        pixel (floor(x), floor(y)); overlapping glyphs combine as blending them would.
        With `colour`, the premultiplied RGBA of its colour glyphs (emoji) instead, in a
        tile of their own (empty when it has none)."""
        fx, fy = x - math.floor(x), y - math.floor(y)

        def build() -> np.ndarray:
            glyphs = [glyph for glyph in font.layout(text, size).glyphs
                      if glyph.color == colour]
            channels = 4 if colour else 1
            if not glyphs:
                return np.zeros((0, 0, channels), np.float32)
            width = max(_first_column(fx + g.x + g.width) for g in glyphs)
            height = max(_first_row(fy + g.y + g.height) for g in glyphs)
            tile = np.zeros((max(height, 0), max(width, 0), channels), np.float32)
            for glyph in glyphs:
                texels = glyph.bitmap().pixels.astype(np.float32) / 255.0
                if not colour:
                    texels = texels[..., None]
                _paint(tile, texels, _ZERO, (fx + glyph.x, fy + glyph.y, glyph.width,
                                             glyph.height), (0, 0, glyph.width, glyph.height))
            return tile

        kind = "colour-text" if colour else "text"
        return self._cached_tile((kind, font.uid, size, text, fx, fy), build)

    def _blend_tile(self, canvas: np.ndarray, tile: np.ndarray, rect: Rect,
                    rgba: tuple[float, ...], clip: Rect | None) -> None:
        """Blend a tile, times `rgba`, with its (0, 0) at (floor(x), floor(y))."""
        left, top = math.floor(rect[0]), math.floor(rect[1])
        height, width = tile.shape[:2]
        c0, c1, r0, r1 = left, left + width, top, top + height
        if clip is not None:
            cx, cy, cw, ch = clip
            c0, c1 = max(c0, _first_column(cx)), min(c1, _first_column(cx + cw))
            r0, r1 = max(r0, _first_row(cy)), min(r1, _first_row(cy + ch))
        canvas_height, canvas_width = canvas.shape[:2]
        c0, r0, c1, r1 = max(c0, 0), max(r0, 0), min(c1, canvas_width), min(r1, canvas_height)
        if c0 >= c1 or r0 >= r1:
            return
        part = tile[r0 - top:r1 - top, c0 - left:c1 - left]
        self._blend_into(canvas, (c0, c1, r0, r1), part * np.array(rgba, np.float32))

    # -- single quads -----------------------------------------------------------------------

    def _pixel_span(self, rect: Rect, clip: Rect | None) -> tuple[int, int, int, int] | None:
        """Columns [c0, c1) and rows [r0, r1) whose centres are inside rect (and clip)."""
        return _span(rect, clip, self._size)

    def _fill(self, canvas: np.ndarray, rect: Rect, rgba: tuple[float, ...],
              clip: Rect | None) -> None:
        span = self._pixel_span(rect, clip)
        if span is None:
            return
        c0, c1, r0, r1 = span
        source = np.broadcast_to(np.array(rgba, np.float32), (r1 - r0, c1 - c0, 4))
        self._blend_into(canvas, span, source)

    def _quad(self, canvas: np.ndarray, texels: np.ndarray, border: str, rect: Rect,
              source: Rect, rgba: tuple[float, ...], clip: Rect | None) -> None:
        """Draw `source` (in texel units) of `texels` stretched over `rect`, times `rgba`."""
        span = self._pixel_span(rect, clip)
        if span is None:
            return
        sampled = _sample(texels, border, rect, source, span)
        self._blend_into(canvas, span, sampled * np.array(rgba, np.float32))

    def _blend_into(self, canvas: np.ndarray, span: tuple[int, int, int, int],
                    source: np.ndarray) -> None:
        c0, c1, r0, r1 = span
        _blend(canvas[r0:r1, c0:c1], source)
        self._stats.quads += 1
        if canvas is self._canvas:
            box = self._box
            self._box = (c0, r0, c1, r1) if box is None else (
                min(box[0], c0), min(box[1], r0), max(box[2], c1), max(box[3], r1))


# GL's rasterisation rule, seen from guikit's y-down pixels: GL's origin is the
# bottom-left corner, so a pixel centre exactly on a left or a (y-down) bottom edge is
# inside, and one exactly on a right or a top edge is not.


def _first_column(x: float) -> int:
    """The first column whose centre is at or right of x."""
    return math.ceil(x - 0.5)


def _first_row(y: float) -> int:
    """The first row whose centre is strictly below y (y down)."""
    return math.floor(y - 0.5) + 1


def _premultiply(color: Color) -> tuple[float, float, float, float]:
    r, g, b, a = color
    return (r * a, g * a, b * a, a)


def _taps(coords: np.ndarray, size: int, border: str) -> tuple[np.ndarray, np.ndarray,
                                                                 np.ndarray, np.ndarray]:
    """The two texel indices on each side of each sample, their weights, and a validity mask.

    GL quantises the filter weight to 8 bits; so does this, to land on the same values.
    """
    base = np.floor(coords)
    frac = (np.round((coords - base) * 256.0) / 256.0).astype(np.float32)
    first = base.astype(np.int64)
    second = first + 1
    if border == _CLAMP:
        ones = np.ones_like(frac)
        return (np.clip(first, 0, size - 1), np.clip(second, 0, size - 1), frac,
                np.stack([ones, ones]))
    valid = np.stack([(first >= 0) & (first < size), (second >= 0) & (second < size)])
    return (np.clip(first, 0, size - 1), np.clip(second, 0, size - 1), frac,
            valid.astype(np.float32))


def _bilinear(texels: np.ndarray, u: np.ndarray, v: np.ndarray, border: str) -> np.ndarray:
    """Sample a (h, w, c) float texture at texel coordinates u (columns) and v (rows).

    Where the sample positions are whole texels (a 1:1, pixel-aligned quad: text and
    unscaled images) this is an exact copy.
    """
    height, width = texels.shape[:2]
    if np.all(u == np.round(u)) and np.all(v == np.round(v)):
        cols, rows = u.astype(np.int64), v.astype(np.int64)
        inside_c = (cols >= 0) & (cols < width)
        inside_r = (rows >= 0) & (rows < height)
        out = texels[np.clip(rows, 0, height - 1)][:, np.clip(cols, 0, width - 1)]
        if border == _ZERO and not (inside_c.all() and inside_r.all()):
            out = out * (inside_r[:, None, None] & inside_c[None, :, None])
        return out
    c0, c1, fu, cvalid = _taps(u, width, border)
    r0, r1, fv, rvalid = _taps(v, height, border)
    top = texels[r0] * rvalid[0][:, None, None]
    bottom = texels[r1] * rvalid[1][:, None, None]
    rows = top * (1.0 - fv)[:, None, None] + bottom * fv[:, None, None]
    left = rows[:, c0] * cvalid[0][None, :, None]
    right = rows[:, c1] * cvalid[1][None, :, None]
    return left * (1.0 - fu)[None, :, None] + right * fu[None, :, None]


def _span(rect: Rect, clip: Rect | None, bounds: tuple[int, int]
          ) -> tuple[int, int, int, int] | None:
    """Columns [c0, c1) and rows [r0, r1) whose centres are inside rect, the clip and
    (0, 0, *bounds); None when there are none."""
    x, y, w, h = rect
    if w <= 0 or h <= 0:
        return None
    c0, c1 = _first_column(x), _first_column(x + w)
    r0, r1 = _first_row(y), _first_row(y + h)
    if clip is not None:
        cx, cy, cw, ch = clip
        c0, c1 = max(c0, _first_column(cx)), min(c1, _first_column(cx + cw))
        r0, r1 = max(r0, _first_row(cy)), min(r1, _first_row(cy + ch))
    c0, r0 = max(c0, 0), max(r0, 0)
    c1, r1 = min(c1, bounds[0]), min(r1, bounds[1])
    if c0 >= c1 or r0 >= r1:
        return None
    return c0, c1, r0, r1


def _sample(texels: np.ndarray, border: str, rect: Rect, source: Rect,
            span: tuple[int, int, int, int]) -> np.ndarray:
    """`source` (texel units) of `texels` stretched over `rect`, sampled at the span's
    pixel centres, as GL's interpolated texture coordinates and bilinear filter do."""
    c0, c1, r0, r1 = span
    x, y, w, h = rect
    sx, sy, sw, sh = source
    # Texel coordinates at the pixel centres, minus a half: bilinear sample positions.
    u = sx + (np.arange(c0, c1, dtype=np.float64) + 0.5 - x) * (sw / w) - 0.5
    v = sy + (np.arange(r0, r1, dtype=np.float64) + 0.5 - y) * (sh / h) - 0.5
    return _bilinear(texels, u, v, border)


def _paint(tile: np.ndarray, texels: np.ndarray, border: str, rect: Rect, source: Rect) -> None:
    """Blend one quad into a float tile (no clip, no 8-bit rounding)."""
    span = _span(rect, None, (tile.shape[1], tile.shape[0]))
    if span is None:
        return
    c0, c1, r0, r1 = span
    sampled = _sample(texels, border, rect, source, span)
    region = tile[r0:r1, c0:c1]
    region[...] = sampled + region * (1.0 - sampled[..., -1:])


def _blend(region: np.ndarray, source: np.ndarray) -> None:
    """region = source + region * (1 - source alpha), premultiplied, in 8 bits, in place."""
    below = region.astype(np.float32) / 255.0
    out = source + below * (1.0 - source[..., 3:4])
    region[...] = np.clip(np.rint(out * 255.0), 0, 255).astype(np.uint8)


__all__ = ["SoftwareRenderer", "SoftwareStats"]
