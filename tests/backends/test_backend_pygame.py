"""pygame-ce events to guikit events, with events pygame itself made.

Two sources of real events, both in a child process (pygame and pysdl2 must
not share one): events built with pygame's own API and passed through its
queue (``pygame.event.post`` then ``pygame.event.get``), and raw SDL events
pushed into pygame's own SDL2 with SDL_PushEvent, which pygame converts the way
it converts input from the OS (its wheel-as-button presses, its numbering of
the extra mouse buttons, the VIDEORESIZE + WINDOWSIZECHANGED pair).
"""

from __future__ import annotations

import pytest
from embedding_support import run_python

from guikit import events as ev

_CHILD = r"""
import ctypes, struct, sys
import pygame
from guikit.backends import pygame as gp
from guikit import events as ev

pygame.display.init()
pygame.display.set_mode((320, 240))
pygame.event.get()

def through_queue(*made):
    for event in made:
        pygame.event.post(event)
    return pygame.event.get()

E = pygame.event.Event
api = {
    "KEYDOWN": E(pygame.KEYDOWN, key=pygame.K_a, mod=pygame.KMOD_LSHIFT, scancode=4,
                 unicode="A"),
    "KEYUP": E(pygame.KEYUP, key=pygame.K_DOWN, mod=0, scancode=81, unicode=""),
    "TEXTINPUT": E(pygame.TEXTINPUT, text="h\u00e9"),
    "MOUSEMOTION": E(pygame.MOUSEMOTION, pos=(30, 40), rel=(2, 3), buttons=(0, 0, 0)),
    "MOUSEBUTTONDOWN": E(pygame.MOUSEBUTTONDOWN, pos=(5, 6), button=1),
    "MOUSEBUTTONUP": E(pygame.MOUSEBUTTONUP, pos=(7, 8), button=3),
    "MOUSEWHEEL": E(pygame.MOUSEWHEEL, x=0, y=-1, flipped=False),
    "VIDEORESIZE": E(pygame.VIDEORESIZE, size=(640, 480), w=640, h=480),
    "WINDOWSIZECHANGED": E(pygame.WINDOWSIZECHANGED, x=800, y=600),
    "QUIT": E(pygame.QUIT),
}
translated = {}
for name, made in api.items():
    (got,) = through_queue(made)
    translated[name] = gp.translate(got)
scaled = gp.translate(through_queue(E(pygame.MOUSEMOTION, pos=(10, 20)))[0], scale=(2.0, 2.0))

# Raw SDL events into pygame's own SDL2: find the copy pygame loaded.
with open("/proc/self/maps") as maps:
    paths = {line.split()[-1] for line in maps if "libSDL2-2" in line}
sdl = ctypes.CDLL(sorted(paths)[0])

def push(fmt, *values, text=b""):
    data = bytearray(56)
    struct.pack_into(fmt, data, 0, *values)
    data[12:12 + len(text)] = text
    buffer = ctypes.create_string_buffer(bytes(data), 56)
    if sdl.SDL_PushEvent(buffer) != 1:
        raise RuntimeError("SDL_PushEvent failed")

BUTTON = "<IIIIBBBBii"  # type, timestamp, windowID, which, button, state, clicks, pad, x, y
push(BUTTON, 0x401, 0, 1, 0, 1, 1, 1, 0, 11, 12)   # left down
push(BUTTON, 0x401, 0, 1, 0, 4, 1, 1, 0, 13, 14)   # X1 down (SDL's button 4)
push("<IIIIiiIff", 0x403, 0, 1, 0, 0, 1, 1, 0.0, 1.5)  # wheel, flipped, precise y 1.5
push("<IIIBBBBii", 0x200, 0, 1, 5, 0, 0, 0, 300, 200)  # SDL_WINDOWEVENT_RESIZED
push("<IIIBBBBii", 0x200, 0, 1, 6, 0, 0, 0, 300, 200)  # SDL_WINDOWEVENT_SIZE_CHANGED
push("<IIIBBBBiiHI", 0x300, 0, 1, 1, 0, 0, 0, 82, 0x40000052, 0x40, 0)  # Up down, LCTRL
push("<III", 0x303, 0, 1, text="\u00fc!".encode())  # text input
raw_events = pygame.event.get()
raw = {
    "pygame_names": [pygame.event.event_name(e.type) for e in raw_events],
    "pygame_buttons": [e.button for e in raw_events if e.type == pygame.MOUSEBUTTONDOWN],
    "one_by_one": [gp.translate(e) for e in raw_events],
    "translate_all": gp.translate_all(raw_events),
}

every = [ev.KeyPressed(ev.Key.RETURN, ev.KeyMod.LSHIFT, False, 40),
         ev.KeyReleased(ev.Key.F5, 0, 62), ev.TextTyped("ok"), ev.MouseMoved(3.0, 4.0),
         ev.MouseButtonPressed(5.0, 6.0, 1), ev.MouseButtonReleased(7.0, 8.0, 5),
         ev.MouseWheel(0.0, 2.0), ev.Resized(500, 400), ev.Quit()]
round_trip = [gp.translate(e) for e in through_queue(*(gp.to_pygame_event(g) for g in every))]

result = {"api": translated, "scaled": scaled, "raw": raw, "every": every,
          "round_trip": round_trip, "sdl2_loaded": "sdl2" in sys.modules}
"""


