"""Tabs: Q/E, shoulder buttons, clicks and Left/Right switch; focus into and out of the page;
selected_index; only the selected page packed; disabled; bad input."""

from __future__ import annotations

import pytest

from guikit import Button, Container, Label, Tabs, VBox
from guikit.events import (
    ControllerButton,
    ControllerButtonPressed,
    ControllerButtonReleased,
    Key,
    KeyPressed,
    KeyReleased,
    MouseButtonPressed,
    MouseButtonReleased,
    Resized,
)


def tap(root, key: Key) -> tuple[bool, bool]:
    return root.handle_event(KeyPressed(key)), root.handle_event(KeyReleased(key))


def press_button(root, button: ControllerButton) -> tuple[bool, bool]:
    return (root.handle_event(ControllerButtonPressed(button)),
            root.handle_event(ControllerButtonReleased(button)))


def build(**options):
    video = VBox(spacing=8)
    video.pack(Button("Resolution"))
    video.pack(Button("Fullscreen"))
    audio = VBox(spacing=8)
    audio.pack(Button("Volume"))
    credits_page = VBox()
    credits_page.pack(Label("Made with guikit"))
    changes: list[int] = []
    root = VBox(anchor="center")
    tabs = root.pack(Tabs([("Video", video), ("Audio", audio), ("Credits", credits_page)],
                          on_change=changes.append, **options))
    root.handle_event(Resized(800, 600))
    root.layout()
    return root, tabs, changes


def test_q_and_e_switch_tabs_wrapping_from_anywhere_inside():
    root, tabs, changes = build()
    assert root.focused is tabs.bar
    assert tap(root, Key.E) == (True, True)
    assert tabs.selected_index == 1 and tabs.page.children[0].text == "Volume"
    tap(root, Key.E)
    tap(root, Key.E)
    assert tabs.selected_index == 0  # wrapped round
    tap(root, Key.Q)
    assert tabs.selected_index == 2
    tap(root, Key.E)
    tap(root, Key.DOWN)  # into the page
    assert root.focused.text == "Resolution"
    tap(root, Key.E)  # from inside the page: switches, focus back on the bar
    assert tabs.selected_index == 1 and root.focused is tabs.bar
    assert changes == [1, 2, 0, 2, 0, 1]


def test_shoulder_buttons_switch_tabs():
    root, tabs, _changes = build()
    assert press_button(root, ControllerButton.RIGHT_SHOULDER) == (True, True)
    assert tabs.selected_index == 1
    press_button(root, ControllerButton.LEFT_SHOULDER)
    press_button(root, ControllerButton.LEFT_SHOULDER)
    assert tabs.selected_index == 2


def test_left_right_on_the_bar_switch_without_wrapping():
    root, tabs, _changes = build()
    tap(root, Key.LEFT)
    assert tabs.selected_index == 0
    tap(root, Key.RIGHT)
    tap(root, Key.RIGHT)
    tap(root, Key.RIGHT)
    assert tabs.selected_index == 2


def test_a_click_on_a_tab_switches_to_it():
    root, tabs, changes = build()
    x, y = tabs.bar.absolute_position
    for index in (2, 0, 1):
        tx, ty, tw, th = tabs.bar.tab_rects(tabs.layout_theme)[index]
        cx, cy = x + tx + tw / 2, y + ty + th / 2
        assert root.handle_event(MouseButtonPressed(cx, cy)) is True
        root.handle_event(MouseButtonReleased(cx, cy))
        assert tabs.selected_index == index
    assert changes == [2, 0, 1]


def test_focus_moves_into_the_page_with_down_and_back_with_up():
    root, tabs, _changes = build()
    tap(root, Key.DOWN)
    assert root.focused is tabs.page.children[0]
    tap(root, Key.DOWN)
    assert root.focused is tabs.page.children[1]
    tap(root, Key.UP)
    tap(root, Key.UP)  # from the page's top widget: back to the bar
    assert root.focused is tabs.bar
    press_button(root, ControllerButton.DPAD_DOWN)
    assert root.focused is tabs.page.children[0]
    press_button(root, ControllerButton.DPAD_UP)
    assert root.focused is tabs.bar


