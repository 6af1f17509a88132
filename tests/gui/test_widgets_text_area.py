"""TextArea as a widget: every editing key, the mouse and wheel, IME, the clipboard and undo
through real SDL events, the view following the caret, and a 100,000-line text of which
only the lines in view are laid out."""

from __future__ import annotations

import numpy as np
import pytest

from guikit import Button, TextArea, VBox
from guikit import events as ev
from guikit.backends import text_service
from guikit.input.events import Key, KeyMod, KeyPressed, KeyReleased, TextEditing, TextTyped
from guikit.render.software import SoftwareRenderer
from guikit.testing import Driver

CTRL, SHIFT = KeyMod.LCTRL, KeyMod.LSHIFT


def form(text: str = "", **options) -> tuple[VBox, TextArea, Button]:
    root = VBox(spacing=8, padding=10)
    area = root.pack(TextArea(text, size=(300, 120), **options))
    button = root.pack(Button("OK"))
    root.layout()
    area.grab_focus()
    return root, area, button


def press(root, key: Key, mods: int = 0) -> bool:
    consumed = root.handle_event(KeyPressed(key, mods))
    root.handle_event(KeyReleased(key, mods))
    return consumed


def type_text(root, text: str) -> None:
    for char in text:
        root.handle_event(TextTyped(char))


def draw(root, renderer: SoftwareRenderer | None = None) -> SoftwareRenderer:
    renderer = renderer or SoftwareRenderer()
    renderer.begin_frame(340, 200)
    root.draw(renderer)
    renderer.end_frame()
    return renderer


def test_typing_return_and_the_properties() -> None:
    changes: list[int] = []
    root, area, _ = form(on_change=lambda a: changes.append(a.line_count))
    type_text(root, "first")
    press(root, Key.RETURN)
    type_text(root, "second")
    assert area.text == "first\nsecond" and area.line_count == 2
    assert area.caret == len(area.text) and area.caret_position == (1, 6)
    assert changes[-1] == 2 and len(changes) == 12
    assert area.line(1) == "second"


def test_arrows_home_end_and_the_document_ends_with_shift_selecting() -> None:
    root, area, _ = form("alpha beta\ngamma\ndelta")
    press(root, Key.END)
    assert area.caret_position == (0, 10)
    press(root, Key.DOWN)
    assert area.caret_position == (1, 5)  # as far as the shorter line goes
    press(root, Key.DOWN)
    assert area.caret_position == (2, 5)
    press(root, Key.HOME)
    assert area.caret_position == (2, 0)
    press(root, Key.LEFT)
    assert area.caret_position == (1, 5)  # over the line break
    press(root, Key.LEFT, CTRL)
    assert area.caret_position == (1, 0)
    press(root, Key.END, CTRL | SHIFT)
    assert area.selected_text == "gamma\ndelta"
    press(root, Key.HOME, CTRL)
    assert area.caret == 0 and area.selection == (0, 0)
    press(root, Key.RIGHT, SHIFT)
    press(root, Key.DOWN, SHIFT)
    assert area.selected_text == "alpha beta\ng"


def test_up_and_down_keep_their_column_over_short_lines() -> None:
    root, area, _ = form("a long first line\nab\nanother long line")
    press(root, Key.END)
    press(root, Key.DOWN)
    press(root, Key.DOWN)
    assert area.caret_position[0] == 2 and area.caret_position[1] > 10


def test_home_and_end_go_to_the_wrapped_line_they_are_on() -> None:
    root, area, _ = form("word " * 40)
    press(root, Key.END)
    first_end = area.caret_position[1]
    assert 0 < first_end < 100  # the end of the first visual line, not of the text
    press(root, Key.DOWN)
    press(root, Key.HOME)
    assert area.caret_position[1] > first_end


def test_page_down_and_up_move_a_view_and_the_view_follows() -> None:
    root, area, _ = form("\n".join(f"line {i}" for i in range(100)))
    draw(root)
    press(root, Key.PAGEDOWN)
    line = area.caret_position[0]
    assert 3 <= line <= 6
    assert area.first_visible_line > 0
    press(root, Key.PAGEDOWN)
    assert area.caret_position[0] > line
    press(root, Key.PAGEUP)
    assert area.caret_position[0] == line
    press(root, Key.END, CTRL)
    assert area.caret_position[0] == 99 and area.first_visible_line > 90
    rect = area.caret_rect()
    _x, top = area.absolute_position
    assert rect is not None and top <= rect[1] and rect[1] + rect[3] <= top + area.size[1]


