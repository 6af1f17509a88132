"""The UI atlas in numpy and its GL textures, kept in step.

Everything the UI draws samples one RGBA atlas (`guikit.text.atlas.Atlas`):
skins and images (with their edge pixels repeated around them, so stretching
never blends in a neighbour), glyph coverage stored as premultiplied white, and
a 4x4 white block that solid fills sample. Pages grow and multiply in numpy;
`sync()` uploads what changed since the last frame, re-creating a page's
texture when the page grew.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from OpenGL import GL

from guikit.gl import Texture2D
from guikit.gl.state import get_integer
from guikit.text.atlas import Atlas, AtlasRegion

if TYPE_CHECKING:
    from guikit.resources import Image
    from guikit.text.font import GlyphPlacement


class AtlasTextures:
    """The atlas, its page textures, and the regions of images and glyphs in it."""

    def __init__(self) -> None:
        self.atlas = Atlas(channels=4, initial_size=512, max_size=2048, padding=1,
                           white_texel=True)
        white = self.atlas.white or AtlasRegion(0, 0, 0, 4, 4)
        # The middle of the 4x4 white block: bilinear sampling there is pure white.
        self.white_uv = (white.x + 2.0, white.y + 2.0)
        self.white_page = float(white.page)
        self._textures: dict[int, tuple[Texture2D, int]] = {}

    def texture(self, page: int) -> Texture2D:
        """The texture of atlas page `page` (after `sync`)."""
        return self._textures[page][0]

    def sync(self) -> int:
        """Upload every page's dirty rectangle; returns how many uploads that took."""
        uploads = 0
        alignment: tuple[int, int] | None = None
        for index, page in enumerate(self.atlas.pages):
            if page.dirty is None:
                continue
            if alignment is None:
                # PyOpenGL's image upload sets both pixel alignments: put them back after.
                alignment = (get_integer(GL.GL_UNPACK_ALIGNMENT),
                             get_integer(GL.GL_PACK_ALIGNMENT))
            entry = self._textures.get(index)
            x0, y0, x1, y1 = page.take_dirty()  # type: ignore[misc]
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
        if alignment is not None:
            GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, alignment[0])
            GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, alignment[1])
        return uploads

    def image_region(self, image: Image) -> AtlasRegion:
        """Pack an image (once), its edge pixels repeated around it."""
        key = ("image", image.key)
        region = self.atlas.get(key)
        if region is None:
            padded = np.pad(image.premultiplied(), ((1, 1), (1, 1), (0, 0)), mode="edge")
            outer = self.atlas.add(("padded", image.key), padded)
            region = AtlasRegion(outer.page, outer.x + 1, outer.y + 1, image.width, image.height)
            self.atlas.alias(key, region)
        return region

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
        """Delete the page textures (needs the context)."""
        for texture, _ in self._textures.values():
            texture.release()
        self._textures.clear()
