"""GL buffer objects and vertex arrays."""

from __future__ import annotations

import ctypes
from collections.abc import Sequence

import numpy as np
from OpenGL import GL

from guikit.gl.context import require_context
from guikit.gl.resource import GLObject

_TARGETS = {
    "array": GL.GL_ARRAY_BUFFER,
    "element": GL.GL_ELEMENT_ARRAY_BUFFER,
    "uniform": GL.GL_UNIFORM_BUFFER,
}
_USAGES = {"static": GL.GL_STATIC_DRAW, "dynamic": GL.GL_DYNAMIC_DRAW, "stream": GL.GL_STREAM_DRAW}
_DTYPES = {
    "f4": (GL.GL_FLOAT, 4),
    "u1": (GL.GL_UNSIGNED_BYTE, 1),
    "i4": (GL.GL_INT, 4),
    "u4": (GL.GL_UNSIGNED_INT, 4),
    "u2": (GL.GL_UNSIGNED_SHORT, 2),
}
_MODES = {
    "triangles": GL.GL_TRIANGLES,
    "lines": GL.GL_LINES,
    "points": GL.GL_POINTS,
    "triangle_strip": GL.GL_TRIANGLE_STRIP,
}


class Buffer(GLObject):
    """A GL buffer object. Writing more than it holds reallocates it.

    Args:
        data: initial contents (any array-like numpy accepts), or None.
        target: "array", "element" or "uniform".
        usage: "static", "dynamic" or "stream" (a hint to the driver).
    """

    def __init__(self, data: np.ndarray | None = None, *, target: str = "array",
                 usage: str = "dynamic"):
        require_context("Buffer")
        super().__init__()
        if target not in _TARGETS or usage not in _USAGES:
            raise ValueError(f"unknown buffer target {target!r} or usage {usage!r}")
        self.target = _TARGETS[target]
        self.usage = _USAGES[usage]
        self.nbytes = 0
        self._id = int(GL.glGenBuffers(1))
        if data is not None:
            self.write(data)

    def use(self) -> None:
        """Bind to the buffer's target."""
        GL.glBindBuffer(self.target, self.id)

    def write(self, data: np.ndarray, offset: int = 0) -> None:
        """Copy `data` in at byte `offset`, reallocating when it does not fit."""
        array = np.ascontiguousarray(data)
        self.use()
        end = offset + array.nbytes
        if end > self.nbytes:
            if offset:
                raise ValueError(f"{array.nbytes} bytes at offset {offset} overflow a "
                                 f"{self.nbytes}-byte buffer")
            GL.glBufferData(self.target, array.nbytes, array, self.usage)
            self.nbytes = array.nbytes
        elif array.nbytes:
            GL.glBufferSubData(self.target, offset, array.nbytes, array)

    def read(self, dtype: str = "u1") -> np.ndarray:
        """The buffer's contents as a flat numpy array of `dtype`."""
        self.use()
        out = np.empty(self.nbytes, dtype=np.uint8)
        GL.glGetBufferSubData(self.target, 0, self.nbytes, out.ctypes.data_as(ctypes.c_void_p))
        return out.view(dtype)

    def _release(self) -> None:
        GL.glDeleteBuffers(1, [self._id])


class VertexArray(GLObject):
    """A vertex array object: which buffers feed which attribute locations.

    Args:
        buffer: a vertex buffer of interleaved attributes (optional).
        layout: (location, components, dtype) per attribute, in interleaved order;
            a dtype of "u1" is normalised to [0, 1] (for colours).
        index_buffer: an element buffer of uint32 indices (optional).
    """

    def __init__(
        self,
        buffer: Buffer | None = None,
        layout: Sequence[tuple[int, int, str]] = (),
        index_buffer: Buffer | None = None,
    ):
        require_context("VertexArray")
        super().__init__()
        self._id = int(GL.glGenVertexArrays(1))
        self.index_buffer = index_buffer
        self.use()
        if buffer is not None and layout:
            self.interleaved(buffer, layout)
        if index_buffer is not None:
            index_buffer.use()

    def use(self) -> None:
        """Bind the vertex array."""
        GL.glBindVertexArray(self.id)

    def interleaved(self, buffer: Buffer, layout: Sequence[tuple[int, int, str]]) -> None:
        """Point each (location, components, dtype) at its slice of an interleaved buffer."""
        stride = sum(components * _DTYPES[dtype][1] for _, components, dtype in layout)
        offset = 0
        for location, components, dtype in layout:
            self.attribute(location, buffer, components, dtype, stride, offset)
            offset += components * _DTYPES[dtype][1]

    def attribute(self, location: int, buffer: Buffer, components: int, dtype: str = "f4",
                  stride: int = 0, offset: int = 0, divisor: int = 0) -> None:
        """Feed attribute `location` from `buffer` (floats, or normalised bytes for "u1")."""
        gl_type, _ = _DTYPES[dtype]
        self.use()
        buffer.use()
        GL.glEnableVertexAttribArray(location)
        if dtype in ("i4", "u4"):
            GL.glVertexAttribIPointer(location, components, gl_type, stride,
                                      ctypes.c_void_p(offset))
        else:
            GL.glVertexAttribPointer(location, components, gl_type, dtype == "u1", stride,
                                     ctypes.c_void_p(offset))
        if divisor:
            GL.glVertexAttribDivisor(location, divisor)

    def draw(self, count: int, mode: str = "triangles", first: int = 0, instances: int = 1) -> None:
        """Draw `count` vertices (or indices, with an index buffer)."""
        gl_mode = _MODES[mode]
        self.use()
        if self.index_buffer is not None:
            offset = ctypes.c_void_p(first * 4)
            if instances > 1:
                GL.glDrawElementsInstanced(gl_mode, count, GL.GL_UNSIGNED_INT, offset, instances)
            else:
                GL.glDrawElements(gl_mode, count, GL.GL_UNSIGNED_INT, offset)
        elif instances > 1:
            GL.glDrawArraysInstanced(gl_mode, first, count, instances)
        else:
            GL.glDrawArrays(gl_mode, first, count)

    def _release(self) -> None:
        GL.glDeleteVertexArrays(1, [self._id])


class FullscreenTriangle:
    """Draws one triangle that covers the viewport, for full-screen passes.

    The vertex shader ``fullscreen.vert.glsl`` builds the corners from
    gl_VertexID, so no vertex data is needed; core profiles still want a bound
    vertex array, which this owns.
    """

    def __init__(self) -> None:
        self._vao = VertexArray()

    def draw(self) -> None:
        """Draw the triangle with whatever program is in use."""
        self._vao.draw(3)

    def release(self) -> None:
        """Release the vertex array; safe to call twice."""
        self._vao.release()
