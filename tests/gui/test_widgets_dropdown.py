"""Dropdown: keyboard, mouse and gamepad through a root, the open list taking all input,
placement (flips above, stays in the window), on_change, bad input."""

from __future__ import annotations

import pytest

from guikit import Button, Container, Dropdown, VBox
from guikit.events import (
    ControllerButton,
    ControllerButtonPressed,
    ControllerButtonReleased,
    Key,
    KeyPressed,
    KeyReleased,
    MouseButtonPressed,
    MouseButtonReleased,
    MouseMoved,
    MouseWheel,
    Resized,
    TextTyped,
)
from guikit.gui.dropdown import place_list

SIZES = ["640 x 360", "1280 x 720", "1600 x 900", "1920 x 1080"]


def tap(root: Container, key: Key) -> tuple[bool, bool]:
    return root.handle_event(KeyPressed(key)), root.handle_event(KeyReleased(key))


def press_button(root: Container, button: ControllerButton) -> tuple[bool, bool]:
    return (root.handle_event(ControllerButtonPressed(button)),
            root.handle_event(ControllerButtonReleased(button)))


def click(root: Container, x: float, y: float) -> tuple[bool, bool]:
    return root.handle_event(MouseButtonPressed(x, y)), root.handle_event(MouseButtonReleased(x, y))


def screen(window=(800, 600), y: float = 40) -> tuple[Container, Dropdown, Button, list]:
    changes: list = []
    root = Container()
    dropdown = root.pack(Dropdown(SIZES, 1, on_change=changes.append, position=(100, y),
                                  size=(200, 40)))
    below = root.pack(Button("Apply", position=(100, y + 50), size=(200, 40)))
    root.handle_event(Resized(*window))
    return root, dropdown, below, changes


def centre(rect) -> tuple[float, float]:
    x, y, w, h = rect
    return x + w / 2, y + h / 2


def row_centre(dropdown: Dropdown, row: int) -> tuple[float, float]:
    x, y, w, _h = dropdown.list_rect
    rows = dropdown._popup.content.children[0]
    height = rows.row_height(rows._style())
    return x + w / 2, y + 1 + height * (row - rows.first) + height / 2


def test_return_opens_down_moves_return_chooses():
    root, dropdown, _below, changes = screen()
    assert tap(root, Key.RETURN) == (True, True)
    assert dropdown.is_open
    assert tap(root, Key.DOWN) == (True, True)
    assert tap(root, Key.DOWN) == (True, True)
    assert dropdown.index == 1 and changes == []  # moving in the list changes nothing yet
    assert tap(root, Key.RETURN) == (True, True)
    assert not dropdown.is_open
    assert dropdown.index == 3 and dropdown.value == "1920 x 1080"
    assert changes == ["1920 x 1080"]
    assert root.focused is dropdown


def test_escape_closes_unchanged_and_up_stops_at_the_top():
    root, dropdown, _below, changes = screen()
    tap(root, Key.RETURN)
    for _ in range(5):
        tap(root, Key.UP)
    assert dropdown._popup.content.children[0].highlight == 0
    assert tap(root, Key.ESCAPE) == (True, True)
    assert not dropdown.is_open and dropdown.index == 1 and changes == []


def test_choosing_the_same_option_calls_nobody():
    root, dropdown, _below, changes = screen()
    tap(root, Key.RETURN)
    tap(root, Key.RETURN)
    assert not dropdown.is_open and changes == []


def test_while_open_it_takes_all_input():
    root, dropdown, _below, _changes = screen()
    far = root.pack(Button("Far", position=(500, 500), size=(200, 40)))
    tap(root, Key.RETURN)
    # Tab, an unrelated key, text and the wheel never reach the tree below.
    assert tap(root, Key.TAB) == (True, True)
    assert tap(root, Key.J) == (True, True)
    assert root.handle_event(TextTyped("j")) is True
    assert root.handle_event(MouseWheel(0, -1)) is True
    assert root.focused is dropdown and dropdown.is_open
    assert root.handle_event(MouseMoved(*centre((500, 500, 200, 40)))) is True
    assert not far.hovered and root.focused is dropdown


def test_a_click_opens_a_click_on_a_row_chooses():
    root, dropdown, _below, changes = screen()
    click(root, 150, 60)
    assert dropdown.is_open
    x, y = row_centre(dropdown, 2)
    root.handle_event(MouseMoved(x, y))
    assert dropdown._popup.content.children[0].highlight == 2  # hover highlights
    click(root, x, y)
    assert not dropdown.is_open and changes == ["1600 x 900"]


