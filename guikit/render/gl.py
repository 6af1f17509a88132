"""The OpenGL renderer: every UI quad of a frame in one or two instanced draw calls.

How it stays fast:

* Everything is a textured quad from one of two atlases: skins (RGBA, with a
  white block for solid fills) and glyphs (coverage). One shader samples
  either, so a whole menu -- backgrounds and text, in painter's order -- is one
  draw call while both atlases fit one page each.
* Containers record their children into `QuadList`s (numpy arrays) once and
  replay them each frame; `flush` compares what was queued with what the vertex
  buffer already holds and uploads only when something changed. An unchanged
  frame costs a dirty check at the root, a comparison, and the draw call.
* Colours are premultiplied; blending is ONE, ONE_MINUS_SRC_ALPHA.

It can live inside someone else's GL context (a pygame OPENGL window, a pysdl2
app): each flush saves the GL state it touches and restores it afterwards.
"""

from __future__ import annotations

import ctypes
from collections.abc import Sequence
from dataclasses import dataclass
from types import TracebackType
from typing import TYPE_CHECKING, Any

import numpy as np
from OpenGL import GL

from guikit.gl import Buffer, GLStateSnapshot, ShaderProgram, Texture2D, VertexArray
from guikit.gl.context import require_context
from guikit.render.base import DrawList, Rect, Renderer, nine_slice_parts
from guikit.render.quads import (
    EMPTY,
    QUAD_FLOATS,
    TEX,
    QuadList,
    QuadTarget,
    compose_quads,
    offset_quads,
)
from guikit.text.atlas import Atlas, AtlasRegion
from guikit.theme import WHITE, Color, Theme

if TYPE_CHECKING:
    from guikit.resources import Image
    from guikit.text.font import Font

_STRIDE = QUAD_FLOATS * 4
_SKIN, _GLYPH = 0, 1
_TEMPLATE_CACHE_LIMIT = 8192


@dataclass
class RenderStats:
    """What the last frame cost (reset by `begin_frame`).

    Attributes:
        draw_calls: GL draw calls issued.
        quads: quads drawn.
        vertex_rebuilds: times the vertex buffer was rebuilt and uploaded.
        recorded: draw lists recorded (widgets re-recorded because they changed).
        texture_uploads: atlas regions uploaded to textures.
        flushes: flushes that drew something.
    """

    draw_calls: int = 0
    quads: int = 0
    vertex_rebuilds: int = 0
    recorded: int = 0
    texture_uploads: int = 0
    flushes: int = 0


def _premultiply(color: Color) -> tuple[float, float, float, float]:
    r, g, b, a = color
    return (r * a, g * a, b * a, a)


class _FrameTarget(QuadTarget):
    """The frame's queue: arrays, and (list, dx, dy) replays kept by reference."""

    __slots__ = ()

    def add_list(self, drawing: QuadList, dx: float, dy: float) -> None:
        if self.clips:
            self.add(offset_quads(drawing.quads, dx, dy))
        elif len(drawing):
            self.chunks.append((drawing, drawing.version, dx, dy))  # type: ignore[arg-type]


class _Slot:
    """One flush's vertex buffer, and what it holds (to skip unchanged uploads)."""

    def __init__(self) -> None:
        self.buffer = Buffer(usage="dynamic")
        self.vao = VertexArray()
        self.items: list[Any] = []
        self.count = 0
        self.batches: list[tuple[int, int, int, int]] = []
        self.pointer_offset = -1

    def point_attributes(self, first: int) -> None:
        """Aim the instanced attributes at quad `first` of the buffer."""
        if first == self.pointer_offset:
            return
        base = first * _STRIDE
        GL.glBindVertexArray(self.vao.id)
        GL.glBindBuffer(GL.GL_ARRAY_BUFFER, self.buffer.id)
        for location, (components, offset) in enumerate(((4, 0), (4, 16), (4, 32), (1, 48))):
            GL.glEnableVertexAttribArray(location)
            GL.glVertexAttribPointer(location, components, GL.GL_FLOAT, GL.GL_FALSE, _STRIDE,
                                     ctypes.c_void_p(base + offset))
            GL.glVertexAttribDivisor(location, 1)
        self.pointer_offset = first

    def release(self) -> None:
        self.vao.release()
        self.buffer.release()


