"""Drag and drop by the mouse (real SDL events), the keyboard and a virtual controller."""

from __future__ import annotations

import pytest

from guikit import Button, HBox, Root, VBox
from guikit.gui.component import Component
from guikit.gui.drag import THRESHOLD, drop_hint, is_dragged
from guikit.input.events import (
    ControllerButton,
    ControllerButtonPressed,
    ControllerButtonReleased,
    Key,
    KeyPressed,
    KeyReleased,
    MouseButtonPressed,
    MouseButtonReleased,
    MouseMoved,
)
from guikit.render.software import SoftwareRenderer
from guikit.testing import Driver, VirtualController


class Item(Button):
    """A button that can be dragged: it carries its text."""

    def __init__(self, text: str) -> None:
        super().__init__(text, size=(80, 40))
        self.finished: list[tuple[str, bool]] = []

    def drag_data(self, position):
        return self.text

    def drag_finished(self, data, dropped) -> None:
        self.finished.append((data, dropped))


class Slot(Component):
    """A drop target taking the names in `takes`."""

    def __init__(self, takes=("sword", "shield")) -> None:
        super().__init__(size=(90, 50))
        self.takes = set(takes)
        self.held: list[str] = []
        self.refused: list[str] = []
        self.hints: list[str | None] = []

    @property
    def is_selectable(self) -> bool:
        return False

    def can_drop(self, data, position) -> bool:
        return data in self.takes

    def drop(self, data, position) -> None:
        self.held.append(data)

    def drop_refused(self, data) -> None:
        self.refused.append(data)

    def draw(self, renderer) -> None:
        self.hints.append(drop_hint(self))
        renderer.fill_rect((*self.position, *self.size), (0.2, 0.2, 0.2, 1.0))


def inventory():
    top = VBox(anchor="top_left", spacing=20, padding=10)
    items = top.pack(HBox(spacing=10))
    sword, potion = items.pack(Item("sword")), items.pack(Item("potion"))
    slots = top.pack(HBox(spacing=10))
    left, right = slots.pack(Slot()), slots.pack(Slot(takes=("potion",)))
    root = Root(top, window_size=(640, 480))
    root.layout()
    return root, sword, potion, left, right


def centre(widget):
    x, y = widget.absolute_position
    return x + widget.size[0] / 2, y + widget.size[1] / 2


def drag(drive, start, end, steps=4, release=True):
    drive.send(MouseMoved(*start), MouseButtonPressed(*start, 1))
    for i in range(1, steps + 1):
        t = i / steps
        drive.send(MouseMoved(start[0] + (end[0] - start[0]) * t,
                              start[1] + (end[1] - start[1]) * t))
    if release:
        drive.send(MouseButtonReleased(*end, 1))


@pytest.fixture
def sdl_drive():
    root, *parts = inventory()
    with Driver(root, through_sdl=True) as drive:
        assert drive.sdl_library == "pysdl2"
        yield (root, *parts, drive)


def test_mouse_drag_drops_on_an_accepting_target_without_clicking(sdl_drive):
    root, sword, _potion, left, _right, drive = sdl_drive
    clicks = []
    sword.on_click = lambda: clicks.append(1)
    drag(drive, centre(sword), centre(left), release=False)
    assert root.dragging and is_dragged(sword) and drop_hint(left) == "accept"
    assert root.drag.pointer == centre(left)
    drive.send(MouseButtonReleased(*centre(left), 1))
    assert left.held == ["sword"] and sword.finished == [("sword", True)]
    assert clicks == [] and not sword.armed and not root.dragging


def test_a_short_press_stays_a_click(sdl_drive):
    root, sword, _potion, _left, _right, drive = sdl_drive
    clicks = []
    sword.on_click = lambda: clicks.append(1)
    x, y = centre(sword)
    drive.send(MouseMoved(x, y), MouseButtonPressed(x, y, 1), MouseMoved(x + THRESHOLD - 2, y),
               MouseButtonReleased(x + THRESHOLD - 2, y, 1))
    assert clicks == [1] and not root.dragging


def test_refusing_target_shows_refuse_and_a_release_there_refuses(sdl_drive):
    root, sword, _potion, _left, right, drive = sdl_drive
    drag(drive, centre(sword), centre(right), release=False)
    assert drop_hint(right) == "refuse"
    renderer = SoftwareRenderer()
    renderer.begin_frame(640, 480)
    root.draw(renderer)
    renderer.end_frame()
    assert right.hints[-1] == "refuse"
    drive.send(MouseButtonReleased(*centre(right), 1))
    assert right.held == [] and right.refused == ["sword"]
    assert sword.finished == [("sword", False)] and not root.dragging


def test_release_over_nothing_and_escape_cancel(sdl_drive):
    root, sword, _potion, left, _right, drive = sdl_drive
    drag(drive, centre(sword), (600, 400))
    assert sword.finished == [("sword", False)] and not root.dragging
    drag(drive, centre(sword), centre(left), release=False)
    drive.tap("Escape")
    assert not root.dragging and sword.finished[-1] == ("sword", False)
    drive.send(MouseButtonReleased(*centre(left), 1))
    assert left.held == []


