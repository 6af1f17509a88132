"""Both halves of a key the GUI acts on are consumed, in the pygame and pysdl2 overlays.

ENABLE AFTER HELPER A's CONTAINER CHANGE (navigation and activation on the
press, and the release of a key whose press the container acted on consumed
too): rename this file to tests/backends/test_overlay_press_release.py. On a branch
without that change the KEYDOWN half returns False (the book's release-only
navigation), so these tests fail there by design.

Events are made by the libraries themselves: SDL_PushEvent into pysdl2's SDL,
pygame.event.post into pygame's (in a child process: the two SDLs never meet).
A key the GUI does not act on (J) must stay unconsumed, so an overlay that
swallowed every key would fail too.
"""

from __future__ import annotations

import ctypes

import pytest
import sdl2
from embedding_support import run_python

from guikit import Button, Container
from guikit import events as ev
from guikit.backends.sdl import GLOverlay, to_sdl_event

KEYS = ("Down", "Return", "Space")


def build_menu() -> tuple[Container, list[str]]:
    chosen: list[str] = []
    menu = Container()
    for row, name in enumerate(("Play", "Quit")):
        menu.pack(Button(name, position=(0, 50 * row), size=(120, 40),
                         on_click=lambda name=name: chosen.append(name)))
    return menu, chosen


def sdl_round_trip(overlay: GLOverlay, event: ev.Event) -> bool:
    made = to_sdl_event(event)
    assert sdl2.SDL_PushEvent(ctypes.byref(made)) == 1, sdl2.SDL_GetError()
    taken = []
    out = sdl2.SDL_Event()
    while sdl2.SDL_PollEvent(ctypes.byref(out)):
        if out.type in (sdl2.SDL_KEYDOWN, sdl2.SDL_KEYUP):
            taken.append(overlay.handle_event(out))
    assert len(taken) == 1
    return taken[0]


def test_pysdl2_overlay_consumes_press_and_release(gl_context):
    sdl2.SDL_FlushEvents(sdl2.SDL_FIRSTEVENT, sdl2.SDL_LASTEVENT)
    menu, chosen = build_menu()
    overlay = GLOverlay(menu, gamepads=False)
    try:
        for name in KEYS:
            key = ev.Key.from_name(name)
            assert sdl_round_trip(overlay, ev.KeyPressed(key)) is True, f"{name} KEYDOWN"
            assert sdl_round_trip(overlay, ev.KeyReleased(key)) is True, f"{name} KEYUP"
        assert sdl_round_trip(overlay, ev.KeyPressed(ev.Key.J)) is False
        assert sdl_round_trip(overlay, ev.KeyReleased(ev.Key.J)) is False
    finally:
        overlay.release()
    assert menu.selected is menu.children[1]  # Down moved once
    assert chosen == ["Quit", "Quit"]  # Return and Space: one activation per tap


_CHILD = r"""
import pygame
from guikit import Button, Container
from guikit.backends.pygame import SurfaceOverlay

pygame.display.init()
pygame.display.set_mode((200, 150))
pygame.event.get()
chosen = []
menu = Container()
for row, name in enumerate(("Play", "Quit")):
    menu.pack(Button(name, position=(0, 50 * row), size=(120, 40),
                     on_click=lambda name=name: chosen.append(name)))
overlay = SurfaceOverlay(menu, gamepads=False)

def taken(kind, key):
    pygame.event.post(pygame.event.Event(kind, key=key, mod=0, scancode=0, unicode=""))
    return [overlay.handle_event(e) for e in pygame.event.get() if e.type == kind]

keys = {"Down": pygame.K_DOWN, "Return": pygame.K_RETURN, "Space": pygame.K_SPACE,
        "J": pygame.K_j}
result = {name: (taken(pygame.KEYDOWN, key), taken(pygame.KEYUP, key))
          for name, key in keys.items()}
result["selected"] = menu.children.index(menu.selected)
result["chosen"] = chosen
"""


@pytest.fixture(scope="module")
def pygame_child() -> dict:
    return run_python(_CHILD)


@pytest.mark.parametrize("name", KEYS)
def test_pygame_overlay_consumes_press_and_release(pygame_child, name):
    assert pygame_child[name] == ([True], [True])


def test_pygame_overlay_leaves_keys_it_does_not_use(pygame_child):
    assert pygame_child["J"] == ([False], [False])
    assert pygame_child["selected"] == 1
    assert pygame_child["chosen"] == ["Quit", "Quit"]


# -- a virtual game controller driving a menu through an Application (also needs A's work:
#    containers navigate with UIActions, so the D-pad and A reach them) ----------------------


def test_a_virtual_controller_navigates_and_activates_a_menu(gl_context):
    from guikit import Application, State
    from guikit.testing import VirtualController

    chosen: list[str] = []

    class MenuState(State):
        def __init__(self, stack, context) -> None:
            super().__init__(stack, context)
            self.menu = Container()
            for row, name in enumerate(("New", "Load", "Options", "Credits", "Quit")):
                self.menu.pack(Button(name, position=(0, 44 * row), size=(120, 40),
                                      on_click=lambda name=name: chosen.append(name)))
            context.menu = self.menu

        def handle_event(self, event) -> bool:
            self.menu.handle_event(event)
            return False

        def draw(self, renderer) -> None:
            self.menu.draw(renderer)

    app = Application("pad menu", (200, 240), headless=True, vsync=False,
                      fixed_step_per_frame=True)
    try:
        sdl2.SDL_FlushEvents(sdl2.SDL_FIRSTEVENT, sdl2.SDL_LASTEVENT)
        app.stack.register("menu", MenuState)
        app.stack.push("menu")
        app.stack.apply_pending_changes()
        menu = app.context.menu
        with VirtualController("pysdl2") as pad:
            app.run(frames=1)
            pad.press("dpad_down")
            app.run(frames=1)
            pad.release("dpad_down")
            app.run(frames=1)
            assert menu.selected is menu.children[1]
            pad.press("a")
            app.run(frames=1)
            pad.release("a")
            app.run(frames=1)
            assert chosen == ["Load"]
            pad.move("left_y", 1.0)  # the stick held down: a press, then repeats
            app.run(frames=21 + 5)  # 0.35 s to the first repeat, 0.08 s to the second
            pad.move("left_y", 0.0)
            app.run(frames=1)
            assert menu.selected is menu.children[4]
        # The app takes the unplug event, so it does not wait in SDL's queue for a later test.
        app.run(frames=1)
    finally:
        app.close()
        gl_context.make_current()
