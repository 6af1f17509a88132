"""ListView: virtualized rows, selection by keyboard, gamepad, wheel and mouse, items
replaced and appended, make_row failures, bad input; drawn with real GL."""

from __future__ import annotations

import logging

import numpy as np
import pytest

from guikit import Button, Container, Label, ListView, VBox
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
)
from guikit.gui.list_view import ListRow

ROW = 30
SIZE = (300, 240)  # 8 rows of 30 inside a 1-pixel frame: 8 or 9 row widgets


def tap(root: Container, key: Key, *, repeat: bool = False) -> bool:
    consumed = root.handle_event(KeyPressed(key, repeat=repeat))
    root.handle_event(KeyReleased(key))
    return consumed


def packed(items, **options) -> tuple[Container, ListView]:
    root = Container()
    listing = root.pack(ListView(items, row_height=ROW, size=SIZE, **options))
    return root, listing


def test_a_list_of_100000_items_creates_only_the_visible_rows() -> None:
    _, listing = packed(range(100_000))
    rows = listing.children
    assert 8 <= len(rows) <= 9
    assert [row.text for row in rows][:3] == ["0", "1", "2"]
    made = {id(row) for row in rows}
    # Scroll one row at a time through 500 rows: the count stays, the widgets are reused.
    for _ in range(500):
        listing.scroll_by(ROW)
        assert len(listing.children) <= 9
        made.update(id(row) for row in listing.children)
    assert len(made) <= 10
    assert listing.first_visible_index == 500
    assert listing.children[0].text == "500"
    listing.scroll_offset = 1e12  # clamped to the end
    assert listing.children[-1].text == "99999"
    assert listing.scroll_offset == 100_000 * ROW - (SIZE[1] - 2)


def test_keys_move_the_selection_and_keep_it_visible() -> None:
    chosen = []
    root, listing = packed(range(1000), on_select=chosen.append)
    assert listing.selected_item is None
    assert tap(root, Key.DOWN)
    assert listing.selected_item == 0 and chosen == [0]
    for _ in range(12):
        tap(root, Key.DOWN, repeat=True)
    assert listing.selected_item == 12
    top = listing.scroll_offset
    assert top <= 12 * ROW and top + SIZE[1] - 2 >= 13 * ROW
    tap(root, Key.PAGEDOWN)
    assert listing.selected_item == 12 + listing.visible_rows
    tap(root, Key.END)
    assert listing.selected_item == 999
    assert listing.scroll_offset == listing.row_height * 1000 - (SIZE[1] - 2)
    assert listing.children[-1].text == "999" and listing.children[-1].tone == "selected"
    tap(root, Key.PAGEUP)
    assert listing.selected_item == 999 - listing.visible_rows
    tap(root, Key.HOME)
    assert listing.selected_item == 0 and listing.scroll_offset == 0
    assert chosen[-1] == 0 and len(chosen) == 17


def test_held_keys_repeat_and_stop_at_the_end_a_fresh_press_leaves() -> None:
    root = VBox()
    listing = root.pack(ListView(range(5), row_height=ROW, size=SIZE))
    below = root.pack(Button("Back"))
    listing.grab_focus()
    for _ in range(10):
        assert tap(root, Key.DOWN, repeat=True)
    assert listing.selected_item == 4 and root.focused is listing
    tap(root, Key.DOWN)  # a fresh press at the end: the focus moves on
    assert root.focused is below


def test_the_gamepad_moves_and_activates() -> None:
    activated = []
    root, listing = packed(["a", "b", "c"], on_activate=activated.append)
    for button in (ControllerButton.DPAD_DOWN, ControllerButton.DPAD_DOWN, ControllerButton.A):
        root.handle_event(ControllerButtonPressed(button))
        root.handle_event(ControllerButtonReleased(button))
    assert listing.selected_item == "b" and activated == ["b"]
    tap(root, Key.RETURN)
    assert activated == ["b", "b"]


def test_the_wheel_scrolls_the_list_under_the_pointer() -> None:
    root, listing = packed(range(1000))
    root.handle_event(MouseMoved(50, 50))
    assert root.handle_event(MouseWheel(0, -2))  # towards the user: down
    assert listing.scroll_offset == 2 * 3 * ROW
    root.handle_event(MouseWheel(0, 5))
    assert listing.scroll_offset == 0
    assert listing.selected_item is None  # the wheel scrolls, it does not select


def test_a_click_selects_and_a_double_click_activates() -> None:
    activated = []
    root, listing = packed([f"item {i}" for i in range(50)], on_activate=activated.append)
    listing.scroll_offset = 10 * ROW
    y = 1 + 2 * ROW + 5  # the third visible row
    root.handle_event(MouseButtonPressed(40, y))
    root.handle_event(MouseButtonReleased(40, y))
    assert listing.selected_item == "item 12" and root.focused is listing and activated == []
    root.handle_event(MouseButtonPressed(40, y))
    root.handle_event(MouseButtonReleased(40, y))
    assert activated == ["item 12"]