@pytest.fixture(scope="module")
def child() -> dict:
    return run_python(_CHILD)


EXPECTED_FROM_API = {
    "KEYDOWN": ev.KeyPressed(ev.Key.A, ev.KeyMod.LSHIFT, False, 4),
    "KEYUP": ev.KeyReleased(ev.Key.DOWN, 0, 81),
    "TEXTINPUT": ev.TextTyped("h\u00e9"),
    "MOUSEMOTION": ev.MouseMoved(30, 40),
    "MOUSEBUTTONDOWN": ev.MouseButtonPressed(5, 6, 1),
    "MOUSEBUTTONUP": ev.MouseButtonReleased(7, 8, 3),
    "MOUSEWHEEL": ev.MouseWheel(0.0, -1.0),
    "VIDEORESIZE": ev.Resized(640, 480),
    "WINDOWSIZECHANGED": ev.Resized(800, 600),
    "QUIT": ev.Quit(),
}


@pytest.mark.parametrize("kind", sorted(EXPECTED_FROM_API))
def test_every_kind_posted_through_pygames_queue_translates(child: dict, kind: str) -> None:
    assert child["api"][kind] == EXPECTED_FROM_API[kind]


def test_mouse_positions_are_scaled_to_drawing_pixels(child: dict) -> None:
    assert child["scaled"] == ev.MouseMoved(20.0, 40.0)


def test_raw_sdl_input_as_pygame_converts_it(child: dict) -> None:
    raw = child["raw"]
    # pygame's own conversions, which the translation has to undo.
    assert raw["pygame_buttons"] == [1, 6, 4]  # X1 is pygame's 6; 4 is the wheel's echo
    assert raw["pygame_names"].count("VideoResize") == 1
    assert "WindowSizeChanged" in raw["pygame_names"]
    assert raw["translate_all"] == [
        ev.MouseButtonPressed(11, 12, 1),
        ev.MouseButtonPressed(13, 14, 4),  # SDL's X1 again, as guikit.backends.sdl numbers it
        # the wheel's echo as button 4 (and its release) is dropped
        ev.MouseWheel(0.0, -1.5),  # flipped, and the precise value kept
        ev.Resized(300, 200),  # VIDEORESIZE and WINDOWSIZECHANGED: one resize, once
        ev.KeyPressed(ev.Key.UP, ev.KeyMod.LCTRL, False, 82),
        ev.TextTyped("\u00fc!"),
    ]
    assert raw["one_by_one"].count(ev.Resized(300, 200)) == 2
    assert raw["one_by_one"].count(None) >= 3  # wheel echo down/up, WINDOWRESIZED


def test_to_pygame_event_round_trips_through_pygames_queue(child: dict) -> None:
    assert child["round_trip"] == child["every"]


def test_pygame_backend_never_loads_pysdl2(child: dict) -> None:
    assert child["sdl2_loaded"] is False
