"""guikit.TextInput driven through the widget tree: typing, keys, focus, clipboard, IME, mouse.

These run with no window: the field's tree carries a MemoryTextService (its
own clipboard and a record of text input on/off). Real SDL and pygame, and
drawing, are in test_text_input_sdl.py and test_text_input_render.py.
"""

from __future__ import annotations

import logging

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from guikit import Button, TextInput, VBox
from guikit import events as ev
from guikit.backends.text_service import MemoryTextService
from guikit.events import Key, KeyMod
from guikit.render.software import SoftwareRenderer
from guikit.testing import Driver

CTRL, SHIFT = KeyMod.LCTRL, KeyMod.LSHIFT


class Form:
    """A name field above an OK button, in a VBox with its own text service."""

    def __init__(self, **options) -> None:
        self.changes: list[str] = []
        self.submitted: list[str] = []
        self.clicked: list[str] = []
        self.box = VBox(spacing=8, padding=10)
        self.service = MemoryTextService()
        self.box.text_service = self.service
        options.setdefault("on_change", self.changes.append)
        options.setdefault("on_submit", self.submitted.append)
        self.field = self.box.pack(TextInput(**options))
        self.button = self.box.pack(Button("OK", on_click=lambda: self.clicked.append("OK")))
        self.box.layout()
        self.drive = Driver(self.box)

    def draw(self, width: int = 400, height: int = 200) -> SoftwareRenderer:
        renderer = SoftwareRenderer()
        renderer.begin_frame(width, height)
        self.box.draw(renderer)
        renderer.end_frame()
        return renderer


# -- typing -----------------------------------------------------------------------------------


def test_typed_text_goes_into_the_focused_field_with_one_change_per_edit() -> None:
    form = Form(placeholder="Your name")
    assert form.box.focused is form.field
    form.drive.type_text("Ada L")
    assert form.field.text == "Ada L"
    assert form.changes == ["A", "Ad", "Ada", "Ada ", "Ada L"]


def test_space_types_and_return_submits_without_activating_anything() -> None:
    form = Form()
    form.drive.type_text("a")
    form.drive.tap("Space")           # the key: consumed, types nothing itself
    form.drive.type_text(" b")        # the text the platform sends for it
    form.drive.tap("Return")
    assert form.field.text == "a b"
    assert form.submitted == ["a b"] and form.clicked == []
    assert form.box.focused is form.field


def test_keys_that_type_do_not_navigate() -> None:
    form = Form()
    for key in ("w", "s", "a", "d", "1"):
        form.drive.tap(key)
    assert form.box.focused is form.field
    assert form.box.handle_event(ev.KeyPressed(Key.S)) is True  # W/S are the book's nav keys


def test_up_down_tab_and_escape_leave_the_field() -> None:
    form = Form()
    form.drive.tap("Down")
    assert form.box.focused is form.button
    form.drive.tap("Up")
    assert form.box.focused is form.field
    form.drive.tap("Tab")
    assert form.box.focused is form.button
    form.drive.tap("Tab", SHIFT)
    assert form.box.focused is form.field
    assert form.field.handle_event(ev.KeyPressed(Key.ESCAPE)) is False
    assert form.field.handle_event(ev.KeyPressed(Key.F5)) is False


# -- editing keys -----------------------------------------------------------------------------


def test_caret_keys_and_shift_selection() -> None:
    form = Form(text="hello world")
    drive, field = form.drive, form.field
    assert field.caret == 11
    drive.tap("Home")
    drive.tap("Right", SHIFT)
    drive.tap("Right", SHIFT)
    assert field.selected_text == "he"
    drive.tap("End", SHIFT)
    assert field.selection == (0, 11)
    drive.tap("Left", CTRL)
    assert (field.caret, field.selected_text) == (6, "")
    drive.tap("Right", CTRL | SHIFT)
    assert field.selected_text == "world"
    drive.tap("Left")
    assert field.caret == 6 and field.selected_text == ""
    assert form.changes == []  # moving edits nothing


