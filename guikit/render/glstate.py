"""A lean save / restore of the GL state the UI renderer touches.

guikit.gl.GLStateSnapshot covers more state, through PyOpenGL's wrapped
glGet calls (tens of microseconds each). The UI renderer saves and restores
around every flush, and an unchanged frame has a budget of a few hundred
microseconds, so this one uses PyOpenGL's raw entry points into preallocated
ctypes buffers (about two microseconds a query) and covers exactly what
`GLRenderer` changes.
"""

from __future__ import annotations

import ctypes

from OpenGL import GL
from OpenGL.raw.GL.VERSION import GL_1_0 as _gl10  # noqa: N811 - a module, not a constant

_CAPABILITIES = (GL.GL_BLEND, GL.GL_DEPTH_TEST, GL.GL_CULL_FACE, GL.GL_SCISSOR_TEST,
                 GL.GL_STENCIL_TEST, GL.GL_FRAMEBUFFER_SRGB)
_INTEGERS = (GL.GL_CURRENT_PROGRAM, GL.GL_VERTEX_ARRAY_BINDING, GL.GL_ARRAY_BUFFER_BINDING,
             GL.GL_DRAW_FRAMEBUFFER_BINDING, GL.GL_READ_FRAMEBUFFER_BINDING,
             GL.GL_ACTIVE_TEXTURE, GL.GL_BLEND_SRC_RGB, GL.GL_BLEND_DST_RGB,
             GL.GL_BLEND_SRC_ALPHA, GL.GL_BLEND_DST_ALPHA, GL.GL_BLEND_EQUATION_RGB,
             GL.GL_BLEND_EQUATION_ALPHA)


class UIStateSnapshot:
    """Saves program, vertex array, array buffer, framebuffers, texture unit 0, blending,
    the enabled flags of blend / depth / cull / scissor / stencil / sRGB, colour mask,
    viewport, scissor box and clear colour; `restore` puts them back."""

    def __init__(self) -> None:
        self._ints = [(ctypes.c_int * 4)() for _ in _INTEGERS]
        self._enabled = [False] * len(_CAPABILITIES)
        self._viewport = (ctypes.c_int * 4)()
        self._scissor = (ctypes.c_int * 4)()
        self._mask = (ctypes.c_ubyte * 4)()
        self._clear = (ctypes.c_float * 4)()
        self._texture = (ctypes.c_int * 4)()

    def capture(self) -> None:
        """Record the current state."""
        get = _gl10.glGetIntegerv
        for name, buffer in zip(_INTEGERS, self._ints, strict=True):
            get(name, buffer)
        is_enabled = _gl10.glIsEnabled
        self._enabled = [bool(is_enabled(cap)) for cap in _CAPABILITIES]
        get(GL.GL_VIEWPORT, self._viewport)
        get(GL.GL_SCISSOR_BOX, self._scissor)
        _gl10.glGetBooleanv(GL.GL_COLOR_WRITEMASK, self._mask)
        _gl10.glGetFloatv(GL.GL_COLOR_CLEAR_VALUE, self._clear)
        GL.glActiveTexture(GL.GL_TEXTURE0)
        get(GL.GL_TEXTURE_BINDING_2D, self._texture)

    def restore(self) -> None:
        """Put back what `capture` recorded."""
        (program, vertex_array, array_buffer, draw_fb, read_fb, active, src_rgb, dst_rgb,
         src_alpha, dst_alpha, eq_rgb, eq_alpha) = (buffer[0] for buffer in self._ints)
        GL.glActiveTexture(GL.GL_TEXTURE0)
        GL.glBindTexture(GL.GL_TEXTURE_2D, self._texture[0])
        GL.glActiveTexture(active)
        GL.glUseProgram(program)
        GL.glBindVertexArray(vertex_array)
        GL.glBindBuffer(GL.GL_ARRAY_BUFFER, array_buffer)
        GL.glBindFramebuffer(GL.GL_DRAW_FRAMEBUFFER, draw_fb)
        GL.glBindFramebuffer(GL.GL_READ_FRAMEBUFFER, read_fb)
        enable, disable = _gl10.glEnable, _gl10.glDisable
        for cap, on in zip(_CAPABILITIES, self._enabled, strict=True):
            (enable if on else disable)(cap)
        GL.glBlendFuncSeparate(src_rgb, dst_rgb, src_alpha, dst_alpha)
        GL.glBlendEquationSeparate(eq_rgb, eq_alpha)
        mask = self._mask
        GL.glColorMask(mask[0], mask[1], mask[2], mask[3])
        viewport, scissor, clear = self._viewport, self._scissor, self._clear
        GL.glViewport(viewport[0], viewport[1], viewport[2], viewport[3])
        GL.glScissor(scissor[0], scissor[1], scissor[2], scissor[3])
        GL.glClearColor(clear[0], clear[1], clear[2], clear[3])

    @property
    def draw_framebuffer(self) -> int:
        """The draw framebuffer that was bound at `capture`."""
        return self._ints[3][0]

    @property
    def viewport(self) -> tuple[int, int, int, int]:
        """The viewport at `capture`."""
        v = self._viewport
        return (v[0], v[1], v[2], v[3])


_ONE_INT = (ctypes.c_int * 4)()


def current_draw_framebuffer() -> int:
    """The GL name of the bound draw framebuffer (one raw query)."""
    _gl10.glGetIntegerv(GL.GL_DRAW_FRAMEBUFFER_BINDING, _ONE_INT)
    return int(_ONE_INT[0])


def sample_buffers() -> int:
    """GL_SAMPLE_BUFFERS of the bound draw framebuffer (1 when it is multisampled)."""
    _gl10.glGetIntegerv(GL.GL_SAMPLE_BUFFERS, _ONE_INT)
    return int(_ONE_INT[0])
