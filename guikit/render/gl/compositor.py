"""Putting UI layers and backdrops on the host's framebuffer.

A layer is a texture the size of the viewport holding one flush's UI. An
opaque layer is copied (glBlitFramebuffer: on llvmpipe a memcpy, no shading);
any other is blended with the blit shader, one quad for each rectangle the UI
covers, in one draw. A backdrop is never drawn as a quad: it is a clear (scissored for the
bands of a gradient), which costs nothing on top of the host's own clear.

On llvmpipe the blend samples a copy of the layer that is never drawn into, kept
up to date by copies of the rectangles repainted (`copy_rects`): llvmpipe makes a
draw that samples a texture it ever rendered into wait until everything queued
before it is rasterised -- the host's clear included -- for as long as a finished
frame that drew into that texture lingers in its pool, which can be for good. An
unchanged see-through layer then waited for the host's clear in every frame
(0.6-3 ms on two busy cores); sampling the copy, it does not wait at all.
"""

from __future__ import annotations

import ctypes
from collections.abc import Sequence
from typing import Any

from OpenGL import GL

from guikit.gl import Framebuffer, ShaderProgram, Texture2D, VertexArray
from guikit.gl.state import get_integer
from guikit.render.base import Rect

Band = tuple[int, int, tuple[float, float, float, float]]
"""A backdrop band: first pixel row, row past the last, premultiplied colour."""
_CLEAR_SWITCHES = (GL.GL_SCISSOR_TEST, GL.GL_FRAMEBUFFER_SRGB, GL.GL_RASTERIZER_DISCARD)
BLEND_RECTS = 16
"""The most rectangles one blended composite draws (the length of ui_blit.vert.glsl's
u_rects)."""


class _KeptBindings:
    """Puts back what making or resizing a layer changes beyond the flush's snapshot
    (`GLStateSnapshot(full=False)`): a framebuffer is bound for reading too (the
    texture upload puts its own pixel state back: `guikit.gl.state.DefaultUnpacking`)."""

    def __enter__(self) -> None:
        self.saved = get_integer(GL.GL_READ_FRAMEBUFFER_BINDING)

    def __exit__(self, *exc: object) -> None:
        GL.glBindFramebuffer(GL.GL_READ_FRAMEBUFFER, self.saved)


def scissored(bands: Sequence[Band], size: tuple[int, int]) -> bool:
    """Whether clearing `bands` sets the scissor box (a band short of the whole viewport)."""
    return any(not (top == 0 and bottom == size[1]) for top, bottom, _ in bands)


class ClearAndBlitState:
    """Saves and puts back only what clears and framebuffer blits obey or change: the
    colour mask, the clear colour, the scissor, sRGB and rasterizer-discard switches,
    the scissor box when `scissored`, and the read framebuffer. Blits bypass the
    fragment pipeline (program, blending, viewport, textures do not apply to them), so
    a frame that is only clears and copies needs no full snapshot, which costs several
    times the copies' calls.

    Args:
        calls: the GL entry points.
        preserve: False when the host sets its own state: only what the clears and
            blits need is set, nothing is saved.
        scissored: whether the clears set the scissor box.
    """

    def __init__(self, calls: Any, preserve: bool, *, scissored: bool = False) -> None:
        self.calls = calls
        self.preserve = preserve
        self.scissored = scissored
        self._mask = (ctypes.c_ubyte * 4)()
        self._colour = (ctypes.c_float * 4)()
        self._box = (ctypes.c_int * 4)()
        self._switches: list[int] = []
        self._full_mask = True
        self._read = 0

    def __enter__(self) -> ClearAndBlitState:
        calls = self.calls
        if not self.preserve:
            calls.glColorMask(GL.GL_TRUE, GL.GL_TRUE, GL.GL_TRUE, GL.GL_TRUE)
            for cap in _CLEAR_SWITCHES:
                calls.glDisable(cap)
            return self
        mask = self._mask
        calls.glGetBooleanv(GL.GL_COLOR_WRITEMASK, mask)
        calls.glGetFloatv(GL.GL_COLOR_CLEAR_VALUE, self._colour)
        if self.scissored:
            calls.glGetIntegerv(GL.GL_SCISSOR_BOX, self._box)
        self._read = get_integer(GL.GL_READ_FRAMEBUFFER_BINDING)
        self._switches = [cap for cap in _CLEAR_SWITCHES if calls.glIsEnabled(cap)]
        self._full_mask = all(mask[i] for i in range(4))
        if not self._full_mask:
            calls.glColorMask(GL.GL_TRUE, GL.GL_TRUE, GL.GL_TRUE, GL.GL_TRUE)
        for cap in self._switches:
            calls.glDisable(cap)
        return self

    def __exit__(self, *exc: object) -> None:
        if not self.preserve:
            return
        calls = self.calls
        for cap in self._switches:
            calls.glEnable(cap)
        mask, colour, box = self._mask, self._colour, self._box
        if not self._full_mask:
            calls.glColorMask(mask[0], mask[1], mask[2], mask[3])
        calls.glClearColor(colour[0], colour[1], colour[2], colour[3])
        if self.scissored:
            calls.glScissor(box[0], box[1], box[2], box[3])
        calls.glBindFramebuffer(GL.GL_READ_FRAMEBUFFER, self._read)


