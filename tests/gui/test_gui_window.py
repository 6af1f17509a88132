"""Window and WindowLayer: moved, resized, stacked, cycled and closed through real SDL events.

Every pointer and key event here goes through SDL's own queue (SDL_PushEvent) and
guikit's SDL translation (`Driver(..., through_sdl=True)`).
"""

from __future__ import annotations

import numpy as np
import pytest

from guikit import Button, Label, Root, VBox, Window
from guikit.input.events import (
    ControllerButton,
    ControllerButtonPressed,
    ControllerButtonReleased,
    Key,
    KeyMod,
    MouseButtonPressed,
    MouseButtonReleased,
    MouseMoved,
)
from guikit.render.software import SoftwareRenderer
from guikit.testing import Driver

SCREEN = (640, 480)


def make_tree():
    top = VBox(anchor="center")
    under = top.pack(Button("Under"))
    return Root(top, window_size=SCREEN), under


def make_window(title="Stats", **options):
    body = VBox(spacing=6)
    body.pack(Label("Orbs: 12"))
    ok = body.pack(Button("OK"))
    window = Window(title, body, **options)
    window.ok = ok
    return window


@pytest.fixture
def tree():
    root, under = make_tree()
    with Driver(root, through_sdl=True) as drive:
        assert drive.sdl_library == "pysdl2"
        yield root, under, drive


def press_at(drive, x, y):
    drive.send(MouseMoved(x, y), MouseButtonPressed(x, y, 1))


def release_at(drive, x, y):
    drive.send(MouseMoved(x, y), MouseButtonReleased(x, y, 1))


def drag(drive, start, end, steps=3):
    press_at(drive, *start)
    for i in range(1, steps + 1):
        t = i / steps
        drive.send(MouseMoved(start[0] + (end[0] - start[0]) * t,
                              start[1] + (end[1] - start[1]) * t))
    release_at(drive, *end)


def test_title_bar_drag_moves_and_stops_at_the_screen_edge(tree):
    root, _under, drive = tree
    window = make_window(position=(100, 100)).open(over=root)
    x, y, width, height = window.rect
    assert (x, y) == (100, 100)
    drag(drive, (x + 20, y + 10), (x + 70, y + 40))
    assert window.rect == (150, 130, width, height)
    drag(drive, (170, 140), (-500, -500))
    assert window.rect[:2] == (0, 0)
    drag(drive, (20, 10), (5000, 5000))
    assert window.rect[:2] == (SCREEN[0] - width, SCREEN[1] - height)


def test_edges_and_corner_resize_within_min_size_and_screen(tree):
    root, _under, drive = tree
    window = make_window(position=(100, 100), size=(200, 150), min_size=(140, 90)).open(over=root)
    drag(drive, (299, 249), (339, 279))            # the bottom-right corner
    assert window.rect == (100, 100, 240, 180)
    assert window.content.size == (240 - 28, 180 - window.content_insets(root.layout_theme)[1] - 12)
    drag(drive, (101, 200), (400, 200))            # the left edge, far past min_size
    assert window.rect == (200, 100, 140, 180)    # stops at min_size; the right edge stays
    drag(drive, (250, 279), (250, 5000))           # the bottom edge, past the screen
    assert window.rect == (200, 100, 140, SCREEN[1] - 100)


def test_click_brings_a_window_to_front_and_gives_it_the_keyboard(tree):
    root, _under, drive = tree
    back = make_window("Back", position=(50, 50), size=(200, 150)).open(over=root)
    front = make_window("Front", position=(150, 100), size=(200, 150)).open(over=root)
    assert root.windows.windows == [back, front] and root.windows.keyboard is front
    drive.click(60, 120)                           # on Back only
    assert root.windows.windows == [front, back]
    assert root.windows.keyboard is back and back.has_keyboard and not front.has_keyboard
    drive.click(200, 150)                          # where both overlap: Back is in front
    assert root.windows.front is back
    drive.click(600, 460)                          # outside every window: keys to the tree
    assert root.windows.keyboard is None


