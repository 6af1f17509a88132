"""SDL2 (pysdl2) windows with an OpenGL context, and SDL event translation.

This module imports pysdl2; import it only in programs that use SDL through
pysdl2, never next to pygame (each bundles its own SDL2, and two in one
process break).
"""

from __future__ import annotations

import ctypes
import logging
import os
import sys
from typing import TYPE_CHECKING

import sdl2

from guikit import events as ev
from guikit.backends import _overlay
from guikit.backends._keymap import default_scancode
from guikit.backends.sdl_gamepad import (
    CONTROLLER_EVENT_TYPES,
    SDLControllers,
    controller_event,
    translate_controller,
)
from guikit.backends.sdl_text import (
    EDITING_EVENT_TYPES,
    SDLTextService,
    editing_to_sdl,
    translate_editing,
)
from guikit.errors import GLUnavailableError

if TYPE_CHECKING:
    from guikit.theme import Theme

log = logging.getLogger(__name__)

INSTALL_HINT = (
    "install an OpenGL driver with EGL support (on Debian/Ubuntu: "
    "apt install libegl1 libgl1-mesa-dri)"
)


def display_available() -> bool:
    """Whether a desktop display is reachable (always True off Linux and the BSDs)."""
    if not sys.platform.startswith(("linux", "freebsd", "openbsd", "netbsd")):
        return True
    return bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))


def choose_video_driver(headless: bool | None) -> str | None:
    """The SDL video driver to ask for: "offscreen" when headless, else SDL's choice.

    Args:
        headless: True forces the offscreen driver, False forces a real window,
            None respects an SDL_VIDEODRIVER the user set and otherwise picks
            offscreen only when no display is available.
    """
    if headless:
        return "offscreen"
    if headless is None:
        if os.environ.get("SDL_VIDEODRIVER"):
            return os.environ["SDL_VIDEODRIVER"]
        if not display_available():
            return "offscreen"
    return None


def _prefer_egl_for_pyopengl() -> None:
    """Point PyOpenGL at EGL, which SDL's offscreen driver uses for its contexts.

    PyOpenGL picks its platform once, on first import, and its GLX default
    cannot see an EGL context. When PyOpenGL is already imported the choice is
    fixed, so say so plainly instead of failing later in a GL call.
    """
    if "OpenGL" not in sys.modules:
        os.environ.setdefault("PYOPENGL_PLATFORM", "egl")
        return
    platform = type(getattr(sys.modules.get("OpenGL.platform"), "PLATFORM", None))
    name = platform.__name__
    # PyOpenGL 3.x has an EGLPlatform; 4.x one LinuxPlatform that speaks GLX and EGL
    # alike (it has an EGL interface): either can draw into SDL's offscreen context.
    if "EGL" not in name and not hasattr(platform, "EGL"):
        log.warning(
            "PyOpenGL was imported before the offscreen window was made and uses %s; "
            "set PYOPENGL_PLATFORM=egl before importing OpenGL for offscreen rendering", name
        )


def _sdl_error() -> str:
    return sdl2.SDL_GetError().decode("utf-8", "replace") or "unknown SDL error"


