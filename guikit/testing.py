"""Driving guikit menus, state stacks and applications with synthetic input, for tests.

A `Driver` wraps what a test wants to poke at and speaks in the words of the
test: tap a key, type some text, click a point, let some frames pass, take a
screenshot::

    from guikit.testing import Driver

    def test_down_then_return_opens_settings():
        menu, opened = build_main_menu()
        drive = Driver(menu)
        drive.tap("Down")
        drive.tap("Return")
        assert opened == ["settings"]

The target can be:

- a bare `Container` (or any component): events go straight to its
  `handle_event`; `step` does nothing but count frames, since widgets have no
  clock;
- a `StateStack`: events go to `handle_event`, `step` calls `update(1/60)`;
- an `Application`: events are posted (`Application.post`) and every action
  runs one frame so that they are handled before it returns; `step(n)` runs n
  frames;
- your own game loop: pass ``frame=`` a callable that runs one frame of it.

With ``through_sdl=True`` events are not handed over as guikit objects: they go
onto SDL's real event queue as SDL_Events (SDL_PushEvent), so the app's own
event translation runs too, exactly as for input from a keyboard. The SDL is
the one the process already uses: pygame's when pygame is loaded and pysdl2 is
not (pygame games), pysdl2's otherwise. A bare Container or StateStack then
gets what the queue gives back, translated by guikit's backend for that
library; an Application or a ``frame=`` loop reads the queue itself.

Each action is handled before it returns: a Container or StateStack gets its
events at once, an Application (or a ``frame=`` loop reading SDL's queue) runs
one frame. `hold(key, frames)` keeps a key down for that many frames.

Game controllers are driven the same way (`press_button`, `tap_button`,
`hold_button`, `move_axis`, `plug_controller`...); a held button repeats through
guikit's repeat timer (the Application's, or the driver's own `repeat` for a
Container or StateStack). `VirtualController` goes one step further: it plugs
a software controller into SDL itself (SDL's virtual joystick API), so SDL makes
the events.
"""

from __future__ import annotations

import sys
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path
from types import TracebackType
from typing import TYPE_CHECKING, Any, Literal, Self

from guikit import events as ev
from guikit.backends.event_queues import PygameQueue, SdlQueue
from guikit.backends.virtual_controller import VirtualController
from guikit.repeat import RepeatTimer

if TYPE_CHECKING:
    import numpy as np

    from guikit.render.base import Renderer

FRAME_SECONDS = 1.0 / 60.0
"""The time one `step` frame advances a StateStack by (the Application's fixed step)."""

KeyLike = ev.Key | int | str
"""A key given as a Key, an SDL keycode, or a name Key.from_name reads ("Down", "return")."""

ButtonLike = ev.ControllerButton | int | str
"""A controller button given as a ControllerButton, its SDL number, or a name ("a", "dpad_up")."""

AxisLike = ev.ControllerAxis | int | str
"""A controller axis given as a ControllerAxis, its SDL number, or a name ("left_y")."""

SdlLibrary = Literal["auto", "pysdl2", "pygame"]


def as_key(key: KeyLike) -> ev.Key:
    """The Key for a Key, an SDL/pygame keycode or a key name.

    Raises:
        ValueError: naming the value when it is no key guikit knows.
    """
    if isinstance(key, ev.Key):
        return key
    if isinstance(key, str):
        return ev.Key.from_name(key)
    try:
        return ev.Key(int(key))
    except ValueError:
        raise ValueError(f"{key!r} is not a keycode guikit knows") from None


def as_button(button: ButtonLike) -> ev.ControllerButton:
    """The ControllerButton for a button, its SDL number or its name.

    Raises:
        ValueError: naming the value and the known buttons.
    """
    if isinstance(button, ev.ControllerButton):
        return button
    if isinstance(button, str):
        return ev.ControllerButton.from_name(button)
    try:
        return ev.ControllerButton(int(button))
    except ValueError:
        known = ", ".join(b.name.lower() for b in ev.ControllerButton)
        raise ValueError(f"{button!r} is not a controller button; known: {known}") from None


