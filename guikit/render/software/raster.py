"""Drawing commands into an 8-bit canvas with numpy, the way the GL renderer's shader
and blending do (no GL, no pygame here).

* A quad covers the pixels whose centres lie inside it (GL's rasterisation rule).
* Images are sampled bilinearly at the pixel centre, clamped to their edge (the GL
  atlas repeats each image's edge pixels around it); glyph coverage is sampled the
  same way with empty pixels around it (the glyph atlas's padding). Filter weights
  are quantised to 8 bits, as GL's are.
* Colours are premultiplied and blended ONE, ONE_MINUS_SRC_ALPHA, in float, into
  the 8-bit canvas, rounded after every command as an 8-bit framebuffer is.

What repeats is cached, as pygame_gui caches its elements' surfaces: a 9-slice or
a text is rasterised once into a tile (at its size and sub-pixel offset), and a
tile times its colour once into the source a blend adds (`Rasteriser.tinted`), so
repainting a button that did not change is one blend. The caches are bounded by
entries and bytes (least recently used out).

The canvas's channel order is "RGBA" or "BGRA" (what a little-endian pygame display
surface holds, so the overlay blits the canvas with no conversion); colours and
texels are swizzled on their way in.
"""

from __future__ import annotations

import math
import weakref
from typing import TYPE_CHECKING, Any

import numpy as np

from guikit.render.base import Rect, nine_slice_parts
from guikit.text.lru import LRUCache

if TYPE_CHECKING:
    from guikit.resources import Picture
    from guikit.text.font import Font
    from guikit.theme import Color

CLAMP, ZERO = "clamp", "zero"
ORDERS = {"RGBA": (0, 1, 2, 3), "BGRA": (2, 1, 0, 3)}
"""Channel orders a canvas may have: where each of R, G, B, A is stored."""
_TILE_ENTRIES = 512
_TILE_BYTES = 48 * 1024 * 1024
_SOURCE_ENTRIES = 512
_SOURCE_BYTES = 64 * 1024 * 1024
# Colours converted to the canvas's order kept at once (a theme has a few dozen).
_COLOURS = 1024

Span = tuple[int, int, int, int]
"""Columns [c0, c1) and rows [r0, r1) of a canvas."""


# GL's rasterisation rule, seen from guikit's y-down pixels: GL's origin is the
# bottom-left corner, so a pixel centre exactly on a left or a (y-down) bottom edge is
# inside, and one exactly on a right or a top edge is not.


def first_column(x: float) -> int:
    """The first column whose centre is at or right of x."""
    return math.ceil(x - 0.5)


def first_row(y: float) -> int:
    """The first row whose centre is strictly below y (y down)."""
    return math.floor(y - 0.5) + 1


def premultiply(color: Color) -> tuple[float, float, float, float]:
    """Straight-alpha RGBA as premultiplied."""
    r, g, b, a = color
    return (r * a, g * a, b * a, a)


def span_of(rect: Rect, clip: Span | None, bounds: tuple[int, int]) -> Span | None:
    """The pixels whose centres are inside `rect`, within `clip` and (0, 0, *bounds);
    None when there are none."""
    x, y, w, h = rect
    if not (w > 0 and h > 0):
        return None
    c0, c1 = first_column(x), first_column(x + w)
    r0, r1 = first_row(y), first_row(y + h)
    return cut(c0, c1, r0, r1, clip, bounds)


def cut(c0: int, c1: int, r0: int, r1: int, clip: Span | None, bounds: tuple[int, int]
        ) -> Span | None:
    """A span cut to a clip span and to the canvas; None when nothing is left."""
    if clip is not None:
        c0, c1, r0, r1 = max(c0, clip[0]), min(c1, clip[1]), max(r0, clip[2]), min(r1, clip[3])
    c0, r0, c1, r1 = max(c0, 0), max(r0, 0), min(c1, bounds[0]), min(r1, bounds[1])
    if c0 >= c1 or r0 >= r1:
        return None
    return c0, c1, r0, r1


def clip_span(rect: Rect) -> Span:
    """The pixels a clip rectangle lets through, as a span (possibly empty)."""
    x, y, w, h = rect
    return first_column(x), first_column(x + max(w, 0.0)), first_row(y), \
        first_row(y + max(h, 0.0))