def test_only_the_selected_page_is_packed_and_the_size_stays():
    root, tabs, _changes = build()
    size = tabs.size
    for index in range(3):
        tabs.selected_index = index
        root.layout()
        assert tabs.children == (tabs.bar, tabs.pages[index])
        assert all(page.parent is None for page in tabs.pages if page is not tabs.page)
        assert tabs.size == size  # measured for the largest page


def test_selected_index_read_set_and_range():
    _root, tabs, changes = build(selected_index=2)
    assert tabs.selected_index == 2 and tabs.page is tabs.pages[2]
    tabs.selected_index = 2
    assert changes == []
    with pytest.raises(ValueError, match="selected_index 3 is out of range"):
        tabs.selected_index = 3
    with pytest.raises(ValueError, match="out of range"):
        tabs.selected_index = -1
    with pytest.raises(TypeError, match="int"):
        tabs.selected_index = "1"
    assert tabs.selected_index == 2


def test_disabled_tabs_ignore_input():
    root = Container()
    other = root.pack(Button("Back", position=(0, 300)))
    tabs = root.pack(Tabs([("A", VBox()), ("B", VBox())], position=(0, 0)))
    tabs.enabled = False
    root.layout()
    assert root.focused is other
    tap(root, Key.E)
    x, y = tabs.bar.absolute_position
    tx, _ty, _tw, _th = tabs.bar.tab_rects(tabs.layout_theme)[1]
    root.handle_event(MouseButtonPressed(x + tx + 3, y + 3))
    assert tabs.selected_index == 0


def test_bad_input():
    with pytest.raises(ValueError, match="empty"):
        Tabs([])
    with pytest.raises(TypeError, match="pairs"):
        Tabs("abc")
    with pytest.raises(TypeError, match="pair"):
        Tabs([("A", VBox(), 3)])
    with pytest.raises(TypeError, match="title must be a string"):
        Tabs([(1, VBox())])
    with pytest.raises(TypeError, match="must be a Component"):
        Tabs([("A", "page")])
    page = VBox()
    with pytest.raises(ValueError, match="only once"):
        Tabs([("A", page), ("B", page)])
    holder = VBox()
    holder.pack(page)
    with pytest.raises(ValueError, match="packed into"):
        Tabs([("A", page)])
    with pytest.raises(ValueError, match="selected_index 5"):
        Tabs([("A", VBox())], selected_index=5)


def test_a_page_not_shown_that_changes_size_resizes_the_tabs():
    """The Tabs is as tall as its tallest page; a hidden page is not packed, yet a size
    given to it reaches the Tabs (it used to keep the height it cached)."""
    from guikit import ScrollView

    views = [ScrollView(VBox(), size=(200, 300)) for _ in range(3)]
    tabs = Tabs(list(zip(("A", "B", "C"), views, strict=True)))
    root = VBox()
    root.pack(tabs)
    root.handle_event(Resized(800, 600))
    root.layout()
    tall = tabs.size[1]
    for view in views:  # the shown page first: the others still hold their old size then
        view.size = (200, 100)
    root.layout()
    assert tabs.size[1] == pytest.approx(tall - 200)
    views[2].size = (200, 150)  # a hidden page alone
    root.layout()
    assert tabs.size[1] == pytest.approx(tall - 150)
    tabs.selected_index = 2
    root.layout()
    assert tabs.size[1] == pytest.approx(tall - 150), "switching tabs never resizes them"


def test_a_page_not_shown_is_measured_in_the_tabs_theme():
    """A hidden page is a tree of its own; it measures in its Tabs' theme (as it will
    when it shows), and again when that theme changes."""
    from guikit.theme import Theme

    base = Theme.default()
    shown, hidden = VBox(), VBox()
    shown.pack(Label("Shown"))
    caption = hidden.pack(Button("Hidden"))  # its text and padding come from the theme
    root = VBox()
    tabs = root.pack(Tabs([("A", shown), ("B", hidden)]))
    root.root.theme = base
    width = caption.preferred_size[0]
    assert tabs.preferred_size[0] >= width
    root.root.theme = base.scaled(2.0)
    assert caption.preferred_size[0] == pytest.approx(2 * width, rel=0.05)
    assert tabs.preferred_size[0] >= 2 * width * 0.95, "the Tabs measured its page anew"
    tabs.selected_index = 1
    assert caption.preferred_size[0] == pytest.approx(2 * width, rel=0.05)