def test_dragging_the_thumb_scrolls() -> None:
    root, listing = packed(range(200))
    x = SIZE[0] - 6
    root.handle_event(MouseButtonPressed(x, 10))
    root.handle_event(MouseMoved(x, SIZE[1] + 400))  # far below: to the end
    assert listing.scroll_offset == listing.row_height * 200 - (SIZE[1] - 2)
    root.handle_event(MouseButtonReleased(x, SIZE[1] + 400))
    root.handle_event(MouseMoved(x, 10))
    assert listing.scroll_offset > 0  # released: moving no longer drags


def test_items_can_be_replaced_and_appended() -> None:
    root, listing = packed(range(3))
    assert len(listing.children) == 3
    listing.append(3)
    listing.extend(range(4, 20))
    assert len(listing) == 20 and 8 <= len(listing.children) <= 9
    listing.selected_index = 19
    assert listing.children[-1].text == "19"
    listing.items = ["x", "y"]
    assert listing.selected_item is None and listing.scroll_offset == 0
    assert [row.text for row in listing.children] == ["x", "y"]
    listing.items = []
    assert listing.children == ()
    tap(root, Key.DOWN)
    assert listing.selected_item is None


def test_a_make_row_that_raises_leaves_the_list_usable(caplog) -> None:
    def make_row(item):
        if item % 2:
            raise RuntimeError(f"no row for {item}")
        return Label(f"label {item}")

    root, listing = packed(range(100), make_row=make_row)
    with caplog.at_level(logging.ERROR, logger="guikit.gui.list_view"):
        listing.scroll_by(ROW * 3)
        listing.scroll_by(ROW * 3)
    rows = listing.children
    assert any(isinstance(row, Label) for row in rows)
    placeholders = [row for row in rows if isinstance(row, ListRow)]
    assert placeholders and all(row.text.isdigit() for row in placeholders)
    assert len([r for r in caplog.records if "make_row" in r.getMessage()]) <= 1
    tap(root, Key.DOWN)
    assert listing.selected_item == listing.first_visible_index


def test_make_row_rows_are_placed_at_their_rows() -> None:
    _, listing = packed(range(10), make_row=lambda item: Label(f"#{item}"))
    listing.scroll_offset = 2 * ROW
    first = listing.children[0]
    assert isinstance(first, Label) and first.text == "#2"
    assert first.position[1] == 2 * ROW


def test_bad_input_is_refused_with_the_value_named() -> None:
    with pytest.raises(TypeError, match="row_height"):
        ListView([1], row_height="big")
    with pytest.raises(ValueError, match="-3"):
        ListView([1], row_height=-3)
    with pytest.raises(ValueError, match="nan"):
        ListView([1], row_height=float("nan"))
    with pytest.raises(TypeError, match="items"):
        ListView("abc", row_height=20)
    with pytest.raises(TypeError, match="items"):
        ListView(42, row_height=20)
    with pytest.raises(TypeError, match="make_row"):
        ListView([1], row_height=20, make_row="row")
    listing = ListView([1, 2], row_height=20, size=(100, 100))
    with pytest.raises(IndexError, match="5"):
        listing.selected_index = 5
    with pytest.raises(TypeError, match="'1'"):
        listing.selected_index = "1"
    with pytest.raises(ValueError, match="inf"):
        listing.scroll_offset = float("inf")


def test_a_disabled_list_takes_no_input() -> None:
    root = Container()
    other = root.pack(Button("Other"))
    listing = root.pack(ListView(range(10), row_height=ROW, size=SIZE, position=(0, 60)))
    listing.enabled = False
    root.handle_event(MouseButtonPressed(30, 80))
    assert listing.selected_item is None and root.focused is other
    assert all(row.tone == "disabled" for row in listing.children)


def test_drawn_with_gl_only_the_visible_rows_and_the_selection(gl_context) -> None:
    from guikit.gl import Framebuffer, Texture2D
    from guikit.render.gl import GLRenderer

    root, listing = packed([f"row {i}" for i in range(100_000)])
    listing.selected_index = 50_000
    with Texture2D(320, 260, "rgba8") as texture, Framebuffer(texture) as target, \
            GLRenderer() as renderer:

        def frame() -> np.ndarray:
            target.clear((0, 0, 0, 1))
            renderer.begin_frame(320, 260)
            root.draw(renderer)
            renderer.end_frame()
            return target.read().astype(int)

        pixels = frame()
        # The selected row shows the focused amber fill; below the list stays black.
        row_top = int(50_000 * ROW - listing.scroll_offset) + 1
        inside = pixels[row_top + 3: row_top + ROW - 3, 2:9]  # left of the text
        assert (inside[..., 0] > 200).all() and (inside[..., 2] < 120).all()
        assert pixels[SIZE[1] + 5:, :, :3].max() == 0
        # The frame holds only a handful of quads however many items there are.
        assert renderer.stats.quads < 400
        frame()
        assert renderer.stats.recorded == 0  # unchanged frame: nothing re-recorded
        listing.scroll_by(ROW)
        scrolled = frame()
        # Default rows keep their places and take new text: the rows, the list and its
        # rows' container are re-recorded, nothing else, and no row widget is made.
        assert renderer.stats.recorded <= len(listing.children) + 2
        row_top -= ROW
        assert (scrolled[row_top + 3: row_top + ROW - 3, 2:9, 0] > 200).all()