def test_backspace_delete_and_word_deletion() -> None:
    form = Form(text="one two three")
    drive, field = form.drive, form.field
    drive.tap("Backspace")
    assert field.text == "one two thre"
    drive.tap("Backspace", CTRL)
    assert field.text == "one two "
    drive.tap("Home")
    drive.tap("Delete")
    assert field.text == "ne two "
    drive.tap("Delete", CTRL)
    assert field.text == " two "
    drive.tap("a", CTRL)
    drive.tap("Delete")
    assert field.text == ""
    assert form.changes == ["one two thre", "one two ", "ne two ", " two ", ""]


def test_ctrl_a_selects_all_and_typing_replaces_it() -> None:
    form = Form(text="old")
    form.drive.tap("a", CTRL)
    assert form.field.selection == (0, 3)
    form.drive.type_text("n")
    assert form.field.text == "n"


def test_held_keys_repeat_through_sdl_repeat_presses() -> None:
    form = Form(text="abcdef")
    for _ in range(3):
        form.box.handle_event(ev.KeyPressed(Key.BACKSPACE, repeat=True))
    assert form.field.text == "abc"
    form.box.handle_event(ev.KeyPressed(Key.RETURN, repeat=True))
    assert form.submitted == []  # a held Return submits once, on its first press


# -- clipboard --------------------------------------------------------------------------------


def test_copy_cut_and_paste_through_the_trees_clipboard() -> None:
    form = Form(text="copy this")
    drive, field, service = form.drive, form.field, form.service
    drive.tap("Left", CTRL | SHIFT)
    drive.tap("c", CTRL)
    assert service.clipboard == "this" and field.text == "copy this"
    drive.tap("x", CTRL)
    assert service.clipboard == "this" and field.text == "copy "
    drive.tap("v", CTRL)
    drive.tap("v", CTRL)
    assert field.text == "copy thisthis"
    drive.tap("Home")
    drive.tap("End", SHIFT)
    drive.tap("Insert", CTRL)          # the other copy
    drive.tap("Delete", SHIFT)         # the other cut
    assert service.clipboard == "copy thisthis" and field.text == ""
    drive.tap("Insert", SHIFT)         # the other paste
    assert field.text == "copy thisthis"


def test_pasting_keeps_what_fits_on_one_line() -> None:
    form = Form(text="> ", max_length=10)
    form.service.clipboard = "first line is long\nsecond"
    form.drive.tap("v", CTRL)
    assert form.field.text == "> first li"
    assert form.changes == ["> first li"]
    form.drive.tap("v", CTRL)  # full: nothing fits, nothing changes
    assert form.changes == ["> first li"]


def test_copying_nothing_leaves_the_clipboard_alone() -> None:
    form = Form(text="abc")
    form.service.clipboard = "kept"
    form.drive.tap("c", CTRL)
    form.drive.tap("x", CTRL)
    assert form.service.clipboard == "kept" and form.field.text == "abc"


def test_a_failing_clipboard_is_logged_and_the_field_goes_on(caplog) -> None:
    class BrokenClipboard(MemoryTextService):
        def get_clipboard(self) -> str:
            raise OSError("no clipboard owner")

    form = Form(text="ok")
    form.box.text_service = BrokenClipboard()
    with caplog.at_level(logging.ERROR, logger="guikit.gui.text_input"):
        form.drive.tap("v", CTRL)
    assert "no clipboard owner" in caplog.text
    form.drive.type_text("!")
    assert form.field.text == "ok!"


# -- focus and the platform's text input -----------------------------------------------------


def test_focus_starts_text_input_and_losing_it_stops_it() -> None:
    form = Form()
    assert form.service.active
    form.drive.tap("Down")
    assert not form.service.active
    form.drive.tap("Up")
    assert form.service.active


def test_the_caret_rectangle_goes_to_the_input_method_when_drawn() -> None:
    form = Form(text="abc")
    form.draw()
    x, y, width, height = form.service.rect
    fx, fy = form.field.absolute_position
    fw, fh = form.field.size
    assert fx + 10 < x < fx + fw / 2 and fy < y and y + height < fy + fh
    assert width == 2 and height >= 16
    form.drive.tap("Home")
    form.draw()
    assert form.service.rect[0] < x  # it follows the caret


