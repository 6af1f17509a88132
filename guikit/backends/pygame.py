"""Embedding guikit in a pygame-ce game: event translation and two ways to draw.

pygame brings its own SDL2, so this module never imports pysdl2: a process that
loads two SDL2 libraries breaks in ways that are hard to trace. Drawing works
either of two ways:

- `SurfaceOverlay` draws with the software renderer onto any `pygame.Surface`
  (the display surface of an ordinary pygame game); no OpenGL needed.
- `GLOverlay` draws with guikit's GL renderer into the current context of a
  window opened with ``pygame.OPENGL``, and leaves the game's GL state as it
  found it.

Both take pygame events straight from ``pygame.event.get()``::

    overlay = SurfaceOverlay(menu)
    for event in pygame.event.get():
        overlay.handle_event(event)
    overlay.draw(screen)
"""

from __future__ import annotations

import sys
from collections.abc import Iterable
from typing import TYPE_CHECKING, Literal

import numpy as np
import pygame

from guikit import events as ev
from guikit.backends._keymap import default_scancode
from guikit.backends._overlay import GLOverlayBase, GUIRoot, Overlay
from guikit.backends.pygame_gamepad import (
    CONTROLLER_EVENT_TYPES,
    PygameControllers,
    to_pygame_controller_event,
    translate_controller,
)
from guikit.backends.pygame_text import PygameTextService

if TYPE_CHECKING:
    from guikit.theme import Theme

# pygame 2 reports the wheel twice: as MOUSEWHEEL and, for old code, as presses of
# buttons 4 and 5. It then numbers SDL's extra buttons X1 and X2 as 6 and 7.
_WHEEL_BUTTONS = (4, 5)
_EXTRA_BUTTON_SHIFT = 2


def _key(event: pygame.event.Event, keys_down: set[int] | None) -> ev.Event:
    """A key event; a KEYDOWN of a key already down is a repeat (pygame has no repeat flag).

    pygame drops SDL's own repeats and, after ``pygame.key.set_repeat``, posts
    plain copies of the KEYDOWN instead: only the keys seen down tell them apart.
    """
    key, mods = int(event.key), int(getattr(event, "mod", 0))
    scancode = int(getattr(event, "scancode", 0))
    if event.type == pygame.KEYUP:
        if keys_down is not None:
            keys_down.discard(key)
        return ev.KeyReleased(ev.Key.from_code(key), mods, scancode)
    repeat = bool(getattr(event, "repeat", False))
    if keys_down is not None:
        repeat = repeat or key in keys_down
        keys_down.add(key)
    return ev.KeyPressed(ev.Key.from_code(key), mods, repeat, scancode)


def _text(event: pygame.event.Event, scale: tuple[float, float]) -> ev.Event | None:
    return ev.TextTyped(event.text) if event.text else None


def _editing(event: pygame.event.Event, scale: tuple[float, float]) -> ev.Event:
    return ev.TextEditing(event.text, int(event.start), int(event.length))


def _motion(event: pygame.event.Event, scale: tuple[float, float]) -> ev.Event:
    x, y = event.pos
    return ev.MouseMoved(x * scale[0], y * scale[1])


def _sdl_button(button: int) -> int | None:
    """SDL's number for a pygame button, or None for pygame's wheel-as-button events."""
    if button in _WHEEL_BUTTONS:
        return None
    return button - _EXTRA_BUTTON_SHIFT if button > _WHEEL_BUTTONS[-1] else button


def _button(event: pygame.event.Event, scale: tuple[float, float]) -> ev.Event | None:
    button = _sdl_button(int(event.button))
    if button is None:
        return None
    x, y = event.pos
    kind = ev.MouseButtonPressed if event.type == pygame.MOUSEBUTTONDOWN else ev.MouseButtonReleased
    return kind(x * scale[0], y * scale[1], button)


