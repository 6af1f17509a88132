"""pysdl2 events to guikit events: SDL_Event structs pushed through SDL's real queue.

Each test fills an SDL_Event the way SDL fills it for real input, pushes it
with SDL_PushEvent, takes it back with SDL_PollEvent and translates what came
out. The reverse (`to_sdl_event`, which guikit.testing uses) is checked by a
round trip through the same queue.
"""

from __future__ import annotations

import ctypes
from collections.abc import Iterator

import pytest
import sdl2

from guikit import events as ev
from guikit.backends.sdl import push_event, to_sdl_event, translate


@pytest.fixture
def sdl_queue() -> Iterator[None]:
    if sdl2.SDL_InitSubSystem(sdl2.SDL_INIT_EVENTS) != 0:
        raise RuntimeError(sdl2.SDL_GetError().decode())
    sdl2.SDL_PumpEvents()
    sdl2.SDL_FlushEvents(sdl2.SDL_FIRSTEVENT, sdl2.SDL_LASTEVENT)
    yield
    sdl2.SDL_FlushEvents(sdl2.SDL_FIRSTEVENT, sdl2.SDL_LASTEVENT)
    sdl2.SDL_QuitSubSystem(sdl2.SDL_INIT_EVENTS)


def through_queue(event: sdl2.SDL_Event) -> sdl2.SDL_Event:
    assert sdl2.SDL_PushEvent(ctypes.byref(event)) == 1, sdl2.SDL_GetError()
    out = sdl2.SDL_Event()
    assert sdl2.SDL_PollEvent(ctypes.byref(out)) == 1
    return out


def key_event(kind: int, sym: int, scancode: int, mod: int = 0, repeat: int = 0):
    event = sdl2.SDL_Event()
    event.type = kind
    event.key.state = sdl2.SDL_PRESSED if kind == sdl2.SDL_KEYDOWN else sdl2.SDL_RELEASED
    event.key.repeat = repeat
    event.key.keysym.sym = sym
    event.key.keysym.scancode = scancode
    event.key.keysym.mod = mod
    return event


def test_keydown(sdl_queue) -> None:
    made = key_event(sdl2.SDL_KEYDOWN, sdl2.SDLK_a, sdl2.SDL_SCANCODE_A, sdl2.KMOD_LSHIFT)
    assert translate(through_queue(made)) == ev.KeyPressed(ev.Key.A, ev.KeyMod.LSHIFT, False, 4)


def test_keydown_repeat(sdl_queue) -> None:
    made = key_event(sdl2.SDL_KEYDOWN, sdl2.SDLK_DOWN, sdl2.SDL_SCANCODE_DOWN, repeat=1)
    assert translate(through_queue(made)) == ev.KeyPressed(ev.Key.DOWN, 0, True, 81)


def test_keyup(sdl_queue) -> None:
    made = key_event(sdl2.SDL_KEYUP, sdl2.SDLK_RETURN, sdl2.SDL_SCANCODE_RETURN)
    assert translate(through_queue(made)) == ev.KeyReleased(ev.Key.RETURN, 0, 40)


def test_textinput(sdl_queue) -> None:
    made = sdl2.SDL_Event()
    made.type = sdl2.SDL_TEXTINPUT
    made.text.text = "h\u00e9!".encode()
    assert translate(through_queue(made)) == ev.TextTyped("h\u00e9!")


def test_mousemotion_scaled_to_framebuffer_pixels(sdl_queue) -> None:
    made = sdl2.SDL_Event()
    made.type = sdl2.SDL_MOUSEMOTION
    made.motion.x, made.motion.y, made.motion.xrel = 30, 40, 2
    assert translate(through_queue(made), scale=(2.0, 1.5)) == ev.MouseMoved(60.0, 60.0)


@pytest.mark.parametrize(("kind", "cls"), [(sdl2.SDL_MOUSEBUTTONDOWN, ev.MouseButtonPressed),
                                           (sdl2.SDL_MOUSEBUTTONUP, ev.MouseButtonReleased)])