def _taps(coords: np.ndarray, size: int, border: str
          ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The texel on each side of each sample, the weight of the second (quantised to
    8 bits, as GL's filter is) and, per side, whether the texel is inside the image."""
    base = np.floor(coords)
    frac = (np.round((coords - base) * 256.0) / 256.0).astype(np.float32)
    first = base.astype(np.int64)
    second = first + 1
    if border == CLAMP:
        ones = np.ones_like(frac)
        valid = np.stack([ones, ones])
    else:
        valid = np.stack([(first >= 0) & (first < size),
                          (second >= 0) & (second < size)]).astype(np.float32)
    return np.clip(first, 0, size - 1), np.clip(second, 0, size - 1), frac, valid


def bilinear(texels: np.ndarray, u: np.ndarray, v: np.ndarray, border: str) -> np.ndarray:
    """Sample (h, w, c) uint8 or float32 texels at texel coordinates u (columns) and v
    (rows), as float32 in [0, 1]; whole-texel positions are an exact copy."""
    height, width = texels.shape[:2]
    scale = np.float32(1.0 / 255.0) if texels.dtype == np.uint8 else np.float32(1.0)
    if np.all(u == np.round(u)) and np.all(v == np.round(v)):
        cols, rows = u.astype(np.int64), v.astype(np.int64)
        out = texels[np.clip(rows, 0, height - 1)][:, np.clip(cols, 0, width - 1)]
        out = out.astype(np.float32) * scale
        if border == ZERO:
            inside = ((rows >= 0) & (rows < height))[:, None, None] & \
                ((cols >= 0) & (cols < width))[None, :, None]
            if not inside.all():
                out *= inside
        return out
    c0, c1, fu, cvalid = _taps(u, width, border)
    r0, r1, fv, rvalid = _taps(v, height, border)
    wu1 = (fu * cvalid[1])[None, :, None]
    wu0 = ((1.0 - fu) * cvalid[0])[None, :, None]
    wv1 = (fv * rvalid[1])[:, None, None]
    wv0 = ((1.0 - fv) * rvalid[0])[:, None, None]
    upper, lower = texels[r0], texels[r1]
    top = upper[:, c0] * wu0 + upper[:, c1] * wu1
    bottom = lower[:, c0] * wu0 + lower[:, c1] * wu1
    return ((top * wv0 + bottom * wv1) * scale).astype(np.float32, copy=False)


def sample(texels: np.ndarray, border: str, rect: Rect, source: Rect, span: Span) -> np.ndarray:
    """`source` (texel units) of `texels` stretched over `rect`, sampled at the span's
    pixel centres, as GL's interpolated texture coordinates and bilinear filter do."""
    c0, c1, r0, r1 = span
    x, y, w, h = rect
    sx, sy, sw, sh = source
    u = sx + (np.arange(c0, c1, dtype=np.float64) + 0.5 - x) * (sw / w) - 0.5
    v = sy + (np.arange(r0, r1, dtype=np.float64) + 0.5 - y) * (sh / h) - 0.5
    return bilinear(texels, u, v, border)


def paint(tile: np.ndarray, texels: np.ndarray, border: str, rect: Rect, source: Rect) -> None:
    """Blend one quad into a float tile (no clip, no 8-bit rounding)."""
    span = span_of(rect, None, (tile.shape[1], tile.shape[0]))
    if span is None:
        return
    c0, c1, r0, r1 = span
    sampled = sample(texels, border, rect, source, span)
    region = tile[r0:r1, c0:c1]
    region[...] = sampled + region * (1.0 - sampled[..., -1:])


def blend(region: np.ndarray, source: np.ndarray, keep: np.ndarray | np.floating | float
          ) -> None:
    """region = source + region * keep, in place, rounded to 8 bits.

    Args:
        region: a (h, w, 4) uint8 view of the canvas.
        source: premultiplied colour times 255, float32, broadcastable to `region`.
        keep: 1 - the source's alpha, broadcastable to (h, w, 1).
    """
    out = region.astype(np.float32)
    out *= keep
    out += source
    # Premultiplied colour never exceeds its alpha, so out <= 255 (no clip needed).
    np.rint(out, out=out)
    region[...] = out


class Source:
    """What a blend adds and keeps: premultiplied colour x 255 and 1 - alpha (float32)."""

    __slots__ = ("add", "keep", "nbytes")

    def __init__(self, add: np.ndarray, keep: np.ndarray) -> None:
        self.add = add
        self.keep = keep
        self.nbytes = int(add.nbytes + keep.nbytes)


class Rasteriser:
    """Draws commands into canvases of one channel order, keeping what repeats.

    Args:
        order: "RGBA" or "BGRA", the canvas's byte order.

    Raises:
        ValueError: for another order.
    """

    def __init__(self, order: str = "RGBA") -> None:
        if order not in ORDERS:
            raise ValueError(f"the channel order must be one of {sorted(ORDERS)}, got {order!r}")
        self.order = order
        self._swizzle = list(ORDERS[order])
        self._tiles: LRUCache[tuple[Any, ...], np.ndarray] = LRUCache(
            _TILE_ENTRIES, max_weight=_TILE_BYTES, weigh=lambda tile: tile.nbytes)
        self._sources: LRUCache[tuple[Any, ...], Source] = LRUCache(
            _SOURCE_ENTRIES, max_weight=_SOURCE_BYTES, weigh=lambda source: source.nbytes)
        # Texels in the canvas's order, per image, dropped with the image.
        self._texels: weakref.WeakKeyDictionary[Picture, np.ndarray] = weakref.WeakKeyDictionary()
        self._colours: dict[tuple[float, ...], tuple[np.ndarray, np.ndarray]] = {}
        self.commands_drawn = 0

    def clear_caches(self) -> None:
        """Forget every cached tile and texel."""
        self._tiles.clear()
        self._sources.clear()
        self._texels.clear()
        self._colours.clear()

    # -- colours and texels in canvas order -------------------------------------------------

    def colour(self, color: Color) -> np.ndarray:
        """A straight-alpha colour as premultiplied x 255 in the canvas's order (float32)."""
        return self._colour(color)[0]

    def _colour(self, color: Color) -> tuple[np.ndarray, np.ndarray]:
        """The colour as `colour` gives it, and rounded to the canvas's 8 bits."""
        key = tuple(color)
        known = self._colours.get(key)
        if known is None:
            r, g, b, a = premultiply(color)
            rgba = np.array((r, g, b, a), np.float32)[self._swizzle] * np.float32(255.0)
            known = (rgba, np.rint(rgba).astype(np.uint8))
            if len(self._colours) > _COLOURS:
                self._colours.clear()
            self._colours[key] = known
        return known

    def texels(self, image: Picture) -> np.ndarray:
        """The image's premultiplied uint8 pixels in the canvas's order."""
        texels = self._texels.get(image)
        if texels is None:
            premultiplied = image.premultiplied()
            texels = premultiplied if self.order == "RGBA" else \
                np.ascontiguousarray(premultiplied[..., self._swizzle])
            self._texels[image] = texels
        return texels

    # -- boxes: the pixels a command may touch ----------------------------------------------

    def extent(self, command: tuple[Any, ...]) -> tuple[int, int, int, int] | None:
        """(c0, c1, r0, r1) a drawing command may touch before any clip; None for none."""
        kind = command[0]
        if kind == "fill" or kind == "image":
            rect = command[1] if kind == "fill" else command[2]
            x, y, w, h = rect
            if not (w > 0 and h > 0):
                return None
            return first_column(x), first_column(x + w), first_row(y), first_row(y + h)
        if kind == "nine":
            _, image, rect, margins, _ = command
            return self._tile_extent(self.nine_tile(image, rect, margins)[1], rect[0], rect[1])
        if kind == "text":
            _, text, (x, y), font, size, _ = command
            coverage = self._tile_extent(self.text_tile(text, x, y, font, size)[1], x, y)
            colours = self._tile_extent(self.text_tile(text, x, y, font, size, colour=True)[1],
                                        x, y)
            if coverage is None or colours is None:
                return coverage or colours
            return (min(coverage[0], colours[0]), max(coverage[1], colours[1]),
                    min(coverage[2], colours[2]), max(coverage[3], colours[3]))
        return None

    @staticmethod
    def _tile_extent(tile: np.ndarray, x: float, y: float) -> tuple[int, int, int, int] | None:
        height, width = tile.shape[:2]
        if not (width and height):
            return None
        left, top = math.floor(x), math.floor(y)
        return left, left + width, top, top + height

    # -- drawing ----------------------------------------------------------------------------

    def draw(self, canvas: np.ndarray, command: tuple[Any, ...], clip: Span | None) -> None:
        """Draw one command (not a clip) into `canvas`, inside `clip` (a span, or None)."""
        kind = command[0]
        bounds = (canvas.shape[1], canvas.shape[0])
        if kind == "fill":
            span = span_of(command[1], clip, bounds)
            if span is not None:
                self._fill(canvas, span, command[2])
        elif kind == "image":
            _, image, rect, source, tint = command
            if image.width and image.height:
                self._image(canvas, image, rect, source, tint, clip, bounds)
        elif kind == "nine":
            _, image, rect, margins, tint = command
            key, tile = self.nine_tile(image, rect, margins)
            self._tile(canvas, key, tile, rect[0], rect[1], tint, clip, bounds)
        elif kind == "text":
            _, text, (x, y), font, size, color = command
            key, tile = self.text_tile(text, x, y, font, size)
            self._tile(canvas, key, tile, x, y, color, clip, bounds)
            key, tile = self.text_tile(text, x, y, font, size, colour=True)
            if tile.size:  # emoji: their own colours, faded by the text's alpha
                self._tile(canvas, key, tile, x, y, (1.0, 1.0, 1.0, color[3]), clip, bounds)

    def _fill(self, canvas: np.ndarray, span: Span, color: Color) -> None:
        c0, c1, r0, r1 = span
        region = canvas[r0:r1, c0:c1]
        rgba, rounded = self._colour(color)
        alpha = float(color[3])
        if alpha >= 1.0:
            region[...] = rounded
        elif alpha > 0.0:
            blend(region, rgba, np.float32(1.0 - alpha))
        self.commands_drawn += 1

    def _image(self, canvas: np.ndarray, image: Picture, rect: Rect, source: Rect | None,
               tint: Color, clip: Span | None, bounds: tuple[int, int]) -> None:
        span = span_of(rect, clip, bounds)
        if span is None:
            return
        src = source if source is not None else (0, 0, image.width, image.height)
        if not (src[2] > 0 and src[3] > 0):
            return
        sampled = sample(self.texels(image), CLAMP, rect, src, span)
        tint_rgba = self.colour(tint)
        sampled *= tint_rgba
        keep = 1.0 - sampled[..., 3:4] * np.float32(1.0 / 255.0)
        c0, c1, r0, r1 = span
        blend(canvas[r0:r1, c0:c1], sampled, keep)
        self.commands_drawn += 1

    def _tile(self, canvas: np.ndarray, key: tuple[Any, ...], tile: np.ndarray, x: float,
              y: float, color: Color, clip: Span | None, bounds: tuple[int, int]) -> None:
        """Blend a tile, times `color`, with its (0, 0) at (floor(x), floor(y))."""
        height, width = tile.shape[:2]
        left, top = math.floor(x), math.floor(y)
        span = cut(left, left + width, top, top + height, clip, bounds)
        if span is None:
            return
        source = self.tinted(key, tile, color)
        c0, c1, r0, r1 = span
        rows, cols = slice(r0 - top, r1 - top), slice(c0 - left, c1 - left)
        blend(canvas[r0:r1, c0:c1], source.add[rows, cols], source.keep[rows, cols])
        self.commands_drawn += 1

    def tinted(self, key: tuple[Any, ...], tile: np.ndarray, color: Color) -> Source:
        """A tile times a colour, as a blend's source (cached per tile key and colour: a
        tile rebuilt under the same key has the same pixels)."""
        full = (key, tuple(color))
        source = self._sources.get(full)
        if source is None:
            rgba = self.colour(color)
            if tile.shape[2] == 1:  # text: 8-bit coverage
                coverage = tile.astype(np.float32)
                add = coverage * (rgba * np.float32(1.0 / 255.0))
                keep = 1.0 - coverage * np.float32(color[3] / 255.0)
            else:
                add = tile[..., self._swizzle] * rgba
                keep = 1.0 - add[..., 3:4] * np.float32(1.0 / 255.0)
            source = Source(add.astype(np.float32, copy=False),
                            keep.astype(np.float32, copy=False))
            self._sources.put(full, source)
        return source

    # -- tiles: a whole 9-slice or text rasterised once -------------------------------------

    def nine_tile(self, image: Picture, rect: Rect, margins: tuple[int, int, int, int]
                  ) -> tuple[tuple[Any, ...], np.ndarray]:
        """The 9-slice drawn at its fractional offset into a tile whose (0, 0) is the
        pixel (floor(x), floor(y)); untinted, premultiplied RGBA, float in [0, 1]. Returns
        the tile's cache key and the tile."""
        x, y, w, h = rect
        fx, fy = x - math.floor(x), y - math.floor(y)
        key = ("nine", image.key, w, h, margins, fx, fy)
        tile = self._tiles.get(key)
        if tile is None:
            tile = np.zeros((max(first_row(fy + h), 0), max(first_column(fx + w), 0), 4),
                            np.float32)
            if image.width and image.height:
                texels = image.premultiplied()
                for source, part in nine_slice_parts(image.size, (fx, fy, w, h), margins):
                    paint(tile, texels, CLAMP, part, source)
            self._tiles.put(key, tile)
        return key, tile

    def text_tile(self, text: str, x: float, y: float, font: Font, size: int, *,
                  colour: bool = False) -> tuple[tuple[Any, ...], np.ndarray]:
        """The text's coverage at its fractional offset, in a tile whose (0, 0) is the
        pixel (floor(x), floor(y)); overlapping glyphs combine as blending them would.
        With `colour`, its colour glyphs (emoji) instead, as premultiplied RGBA in a tile
        of their own (empty when it has none). Returns the tile's cache key and the tile."""
        fx, fy = x - math.floor(x), y - math.floor(y)
        key = ("colour-text" if colour else "text", font.uid, size, text, fx, fy)
        tile = self._tiles.get(key)
        if tile is None:
            tile = (_text_colours if colour else _text_coverage)(text, fx, fy, font, size)
            self._tiles.put(key, tile)
        return key, tile


def _text_coverage(text: str, fx: float, fy: float, font: Font, size: int) -> np.ndarray:
    """A text's coverage as an (h, w, 1) uint8 tile, glyphs combined as blending them one
    over another would (1 - (1 - a)(1 - b)); a glyph that lands on empty pixels at a
    whole-pixel offset, the common case, is one copy. Colour glyphs are left out."""
    glyphs = [glyph for glyph in font.layout(text, size).glyphs
              if glyph.width and glyph.height and not glyph.color]
    if not glyphs:
        return np.zeros((0, 0, 1), np.uint8)
    shape = _tile_shape(glyphs, fx, fy)
    if not (fx == 0.0 and fy == 0.0 and min(min(g.x, g.y) for g in glyphs) >= 0):
        # A sub-pixel offset: every glyph resampled, as the GL renderer's sampler does.
        smooth = np.zeros((*shape, 1), np.float32)
        for glyph in glyphs:
            paint(smooth, glyph.bitmap().pixels[..., None], ZERO,
                  (fx + glyph.x, fy + glyph.y, glyph.width, glyph.height),
                  (0, 0, glyph.width, glyph.height))
        return np.rint(smooth * 255.0).astype(np.uint8)
    tile = np.zeros(shape, np.uint8)
    for glyph in glyphs:
        region = tile[glyph.y:glyph.y + glyph.height, glyph.x:glyph.x + glyph.width]
        ink = glyph.bitmap().pixels[:region.shape[0], :region.shape[1]]
        if region.any():
            below = region.astype(np.float32)
            region[...] = np.rint(255.0 - (255.0 - below) * (1.0 - ink * (1.0 / 255.0)))
        else:
            region[...] = ink
    return tile[..., None]


def _text_colours(text: str, fx: float, fy: float, font: Font, size: int) -> np.ndarray:
    """A text's colour glyphs (emoji) as an (h, w, 4) float tile of premultiplied RGBA in
    [0, 1]; (0, 0, 4) when it has none."""
    glyphs = [glyph for glyph in font.layout(text, size).glyphs
              if glyph.width and glyph.height and glyph.color]
    if not glyphs:
        return np.zeros((0, 0, 4), np.float32)
    tile = np.zeros((*_tile_shape(glyphs, fx, fy), 4), np.float32)
    for glyph in glyphs:
        paint(tile, glyph.bitmap().pixels, ZERO,
              (fx + glyph.x, fy + glyph.y, glyph.width, glyph.height),
              (0, 0, glyph.width, glyph.height))
    return tile


def _tile_shape(glyphs: list[Any], fx: float, fy: float) -> tuple[int, int]:
    width = max(first_column(fx + g.x + g.width) for g in glyphs)
    height = max(first_row(fy + g.y + g.height) for g in glyphs)
    return max(height, 0), max(width, 0)
