"""The OpenGL renderer: widgets' drawing as quads, batched, retained, and put on screen
at a cost that follows what is on the screen and what changed.

How it stays fast:

* Everything is a textured quad from one RGBA atlas (`guikit.render.gl.atlas`):
  skins, images, glyphs and a white block for solid fills. So a whole menu --
  backgrounds and text, in painter's order -- is one draw call while the atlas
  fits one page. A 9-slice is a single quad that the shader slices.
* Containers record their children into `QuadList`s (numpy arrays) once and
  replay them each frame; an unchanged frame is a dirty check at the root and a
  comparison of what each flush queued with what it showed.
* Each flush then takes the cheapest way onto the screen (`guikit.render.gl.layer`,
  `guikit.render.gl.compositor`):
  quads drawn directly, or a cached layer repainted where it changed and
  composited over the tiles the UI covers; a backdrop becomes a clear, and with
  `begin_frame(cleared=False)` an unchanged UI costs no GL work at all.
* Text is built from per-glyph rows cached per font and size
  (`guikit.render.textquads`), so a score that changes every frame costs
  microseconds and never rasterises a glyph twice.
* The per-frame GL calls go through raw entry points (`guikit.gl.calls`):
  PyOpenGL's error check after each call is only made in debug mode.
* Colours are premultiplied; blending is ONE, ONE_MINUS_SRC_ALPHA.

It can live inside someone else's GL context (a pygame OPENGL window, a pysdl2
app): construction and each flush save the GL state they touch and restore it
afterwards (`guikit.gl.GLStateSnapshot`). A host that sets its own state every
frame says so with `preserve_state=False`: a flush then makes no state query at
all (the snapshot is about 40 GL calls, several times a small flush's own work).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING, Literal, cast

import numpy as np
from OpenGL import GL

from guikit.gl.calls import debug_default, gl_calls
from guikit.gl.context import require_context
from guikit.gl.state import GLStateSnapshot, current_draw_framebuffer, sample_buffers
from guikit.render.base import DrawList, Rect, Renderer
from guikit.render.gl.atlas import AtlasTextures
from guikit.render.gl.compositor import Compositor
from guikit.render.gl.layer import FlushDrawer, FlushSlot
from guikit.render.gl.painter import LEFT_ENABLED, QuadPainter
from guikit.render.quads import (
    QUAD_FLOATS,
    A,
    EffectedTarget,
    QuadList,
    QuadTarget,
    R,
    X,
    Y,
    compose_quads,
    effected_quads,
    offset_quads,
)
from guikit.render.stats import RenderStats
from guikit.render.textquads import TextQuads
from guikit.text.bidi import directed
from guikit.theme import WHITE, Color, Theme

if TYPE_CHECKING:
    from guikit.resources import Picture
    from guikit.text.atlas import Atlas
    from guikit.text.font import Font

__all__ = ["GLRenderer", "RenderStats"]

_LEFT_AS_FOUND = frozenset({"draw_framebuffer", "active_texture"})
# The most fill quads `fill_rect` keeps (all are dropped when it is full).
_FILLS_KEPT = 512


def _premultiply(color: Color) -> tuple[float, float, float, float]:
    r, g, b, a = color
    return (r * a, g * a, b * a, a)


class _FrameTarget(QuadTarget):
    """The frame's queue: arrays, and (list, version, dx, dy) replays kept by reference."""

    __slots__ = ()

    def add_list(self, drawing: QuadList, dx: float, dy: float) -> None:
        if self.clips:
            self.add(offset_quads(drawing.quads, dx, dy))
        elif len(drawing):
            self.chunks.append((drawing, drawing.version, dx, dy))