def _wheel(event: pygame.event.Event, scale: tuple[float, float]) -> ev.Event:
    # precise_* carries the fractional scrolling of touchpads; posted events may lack it.
    dx = float(getattr(event, "precise_x", event.x))
    dy = float(getattr(event, "precise_y", event.y))
    flip = -1.0 if getattr(event, "flipped", False) else 1.0
    return ev.MouseWheel(dx * flip + 0.0, dy * flip + 0.0)  # + 0.0: no negative zero


def _videoresize(event: pygame.event.Event, scale: tuple[float, float]) -> ev.Event:
    return ev.Resized(round(event.w * scale[0]), round(event.h * scale[1]))


def _size_changed(event: pygame.event.Event, scale: tuple[float, float]) -> ev.Event:
    return ev.Resized(round(event.x * scale[0]), round(event.y * scale[1]))


def _quit(event: pygame.event.Event, scale: tuple[float, float]) -> ev.Event:
    return ev.Quit()


_TRANSLATORS = {
    pygame.TEXTINPUT: _text,
    pygame.TEXTEDITING: _editing,
    pygame.MOUSEMOTION: _motion,
    pygame.MOUSEBUTTONDOWN: _button,
    pygame.MOUSEBUTTONUP: _button,
    pygame.MOUSEWHEEL: _wheel,
    pygame.VIDEORESIZE: _videoresize,
    pygame.WINDOWSIZECHANGED: _size_changed,
    pygame.QUIT: _quit,
}


def translate(
    event: pygame.event.Event,
    *,
    scale: tuple[float, float] = (1.0, 1.0),
    keys_down: set[int] | None = None,
    controllers: PygameControllers | None = None,
) -> ev.Event | None:
    """Turn one pygame event into a guikit event, or None for kinds guikit ignores.

    pygame's wheel-as-button presses (buttons 4 and 5) give None, since the
    MOUSEWHEEL event that comes with them carries the scroll; pygame's buttons
    6 and 7 become SDL's 4 and 5 (X1, X2), as `guikit.backends.sdl` numbers them.
    pygame has no repeat flag on KEYDOWN: give `keys_down` (a set this function
    keeps up to date) and a KEYDOWN of a key already down is a repeat, as the
    copies ``pygame.key.set_repeat`` makes are; without it `repeat` is False.

    Args:
        event: an event from ``pygame.event.get()``.
        scale: drawing pixels per window unit, applied to mouse positions and
            sizes (1 unless the window is high-DPI and drawn at full resolution).
        keys_down: the keys held, kept up to date across calls, for repeats.
        controllers: opens added game controllers and closes removed ones.
    """
    kind = event.type
    if kind in (pygame.KEYDOWN, pygame.KEYUP):
        return _key(event, keys_down)
    if kind in CONTROLLER_EVENT_TYPES:
        return translate_controller(event, controllers)
    translator = _TRANSLATORS.get(kind)
    return None if translator is None else translator(event, scale)


def translate_all(
    events: Iterable[pygame.event.Event],
    *,
    scale: tuple[float, float] = (1.0, 1.0),
    keys_down: set[int] | None = None,
    controllers: PygameControllers | None = None,
) -> list[ev.Event]:
    """Translate many pygame events, dropping the ones guikit ignores.

    One resize makes pygame send both VIDEORESIZE and WINDOWSIZECHANGED; a
    Resized equal to the one just before it is dropped, so a resize arrives once.
    `keys_down` and `controllers` are as for `translate`.
    """
    out: list[ev.Event] = []
    for event in events:
        translated = translate(event, scale=scale, keys_down=keys_down,
                               controllers=controllers)
        if translated is None:
            continue
        if isinstance(translated, ev.Resized) and out and out[-1] == translated:
            continue
        out.append(translated)
    return out


def _pygame_button(button: int) -> int:
    return button + _EXTRA_BUTTON_SHIFT if button > 3 else button


def _unicode_of(key: int, mods: int) -> str:
    """The character a plain key press types (what pygame puts in KEYDOWN's `unicode`)."""
    if not 32 <= key < 127:
        return "\r" if key == ev.Key.RETURN else ""
    char = chr(key)
    return char.upper() if mods & (ev.KeyMod.SHIFT | ev.KeyMod.CAPS) else char