def test_backspace_delete_and_word_deletes() -> None:
    root, area, _ = form("one two three")
    press(root, Key.END)
    press(root, Key.BACKSPACE, CTRL)
    assert area.text == "one two "
    press(root, Key.HOME)
    press(root, Key.DELETE, CTRL)
    assert area.text == " two "
    press(root, Key.DELETE)
    assert area.text == "two "


def test_undo_and_redo_keys_with_grouped_steps() -> None:
    root, area, _ = form()
    type_text(root, "hello big world")
    press(root, Key.Z, CTRL)
    assert area.text == "hello big "
    press(root, Key.Z, CTRL)
    assert area.text == "hello "
    press(root, Key.Y, CTRL)
    assert area.text == "hello big "
    press(root, Key.Z, CTRL | SHIFT)
    assert area.text == "hello big world"
    assert area.undo() and area.text == "hello big "
    assert area.redo() and area.text == "hello big world"


def test_tab_moves_the_focus_unless_tab_inserts() -> None:
    root, area, button = form("x")
    press(root, Key.TAB)
    assert root.focused is button and area.text == "x"
    root, area, button = form("x", tab_inserts=True)
    press(root, Key.END)
    press(root, Key.TAB)
    assert root.focused is area and area.text == "x\t"
    press(root, Key.TAB, SHIFT)  # Shift+Tab still leaves
    assert root.focused is button


def test_keys_that_type_never_navigate_and_escape_is_left_to_others() -> None:
    root, area, _button = form()
    assert press(root, Key.S) and root.focused is area  # S would move a menu's focus
    assert not root.handle_event(KeyPressed(Key.ESCAPE))


def test_the_clipboard_keys_through_the_text_service() -> None:
    service = text_service.install(text_service.MemoryTextService())
    try:
        root, area, _ = form("copy me\nplease")
        press(root, Key.A, CTRL)
        press(root, Key.C, CTRL)
        assert service.clipboard == "copy me\nplease"
        press(root, Key.END, CTRL)
        press(root, Key.V, CTRL)
        assert area.text == "copy me\npleasecopy me\nplease"
        press(root, Key.A, CTRL)
        press(root, Key.X, CTRL)
        assert area.text == "" and service.clipboard == "copy me\npleasecopy me\nplease"
        press(root, Key.Z, CTRL)
        assert area.text == "copy me\npleasecopy me\nplease"
    finally:
        text_service.uninstall(service)


def test_a_read_only_area_selects_and_copies_only() -> None:
    root, area, _ = form("fixed", read_only=True)
    type_text(root, "x")
    press(root, Key.BACKSPACE)
    press(root, Key.RETURN)
    assert area.text == "fixed"
    press(root, Key.A, CTRL)
    assert area.selected_text == "fixed"


def click_at(root, area: TextArea, line: int, column: int, clicks: int = 1) -> None:
    x, y, _h = area.view.caret_rect((line, column))
    left, top, _w, _hh = area._inner()
    top_of = area.view.top_of(line)
    px, py = left + x + 1, top + top_of + y + 5
    for _ in range(clicks):
        root.handle_event(ev.MouseButtonPressed(px, py))
        root.handle_event(ev.MouseButtonReleased(px, py))


def test_click_drag_double_and_triple_click() -> None:
    root, area, button = form("pick a word here\nsecond line")
    button.grab_focus()
    draw(root)
    click_at(root, area, 0, 5)
    assert root.focused is area and area.caret_position == (0, 5)
    x, y, _ = area.view.caret_rect((1, 6))
    left, top, _w, _h = area._inner()
    start = (left + area.view.caret_rect((0, 2))[0] + 1, top + 5)
    root.handle_event(ev.MouseButtonPressed(*start))
    root.handle_event(ev.MouseMoved(left + x + 1, top + area.view.top_of(1) + y + 5))
    root.handle_event(ev.MouseButtonReleased(left + x + 1, top + area.view.top_of(1) + y + 5))
    assert area.selected_text == "ck a word here\nsecond"
    area.double_click_seconds = 10.0
    click_at(root, area, 0, 8, clicks=2)
    assert area.selected_text == "word"
    click_at(root, area, 0, 8, clicks=3)
    assert area.selected_text == "pick a word here\n"


