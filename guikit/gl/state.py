"""Saving and restoring the GL state an embedded renderer touches.

guikit draws inside other people's GL contexts (a pygame OPENGL window, a
pysdl2 app). Whatever it changes, it must put back, or the host's next draw
call silently goes wrong. `GLStateSnapshot` records the state listed below on
entry and restores it on exit.

The UI renderer takes a snapshot around every flush, and an unchanged frame
has a budget of a few hundred microseconds. PyOpenGL's wrapped ``glGet*``
calls cost tens of microseconds each, so the queries go through the driver's
entry points (`guikit.gl.calls`: without PyOpenGL's error check unless
``GUIKIT_GL_DEBUG`` asks for it) into ctypes buffers allocated once.
"""

from __future__ import annotations

import ctypes
from types import TracebackType

from OpenGL import GL

from guikit.gl.calls import default_calls

CAPABILITIES = (GL.GL_BLEND, GL.GL_DEPTH_TEST, GL.GL_SCISSOR_TEST, GL.GL_CULL_FACE,
                GL.GL_STENCIL_TEST, GL.GL_FRAMEBUFFER_SRGB, GL.GL_RASTERIZER_DISCARD,
                GL.GL_COLOR_LOGIC_OP, GL.GL_SAMPLE_ALPHA_TO_COVERAGE, GL.GL_SAMPLE_COVERAGE,
                GL.GL_SAMPLE_MASK)
"""The switches a snapshot saves, in the order `restore(left_enabled=...)` takes them."""
_CAPABILITIES = CAPABILITIES
_INTEGERS = (GL.GL_CURRENT_PROGRAM, GL.GL_VERTEX_ARRAY_BINDING, GL.GL_ARRAY_BUFFER_BINDING,
             GL.GL_DRAW_FRAMEBUFFER_BINDING, GL.GL_READ_FRAMEBUFFER_BINDING,
             GL.GL_ACTIVE_TEXTURE, GL.GL_BLEND_SRC_RGB, GL.GL_BLEND_DST_RGB,
             GL.GL_BLEND_SRC_ALPHA, GL.GL_BLEND_DST_ALPHA, GL.GL_BLEND_EQUATION_RGB,
             GL.GL_BLEND_EQUATION_ALPHA, GL.GL_DEPTH_FUNC, GL.GL_PACK_ALIGNMENT,
             GL.GL_UNPACK_ALIGNMENT, GL.GL_POLYGON_MODE)
# Left out by GLStateSnapshot(full=False): state a caller never changes, or restores itself.
_OPTIONAL = frozenset({GL.GL_READ_FRAMEBUFFER_BINDING, GL.GL_DEPTH_FUNC, GL.GL_PACK_ALIGNMENT,
                       GL.GL_UNPACK_ALIGNMENT})
_ONE_INT = (ctypes.c_int * 4)()


def get_integer(name: int) -> int:
    """One ``glGetIntegerv`` query, through the raw entry point (no array wrapping)."""
    default_calls().glGetIntegerv(name, _ONE_INT)
    return int(_ONE_INT[0])


def current_draw_framebuffer() -> int:
    """The GL name of the bound draw framebuffer."""
    return get_integer(GL.GL_DRAW_FRAMEBUFFER_BINDING)


def sample_buffers() -> int:
    """GL_SAMPLE_BUFFERS of the bound draw framebuffer (1 when it is multisampled)."""
    return get_integer(GL.GL_SAMPLE_BUFFERS)


# What a texture upload reads its pixels through, and the values guikit's uploads need.
_UNPACK_DEFAULTS = ((GL.GL_UNPACK_ROW_LENGTH, 0), (GL.GL_UNPACK_SKIP_ROWS, 0),
                    (GL.GL_UNPACK_SKIP_PIXELS, 0), (GL.GL_UNPACK_IMAGE_HEIGHT, 0),
                    (GL.GL_UNPACK_SKIP_IMAGES, 0), (GL.GL_UNPACK_SWAP_BYTES, 0))


class DefaultUnpacking:
    """Around a texture upload: no pixel-unpack buffer bound, no row length, skips or
    byte swapping, and pack and unpack alignment as they were afterwards.

    A host's GL_PIXEL_UNPACK_BUFFER would make the upload read from that buffer (or
    raise a GLError), and its GL_UNPACK_ROW_LENGTH or SKIP_ROWS would garble the
    atlas. Only uploads pay for the queries, so an unchanged frame costs nothing.
    """

    __slots__ = ("_alignments", "_buffer", "_changed")

    def __enter__(self) -> DefaultUnpacking:
        gl = default_calls()
        self._buffer = get_integer(GL.GL_PIXEL_UNPACK_BUFFER_BINDING)
        if self._buffer:
            gl.glBindBuffer(GL.GL_PIXEL_UNPACK_BUFFER, 0)
        self._changed = []
        for name, default in _UNPACK_DEFAULTS:
            value = get_integer(name)
            if value != default:
                self._changed.append((name, value))
                gl.glPixelStorei(name, default)
        self._alignments = (get_integer(GL.GL_UNPACK_ALIGNMENT),
                            get_integer(GL.GL_PACK_ALIGNMENT))
        return self

    def __exit__(self, *exc: object) -> None:
        gl = default_calls()
        for name, value in self._changed:
            gl.glPixelStorei(name, value)
        # PyOpenGL's image calls set both alignments themselves.
        gl.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, self._alignments[0])
        gl.glPixelStorei(GL.GL_PACK_ALIGNMENT, self._alignments[1])
        if self._buffer:
            gl.glBindBuffer(GL.GL_PIXEL_UNPACK_BUFFER, self._buffer)