def test_custom_rows_are_recycled_one_per_row_scrolled(gl_context) -> None:
    from guikit.gl import Framebuffer, Texture2D
    from guikit.render.gl import GLRenderer

    made = []

    def make_row(item):
        made.append(item)
        return Label(f"custom {item}")

    root, listing = packed(range(100_000), make_row=make_row)
    with Texture2D(320, 260, "rgba8") as texture, Framebuffer(texture) as target, \
            GLRenderer() as renderer:
        for _ in range(2):
            renderer.begin_frame(320, 260)
            root.draw(renderer)
            renderer.end_frame()
        before = len(made)
        listing.scroll_by(ROW)
        renderer.begin_frame(320, 260)
        root.draw(renderer)
        renderer.end_frame()
        # One row made for the item that came in; the others are replayed, moved.
        assert len(made) == before + 1
        assert renderer.stats.recorded <= 4
        pixels = target.read()
        assert pixels[5:SIZE[1] - 5, 12:120, :3].max() > 150  # the labels are drawn


def test_driven_through_real_sdl_events_and_a_held_dpad_repeats() -> None:
    from guikit.testing import Driver

    activated = []
    root = VBox(position=(0, 0))
    listing = root.pack(ListView(range(1000), row_height=ROW, size=SIZE,
                                 on_activate=activated.append))
    root.layout()
    listing.grab_focus()
    with Driver(root, through_sdl=True) as drive:
        assert drive.sdl_library == "pysdl2"
        drive.tap("Down")
        drive.tap("Down")
        drive.tap("Return")
        assert listing.selected_item == 1 and activated == [1]
        drive.move_mouse(50, 50)
        drive.scroll(0, -1)
        assert listing.scroll_offset == 3 * ROW
        drive.click(40, 1 + ROW + 5)
        assert listing.selected_item == 4
    with Driver(root) as drive:
        drive.hold_button("dpad_down", 90)  # held: guikit's repeat timer repeats it
    assert listing.selected_item > 6
    top = listing.selected_item * ROW - listing.scroll_offset
    assert 0 <= top <= SIZE[1] - 2 - ROW


def test_both_widgets_work_with_no_gl_loaded() -> None:
    from embedding_support import run_python

    loaded = run_python("""
        import sys
        from guikit import Button, Container, ListView, ScrollView, VBox
        from guikit.events import Key, KeyPressed, MouseMoved, MouseWheel
        root = VBox()
        content = VBox()
        for i in range(20):
            content.pack(Button(f"b{i}", size=(100, 40)))
        view = root.pack(ScrollView(content, size=(200, 120)))
        listing = root.pack(ListView(range(100_000), row_height=20, size=(200, 100)))
        root.layout()
        for _ in range(8):
            root.handle_event(KeyPressed(Key.DOWN))
        root.handle_event(MouseMoved(10, 130))
        root.handle_event(MouseWheel(0, -1))
        result = (view.scroll_offset > 0, listing.scroll_offset > 0,
                  sorted(m for m in ("OpenGL", "sdl2", "pygame") if m in sys.modules))
    """)
    assert loaded == (True, True, [])


@pytest.mark.parametrize("own_rows", [False, True], ids=["default rows", "make_row"])
def test_rows_follow_the_frame_of_the_tree_s_theme(own_rows) -> None:
    # Built before it is packed, a list lays its rows out in the default theme (a 1 px
    # frame); in a tree whose theme draws a 4 px frame they must sit inside that one,
    # and follow the theme when it changes again.
    from guikit import Root
    from guikit.theme import Theme

    options = {"make_row": lambda item: Button(str(item))} if own_rows else {}
    listing = ListView(range(3), row_height=ROW, size=SIZE, **options)
    assert [row.size[0] for row in listing.children] == [SIZE[0] - 2] * 3
    root = Root(VBox(), theme=Theme.default().scaled(4.0))
    root.content.pack(listing)
    root.content.layout()
    assert [row.size[0] for row in listing.children] == [SIZE[0] - 8] * 3
    root.theme = Theme.default().scaled(2.0)
    root.content.layout()
    assert [row.size[0] for row in listing.children] == [SIZE[0] - 4] * 3
