"""Shelf-packed texture atlases held in numpy (no GL here).

An atlas is a list of pages; each page is a numpy image that starts small,
doubles (keeping every packed region where it was) while it is under the
page size limit, and is followed by a new page once it may grow no more.
Renderers upload each page's dirty rectangle and re-create a page's texture
when its `generation` changes (it grew).

Regions keep pixel coordinates, not normalised ones, so growing a page never
moves anything: shaders divide by the texture size.
"""

from __future__ import annotations

from collections.abc import Hashable
from dataclasses import dataclass, field

import numpy as np


@dataclass(frozen=True, slots=True)
class AtlasRegion:
    """Where an image went: page index and pixel rectangle (x, y, width, height)."""

    page: int
    x: int
    y: int
    width: int
    height: int


@dataclass
class _Shelf:
    y: int
    height: int
    x: int = 0


@dataclass
class AtlasPage:
    """One atlas image.

    Attributes:
        pixels: (height, width) or (height, width, channels) uint8.
        generation: bumped when the page grew (the texture must be re-created).
        dirty: (x0, y0, x1, y1) of what changed since `take_dirty()`, or None.
    """

    pixels: np.ndarray
    generation: int = 0
    dirty: tuple[int, int, int, int] | None = None
    shelves: list[_Shelf] = field(default_factory=list)

    @property
    def width(self) -> int:
        """Width in pixels."""
        return int(self.pixels.shape[1])

    @property
    def height(self) -> int:
        """Height in pixels."""
        return int(self.pixels.shape[0])

    def mark_dirty(self, x0: int, y0: int, x1: int, y1: int) -> None:
        """Grow the dirty rectangle to cover (x0, y0)-(x1, y1)."""
        if self.dirty is None:
            self.dirty = (x0, y0, x1, y1)
        else:
            a, b, c, d = self.dirty
            self.dirty = (min(a, x0), min(b, y0), max(c, x1), max(d, y1))

    def take_dirty(self) -> tuple[int, int, int, int] | None:
        """The dirty rectangle, cleared."""
        dirty, self.dirty = self.dirty, None
        return dirty


