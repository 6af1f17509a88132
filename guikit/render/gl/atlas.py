"""The UI atlas in numpy and its GL textures, kept in step.

Everything the UI draws samples one RGBA atlas (`guikit.text.atlas.Atlas`):
skins and images (with their edge pixels repeated around them, so stretching
never blends in a neighbour), glyph coverage stored as premultiplied white, and
a 4x4 white block that solid fills sample. Pages grow and multiply in numpy;
`sync()` uploads what changed since the last frame, re-creating a page's
texture when the page grew.

Pictures come and go (a level's portraits, a shop's icons), so their space is
given back: a picture is packed once per content (two `Picture` objects with the
same pixels share one region, so a screen made again packs nothing), and when
the last `Picture` showing that content is garbage collected, its region is freed
at the next `sync()` for later pictures, and trailing pages left empty are
dropped with their textures. Glyphs stay (the text caches bound them).

A picture larger than an atlas page gets a texture of its own (scaled down to
the driver's GL_MAX_TEXTURE_SIZE if it is larger still), freed the same way.
"""

from __future__ import annotations

import hashlib
import logging
import weakref
from collections.abc import Hashable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Protocol

import numpy as np
from OpenGL import GL

from guikit.gl import Texture2D
from guikit.gl.state import get_integer
from guikit.text.atlas import Atlas, AtlasPage, AtlasRegion

if TYPE_CHECKING:
    from guikit.resources import Picture
    from guikit.text.font import GlyphPlacement

log = logging.getLogger(__name__)

PAGE_SIZE = 2048
# Pages of pictures with a texture of their own are numbered from here (quads carry the
# page as a float32, exact to 2**24).
OWN_PAGE_BASE = 1 << 16



class _ShelfSpace(Protocol):
    """A shelf of an atlas page, as giving space back needs it: its row and open end."""

    x: int
    y: int

class ReclaimingAtlas(Atlas):
    """A shelf-packed atlas whose regions can be released and their space reused.

    A released region's span of its shelf becomes free for a later region as tall
    as the shelf or a little less; a shelf that empties at the top of a page gives
    its rows back, and empty pages at the end are dropped (`drop_empty_pages`).
    """

    def __init__(self, **options: Any) -> None:
        self._free: dict[tuple[int, int], list[list[int]]] = {}
        self._live: dict[int, int] = {}  # page -> regions packed on it
        self._where: dict[Hashable, AtlasRegion] = {}
        super().__init__(**options)

    def add(self, key: Hashable, pixels: np.ndarray) -> AtlasRegion:
        """Pack an image (once per key) and return its region (see `Atlas.add`)."""
        if key in self._where:
            return self._where[key]
        region = super().add(key, pixels)
        self._where[key] = region
        self._live[region.page] = self._live.get(region.page, 0) + 1
        return region

    def release(self, key: Hashable) -> bool:
        """Free the region packed under `key` for later images; False for an unknown key."""
        region = self._where.pop(key, None)
        if region is None:
            return False
        self._regions.pop(key, None)
        page = self.pages[region.page]
        pad = self.padding
        if region.width and region.height:
            page.pixels[region.y:region.y + region.height,
                        region.x:region.x + region.width] = 0
            page.mark_dirty(region.x, region.y, region.x + region.width,
                            region.y + region.height)
        shelf = next((s for s in page.shelves if s.y + pad == region.y), None)
        if shelf is not None:
            self._give_back(region.page, page, shelf, region.x - pad, region.x + region.width)
        self._live[region.page] -= 1
        return True

    def drop_empty_pages(self) -> list[int]:
        """Drop trailing pages that hold no region (never page 0); returns their indices."""
        dropped = []
        while len(self.pages) > 1 and not self._live.get(len(self.pages) - 1):
            index = len(self.pages) - 1
            self.pages.pop()
            self._live.pop(index, None)
            for spot in [spot for spot in self._free if spot[0] == index]:
                del self._free[spot]
            dropped.append(index)
        return dropped

    def _give_back(self, index: int, page: AtlasPage, shelf: _ShelfSpace, start: int, stop: int
                   ) -> None:
        spans = self._free.setdefault((index, shelf.y), [])
        spans.append([start, stop])
        spans.sort()
        merged: list[list[int]] = []
        for span in spans:
            if merged and merged[-1][1] >= span[0]:
                merged[-1][1] = max(merged[-1][1], span[1])
            else:
                merged.append(span)
        # Free space at the shelf's open end is the open end again.
        if merged and merged[-1][1] >= shelf.x:
            shelf.x = merged.pop()[0]
        self._free[(index, shelf.y)] = merged
        # Empty shelves at the top of the page give their rows back.
        while page.shelves and page.shelves[-1].x == 0:
            top = page.shelves.pop()
            self._free.pop((index, top.y), None)

    def _place(self, width: int, height: int) -> tuple[int, int, int]:
        """Into a freed span of any page when one fits, else as a plain shelf packer."""
        pad = self.padding
        need_w, need_h = width + pad, height + pad
        best: tuple[int, int, int, list[int]] | None = None  # shelf height, page, y, span
        for (index, y), spans in self._free.items():
            shelf_height = next((s.height for s in self.pages[index].shelves if s.y == y), 0)
            if not need_h <= shelf_height <= need_h * 2:
                continue
            span = next((span for span in spans if span[1] - span[0] >= need_w), None)
            if span is not None and (best is None or shelf_height < best[0]):
                best = (shelf_height, index, y, span)
        if best is None:
            return super()._place(width, height)
        _, index, y, span = best
        x = span[0]
        span[0] += need_w
        if span[0] >= span[1]:
            self._free[(index, y)].remove(span)
        return index, x + pad, y + pad