def test_a_target_removed_mid_drag_cancels(sdl_drive):
    root, sword, _potion, left, _right, drive = sdl_drive
    drag(drive, centre(sword), centre(left), release=False)
    where = centre(left)
    left.parent.remove(left)
    drive.send(MouseButtonReleased(*where, 1))
    assert left.held == [] and sword.finished == [("sword", False)] and not root.dragging


def test_the_preview_is_drawn_under_the_pointer():
    root, sword, _potion, _left, _right = inventory()
    with Driver(root) as drive:
        drag(drive, centre(sword), (400, 300), release=False)
        renderer = SoftwareRenderer()
        renderer.begin_frame(640, 480)
        root.draw(renderer)
        renderer.end_frame()
        pixels = renderer.read_pixels()
    preview = root.drag.preview
    assert preview is not None
    x, y = preview.position
    width, height = preview.preferred_size
    assert abs(x + width / 2 - 400) <= 1 and abs(y + height / 2 - 300) <= 1
    box = pixels[int(y):int(y + height), int(x):int(x + width), :3]
    assert (box.max(axis=2) > 100).sum() > 20, "the label drawn at the pointer"
    assert pixels[460, 620, :3].max() < 40, "nothing far from it"


def test_keyboard_pick_up_move_refuse_drop_and_cancel():
    root, sword, potion, left, right = inventory()
    sword.grab_focus()
    with Driver(root) as drive:
        drive.tap(Key.RETURN)
        assert root.dragging and not root.drag.by_pointer and root.drag.target is None
        drive.tap(Key.DOWN)
        assert root.drag.target is left and drop_hint(left) == "accept"
        drive.tap(Key.RIGHT)
        assert root.drag.target is right and drop_hint(right) == "refuse"
        drive.tap(Key.RETURN)                      # refused: still held
        assert right.refused == ["sword"] and root.dragging
        drive.tap(Key.TAB)                         # through the targets in tree order
        assert root.drag.target is left
        drive.tap(Key.RETURN)
        assert left.held == ["sword"] and sword.finished == [("sword", True)]
        assert not root.dragging
        potion.grab_focus()
        drive.tap(Key.RETURN)
        drive.tap(Key.DOWN)
        drive.tap(Key.ESCAPE)
        assert not root.dragging and potion.finished == [("potion", False)]
        assert left.held == ["sword"] and right.held == []


def test_a_plain_button_still_activates_on_accept():
    top = VBox()
    clicks = []
    top.pack(Button("Play", on_click=lambda: clicks.append(1)))
    top.pack(Slot())
    with Driver(top) as drive:
        drive.tap(Key.RETURN)
    assert clicks == [1] and not top.root.dragging


def test_a_virtual_controller_drags_with_a_dpad_and_a(tmp_path):
    from guikit.backends.sdl import SDLWindow

    root, sword, _potion, left, right = inventory()
    sword.grab_focus()
    window = SDLWindow("drag", (64, 64), headless=True, vsync=False)
    try:
        with VirtualController("pysdl2") as pad:
            window.poll_events()

            def press(button):
                pad.press(button)
                for event in window.poll_events():
                    root.handle_event(event)
                pad.release(button)
                for event in window.poll_events():
                    root.handle_event(event)

            press("a")
            assert root.dragging
            press("dpad_down")
            press("dpad_right")
            assert root.drag.target is right
            press("a")
            assert right.refused == ["sword"]
            press("dpad_left")
            press("a")
            assert left.held == ["sword"] and not root.dragging
            sword.grab_focus()
            press("a")
            press("b")
            assert not root.dragging and sword.finished[-1] == ("sword", False)
    finally:
        window.close()


def test_controller_events_work_without_sdl_too():
    root, sword, _potion, left, _right = inventory()
    sword.grab_focus()
    for button in (ControllerButton.A, ControllerButton.DPAD_DOWN, ControllerButton.A):
        root.handle_event(ControllerButtonPressed(button))
        root.handle_event(ControllerButtonReleased(button))
    assert left.held == ["sword"]


def test_escape_release_after_a_cancel_does_not_reach_the_tree():
    root, sword, _potion, left, _right = inventory()
    seen = []
    root.content.on_event = lambda event: seen.append(event) or False
    with Driver(root) as drive:
        drag(drive, centre(sword), centre(left), release=False)
        root.handle_event(KeyPressed(Key.ESCAPE))
        root.handle_event(KeyReleased(Key.ESCAPE))
    assert not any(isinstance(e, KeyPressed | KeyReleased) for e in seen)


def test_driver_drag():
    root, sword, _potion, left, _right = inventory()
    with Driver(root) as drive:
        drive.drag(centre(sword), centre(left))
    assert left.held == ["sword"]
