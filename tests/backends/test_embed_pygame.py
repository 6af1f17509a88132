"""guikit inside a pygame-ce game: the Surface overlay, the OPENGL overlay, and no pysdl2.

Every check runs in a child process (pygame and pysdl2 each bring an SDL2 and
must never share one). The Surface child uses SDL's dummy video driver; the
OPENGL child uses the offscreen driver, which gives pygame a real EGL context.
"""

from __future__ import annotations

import numpy as np
import pytest
from embedding_support import HOSTILE_STATES, MULTISAMPLED_HOSTILE_STATES, run_python

_MENU = r"""
import sys
sys.path.insert(0, "tests")
import numpy as np
import pygame
from guikit import Button, Container, Label
from guikit.backends.pygame import GLOverlay, SurfaceOverlay

W, H = 400, 300
chosen = []

def build_menu():
    menu = Container(position=(100, 40))
    menu.pack(Label("Paused", size=28))
    for row, name in enumerate(("Resume", "Options", "Quit")):
        menu.pack(Button(name, position=(0, 50 + 56 * row),
                         on_click=lambda name=name: chosen.append(name)))
    return menu

def surface_pixels(surface):
    data = pygame.image.tobytes(surface, "RGBA")
    return np.frombuffer(data, np.uint8).reshape(surface.get_height(), surface.get_width(), 4)

def post_and_handle(overlay, *events):
    for event in events:
        pygame.event.post(event)
    return [overlay.handle_event(event) for event in pygame.event.get()]
"""

_SURFACE_CHILD = _MENU + r"""
pygame.display.init()
screen = pygame.display.set_mode((W, H))
pygame.event.get()  # the window's own start-up events
menu = build_menu()
overlay = SurfaceOverlay(menu)

def game_frame():
    screen.fill((20, 90, 40))
    pygame.draw.circle(screen, (250, 250, 250), (30, 30), 12)

game_frame()
frame = surface_pixels(screen).copy()
overlay.draw(screen)
first = surface_pixels(screen).copy()

# The same drawing through the software renderer straight into the game's pixels.
from guikit.render.software import SoftwareRenderer
reference_menu = build_menu()
renderer = SoftwareRenderer()
renderer.begin_frame(W, H, target=frame)
reference_menu.draw(renderer)
renderer.end_frame()

# Keyboard: Down (moves on the press) then Return (activates on its release).
E = pygame.event.Event
taken_keys = post_and_handle(overlay, E(pygame.KEYDOWN, key=pygame.K_DOWN, mod=0),
                             E(pygame.KEYUP, key=pygame.K_DOWN, mod=0),
                             E(pygame.KEYDOWN, key=pygame.K_RETURN, mod=0),
                             E(pygame.KEYUP, key=pygame.K_RETURN, mod=0))
# Mouse: click Quit.
quit_centre = (100 + 100, 40 + 50 + 56 * 2 + 22)
taken_mouse = post_and_handle(overlay, E(pygame.MOUSEMOTION, pos=quit_centre),
                              E(pygame.MOUSEBUTTONDOWN, pos=quit_centre, button=1),
                              E(pygame.MOUSEBUTTONUP, pos=quit_centre, button=1))
taken_quit = post_and_handle(overlay, E(pygame.QUIT))
versions = [overlay.renderer.version]
for _ in range(3):
    game_frame()
    overlay.draw(screen)
    versions.append(overlay.renderer.version)
result = {"first": first, "reference": frame, "chosen": chosen, "taken_keys": taken_keys,
          "taken_mouse": taken_mouse, "taken_quit": taken_quit, "versions": versions,
          "after": surface_pixels(screen).copy(), "sdl2": "sdl2" in sys.modules}
"""