class SDLWindow:
    """An SDL2 window with a current OpenGL core-profile context.

    Args:
        title: the window title.
        size: the requested window size in screen units.
        headless: see `choose_video_driver`.
        vsync: wait for the display's refresh on swap.
        resizable: let the user resize the window.
        gl_version: the (major, minor) core-profile version to ask for.
        visible: show the window (headless windows are never shown).

    Raises:
        GLUnavailableError: when SDL or OpenGL cannot be initialised; the
            message says what is missing and how to install it.
    """

    def __init__(
        self,
        title: str = "guikit",
        size: tuple[int, int] = (1280, 720),
        *,
        headless: bool | None = None,
        vsync: bool = True,
        resizable: bool = True,
        gl_version: tuple[int, int] = (3, 3),
        visible: bool = True,
    ):
        self._window = None
        self._context = None
        self.driver = choose_video_driver(headless)
        self.headless = self.driver == "offscreen"
        if self.driver:
            os.environ["SDL_VIDEODRIVER"] = self.driver
        if self.headless:
            _prefer_egl_for_pyopengl()
            # SDL ignores controller presses while no window has keyboard focus,
            # which an offscreen window never gets.
            sdl2.SDL_SetHint(sdl2.SDL_HINT_JOYSTICK_ALLOW_BACKGROUND_EVENTS, b"1")
        if sdl2.SDL_InitSubSystem(sdl2.SDL_INIT_VIDEO | sdl2.SDL_INIT_EVENTS) != 0:
            raise GLUnavailableError(f"SDL could not start its video system: {_sdl_error()}")
        try:
            self._open(title, size, resizable, gl_version, visible)
        except BaseException:
            self.close()
            raise
        self.set_vsync(vsync)
        self.controllers = SDLControllers()

    def _open(self, title: str, size: tuple[int, int], resizable: bool,
              gl_version: tuple[int, int], visible: bool) -> None:
        for attribute, value in (
            (sdl2.SDL_GL_CONTEXT_MAJOR_VERSION, gl_version[0]),
            (sdl2.SDL_GL_CONTEXT_MINOR_VERSION, gl_version[1]),
            (sdl2.SDL_GL_CONTEXT_PROFILE_MASK, sdl2.SDL_GL_CONTEXT_PROFILE_CORE),
            (sdl2.SDL_GL_DOUBLEBUFFER, 1),
            (sdl2.SDL_GL_DEPTH_SIZE, 24),
            (sdl2.SDL_GL_STENCIL_SIZE, 8),
        ):
            sdl2.SDL_GL_SetAttribute(attribute, value)
        flags = sdl2.SDL_WINDOW_OPENGL | sdl2.SDL_WINDOW_ALLOW_HIGHDPI
        if resizable:
            flags |= sdl2.SDL_WINDOW_RESIZABLE
        flags |= sdl2.SDL_WINDOW_SHOWN if visible and not self.headless else sdl2.SDL_WINDOW_HIDDEN
        self._window = sdl2.SDL_CreateWindow(
            title.encode("utf-8"), sdl2.SDL_WINDOWPOS_CENTERED, sdl2.SDL_WINDOWPOS_CENTERED,
            int(size[0]), int(size[1]), flags,
        )
        if not self._window:
            raise GLUnavailableError(
                f"no OpenGL window could be made ({self.driver or 'default'} video driver: "
                f"{_sdl_error()}); {INSTALL_HINT}"
            )
        self._context = sdl2.SDL_GL_CreateContext(self._window)
        if not self._context:
            raise GLUnavailableError(
                f"no OpenGL {gl_version[0]}.{gl_version[1]} core context could be made "
                f"({_sdl_error()}); {INSTALL_HINT}"
            )
        self.make_current()

    @property
    def is_open(self) -> bool:
        """True until `close()`."""
        return self._window is not None

    @property
    def drawable_size(self) -> tuple[int, int]:
        """The framebuffer size in pixels (larger than the window size on high-DPI screens)."""
        w, h = ctypes.c_int(), ctypes.c_int()
        sdl2.SDL_GL_GetDrawableSize(self._window, ctypes.byref(w), ctypes.byref(h))
        return w.value, h.value

    @property
    def window_size(self) -> tuple[int, int]:
        """The window size in screen units, as mouse coordinates are given."""
        w, h = ctypes.c_int(), ctypes.c_int()
        sdl2.SDL_GetWindowSize(self._window, ctypes.byref(w), ctypes.byref(h))
        return w.value, h.value

    def pixel_scale(self) -> tuple[float, float]:
        """Framebuffer pixels per window unit, on each axis."""
        (dw, dh), (ww, wh) = self.drawable_size, self.window_size
        return (dw / ww if ww else 1.0), (dh / wh if wh else 1.0)

    def make_current(self) -> None:
        """Make this window's GL context current on the calling thread."""
        sdl2.SDL_GL_MakeCurrent(self._window, self._context)

    @property
    def refresh_rate(self) -> int:
        """The refresh rate of the display the window is on, in Hz (0 when unknown)."""
        if not self._window or self.headless:
            return 0
        mode = sdl2.SDL_DisplayMode()
        index = sdl2.SDL_GetWindowDisplayIndex(self._window)
        if index < 0 or sdl2.SDL_GetCurrentDisplayMode(index, ctypes.byref(mode)) != 0:
            return 0
        return max(0, int(mode.refresh_rate))

    def set_vsync(self, enabled: bool) -> bool:
        """Turn vsync on or off; returns whether the driver accepted the change."""
        accepted = sdl2.SDL_GL_SetSwapInterval(1 if enabled else 0) == 0
        if not accepted:
            log.info("the GL driver refused swap interval %d", 1 if enabled else 0)
        self.vsync = enabled and accepted
        return accepted

    @property
    def fullscreen(self) -> bool:
        """True while the window covers the screen (borderless, at the desktop's size)."""
        flags = sdl2.SDL_GetWindowFlags(self._window) if self._window else 0
        desktop = sdl2.SDL_WINDOW_FULLSCREEN_DESKTOP
        return (flags & desktop) == desktop

    def set_fullscreen(self, enabled: bool) -> bool:
        """Cover the screen (borderless, at the desktop's size) or go back to a window.

        Returns whether SDL made the change; when it refuses, the window stays as it
        was and the reason is logged.
        """
        flag = sdl2.SDL_WINDOW_FULLSCREEN_DESKTOP if enabled else 0
        if sdl2.SDL_SetWindowFullscreen(self._window, flag) != 0:
            log.warning("the window could not %s: %s",
                        "go fullscreen" if enabled else "leave fullscreen", _sdl_error())
            return False
        return True

    def resize(self, width: int, height: int) -> None:
        """Give the window a new size in screen units (a `Resized` event follows).

        Raises:
            ValueError: when a side is not a whole number from 1 to 16384.
        """
        for side in (width, height):
            if isinstance(side, bool) or not isinstance(side, int) or not 1 <= side <= 16384:
                raise ValueError(f"window sides must be whole numbers from 1 to 16384, "
                                 f"got {width!r} x {height!r}")
        sdl2.SDL_SetWindowSize(self._window, width, height)

    def set_title(self, title: str) -> None:
        """Change the window title."""
        sdl2.SDL_SetWindowTitle(self._window, title.encode("utf-8"))

    @property
    def title(self) -> str:
        """The window title (also the window's name for screen readers)."""
        raw = sdl2.SDL_GetWindowTitle(self._window) if self._window else b""
        return raw.decode("utf-8", "replace") if raw else ""

    @property
    def has_input_focus(self) -> bool:
        """Whether the window has the keyboard focus (an offscreen window always has)."""
        if self.headless:
            return True  # nothing else can have it; screen readers need a focused window
        flags = sdl2.SDL_GetWindowFlags(self._window) if self._window else 0
        return bool(flags & sdl2.SDL_WINDOW_INPUT_FOCUS)

    def native_handle(self) -> int | None:
        """The platform's window (HWND on Windows, NSWindow on macOS), or None elsewhere."""
        if not self._window:
            return None
        info = sdl2.SDL_SysWMinfo()
        sdl2.SDL_VERSION(info.version)
        if not sdl2.SDL_GetWindowWMInfo(self._window, ctypes.byref(info)):
            return None
        if info.subsystem == sdl2.SDL_SYSWM_WINDOWS:
            return int(info.info.win.window or 0) or None
        if info.subsystem == sdl2.SDL_SYSWM_COCOA:
            return int(info.info.cocoa.window or 0) or None
        return None

    def swap(self) -> None:
        """Show the frame just drawn."""
        sdl2.SDL_GL_SwapWindow(self._window)

    def poll_events(self) -> list[ev.Event]:
        """Drain SDL's event queue into guikit events (untranslatable ones are dropped).

        Game controllers are opened as they are added and closed as they go.
        """
        scale = self.pixel_scale()
        out: list[ev.Event] = []
        event = sdl2.SDL_Event()
        while sdl2.SDL_PollEvent(ctypes.byref(event)):
            self.controllers.track(event)
            translated = translate(event, scale=scale, window=self)
            if translated is not None:
                out.append(translated)
        return out

    def close(self) -> None:
        """Close the controllers, the context and the window, stop SDL's video; safe twice."""
        controllers = getattr(self, "controllers", None)
        if controllers is not None:
            controllers.close()
        if self._context:
            sdl2.SDL_GL_DeleteContext(self._context)
            self._context = None
        if self._window:
            sdl2.SDL_DestroyWindow(self._window)
            self._window = None
            sdl2.SDL_QuitSubSystem(sdl2.SDL_INIT_VIDEO | sdl2.SDL_INIT_EVENTS)


