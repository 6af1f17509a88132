"""The application: an SDL2 + OpenGL window running a state stack at a fixed timestep.

As in the SFML book's Application, the loop processes events, runs as many
fixed 1/60 s updates as the elapsed time calls for, then draws and swaps. A cap
on the updates per frame keeps a stall (a breakpoint, a slow disk) from
turning into a spiral of ever longer catch-up frames.
"""

from __future__ import annotations

import logging
import time
from collections import deque
from collections.abc import Callable
from pathlib import Path
from types import SimpleNamespace, TracebackType
from typing import TYPE_CHECKING, Any, Protocol, Self

from guikit import events as ev
from guikit.anim import default_animator
from guikit.input.pipeline import InputPipeline

if TYPE_CHECKING:
    import numpy as np

    from guikit.input.repeat import RepeatTimer
    from guikit.render.base import Renderer
    from guikit.theme import ThemeWatcher

log = logging.getLogger(__name__)

TIME_PER_UPDATE = 1.0 / 60.0
"""The fixed update step, in seconds."""


def fixed_steps(lag: float, step: float, cap: int) -> tuple[int, float]:
    """How many fixed updates `lag` seconds call for, and the lag left over.

    Beyond `cap` updates the rest of the lag is dropped rather than carried,
    so one long stall costs one slow frame instead of many.

    Args:
        lag: seconds of real time not yet simulated.
        step: the fixed update step in seconds.
        cap: the most updates to run for one frame.
    """
    due = int(lag / step)
    if due > cap:
        log.debug("dropping %.3f s of lag", lag - cap * step)
        return cap, 0.0
    return due, lag - due * step


def _install_text_service(window: Any) -> Any:
    """Give text fields the window's SDL text input and clipboard (see text_service)."""
    from guikit.backends import text_service
    from guikit.backends.sdl_text import SDLTextService

    return text_service.install(SDLTextService(window))


def _uninstall_text_service(service: Any) -> None:
    from guikit.backends import text_service

    text_service.uninstall(service)


class Stack(Protocol):
    """What the Application drives: a `guikit.StateStack` or anything shaped like one."""

    @property
    def is_empty(self) -> bool:
        """True once nothing is left to run: the Application then closes."""
        ...

    def handle_event(self, event: ev.Event) -> None:
        """Take one event from the window."""
        ...

    def update(self, dt: float) -> None:
        """Advance by dt seconds (one fixed step)."""
        ...

    def draw(self, renderer: Renderer) -> None:
        """Draw one frame with renderer."""
        ...