def as_axis(axis: AxisLike) -> ev.ControllerAxis:
    """The ControllerAxis for an axis, its SDL number or its name.

    Raises:
        ValueError: naming the value and the known axes.
    """
    if isinstance(axis, ev.ControllerAxis):
        return axis
    if isinstance(axis, str):
        return ev.ControllerAxis.from_name(axis)
    try:
        return ev.ControllerAxis(int(axis))
    except ValueError:
        known = ", ".join(a.name.lower() for a in ev.ControllerAxis)
        raise ValueError(f"{axis!r} is not a controller axis; known: {known}") from None


def _is_application(target: Any) -> bool:
    from guikit.app import Application

    return isinstance(target, Application)


def _choose_library(wanted: SdlLibrary, target: Any) -> Literal["pysdl2", "pygame"]:
    if wanted != "auto":
        return wanted
    if _is_application(target):
        return "pysdl2"
    return "pygame" if "pygame" in sys.modules and "sdl2" not in sys.modules else "pysdl2"


class Driver:
    """Sends synthetic input to a Container, a StateStack, an Application or a game loop.

    Args:
        target: what receives the input (see the module documentation).
        through_sdl: push real SDL events (SDL_PushEvent) instead of handing
            guikit events over, so the app's own translation runs.
        frame: for your own loop: runs one frame of it (reading the events from
            SDL's queue when `through_sdl`). Without it, an Application runs its
            own frames and other targets have none.
        sdl: which SDL the events go through with `through_sdl`: "pygame",
            "pysdl2", or "auto" (pygame when pygame is loaded and pysdl2 is not).
        size: (width, height) of screenshots of a target that cannot take its
            own; the Application's window size is used for an Application.
        renderer: draws those screenshots; by default a software renderer,
            so a test needs no GL context.
        scale: drawing pixels per window unit for `through_sdl` mouse
            positions (an Application's own window scale is used for one).
        controller: the instance id the controller events claim to come from.

    Attributes:
        repeat: for a Container or StateStack target, the repeat timer held
            controller buttons go through (an Application has its own, and a
            ``frame=`` loop drives whatever it has).

    Raises:
        TypeError: when the target has no `handle_event` and no `frame` is given.
    """

    def __init__(
        self,
        target: Any,
        *,
        through_sdl: bool = False,
        frame: Callable[[], object] | None = None,
        sdl: SdlLibrary = "auto",
        size: tuple[int, int] = (640, 480),
        renderer: Renderer | None = None,
        scale: tuple[float, float] = (1.0, 1.0),
        controller: int = 0,
    ) -> None:
        reads_queue = _is_application(target) or (through_sdl and frame is not None)
        if not reads_queue and not callable(getattr(target, "handle_event", None)):
            raise TypeError(f"cannot drive {target!r}: it has no handle_event(event) method "
                            "(give an object that has one, or frame= with through_sdl=True "
                            "for a loop that reads SDL's queue itself)")
        self.target = target
        self.through_sdl = through_sdl
        self.frames = 0
        self._frame = frame
        self._app = target if _is_application(target) else None
        self._size = size
        self._renderer = renderer
        self._pending: list[ev.Event] = []
        self.controller = int(controller)
        self.repeat = RepeatTimer()
        self._queue: SdlQueue | PygameQueue | None = None
        if through_sdl:
            if self._app is not None:
                scale = self._app.window.pixel_scale()
            library = _choose_library(sdl, target)
            self._queue = SdlQueue(scale) if library == "pysdl2" else PygameQueue(scale)

    # -- the test's words -------------------------------------------------------------------

    def press(self, key: KeyLike, mods: int = 0) -> None:
        """Press a key (and keep it down)."""
        self.send(ev.KeyPressed(as_key(key), int(mods)))

    def release(self, key: KeyLike, mods: int = 0) -> None:
        """Release a key."""
        self.send(ev.KeyReleased(as_key(key), int(mods)))

    def tap(self, key: KeyLike, mods: int = 0) -> None:
        """Press and release a key, handled together (one frame for an Application)."""
        self.send(ev.KeyPressed(as_key(key), int(mods)), ev.KeyReleased(as_key(key), int(mods)))

    def hold(self, key: KeyLike, frames: int, mods: int = 0) -> None:
        """Press a key, let `frames` frames pass with it down, then release it.

        Raises:
            ValueError: for a negative frame count.
        """
        if frames < 0:
            raise ValueError(f"frames must not be negative, got {frames}")
        self._queue_events([ev.KeyPressed(as_key(key), int(mods))])
        self.step(frames)
        self.release(key, mods)

    def press_button(self, button: ButtonLike) -> None:
        """Press a controller button (and keep it down)."""
        self.send(ev.ControllerButtonPressed(as_button(button), self.controller))

    def release_button(self, button: ButtonLike) -> None:
        """Release a controller button."""
        self.send(ev.ControllerButtonReleased(as_button(button), self.controller))

    def tap_button(self, button: ButtonLike) -> None:
        """Press and release a controller button, handled together (one frame for an app)."""
        pressed = as_button(button)
        self.send(ev.ControllerButtonPressed(pressed, self.controller),
                  ev.ControllerButtonReleased(pressed, self.controller))

    def hold_button(self, button: ButtonLike, frames: int) -> None:
        """Press a controller button, let `frames` frames pass, then release it.

        guikit's repeat timer makes ``repeat=True`` presses while it is held
        (the Application's, or this driver's `repeat` for a Container or StateStack).

        Raises:
            ValueError: for a negative frame count.
        """
        if frames < 0:
            raise ValueError(f"frames must not be negative, got {frames}")
        self._queue_events([ev.ControllerButtonPressed(as_button(button), self.controller)])
        self.step(frames)
        self.release_button(button)

    def move_axis(self, axis: AxisLike, value: float) -> None:
        """Move a controller axis: -1..1 for sticks (y down positive), 0..1 for triggers.

        Raises:
            ValueError: for an unknown axis or a value that is not a finite number.
        """
        value = float(value)
        if not -1.0 <= value <= 1.0:
            raise ValueError(f"an axis value must be in -1..1, got {value!r}")
        self.send(ev.ControllerAxisMoved(as_axis(axis), value, self.controller))

    def plug_controller(self) -> None:
        """Tell the target a controller (this driver's `controller` id) was plugged in."""
        self.send(ev.ControllerAdded(self.controller))

    def unplug_controller(self) -> None:
        """Tell the target this driver's controller was unplugged."""
        self.send(ev.ControllerRemoved(self.controller))

    def type_text(self, text: str) -> None:
        """Type text: one TextInput per character, as a keyboard's platform sends it."""
        self.send(*(ev.TextTyped(char) for char in text))

    def move_mouse(self, x: float, y: float) -> None:
        """Move the pointer to (x, y), in window drawing pixels."""
        self.send(ev.MouseMoved(float(x), float(y)))

    def click(self, x: float, y: float, button: int = ev.MouseButton.LEFT) -> None:
        """Move to (x, y), press and release a mouse button there."""
        x, y = float(x), float(y)
        self.send(ev.MouseMoved(x, y), ev.MouseButtonPressed(x, y, int(button)),
                  ev.MouseButtonReleased(x, y, int(button)))

    def drag(self, start: tuple[float, float], end: tuple[float, float], *, steps: int = 6,
             button: int = ev.MouseButton.LEFT) -> None:
        """Press at `start`, move to `end` in `steps` even moves, release there (window
        drawing pixels): a drag and drop, or a window dragged by its title bar.

        Raises:
            ValueError: when steps is less than 1.
        """
        if steps < 1:
            raise ValueError(f"a drag needs at least one move, got steps={steps}")
        (x0, y0), (x1, y1) = (float(v) for v in start), (float(v) for v in end)
        events: list[ev.Event] = [ev.MouseMoved(x0, y0), ev.MouseButtonPressed(x0, y0, int(button))]
        for step in range(1, steps + 1):
            t = step / steps
            events.append(ev.MouseMoved(x0 + (x1 - x0) * t, y0 + (y1 - y0) * t))
        events.append(ev.MouseButtonReleased(x1, y1, int(button)))
        for event in events:
            self.send(event)

    def scroll(self, dx: float = 0.0, dy: float = 1.0) -> None:
        """Turn the mouse wheel (positive dy: up, away from the user)."""
        self.send(ev.MouseWheel(float(dx), float(dy)))

    def resize(self, width: int, height: int) -> None:
        """Tell the target its window changed size."""
        self.send(ev.Resized(int(width), int(height)))

    def quit(self) -> None:
        """Ask to close, as the window's close button does."""
        self.send(ev.Quit())

    def send(self, *events: ev.Event) -> None:
        """Deliver guikit events and let them be handled (see the module documentation)."""
        self._queue_events(list(events))
        self._settle()

    def step(self, frames: int = 1) -> None:
        """Let `frames` frames pass: updates for a StateStack, frames for an Application.

        Raises:
            ValueError: for a negative frame count.
            RuntimeError: when an Application has closed (its stack emptied or it quit).
        """
        if frames < 0:
            raise ValueError(f"frames must not be negative, got {frames}")
        if self._runs_frames:
            for _ in range(frames):
                self._run_one_frame()
            return
        self._deliver_now()
        update = getattr(self.target, "update", None)
        for _ in range(frames):
            for event in self.repeat.update(FRAME_SECONDS):
                self.target.handle_event(event)
            if callable(update):
                update(FRAME_SECONDS)
            self.frames += 1

    def settle(self, max_frames: int = 600) -> int:
        """Let frames pass until no state transition runs (guikit.transitions).

        After an action that changes screens with a transition, the next frames show
        both screens on their way; a test that looks at the new screen settles first.

        Returns:
            The frames run (0 when no transition was running).

        Raises:
            RuntimeError: when a transition still runs after `max_frames` frames.
        """
        stack = self._app.stack if self._app is not None else self.target
        ran = 0
        while getattr(stack, "transition", None) is not None:
            if ran >= max_frames:
                raise RuntimeError(f"a state transition still runs after {max_frames} frames")
            self.step(1)
            ran += 1
        return ran

    # -- looking ----------------------------------------------------------------------------

    def frame_pixels(self) -> np.ndarray:
        """What the target shows now: RGBA uint8, row 0 at the top."""
        if self._app is not None:
            return self._app.read_frame()
        own = getattr(self.target, "read_frame", None)
        if callable(own):
            return own()
        return self._render_target()

    def screenshot(self, path: str | Path) -> Path:
        """Save what the target shows now as a PNG and return the path.

        An Application (or a target with its own `screenshot(path)`) takes its
        own; anything else is drawn with the driver's renderer at `size`.
        """
        own = getattr(self.target, "screenshot", None)
        if callable(own):
            result = own(path)
            return Path(result) if result is not None else Path(path)
        from guikit.imageio import save_png

        return save_png(path, self._render_target())

    @property
    def sdl_library(self) -> str | None:
        """Which SDL's queue the events go through: "pygame", "pysdl2", or None (direct)."""
        if self._queue is None:
            return None
        return "pygame" if isinstance(self._queue, PygameQueue) else "pysdl2"

    @property
    def is_running(self) -> bool:
        """False once a driven Application has closed; True for every other target."""
        return self._app is None or self._app.is_running

    # -- plumbing ---------------------------------------------------------------------------

    @property
    def _runs_frames(self) -> bool:
        """Whether events wait for a frame (an Application or your own loop) to be handled."""
        return self._app is not None or self._frame is not None

    def _queue_events(self, events: list[ev.Event]) -> None:
        if self._queue is not None:
            for event in events:
                self._queue.push(event)
        elif self._app is not None:
            for event in events:
                self._app.post(event)
        else:
            self._pending.extend(events)

    def _settle(self) -> None:
        waits_for_a_frame = self._app is not None or (
            self._queue is not None and self._frame is not None)
        if waits_for_a_frame:
            self._run_one_frame()
        else:
            self._deliver_now()

    def _deliver_now(self) -> None:
        """Hand what is waiting to the target's handle_event (no frame passes)."""
        events, self._pending = self._pending, []
        if self._queue is not None and not self._runs_frames:
            events.extend(self._queue.drain())
        for event in self.repeat.feed_all(events):
            self.target.handle_event(event)

    def _run_one_frame(self) -> None:
        if self._app is not None:
            if not self._app.is_running:
                raise RuntimeError("the application has closed (its stack emptied or it quit)")
            self._app.run(frames=1)
        else:
            self._deliver_now()
            if self._frame is not None:
                self._frame()
        self.frames += 1

    def _render_target(self) -> np.ndarray:
        renderer = self._renderer
        if renderer is None:
            from guikit.render.software import SoftwareRenderer

            renderer = self._renderer = SoftwareRenderer()
        width, height = self._size
        renderer.begin_frame(width, height)
        # The theme's background, as an app clears to it, so the shot is opaque.
        renderer.fill_rect((0.0, 0.0, float(width), float(height)), renderer.theme.background)
        self.target.draw(renderer)
        renderer.end_frame()
        reader = getattr(renderer, "read_pixels", None)
        if callable(reader):
            return reader()
        from guikit.gl import read_pixels  # a GL renderer drew into the bound framebuffer

        return read_pixels(0, 0, width, height)

    def close(self) -> None:
        """Stop the SDL event system this driver started (safe to call twice)."""
        if self._queue is not None:
            self._queue.close()
            self._queue = None

    def __enter__(self) -> Self:
        return self

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        traceback: TracebackType | None,
    ) -> None:
        self.close()


