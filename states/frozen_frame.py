"""The game's last 3D frame, kept while the game is frozen under the pause screen.

A paused game does not move: its camera, lights and orbs stay as they were. So
instead of rendering the whole SSAO scene again every frame (tens of
milliseconds on a software rasterizer, for a picture that does not change), the
pause shows a copy of the last one: one blit per frame. The copy is made from
the window's framebuffer right after the scene and the orbs are drawn, before
the HUD, and is dropped when the window changes size.
"""

from __future__ import annotations

from typing import Any


class FrozenFrame:
    """A copy of the window's colour, taken with `keep` and put back with `show`.

    GL objects are made on the first `keep` and freed by `release`.
    """

    def __init__(self) -> None:
        self._texture: Any = None
        self._framebuffer: Any = None
        self.size: tuple[int, int] | None = None
        """The size of the frame held, or None when none is."""

    def keep(self, size: tuple[int, int]) -> None:
        """Copy the bound draw framebuffer's colour (`size` pixels) into the frame held."""
        from OpenGL import GL

        from guikit.gl import Framebuffer, Texture2D

        width, height = size
        target = GL.glGetIntegerv(GL.GL_DRAW_FRAMEBUFFER_BINDING)  # before a new one binds
        if self._framebuffer is None or self._framebuffer.size != (width, height):
            self.release()
            self._texture = Texture2D(width, height, "rgba8", filter="nearest")
            self._framebuffer = Framebuffer(self._texture)
        GL.glBindFramebuffer(GL.GL_READ_FRAMEBUFFER, target)
        # The window's own framebuffer is read from the buffer being drawn (the back one;
        # a pbuffer's default read buffer may be another).
        GL.glReadBuffer(GL.GL_BACK if int(target) == 0 else GL.GL_COLOR_ATTACHMENT0)
        GL.glBindFramebuffer(GL.GL_DRAW_FRAMEBUFFER, self._framebuffer.id)
        GL.glBlitFramebuffer(0, 0, width, height, 0, 0, width, height,
                             GL.GL_COLOR_BUFFER_BIT, GL.GL_NEAREST)
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, target)
        self.size = (width, height)

    def show(self, size: tuple[int, int]) -> bool:
        """Draw the frame held into the bound framebuffer; False when none of `size` is held."""
        if self.size != tuple(size) or self._framebuffer is None:
            return False
        from OpenGL import GL

        width, height = size
        target = GL.glGetIntegerv(GL.GL_DRAW_FRAMEBUFFER_BINDING)
        GL.glBindFramebuffer(GL.GL_READ_FRAMEBUFFER, self._framebuffer.id)
        GL.glBindFramebuffer(GL.GL_DRAW_FRAMEBUFFER, target)
        GL.glBlitFramebuffer(0, 0, width, height, 0, 0, width, height,
                             GL.GL_COLOR_BUFFER_BIT, GL.GL_NEAREST)
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, target)
        return True

    def forget(self) -> None:
        """Drop the frame held (the scene moved on); the GL objects stay for the next."""
        self.size = None

    def release(self) -> None:
        """Free the GL objects; safe to call twice."""
        for obj in (self._framebuffer, self._texture):
            if obj is not None:
                obj.release()
        self._framebuffer = self._texture = None
        self.size = None


__all__ = ["FrozenFrame"]