def to_pygame_event(
    event: ev.Event, *, scale: tuple[float, float] = (1.0, 1.0)
) -> pygame.event.Event:
    """Build the pygame event that `translate` turns back into `event`.

    `guikit.testing` posts these with ``pygame.event.post``, so a pygame game's
    own event loop runs on synthetic input. A Resized becomes VIDEORESIZE. A
    KeyPressed's `repeat` is not carried (pygame events have no such field):
    `translate` with `keys_down` finds it again from the keys held.

    Raises:
        TypeError: for an object that is not a guikit event.
    """
    make = pygame.event.Event
    if isinstance(event, ev.KeyPressed | ev.KeyReleased):
        kind = pygame.KEYDOWN if isinstance(event, ev.KeyPressed) else pygame.KEYUP
        scancode = int(event.scancode) or default_scancode(int(event.key))
        return make(kind, key=int(event.key), mod=int(event.mods), scancode=scancode,
                    unicode=_unicode_of(int(event.key), int(event.mods)))
    if isinstance(event, ev.TextTyped):
        return make(pygame.TEXTINPUT, text=event.text)
    if isinstance(event, ev.TextEditing):
        return make(pygame.TEXTEDITING, text=event.text, start=event.start, length=event.length)
    pos = (round(getattr(event, "x", 0) / scale[0]), round(getattr(event, "y", 0) / scale[1]))
    if isinstance(event, ev.MouseMoved):
        return make(pygame.MOUSEMOTION, pos=pos, rel=(0, 0), buttons=(0, 0, 0), touch=False)
    if isinstance(event, ev.MouseButtonPressed | ev.MouseButtonReleased):
        kind = (pygame.MOUSEBUTTONDOWN if isinstance(event, ev.MouseButtonPressed)
                else pygame.MOUSEBUTTONUP)
        return make(kind, pos=pos, button=_pygame_button(int(event.button)), touch=False)
    if isinstance(event, ev.MouseWheel):
        return make(pygame.MOUSEWHEEL, x=round(event.dx), y=round(event.dy),
                    precise_x=float(event.dx), precise_y=float(event.dy), flipped=False,
                    touch=False)
    if isinstance(event, ev.Resized):
        width = round(event.width / scale[0])
        height = round(event.height / scale[1])
        return make(pygame.VIDEORESIZE, size=(width, height), w=width, h=height)
    if isinstance(event, ev.Quit):
        return make(pygame.QUIT)
    controller = to_pygame_controller_event(event)
    if controller is not None:
        return controller
    raise TypeError(f"not a guikit event: {event!r}")


# -- drawing ------------------------------------------------------------------------------------


class _PygameInput:
    """What both pygame overlays keep between events: held keys, open controllers."""

    scale: tuple[float, float]
    _keys_down: set[int]
    controllers: PygameControllers | None

    def _start_input(self, gamepads: bool) -> None:
        self._keys_down = set()
        self.controllers = PygameControllers() if gamepads else None

    def _window_title(self) -> str:
        return pygame.display.get_caption()[0] if pygame.display.get_init() else "guikit"

    def _window_focused(self) -> bool:
        if not pygame.display.get_init():
            return False
        # An offscreen window never gets the focus, and nothing else can have it.
        return pygame.display.get_driver() in ("dummy", "offscreen") or pygame.key.get_focused()

    def _window_size(self) -> tuple[int, int] | None:
        surface = pygame.display.get_surface() if pygame.display.get_init() else None
        return None if surface is None else surface.get_size()

    def _window_handle(self) -> object:
        info = pygame.display.get_wm_info() if pygame.display.get_init() else {}
        return info.get("window") if sys.platform in ("win32", "darwin") else None

    def _translate(self, event: pygame.event.Event) -> ev.Event | None:
        return translate(event, scale=self.scale, keys_down=self._keys_down,
                         controllers=self.controllers)

    def _stop_input(self) -> None:
        if self.controllers is not None:
            self.controllers.close()


