"""The OpenGL renderer: a menu's quads in one instanced draw call, repainted only where
something changed.

How it stays fast:

* Everything is a textured quad from one RGBA atlas: skins, images, glyphs
  (coverage stored as premultiplied white) and a white block for solid fills.
  So a whole menu -- backgrounds and text, in painter's order -- is one draw
  call while the atlas fits one page. A 9-slice is a single quad that the
  shader slices, so a button costs one quad plus its glyphs.
* Containers record their children into `QuadList`s (numpy arrays) once and
  replay them each frame. Each flush keeps what it drew in a layer texture;
  the next frame compares the queued quads with the layer's, repaints only the
  rectangles that changed (`guikit.render.damage`) and puts the layer on
  screen: copied when it is opaque (a menu with a backdrop), blended otherwise.
  An unchanged frame costs a dirty check at the root, a comparison and one copy.
  That matters most on software GL (llvmpipe), which pays for every small
  triangle; `layer_cache=False` draws every quad every frame instead.
* Colours are premultiplied; blending is ONE, ONE_MINUS_SRC_ALPHA.

It can live inside someone else's GL context (a pygame OPENGL window, a pysdl2
app): construction and each flush save the GL state they touch and restore it
afterwards (`guikit.gl.GLStateSnapshot`).
"""

from __future__ import annotations

import ctypes
import itertools
import time
from collections.abc import Sequence
from dataclasses import dataclass
from types import TracebackType
from typing import TYPE_CHECKING, Any

import numpy as np
from OpenGL import GL
from OpenGL.raw.GL.VERSION import GL_2_0 as _gl20  # noqa: N811 - a module, not a constant

from guikit.gl import Buffer, Framebuffer, ShaderProgram, Texture2D, VertexArray
from guikit.gl.context import require_context
from guikit.gl.state import GLStateSnapshot, current_draw_framebuffer, sample_buffers
from guikit.render.base import DrawList, Rect, Renderer
from guikit.render.damage import area, damaged_rects, quads_touching
from guikit.render.quads import (
    EMPTY,
    PAGE,
    QUAD_FLOATS,
    U0,
    U1,
    V0,
    V1,
    A,
    H,
    QuadList,
    QuadTarget,
    R,
    W,
    X,
    Y,
    compose_quads,
    offset_quads,
)
from guikit.text.atlas import Atlas, AtlasRegion
from guikit.theme import WHITE, Color, Theme

if TYPE_CHECKING:
    from guikit.resources import Image
    from guikit.text.font import Font, GlyphPlacement

_STRIDE = QUAD_FLOATS * 4
# (components, byte offset) of the instanced attributes: rect, uv, margins, colour, page.
_ATTRIBUTES = ((4, 0), (4, 16), (4, 32), (4, 48), (1, 64))
_TEMPLATE_CACHE_LIMIT = 8192


@dataclass
class RenderStats:
    """What the last frame cost (reset by `begin_frame`).

    Attributes:
        draw_calls: GL draw calls issued.
        quads: UI quads the frame shows.
        repainted_quads: quads rasterised this frame (0 when the cached layer was reused).
        vertex_rebuilds: times a flush's quads changed and were rebuilt.
        recorded: draw lists recorded (widgets re-recorded because they changed).
        texture_uploads: atlas regions uploaded to textures.
        flushes: flushes that drew something.
        composite_ms: wall time spent putting cached layers on screen. A GPU only
            queues that work; software GL (llvmpipe) copies an opaque layer right
            there, on the calling thread, so it shows up here.
    """

    draw_calls: int = 0
    quads: int = 0
    repainted_quads: int = 0
    vertex_rebuilds: int = 0
    recorded: int = 0
    texture_uploads: int = 0
    flushes: int = 0
    composite_ms: float = 0.0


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


