"""Framebuffer objects over `Texture2D` attachments."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from OpenGL import GL

from guikit.gl.context import require_context
from guikit.gl.resource import GLObject
from guikit.gl.texture import Texture2D

_STATUS_NAMES = {
    GL.GL_FRAMEBUFFER_UNDEFINED: "GL_FRAMEBUFFER_UNDEFINED",
    GL.GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT: "GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT",
    GL.GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT: "GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT",
    GL.GL_FRAMEBUFFER_INCOMPLETE_DRAW_BUFFER: "GL_FRAMEBUFFER_INCOMPLETE_DRAW_BUFFER",
    GL.GL_FRAMEBUFFER_INCOMPLETE_READ_BUFFER: "GL_FRAMEBUFFER_INCOMPLETE_READ_BUFFER",
    GL.GL_FRAMEBUFFER_UNSUPPORTED: "GL_FRAMEBUFFER_UNSUPPORTED",
    GL.GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE: "GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE",
    GL.GL_FRAMEBUFFER_INCOMPLETE_LAYER_TARGETS: "GL_FRAMEBUFFER_INCOMPLETE_LAYER_TARGETS",
}


class FramebufferError(RuntimeError):
    """A framebuffer is incomplete; the message names GL's status."""

    def __init__(self, message: str, status: str):
        super().__init__(message)
        self.status = status


def read_pixels(x: int, y: int, width: int, height: int, fmt: str = "rgba8") -> np.ndarray:
    """Read a rectangle of the bound read framebuffer, rows top first (image order).

    Args:
        x: left edge in pixels.
        y: bottom edge in pixels (GL's origin is the bottom-left corner).
        width: width in pixels.
        height: height in pixels.
        fmt: "rgba8" (uint8 RGBA), "rgba32f" (float RGBA), "r32f" (float red) or
            "depth" (float depth in [0, 1]).
    """
    layouts = {
        "rgba8": (GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, 4, np.uint8),
        "rgba32f": (GL.GL_RGBA, GL.GL_FLOAT, 4, np.float32),
        "r32f": (GL.GL_RED, GL.GL_FLOAT, 1, np.float32),
        "depth": (GL.GL_DEPTH_COMPONENT, GL.GL_FLOAT, 1, np.float32),
    }
    if fmt not in layouts:
        raise ValueError(f"unknown read format {fmt!r}; choose one of {sorted(layouts)}")
    pixel_format, pixel_type, components, dtype = layouts[fmt]
    out = np.empty((height, width, components), dtype=dtype)
    GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
    GL.glReadPixels(x, y, width, height, pixel_format, pixel_type, out)
    return np.flipud(out)


class Framebuffer(GLObject):
    """A framebuffer rendering into textures.

    Args:
        color: the colour attachments, in draw-buffer order (may be empty).
        depth: an optional depth texture ("depth24" or "depth32f").
        check: verify completeness right away (raises `FramebufferError`).
    """

    def __init__(
        self,
        color: Texture2D | Sequence[Texture2D] = (),
        depth: Texture2D | None = None,
        *,
        check: bool = True,
    ):
        require_context("Framebuffer")
        super().__init__()
        self.color = [color] if isinstance(color, Texture2D) else list(color)
        self.depth = depth
        self._id = int(GL.glGenFramebuffers(1))
        self._attach()
        if check:
            self.check()

    @property
    def size(self) -> tuple[int, int]:
        """(width, height) of the attachments."""
        first = self.color[0] if self.color else self.depth
        return first.size if first is not None else (0, 0)

    def _attach(self) -> None:
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, self.id)
        for index, texture in enumerate(self.color):
            GL.glFramebufferTexture2D(GL.GL_FRAMEBUFFER, GL.GL_COLOR_ATTACHMENT0 + index,
                                      GL.GL_TEXTURE_2D, texture.id, 0)
        if self.depth is not None:
            GL.glFramebufferTexture2D(GL.GL_FRAMEBUFFER, GL.GL_DEPTH_ATTACHMENT,
                                      GL.GL_TEXTURE_2D, self.depth.id, 0)
        if self.color:
            GL.glDrawBuffers(len(self.color),
                             [GL.GL_COLOR_ATTACHMENT0 + i for i in range(len(self.color))])
        else:
            GL.glDrawBuffer(GL.GL_NONE)
            GL.glReadBuffer(GL.GL_NONE)

    def check(self) -> None:
        """Raise `FramebufferError` naming GL's status unless the framebuffer is complete."""
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, self.id)
        status = GL.glCheckFramebufferStatus(GL.GL_FRAMEBUFFER)
        if status != GL.GL_FRAMEBUFFER_COMPLETE:
            name = _STATUS_NAMES.get(status, f"status 0x{int(status):04x}")
            raise FramebufferError(f"framebuffer is incomplete: {name}", name)

    def use(self) -> None:
        """Bind for drawing and reading, and set the viewport to the attachments' size."""
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, self.id)
        width, height = self.size
        GL.glViewport(0, 0, width, height)

    def clear(
        self, color: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 0.0), depth: float = 1.0
    ) -> None:
        """Bind and clear every attachment (colour to `color`, depth to `depth`)."""
        self.use()
        GL.glClearColor(*color)
        GL.glClearDepth(depth)
        mask = GL.GL_COLOR_BUFFER_BIT if self.color else 0
        if self.depth is not None:
            mask |= GL.GL_DEPTH_BUFFER_BIT
        GL.glClear(mask)

    def resize(self, width: int, height: int) -> None:
        """Resize every attachment and reattach them."""
        for texture in [*self.color, *([self.depth] if self.depth else [])]:
            texture.resize(width, height)
        self._attach()
        self.check()

    def read(self, attachment: int = 0, fmt: str = "rgba8") -> np.ndarray:
        """Read a colour attachment (or the depth, with fmt="depth"), rows top first."""
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, self.id)
        if fmt != "depth":
            GL.glReadBuffer(GL.GL_COLOR_ATTACHMENT0 + attachment)
        width, height = self.size
        return read_pixels(0, 0, width, height, fmt)

    @staticmethod
    def use_default(width: int, height: int) -> None:
        """Bind the window's framebuffer and set the viewport to (width, height)."""
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, 0)
        GL.glViewport(0, 0, width, height)

    def _release(self) -> None:
        GL.glDeleteFramebuffers(1, [self._id])