_DIRTY_CHILD = _MENU + r"""
pygame.display.init()
screen = pygame.display.set_mode((W, H))
pygame.event.get()


class Backdrop:
    # A screen with a backdrop of its own: opaque wherever the GUI draws.
    def __init__(self):
        self.menu = build_menu()
    def handle_event(self, event):
        return self.menu.handle_event(event)
    def draw(self, renderer):
        renderer.fill_rect((0, 0, W, H), (0.1, 0.12, 0.2, 1.0))
        self.menu.draw(renderer)


def fresh(root_maker, surface_maker):
    surface = surface_maker()
    surface.fill((20, 90, 40))
    SurfaceOverlay(root_maker(), gamepads=False).draw(surface)
    return surface_pixels(surface).copy()


def tap_down(overlay):
    E = pygame.event.Event
    post_and_handle(overlay, E(pygame.KEYDOWN, key=pygame.K_DOWN, mod=0),
                    E(pygame.KEYUP, key=pygame.K_DOWN, mod=0))


# A game that fills the screen every frame: each draw blends the GUI's cover.
overlay = SurfaceOverlay(build_menu(), gamepads=False)
screen.fill((20, 90, 40))
cover = [tuple(r) for r in overlay.draw(screen)]
screen.fill((20, 90, 40))
again = [tuple(r) for r in overlay.draw(screen)]

# A game that keeps its screen (cleared=False) under an opaque GUI: nothing, then the damage.
root = Backdrop()
kept = SurfaceOverlay(root, gamepads=False)
screen.fill((20, 90, 40))
kept.draw(screen, cleared=False)
still = kept.draw(screen, cleared=False)
tap_down(kept)
moved = [tuple(r) for r in kept.draw(screen, cleared=False)]
moved_pixels = surface_pixels(screen).copy()
reference = Backdrop()
reference.menu.select_next()
moved_reference = fresh(lambda: reference, lambda: pygame.Surface((W, H)))

# Surfaces of other layouts: the canvas follows their byte order and looks the same.
layouts = {}
for name, make in (
        ("display", lambda: screen),
        ("srcalpha", lambda: pygame.Surface((W, H), pygame.SRCALPHA)),
        ("rgba", lambda: pygame.Surface((W, H), pygame.SRCALPHA, 32,
                                        masks=(0xFF, 0xFF00, 0xFF0000, 0xFF000000))),
        ("24bit", lambda: pygame.Surface((W, H), 0, 24))):
    layouts[name] = fresh(build_menu, make)[..., :3]

# A minimised window: a surface with no area is skipped.
empty = overlay.draw(pygame.Surface((640, 0)))
result = {"cover": cover, "again": again, "still": still, "moved": moved,
          "moved_pixels": moved_pixels, "moved_reference": moved_reference,
          "layouts": layouts, "empty": empty,
          "order": overlay.renderer.channel_order}
"""

_OPENGL_CHILD = _MENU + r"""
from embedding_support import gl_state, read_bound_framebuffer, set_distinctive_gl_state
from OpenGL import GL

pygame.display.init()
pygame.display.gl_set_attribute(pygame.GL_CONTEXT_MAJOR_VERSION, 3)
pygame.display.gl_set_attribute(pygame.GL_CONTEXT_MINOR_VERSION, 3)
pygame.display.gl_set_attribute(pygame.GL_CONTEXT_PROFILE_MASK, pygame.GL_CONTEXT_PROFILE_CORE)
pygame.display.set_mode((W, H), pygame.OPENGL | pygame.DOUBLEBUF)
set_distinctive_gl_state(W, H)  # the game's state, and its own framebuffer bound
before = gl_state()
menu = build_menu()
overlay = GLOverlay(menu)
changes = []
for frame in range(3):
    overlay.draw((W, H))
    after = gl_state()
    changes.append({k: (v, after[k]) for k, v in before.items() if v != after[k]})
game_framebuffer = read_bound_framebuffer(W, H).copy()

# Into the window itself, at the display surface's size, over a cleared frame.
GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, 0)
GL.glDisable(GL.GL_SCISSOR_TEST)
GL.glColorMask(True, True, True, True)
GL.glClearColor(20 / 255, 90 / 255, 40 / 255, 1.0)
GL.glClear(GL.GL_COLOR_BUFFER_BIT)
overlay.draw()
GL.glReadBuffer(GL.GL_BACK)
window = read_bound_framebuffer(W, H).copy()
surface = pygame.Surface((W, H))
surface.fill((20, 90, 40))
SurfaceOverlay(build_menu()).draw(surface)
# A minimised window: a framebuffer with no area is skipped, the state untouched.
before_empty = gl_state()
overlay.draw((640, 0))
empty_changes = {k: (v, gl_state()[k]) for k, v in before_empty.items() if v != gl_state()[k]}
overlay.release()
from embedding_support import draw_menu_under_each_hostile_state
hostile = draw_menu_under_each_hostile_state(GLOverlay, W, H)
hostile_samples = draw_menu_under_each_hostile_state(GLOverlay, W, H, samples=4)
result = {"changes": changes, "game_framebuffer": game_framebuffer, "window": window,
          "surface": surface_pixels(surface).copy(), "sdl2": "sdl2" in sys.modules,
          "empty_changes": empty_changes, "hostile": hostile,
          "hostile_samples": hostile_samples}
"""


def amber(pixels: np.ndarray) -> np.ndarray:
    r, g, b = (pixels[..., i].astype(int) for i in range(3))
    return (r > 210) & (g > 130) & (g < 200) & (b < 90)


@pytest.fixture(scope="module")
def surface_child() -> dict:
    return run_python(_SURFACE_CHILD, video_driver="dummy")


@pytest.fixture(scope="module")
def dirty_child() -> dict:
    return run_python(_DIRTY_CHILD, video_driver="dummy")


@pytest.fixture(scope="module")
def opengl_child() -> dict:
    return run_python(_OPENGL_CHILD, video_driver="offscreen")


