"""Thin PyOpenGL wrappers: programs, textures, framebuffers, buffers, vertex arrays.

Nothing here calls GL at import time, but importing this package imports
PyOpenGL; `import guikit` alone does not import it. Every wrapper checks for a
current context when made, has an idempotent `release()`, and works as a
context manager.
"""

from guikit.gl.buffer import Buffer, FullscreenTriangle, VertexArray
from guikit.gl.context import (
    GLContextError,
    GLUnavailableError,
    gl_info,
    has_current_context,
    require_context,
)
from guikit.gl.framebuffer import Framebuffer, FramebufferError, read_pixels
from guikit.gl.resource import GLObject
from guikit.gl.shader import ShaderError, ShaderProgram
from guikit.gl.state import GLStateSnapshot
from guikit.gl.texture import FORMATS, Texture2D

__all__ = [
    "FORMATS",
    "Buffer",
    "Framebuffer",
    "FramebufferError",
    "FullscreenTriangle",
    "GLContextError",
    "GLObject",
    "GLStateSnapshot",
    "GLUnavailableError",
    "ShaderError",
    "ShaderProgram",
    "Texture2D",
    "VertexArray",
    "gl_info",
    "has_current_context",
    "read_pixels",
    "require_context",
]
