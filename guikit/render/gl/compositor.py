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
# Off for a blended composite: each would change what it draws, or draw nothing.
_BLEND_OFF = (GL.GL_DEPTH_TEST, GL.GL_CULL_FACE, GL.GL_SCISSOR_TEST, GL.GL_STENCIL_TEST,
              GL.GL_FRAMEBUFFER_SRGB, GL.GL_RASTERIZER_DISCARD, GL.GL_COLOR_LOGIC_OP,
              GL.GL_SAMPLE_ALPHA_TO_COVERAGE, GL.GL_SAMPLE_COVERAGE, GL.GL_SAMPLE_MASK)
# Premultiplied blending: (src RGB, dst RGB, src alpha, dst alpha, equation RGB, alpha).
_PREMULTIPLIED = (GL.GL_ONE, GL.GL_ONE_MINUS_SRC_ALPHA, GL.GL_ONE, GL.GL_ONE_MINUS_SRC_ALPHA,
                  GL.GL_FUNC_ADD, GL.GL_FUNC_ADD)
_BLEND_QUERIES = (GL.GL_BLEND_SRC_RGB, GL.GL_BLEND_DST_RGB, GL.GL_BLEND_SRC_ALPHA,
                  GL.GL_BLEND_DST_ALPHA, GL.GL_BLEND_EQUATION_RGB, GL.GL_BLEND_EQUATION_ALPHA)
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