class SurfaceOverlay(_PygameInput, Overlay):
    """Draws a guikit GUI onto a `pygame.Surface` with the software renderer.

    The GUI is drawn into a transparent canvas that it keeps between frames, and
    blended over the surface (premultiplied, as the GL renderer blends), so it shows
    on top of whatever the game drew. A frame repaints the canvas only where the GUI
    changed (a slider's thumb, a caption: see `guikit.render.software`), and puts it
    on the surface over only the 32-pixel tiles the GUI covers, with one
    ``Surface.blits`` call. The canvas is kept in the byte order of the surface
    (BGRA for a display surface), shared with a pygame Surface, so no frame converts
    pixels.

    Held keys repeat as ``KeyPressed(repeat=True)`` once the game turns on
    pygame's key repeat (``pygame.key.set_repeat(350, 80)``; pygame drops SDL's
    own repeats). Held controller buttons repeat, and the left stick moves like
    the D-pad, through `repeat`: call `update(dt)` once a frame.

    Args:
        root: what to show and drive: a Container, a StateStack, any Component.
        theme: the theme (guikit's default if None).
        scale: drawing pixels per window unit, for mouse positions.
        gamepads: open game controllers as they are plugged in (through
            ``pygame._sdl2.controller``) so the GUI gets their buttons.
    """

    def __init__(self, root: GUIRoot, *, theme: Theme | None = None,
                 scale: tuple[float, float] = (1.0, 1.0), gamepads: bool = True) -> None:
        from guikit.render.software import SoftwareRenderer

        super().__init__(root, scale)
        self._start_input(gamepads)
        self.renderer = SoftwareRenderer(theme, channel_order="BGRA")
        self._canvas: np.ndarray | None = None
        self._image: pygame.Surface | None = None
        # What the last draw put on which surface, for draw(cleared=False).
        self._shown: tuple[int, tuple[int, int], int] | None = None

    def _make_text_service(self) -> PygameTextService:
        return PygameTextService(self.scale)

    def handle_event(self, event: pygame.event.Event) -> bool:
        """Hand a pygame event to the GUI; True when the GUI took it (the game may skip it).

        A QUIT reaches the GUI but is never reported as taken.
        """
        return self._take(self._translate(event))

    def release(self) -> None:
        """Close the game controllers this overlay opened; stop giving fields its clipboard."""
        self._stop_input()
        self._image = None
        self._canvas = None
        self.renderer.release()
        super().release()

    def draw(self, surface: pygame.Surface, *, cleared: bool = True) -> list[pygame.Rect]:
        """Draw the GUI over `surface` (the display surface, usually), at its size.

        Args:
            surface: what to draw on.
            cleared: False promises that `surface` still shows exactly what the last
                `draw` left on it (the game drew nothing there since, as a game that
                updates only dirty rectangles does). Where the GUI is opaque, an
                unchanged frame then draws nothing and a changed one only its damage;
                a translucent GUI is drawn whole, as usual.

        Returns:
            The rectangles of `surface` drawn on, for ``pygame.display.update(rects)``;
            empty for a surface with no area (a minimised window), which is skipped.
        """
        width, height = surface.get_size()
        if width <= 0 or height <= 0:
            self._shown = None
            return []
        renderer = self.renderer
        self._accessibility_pass(renderer)
        order = _channel_order(surface)
        if renderer.channel_order != order:
            renderer.channel_order = order
        renderer.begin_frame(width, height)
        self.root.draw(renderer)
        renderer.end_frame()
        image = self._surface_of(renderer.canvas, order)
        shown = (id(surface), (width, height), renderer.version)
        kept = (not cleared and self._shown is not None
                and self._shown[:2] == shown[:2])
        self._shown = shown
        if kept:
            if renderer.stats.skipped:
                return []
            damage = renderer.damage
            if _opaque(renderer.canvas, damage):
                return _blit(surface, image, damage)
        return _blit(surface, image, renderer.cover)

    def _surface_of(self, canvas: np.ndarray, order: str) -> pygame.Surface:
        """A pygame Surface sharing the canvas's pixels (made again when it is replaced)."""
        if self._image is None or self._canvas is not canvas:
            self._canvas = canvas
            height, width = canvas.shape[:2]
            layout: Literal["BGRA", "RGBA"] = "BGRA" if order == "BGRA" else "RGBA"
            self._image = pygame.image.frombuffer(canvas.data, (width, height), layout)
        return self._image