@dataclass
class _Picture:
    """Where one picture's pixels went, and how many live Images show them."""

    region: AtlasRegion
    scale: float
    users: int = 0
    texture: Texture2D | None = None


class AtlasTextures:
    """The atlas, its page textures, and the regions of images and glyphs in it."""

    def __init__(self) -> None:
        self.atlas = ReclaimingAtlas(channels=4, initial_size=512, max_size=PAGE_SIZE,
                                     padding=1, white_texel=True)
        white = self.atlas.white or AtlasRegion(0, 0, 0, 4, 4)
        # The middle of the 4x4 white block: bilinear sampling there is pure white.
        self.white_uv = (white.x + 2.0, white.y + 2.0)
        self.white_page = float(white.page)
        self._textures: dict[int, tuple[Texture2D, int]] = {}
        self._pictures: dict[bytes, _Picture] = {}
        # Picture.key -> the content digest its pixels were packed under.
        self._digests: dict[int, bytes] = {}
        # Keys of Images garbage-collected since the last sync (filled by finalizers).
        self._gone: list[int] = []
        self._own: dict[int, Texture2D] = {}
        # Pixels of own pages not uploaded yet (packing happens while recording, off GL).
        self._pending: dict[int, np.ndarray] = {}
        self._next_own = OWN_PAGE_BASE
        self._max_texture: int | None = None

    def texture(self, page: int) -> Texture2D:
        """The texture of atlas page `page` (after `sync`), or of a picture's own page."""
        if page >= OWN_PAGE_BASE:
            return self._own[page]
        return self._textures[page][0]

    @property
    def pictures(self) -> int:
        """How many distinct pictures the atlas and own textures hold now."""
        return len(self._pictures)

    @property
    def own_textures(self) -> int:
        """How many pictures have a texture of their own."""
        return len(self._own)

    def sync(self) -> int:
        """Free what pictures no longer shown held, then upload every page's dirty
        rectangle; returns how many uploads that took."""
        self._reclaim()
        uploads = 0
        for index, page in enumerate(self.atlas.pages):
            dirty = page.take_dirty()
            if dirty is None:
                continue
            entry = self._textures.get(index)
            x0, y0, x1, y1 = dirty
            if entry is None or entry[1] != page.generation:
                if entry is None:
                    texture = Texture2D(page.width, page.height, "rgba8", filter="linear")
                else:
                    texture = entry[0]
                    texture.resize(page.width, page.height)
                self._textures[index] = (texture, page.generation)
                x0, y0, x1, y1 = 0, 0, page.width, page.height
            self._textures[index][0].write(page.pixels[y0:y1, x0:x1], x0, y0)
            uploads += 1
        if self._pending:
            for picture in self._pictures.values():
                if picture.region.page in self._pending:
                    picture.texture = self._upload_own(picture)
                    uploads += 1
        return uploads

    def dirty(self) -> bool:
        """Whether `sync` has anything to do."""
        return bool(self._gone or self._pending) or any(page.dirty is not None
                                                          for page in self.atlas.pages)

    # -- pictures -----------------------------------------------------------------------------

    def image_region(self, image: Picture) -> AtlasRegion:
        """Where a picture's pixels are (packed once per content, edge pixels repeated)."""
        return self.placement(image)[0]

    def placement(self, image: Picture) -> tuple[AtlasRegion, float]:
        """The picture's region and the scale from image pixels to its texels (1 unless a
        picture too large for the driver was scaled down)."""
        digest = self._digests.get(image.key)
        if digest is None:
            digest = _digest(image)
            picture = self._pictures.get(digest)
            if picture is None:
                picture = self._pictures[digest] = self._pack(digest, image)
            picture.users += 1
            self._digests[image.key] = digest
            weakref.finalize(image, self._gone.append, image.key)
        else:
            picture = self._pictures[digest]
        return picture.region, picture.scale

    def _pack(self, digest: bytes, image: Picture) -> _Picture:
        padded = np.pad(image.premultiplied(), ((1, 1), (1, 1), (0, 0)), mode="edge")
        side = self.atlas.max_size - 2 * self.atlas.padding
        if padded.shape[0] <= side and padded.shape[1] <= side:
            outer = self.atlas.add(("picture", digest), padded)
            return _Picture(AtlasRegion(outer.page, outer.x + 1, outer.y + 1, image.width,
                                        image.height), 1.0)
        page = self._next_own
        self._next_own += 1
        limit = self._texture_limit() - 2
        scale = min(1.0, limit / max(image.width, image.height))
        width = max(1, round(image.width * scale))
        height = max(1, round(image.height * scale))
        if scale < 1.0:
            log.warning("picture %r of %dx%d pixels is larger than this driver's textures "
                        "(%d); drawn from a copy scaled to %dx%d", image.name, image.width,
                        image.height, limit + 2, width, height)
        self._pending[page] = _scaled(padded, image, width, height)
        return _Picture(AtlasRegion(page, 1, 1, width, height), width / image.width)

    def _upload_own(self, picture: _Picture) -> Texture2D:
        pixels = self._pending.pop(picture.region.page)
        texture = Texture2D(pixels.shape[1], pixels.shape[0], "rgba8", pixels, filter="linear")
        self._own[picture.region.page] = texture
        return texture

    def _texture_limit(self) -> int:
        if self._max_texture is None:
            self._max_texture = get_integer(GL.GL_MAX_TEXTURE_SIZE)
        return self._max_texture

    def _reclaim(self) -> None:
        """Free the regions and textures of pictures no live Picture shows any more."""
        # The list itself stays: every finalizer appends to this very list.
        gone = self._gone[:]
        del self._gone[:len(gone)]
        for key in gone:
            digest = self._digests.pop(key, None)
            picture = self._pictures.get(digest) if digest is not None else None
            if picture is None or digest is None:
                continue
            picture.users -= 1
            if picture.users > 0:
                continue
            del self._pictures[digest]
            page = picture.region.page
            if page >= OWN_PAGE_BASE:
                self._pending.pop(page, None)
                texture = self._own.pop(page, None)
                if texture is not None:
                    texture.release()
            else:
                self.atlas.release(("picture", digest))
        if gone:
            for index in self.atlas.drop_empty_pages():
                entry = self._textures.pop(index, None)
                if entry is not None:
                    entry[0].release()

    def glyph_region(self, glyph: GlyphPlacement) -> AtlasRegion:
        """Pack a glyph (once per glyph and size): coverage as premultiplied white, a colour
        glyph as its premultiplied RGBA."""
        region = self.atlas.get(glyph.key)
        if region is None:
            pixels = glyph.bitmap().pixels
            if pixels.ndim == 2:  # coverage: premultiplied white, tinted when drawn
                pixels = np.repeat(pixels[:, :, None], 4, axis=2)
            region = self.atlas.add(glyph.key, pixels)
        return region

    def release(self) -> None:
        """Delete the page textures and pictures' own textures (needs the context)."""
        for texture, _ in self._textures.values():
            texture.release()
        self._textures.clear()
        for texture in self._own.values():
            texture.release()
        self._own.clear()


def _digest(image: Picture) -> bytes:
    """What identifies a picture's content: its size and a hash of its pixels."""
    pixels = image.pixels
    hasher = hashlib.blake2b(digest_size=16)
    hasher.update(np.asarray(pixels.shape, np.int64).tobytes())
    hasher.update(np.ascontiguousarray(pixels).data)
    return hasher.digest()


def _scaled(padded: np.ndarray, image: Picture, width: int, height: int) -> np.ndarray:
    """The padded picture resampled (nearest texel) to `width` x `height` plus its border."""
    if (width, height) == (image.width, image.height):
        return padded
    rows = np.clip(((np.arange(height) + 0.5) * image.height / height).astype(np.int64), 0,
                   image.height - 1)
    cols = np.clip(((np.arange(width) + 0.5) * image.width / width).astype(np.int64), 0,
                   image.width - 1)
    inner = image.premultiplied()[rows][:, cols]
    return np.pad(inner, ((1, 1), (1, 1), (0, 0)), mode="edge")
