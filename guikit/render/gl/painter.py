"""Drawing quad arrays with the UI shader: vertex buffers, pipeline state, atlas batches.

A quad is one instance of a 4-vertex strip (`guikit.render.quads` has the
layout); a run of quads on the same atlas page is one draw call. Every call
made per frame goes through `guikit.gl.calls` (raw entry points unless in
debug mode).
"""

from __future__ import annotations

import ctypes
import itertools
from types import SimpleNamespace

import numpy as np
from OpenGL import GL

from guikit.gl import Buffer, ShaderProgram, VertexArray
from guikit.gl.state import CAPABILITIES, GLStateSnapshot
from guikit.render.gl.atlas import AtlasTextures
from guikit.render.quads import PAGE, QUAD_FLOATS
from guikit.render.stats import RenderStats

STRIDE = QUAD_FLOATS * 4
# (components, byte offset) of the instanced attributes: rect, uv, margins, colour, page.
_ATTRIBUTES = ((4, 0), (4, 16), (4, 32), (4, 48), (1, 64))
# Switched off for UI drawing (each would change what it draws, or draw nothing);
# blending is on, premultiplied.
_OFF = (GL.GL_DEPTH_TEST, GL.GL_CULL_FACE, GL.GL_SCISSOR_TEST, GL.GL_STENCIL_TEST,
        GL.GL_FRAMEBUFFER_SRGB, GL.GL_RASTERIZER_DISCARD, GL.GL_COLOR_LOGIC_OP,
        GL.GL_SAMPLE_ALPHA_TO_COVERAGE, GL.GL_SAMPLE_COVERAGE, GL.GL_SAMPLE_MASK)
_BLEND = (GL.GL_ONE, GL.GL_ONE_MINUS_SRC_ALPHA, GL.GL_ONE, GL.GL_ONE_MINUS_SRC_ALPHA,
          GL.GL_FUNC_ADD, GL.GL_FUNC_ADD)
# Where each of _OFF, and GL_BLEND, is in a snapshot's `switches`.
_OFF_AT = tuple(CAPABILITIES.index(capability) for capability in _OFF)
_BLEND_AT = CAPABILITIES.index(GL.GL_BLEND)
LEFT_ENABLED = tuple(capability == GL.GL_BLEND for capability in CAPABILITIES)
"""The switches as UI drawing leaves them (`GLStateSnapshot.restore(left_enabled=...)`)."""


class QuadBuffer:
    """A vertex buffer of quads and the vertex array that feeds it to the shader.

    Args:
        calls: the GL entry points (`guikit.gl.calls.gl_calls`).
        base_instance: the context has glDrawArraysInstancedBaseInstance (GL 4.2), so
            a draw can start at any quad without re-pointing the attributes.
    """

    def __init__(self, calls: SimpleNamespace, base_instance: bool) -> None:
        self.buffer = Buffer(usage="dynamic")
        self.vao = VertexArray()
        self.calls = calls
        self.base_instance = base_instance
        self.pointer_offset = -1
        self.capacity = 0
        # Quads sent to the buffer so far (the tests read it: a change uploads its rows).
        self.rows_uploaded = 0

    def upload(self, data: np.ndarray) -> None:
        """Replace the buffer's contents with `data` (float32 quads)."""
        array = np.ascontiguousarray(data, dtype=np.float32)
        calls = self.calls
        calls.glBindBuffer(GL.GL_ARRAY_BUFFER, self.buffer.id)
        pointer = ctypes.c_void_p(array.ctypes.data)
        self.rows_uploaded += len(array)
        if array.nbytes > self.capacity:
            calls.glBufferData(GL.GL_ARRAY_BUFFER, array.nbytes, pointer, GL.GL_DYNAMIC_DRAW)
            self.capacity = array.nbytes
        elif array.nbytes:
            calls.glBufferSubData(GL.GL_ARRAY_BUFFER, 0, array.nbytes, pointer)
        # The attribute pointers name the buffer object, not its storage: they stay valid.

    def upload_rows(self, data: np.ndarray, start: int, stop: int) -> None:
        """Replace quads [start, stop) of what the buffer holds with those rows of `data`."""
        rows = np.ascontiguousarray(data[start:stop], dtype=np.float32)
        if not rows.nbytes:
            return
        self.calls.glBindBuffer(GL.GL_ARRAY_BUFFER, self.buffer.id)
        self.calls.glBufferSubData(GL.GL_ARRAY_BUFFER, start * STRIDE, rows.nbytes,
                                   ctypes.c_void_p(rows.ctypes.data))
        self.rows_uploaded += stop - start

    def draw(self, first: int, count: int) -> None:
        """Draw `count` quads starting at quad `first` of the buffer."""
        calls = self.calls
        start = 0 if self.base_instance else first
        if start != self.pointer_offset:
            self._point(start)
        else:
            calls.glBindVertexArray(self.vao.id)
        if self.base_instance:
            calls.glDrawArraysInstancedBaseInstance(GL.GL_TRIANGLE_STRIP, 0, 4, count, first)
        else:
            calls.glDrawArraysInstanced(GL.GL_TRIANGLE_STRIP, 0, 4, count)

    def _point(self, first: int) -> None:
        calls = self.calls
        base = first * STRIDE
        calls.glBindVertexArray(self.vao.id)
        calls.glBindBuffer(GL.GL_ARRAY_BUFFER, self.buffer.id)
        for location, (components, offset) in enumerate(_ATTRIBUTES):
            calls.glEnableVertexAttribArray(location)
            calls.glVertexAttribPointer(location, components, GL.GL_FLOAT, GL.GL_FALSE, STRIDE,
                                        ctypes.c_void_p(base + offset))
            calls.glVertexAttribDivisor(location, 1)
        self.pointer_offset = first

    def release(self) -> None:
        """Delete the buffer and vertex array."""
        self.vao.release()
        self.buffer.release()