# -- one-line conveniences ---------------------------------------------------------------------


@contextmanager
def _driver(target: Any, through_sdl: bool) -> Iterator[Driver]:
    driver = target if isinstance(target, Driver) else Driver(target, through_sdl=through_sdl)
    try:
        yield driver
    finally:
        if driver is not target:
            driver.close()


def press(target: Any, key: KeyLike, *, through_sdl: bool = False) -> None:
    """Press `key` on `target` (see `Driver.press`)."""
    with _driver(target, through_sdl) as driver:
        driver.press(key)


def release(target: Any, key: KeyLike, *, through_sdl: bool = False) -> None:
    """Release `key` on `target` (see `Driver.release`)."""
    with _driver(target, through_sdl) as driver:
        driver.release(key)


def tap(target: Any, key: KeyLike, *, through_sdl: bool = False) -> None:
    """Press and release `key` on `target` (see `Driver.tap`)."""
    with _driver(target, through_sdl) as driver:
        driver.tap(key)


def hold(target: Any, key: KeyLike, frames: int, *, through_sdl: bool = False) -> None:
    """Hold `key` down on `target` for `frames` frames (see `Driver.hold`)."""
    with _driver(target, through_sdl) as driver:
        driver.hold(key, frames)


def tap_button(target: Any, button: ButtonLike, *, through_sdl: bool = False) -> None:
    """Press and release a controller button on `target` (see `Driver.tap_button`)."""
    with _driver(target, through_sdl) as driver:
        driver.tap_button(button)