def test_text_is_only_taken_while_focused() -> None:
    form = Form()
    form.drive.tap("Down")
    form.drive.type_text("lost")
    assert form.field.text == ""
    assert form.field.handle_event(ev.TextTyped("x")) is False


# -- IME composition --------------------------------------------------------------------------


def test_a_composition_is_shown_but_not_text_until_committed() -> None:
    form = Form(text="A")
    drive, field = form.drive, form.field
    drive.send(ev.TextEditing("\u306b", 1, 0))
    drive.send(ev.TextEditing("\u306b\u307b", 2, 0))
    assert field.text == "A" and field.composition.text == "\u306b\u307b"
    assert field.model.display() == ("A\u306b\u307b", 1, 2)
    drive.tap("Backspace")  # the input method's own key while composing
    assert field.text == "A" and form.changes == []
    drive.send(ev.TextEditing(""), ev.TextTyped("\u65e5\u672c"))
    assert field.text == "A\u65e5\u672c" and field.composition is None
    assert form.changes == ["A\u65e5\u672c"]


def test_losing_focus_drops_the_composition() -> None:
    form = Form()
    form.drive.send(ev.TextEditing("\u6f22"))
    form.drive.tap("Down")
    assert form.field.composition is None and form.field.text == ""


# -- validate, limits and bad input -----------------------------------------------------------


def test_validate_refuses_edits_and_a_raising_one_is_logged(caplog) -> None:
    form = Form(validate=lambda new: new.isdigit() or new == "")
    form.drive.type_text("12a3")
    assert form.field.text == "123" and form.changes == ["1", "12", "123"]

    def broken(new: str) -> bool:
        raise ZeroDivisionError("bad validator")

    form.field.validate = broken
    with caplog.at_level(logging.ERROR, logger="guikit.gui.text_edit"):
        form.drive.type_text("4")
        form.drive.tap("Backspace")
    assert form.field.text == "123" and "bad validator" in caplog.text


def test_max_length_in_characters() -> None:
    form = Form(max_length=3)
    form.drive.type_text("\u6f22\u5b57\U0001f600\u00e9")
    assert form.field.text == "\u6f22\u5b57\U0001f600"
    form.field.max_length = 1
    assert form.field.text == "\u6f22" and form.changes[-1] == "\u6f22"


@pytest.mark.parametrize(("options", "error", "message"), [
    ({"text": 5}, TypeError, "text must be a str"),
    ({"placeholder": None}, TypeError, "placeholder must be a str"),
    ({"max_length": "8"}, TypeError, "max_length must be an int"),
    ({"max_length": -3}, ValueError, "-3"),
    ({"validate": 1}, TypeError, "validate must be callable"),
    ({"on_change": "print"}, TypeError, "on_change must be callable"),
    ({"on_submit": 0}, TypeError, "on_submit must be callable"),
])
def test_bad_arguments(options, error, message) -> None:
    with pytest.raises(error, match=message):
        TextInput(**options)


def test_setting_text_by_code_is_one_line_and_calls_on_change_once() -> None:
    form = Form(max_length=5)
    form.field.text = "abcdefg\nh"
    form.field.text = "abcde"
    assert form.field.text == "abcde" and form.changes == ["abcde"]
    with pytest.raises(TypeError, match="text must be a str"):
        form.field.text = None


# -- disabled ---------------------------------------------------------------------------------


def test_a_disabled_field_takes_no_focus_and_no_input() -> None:
    form = Form(text="fixed")
    form.field.enabled = False
    form.box.layout()
    assert form.box.focused is not form.field
    assert not form.service.active
    assert form.field.handle_event(ev.TextTyped("x")) is False
    x, y = form.field.absolute_position
    form.drive.click(x + 20, y + 10)
    assert form.field.text == "fixed" and form.box.focused is not form.field


# -- mouse ------------------------------------------------------------------------------------