class QuadPainter:
    """The UI shader program and the state it draws with.

    Args:
        atlas: where the quads' textures live.
        calls: the GL entry points.
    """

    def __init__(self, atlas: AtlasTextures, calls: SimpleNamespace) -> None:
        self.atlas = atlas
        self.calls = calls
        self.program = ShaderProgram.from_package("ui", strict=False)
        self.program["u_atlas"] = 0
        self._viewport_location = GL.glGetUniformLocation(self.program.id, "u_viewport")
        self._atlas_scale_location = GL.glGetUniformLocation(self.program.id, "u_atlas_scale")
        self._bound: object | None = None  # the atlas page bound to unit 0 by `paint`
        # The values the program's uniforms hold: a program keeps its uniforms, and only
        # guikit uses it, so each is set only when it changes (a call is 4-5 us here).
        self._viewport_value: tuple[float, float] | None = None
        self._atlas_scale_value: tuple[float, float] | None = None

    def prepare(self, size: tuple[int, int], host: GLStateSnapshot | None = None
                ) -> frozenset[str]:
        """Set the pipeline state every UI draw assumes (premultiplied blending, no tests).

        Args:
            size: the viewport.
            host: the host's state, captured just before: what it already has right
                is not set again.

        Returns:
            What was already right and stays as the host had it (for
            `GLStateSnapshot.restore(unchanged=...)`): "color_mask", "blend", "viewport",
            "polygon_mode", "sampler".
        """
        calls = self.calls
        width, height = size
        kept = set()
        if host is None:
            for capability in _OFF:
                calls.glDisable(capability)
        else:
            switches = host.switches
            for capability, at in zip(_OFF, _OFF_AT, strict=True):
                if switches[at]:
                    calls.glDisable(capability)
        if host is None or host.polygon_mode != GL.GL_FILL:
            calls.glPolygonMode(GL.GL_FRONT_AND_BACK, GL.GL_FILL)
        else:
            kept.add("polygon_mode")
        if host is None or host.sampler:
            # A sampler object on unit 0 would override the atlas's own filtering.
            calls.glBindSampler(0, 0)
        else:
            kept.add("sampler")
        if host is None or host.color_mask != (True, True, True, True):
            calls.glColorMask(GL.GL_TRUE, GL.GL_TRUE, GL.GL_TRUE, GL.GL_TRUE)
        else:
            kept.add("color_mask")
        if host is None or not host.switches[_BLEND_AT]:
            calls.glEnable(GL.GL_BLEND)
        if host is None or host.blend != _BLEND:
            calls.glBlendEquation(GL.GL_FUNC_ADD)
            calls.glBlendFunc(GL.GL_ONE, GL.GL_ONE_MINUS_SRC_ALPHA)
        else:
            kept.add("blend")
        calls.glUseProgram(self.program.id)
        viewport = (float(width), float(height))
        if viewport != self._viewport_value:
            calls.glUniform2f(self._viewport_location, *viewport)
            self._viewport_value = viewport
        self.forget_texture()
        if host is None or host.viewport != (0, 0, width, height):
            calls.glViewport(0, 0, width, height)
        else:
            kept.add("viewport")
        return frozenset(kept)

    def paint(self, buffer: QuadBuffer, data: np.ndarray, base: int, stats: RenderStats) -> None:
        """Draw `data`, which sits at quad `base` of `buffer`, page by page."""
        calls = self.calls
        for first, count, page in batches(data):
            texture = self.atlas.texture(page)
            if texture is not self._bound:
                # Damage repaints draw rectangle after rectangle from one page: bind it once.
                calls.glActiveTexture(GL.GL_TEXTURE0)
                calls.glBindTexture(GL.GL_TEXTURE_2D, texture.id)
                scale = (1.0 / texture.width, 1.0 / texture.height)
                if scale != self._atlas_scale_value:
                    calls.glUniform2f(self._atlas_scale_location, *scale)
                    self._atlas_scale_value = scale
                self._bound = texture
            buffer.draw(base + first, count)
            stats.draw_calls += 1
            stats.repainted_quads += count

    def forget_texture(self) -> None:
        """Say that unit 0's texture or the program changed since the last `paint` (the
        next one binds its page again)."""
        self._bound = None

    def release(self) -> None:
        """Delete the program."""
        self.program.release()


def batches(data: np.ndarray) -> list[tuple[int, int, int]]:
    """(first, count, atlas page) runs that can share one draw call."""
    pages = data[:, PAGE]
    if not len(pages) or float(pages.max()) == 0.0:
        return [(0, len(pages), 0)]
    pages = pages.astype(np.int32)
    starts = np.flatnonzero(np.diff(pages)) + 1
    bounds = [0, *starts.tolist(), len(pages)]
    return [(a, b - a, int(pages[a])) for a, b in itertools.pairwise(bounds)]