class _Painter:
    """A vertex buffer of quads and the vertex array that feeds them to the shader.

    Args:
        base_instance: the context has glDrawArraysInstancedBaseInstance (GL 4.2), so
            a draw can start at any quad without re-pointing the attributes.
    """

    def __init__(self, base_instance: bool) -> None:
        self.buffer = Buffer(usage="dynamic")
        self.vao = VertexArray()
        self.base_instance = base_instance
        self.pointer_offset = -1

    def upload(self, data: np.ndarray) -> None:
        self.buffer.write(data)
        self.pointer_offset = -1

    def draw(self, first: int, count: int) -> None:
        """Draw `count` quads starting at quad `first` of the buffer."""
        start = first
        if self.base_instance:
            start = 0
        if start != self.pointer_offset:
            self._point(start)
        else:
            GL.glBindVertexArray(self.vao.id)
        if self.base_instance:
            GL.glDrawArraysInstancedBaseInstance(GL.GL_TRIANGLE_STRIP, 0, 4, count, first)
        else:
            GL.glDrawArraysInstanced(GL.GL_TRIANGLE_STRIP, 0, 4, count)

    def _point(self, first: int) -> None:
        base = first * _STRIDE
        GL.glBindVertexArray(self.vao.id)
        GL.glBindBuffer(GL.GL_ARRAY_BUFFER, self.buffer.id)
        for location, (components, offset) in enumerate(_ATTRIBUTES):
            GL.glEnableVertexAttribArray(location)
            # The raw entry point: PyOpenGL's wrapper costs several microseconds a call.
            _gl20.glVertexAttribPointer(location, components, GL.GL_FLOAT, GL.GL_FALSE, _STRIDE,
                                        ctypes.c_void_p(base + offset))
            GL.glVertexAttribDivisor(location, 1)
        self.pointer_offset = first

    def release(self) -> None:
        self.vao.release()
        self.buffer.release()


class _Slot:
    """One flush of the frame: its cached layer texture and the quads painted into it."""

    def __init__(self, base_instance: bool) -> None:
        self.painter = _Painter(base_instance)
        self.items: list[Any] = []
        self.data: np.ndarray | None = None
        self.opaque = False
        self.bounds = (0, 0, 0, 0)
        self.size = (0, 0)
        self.layer: Texture2D | None = None
        self.framebuffer: Framebuffer | None = None

    def ensure_layer(self, size: tuple[int, int]) -> bool:
        """Make the layer texture `size`; True when it is new (its contents are undefined)."""
        if self.layer is not None and self.layer.size == size:
            return False
        if self.layer is None:
            self.layer = Texture2D(size[0], size[1], "rgba8", filter="nearest")
            self.framebuffer = Framebuffer(self.layer)
        else:
            self.framebuffer.resize(*size)  # type: ignore[union-attr]
        self.data = None
        return True

    def release(self) -> None:
        self.painter.release()
        if self.framebuffer is not None:
            self.framebuffer.release()
        if self.layer is not None:
            self.layer.release()


