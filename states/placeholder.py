"""A stand-in 3D view for the game state until the SSAO scene lands.

A ground grid fading into a sky-coloured fog, with a few coloured blocks so
that camera movement is easy to see. GL objects are made on the first draw
(never at import) and released by `release()`.
"""

from __future__ import annotations

import numpy as np

SKY = (0.42, 0.55, 0.72)
GROUND = (0.20, 0.24, 0.29)
GRID_EXTENT = 40
BLOCKS = (  # centre x, z, half size, height, colour
    (0.0, 0.0, 1.5, 3.0, (0.86, 0.38, 0.30)),
    (-6.0, 5.0, 1.0, 2.0, (0.34, 0.62, 0.86)),
    (7.0, 8.0, 1.2, 4.5, (0.93, 0.76, 0.30)),
    (-4.0, -6.0, 0.8, 1.6, (0.44, 0.78, 0.46)),
    (5.0, -4.0, 1.0, 1.0, (0.70, 0.48, 0.84)),
)

_VERTEX = """
#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_colour;
uniform mat4 u_view;
uniform mat4 u_projection;
out vec3 v_colour;
out vec3 v_view_position;
void main() {
    vec4 view_position = u_view * vec4(a_position, 1.0);
    v_colour = a_colour;
    v_view_position = view_position.xyz;
    gl_Position = u_projection * view_position;
}
"""

_FRAGMENT = """
#version 330 core
in vec3 v_colour;
in vec3 v_view_position;
uniform vec3 u_sky;
out vec4 frag_colour;
void main() {
    // Fog hides the grid's far edge, which would otherwise alias badly. The
    // distance is taken per fragment: grid lines are 80 units long, so a
    // distance interpolated from their end points would fog them all away.
    float fog = smoothstep(8.0, 38.0, length(v_view_position));
    frag_colour = vec4(mix(v_colour, u_sky, fog), 1.0);
}
"""


def _grid_lines() -> np.ndarray:
    rows = []
    for i in range(-GRID_EXTENT, GRID_EXTENT + 1):
        shade = 0.62 if i % 5 == 0 else 0.38
        colour = (shade, shade * 1.04, shade * 1.1)
        e = float(GRID_EXTENT)
        # A little above the ground quad, so depth testing never hides them.
        y = 0.02
        rows += [(i, y, -e, *colour), (i, y, e, *colour),
                 (-e, y, i, *colour), (e, y, i, *colour)]
    return np.array(rows, dtype=np.float32)


def _block(cx: float, cz: float, half: float, height: float,
           colour: tuple[float, float, float]) -> list[tuple[float, ...]]:
    # Shading is baked per face: a fixed light from above and to the side.
    x0, x1, z0, z1 = cx - half, cx + half, cz - half, cz + half
    faces = (
        (1.00, [(x0, height, z0), (x1, height, z0), (x1, height, z1), (x0, height, z1)]),
        (0.80, [(x0, 0, z0), (x1, 0, z0), (x1, height, z0), (x0, height, z0)]),
        (0.62, [(x1, 0, z1), (x0, 0, z1), (x0, height, z1), (x1, height, z1)]),
        (0.72, [(x0, 0, z1), (x0, 0, z0), (x0, height, z0), (x0, height, z1)]),
        (0.55, [(x1, 0, z0), (x1, 0, z1), (x1, height, z1), (x1, height, z0)]),
    )
    rows = []
    for light, (a, b, c, d) in faces:
        tint = tuple(channel * light for channel in colour)
        rows += [(*a, *tint), (*b, *tint), (*c, *tint), (*a, *tint), (*c, *tint), (*d, *tint)]
    return rows


def _blocks() -> np.ndarray:
    e = float(GRID_EXTENT)
    ground = GROUND
    rows = [(-e, 0, -e, *ground), (e, 0, -e, *ground), (e, 0, e, *ground),
            (-e, 0, -e, *ground), (e, 0, e, *ground), (-e, 0, e, *ground)]
    for cx, cz, half, height, colour in BLOCKS:
        rows += _block(cx, cz, half, height, colour)
    return np.array(rows, dtype=np.float32)


class PlaceholderView:
    """Draws the grid and blocks through a camera; GL objects are made lazily."""

    def __init__(self) -> None:
        self._gl: tuple | None = None
        self._line_count = 0
        self._triangle_count = 0

    def _create(self) -> tuple:
        from guikit.gl import Buffer, ShaderProgram, VertexArray

        program = ShaderProgram(_VERTEX, _FRAGMENT, name="placeholder scene")
        lines, blocks = _grid_lines(), _blocks()
        self._line_count, self._triangle_count = len(lines), len(blocks)
        buffer = Buffer(np.concatenate([lines, blocks]), usage="static")
        vao = VertexArray(buffer, [(0, 3, "f4"), (1, 3, "f4")])
        return program, buffer, vao

    def draw(self, width: int, height: int, view: np.ndarray, projection: np.ndarray) -> None:
        """Clear to the sky and draw the scene into the bound framebuffer."""
        from OpenGL import GL

        # The caller (GameState.draw) saves and restores the GL state around this.
        if self._gl is None:
            self._gl = self._create()
        program, _, vao = self._gl
        GL.glViewport(0, 0, width, height)
        GL.glDisable(GL.GL_SCISSOR_TEST)
        GL.glDisable(GL.GL_BLEND)
        GL.glEnable(GL.GL_DEPTH_TEST)
        GL.glDepthMask(GL.GL_TRUE)
        GL.glDepthFunc(GL.GL_LESS)
        GL.glClearColor(*SKY, 1.0)
        GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
        program.use()
        program["u_view"] = view
        program["u_projection"] = projection
        program["u_sky"] = SKY
        vao.draw(self._triangle_count, "triangles", first=self._line_count)
        vao.draw(self._line_count, "lines")

    def release(self) -> None:
        """Release the GL objects; safe to call twice or before any draw."""
        if self._gl is not None:
            for thing in reversed(self._gl):
                thing.release()
            self._gl = None


__all__ = ["SKY", "PlaceholderView"]