def test_the_wheel_scrolls_and_leaves_what_it_cannot_scroll() -> None:
    root, area, _ = form("\n".join(f"line {i}" for i in range(60)))
    draw(root)
    x, y = area.absolute_position
    assert root.handle_event(ev.MouseMoved(x + 20, y + 20)) or True
    assert area.handle_event(ev.MouseWheel(0, -2))
    assert area.first_visible_line == 6  # 2 notches of 3 lines
    assert area.handle_event(ev.MouseWheel(0, 50))  # back to the top...
    assert area.first_visible_line == 0
    assert not area.handle_event(ev.MouseWheel(0, 1))  # ...then it is left to others


def test_an_ime_composition_shows_at_the_caret_and_the_caret_is_told() -> None:
    service = text_service.install(text_service.MemoryTextService())
    try:
        root, area, button = form("id: ")
        assert service.active
        press(root, Key.END)
        root.handle_event(TextEditing("\u306b\u307b", 2, 0))
        assert area.text == "id: " and area.composition.text == "\u306b\u307b"
        composing = draw(root).read_pixels()
        assert service.rect is not None
        root.handle_event(TextEditing(""))
        root.handle_event(TextTyped("\u65e5\u672c"))
        assert area.text == "id: \u65e5\u672c" and area.composition is None
        assert np.abs(draw(root).read_pixels().astype(int) - composing).max() > 50
        button.grab_focus()
        assert not service.active
    finally:
        text_service.uninstall(service)


def test_a_100000_line_text_lays_out_only_the_lines_in_view() -> None:
    text = "\n".join(f"Line {i}: the quick brown fox jumps over the lazy dog" for i in
                     range(100_000))
    root, area, _ = form(text)
    draw(root)
    assert area.line_count == 100_000
    assert area.view.laid_out < 20
    area.caret = len(text) // 2
    renderer = draw(root)
    before = area.view.laid_out
    type_text(root, "abc")
    draw(root, renderer)
    assert area.view.laid_out - before <= 3  # the line being typed in, once a character
    line = area.caret_position[0]
    assert 49_000 < line < 51_000 and "abc" in area.line(line)
    press(root, Key.END, CTRL)
    draw(root, renderer)
    assert area.first_visible_line > 99_990
    assert area.view.laid_out < 60


@pytest.fixture
def app(gl_context):
    from guikit import Application

    class Screen:
        is_empty = False

        def __init__(self) -> None:
            self.root, self.area, self.button = form()

        def handle_event(self, event) -> None:
            self.root.handle_event(event)

        def update(self, dt: float) -> None:
            pass

        def draw(self, renderer) -> None:
            width, height = renderer.size
            renderer.fill_rect((0, 0, width, height), renderer.theme.background)
            self.root.draw(renderer)

    screen = Screen()
    application = Application("area", (340, 200), headless=True, vsync=False, stack=screen,
                              fixed_step_per_frame=True)
    application.run(frames=1)
    yield application, screen
    application.close()
    gl_context.make_current()