def hold_button(target: Any, button: ButtonLike, frames: int, *,
                through_sdl: bool = False) -> None:
    """Hold a controller button on `target` for `frames` frames (see `Driver.hold_button`)."""
    with _driver(target, through_sdl) as driver:
        driver.hold_button(button, frames)


def type_text(target: Any, text: str, *, through_sdl: bool = False) -> None:
    """Type `text` into `target` (see `Driver.type_text`)."""
    with _driver(target, through_sdl) as driver:
        driver.type_text(text)


def move_mouse(target: Any, x: float, y: float, *, through_sdl: bool = False) -> None:
    """Move the pointer over `target` to (x, y) (see `Driver.move_mouse`)."""
    with _driver(target, through_sdl) as driver:
        driver.move_mouse(x, y)


def click(target: Any, x: float, y: float, *, through_sdl: bool = False) -> None:
    """Click `target` at (x, y) with the left button (see `Driver.click`)."""
    with _driver(target, through_sdl) as driver:
        driver.click(x, y)


def step(target: Any, frames: int = 1) -> None:
    """Let `frames` frames pass for `target` (see `Driver.step`)."""
    with _driver(target, False) as driver:
        driver.step(frames)


def screenshot(target: Any, path: str | Path, *, size: tuple[int, int] = (640, 480)) -> Path:
    """Save a PNG of what `target` shows (see `Driver.screenshot`)."""
    driver = target if isinstance(target, Driver) else Driver(target, size=size)
    return driver.screenshot(path)


__all__ = [
    "FRAME_SECONDS",
    "AxisLike",
    "ButtonLike",
    "Driver",
    "KeyLike",
    "VirtualController",
    "as_axis",
    "as_button",
    "as_key",
    "click",
    "hold",
    "hold_button",
    "move_mouse",
    "press",
    "release",
    "screenshot",
    "step",
    "tap",
    "tap_button",
    "type_text",
]