class Atlas:
    """Packs small images into pages that grow, then multiply.

    Args:
        channels: 1 for glyph coverage, 4 for RGBA skins.
        initial_size: side of a new page in pixels.
        max_size: side a page may grow to before a new page is started.
        padding: empty pixels kept around every region, so filtering never bleeds.
        white_texel: reserve a 4x4 opaque white block on page 0 (solid fills sample it).
    """

    def __init__(
        self,
        *,
        channels: int = 1,
        initial_size: int = 256,
        max_size: int = 2048,
        padding: int = 1,
        white_texel: bool = False,
    ) -> None:
        if channels not in (1, 4):
            raise ValueError(f"an atlas has 1 or 4 channels, not {channels}")
        if not 0 < initial_size <= max_size:
            raise ValueError(f"need 0 < initial_size <= max_size, got {initial_size}, {max_size}")
        self.channels = channels
        self.initial_size = initial_size
        self.max_size = max_size
        self.padding = padding
        self.pages: list[AtlasPage] = []
        self._regions: dict[Hashable, AtlasRegion] = {}
        self.white: AtlasRegion | None = None
        if white_texel:
            block = np.full((4, 4, channels) if channels > 1 else (4, 4), 255, dtype=np.uint8)
            self.white = self.add(("__white__",), block)

    def __contains__(self, key: Hashable) -> bool:
        return key in self._regions

    def __len__(self) -> int:
        return len(self._regions)

    def get(self, key: Hashable) -> AtlasRegion | None:
        """The region packed under `key`, or None."""
        return self._regions.get(key)

    def alias(self, key: Hashable, region: AtlasRegion) -> None:
        """Remember `region` (say, the inside of a padded image) under another key."""
        self._regions[key] = region

    def add(self, key: Hashable, pixels: np.ndarray) -> AtlasRegion:
        """Pack an image (once per key) and return its region.

        Args:
            key: identity of the image; adding a known key returns the old region.
            pixels: (h, w) for one channel or (h, w, channels) uint8.

        Raises:
            ValueError: when the image has the wrong channels or cannot fit a page.
        """
        region = self._regions.get(key)
        if region is not None:
            return region
        pixels = self._check_pixels(pixels)
        height, width = pixels.shape[:2]
        page_index, x, y = self._place(width, height)
        page = self.pages[page_index]
        if width and height:
            page.pixels[y:y + height, x:x + width] = pixels
            page.mark_dirty(x, y, x + width, y + height)
        region = AtlasRegion(page_index, x, y, width, height)
        self._regions[key] = region
        return region

    def _check_pixels(self, pixels: np.ndarray) -> np.ndarray:
        pixels = np.asarray(pixels, dtype=np.uint8)
        channels = 1 if pixels.ndim == 2 else pixels.shape[2]
        if pixels.ndim not in (2, 3) or channels != self.channels:
            raise ValueError(f"image of shape {pixels.shape} does not fit a "
                             f"{self.channels}-channel atlas")
        if self.channels == 1 and pixels.ndim == 3:
            pixels = pixels[:, :, 0]
        side = self.max_size - 2 * self.padding
        if pixels.shape[0] > side or pixels.shape[1] > side:
            raise ValueError(f"image of {pixels.shape[1]}x{pixels.shape[0]} pixels is larger "
                             f"than an atlas page ({self.max_size}x{self.max_size})")
        return pixels

    def _place(self, width: int, height: int) -> tuple[int, int, int]:
        if self.pages:
            spot = self._place_on(self.pages[-1], width, height)
            while spot is None and self.pages[-1].width < self.max_size:
                self._grow(self.pages[-1])
                spot = self._place_on(self.pages[-1], width, height)
            if spot is not None:
                return len(self.pages) - 1, spot[0], spot[1]
        self.pages.append(self._new_page(self.initial_size))
        spot = self._place_on(self.pages[-1], width, height)
        while spot is None:
            self._grow(self.pages[-1])
            spot = self._place_on(self.pages[-1], width, height)
        return len(self.pages) - 1, spot[0], spot[1]

    def _place_on(self, page: AtlasPage, width: int, height: int) -> tuple[int, int] | None:
        pad = self.padding
        need_w, need_h = width + pad, height + pad
        best: _Shelf | None = None
        for shelf in page.shelves:
            fits = shelf.height >= need_h and shelf.x + need_w <= page.width
            # The lowest shelf that fits wastes the least height.
            if fits and (best is None or shelf.height < best.height):
                best = shelf
        if best is not None and best.height <= need_h * 2:
            x = best.x
            best.x += need_w
            return x + pad, best.y + pad
        top = page.shelves[-1].y + page.shelves[-1].height if page.shelves else 0
        if top + need_h + pad <= page.height and need_w + pad <= page.width:
            shelf = _Shelf(top, need_h, need_w)
            page.shelves.append(shelf)
            return pad, top + pad
        if best is not None:
            x = best.x
            best.x += need_w
            return x + pad, best.y + pad
        return None

    def _new_page(self, side: int) -> AtlasPage:
        shape = (side, side) if self.channels == 1 else (side, side, self.channels)
        page = AtlasPage(np.zeros(shape, dtype=np.uint8))
        page.mark_dirty(0, 0, side, side)
        return page

    def _grow(self, page: AtlasPage) -> None:
        old = page.pixels
        side = min(self.max_size, old.shape[0] * 2)
        shape = (side, side) if self.channels == 1 else (side, side, self.channels)
        grown = np.zeros(shape, dtype=np.uint8)
        grown[:old.shape[0], :old.shape[1]] = old
        # Shelves stay valid; widen them to the new width.
        page.pixels = grown
        page.generation += 1
        page.dirty = (0, 0, side, side)