class GLRenderer(Renderer):
    """Draws guikit widgets with OpenGL 3.3 core, batched and retained.

    Needs a current GL context when made. Each frame: `begin_frame(width, height)`
    with the framebuffer size in pixels, draw (widgets use top-left-origin pixel
    coordinates), `end_frame()`. `flush()` in between draws what is queued so far,
    so 3D code can draw with GL directly between UI layers.

    Args:
        theme: the widgets' theme (guikit's default theme if None).
        preserve_state: save and restore the GL state each flush touches, so the
            renderer can be embedded in another application's context. False: the
            host sets the state it needs itself, so flushes neither query nor restore
            any; the frame draws onto the framebuffer bound at `begin_frame`.
        layer_cache: "auto" (the default) chooses per flush between drawing every quad
            and a cached layer repainted where it changed, from what changes there and
            what each costs; True always uses the layer; False always draws directly.
        debug: make every GL call through PyOpenGL's checked wrappers (raises GLError
            at the failing call); None reads ``GUIKIT_GL_DEBUG``. Off, the hot path
            calls the raw entry points.

    Raises:
        guikit.gl.GLContextError: when no GL context is current.
        ValueError: for a `layer_cache` that is not True, False or "auto".
    """

    def __init__(
        self,
        theme: Theme | None = None,
        *,
        preserve_state: bool = True,
        layer_cache: bool | Literal["auto"] = "auto",
        debug: bool | None = None,
    ) -> None:
        require_context("GLRenderer")
        if layer_cache not in (True, False, "auto"):
            raise ValueError(f"layer_cache must be True, False or 'auto', got {layer_cache!r}")
        super().__init__(theme)
        self.preserve_state = preserve_state
        self.layer_cache = layer_cache
        self.debug = debug_default() if debug is None else bool(debug)
        self.calls = gl_calls(self.debug)
        # The scissor box and clear colour are saved by the paths that change them
        # (`FlushDrawer.save_scissor_and_clear`): a direct draw or a blend does not.
        self._state = GLStateSnapshot(texture_units=1, full=False, scissor_and_clear=False)
        self.snapshot: GLStateSnapshot | None = None
        """The host's state being saved while a flush draws under the full snapshot."""
        self._released = False
        # Making programs, buffers and vertex arrays binds them: leave the host's state be.
        construction = GLStateSnapshot(texture_units=1)
        construction.capture()
        try:
            self.atlas_textures = AtlasTextures()
            self.painter = QuadPainter(self.atlas_textures, self.calls)
            self.compositor = Compositor(self.calls)
            version = (int(GL.glGetIntegerv(GL.GL_MAJOR_VERSION)),
                       int(GL.glGetIntegerv(GL.GL_MINOR_VERSION)))
            self._base_instance = version >= (4, 2)
            renderer_name = GL.glGetString(GL.GL_RENDERER) or b""
        finally:
            construction.restore()
        self.sample_copy = b"llvmpipe" in renderer_name
        """Whether a blended layer is sampled from a copy that is never drawn into
        (`guikit.render.gl.compositor`): on llvmpipe, where sampling the layer itself
        made the composite wait for the host's clear; a GPU samples the layer."""
        self._text = TextQuads(self.atlas_textures.glyph_region)
        self._text_delta = np.zeros(QUAD_FLOATS, np.float32)  # text(): position and colour
        self._text_delta_for: tuple[float, float, Color] | None = None
        # fill_rect's quads by rectangle and colour, for the white block they were made for.
        self._fills: dict[tuple[float, ...], np.ndarray] = {}
        self._fills_white: object = None
        self._drawer = FlushDrawer(self)
        self._quad_recordings: list[QuadTarget] = []
        self._frame = _FrameTarget()
        self._slots: list[FlushSlot] = []
        self._flush_index = 0
        self._size = (1, 1)
        self._cleared = True
        # preserve_state=False: the host's framebuffer and whether it is multisampled,
        # queried once per frame in begin_frame (a flush makes no query).
        self._frame_framebuffer: tuple[int, int] | None = None
        self._last_frame: tuple[tuple[int, int], int] = ((0, 0), 0)
        self._in_frame = False
        self._stats = RenderStats()
        self.frame_number = 0
        """Frames begun so far (the path chooser times consecutive frames)."""

    @property
    def _atlas(self) -> Atlas:
        return self.atlas_textures.atlas

    # -- lifetime -------------------------------------------------------------------------

    def release(self) -> None:
        """Delete the renderer's GL objects; safe to call twice (needs the context)."""
        if self._released:
            return
        self._released = True
        if not self.preserve_state:
            # The flushes left the program and vertex array bound: a name deleted while
            # bound lingers, and the host's next snapshot would try to restore it.
            self.calls.glUseProgram(0)
            self.calls.glBindVertexArray(0)
        for slot in self._slots:
            slot.release()
        self._slots.clear()
        self.atlas_textures.release()
        self.painter.release()
        self.compositor.release()

    @property
    def released(self) -> bool:
        """True once `release()` has run."""
        return self._released

    # -- frame ----------------------------------------------------------------------------

    @property
    def size(self) -> tuple[int, int]:
        """(width, height) of the framebuffer given to `begin_frame`."""
        return self._size

    @property
    def stats(self) -> RenderStats:
        """Counts for the frame in progress, or the last one after `end_frame`."""
        return self._stats

    def begin_frame(self, width: int, height: int, *, cleared: bool = True) -> None:
        """Start a frame on a framebuffer of `width` x `height` pixels.

        Args:
            width: framebuffer width in pixels.
            height: framebuffer height in pixels.
            cleared: False promises that the framebuffer still holds exactly what the
                last frame left on it (the host neither cleared nor drew since). An
                unchanged UI then costs nothing (no GL call), a see-through one too; a
                changed UI whose backdrop covers the window repaints only what changed;
                any other changed UI is drawn as usual (over what the framebuffer holds:
                a host under a see-through UI clears when it redraws its own pixels).

        Raises:
            ValueError: for a size that is not positive.
        """
        if width <= 0 or height <= 0:
            raise ValueError(f"framebuffer size must be positive, got {width}x{height}")
        self._check_alive()
        self._size = (int(width), int(height))
        self._cleared = bool(cleared)
        self._stats = RenderStats()
        self.frame_number += 1
        self._flush_index = 0
        self._frame = _FrameTarget()
        self._in_frame = True
        if not self.preserve_state:
            self._frame_framebuffer = (current_draw_framebuffer(), sample_buffers())

    def _host_framebuffer(self) -> int:
        """The framebuffer the frame draws onto: the bound one, or the one bound at
        begin_frame when the host sets its own state."""
        if self._frame_framebuffer is None:
            return current_draw_framebuffer()
        return self._frame_framebuffer[0]

    def host_sample_buffers(self) -> int:
        """GL_SAMPLE_BUFFERS of the host's framebuffer (1 when it is multisampled)."""
        if self._frame_framebuffer is None:
            return sample_buffers()
        return self._frame_framebuffer[1]

    def end_frame(self) -> None:
        """Draw what is still queued; the frame's `stats` are complete afterwards.

        Raises:
            RuntimeError: when a recording is still open.
        """
        self.flush()
        self._in_frame = False
        self._last_frame = (self._size, self._flush_index)
        if self._quad_recordings:
            self._quad_recordings.clear()
            raise RuntimeError("end_frame() while a recording is still open")

    def flush(self) -> None:
        """Draw everything queued so far, the cheapest way for what changed since last frame."""
        self._check_alive()
        items = self._frame.chunks
        self._frame.chunks = []
        if not items:
            return
        if not self._in_frame:
            raise RuntimeError("GLRenderer: call begin_frame(width, height) before drawing")
        if self._flush_index == len(self._slots):
            self._slots.append(FlushSlot(self.calls, self._base_instance))
        slot = self._slots[self._flush_index]
        # The host's framebuffer still shows this slot when it did not clear and this
        # slot was the only one drawn last frame, at this size.
        keep_host = (not self._cleared and self._flush_index == 0
                     and self._last_frame == (self._size, 1))
        self._flush_index += 1
        old = slot.data if slot.size == self._size else None
        data = slot.build(items, self._size)
        changed = data is not None
        if data is not None:
            self._stats.vertex_rebuilds += 1
            slot.show(data, self._size, self.atlas_textures.white_uv)
        slot.chooser.observe(changed)
        self._stats.flushes += 1
        if not len(slot.quads):
            slot.shown_on = -1
            return
        if (keep_host and not changed and not self._atlas_dirty()
                and slot.shown_on == self._host_framebuffer()):
            # Nothing to draw: not even the GL state needs saving. A see-through UI too:
            # the framebuffer holds it over what the host drew, and drawing it again
            # would blend its soft edges twice.
            self._stats.quads += len(slot.quads)
            self._stats.kept_flushes += 1
            return
        if slot.content == len(slot.quads) and not self._atlas_dirty():
            self._clear_backdrop(slot)
            return
        self._draw(slot, old, changed, keep_host)

    def _clear_backdrop(self, slot: FlushSlot) -> None:
        """A flush that is a backdrop and nothing else: clears straight onto the host."""
        stats = self._stats
        stats.quads += len(slot.quads)
        stats.direct_flushes += 1
        stats.cleared_pixels += self.compositor.clear_only(slot.bands, self._size,
                                                           self.preserve_state)
        slot.layer_valid = False
        slot.shown_on = self._host_framebuffer()

    def frame_framebuffer(self) -> int:
        """The framebuffer bound at `begin_frame` (queried then with preserve_state=False)."""
        return self._host_framebuffer()

    def _draw(self, slot: FlushSlot, old: np.ndarray | None, changed: bool,
              keep_host: bool) -> None:
        layered: bool | None = None
        if not changed and not keep_host:
            layered = self._drawer.put_unchanged(slot)
            if layered is True:
                return
        state = self._state
        if self.preserve_state:
            state.capture()
            self.snapshot = state
            host = state.draw_framebuffer
        else:
            host = self._host_framebuffer()
        unchanged: frozenset[str] = frozenset()
        try:
            self._stats.texture_uploads += self.atlas_textures.sync()
            unchanged = self.painter.prepare(self._size, state if self.preserve_state else None)
            self._drawer.draw(slot, old, changed, host, keep_host, layered)
            # Every path ends with the host's framebuffer bound for drawing, on unit 0.
            unchanged |= _LEFT_AS_FOUND
        finally:
            if self.preserve_state:
                self.snapshot = None
                state.restore(LEFT_ENABLED, unchanged)

    def _atlas_dirty(self) -> bool:
        return self.atlas_textures.dirty()

    # -- recording ------------------------------------------------------------------------

    def _target(self) -> QuadTarget | EffectedTarget:
        target = self._quad_recordings[-1] if self._quad_recordings else self._frame
        effect = self._effect
        return target if effect is None else EffectedTarget(target, effect)

    def begin_recording(self) -> None:
        """Send the commands that follow into a new QuadList instead of the frame."""
        self._quad_recordings.append(QuadTarget())
        self._enter_recording_effects()

    def end_recording(self) -> QuadList:
        """Finish the innermost recording.

        Raises:
            RuntimeError: when no recording is in progress.
        """
        if not self._quad_recordings:
            raise RuntimeError("end_recording() without begin_recording()")
        self._leave_recording_effects()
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
        effect = self._effect
        if effect is not None and effect[0] == 1.0:
            # A move alone: the list can still be kept by reference, at the summed offset.
            dx, dy, effect = dx + effect[1], dy + effect[2], None
        if effect is not None:
            opacity, ex, ey = effect
            self._target().inner.add(  # type: ignore[union-attr]
                effected_quads(drawing.quads, opacity, dx + ex, dy + ey))
        elif self._quad_recordings:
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
        # This renderer records QuadLists only (begin_recording / end_recording). (No cast
        # calls: this runs for every re-recorded widget.)
        return compose_quads(parts, previous, changed)  # type: ignore[arg-type]

    # -- primitives -----------------------------------------------------------------------

    def fill_rect(self, rect: Rect, color: Color) -> None:
        """Fill a rectangle (sampling the skin atlas's white block, so it batches)."""
        textures = self.atlas_textures
        white = (textures.white_uv, textures.white_page)
        fills = self._fills
        if white != self._fills_white or len(fills) >= _FILLS_KEPT:
            fills.clear()
            self._fills_white = white
        key = (*rect, *color)
        quad = fills.get(key)
        if quad is None:
            # The same fills come back every frame a widget is recorded again (a scroll
            # view's track and thumb, a link's underline): kept read-only, they cost a
            # dict lookup instead of an array made from a list (3-5 us).
            (u, v), page = white
            r, g, b, a = _premultiply(color)
            quad = np.array([[*rect, u, v, u, v, 0.0, 0.0, 0.0, 0.0, r, g, b, a, page]],
                            np.float32)
            quad.setflags(write=False)
            fills[key] = quad
        self._target().add(quad)

    def image(
        self, image: Picture, rect: Rect, *, source: Rect | None = None, tint: Color = WHITE
    ) -> None:
        """Draw (part of) an image stretched over a rectangle (a picture with no pixels
        draws nothing)."""
        if not (image.width and image.height):
            return
        region, scale = self.atlas_textures.placement(image)
        sx, sy, sw, sh = source if source is not None else (0, 0, image.width, image.height)
        u0, v0 = region.x + sx * scale, region.y + sy * scale
        self._target().add(np.array(
            [[*rect, u0, v0, u0 + sw * scale, v0 + sh * scale, 0.0, 0.0, 0.0, 0.0,
              *_premultiply(tint), region.page]], np.float32))

    def nine_slice(
        self,
        image: Picture,
        rect: Rect,
        margins: tuple[int, int, int, int],
        *,
        tint: Color = WHITE,
    ) -> None:
        """A 9-slice as one quad: the shader keeps the margins and stretches the middle
        (a picture with no pixels draws nothing)."""
        if not (image.width and image.height):
            return
        region, scale = self.atlas_textures.placement(image)
        left, top, right, bottom = (m * scale for m in margins)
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
        direction: str = "auto",
    ) -> None:
        """Draw text; glyphs are rasterised on first use into the atlas, once."""
        if direction != "auto":
            text = directed(text, direction)
        font = font or self._theme.font
        size = size or self._theme.text_size
        color = color or WHITE
        template, colour_rows = self._text.template_and_colours(text, font, size)
        if not len(template):
            return
        # The template's colour columns are 0, so one addition places and colours it: a
        # changing label makes one array here, not a copy and three writes into it (and
        # the addend is rewritten only when the place or the colour differs from the
        # last text's, as for a label drawn again where it was).
        delta = self._text_delta
        x, y = position
        wanted = (x, y, color if type(color) is tuple else cast("Color", tuple(color)))
        if self._text_delta_for != wanted:
            self._text_delta_for = wanted
            delta[X], delta[Y] = x, y
            delta[R:A + 1] = _premultiply(color)
        quads = template + delta
        if colour_rows is not None:
            quads[colour_rows, R:A + 1] = delta[A]  # colour glyphs: their own colours, faded
        if self._effect is None:  # (what _target() gives, without the call)
            recordings = self._quad_recordings
            (recordings[-1] if recordings else self._frame).add(quads)
        else:
            self._target().add(quads)

    def push_clip(self, rect: Rect) -> None:
        """Clip what follows to `rect` (quads are cut on the CPU, so batches stay whole)."""
        self._target().push_clip(rect)

    def pop_clip(self) -> None:
        """Undo the last `push_clip`."""
        self._target().pop_clip()

    # The generic hooks are unused: every public primitive above is overridden.
    def _draw_fill(self, rect: Rect, color: Color) -> None:
        self.fill_rect(rect, color)

    def _draw_image(self, image: Picture, rect: Rect, source: Rect | None, tint: Color) -> None:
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
