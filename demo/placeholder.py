"""A placeholder title screen, drawn with GL, until the demo's states land."""

from __future__ import annotations

from guikit.app import Application
from guikit.events import Event, KeyReleased


class PlaceholderTitle:
    """A one-state stack: a vertical gradient; any key release ends it."""

    def __init__(self) -> None:
        self._program = None
        self._triangle = None
        self._done = False

    @property
    def is_empty(self) -> bool:
        return self._done

    def handle_event(self, event: Event) -> None:
        if isinstance(event, KeyReleased):
            self._done = True

    def update(self, dt: float) -> None:
        pass

    def draw(self, renderer: object) -> None:
        from guikit.gl import FullscreenTriangle, ShaderProgram
        from guikit.gl.shader import _package_dir

        if self._program is None:
            vertex = (_package_dir() / "fullscreen.vert.glsl").read_text()
            self._program = ShaderProgram(vertex, _GRADIENT)
            self._triangle = FullscreenTriangle()
        self._program.use()
        self._triangle.draw()

    def close(self) -> None:
        for thing in (self._program, self._triangle):
            if thing is not None:
                thing.release()


_GRADIENT = """
#version 330 core
in vec2 v_uv;
out vec4 frag;
void main() {
    vec3 top = vec3(0.09, 0.12, 0.22);
    vec3 bottom = vec3(0.30, 0.22, 0.40);
    frag = vec4(mix(bottom, top, v_uv.y), 1.0);
}
"""


def build_placeholder_app(headless: bool | None, size: tuple[int, int], vsync: bool) -> Application:
    """An Application showing the placeholder title."""
    return Application("guikit demo", size, headless=headless, vsync=vsync,
                       stack=PlaceholderTitle(), fixed_step_per_frame=bool(headless))
