"""A Dialog is a modal Window: clicks outside do nothing, the focus stays inside, its
heading drags it and Escape cancels it, all through SDL's own event queue."""

from __future__ import annotations

import pytest

from guikit import Button, Dialog, Root, VBox, Window
from guikit.input.events import MouseButtonPressed, MouseButtonReleased, MouseMoved
from guikit.testing import Driver

SCREEN = (800, 600)


@pytest.fixture
def opened():
    clicks: list[str] = []
    answers: list[str] = []
    top = VBox(anchor="top_left", spacing=8)
    for name in ("Play", "Quit"):
        top.pack(Button(name, on_click=lambda name=name: clicks.append(name)))
    root = Root(top, window_size=SCREEN)
    dialog = Dialog("Quit the game?", "Progress will be lost.", ("Quit", "Stay"),
                    on_choice=answers.append).open(over=root)
    root.layout()
    dialog.layout()
    with Driver(root, through_sdl=True) as drive:
        assert drive.sdl_library == "pysdl2"
        yield root, dialog, drive, clicks, answers


def test_a_dialog_is_a_modal_window_with_dialog_defaults():
    dialog = Dialog("T", "x")
    assert isinstance(dialog, Window)
    assert dialog.closable and dialog.movable and not dialog.resizable
    assert not Dialog("T", "x", closable=False).closable
    root = Root(VBox(), window_size=SCREEN)
    with pytest.raises(ValueError, match="always modal"):
        dialog.open(over=root.content, modal=False)
    dialog.open(over=root.content)
    assert dialog.is_open and root.popups.has_modal and not root.has_windows


def test_clicks_outside_do_nothing_and_the_focus_stays_inside(opened):
    root, dialog, drive, clicks, answers = opened
    play = root.content.children[0]
    x, y = play.absolute_position
    drive.click(x + 4, y + 4)
    for key in ("Tab", "Tab", "Down", "Right", "Tab"):
        drive.tap(key)
        assert dialog.focused in dialog.buttons, key
    assert clicks == [] and answers == [] and dialog.is_open
    assert root.focused is play


def test_the_heading_drags_it_through_sdl_mouse_events(opened):
    _root, dialog, drive, _clicks, answers = opened
    x, y, width, height = dialog.rect
    assert abs(x + width / 2 - SCREEN[0] / 2) <= 1  # centred before the drag
    bar = dialog.title_bar_rect()
    assert bar[3] > 30 and bar[1] + bar[3] < dialog.buttons[0].absolute_position[1]
    start = (bar[0] + 40, bar[1] + bar[3] / 2)
    drive.send(MouseMoved(*start), MouseButtonPressed(*start, 1))
    assert dialog.gesture == "move"
    for step in (1, 2, 3):
        drive.send(MouseMoved(start[0] - 30 * step, start[1] + 20 * step))
    drive.send(MouseButtonReleased(start[0] - 90, start[1] + 60, 1))
    dialog.layout()
    assert dialog.rect == (round(x) - 90, round(y) + 60, width, height)
    assert dialog.gesture is None and answers == [] and dialog.is_open
    # It stays where it was put (on screen) when the window is resized.
    drive.resize(640, 360)
    dialog.layout()
    left, top, _w, _h = dialog.rect
    assert left == round(x) - 90 and 0 <= top <= 360 - height
    # Its buttons still answer where they are now.
    stay = dialog.buttons[1]
    bx, by = stay.absolute_position
    drive.click(bx + 5, by + 5)
    assert answers == ["Stay"] and not dialog.is_open


def test_a_press_on_the_text_or_the_buttons_does_not_drag(opened):
    _root, dialog, drive, _clicks, _answers = opened
    before = dialog.rect
    bx, by = dialog.buttons[0].absolute_position
    drive.send(MouseMoved(bx + 5, by + 5), MouseButtonPressed(bx + 5, by + 5, 1))
    assert dialog.gesture is None
    drive.send(MouseMoved(bx + 60, by + 40), MouseButtonReleased(bx + 60, by + 40, 1))
    assert dialog.rect == before


def test_escape_cancels_and_an_unclosable_dialog_keeps_it(opened):
    root, dialog, drive, _clicks, answers = opened
    drive.tap("Escape")
    assert answers == ["Stay"] and not dialog.is_open and not root.popups.has_modal
    kept = Dialog("Save?", "", ("Save", "Discard"), closable=False,
                  on_choice=answers.append).open(over=root)
    drive.tap("Escape")
    assert kept.is_open and answers == ["Stay"]
    drive.tap("Return")
    assert answers == ["Stay", "Save"] and not kept.is_open


def test_the_dragged_dialog_is_drawn_where_it_went():
    from guikit.gui.dialog import DialogStyle
    from guikit.render.software import SoftwareRenderer

    root = Root(VBox(anchor="center"), window_size=(400, 300))
    dialog = Dialog("Move me", "", ("OK",)).open(over=root)
    root.layout()
    x, y, _width, height = dialog.rect
    bar = dialog.title_bar_rect()
    for event in (MouseMoved(x + 10, y + bar[3] / 2), MouseButtonPressed(x + 10, y + bar[3] / 2),
                  MouseMoved(x + 10 - 200, y + bar[3] / 2 + 200),
                  MouseButtonReleased(x + 10 - 200, y + bar[3] / 2 + 200)):
        root.handle_event(event)
    left, top, _w, _h = dialog.rect
    assert (left, top) == (0, 300 - height)  # stopped at the screen's edges
    renderer = SoftwareRenderer()
    renderer.begin_frame(400, 300)
    root.draw(renderer)
    renderer.end_frame()
    pixels = renderer.read_pixels()[..., :3].astype(float)
    fill = [channel * 255 for channel in
            root.layout_theme.style(DialogStyle).fill[:3]]
    assert abs(pixels[int(top + height / 2), 8] - fill).max() <= 2  # its left padding
    assert abs(pixels[8, 396] - fill).max() > 5  # the old place is only the veil now