def test_a_click_outside_closes_unchanged_and_is_consumed():
    root, dropdown, below, changes = screen()
    clicked = []
    below.on_click = lambda: clicked.append(True)
    click(root, 150, 60)
    x, y = row_centre(dropdown, 3)
    root.handle_event(MouseMoved(x, y))
    # The Apply button lies under the list; a press far away closes it unchanged.
    assert root.handle_event(MouseButtonPressed(700, 500)) is True
    assert not dropdown.is_open and changes == [] and clicked == []
    assert root.handle_event(MouseButtonReleased(700, 500)) is False
    # Once closed, the tree below gets clicks again.
    click(root, *centre((100, 90, 200, 40)))
    assert clicked == [True]


def test_a_click_on_the_open_dropdown_closes_it():
    root, dropdown, _below, changes = screen()
    click(root, 150, 60)
    assert dropdown.is_open
    click(root, 150, 60)
    assert not dropdown.is_open and changes == []


def test_gamepad_a_opens_dpad_moves_a_chooses_b_cancels():
    root, dropdown, _below, changes = screen()
    assert press_button(root, ControllerButton.A) == (True, True)
    assert dropdown.is_open
    press_button(root, ControllerButton.DPAD_UP)
    press_button(root, ControllerButton.A)
    assert dropdown.index == 0 and changes == ["640 x 360"]
    press_button(root, ControllerButton.A)
    press_button(root, ControllerButton.DPAD_DOWN)
    assert press_button(root, ControllerButton.B) == (True, True)
    assert not dropdown.is_open and dropdown.index == 0 and changes == ["640 x 360"]


def test_home_end_and_the_wheel_in_a_long_list():
    root = Container()
    dropdown = root.pack(Dropdown([f"Slot {n}" for n in range(30)], 0, position=(10, 10),
                                  size=(200, 40)))
    root.handle_event(Resized(800, 600))
    tap(root, Key.RETURN)
    rows = dropdown._popup.content.children[0]
    assert rows.rows == 8  # the style's max_rows; the rest scroll
    tap(root, Key.END)
    assert rows.highlight == 29 and rows.first == 22
    root.handle_event(MouseWheel(0, 3))  # up by three rows
    assert rows.first == 19
    tap(root, Key.HOME)
    assert rows.highlight == 0 and rows.first == 0
    tap(root, Key.PAGEDOWN)
    assert rows.highlight == 8
    tap(root, Key.RETURN)
    assert dropdown.value == "Slot 8"


def test_the_list_flips_above_when_there_is_no_room_below():
    root, dropdown, _below, _changes = screen(window=(800, 400), y=320)
    tap(root, Key.RETURN)
    _x, y, _w, h = dropdown.list_rect
    assert y + h <= 320  # above the dropdown
    assert y >= 0
    root2, dropdown2, _b, _c = screen(window=(800, 400), y=40)
    tap(root2, Key.RETURN)
    assert dropdown2.list_rect[1] >= 80  # below it when there is room


def test_the_list_stays_inside_the_window():
    root = Container()
    dropdown = root.pack(Dropdown(["A very very long option name indeed", "B"],
                                  position=(700, 10), size=(90, 40)))
    root.handle_event(Resized(800, 600))
    tap(root, Key.RETURN)
    x, y, w, h = dropdown.list_rect
    assert w > 90  # as wide as its widest option
    assert x >= 0 and x + w <= 800 and y + h <= 600


def test_place_list_shrinks_to_the_roomier_side():
    # 20 rows of 30 px fit neither side of a 300 px window: the bigger side takes what fits.
    _x, y, _w, h, rows = place_list((0, 200, 100, 40), 100, 30, 20, (300, 300), gap=4, margin=4,
                                  chrome=2)
    assert rows == 6 and y + h <= 200 - 4 and y >= 4


def test_the_list_follows_a_resize():
    root, dropdown, _below, _changes = screen(window=(800, 600), y=320)
    tap(root, Key.RETURN)
    assert dropdown.list_rect[1] > 320
    root.handle_event(Resized(800, 400))
    assert dropdown.list_rect[1] + dropdown.list_rect[3] <= 320


def test_disabled_dropdown_neither_focuses_nor_opens():
    root, dropdown, below, _changes = screen()
    dropdown.enabled = False
    assert root.focused is below
    click(root, 150, 60)
    assert not dropdown.is_open
    assert dropdown.open() is False