def test_surface_overlay_draws_the_menu_over_the_game(surface_child: dict) -> None:
    first = surface_child["first"]
    assert tuple(first[5, 390]) == (20, 90, 40, 255)  # the game's background, untouched
    assert tuple(first[30, 30, :3]) == (250, 250, 250)  # the game's ball, untouched
    assert amber(first[100:120, 110:130]).all()  # Resume, selected
    # Exactly what the software renderer draws straight into the game's pixels.
    difference = np.abs(first.astype(int) - surface_child["reference"].astype(int))
    assert difference.max() <= 1


def test_surface_overlay_takes_keyboard_and_mouse(surface_child: dict) -> None:
    assert surface_child["chosen"] == ["Options", "Quit"]
    # The GUI acted on both keys, so the game sees neither half of either (issue 10).
    assert surface_child["taken_keys"] == [True, True, True, True]
    assert surface_child["taken_mouse"] == [True, True, True]
    assert surface_child["taken_quit"] == [False]  # the game's quit handling still runs
    after = surface_child["after"]
    assert amber(after[212:232, 110:130]).all()  # Quit, selected after the click


def test_surface_overlay_redraws_only_on_change(surface_child: dict) -> None:
    versions = surface_child["versions"]
    assert versions[1] == versions[0] + 1  # the selection moved since the last draw
    assert versions[1] == versions[2] == versions[3]  # then nothing changed


def test_surface_overlay_returns_the_rectangles_it_drew(dirty_child: dict) -> None:
    cover = dirty_child["cover"]
    assert cover and cover == dirty_child["again"]
    area = sum(w * h for _, _, w, h in cover)
    assert 0 < area < 0.5 * 400 * 300  # the menu's rectangles, not the window
    # Around the menu at (100, 40), its selected button's glow included.
    assert all(x >= 88 and y >= 30 and x + w <= 320 and y + h <= 280 for x, y, w, h in cover)


def test_a_kept_surface_gets_only_the_damage_of_an_opaque_gui(dirty_child: dict) -> None:
    assert dirty_child["still"] == []  # unchanged: nothing drawn at all
    moved = dirty_child["moved"]
    assert 1 <= len(moved) <= 2 and sum(w * h for *_, w, h in moved) < 0.25 * 400 * 300
    # What the kept screen shows is what a fresh overlay draws over a filled screen.
    difference = np.abs(dirty_child["moved_pixels"][..., :3].astype(int)
                        - dirty_child["moved_reference"][..., :3].astype(int))
    assert difference.max() == 0


def test_the_canvas_follows_the_surfaces_byte_order(dirty_child: dict) -> None:
    layouts = dirty_child["layouts"]
    display = layouts["display"]
    assert amber(display[100:120, 110:130]).all()
    for name in ("srcalpha", "rgba", "24bit"):
        difference = np.abs(layouts[name].astype(int) - display.astype(int))
        assert difference.max() <= 1, name


def test_a_surface_without_area_is_skipped(dirty_child: dict) -> None:
    assert dirty_child["empty"] == []


def test_gl_overlay_in_a_pygame_opengl_window_keeps_the_games_gl_state(opengl_child) -> None:
    assert opengl_child["changes"] == [{}, {}, {}]
    drawn = opengl_child["game_framebuffer"]
    assert amber(drawn[100:120, 110:130]).all()


def test_gl_overlay_and_surface_overlay_look_the_same(opengl_child: dict) -> None:
    window, surface = opengl_child["window"], opengl_child["surface"]
    assert amber(window[100:120, 110:130]).all()
    difference = np.abs(window[..., :3].astype(int) - surface[..., :3].astype(int))
    assert difference.max() <= 3


def test_gl_overlay_skips_a_framebuffer_without_area(opengl_child: dict) -> None:
    assert opengl_child["empty_changes"] == {}


@pytest.mark.parametrize("state", HOSTILE_STATES + MULTISAMPLED_HOSTILE_STATES)
def test_gl_overlay_draws_the_same_under_host_state_that_would_change_it(
        opengl_child: dict, state: str) -> None:
    hostile = opengl_child["hostile_samples" if state in MULTISAMPLED_HOSTILE_STATES
                           else "hostile"]
    assert f"{state}.error" not in hostile, hostile.get(f"{state}.error")
    assert hostile[f"{state}.after"] == hostile[f"{state}.before"]
    difference = np.abs(hostile[f"{state}.pixels"].astype(int)
                        - hostile["reference"].astype(int))
    assert difference.max() == 0, f"{int((difference.max(axis=2) > 0).sum())} pixels differ"


def test_pygame_backed_menus_never_load_pysdl2(surface_child, opengl_child) -> None:
    assert surface_child["sdl2"] is False
    assert opengl_child["sdl2"] is False
