"""Saving and restoring the GL state an embedded renderer touches.

guikit draws inside other people's GL contexts (a pygame OPENGL window, a
pysdl2 app). Whatever it changes, it must put back, or the host's next draw
call silently goes wrong. `GLStateSnapshot` records the state listed below on
entry and restores it on exit.
"""

from __future__ import annotations

from types import TracebackType

from OpenGL import GL

_CAPABILITIES = (GL.GL_BLEND, GL.GL_DEPTH_TEST, GL.GL_SCISSOR_TEST, GL.GL_CULL_FACE,
                 GL.GL_STENCIL_TEST, GL.GL_FRAMEBUFFER_SRGB)
_TEXTURE_UNITS = 4


class GLStateSnapshot:
    """A context manager that restores program, vertex array, buffers, blending,
    depth, scissor, culling, viewport, colour mask, bound textures (units 0-3)
    and framebuffers to what they were on entry.
    """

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
        get = GL.glGetIntegerv
        self.program = int(get(GL.GL_CURRENT_PROGRAM))
        self.vertex_array = int(get(GL.GL_VERTEX_ARRAY_BINDING))
        self.array_buffer = int(get(GL.GL_ARRAY_BUFFER_BINDING))
        self.draw_framebuffer = int(get(GL.GL_DRAW_FRAMEBUFFER_BINDING))
        self.read_framebuffer = int(get(GL.GL_READ_FRAMEBUFFER_BINDING))
        self.enabled = {cap: bool(GL.glIsEnabled(cap)) for cap in _CAPABILITIES}
        self.blend = [int(get(name)) for name in (
            GL.GL_BLEND_SRC_RGB, GL.GL_BLEND_DST_RGB, GL.GL_BLEND_SRC_ALPHA,
            GL.GL_BLEND_DST_ALPHA, GL.GL_BLEND_EQUATION_RGB, GL.GL_BLEND_EQUATION_ALPHA)]
        self.depth_mask = bool(GL.glGetBooleanv(GL.GL_DEPTH_WRITEMASK))
        self.depth_func = int(get(GL.GL_DEPTH_FUNC))
        self.color_mask = [bool(v) for v in GL.glGetBooleanv(GL.GL_COLOR_WRITEMASK)]
        self.viewport = [int(v) for v in get(GL.GL_VIEWPORT)]
        self.scissor = [int(v) for v in get(GL.GL_SCISSOR_BOX)]
        self.active_texture = int(get(GL.GL_ACTIVE_TEXTURE))
        self.textures = []
        for unit in range(_TEXTURE_UNITS):
            GL.glActiveTexture(GL.GL_TEXTURE0 + unit)
            self.textures.append(int(get(GL.GL_TEXTURE_BINDING_2D)))
        GL.glActiveTexture(self.active_texture)

    def restore(self) -> None:
        """Put back what `capture` recorded."""
        GL.glUseProgram(self.program)
        GL.glBindVertexArray(self.vertex_array)
        GL.glBindBuffer(GL.GL_ARRAY_BUFFER, self.array_buffer)
        GL.glBindFramebuffer(GL.GL_DRAW_FRAMEBUFFER, self.draw_framebuffer)
        GL.glBindFramebuffer(GL.GL_READ_FRAMEBUFFER, self.read_framebuffer)
        for cap, on in self.enabled.items():
            (GL.glEnable if on else GL.glDisable)(cap)
        src_rgb, dst_rgb, src_alpha, dst_alpha, eq_rgb, eq_alpha = self.blend
        GL.glBlendFuncSeparate(src_rgb, dst_rgb, src_alpha, dst_alpha)
        GL.glBlendEquationSeparate(eq_rgb, eq_alpha)
        GL.glDepthMask(self.depth_mask)
        GL.glDepthFunc(self.depth_func)
        GL.glColorMask(*self.color_mask)
        GL.glViewport(*self.viewport)
        GL.glScissor(*self.scissor)
        for unit, texture in enumerate(self.textures):
            GL.glActiveTexture(GL.GL_TEXTURE0 + unit)
            GL.glBindTexture(GL.GL_TEXTURE_2D, texture)
        GL.glActiveTexture(self.active_texture)