class BlendState:
    """Saves, sets and puts back only what one blended draw of a layer's rectangles with
    the blit program obeys or changes: the program, the vertex array, unit 0's 2D texture
    and sampler and the active unit, the blending switch, functions and equations, the
    depth / cull / scissor / stencil / sRGB / rasterizer-discard / logic-op /
    sample-coverage switches, the polygon mode, the colour mask and the viewport. The
    draw framebuffer is the host's, bound as found; the array buffer, the scissor box,
    the clear colour, the depth mask, the read framebuffer and the other texture units
    are not touched. What is already as the draw needs it is neither set nor put back.

    An unchanged see-through layer over a frame the host cleared (a still page of text
    under which a game draws) is this draw and nothing else: the full snapshot, the UI
    program's state and restoring both cost more than the draw's own calls.
    """

    __slots__ = ("_active", "_blend", "_blend_on", "_draw", "_mask", "_on", "_polygon",
                 "_program", "_sampler", "_texture", "_vao", "_viewport", "_viewport_set")

    def __init__(self) -> None:
        buffer = ctypes.c_int * 4
        self._draw, self._program, self._vao, self._active = buffer(), buffer(), buffer(), buffer()
        self._texture, self._sampler, self._polygon, self._viewport = (
            buffer(), buffer(), buffer(), buffer())
        self._blend = [buffer() for _ in _BLEND_QUERIES]
        self._mask = (ctypes.c_ubyte * 4)()
        self._on: list[int] = []
        self._blend_on = True
        self._viewport_set = False

    def enter(self, calls: Any, size: tuple[int, int]) -> int:
        """Save the state above and set it as the blend needs; returns the draw framebuffer
        (the host's)."""
        get = calls.glGetIntegerv
        get(GL.GL_DRAW_FRAMEBUFFER_BINDING, self._draw)
        get(GL.GL_CURRENT_PROGRAM, self._program)
        get(GL.GL_VERTEX_ARRAY_BINDING, self._vao)
        get(GL.GL_ACTIVE_TEXTURE, self._active)
        if self._active[0] != GL.GL_TEXTURE0:
            calls.glActiveTexture(GL.GL_TEXTURE0)
        get(GL.GL_TEXTURE_BINDING_2D, self._texture)
        get(GL.GL_SAMPLER_BINDING, self._sampler)
        if self._sampler[0]:
            # A sampler object on unit 0 would override the layer's nearest filtering.
            calls.glBindSampler(0, 0)
        get(GL.GL_POLYGON_MODE, self._polygon)
        if self._polygon[0] != GL.GL_FILL:
            calls.glPolygonMode(GL.GL_FRONT_AND_BACK, GL.GL_FILL)
        mask = self._mask
        calls.glGetBooleanv(GL.GL_COLOR_WRITEMASK, mask)
        if not (mask[0] and mask[1] and mask[2] and mask[3]):
            calls.glColorMask(GL.GL_TRUE, GL.GL_TRUE, GL.GL_TRUE, GL.GL_TRUE)
        viewport = self._viewport
        get(GL.GL_VIEWPORT, viewport)
        width, height = size
        self._viewport_set = not (viewport[0] == 0 and viewport[1] == 0
                                  and viewport[2] == width and viewport[3] == height)
        if self._viewport_set:
            calls.glViewport(0, 0, width, height)
        is_enabled, disable = calls.glIsEnabled, calls.glDisable
        self._on = on = [cap for cap in _BLEND_OFF if is_enabled(cap)]
        for cap in on:
            disable(cap)
        self._blend_on = bool(is_enabled(GL.GL_BLEND))
        if not self._blend_on:
            calls.glEnable(GL.GL_BLEND)
        blend = self._blend
        for name, value in zip(_BLEND_QUERIES, blend, strict=True):
            get(name, value)
        if (blend[0][0], blend[1][0], blend[2][0], blend[3][0]) != _PREMULTIPLIED[:4]:
            calls.glBlendFunc(GL.GL_ONE, GL.GL_ONE_MINUS_SRC_ALPHA)
        if blend[4][0] != GL.GL_FUNC_ADD or blend[5][0] != GL.GL_FUNC_ADD:
            calls.glBlendEquation(GL.GL_FUNC_ADD)
        return self._draw[0]

    def leave(self, calls: Any) -> None:
        """Put back what `enter` saved (the program, vertex array and unit 0's texture,
        which the blend binds, and whatever `enter` had to set)."""
        calls.glUseProgram(self._program[0])
        calls.glBindVertexArray(self._vao[0])
        calls.glBindTexture(GL.GL_TEXTURE_2D, self._texture[0])
        if self._sampler[0]:
            calls.glBindSampler(0, self._sampler[0])
        if self._active[0] != GL.GL_TEXTURE0:
            calls.glActiveTexture(self._active[0])
        if self._polygon[0] != GL.GL_FILL:
            calls.glPolygonMode(GL.GL_FRONT_AND_BACK, self._polygon[0])
        mask = self._mask
        if not (mask[0] and mask[1] and mask[2] and mask[3]):
            calls.glColorMask(mask[0], mask[1], mask[2], mask[3])
        if self._viewport_set:
            viewport = self._viewport
            calls.glViewport(viewport[0], viewport[1], viewport[2], viewport[3])
        for cap in self._on:
            calls.glEnable(cap)
        if not self._blend_on:
            calls.glDisable(GL.GL_BLEND)
        blend = self._blend
        if (blend[0][0], blend[1][0], blend[2][0], blend[3][0]) != _PREMULTIPLIED[:4]:
            calls.glBlendFuncSeparate(blend[0][0], blend[1][0], blend[2][0], blend[3][0])
        if blend[4][0] != GL.GL_FUNC_ADD or blend[5][0] != GL.GL_FUNC_ADD:
            calls.glBlendEquationSeparate(blend[4][0], blend[5][0])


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
        # The rectangles and viewport height u_rects holds (None: unknown), so a still
        # layer's composite sets it once.
        self._rects_value: tuple[list[Rect], int] | None = None
        self.vao = VertexArray()
        self.blend_state = BlendState()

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
        calls.glBindFramebuffer(GL.GL_DRAW_FRAMEBUFFER, host_framebuffer)
        calls.glActiveTexture(GL.GL_TEXTURE0)
        self._draw_rects(texture, rects, size)
        calls.glUseProgram(program)

    def blend_alone(self, texture: int, rects: Sequence[Rect], size: tuple[int, int]) -> int:
        """Blend `rects` of a layer's `texture` over the bound draw framebuffer, saving and
        putting back only the state that draw obeys or changes (`BlendState`): for a
        flush that is this composite and nothing else. Returns the framebuffer drawn on."""
        calls = self.calls
        state = self.blend_state
        host = state.enter(calls, size)
        try:
            self._draw_rects(texture, rects, size)
        finally:
            state.leave(calls)
        return host

    def _draw_rects(self, texture: int, rects: Sequence[Rect], size: tuple[int, int]) -> None:
        """The blend's draw, with unit 0 active and the pipeline state set."""
        calls = self.calls
        width, height = size
        calls.glUseProgram(self.blit.id)
        if size != self._viewport_value:  # the program keeps it: set when it changes
            calls.glUniform2f(self._viewport_location, float(width), float(height))
            self._viewport_value = size
        calls.glBindTexture(GL.GL_TEXTURE_2D, texture)
        calls.glBindVertexArray(self.vao.id)
        if len(rects) <= BLEND_RECTS:
            # One draw; u_rects is set only when the rectangles changed (a still layer
            # composites the same ones every frame, and only guikit uses this program).
            wanted = (list(rects), height)
            if wanted != self._rects_value:
                self._set_rects(rects, height)
                self._rects_value = wanted
            calls.glDrawArrays(GL.GL_TRIANGLES, 0, 6 * len(rects))
            return
        self._rects_value = None
        for first in range(0, len(rects), BLEND_RECTS):
            batch = rects[first:first + BLEND_RECTS]
            self._set_rects(batch, height)
            calls.glDrawArrays(GL.GL_TRIANGLES, 0, 6 * len(batch))

    def _set_rects(self, rects: Sequence[Rect], height: int) -> None:
        corners = self._rects
        for index, (x, y, w, h) in enumerate(rects):
            x0, y1 = int(x), height - int(y)
            corners[4 * index:4 * index + 4] = [x0, y1 - int(h), x0 + int(w), y1]
        self.calls.glUniform4fv(self._rects_location, len(rects), corners)

    def release(self) -> None:
        """Delete the blit program and its vertex array."""
        self.blit.release()
        self.vao.release()