def test_editing_selection_undo_and_clipboard_through_real_sdl_events(app) -> None:
    import sdl2

    application, screen = app
    area = screen.area
    with Driver(application, through_sdl=True) as drive:
        drive.type_text("Ren\u00e9e wrote")
        drive.tap("Return")
        drive.type_text("two lines")
        assert area.text == "Ren\u00e9e wrote\ntwo lines"
        drive.tap("Home", SHIFT)
        drive.tap("Up", SHIFT)
        drive.tap("c", CTRL)
        assert sdl2.SDL_GetClipboardText().decode("utf-8") == "Ren\u00e9e wrote\ntwo lines"
        drive.tap("z", CTRL)
        assert area.text == "Ren\u00e9e wrote\ntwo "
        drive.tap("y", CTRL)
        assert area.text == "Ren\u00e9e wrote\ntwo lines"
        assert sdl2.SDL_SetClipboardText(b"from SDL\nand more") == 0
        drive.tap("End", CTRL)
        drive.tap("v", CTRL)
        assert area.text == "Ren\u00e9e wrote\ntwo linesfrom SDL\nand more"
        drive.send(ev.TextEditing("\u306b", 1, 0))
        assert area.composition.text == "\u306b"
        drive.send(ev.TextEditing(""), ev.TextTyped("\u65e5"))
        assert area.text.endswith("and more\u65e5")
        assert sdl2.SDL_IsTextInputActive()
        drive.tap("Tab")
        assert screen.root.focused is screen.button and not sdl2.SDL_IsTextInputActive()


def test_screen_readers_get_the_lines_in_view() -> None:
    from guikit.accessibility.describe import describe

    root, area, _ = form("\n".join(f"line {i}" for i in range(500)), placeholder="Notes")
    area.handle_event(KeyPressed(Key.END, CTRL))
    draw(root)
    info = describe(area)
    assert info.role == "MULTILINE_TEXT_INPUT" and info.name == "Notes"
    assert "line 499" in info.value and "line 0\n" not in info.value
    assert info.value.count("\n") < 20 and "SET_VALUE" not in info.actions


@pytest.mark.parametrize("kind", ["TextArea", "TextInput"])
def test_the_caret_blinks_on_the_roots_time_and_shows_again_on_a_key(kind) -> None:
    from guikit import TextInput
    from guikit.gui.text_widget import BLINK_OFF, BLINK_ON

    root = VBox()
    button = root.pack(Button("Back"))
    field = root.pack(TextArea("abc") if kind == "TextArea" else TextInput("abc"))
    root.layout()
    assert not field.caret_visible
    field.grab_focus()
    assert field.caret_visible
    draw(root)
    root.root.update(BLINK_ON + 0.01)
    assert not field.caret_visible and field._dirty  # hidden, and redrawn to hide it
    root.root.update(BLINK_OFF)
    assert field.caret_visible
    root.root.update(BLINK_ON + 0.01)
    type_text(root, "d")  # typing shows the caret at once
    assert field.caret_visible and "d" in field.text
    button.grab_focus()  # unfocused, it asks for no more time
    assert not field.caret_visible and not root.root._tickers


def test_a_text_area_dropped_from_its_tree_is_freed_without_a_gc_pass():
    # Its view once held the area's bound methods: a cycle that kept every dropped
    # TextArea (and its tree) alive until the cyclic collector ran (the widget fuzz).
    import gc
    import weakref

    from guikit import Container

    gc.collect()
    gc.disable()
    try:
        root = Container()
        area = root.pack(TextArea("one\ntwo\nthree", size=(200, 80)))
        area.text = "four\nfive"
        refs = [weakref.ref(root), weakref.ref(area)]
        del root, area
        assert [ref() for ref in refs if ref() is not None] == []
    finally:
        gc.enable()


def test_a_placeholder_wider_than_the_box_wraps_inside_it() -> None:
    """On one line, "Notes on this round" ran past the box's clip in a narrow window at a
    text size of 200%; it wraps at words, each line inside the clip, one under another."""
    from guikit.screencheck import ProbeRenderer

    root = VBox(padding=10)
    root.pack(TextArea(size=(120, 90), placeholder="Notes on this round, a few words"))
    root.layout()
    renderer = ProbeRenderer((340, 200))
    renderer.begin_frame(340, 200)
    root.draw(renderer)
    renderer.end_frame()
    lines = [item for item in renderer.drawn if item.kind == "text"]
    assert len(lines) > 1
    assert " ".join(item.text for item in lines) == "Notes on this round, a few words"
    for item in lines:
        x, _y, width, _h = item.rect
        assert item.clip is not None and item.clip[0] <= x
        assert x + width <= item.clip[0] + item.clip[2] + 0.5
    tops = [item.rect[1] for item in lines]
    assert tops == sorted(tops) and len(set(tops)) == len(tops)