def test_pointer_over_a_window_never_reaches_the_tree(tree):
    root, under, drive = tree
    root.layout()
    under_x, under_y = under.absolute_position[0] + 5, under.absolute_position[1] + 5
    window = make_window(position=(under_x - 20, under_y - 20), size=(200, 150)).open(over=root)
    clicks = []
    under.on_click = lambda: clicks.append(1)
    drive.click(under_x, under_y)
    assert clicks == [] and root.hovered is None
    window.close()
    drive.click(under_x, under_y)
    assert clicks == [1]


def test_close_button_and_escape_close_and_call_on_close(tree):
    root, _under, drive = tree
    closed = []
    window = make_window(position=(100, 100), size=(200, 150),
                         on_close=lambda: closed.append("button")).open(over=root)
    button = window._close_button
    root.windows.draw(_renderer())
    bx, by = button.position
    drive.click(window.rect[0] + bx + 4, window.rect[1] + by + 4)
    assert closed == ["button"] and not window.is_open and not root.has_windows
    other = make_window(on_close=lambda: closed.append("escape")).open(over=root)
    drive.tap("Escape")
    assert closed == ["button", "escape"] and not other.is_open


def test_escape_without_a_window_keyboard_goes_to_the_tree(tree):
    root, _under, drive = tree
    window = make_window(position=(10, 10)).open(over=root)
    drive.click(600, 460)
    drive.tap("Escape")
    assert window.is_open


def test_keys_go_to_the_window_with_the_keyboard(tree):
    root, under, drive = tree
    clicks = []
    under.on_click = lambda: clicks.append("under")
    window = make_window().open(over=root)
    window.ok.on_click = lambda: clicks.append("ok")
    drive.tap("Return")
    assert clicks == ["ok"]


def test_ctrl_tab_and_back_cycle_windows_and_the_tree(tree):
    root, _under, drive = tree
    first = make_window("One", position=(0, 0)).open(over=root)
    second = make_window("Two", position=(300, 200)).open(over=root)
    assert root.windows.keyboard is second
    drive.tap(Key.TAB, KeyMod.LCTRL)
    assert root.windows.keyboard is None          # after the last window: the tree
    drive.tap(Key.TAB, KeyMod.LCTRL)
    assert root.windows.keyboard is first and root.windows.front is first
    drive.tap(Key.TAB, KeyMod.LCTRL | KeyMod.LSHIFT)
    assert root.windows.keyboard is None
    root.handle_event(ControllerButtonPressed(ControllerButton.BACK))
    root.handle_event(ControllerButtonReleased(ControllerButton.BACK))
    assert root.windows.keyboard is first


def test_screen_resize_keeps_windows_on_screen_and_clamps_size(tree):
    root, _under, drive = tree
    window = make_window(position=(400, 300), size=(220, 160), min_size=(150, 100)).open(over=root)
    drive.resize(500, 380)
    assert window.rect == (280, 220, 220, 160)
    drive.resize(180, 120)
    assert window.rect == (0, 0, 180, 120)
    drive.resize(100, 80)                          # smaller than min_size: min_size wins
    assert window.rect == (0, 0, 150, 100)


def test_a_window_opens_centred_and_draws_above_the_tree():
    root, _under = make_tree()
    window = make_window(size=(200, 100)).open(over=root)
    assert window.rect == (220, 190, 200, 100)
    renderer = _renderer()
    renderer.begin_frame(*SCREEN)
    root.draw(renderer)
    renderer.end_frame()
    pixels = renderer.read_pixels()
    style = window.style(root.layout_theme)
    inside = pixels[240, 320, :3] / 255.0
    assert np.allclose(inside, style.fill.rgba[:3] if hasattr(style.fill, "rgba")
                       else tuple(style.fill)[:3], atol=0.02)


def test_modal_window_takes_all_input_like_a_dialog(tree):
    root, under, drive = tree
    clicks = []
    under.on_click = lambda: clicks.append("under")
    window = make_window().open(over=root, modal=True)
    assert root.popups.has_modal and not root.has_windows
    root.layout()
    drive.click(*[v + 3 for v in under.absolute_position])
    assert clicks == []
    drive.tap("Escape")
    assert not window.is_open and not root.popups.has_modal


def test_bad_window_arguments():
    with pytest.raises(TypeError, match="content must be a Component"):
        Window("x", "not a widget")
    window = make_window()
    with pytest.raises(TypeError, match="one content component"):
        window.pack(Label("more"))


def _renderer():
    return SoftwareRenderer()