def translate(
    event: sdl2.SDL_Event,
    *,
    scale: tuple[float, float] = (1.0, 1.0),
    window: SDLWindow | None = None,
) -> ev.Event | None:
    """Turn one SDL_Event into a guikit event, or None for kinds guikit ignores.

    Args:
        event: the SDL event.
        scale: framebuffer pixels per window unit, applied to mouse positions so
            that they match drawing coordinates on high-DPI screens.
        window: the window, to report resizes in framebuffer pixels.
    """
    kind = event.type
    if kind == sdl2.SDL_KEYDOWN:
        key = event.key
        return ev.KeyPressed(ev.Key.from_code(key.keysym.sym), int(key.keysym.mod),
                             bool(key.repeat), int(key.keysym.scancode))
    if kind == sdl2.SDL_KEYUP:
        key = event.key
        return ev.KeyReleased(ev.Key.from_code(key.keysym.sym), int(key.keysym.mod),
                              int(key.keysym.scancode))
    if kind == sdl2.SDL_TEXTINPUT:
        return ev.TextTyped(bytes(event.text.text).split(b"\0", 1)[0].decode("utf-8", "replace"))
    if kind in EDITING_EVENT_TYPES:
        return translate_editing(event)
    if kind == sdl2.SDL_MOUSEMOTION:
        return ev.MouseMoved(event.motion.x * scale[0], event.motion.y * scale[1])
    if kind in (sdl2.SDL_MOUSEBUTTONDOWN, sdl2.SDL_MOUSEBUTTONUP):
        button = event.button
        cls = ev.MouseButtonPressed if kind == sdl2.SDL_MOUSEBUTTONDOWN else ev.MouseButtonReleased
        return cls(button.x * scale[0], button.y * scale[1], int(button.button))
    if kind == sdl2.SDL_MOUSEWHEEL:
        wheel = event.wheel
        flip = -1 if wheel.direction == sdl2.SDL_MOUSEWHEEL_FLIPPED else 1
        # The precise fields (SDL 2.0.18+) keep a touchpad's fractional steps.
        dx = wheel.preciseX if wheel.preciseX or not wheel.x else wheel.x
        dy = wheel.preciseY if wheel.preciseY or not wheel.y else wheel.y
        return ev.MouseWheel(float(dx * flip), float(dy * flip))
    if kind in CONTROLLER_EVENT_TYPES:
        return translate_controller(event)
    if kind == sdl2.SDL_QUIT:
        return ev.Quit()
    if kind == sdl2.SDL_WINDOWEVENT and event.window.event == sdl2.SDL_WINDOWEVENT_SIZE_CHANGED:
        if window is not None and window.is_open:
            return ev.Resized(*window.drawable_size)
        return ev.Resized(int(event.window.data1), int(event.window.data2))
    return None


