"""What the pygame and pysdl2 embedding helpers share; imports neither library.

An overlay holds the GUI's root (a Container, a StateStack, any Component),
hands it translated events and draws it over the host's frame. The GL flavour
guards the host's GL state around everything guikit does with GL, including
making the renderer (which compiles and binds a program) and its first frames
(which make vertex arrays and buffers).
"""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from typing import TYPE_CHECKING, Any, Protocol

from guikit import events as ev
from guikit.backends import text_service
from guikit.repeat import RepeatTimer

if TYPE_CHECKING:
    from guikit.render.base import Renderer
    from guikit.theme import Theme


class GUIRoot(Protocol):
    """What an overlay drives: a Container, a StateStack, or anything shaped like them."""

    def handle_event(self, event: ev.Event) -> Any: ...

    def draw(self, renderer: Renderer) -> None: ...


class Overlay:
    """A GUI root driven by a host's events and drawn over its frames.

    Args:
        root: needs `handle_event(event)` and `draw(renderer)`.
        scale: drawing pixels per window unit, for mouse positions.

    Attributes:
        repeat: repeats held controller buttons and turns the left stick into
            D-pad presses (set its `delay`, `interval` and `dead_zone` to taste).

    Raises:
        TypeError: when `root` lacks those methods.
    """

    def __init__(self, root: GUIRoot, scale: tuple[float, float] = (1.0, 1.0)) -> None:
        if not callable(getattr(root, "handle_event", None)) or not callable(
                getattr(root, "draw", None)):
            raise TypeError(f"{root!r} cannot be shown: it needs handle_event(event) and "
                            "draw(renderer) (a guikit Container, Component or StateStack)")
        self.root = root
        self.scale = scale
        self.repeat = RepeatTimer()
        # Text fields shown by this overlay use the host library's text input and clipboard.
        self.text_service = text_service.install(self._make_text_service())

    def _make_text_service(self) -> text_service.TextService:
        return text_service.MemoryTextService()

    def release(self) -> None:
        """Stop giving text fields this overlay's text input and clipboard."""
        text_service.uninstall(self.text_service)

    def _take(self, event: ev.Event | None) -> bool:
        """Give a translated event to the root; True when the GUI took it.

        A Quit is passed on but never reported as taken, so the host's own
        quit handling always runs. The event goes through `repeat` first, so a
        stick movement may reach the root as a D-pad press as well.
        """
        if event is None:
            return False
        taken = False
        for each in self.repeat.feed(event):
            taken = bool(self.root.handle_event(each)) or taken
        return taken and not isinstance(event, ev.Quit)

    def update(self, dt: float) -> None:
        """Call once a frame: held controller buttons repeat, a StateStack's clock runs.

        Args:
            dt: seconds since the last call.
        """
        for event in self.repeat.update(dt):
            self.root.handle_event(event)
        update = getattr(self.root, "update", None)
        if callable(update):
            update(dt)


@contextmanager
def host_gl_state() -> Iterator[None]:
    """Put back the host's GL state (everything GLStateSnapshot covers) after the block."""
    from guikit.gl import GLStateSnapshot

    with GLStateSnapshot():
        yield


class GLOverlayBase(Overlay):
    """An overlay drawn by guikit's GL renderer into the host's current context.

    Args:
        root: what to show and drive.
        theme: the theme (guikit's default if None).
        scale: drawing pixels per window unit, for mouse positions.

    Raises:
        guikit.gl.GLContextError: when no GL context is current.
    """

    def __init__(self, root: GUIRoot, *, theme: Theme | None = None,
                 scale: tuple[float, float] = (1.0, 1.0)) -> None:
        from guikit.render.gl import GLRenderer

        super().__init__(root, scale)
        with host_gl_state():
            self.renderer = GLRenderer(theme)

    def _draw_at(self, size: tuple[int, int]) -> None:
        if size[0] <= 0 or size[1] <= 0:
            return  # a minimised window: nothing to draw into, as the Application skips it
        renderer = self.renderer
        with host_gl_state():
            renderer.begin_frame(*size)
            self.root.draw(renderer)
            renderer.end_frame()

    def release(self) -> None:
        """Free the renderer's GL objects (while the context is still current)."""
        super().release()
        with host_gl_state():
            self.renderer.release()