class Application:
    """Opens a window, runs a state stack, and closes everything it made.

    Args:
        title: the window title.
        size: the window size requested, in screen units.
        headless: True uses SDL's offscreen driver; None does so only when no
            display is available.
        vsync: wait for the display's refresh when swapping.
        resizable: let the user resize the window.
        stack: the stack to run; by default a new `guikit.StateStack(context)`.
        context: the object handed to every state (a `SimpleNamespace` by
            default); the application adds `window_size` and `app` to it.
        fixed_step_per_frame: run exactly one update per frame instead of
            following the clock, so a run of N frames is N updates on any
            machine. Tests and offscreen tours use it.
        max_updates_per_frame: the catch-up cap described above.
        fps_cap: the most frames per second when the swap does not wait for the
            display (vsync off, or refused by the driver): the loop sleeps out the
            rest of each frame. None: the display's refresh rate (60 when unknown)
            for a window on screen, no cap offscreen; 0: no cap.
        accessibility: expose the states' widgets to screen readers through AccessKit
            (see `guikit.accessibility`). None: when the `accesskit` package can be
            imported; True: try, and log why when it cannot; False: never.

    Attributes:
        clear_color: the RGBA every frame starts from, before the stack draws.
        stack: the state stack being run.
        renderer: the GL renderer the states draw through.
        window: the `guikit.backends.sdl.SDLWindow`.
        accessibility: the `guikit.accessibility.Accessibility` exposing the window,
            or None when accessibility is off.
        input: the `guikit.input.pipeline.InputPipeline` every event goes through
            before the stack sees it (the overlays use the same): the event guard,
            then the repeat timer.
        repeat: `input.repeat`: repeats held controller buttons and turns the left
            stick into D-pad presses (set its `delay`, `interval`, `dead_zone`); it
            runs on frame time, one fixed step per frame with `fixed_step_per_frame`.
        frame_cap: the `guikit.frame_cap.FrameCap` the loop sleeps with.
        redraw_when_idle: draw every frame, even one where no event came and the stack
            says nothing changed (False: such frames are skipped, see `_needs_draw`).
        frames_drawn: the frames actually drawn (`frames` counts every loop).

    Raises:
        guikit.gl.GLUnavailableError: when no window or GL context can be made.
    """

    def __init__(
        self,
        title: str = "guikit",
        size: tuple[int, int] = (1280, 720),
        *,
        headless: bool | None = None,
        vsync: bool = True,
        resizable: bool = True,
        stack: Stack | None = None,
        context: Any = None,
        fixed_step_per_frame: bool = False,
        max_updates_per_frame: int = 5,
        fps_cap: float | None = None,
        accessibility: bool | None = None,
    ):
        from guikit.backends.sdl import SDLWindow
        from guikit.frame_cap import FrameCap, checked_fps

        self._fps_cap = checked_fps(fps_cap)
        self.frame_cap = FrameCap(0.0)

        self.context = context if context is not None else SimpleNamespace()
        self.fixed_step_per_frame = fixed_step_per_frame
        self.max_updates_per_frame = max_updates_per_frame
        self._posted: deque[ev.Event] = deque()
        # Every event from SDL or `post` goes through the event guard, then the repeat
        # timer: the same pipeline the overlays use (guikit.input.pipeline).
        self.input = InputPipeline()
        self._cleanups: list[Callable[[], None]] = []
        self._running = False
        self._closed = False
        self.frames = 0
        self.last_frame_seconds = 0.0
        self._remaining_lag = 0.0
        self.redraw_when_idle = False
        self.frames_drawn = 0
        self._events_this_frame = True
        self._drawn_key: tuple[object, tuple[int, int]] | None = None
        self._last_frame_start: float | None = None
        self.clear_color = (0.0, 0.0, 0.0, 1.0)
        self._theme_watcher: ThemeWatcher | None = None
        self.accessibility: Any = None
        # The window comes first: it picks PyOpenGL's platform (EGL when offscreen),
        # which PyOpenGL fixes on its first import.
        self.window = SDLWindow(title, size, headless=headless, vsync=vsync, resizable=resizable)
        self.text_service = _install_text_service(self.window)
        self.fps_cap = self._fps_cap
        try:
            from guikit.gl import gl_info

            info = gl_info()
            log.info("OpenGL %s on %s (%s)", info["version"], info["renderer"], info["vendor"])
            self.gl_info = info
            self.renderer = self._make_renderer()
            self.context.app = self
            self.context.window_size = self.window.drawable_size
            self.stack = stack if stack is not None else self._make_stack()
            self.accessibility = self._start_accessibility(accessibility)
        except BaseException:
            self.close()
            raise

    def _make_renderer(self) -> Renderer:
        from guikit.render.gl import GLRenderer

        return GLRenderer()

    def _start_accessibility(self, wanted: bool | None) -> Any:
        if wanted is False:
            return None
        from guikit import accessibility

        if wanted is None and not accessibility.is_available():
            return None  # the extra is not installed: off, as documented, without a word
        return accessibility.enable(self._accessible_trees, title=lambda: self.window.title,
                                    focused=lambda: self.window.has_input_focus,
                                    size=lambda: self.window.drawable_size,
                                    pixel_scale=self.window.pixel_scale,
                                    window_handle=self.window.native_handle())

    def _accessible_trees(self) -> list[Any]:
        """The widget trees of the states the stack draws, bottom first."""
        from guikit.accessibility.source import trees_of_state, visible_states

        return [tree for state in visible_states(self.stack) for tree in trees_of_state(state)]

    def _make_stack(self) -> Stack:
        from guikit.states import StateStack

        return StateStack(self.context)

    @property
    def repeat(self) -> RepeatTimer:
        """The repeat timer of `input` (held controller buttons, the stick as a D-pad)."""
        return self.input.repeat

    @property
    def is_running(self) -> bool:
        """True while the window is open and the stack has states (or `run` is looping)."""
        return not self._closed and (self._running or not self.stack.is_empty)

    @property
    def size(self) -> tuple[int, int]:
        """The framebuffer size in pixels."""
        return self.window.drawable_size

    @property
    def fps_cap(self) -> float | None:
        """The frame-rate cap as given (None: automatic, 0: none); see `effective_fps_cap`.

        Raises:
            ValueError: when set to a negative or non-finite number.
        """
        return self._fps_cap

    @fps_cap.setter
    def fps_cap(self, value: float | None) -> None:
        from guikit.frame_cap import DEFAULT_FPS, checked_fps

        self._fps_cap = checked_fps(value)
        if self._fps_cap is not None:
            cap = self._fps_cap
        elif getattr(self.window, "headless", False):
            cap = 0.0  # offscreen nobody watches: tests and tours run as fast as they can
        else:
            cap = float(getattr(self.window, "refresh_rate", 0) or DEFAULT_FPS)
        self.frame_cap.fps = cap

    @property
    def effective_fps_cap(self) -> float:
        """The frames per second the loop holds to when the swap does not wait (0: none)."""
        return self.frame_cap.fps

    @property
    def update_fraction(self) -> float:
        """How far (0..1) real time has gone into the next fixed update.

        A state draws moving things interpolated between their last two updates by
        this much, so motion is smooth whatever the frame rate. With
        `fixed_step_per_frame` every frame is one whole update: 1.
        """
        if self.fixed_step_per_frame:
            return 1.0
        return min(1.0, max(0.0, self._remaining_lag / TIME_PER_UPDATE))

    def post(self, event: ev.Event) -> None:
        """Queue a guikit event; the next frame handles it exactly like one from SDL."""
        self._posted.append(event)

    def on_close(self, cleanup: Callable[[], None]) -> None:
        """Run `cleanup` (e.g. releasing GL objects) when the application closes."""
        self._cleanups.append(cleanup)

    def watch_theme(self, path: str | Path, *, interval: float = 0.25) -> ThemeWatcher:
        """Draw with the theme file at `path` and reload it whenever it changes on disk.

        The file is read now; a good one becomes `renderer.theme` at once. A file that
        fails to load (now or after an edit) keeps the theme drawn so far and logs its
        ThemeError once; the watcher's `error` holds it (e.g. for a --theme option to
        report). The loop looks at the file at most every `interval` seconds.
        """
        from guikit.theme import Theme

        def apply(theme: Theme) -> None:
            self.renderer.theme = theme

        self._theme_watcher = Theme.watch(path, apply, interval=interval)
        self._theme_watcher.poll()
        return self._theme_watcher

    def run(self, frames: int | None = None) -> None:
        """Run the loop until the stack is empty or a Quit arrives, or for `frames` frames.

        The application closes itself when it stops because the stack emptied
        or a Quit arrived; after a `frames`-limited run it stays open, so it can
        be run again or screenshotted. An exception escaping a state closes
        the application and propagates.
        """
        if self._closed:
            raise RuntimeError("the application is closed")
        self._running = True
        previous = time.perf_counter()
        lag = 0.0
        done = 0
        try:
            while frames is None or done < frames:
                now = time.perf_counter()
                lag += now - previous
                previous = now
                if not self._frame(lag_seconds=lag):
                    self.close()
                    return
                lag = self._remaining_lag
                done += 1
        except BaseException:
            self.close()
            raise
        finally:
            self._running = False

    def _frame(self, lag_seconds: float) -> bool:
        start = time.perf_counter()
        if not self._process_events(self.input.update(self._repeat_seconds(start))):
            return False
        updates = self._updates_due(lag_seconds)
        for _ in range(updates):
            self.stack.update(TIME_PER_UPDATE)
            # Tweens outside any Root's tree (guikit.anim) run on the same fixed step.
            default_animator.update(TIME_PER_UPDATE)
            if self.stack.is_empty:
                return False
        if self._theme_watcher is not None:
            self._theme_watcher.poll()
        if self.accessibility is not None:
            # After the events and updates, before the draw clears what changed.
            self.accessibility.update(self.renderer)
        if self._drawable() and self._needs_draw():
            self._draw()
            self.window.swap()
            self._drawn_key = self._draw_key()
            self.frames_drawn += 1
        self.frames += 1
        self.last_frame_seconds = time.perf_counter() - start
        self._cap_frame_rate()
        return True

    def _cap_frame_rate(self) -> None:
        """Sleep out the frame's period when the swap did not wait for the display."""
        cap = self.frame_cap
        if cap.fps <= 0:
            return
        if getattr(self.window, "vsync", False) and cap.swap_waits(self.last_frame_seconds):
            return
        cap.wait()

    def _draw_key(self) -> tuple[object, tuple[int, int]]:
        return self.renderer.cache_key, self.window.drawable_size

    def _needs_draw(self) -> bool:
        """Whether this frame must be drawn: something came in, or the picture changed.

        A frame with no event whose stack says nothing changed (`StateStack.needs_redraw`;
        a stack without one always redraws), for the same window size and theme, is not
        drawn: the window keeps showing the last frame, and an idle menu costs almost
        nothing between the frame cap's sleeps.
        """
        if self._events_this_frame or self.redraw_when_idle:
            return True
        if self._drawn_key != self._draw_key():
            return True
        asks = getattr(self.stack, "needs_redraw", None)
        return True if asks is None else bool(asks())

    def _updates_due(self, lag_seconds: float) -> int:
        if self.fixed_step_per_frame:
            self._remaining_lag = 0.0
            return 1
        due, self._remaining_lag = fixed_steps(lag_seconds, TIME_PER_UPDATE,
                                               self.max_updates_per_frame)
        return due

    def _repeat_seconds(self, start: float) -> float:
        """The time the repeat timer moves on by this frame."""
        previous, self._last_frame_start = self._last_frame_start, start
        if self.fixed_step_per_frame:
            return TIME_PER_UPDATE
        return 0.0 if previous is None else start - previous

    def _process_events(self, repeats: list[ev.Event] | None = None) -> bool:
        if self.accessibility is not None:
            # A screen reader's requests since the last frame, done as the user's would be.
            requests_done = self.accessibility.process_requests()
        else:
            requests_done = 0
        incoming = self.window.poll_events()
        while self._posted:
            incoming.append(self._posted.popleft())
        delivered = [*(repeats or ()), *self.input.feed_all(incoming)]
        # A screen reader's request is input too: the frame it changed is drawn.
        self._events_this_frame = bool(delivered) or requests_done > 0
        for event in delivered:
            if isinstance(event, ev.Resized):
                self.context.window_size = (event.width, event.height)
            self.stack.handle_event(event)
            if isinstance(event, ev.Quit) or self.stack.is_empty:
                return False
        return True

    def _drawable(self) -> bool:
        """False while the window has no area (minimised): nothing can be drawn into it."""
        width, height = self.window.drawable_size
        return width >= 1 and height >= 1

    def _draw(self) -> None:
        from OpenGL import GL

        from guikit.gl import Framebuffer

        width, height = self.window.drawable_size
        Framebuffer.use_default(width, height)
        # Start every frame from a clean slate: a state that leaves part of the
        # window undrawn must show the clear colour there, not the last frame.
        GL.glClearColor(*self.clear_color)
        GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT | GL.GL_STENCIL_BUFFER_BIT)
        self.renderer.begin_frame(width, height)
        self.stack.draw(self.renderer)
        self.renderer.end_frame()

    def read_frame(self) -> np.ndarray:
        """Draw the current state of the stack and read it back: RGBA uint8, row 0 on top."""
        from OpenGL import GL

        from guikit.gl import read_pixels

        self._draw()
        GL.glFinish()
        width, height = self.window.drawable_size
        GL.glReadBuffer(GL.GL_BACK)
        return read_pixels(0, 0, width, height)

    def screenshot(self, path: str | Path) -> Path:
        """Save what the window shows now as a PNG (through SDL2_image) and return the path."""
        from guikit.imageio import save_png

        frame = self.read_frame()
        frame[:, :, 3] = 255  # the window is opaque whatever alpha the drawing left behind
        return save_png(path, frame)

    def close(self) -> None:
        """Release GL objects, the context, the window and SDL; safe to call twice."""
        if self._closed:
            return
        self._closed = True
        stack = getattr(self, "stack", None)
        clear = getattr(stack, "close", None)
        for cleanup in [*([clear] if clear else []), *reversed(self._cleanups)]:
            try:
                cleanup()
            except Exception:
                log.exception("error while closing the application")
        accessibility = getattr(self, "accessibility", None)
        if accessibility is not None:
            accessibility.close()
        renderer = getattr(self, "renderer", None)
        if renderer is not None:
            renderer.release()
        _uninstall_text_service(self.text_service)
        self.window.close()

    def __enter__(self) -> Self:
        return self

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        traceback: TracebackType | None,
    ) -> None:
        self.close()