# -- the way back, for guikit.testing (added by the embedding work, issue 7) ---------------


def to_sdl_event(
    event: ev.Event, *, scale: tuple[float, float] = (1.0, 1.0), window_id: int = 0
) -> sdl2.SDL_Event:
    """Build the SDL_Event that `translate` turns back into `event`.

    `guikit.testing` pushes these with SDL_PushEvent, so an application's own
    event translation runs on synthetic input exactly as on real input.

    Args:
        event: any guikit event.
        scale: framebuffer pixels per window unit; mouse positions are divided by it.
        window_id: the SDL window id the event claims to come from.

    Raises:
        TypeError: for an object that is not a guikit event.
    """
    out = sdl2.SDL_Event()
    if isinstance(event, ev.KeyPressed | ev.KeyReleased):
        pressed = isinstance(event, ev.KeyPressed)
        out.type = sdl2.SDL_KEYDOWN if pressed else sdl2.SDL_KEYUP
        key = out.key
        key.windowID = window_id
        key.state = sdl2.SDL_PRESSED if pressed else sdl2.SDL_RELEASED
        key.repeat = int(isinstance(event, ev.KeyPressed) and event.repeat)
        key.keysym.sym = int(event.key)
        key.keysym.mod = int(event.mods)
        key.keysym.scancode = int(event.scancode) or default_scancode(int(event.key))
    elif isinstance(event, ev.TextTyped):
        encoded = event.text.encode("utf-8")
        if len(encoded) > 31:
            raise ValueError(f"SDL carries at most 31 bytes of text per event, got {event.text!r}")
        out.type = sdl2.SDL_TEXTINPUT
        out.text.windowID = window_id
        out.text.text = encoded
    elif isinstance(event, ev.TextEditing):
        editing_to_sdl(event, out, window_id)
    elif isinstance(event, ev.MouseMoved):
        out.type = sdl2.SDL_MOUSEMOTION
        out.motion.windowID = window_id
        out.motion.x = round(event.x / scale[0])
        out.motion.y = round(event.y / scale[1])
    elif isinstance(event, ev.MouseButtonPressed | ev.MouseButtonReleased):
        pressed = isinstance(event, ev.MouseButtonPressed)
        out.type = sdl2.SDL_MOUSEBUTTONDOWN if pressed else sdl2.SDL_MOUSEBUTTONUP
        button = out.button
        button.windowID = window_id
        button.button = int(event.button)
        button.state = sdl2.SDL_PRESSED if pressed else sdl2.SDL_RELEASED
        button.clicks = 1
        button.x = round(event.x / scale[0])
        button.y = round(event.y / scale[1])
    elif isinstance(event, ev.MouseWheel):
        out.type = sdl2.SDL_MOUSEWHEEL
        wheel = out.wheel
        wheel.windowID = window_id
        wheel.direction = sdl2.SDL_MOUSEWHEEL_NORMAL
        wheel.x, wheel.y = round(event.dx), round(event.dy)
        wheel.preciseX, wheel.preciseY = float(event.dx), float(event.dy)
    elif isinstance(event, ev.Resized):
        out.type = sdl2.SDL_WINDOWEVENT
        out.window.windowID = window_id
        out.window.event = sdl2.SDL_WINDOWEVENT_SIZE_CHANGED
        out.window.data1, out.window.data2 = int(event.width), int(event.height)
    elif isinstance(event, ev.Quit):
        out.type = sdl2.SDL_QUIT
    elif not controller_event(event, out):
        raise TypeError(f"not a guikit event: {event!r}")
    return out