def test_a_disabled_container_keeps_it_closed():
    root = Container()
    box = root.pack(VBox(position=(10, 10)))
    dropdown = box.pack(Dropdown(SIZES))
    box.enabled = False
    assert dropdown.open() is False


def test_setting_index_value_and_options():
    changes: list = []
    dropdown = Dropdown(SIZES, on_change=changes.append)
    dropdown.index = 2
    dropdown.index = 2
    dropdown.value = "640 x 360"
    assert changes == ["1600 x 900", "640 x 360"]
    dropdown.index = 3
    dropdown.options = ["Low", "High"]  # the index no longer fits: back to the first
    assert dropdown.index == 0 and changes[-1] == "Low"


def test_an_unpacked_dropdown_cannot_open():
    assert Dropdown(SIZES).open() is False


def test_bad_input():
    with pytest.raises(ValueError, match="empty"):
        Dropdown([])
    with pytest.raises(TypeError, match="sequence"):
        Dropdown("abc")
    with pytest.raises(TypeError, match="int"):
        Dropdown(SIZES, "1")
    with pytest.raises(ValueError, match="index 4 is out of range"):
        Dropdown(SIZES, 4)
    dropdown = Dropdown(SIZES)
    with pytest.raises(ValueError, match="'800 x 600' is not one of the options"):
        dropdown.value = "800 x 600"
    with pytest.raises(ValueError, match="out of range"):
        dropdown.index = -1
    with pytest.raises(TypeError, match="callable"):
        dropdown.on_change = 5


def test_on_change_holds_a_bound_method_weakly():
    import gc

    class Screen:
        def __init__(self) -> None:
            self.seen: list = []

        def changed(self, value) -> None:
            self.seen.append(value)

    owner = Screen()
    dropdown = Dropdown(SIZES, on_change=owner.changed)
    dropdown.index = 2
    assert owner.seen == ["1600 x 900"]
    del owner
    gc.collect()
    assert dropdown.on_change is None
    dropdown.index = 0  # nobody to call, no error


def test_measure_fits_the_widest_option():
    from guikit.theme import Theme

    dropdown = Dropdown(["x", "a much wider option than the minimum width"])
    width, height = dropdown.measure(Theme.default())
    assert width > 300 and 30 < height < 60
    box = VBox()
    box.pack(dropdown)
    box.layout()
    assert dropdown.size == (width, height)


def test_the_list_closes_when_the_dropdown_leaves_the_tree():
    from guikit import Tabs

    root = VBox()
    page = VBox()
    dropdown = page.pack(Dropdown(SIZES))
    tabs = root.pack(Tabs([("Video", page), ("Audio", VBox())]))
    root.handle_event(Resized(800, 600))
    assert dropdown.open()
    tabs.selected_index = 1  # its page is switched away: unpacked
    tap(root, Key.E)  # the tree has its keys again: Q/E reach the tabs
    assert not dropdown.is_open and tabs.selected_index == 0
    dropdown.open()
    box = root.children[0]
    root.remove(box)
    root.handle_event(MouseMoved(1, 1))
    assert not dropdown.is_open and not root.popups.popups


def test_the_list_closes_when_the_dropdown_is_disabled_or_hidden():
    for flag in ("enabled", "visible"):
        root, dropdown, _below, changes = screen()
        tap(root, Key.RETURN)
        setattr(dropdown, flag, False)
        root.handle_event(MouseMoved(5, 5))
        assert not dropdown.is_open and changes == [], flag


def test_typing_a_letter_jumps_to_the_next_option_starting_with_it():
    root = Container()
    dropdown = root.pack(Dropdown(["Low", "Medium", "High", "Higher", "Ultra"], 0,
                                  position=(10, 10), size=(200, 40)))
    root.handle_event(Resized(800, 600))
    tap(root, Key.RETURN)
    rows = dropdown._popup.content.children[0]
    for text, expected in (("h", 2), ("H", 3), ("h", 2), ("u", 4), ("l", 0), ("x", 0)):
        assert root.handle_event(TextTyped(text)) is True
        assert rows.highlight == expected, text
    tap(root, Key.RETURN)
    assert dropdown.value == "Low"


def test_removing_an_open_dropdown_closes_its_list_at_once() -> None:
    """Found by the widget-tree fuzz: the list stayed open, and modal, over the old tree."""
    from guikit import Container
    from guikit import Dropdown as Drop

    root = Container()
    dropdown = root.pack(Drop(["a", "b"]))
    assert dropdown.open() and root.popups.has_modal
    root.remove(dropdown)
    assert not dropdown.is_open and not root.popups.popups