def _channel_order(surface: pygame.Surface) -> str:
    """The byte order a canvas blits onto `surface` fastest in: the surface's own (pygame's
    premultiplied blit takes its SIMD path only between surfaces of the same layout)."""
    if surface.get_bytesize() == 4 and surface.get_masks()[:3] == (0xFF, 0xFF00, 0xFF0000):
        return "RGBA"
    return "BGRA"


def _opaque(canvas: np.ndarray, rects: list[tuple[int, int, int, int]]) -> bool:
    """Whether every pixel of the canvas inside `rects` is opaque."""
    return all(canvas[y:y + h, x:x + w, 3].min(initial=255) == 255 for x, y, w, h in rects)


def _blit(surface: pygame.Surface, image: pygame.Surface,
          rects: list[tuple[int, int, int, int]]) -> list[pygame.Rect]:
    """Blend `rects` of the canvas over the same rectangles of `surface`."""
    areas = [pygame.Rect(rect) for rect in rects]
    surface.blits([(image, area.topleft, area, pygame.BLEND_PREMULTIPLIED) for area in areas],
                  doreturn=False)
    return areas


class GLOverlay(_PygameInput, GLOverlayBase):
    """Draws a guikit GUI with the GL renderer into the current pygame OPENGL window.

    Make it after ``pygame.display.set_mode(size, pygame.OPENGL | ...)``. It
    draws into whatever framebuffer the game has bound and leaves the game's GL
    state as it found it (program, vertex array, buffers, blending, depth and
    scissor tests, viewport, textures, framebuffers, pixel alignment).

    Held keys repeat as ``KeyPressed(repeat=True)`` once the game turns on
    pygame's key repeat (``pygame.key.set_repeat(350, 80)``; pygame drops SDL's
    own repeats). Held controller buttons repeat, and the left stick moves like
    the D-pad, through `repeat`: call `update(dt)` once a frame.

    Args:
        root: what to show and drive: a Container, a StateStack, any Component.
        theme: the theme (guikit's default if None).
        scale: drawing pixels per window unit, for mouse positions.
        gamepads: open game controllers as they are plugged in.

    Raises:
        guikit.gl.GLContextError: when no GL context is current.
    """

    def __init__(self, root: GUIRoot, *, theme: Theme | None = None,
                 scale: tuple[float, float] = (1.0, 1.0), gamepads: bool = True) -> None:
        super().__init__(root, theme=theme, scale=scale)
        self._start_input(gamepads)

    def _make_text_service(self) -> PygameTextService:
        return PygameTextService(self.scale)

    def handle_event(self, event: pygame.event.Event) -> bool:
        """Hand a pygame event to the GUI; True when the GUI took it (the game may skip it).

        A QUIT reaches the GUI but is never reported as taken.
        """
        return self._take(self._translate(event))

    def release(self) -> None:
        """Free the renderer's GL objects and close the controllers this overlay opened."""
        self._stop_input()
        super().release()

    def draw(self, size: tuple[int, int] | None = None) -> None:
        """Draw the GUI over what the game drew this frame; a framebuffer with no area
        (a minimised window) is skipped.

        Args:
            size: the framebuffer size in pixels; the display surface's size if None.

        Raises:
            RuntimeError: when there is no pygame window and no size is given.
        """
        if size is None:
            surface = pygame.display.get_surface()
            if surface is None:
                raise RuntimeError("GLOverlay.draw() needs an open pygame window "
                                   "(pygame.display.set_mode with pygame.OPENGL)")
            size = surface.get_size()
        self._draw_at(size)


__all__ = ["GLOverlay", "SurfaceOverlay", "to_pygame_event", "translate", "translate_all"]