def push_event(event: ev.Event, *, scale: tuple[float, float] = (1.0, 1.0),
               window_id: int = 0) -> None:
    """Put a guikit event on SDL's event queue as the SDL_Event it came from.

    Raises:
        RuntimeError: when SDL refuses the event (its events subsystem is not running).
    """
    sdl_event = to_sdl_event(event, scale=scale, window_id=window_id)
    if sdl2.SDL_PushEvent(ctypes.byref(sdl_event)) != 1:
        raise RuntimeError(f"SDL_PushEvent refused {event!r}: {_sdl_error()}")


class GLOverlay(_overlay.GLOverlayBase):
    """A guikit GUI drawn with the GL renderer into a pysdl2 app's own window and context.

    The app keeps its window, its context and its loop; it hands SDL events to
    `handle_event` and calls `draw` after drawing its own frame, before
    swapping. Everything guikit does with GL leaves the app's GL state as it
    found it.

    Args:
        root: what to show and drive: a Container, a StateStack, any Component.
        theme: the theme (guikit's default if None).
        scale: framebuffer pixels per window unit, for mouse positions
            (SDLWindow.pixel_scale() on a high-DPI window).
        gamepads: start SDL's game controller system and open controllers as
            they are plugged in, so the GUI gets their buttons.

    Call `update(dt)` once a frame: held controller buttons repeat from it.

    Raises:
        guikit.gl.GLContextError: when no GL context is current.
    """

    def __init__(self, root: _overlay.GUIRoot, *, theme: Theme | None = None,
                 scale: tuple[float, float] = (1.0, 1.0), gamepads: bool = True) -> None:
        super().__init__(root, theme=theme, scale=scale)
        self.controllers = SDLControllers() if gamepads else None

    def _make_text_service(self) -> SDLTextService:
        return SDLTextService(scale=self.scale)

    def _window_title(self) -> str:
        window = sdl2.SDL_GL_GetCurrentWindow()
        raw = sdl2.SDL_GetWindowTitle(window) if window else b""
        return raw.decode("utf-8", "replace") if raw else "guikit"

    def _window_size(self) -> tuple[int, int] | None:
        window = sdl2.SDL_GL_GetCurrentWindow()
        if not window:
            return None
        w, h = ctypes.c_int(), ctypes.c_int()
        sdl2.SDL_GL_GetDrawableSize(window, ctypes.byref(w), ctypes.byref(h))
        return w.value, h.value

    def _window_focused(self) -> bool:
        window = sdl2.SDL_GL_GetCurrentWindow()
        if sdl2.SDL_GetCurrentVideoDriver() in (b"offscreen", b"dummy"):
            return True
        return bool(window and sdl2.SDL_GetWindowFlags(window) & sdl2.SDL_WINDOW_INPUT_FOCUS)

    def handle_event(self, event: sdl2.SDL_Event) -> bool:
        """Hand an SDL event to the GUI; True when the GUI took it (the app may skip it).

        An SDL_QUIT reaches the GUI but is never reported as taken. Game
        controllers are opened as they are added (with ``gamepads=True``).
        """
        if self.controllers is not None:
            self.controllers.track(event)
        return self._take(translate(event, scale=self.scale))

    def release(self) -> None:
        """Free the renderer's GL objects and close the controllers this overlay opened."""
        if self.controllers is not None:
            self.controllers.close()
        super().release()

    def draw(self, size: tuple[int, int] | None = None) -> None:
        """Draw the GUI over what the app drew this frame.

        Args:
            size: the framebuffer size in pixels; the current GL window's
                drawable size if None.

        Raises:
            RuntimeError: when no size is given and no GL window is current.
        """
        if size is None:
            window = sdl2.SDL_GL_GetCurrentWindow()
            if not window:
                raise RuntimeError("GLOverlay.draw() needs a current SDL GL window or a size")
            w, h = ctypes.c_int(), ctypes.c_int()
            sdl2.SDL_GL_GetDrawableSize(window, ctypes.byref(w), ctypes.byref(h))
            size = (w.value, h.value)
        self._draw_at(size)