class GLStateSnapshot:
    """Saves and restores program, vertex array (and so the element buffer), array
    buffer, draw and read framebuffers, blending, depth function and mask, the
    blend / depth / scissor / cull / stencil / sRGB / rasterizer-discard / logic-op
    switches and the three sample-coverage switches, polygon mode, colour mask,
    viewport, scissor box, clear colour, pixel pack and unpack alignment, the 2D
    textures bound to the first `texture_units` units, and the sampler object bound
    to unit 0.

    Use it as a context manager, or call `capture` and `restore` (a snapshot can
    be captured again and again without allocating).

    Args:
        texture_units: how many texture units, from unit 0, to save.
        full: False leaves out the read framebuffer, the depth function and mask and
            the pixel pack and unpack alignment, for a caller that never changes them
            or puts them back itself (each query and restore costs a GL call).
        scissor_and_clear: False leaves the scissor box and the clear colour out of
            `capture`, for a caller that calls `save_scissor_and_clear` before it first
            changes either (a flush that neither clears nor scissors saves two queries
            and two calls back).
    """

    def __init__(self, texture_units: int = 4, *, full: bool = True,
                 scissor_and_clear: bool = True) -> None:
        self._gl = default_calls()
        self.full = full
        self.scissor_and_clear = scissor_and_clear
        self._names = tuple(name for name in _INTEGERS if full or name not in _OPTIONAL)
        self._ints = [(ctypes.c_int * 4)() for _ in _INTEGERS]
        self._queries = [(name, buffer) for name, buffer in zip(_INTEGERS, self._ints,
                                                                  strict=True)
                         if name in self._names]
        self._clear_saved = False
        self._enabled = [False] * len(_CAPABILITIES)
        self._viewport = (ctypes.c_int * 4)()
        self._scissor = (ctypes.c_int * 4)()
        self._color_mask = (ctypes.c_ubyte * 4)()
        self._depth_mask = (ctypes.c_ubyte * 4)()
        self._clear = (ctypes.c_float * 4)()
        self._textures = [(ctypes.c_int * 4)() for _ in range(texture_units)]
        self._sampler = (ctypes.c_int * 4)()

    def __enter__(self) -> GLStateSnapshot:
        self.capture()
        return self

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        traceback: TracebackType | None,
    ) -> None:
        self.restore()

    def capture(self) -> None:
        """Record the current state."""
        gl = self._gl
        get = gl.glGetIntegerv
        for name, buffer in self._queries:
            get(name, buffer)
        is_enabled = gl.glIsEnabled
        # (0 or 1, or a bool through PyOpenGL's checked calls: compared, never shown.)
        self._enabled = [is_enabled(cap) for cap in _CAPABILITIES]
        get(GL.GL_VIEWPORT, self._viewport)
        gl.glGetBooleanv(GL.GL_COLOR_WRITEMASK, self._color_mask)
        if self.full:
            gl.glGetBooleanv(GL.GL_DEPTH_WRITEMASK, self._depth_mask)
        self._clear_saved = False
        if self.scissor_and_clear:
            self.save_scissor_and_clear()
        active = self._ints[5][0]
        if len(self._textures) == 1 and active == GL.GL_TEXTURE0:
            get(GL.GL_TEXTURE_BINDING_2D, self._textures[0])
            get(GL.GL_SAMPLER_BINDING, self._sampler)
            return
        for unit, buffer in enumerate(self._textures):
            gl.glActiveTexture(GL.GL_TEXTURE0 + unit)
            get(GL.GL_TEXTURE_BINDING_2D, buffer)
            if unit == 0:
                get(GL.GL_SAMPLER_BINDING, self._sampler)
        gl.glActiveTexture(active)

    def save_scissor_and_clear(self) -> None:
        """Record the scissor box and the clear colour, once per `capture` (a snapshot
        made with ``scissor_and_clear=False`` puts them back only when this ran)."""
        if not self._clear_saved:
            self._gl.glGetIntegerv(GL.GL_SCISSOR_BOX, self._scissor)
            self._gl.glGetFloatv(GL.GL_COLOR_CLEAR_VALUE, self._clear)
            self._clear_saved = True

    def restore(self, left_enabled: tuple[bool, ...] | None = None,
                unchanged: frozenset[str] = frozenset()) -> None:
        """Put back what `capture` recorded.

        Args:
            left_enabled: what the caller left the blend, depth, scissor, cull, stencil
                and sRGB switches at (in that order), if it knows: a switch already
                back where it was captured is not set again.
            unchanged: state the caller promises it left as captured, not set again:
                any of "color_mask", "blend" (functions and equations), "viewport",
                "draw_framebuffer", "active_texture", "polygon_mode", "sampler".
        """
        (program, vertex_array, array_buffer, draw_fb, read_fb, active, src_rgb, dst_rgb,
         src_alpha, dst_alpha, eq_rgb, eq_alpha, depth_func, pack, unpack, polygon) = (
            buffer[0] for buffer in self._ints)
        gl = self._gl
        if "sampler" not in unchanged:
            gl.glBindSampler(0, self._sampler[0])
        if "polygon_mode" not in unchanged:
            gl.glPolygonMode(GL.GL_FRONT_AND_BACK, polygon)
        units = self._textures
        if len(units) == 1 and active == GL.GL_TEXTURE0:
            if "active_texture" not in unchanged:
                gl.glActiveTexture(GL.GL_TEXTURE0)
            gl.glBindTexture(GL.GL_TEXTURE_2D, units[0][0])
        else:
            for unit, buffer in enumerate(units):
                gl.glActiveTexture(GL.GL_TEXTURE0 + unit)
                gl.glBindTexture(GL.GL_TEXTURE_2D, buffer[0])
            gl.glActiveTexture(active)
        gl.glUseProgram(program)
        gl.glBindVertexArray(vertex_array)
        gl.glBindBuffer(GL.GL_ARRAY_BUFFER, array_buffer)
        if "draw_framebuffer" not in unchanged:
            gl.glBindFramebuffer(GL.GL_DRAW_FRAMEBUFFER, draw_fb)
        enable, disable = gl.glEnable, gl.glDisable
        left = left_enabled or (None,) * len(_CAPABILITIES)
        for cap, on, now in zip(_CAPABILITIES, self._enabled, left, strict=True):
            if now is None or now != on:
                (enable if on else disable)(cap)
        if "blend" not in unchanged:
            gl.glBlendFuncSeparate(src_rgb, dst_rgb, src_alpha, dst_alpha)
            gl.glBlendEquationSeparate(eq_rgb, eq_alpha)
        if self.full:
            gl.glBindFramebuffer(GL.GL_READ_FRAMEBUFFER, read_fb)
            gl.glDepthFunc(depth_func)
            gl.glDepthMask(self._depth_mask[0])
            gl.glPixelStorei(GL.GL_PACK_ALIGNMENT, pack)
            gl.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, unpack)
        mask, viewport, scissor, clear = (self._color_mask, self._viewport, self._scissor,
                                          self._clear)
        if "color_mask" not in unchanged:
            gl.glColorMask(mask[0], mask[1], mask[2], mask[3])
        if "viewport" not in unchanged:
            gl.glViewport(viewport[0], viewport[1], viewport[2], viewport[3])
        if self._clear_saved:
            gl.glScissor(scissor[0], scissor[1], scissor[2], scissor[3])
            gl.glClearColor(clear[0], clear[1], clear[2], clear[3])

    @property
    def color_mask(self) -> tuple[bool, bool, bool, bool]:
        """The colour write mask at `capture`."""
        m = self._color_mask
        return (bool(m[0]), bool(m[1]), bool(m[2]), bool(m[3]))

    @property
    def blend(self) -> tuple[int, int, int, int, int, int]:
        """(src RGB, dst RGB, src alpha, dst alpha, equation RGB, equation alpha) at `capture`."""
        ints = self._ints
        return (ints[6][0], ints[7][0], ints[8][0], ints[9][0], ints[10][0], ints[11][0])

    def enabled(self, capability: int) -> bool:
        """Whether a switch (GL_BLEND, GL_DEPTH_TEST, ...) was on at `capture`."""
        return bool(self._enabled[_CAPABILITIES.index(capability)])

    @property
    def switches(self) -> list[bool]:
        """Whether each of `CAPABILITIES` was on at `capture`, in that order (truthy
        values: 0 and 1 through the unchecked calls)."""
        return self._enabled

    @property
    def polygon_mode(self) -> int:
        """The polygon mode at `capture` (GL_FILL, GL_LINE or GL_POINT)."""
        return self._ints[15][0]

    @property
    def sampler(self) -> int:
        """The sampler object bound to texture unit 0 at `capture` (0 for none)."""
        return self._sampler[0]

    @property
    def draw_framebuffer(self) -> int:
        """The draw framebuffer that was bound at `capture`."""
        return self._ints[3][0]

    @property
    def viewport(self) -> tuple[int, int, int, int]:
        """The viewport at `capture`."""
        v = self._viewport
        return (v[0], v[1], v[2], v[3])