class Layer:
    """A texture the size of the viewport that holds a flush's UI."""

    def __init__(self, size: tuple[int, int]) -> None:
        with _KeptBindings():
            self.texture = Texture2D(size[0], size[1], "rgba8", filter="nearest")
            self.framebuffer = Framebuffer(self.texture)

    @property
    def size(self) -> tuple[int, int]:
        """(width, height) in pixels."""
        return self.texture.size

    def resize(self, size: tuple[int, int]) -> None:
        """Reallocate at `size`; the contents become undefined."""
        with _KeptBindings():
            self.framebuffer.resize(*size)

    def release(self) -> None:
        """Delete the texture and framebuffer."""
        self.framebuffer.release()
        self.texture.release()


class Compositor:
    """Puts layers and backdrops on the host's framebuffer.

    Args:
        calls: the GL entry points.
    """

    def __init__(self, calls: Any) -> None:
        self.calls = calls
        self.blit = ShaderProgram.from_package("ui_blit", strict=False)
        self.blit["u_layer"] = 0
        self._rects_location = GL.glGetUniformLocation(self.blit.id, "u_rects")
        self._viewport_location = GL.glGetUniformLocation(self.blit.id, "u_viewport")
        self._viewport_value: tuple[int, int] | None = None
        self._rects = (ctypes.c_float * (4 * BLEND_RECTS))()
        self.vao = VertexArray()

    def clear_bands(self, bands: Sequence[Band], size: tuple[int, int]) -> int:
        """Fill backdrop bands with scissored clears; returns the pixels cleared."""
        calls = self.calls
        width, height = size
        cleared = 0
        for top, bottom, (r, g, b, a) in bands:
            # A whole-viewport clear without a scissor is the cheapest operation there is
            # (llvmpipe folds it into the clear the host did); a scissored one is a fill.
            whole = top == 0 and bottom == height
            if not whole:
                calls.glEnable(GL.GL_SCISSOR_TEST)
                calls.glScissor(0, height - bottom, width, bottom - top)
            calls.glClearColor(r, g, b, a)
            calls.glClear(GL.GL_COLOR_BUFFER_BIT)
            if not whole:
                calls.glDisable(GL.GL_SCISSOR_TEST)
            cleared += width * (bottom - top)
        return cleared

    def clear_only(self, bands: Sequence[Band], size: tuple[int, int], preserve: bool) -> int:
        """A backdrop and nothing else: the clears, saving and restoring only the state
        a clear depends on (the full snapshot costs several times the clear itself)."""
        with ClearAndBlitState(self.calls, preserve, scissored=scissored(bands, size)):
            return self.clear_bands(bands, size)

    def copy(self, layer: Layer, host_framebuffer: int, rects: Sequence[Rect],
             size: tuple[int, int], preserve: bool = True) -> None:
        """Copy `rects` of an opaque layer onto the host's framebuffer (the read
        framebuffer is put back when `preserve`)."""
        self.copy_rects(layer.framebuffer.id, host_framebuffer, rects, size, preserve)

    def copy_rects(self, source: int, target: int, rects: Sequence[Rect],
                   size: tuple[int, int], preserve: bool = True) -> None:
        """Copy `rects` (top-left origin) from framebuffer `source` to `target` (the
        read framebuffer is put back when `preserve`; `target` stays bound for drawing)."""
        calls = self.calls
        height = size[1]
        read = get_integer(GL.GL_READ_FRAMEBUFFER_BINDING) if preserve else 0
        calls.glBindFramebuffer(GL.GL_READ_FRAMEBUFFER, source)
        calls.glBindFramebuffer(GL.GL_DRAW_FRAMEBUFFER, target)
        for x, y, w, h in rects:
            x0, y0 = int(x), height - int(y + h)
            calls.glBlitFramebuffer(x0, y0, x0 + int(w), y0 + int(h), x0, y0, x0 + int(w),
                                    y0 + int(h), GL.GL_COLOR_BUFFER_BIT, GL.GL_NEAREST)
        calls.glBindFramebuffer(GL.GL_READ_FRAMEBUFFER, read)

    def blend(self, texture: int, host_framebuffer: int, rects: Sequence[Rect],
              size: tuple[int, int], program: int) -> None:
        """Blend `rects` of a layer's `texture` over the host's framebuffer, then rebind
        `program`: one draw of a quad per rectangle (`BLEND_RECTS` at most a draw), not a
        scissored draw each (each costs llvmpipe a state validation on the calling thread)."""
        calls = self.calls
        width, height = size
        calls.glBindFramebuffer(GL.GL_DRAW_FRAMEBUFFER, host_framebuffer)
        calls.glUseProgram(self.blit.id)
        if size != self._viewport_value:  # the program keeps it: set when it changes
            calls.glUniform2f(self._viewport_location, float(width), float(height))
            self._viewport_value = size
        calls.glActiveTexture(GL.GL_TEXTURE0)
        calls.glBindTexture(GL.GL_TEXTURE_2D, texture)
        calls.glBindVertexArray(self.vao.id)
        corners = self._rects
        for first in range(0, len(rects), BLEND_RECTS):
            batch = rects[first:first + BLEND_RECTS]
            for index, (x, y, w, h) in enumerate(batch):
                x0, y1 = int(x), height - int(y)
                corners[4 * index:4 * index + 4] = [x0, y1 - int(h), x0 + int(w), y1]
            calls.glUniform4fv(self._rects_location, len(batch), corners)
            calls.glDrawArrays(GL.GL_TRIANGLES, 0, 6 * len(batch))
        calls.glUseProgram(program)

    def release(self) -> None:
        """Delete the blit program and its vertex array."""
        self.blit.release()
        self.vao.release()