def _bounds(data: np.ndarray, size: tuple[int, int]) -> tuple[int, int, int, int]:
    """Whole-pixel bounding box (x, y, w, h) of the quads, within the viewport."""
    if not len(data):
        return (0, 0, 0, 0)
    x0 = max(0, int(np.floor(data[:, X].min())))
    y0 = max(0, int(np.floor(data[:, Y].min())))
    x1 = min(size[0], int(np.ceil((data[:, X] + data[:, W]).max())))
    y1 = min(size[1], int(np.ceil((data[:, Y] + data[:, H]).max())))
    return (x0, y0, max(0, x1 - x0), max(0, y1 - y0))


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
        layer_cache: keep each flush's UI in a texture and repaint only the
            rectangles that changed; False draws every quad every frame.

    Raises:
        guikit.gl.GLContextError: when no GL context is current.
    """

    def __init__(
        self,
        theme: Theme | None = None,
        *,
        preserve_state: bool = True,
        layer_cache: bool = True,
    ) -> None:
        require_context("GLRenderer")
        super().__init__(theme)
        self.preserve_state = preserve_state
        self.layer_cache = layer_cache
        self._state = GLStateSnapshot(texture_units=1)
        self._released = False
        # Making programs, buffers and vertex arrays binds them: leave the host's state be.
        self._state.capture()
        try:
            self._make_gl_objects()
        finally:
            self._state.restore()
        self._quad_recordings: list[QuadTarget] = []
        self._frame = _FrameTarget()
        self._slots: list[_Slot] = []
        self._flush_index = 0
        self._size = (1, 1)
        self._in_frame = False
        self._stats = RenderStats()
        self._text_templates: dict[tuple[int, int, str], np.ndarray] = {}

    def _make_gl_objects(self) -> None:
        self._program = ShaderProgram.from_package("ui", strict=False)
        self._program["u_atlas"] = 0
        self._viewport_location = GL.glGetUniformLocation(self._program.id, "u_viewport")
        self._atlas_scale_location = GL.glGetUniformLocation(self._program.id, "u_atlas_scale")
        self._blit = ShaderProgram.from_package("fullscreen", "ui_blit", strict=False)
        self._blit["u_layer"] = 0
        self._blit_vao = VertexArray()
        self._atlas = Atlas(channels=4, initial_size=512, max_size=2048, padding=1,
                            white_texel=True)
        white = self._atlas.white or AtlasRegion(0, 0, 0, 4, 4)
        # The middle of the 4x4 white block: bilinear sampling there is pure white.
        self._white_uv = (white.x + 2.0, white.y + 2.0)
        self._white_page = float(white.page)
        self._textures: dict[int, tuple[Texture2D, int]] = {}
        version = (int(GL.glGetIntegerv(GL.GL_MAJOR_VERSION)),
                   int(GL.glGetIntegerv(GL.GL_MINOR_VERSION)))
        self._base_instance = version >= (4, 2)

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
        self._blit.release()
        self._blit_vao.release()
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
        self._in_frame = True

    def end_frame(self) -> None:
        """Draw what is still queued; the frame's `stats` are complete afterwards.

        Raises:
            RuntimeError: when a recording is still open.
        """
        self.flush()
        self._in_frame = False
        if self._quad_recordings:
            self._quad_recordings.clear()
            raise RuntimeError("end_frame() while a recording is still open")

    def flush(self) -> None:
        """Draw everything queued so far, repainting only what changed since last frame."""
        self._check_alive()
        items = self._frame.chunks
        self._frame.chunks = []
        if not items:
            return
        if not self._in_frame:
            raise RuntimeError("GLRenderer: call begin_frame(width, height) before drawing")
        if self._flush_index == len(self._slots):
            self._slots.append(_Slot(self._base_instance))
        slot = self._slots[self._flush_index]
        self._flush_index += 1
        state = self._state
        if self.preserve_state:
            state.capture()
            host_framebuffer = state.draw_framebuffer
        else:
            host_framebuffer = current_draw_framebuffer()
        try:
            self._upload_atlas()
            self._prepare_pipeline()
            if self.layer_cache:
                self._flush_layered(slot, items, host_framebuffer)
            else:
                self._flush_direct(slot, items)
            self._stats.flushes += 1
        finally:
            if self.preserve_state:
                state.restore()

    def _build(self, slot: _Slot, items: list[Any]) -> np.ndarray | None:
        """The flush's quads, or None when they are what the slot already shows."""
        if slot.data is not None and slot.size == self._size and _same_items(slot.items, items):
            return None
        arrays = []
        for item in items:
            if isinstance(item, tuple):
                drawing, _, dx, dy = item
                arrays.append(offset_quads(self._cull(drawing.quads, dx, dy), dx, dy))
            else:
                arrays.append(self._cull(item, 0.0, 0.0))
        if len(arrays) > 1:
            data = np.concatenate(arrays)
        else:
            # A copy: the slot keeps it to diff against, and a container updates its
            # own list in place when the selection moves.
            data = np.array(arrays[0], dtype=np.float32, copy=True)
        slot.items = items
        slot.size = self._size
        self._stats.vertex_rebuilds += 1
        return data

    def _prepare_pipeline(self) -> None:
        width, height = self._size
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
        GL.glViewport(0, 0, width, height)

    def _flush_direct(self, slot: _Slot, items: list[Any]) -> None:
        data = self._build(slot, items)
        if data is not None:
            slot.data = data
            slot.painter.upload(data)
        if slot.data is not None and len(slot.data):
            self._paint(slot.painter, slot.data, 0)
            self._stats.quads += len(slot.data)

    def _flush_layered(self, slot: _Slot, items: list[Any], host_framebuffer: int) -> None:
        old = None if slot.ensure_layer(self._size) else slot.data
        data = self._build(slot, items)
        rects: list[Rect] | None = []
        if data is not None:
            rects = self._damage(old, data)
            slot.data = data
            slot.opaque = self._covers_viewport_opaquely(data)
            slot.bounds = _bounds(data, self._size)
        if slot.data is None or not len(slot.data):
            return
        self._stats.quads += len(slot.data)
        GL.glBindFramebuffer(GL.GL_DRAW_FRAMEBUFFER, host_framebuffer)
        copy = slot.opaque and sample_buffers() == 0
        # Repaint the layer first, then put it on screen. (Copying the old layer and
        # painting the changes on screen and in the layer measured slower on llvmpipe:
        # each framebuffer switch ends a rasteriser scene, and the copy waits anyway.)
        if rects is None:
            self._repaint_all(slot, slot.data)
        elif rects:
            patches = self._upload_patches(slot, rects)
            self._paint_rects(slot, slot.framebuffer.id, rects, patches)  # type: ignore
        self._composite(slot, host_framebuffer, copy=copy)

    def _damage(self, old: np.ndarray | None, data: np.ndarray) -> list[Rect] | None:
        """Rectangles to repaint, or None to repaint everything."""
        width, height = self._size
        rects = None if old is None else damaged_rects(old, data)
        if rects is not None and area(rects) > 0.5 * width * height:
            return None
        return rects

    def _composite(self, slot: _Slot, host_framebuffer: int, *, copy: bool) -> None:
        """Put the layer on the host's framebuffer: copied when opaque, else blended."""
        width, height = self._size
        started = time.perf_counter()
        if copy:
            GL.glBindFramebuffer(GL.GL_READ_FRAMEBUFFER, slot.framebuffer.id)  # type: ignore
            GL.glBindFramebuffer(GL.GL_DRAW_FRAMEBUFFER, host_framebuffer)
            GL.glBlitFramebuffer(0, 0, width, height, 0, 0, width, height,
                                 GL.GL_COLOR_BUFFER_BIT, GL.GL_NEAREST)
        else:
            GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, host_framebuffer)
            x, y, w, h = slot.bounds
            GL.glEnable(GL.GL_SCISSOR_TEST)
            GL.glScissor(x, height - (y + h), w, h)
            GL.glUseProgram(self._blit.id)
            slot.layer.use(0)  # type: ignore[union-attr]
            GL.glBindVertexArray(self._blit_vao.id)
            GL.glDrawArrays(GL.GL_TRIANGLES, 0, 3)
            GL.glDisable(GL.GL_SCISSOR_TEST)
            GL.glUseProgram(self._program.id)
        self._stats.draw_calls += 1
        self._stats.composite_ms += (time.perf_counter() - started) * 1000.0

    def _covers_viewport_opaquely(self, data: np.ndarray) -> bool:
        """Whether the leading quads are opaque solid fills that cover the whole viewport:
        one backdrop rectangle, or full-width bands stacked top to bottom (a gradient)."""
        width, height = self._size
        u, v = self._white_uv
        covered = 0.0
        for quad in data[:256]:
            solid = (quad[A] >= 1.0 and quad[U0] == u and quad[V0] == v
                     and quad[U1] == u and quad[V1] == v)
            full_width = quad[X] <= 0 and quad[X] + quad[W] >= width
            if not (solid and full_width) or quad[Y] > covered:
                return False
            covered = max(covered, float(quad[Y] + quad[H]))
            if covered >= height:
                return True
        return False

    def _repaint_all(self, slot: _Slot, data: np.ndarray) -> None:
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, slot.framebuffer.id)  # type: ignore[union-attr]
        GL.glClearColor(0.0, 0.0, 0.0, 0.0)
        GL.glClear(GL.GL_COLOR_BUFFER_BIT)
        if len(data):
            slot.painter.upload(data)
            self._paint(slot.painter, data, 0)

    def _upload_patches(self, slot: _Slot, rects: list[Rect]) -> list[np.ndarray]:
        """The quads touching each rectangle, uploaded one after another."""
        data = slot.data
        patches = [quads_touching(data, rect) for rect in rects]  # type: ignore[arg-type]
        slot.painter.upload(np.concatenate(patches))
        return patches

    def _paint_rects(self, slot: _Slot, framebuffer: int, rects: list[Rect],
                     patches: list[np.ndarray]) -> None:
        """Clear each rectangle to transparent and draw its patch, scissored to it."""
        height = self._size[1]
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, framebuffer)
        GL.glClearColor(0.0, 0.0, 0.0, 0.0)
        GL.glEnable(GL.GL_SCISSOR_TEST)
        first = 0
        for rect, patch in zip(rects, patches, strict=True):
            x, y, w, h = (int(v) for v in rect)
            GL.glScissor(x, height - (y + h), w, h)
            GL.glClear(GL.GL_COLOR_BUFFER_BIT)
            if len(patch):
                self._paint(slot.painter, patch, first)
            first += len(patch)
        GL.glDisable(GL.GL_SCISSOR_TEST)

    def _paint(self, painter: _Painter, data: np.ndarray, base: int) -> None:
        """Draw `data`, which sits at quad `base` of the painter's buffer, page by page."""
        for first, count, page in self._batches(data):
            texture = self._textures[page][0]
            texture.use(0)
            GL.glUniform2f(self._atlas_scale_location, 1.0 / texture.width, 1.0 / texture.height)
            painter.draw(base + first, count)
            self._stats.draw_calls += 1
            self._stats.repainted_quads += count

    def _cull(self, data: np.ndarray, dx: float, dy: float) -> np.ndarray:
        """The quads that will be inside the viewport once moved by (dx, dy); the rest of a
        long scrolled list costs nothing."""
        width, height = self._size
        x, y = data[:, X], data[:, Y]
        visible = ((x < width - dx) & (y < height - dy)
                   & (x + data[:, W] > -dx) & (y + data[:, H] > -dy))
        return data if visible.all() else data[visible]

    @staticmethod
    def _batches(data: np.ndarray) -> list[tuple[int, int, int]]:
        """(first, count, atlas page) runs that can share one draw call."""
        pages = data[:, PAGE].astype(np.int32)
        if not len(pages) or int(pages.max()) == 0:
            return [(0, len(pages), 0)]
        starts = np.flatnonzero(np.diff(pages)) + 1
        bounds = [0, *starts.tolist(), len(pages)]
        return [(a, b - a, int(pages[a])) for a, b in itertools.pairwise(bounds)]

    # -- atlases and textures -------------------------------------------------------------

    def _upload_atlas(self) -> None:
        alignment: int | None = None
        for index, page in enumerate(self._atlas.pages):
            if page.dirty is None:
                continue
            if alignment is None:
                alignment = int(GL.glGetIntegerv(GL.GL_UNPACK_ALIGNMENT))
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
            self._stats.texture_uploads += 1
        if alignment is not None:
            GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, alignment)

    def _image_region(self, image: Image) -> AtlasRegion:
        """Pack an image into the skin atlas (once), with its edge pixels repeated around it
        so stretching never blends in the neighbours."""
        key = ("image", image.key)
        region = self._atlas.get(key)
        if region is None:
            padded = np.pad(image.premultiplied(), ((1, 1), (1, 1), (0, 0)), mode="edge")
            outer = self._atlas.add(("padded", image.key), padded)
            region = AtlasRegion(outer.page, outer.x + 1, outer.y + 1, image.width, image.height)
            self._atlas.alias(key, region)
        return region

    def _glyph_region(self, glyph: GlyphPlacement) -> AtlasRegion:
        """Rasterise a glyph into the atlas on first use: coverage as premultiplied white."""
        region = self._atlas.get(glyph.key)
        if region is None:
            coverage = glyph.bitmap().pixels
            region = self._atlas.add(glyph.key, np.repeat(coverage[:, :, None], 4, axis=2))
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
        self._target().add(np.array(
            [[*rect, u, v, u, v, 0.0, 0.0, 0.0, 0.0, r, g, b, a, self._white_page]], np.float32))

    def image(
        self, image: Image, rect: Rect, *, source: Rect | None = None, tint: Color = WHITE
    ) -> None:
        """Draw (part of) an image stretched over a rectangle."""
        region = self._image_region(image)
        sx, sy, sw, sh = source if source is not None else (0, 0, image.width, image.height)
        u0, v0 = region.x + sx, region.y + sy
        self._target().add(np.array(
            [[*rect, u0, v0, u0 + sw, v0 + sh, 0.0, 0.0, 0.0, 0.0, *_premultiply(tint),
              region.page]], np.float32))

    def nine_slice(
        self,
        image: Image,
        rect: Rect,
        margins: tuple[int, int, int, int],
        *,
        tint: Color = WHITE,
    ) -> None:
        """A 9-slice as one quad: the shader keeps the margins and stretches the middle."""
        region = self._image_region(image)
        left, top, right, bottom = margins
        self._target().add(np.array(
            [[*rect, region.x, region.y, region.x + region.width, region.y + region.height,
              left, top, right, bottom, *_premultiply(tint), region.page]], np.float32))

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
        color = color or WHITE
        template = self._text_template(text, font, size)
        if not len(template):
            return
        quads = template.copy()
        quads[:, 0] += position[0]
        quads[:, 1] += position[1]
        quads[:, R:A + 1] = _premultiply(color)
        self._target().add(quads)

    def _text_template(self, text: str, font: Font, size: int) -> np.ndarray:
        key = (font.uid, size, text)
        template = self._text_templates.get(key)
        if template is None:
            rows = []
            for glyph in font.layout(text, size).glyphs:
                region = self._glyph_region(glyph)
                rows.append((glyph.x, glyph.y, glyph.width, glyph.height,
                             region.x, region.y, region.x + glyph.width, region.y + glyph.height,
                             0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, region.page))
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