def _x_of(form: Form, index: int) -> float:
    """Window x of the caret position `index` (the field drawn first)."""
    form.draw()
    field = form.field
    text = field.text
    font = field.layout_theme.style_for(field).font
    size = field.layout_theme.style_for(field).text_size
    left = field.absolute_position[0] + field.layout_theme.style_for(field).padding[0]
    return left - field.scroll + font.measure(text[:index], size)[0]


def test_click_places_the_caret_and_drag_selects() -> None:
    form = Form(text="drag over me")
    field = form.field
    form.drive.tap("Down")  # focus elsewhere: the click brings it back
    y = field.absolute_position[1] + field.size[1] / 2
    form.drive.click(_x_of(form, 5) + 1, y)
    assert form.box.focused is field and field.caret == 5
    box = form.box
    box.handle_event(ev.MouseButtonPressed(_x_of(form, 0), y))
    box.handle_event(ev.MouseMoved(_x_of(form, 4) - 1, y))
    box.handle_event(ev.MouseMoved(_x_of(form, 9), y + 200))  # off the field: still dragging
    box.handle_event(ev.MouseButtonReleased(_x_of(form, 9), y + 200))
    assert field.selected_text == "drag over"
    box.handle_event(ev.MouseMoved(_x_of(form, 2), y))  # released: no more selecting
    assert field.selected_text == "drag over"


def test_double_click_selects_a_word_and_triple_click_everything() -> None:
    form = Form(text="pick one word")
    field = form.field
    x, y = _x_of(form, 6), field.absolute_position[1] + 12
    form.drive.click(x, y)
    form.drive.click(x, y)
    assert field.selected_text == "one"
    form.drive.click(x, y)
    assert field.selection == (0, 13)


def test_slow_clicks_are_not_a_double_click() -> None:
    form = Form(text="pick one word")
    field = form.field
    field.double_click_seconds = 0.0
    x, y = _x_of(form, 6), field.absolute_position[1] + 12
    form.drive.click(x, y)
    form.drive.click(x, y)
    assert field.selected_text == "" and field.caret == 6


def test_shift_click_extends_the_selection() -> None:
    form = Form(text="shift click")
    field = form.field
    y = field.absolute_position[1] + 12
    form.drive.tap("Home")
    form.drive.press("Left Shift")
    form.drive.click(_x_of(form, 5), y)
    form.drive.release("Left Shift")
    assert field.selected_text == "shift"


# -- scrolling --------------------------------------------------------------------------------


def test_long_text_scrolls_to_keep_the_caret_in_view() -> None:
    form = Form(text="")
    form.drive.type_text("a fairly long name that does not fit in the field at all")
    form.draw()
    field = form.field
    assert field.scroll > 100
    caret_x = field.caret_rect()[0]
    fx, fw = field.absolute_position[0], field.size[0]
    assert fx < caret_x < fx + fw
    form.drive.tap("Home")
    form.draw()
    assert field.scroll == 0
    form.drive.tap("End")
    form.drive.tap("a", CTRL)
    form.drive.tap("Backspace")
    form.draw()
    assert field.scroll == 0


# -- caret offsets ----------------------------------------------------------------------------


@settings(max_examples=150, deadline=None)
@given(text=st.text(alphabet=st.sampled_from("AVTo. ifl\u00e9\u1ec7\u6f22\U0001f600\x00W"),
                    max_size=14), size=st.sampled_from([9, 18, 31]))
def test_caret_offsets_are_the_pen_before_every_cluster(text: str, size: int) -> None:
    from guikit.text.font import default_font

    font = default_font()
    offsets = font.caret_offsets(text, size)
    shaped = font.shape(text, size)
    # The pen before each cluster, as HarfBuzz placed the glyphs (left-to-right text).
    pens: dict[int, float] = {}
    pen = 0.0
    for glyph in shaped.glyphs:
        pens.setdefault(glyph.cluster, pen)
        pen += glyph.advance
    pens[len(text)] = pen
    starts = sorted(pens)
    for index, offset in enumerate(offsets):
        start = max(s for s in starts if s <= index)  # inside a cluster: its start
        assert offset == pytest.approx(pens[start], abs=1e-6), (text, index)
    assert offsets == sorted(offsets) and offsets[0] == 0