def test_mouse_buttons(sdl_queue, kind: int, cls: type) -> None:
    made = sdl2.SDL_Event()
    made.type = kind
    made.button.button = sdl2.SDL_BUTTON_RIGHT
    made.button.state = sdl2.SDL_PRESSED if kind == sdl2.SDL_MOUSEBUTTONDOWN else 0
    made.button.clicks = 1
    made.button.x, made.button.y = 5, 6
    assert translate(through_queue(made)) == cls(5.0, 6.0, 3)


@pytest.mark.parametrize(("direction", "dy"), [(sdl2.SDL_MOUSEWHEEL_NORMAL, 1.0),
                                               (sdl2.SDL_MOUSEWHEEL_FLIPPED, -1.0)])
def test_mousewheel(sdl_queue, direction: int, dy: float) -> None:
    made = sdl2.SDL_Event()
    made.type = sdl2.SDL_MOUSEWHEEL
    made.wheel.y = 1
    made.wheel.direction = direction
    assert translate(through_queue(made)) == ev.MouseWheel(0.0, dy)


def window_event(kind: int, width: int, height: int) -> sdl2.SDL_Event:
    made = sdl2.SDL_Event()
    made.type = sdl2.SDL_WINDOWEVENT
    made.window.event = kind
    made.window.data1, made.window.data2 = width, height
    return made


def test_windowsizechanged(sdl_queue) -> None:
    made = window_event(sdl2.SDL_WINDOWEVENT_SIZE_CHANGED, 640, 480)
    assert translate(through_queue(made)) == ev.Resized(640, 480)


def test_windowsizechanged_reports_the_windows_drawable_size(sdl_queue, gl_context) -> None:
    made = window_event(sdl2.SDL_WINDOWEVENT_SIZE_CHANGED, 1, 1)
    assert translate(through_queue(made), window=gl_context) == ev.Resized(256, 256)


def test_window_resized_alone_is_not_a_second_resize(sdl_queue) -> None:
    # SDL sends RESIZED and SIZE_CHANGED for one user resize; only the latter counts.
    assert translate(through_queue(window_event(sdl2.SDL_WINDOWEVENT_RESIZED, 9, 9))) is None


def test_quit(sdl_queue) -> None:
    made = sdl2.SDL_Event()
    made.type = sdl2.SDL_QUIT
    assert translate(through_queue(made)) == ev.Quit()


EVERY_KIND = [
    ev.KeyPressed(ev.Key.UP, ev.KeyMod.LCTRL, True, 82),
    ev.KeyPressed(ev.Key.S),  # no scancode given: SDL's own for the key is filled in
    ev.KeyReleased(ev.Key.ESCAPE, 0, 41),
    ev.TextTyped("\u00fcber"),
    ev.MouseMoved(12.0, 34.0),
    ev.MouseButtonPressed(1.0, 2.0, 1),
    ev.MouseButtonReleased(3.0, 4.0, 4),
    ev.MouseWheel(-1.0, 2.0),
    ev.Resized(300, 200),
    ev.Quit(),
]


def test_to_sdl_event_round_trips_through_sdls_queue(sdl_queue) -> None:
    for event in EVERY_KIND:
        push_event(event)
    out = sdl2.SDL_Event()
    got = []
    while sdl2.SDL_PollEvent(ctypes.byref(out)):
        got.append(translate(out))
    expected = list(EVERY_KIND)
    expected[1] = ev.KeyPressed(ev.Key.S, 0, False, sdl2.SDL_SCANCODE_S)
    assert got == expected


def test_to_sdl_event_divides_mouse_positions_by_the_scale() -> None:
    made = to_sdl_event(ev.MouseMoved(60.0, 30.0), scale=(2.0, 2.0))
    assert (made.motion.x, made.motion.y) == (30, 15)
    assert translate(made, scale=(2.0, 2.0)) == ev.MouseMoved(60.0, 30.0)


def test_to_sdl_event_refuses_what_sdl_cannot_carry() -> None:
    with pytest.raises(ValueError, match="31 bytes"):
        to_sdl_event(ev.TextTyped("x" * 40))
    with pytest.raises(TypeError, match="not a guikit event"):
        to_sdl_event("KeyPressed")  # type: ignore[arg-type]
