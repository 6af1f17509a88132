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
from guikit.input.pipeline import InputPipeline

if TYPE_CHECKING:
    from guikit.input.repeat import RepeatTimer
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
        input: the `guikit.input.pipeline.InputPipeline` every event goes through, as
            in an Application: the event guard, then the repeat timer.
        repeat: `input.repeat`: repeats held controller buttons and turns the left
            stick into D-pad presses (set its `delay`, `interval` and `dead_zone`).
        accessibility: the `guikit.accessibility.Accessibility` exposing the GUI to
            screen readers after `enable_accessibility()`, else None.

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
        # The Application's pipeline: the event guard, then the repeat timer.
        self.input = InputPipeline()
        self.accessibility: Any = None
        # Text fields shown by this overlay use the host library's text input and clipboard.
        self.text_service = text_service.install(self._make_text_service())

    @property
    def repeat(self) -> RepeatTimer:
        """The repeat timer of `input` (held controller buttons, the stick as a D-pad)."""
        return self.input.repeat

    def _make_text_service(self) -> text_service.TextService:
        return text_service.MemoryTextService()

    def release(self) -> None:
        """Stop giving text fields this overlay's text input and clipboard."""
        text_service.uninstall(self.text_service)
        if self.accessibility is not None:
            self.accessibility.close()
            self.accessibility = None

    def enable_accessibility(self, title: str | None = None) -> Any:
        """Expose the GUI to screen readers through AccessKit (`guikit.accessibility`).

        Call it once, with the host's window open. From then on each `draw` first
        performs what assistive technology asked for since the last frame, then sends
        what changed.

        Args:
            title: the window's accessible name; None: the host window's title.

        Returns:
            The Accessibility, or None (after one log line) when the `accesskit`
            package or a D-Bus session (Linux) is missing.
        """
        from guikit import accessibility

        if self.accessibility is None:
            self.accessibility = accessibility.enable(
                self._accessible_trees,
                title=(lambda: title) if title is not None else self._window_title,
                focused=self._window_focused, size=self._window_size,
                pixel_scale=lambda: self.scale,
                window_handle=self._window_handle())
        return self.accessibility

    def _accessible_trees(self) -> list[Any]:
        from guikit.accessibility.source import trees_of_state, visible_states

        root = self.root
        if hasattr(root, "states"):  # a StateStack
            return [tree for state in visible_states(root) for tree in trees_of_state(state)]
        return [root]

    def _window_title(self) -> str:
        return "guikit"

    def _window_focused(self) -> bool:
        return True

    def _window_size(self) -> tuple[int, int] | None:
        return None

    def _window_handle(self) -> Any:
        return None

    def _accessibility_pass(self, renderer: Renderer) -> None:
        accessibility = self.accessibility
        if accessibility is not None:
            accessibility.process_requests()
            accessibility.update(renderer)

    def _take(self, event: ev.Event | None) -> bool:
        """Give a translated event to the root; True when the GUI took it.

        A Quit is passed on but never reported as taken, so the host's own
        quit handling always runs. The event goes through `input` first (the event
        guard, then the repeat timer), so an event with impossible numbers is clamped
        or dropped and a stick movement may reach the root as a D-pad press as well.
        """
        if event is None:
            return False
        taken = False
        for each in self.input.feed(event):
            taken = bool(self.root.handle_event(each)) or taken
        return taken and not isinstance(event, ev.Quit)

    def update(self, dt: float) -> None:
        """Call once a frame: held controller buttons repeat, a StateStack's clock runs.

        Args:
            dt: seconds since the last call.
        """
        for event in self.input.update(dt):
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
        self._accessibility_pass(renderer)
        with host_gl_state():
            renderer.begin_frame(*size)
            self.root.draw(renderer)
            renderer.end_frame()

    def release(self) -> None:
        """Free the renderer's GL objects (while the context is still current)."""
        super().release()
        with host_gl_state():
            self.renderer.release()