# -- ownership --------------------------------------------------------------------------------


def test_callbacks_do_not_keep_their_screen_alive_and_a_tree_frees_without_gc() -> None:
    import gc
    import weakref

    class NameScreen:
        def __init__(self) -> None:
            self.box = VBox()
            self.field = self.box.pack(TextInput(on_change=self.changed, on_submit=self.done,
                                                 validate=self.check))
            self.seen: list[str] = []

        def changed(self, text: str) -> None:
            self.seen.append(text)

        def done(self, text: str) -> None:
            self.seen.append("submit")

        def check(self, text: str) -> bool:
            return "!" not in text

    screen = NameScreen()
    Driver(screen.box).type_text("a!b")
    assert screen.seen == ["a", "ab"]
    field = weakref.ref(screen.field)
    gone = weakref.ref(screen)
    gc.disable()
    try:
        del screen
        assert gone() is None and field() is None  # freed by reference counting alone
    finally:
        gc.enable()


def test_text_size_and_font_are_checked_and_re_lay_the_field_out() -> None:
    form = Form()
    height = form.field.size[1]
    form.field.text_size = 30
    form.box.layout()
    assert form.field.size[1] > height
    with pytest.raises(ValueError, match="5000"):
        form.field.text_size = 5000
    with pytest.raises(TypeError, match="text_size"):
        form.field.text_size = "big"


# -- retained drawing -------------------------------------------------------------------------


def test_events_that_change_nothing_redraw_nothing() -> None:
    form = Form(text="full", max_length=4)
    renderer = SoftwareRenderer()
    for _ in range(2):
        renderer.begin_frame(400, 200)
        form.box.draw(renderer)
        renderer.end_frame()
    version = renderer.version
    assert renderer.stats.skipped == 1  # the second, unchanged frame was not drawn again
    form.drive.tap("End")             # already there
    form.drive.type_text("x")         # refused: full
    form.drive.tap("Delete")          # nothing after the caret
    assert not form.field.is_dirty
    renderer.begin_frame(400, 200)
    form.box.draw(renderer)
    renderer.end_frame()
    assert renderer.version == version and renderer.stats.skipped == 1
    form.drive.tap("Left")
    assert form.field.is_dirty
    renderer.begin_frame(400, 200)
    form.box.draw(renderer)
    renderer.end_frame()
    assert renderer.version == version + 1


# -- gamepad and pointer ----------------------------------------------------------------------


def test_a_controllers_accept_submits_and_navigation_still_leaves() -> None:
    from guikit.events import ControllerButton

    form = Form(text="pad")
    form.drive.send(ev.ControllerButtonPressed(ControllerButton.A),
                    ev.ControllerButtonReleased(ControllerButton.A))
    assert form.submitted == ["pad"] and not form.field.is_active
    form.drive.send(ev.ControllerButtonPressed(ControllerButton.DPAD_DOWN),
                    ev.ControllerButtonReleased(ControllerButton.DPAD_DOWN))
    assert form.box.focused is form.button


def test_hovering_another_widget_does_not_take_the_focus_from_a_field() -> None:
    form = Form()
    bx, by = form.button.absolute_position
    form.drive.move_mouse(bx + 5, by + 5)
    assert form.box.focused is form.field and form.service.active
    assert form.button.hovered  # highlighted all the same
    form.drive.type_text("still here")
    assert form.field.text == "still here"


# -- any sequence of input --------------------------------------------------------------------

_KEYS = st.sampled_from([Key.LEFT, Key.RIGHT, Key.HOME, Key.END, Key.BACKSPACE, Key.DELETE,
                         Key.INSERT, Key.RETURN, Key.SPACE, Key.A, Key.C, Key.X, Key.V, Key.W,
                         Key.UP, Key.DOWN, Key.TAB, Key.ESCAPE, Key.LSHIFT, Key.KP_5, Key.F1])