def _same_items(old: Sequence[Any], new: Sequence[Any]) -> bool:
    if len(old) != len(new):
        return False
    for a, b in zip(old, new, strict=True):
        if isinstance(b, tuple):
            if not isinstance(a, tuple) or a[0] is not b[0] or a[1:] != b[1:]:
                return False
        elif isinstance(a, tuple) or not (a is b or np.array_equal(a, b)):
            return False
    return True


class GLRenderer(Renderer):
    """Draws guikit widgets with OpenGL 3.3 core, batched and retained.

    Needs a current GL context when made. Each frame: `begin_frame(width, height)`
    with the framebuffer size in pixels, draw (widgets use top-left-origin pixel
    coordinates), `end_frame()`. `flush()` in between draws what is queued so far,
    so 3D code can draw with GL directly between UI layers.

    Args:
        theme: the widgets' theme (guikit's default theme if None).
        preserve_state: save and restore the GL state each flush touches, so the
            renderer can be embedded in another application's context.

    Raises:
        guikit.gl.GLContextError: when no GL context is current.
    """

    def __init__(self, theme: Theme | None = None, *, preserve_state: bool = True) -> None:
        require_context("GLRenderer")
        super().__init__(theme)
        self.preserve_state = preserve_state
        self._released = False
        self._program = ShaderProgram.from_package("ui", strict=False)
        self._program["u_skin"] = 0
        self._program["u_glyphs"] = 1
        self._viewport_location = GL.glGetUniformLocation(self._program.id, "u_viewport")
        self._skins = Atlas(channels=4, initial_size=512, max_size=2048, padding=1,
                            white_texel=True)
        self._glyphs = Atlas(channels=1, initial_size=512, max_size=2048, padding=1)
        white = self._skins.white or AtlasRegion(0, 0, 0, 4, 4)
        # The middle of the 4x4 white block: bilinear sampling there is pure white.
        self._white_uv = (white.x + 2.0, white.y + 2.0)
        self._white_code = float(white.page * 2 + _SKIN)
        self._textures: dict[tuple[int, int], tuple[Texture2D, int]] = {}
        self._quad_recordings: list[QuadTarget] = []
        self._frame = _FrameTarget()
        self._slots: list[_Slot] = []
        self._flush_index = 0
        self._size = (1, 1)
        self._viewport_set: tuple[int, int] | None = None
        self._stats = RenderStats()
        self._text_templates: dict[tuple[int, int, str], np.ndarray] = {}
        self._slice_templates: dict[tuple[Any, ...], np.ndarray] = {}

    # -- lifetime -------------------------------------------------------------------------

    def release(self) -> None:
        """Delete the renderer's GL objects; safe to call twice (needs the context)."""
        if self._released:
            return
        self._released = True
        for slot in self._slots:
            slot.release()
        for texture, _ in self._textures.values():
            texture.release()
        self._program.release()
        self._slots.clear()
        self._textures.clear()

    @property
    def released(self) -> bool:
        """True once `release()` has run."""
        return self._released

    def __enter__(self) -> GLRenderer:
        return self

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        traceback: TracebackType | None,
    ) -> None:
        self.release()

    # -- frame ----------------------------------------------------------------------------

    @property
    def size(self) -> tuple[int, int]:
        """(width, height) of the framebuffer given to `begin_frame`."""
        return self._size

    @property
    def stats(self) -> RenderStats:
        """Counts for the frame in progress, or the last one after `end_frame`."""
        return self._stats

    def begin_frame(self, width: int, height: int) -> None:
        """Start a frame on a framebuffer of `width` x `height` pixels.

        Raises:
            ValueError: for a size that is not positive.
        """
        if width <= 0 or height <= 0:
            raise ValueError(f"framebuffer size must be positive, got {width}x{height}")
        self._check_alive()
        self._size = (int(width), int(height))
        self._stats = RenderStats()
        self._flush_index = 0
        self._frame = _FrameTarget()

    def end_frame(self) -> None:
        """Draw what is still queued; the frame's `stats` are complete afterwards."""
        self.flush()
        if self._quad_recordings:
            raise RuntimeError("end_frame() while a recording is still open")

    def flush(self) -> None:
        """Draw everything queued so far, uploading vertices only if they changed."""
        self._check_alive()
        items = self._frame.chunks
        self._frame.chunks = []
        if not items:
            return
        if self._flush_index == len(self._slots):
            self._slots.append(_Slot())
        slot = self._slots[self._flush_index]
        self._flush_index += 1
        if not _same_items(slot.items, items):
            self._rebuild(slot, items)
        if slot.count:
            self._draw(slot)

    def _rebuild(self, slot: _Slot, items: list[Any]) -> None:
        arrays = [offset_quads(item[0].quads, item[2], item[3]) if isinstance(item, tuple)
                  else item for item in items]
        data = arrays[0] if len(arrays) == 1 else np.concatenate(arrays)
        data = np.ascontiguousarray(data, dtype=np.float32)
        slot.buffer.write(data)
        slot.items = items
        slot.count = int(data.shape[0])
        slot.batches = self._batches(data)
        slot.pointer_offset = -1
        self._stats.vertex_rebuilds += 1

    @staticmethod
    def _batches(data: np.ndarray) -> list[tuple[int, int, int, int]]:
        """(first, count, skin page, glyph page) runs that can share one draw call."""
        codes = data[:, TEX].astype(np.int32)
        pages = codes >> 1
        if not len(codes) or int(pages.max()) == 0:
            return [(0, len(codes), 0, 0)]
        kinds = codes & 1
        batches: list[tuple[int, int, int, int]] = []
        first, skin, glyph = 0, -1, -1
        for index in range(len(codes)):
            page, kind = int(pages[index]), int(kinds[index])
            if kind == _SKIN and skin not in (-1, page) or kind == _GLYPH and glyph not in (-1,
                                                                                          page):
                batches.append((first, index - first, max(skin, 0), max(glyph, 0)))
                first, skin, glyph = index, -1, -1
            if kind == _SKIN:
                skin = page
            else:
                glyph = page
        batches.append((first, len(codes) - first, max(skin, 0), max(glyph, 0)))
        return batches

    def _draw(self, slot: _Slot) -> None:
        snapshot = GLStateSnapshot() if self.preserve_state else None
        if snapshot is not None:
            snapshot.capture()
        try:
            self._upload_atlases()
            width, height = self._size
            GL.glViewport(0, 0, width, height)
            GL.glDisable(GL.GL_DEPTH_TEST)
            GL.glDisable(GL.GL_CULL_FACE)
            GL.glDisable(GL.GL_SCISSOR_TEST)
            GL.glDisable(GL.GL_STENCIL_TEST)
            GL.glDisable(GL.GL_FRAMEBUFFER_SRGB)
            GL.glColorMask(GL.GL_TRUE, GL.GL_TRUE, GL.GL_TRUE, GL.GL_TRUE)
            GL.glEnable(GL.GL_BLEND)
            GL.glBlendEquation(GL.GL_FUNC_ADD)
            GL.glBlendFunc(GL.GL_ONE, GL.GL_ONE_MINUS_SRC_ALPHA)
            GL.glUseProgram(self._program.id)
            GL.glUniform2f(self._viewport_location, float(width), float(height))
            bound: tuple[int, int] | None = None
            for first, count, skin_page, glyph_page in slot.batches:
                if bound != (skin_page, glyph_page):
                    self._texture(_SKIN, skin_page).use(0)
                    self._texture(_GLYPH, glyph_page).use(1)
                    bound = (skin_page, glyph_page)
                slot.point_attributes(first)
                GL.glDrawArraysInstanced(GL.GL_TRIANGLE_STRIP, 0, 4, count)
                self._stats.draw_calls += 1
            self._stats.quads += slot.count
            self._stats.flushes += 1
        finally:
            if snapshot is not None:
                snapshot.restore()

    # -- atlases and textures -------------------------------------------------------------

    def _texture(self, kind: int, page: int) -> Texture2D:
        entry = self._textures.get((kind, page)) or self._textures[(kind, 0)]
        return entry[0]

    def _upload_atlases(self) -> None:
        alignment: int | None = None
        for kind, atlas in ((_SKIN, self._skins), (_GLYPH, self._glyphs)):
            if not atlas.pages:
                # Even an unused sampler needs a texture behind it.
                atlas.add(("__blank__",), np.zeros((1, 1), np.uint8))
            for index, page in enumerate(atlas.pages):
                if page.dirty is None:
                    continue
                if alignment is None:
                    alignment = int(GL.glGetIntegerv(GL.GL_UNPACK_ALIGNMENT))
                entry = self._textures.get((kind, index))
                x0, y0, x1, y1 = page.take_dirty()  # type: ignore[misc]
                if entry is None or entry[1] != page.generation:
                    if entry is None:
                        fmt = "rgba8" if kind == _SKIN else "r8"
                        texture = Texture2D(page.width, page.height, fmt, filter="linear")
                    else:
                        texture = entry[0]
                        texture.resize(page.width, page.height)
                    self._textures[(kind, index)] = (texture, page.generation)
                    x0, y0, x1, y1 = 0, 0, page.width, page.height
                self._textures[(kind, index)][0].write(page.pixels[y0:y1, x0:x1], x0, y0)
                self._stats.texture_uploads += 1
        if alignment is not None:
            GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, alignment)

    def _image_region(self, image: Image) -> AtlasRegion:
        """Pack an image into the skin atlas (once), with its edge pixels repeated around it
        so stretching never blends in the neighbours."""
        region = self._skins.get(image.key)
        if region is None:
            padded = np.pad(image.premultiplied(), ((1, 1), (1, 1), (0, 0)), mode="edge")
            outer = self._skins.add(image.key, padded)
            region = AtlasRegion(outer.page, outer.x + 1, outer.y + 1, image.width, image.height)
            self._skins._regions[image.key] = region
        return region

    def _glyph_region(self, key: Any, pixels_source: Any) -> AtlasRegion:
        region = self._glyphs.get(key)
        if region is None:
            region = self._glyphs.add(key, pixels_source.bitmap().pixels)
        return region

    # -- recording ------------------------------------------------------------------------

    def _target(self) -> QuadTarget:
        return self._quad_recordings[-1] if self._quad_recordings else self._frame

    def begin_recording(self) -> None:
        """Send the commands that follow into a new QuadList instead of the frame."""
        self._quad_recordings.append(QuadTarget())

    def end_recording(self) -> QuadList:
        """Finish the innermost recording.

        Raises:
            RuntimeError: when no recording is in progress.
        """
        if not self._quad_recordings:
            raise RuntimeError("end_recording() without begin_recording()")
        target = self._quad_recordings.pop()
        self._stats.recorded += 1
        return QuadList(target.take())

    def replay(self, drawing: DrawList | None, offset: tuple[float, float] = (0.0, 0.0)) -> None:
        """Queue a recorded QuadList, moved by `offset` (copied only when it must move)."""
        if drawing is None:
            return
        if not isinstance(drawing, QuadList):
            raise TypeError(f"GLRenderer cannot replay a {type(drawing).__name__}")
        dx, dy = offset
        if self._quad_recordings:
            self._quad_recordings[-1].add(offset_quads(drawing.quads, dx, dy))
        else:
            self._frame.add_list(drawing, dx, dy)

    def compose(
        self,
        parts: Sequence[DrawList | None],
        previous: DrawList | None = None,
        changed: Sequence[int] | None = None,
    ) -> QuadList:
        """Join QuadLists, updating `previous` in place when the changed parts kept their size."""
        return compose_quads(parts, previous, changed)  # type: ignore[arg-type]

    # -- primitives -----------------------------------------------------------------------

    def fill_rect(self, rect: Rect, color: Color) -> None:
        """Fill a rectangle (sampling the skin atlas's white block, so it batches)."""
        u, v = self._white_uv
        r, g, b, a = _premultiply(color)
        self._target().add(np.array([[*rect, u, v, u, v, r, g, b, a, self._white_code]],
                                    np.float32))

    def image(
        self, image: Image, rect: Rect, *, source: Rect | None = None, tint: Color = WHITE
    ) -> None:
        """Draw (part of) an image stretched over a rectangle."""
        region = self._image_region(image)
        sx, sy, sw, sh = source if source is not None else (0, 0, image.width, image.height)
        u0, v0 = region.x + sx, region.y + sy
        self._target().add(np.array(
            [[*rect, u0, v0, u0 + sw, v0 + sh, *_premultiply(tint), region.page * 2]],
            np.float32))

    def nine_slice(
        self,
        image: Image,
        rect: Rect,
        margins: tuple[int, int, int, int],
        *,
        tint: Color = WHITE,
    ) -> None:
        """A 9-slice quad; the 9 quads for one (image, size, margins, tint) are made once."""
        x, y, w, h = rect
        key = (image.key, w, h, margins, tint)
        template = self._slice_templates.get(key)
        if template is None:
            region = self._image_region(image)
            r, g, b, a = _premultiply(tint)
            rows = []
            for (sx, sy, sw, sh), (dx, dy, dw, dh) in nine_slice_parts(
                    image.size, (0.0, 0.0, w, h), margins):
                u0, v0 = region.x + sx, region.y + sy
                rows.append((dx, dy, dw, dh, u0, v0, u0 + sw, v0 + sh, r, g, b, a,
                             region.page * 2))
            template = np.array(rows, np.float32).reshape(-1, QUAD_FLOATS)
            template.setflags(write=False)
            if len(self._slice_templates) > _TEMPLATE_CACHE_LIMIT:
                self._slice_templates.clear()
            self._slice_templates[key] = template
        self._target().add(offset_quads(template, x, y) if (x or y) else template)

    def text(
        self,
        text: str,
        position: tuple[float, float],
        *,
        font: Font | None = None,
        size: int | None = None,
        color: Color | None = None,
    ) -> None:
        """Draw text; glyphs are rasterised on first use into the glyph atlas."""
        font = font or self._theme.font
        size = size or self._theme.text_size
        color = color or self._theme.label.color
        template = self._text_template(text, font, size)
        if not len(template):
            return
        quads = template.copy()
        quads[:, 0] += position[0]
        quads[:, 1] += position[1]
        quads[:, 8:12] = _premultiply(color)
        self._target().add(quads)

    def _text_template(self, text: str, font: Font, size: int) -> np.ndarray:
        key = (font.uid, size, text)
        template = self._text_templates.get(key)
        if template is None:
            rows = []
            for glyph in font.layout(text, size).glyphs:
                region = self._glyph_region(glyph.key, glyph)
                rows.append((glyph.x, glyph.y, glyph.width, glyph.height,
                             region.x, region.y, region.x + glyph.width, region.y + glyph.height,
                             0.0, 0.0, 0.0, 0.0, _GLYPH + 2 * region.page))
            template = np.array(rows, np.float32).reshape(-1, QUAD_FLOATS) if rows else EMPTY
            if len(self._text_templates) > _TEMPLATE_CACHE_LIMIT:
                self._text_templates.clear()
            self._text_templates[key] = template
        return template

    def push_clip(self, rect: Rect) -> None:
        """Clip what follows to `rect` (quads are cut on the CPU, so batches stay whole)."""
        self._target().push_clip(rect)

    def pop_clip(self) -> None:
        """Undo the last `push_clip`."""
        self._target().pop_clip()

    # The generic hooks are unused: every public primitive above is overridden.
    def _draw_fill(self, rect: Rect, color: Color) -> None:
        self.fill_rect(rect, color)

    def _draw_image(self, image: Image, rect: Rect, source: Rect | None, tint: Color) -> None:
        self.image(image, rect, source=source, tint=tint)

    def _draw_text(
        self, text: str, position: tuple[float, float], font: Font, size: int, color: Color
    ) -> None:
        self.text(text, position, font=font, size=size, color=color)

    def _push_clip(self, rect: Rect) -> None:
        self.push_clip(rect)

    def _pop_clip(self) -> None:
        self.pop_clip()

    def _check_alive(self) -> None:
        if self._released:
            raise RuntimeError("this GLRenderer was released and cannot draw")