_MODS = st.sampled_from([0, int(SHIFT), int(CTRL), int(CTRL | SHIFT), int(KeyMod.LALT)])
_EVENTS = st.one_of(
    st.builds(ev.KeyPressed, _KEYS, _MODS, st.booleans()),
    st.builds(ev.KeyReleased, _KEYS, _MODS),
    st.builds(ev.TextTyped, st.text(max_size=4)),
    st.builds(ev.TextEditing, st.text(max_size=4), st.integers(-2, 6), st.integers(-2, 6)),
    st.builds(ev.MouseButtonPressed, st.floats(-50, 500), st.floats(0, 60)),
    st.builds(ev.MouseMoved, st.floats(-50, 500), st.floats(0, 60)),
    st.builds(ev.MouseButtonReleased, st.floats(-50, 500), st.floats(0, 60)),
)


@settings(max_examples=120, deadline=None)
@given(events=st.lists(_EVENTS, max_size=40), max_length=st.none() | st.integers(0, 8))
def test_any_input_keeps_the_field_consistent(events, max_length) -> None:
    form = Form(text="start here"[: max_length or None], max_length=max_length)
    field = form.field
    for event in events:
        before = field.text
        changes = len(form.changes)
        consumed = form.field.handle_event(event) if form.box.focused is field else None
        if consumed is None:
            form.box.handle_event(event)
        text = field.text
        assert 0 <= field.caret <= len(text)
        assert max_length is None or len(text) <= max_length
        assert "\n" not in text and "\r" not in text
        assert len(form.changes) == changes + (text != before)
        if isinstance(event, ev.KeyPressed) and event.key in (Key.UP, Key.DOWN, Key.TAB,
                                                               Key.ESCAPE, Key.F1):
            assert consumed in (None, False)
    form.draw()
    assert field.scroll >= 0


# -- the theme section ------------------------------------------------------------------------


def test_the_text_input_section_is_read_and_checked() -> None:
    from guikit.gui.text_input import TextInputStyle
    from guikit.theme import Theme, ThemeError

    theme = Theme.from_toml('[text_input]\ncaret = "#ff0000"\ncaret_width = 3\n'
                            'padding = [4, 2]\n[text_input.focused]\nfill = "#00ff00"\n')
    style = theme.style(TextInputStyle)
    assert style.caret == (1.0, 0.0, 0.0, 1.0) and style.caret_width == 3
    assert style.padding == (4, 2) and set(style.skins) >= {"normal", "focused"}
    with pytest.raises(ThemeError, match=r"text_input\.caret_width = 99"):
        Theme.from_toml("[text_input]\ncaret_width = 99\n").style(TextInputStyle)
    with pytest.raises(ThemeError, match=r"text_input\.carret.*unknown key"):
        Theme.from_toml('[text_input]\ncarret = "#fff"\n').style(TextInputStyle)
    for name in ("default", "light"):  # both bundled themes give every state
        assert set(Theme.builtin(name).style(TextInputStyle).skins) == {
            "normal", "focused", "disabled"}


def test_a_field_focused_before_its_windows_service_starts_text_input_there_when_drawn() -> None:
    from guikit.backends import text_service

    box = VBox()
    field = box.pack(TextInput())  # focused now, with no service installed
    later = text_service.install(MemoryTextService())
    try:
        assert not later.active
        renderer = SoftwareRenderer()
        renderer.begin_frame(300, 100)
        box.draw(renderer)
        renderer.end_frame()
        assert later.active and later.rect is not None
        field.enabled = False
        assert not later.active
    finally:
        text_service.uninstall(later)


def test_built_disabled_and_with_a_tooltip() -> None:
    from guikit.gui.tooltip import tooltip_of

    box = VBox()
    field = box.pack(TextInput("x", enabled=False, tooltip="Your name, as others see it"))
    other = box.pack(Button("OK"))
    assert box.focused is other and not field.enabled
    assert tooltip_of(field) == (field, "Your name, as others see it")
