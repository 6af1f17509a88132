"""The one-line editing model behind guikit.TextInput: edits, caret, selection, composition."""

from __future__ import annotations

import logging

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from guikit.gui.text_edit import (
    TextEditModel,
    next_word_end,
    previous_word_start,
    single_line,
    word_at,
)

# -- typing and deleting ----------------------------------------------------------------------


def test_typing_goes_in_at_the_caret_and_moves_it() -> None:
    model = TextEditModel("held")
    model.move_to(2)
    assert model.insert("XY")
    assert (model.text, model.caret, model.has_selection) == ("heXYld", 4, False)


def test_typing_replaces_the_selection() -> None:
    model = TextEditModel("hello world")
    model.move_to(6)
    model.end(extend=True)
    assert model.selected_text == "world"
    assert model.insert("there")
    assert (model.text, model.caret) == ("hello there", 11)


def test_backspace_and_delete_by_character() -> None:
    model = TextEditModel("abcd")
    model.move_to(2)
    assert model.delete_backward() and (model.text, model.caret) == ("acd", 1)
    assert model.delete_forward() and (model.text, model.caret) == ("ad", 1)
    model.home()
    assert not model.delete_backward()  # nothing before the start
    model.end()
    assert not model.delete_forward()   # nothing after the end
    assert model.text == "ad"


def test_backspace_and_delete_take_the_selection_only() -> None:
    for delete in (TextEditModel.delete_backward, TextEditModel.delete_forward):
        model = TextEditModel("one two three")
        model.move_to(4)
        model.move_to(7, extend=True)
        assert delete(model)
        assert (model.text, model.caret, model.has_selection) == ("one  three", 4, False)


def test_ctrl_backspace_and_ctrl_delete_take_a_word() -> None:
    model = TextEditModel("one two three")
    model.move_to(7)
    assert model.delete_backward(word=True)
    assert (model.text, model.caret) == ("one  three", 4)
    assert model.delete_forward(word=True)
    assert (model.text, model.caret) == ("one ", 4)


def test_cut_returns_the_selection_and_removes_it() -> None:
    model = TextEditModel("copy me")
    model.select_all()
    assert model.cut() == "copy me"
    assert model.text == ""
    assert model.cut() == ""  # nothing selected: nothing taken


# -- max_length and pasting -------------------------------------------------------------------


def test_max_length_keeps_what_fits() -> None:
    model = TextEditModel("abc", max_length=5)
    assert model.insert("defgh")
    assert (model.text, model.caret) == ("abcde", 5)
    assert not model.insert("z")  # full: refused
    assert model.text == "abcde"


def test_typing_over_a_selection_in_a_full_field_fits() -> None:
    model = TextEditModel("abcde", max_length=5)
    model.move_to(1)
    model.move_to(3, extend=True)
    assert model.insert("WXYZ")  # two selected: room for two
    assert model.text == "aWXde"


def test_the_starting_text_is_cut_to_max_length() -> None:
    assert TextEditModel("abcdef", max_length=3).text == "abc"
    model = TextEditModel("abcdef")
    model.max_length = 2
    assert (model.text, model.caret) == ("ab", 2)


@pytest.mark.parametrize(("pasted", "kept"), [
    ("name\n", "name"),
    ("first line\nsecond line", "first line"),
    ("\r\n\r\nafter blank lines\nmore", "after blank lines"),
    ("tab\there", "tab here"),
    ("bell\x07 gone", "bell gone"),
    ("\u2028", ""),
    ("caf\u00e9 \u6f22\u5b57 \U0001f600", "caf\u00e9 \u6f22\u5b57 \U0001f600"),
])
def test_pasting_keeps_what_fits_on_one_line(pasted: str, kept: str) -> None:
    assert single_line(pasted) == kept
    model = TextEditModel()
    model.insert(pasted)
    assert model.text == kept


def test_a_long_multi_line_paste_keeps_the_first_line_cut_to_max_length() -> None:
    model = TextEditModel("> ", max_length=8)
    model.insert("0123456789\nnext")
    assert model.text == "> 012345"


@pytest.mark.parametrize("bad", [-1, -100])
def test_negative_max_length_is_a_value_error_naming_it(bad: int) -> None:
    with pytest.raises(ValueError, match=str(bad)):
        TextEditModel(max_length=bad)


@pytest.mark.parametrize("bad", [2.5, "3", True])
def test_max_length_of_the_wrong_type_is_a_type_error(bad: object) -> None:
    with pytest.raises(TypeError, match="max_length"):
        TextEditModel(max_length=bad)  # type: ignore[arg-type]


def test_wrong_types_for_text_and_validate() -> None:
    with pytest.raises(TypeError, match="text must be a str"):
        TextEditModel(42)  # type: ignore[arg-type]
    with pytest.raises(TypeError, match="validate"):
        TextEditModel(validate="digits")  # type: ignore[arg-type]
    with pytest.raises(TypeError, match="text must be a str"):
        TextEditModel().set_text(None)  # type: ignore[arg-type]


# -- validate ---------------------------------------------------------------------------------


def test_validate_refuses_an_edit_whole() -> None:
    seen: list[str] = []

    def digits(new: str) -> bool:
        seen.append(new)
        return new.isdigit() or new == ""

    model = TextEditModel("12", validate=digits)
    assert not model.insert("a")
    assert (model.text, model.caret) == ("12", 2)
    assert model.insert("3")
    assert seen == ["12a", "123"]
    model.select_all()
    assert model.delete_backward() and model.text == ""


def test_a_validate_that_raises_refuses_the_edit_and_logs(caplog) -> None:
    def broken(new: str) -> bool:
        raise RuntimeError("validator bug")

    model = TextEditModel("ok", validate=broken)
    with caplog.at_level(logging.ERROR, logger="guikit.gui.text_edit"):
        assert not model.insert("!")
        assert not model.delete_backward()
    assert model.text == "ok"
    assert "validator bug" in caplog.text and "'ok!'" in caplog.text


def test_set_text_is_not_validated_but_is_one_line_and_fitted() -> None:
    model = TextEditModel(validate=lambda new: False, max_length=4)
    assert model.set_text("abcdef\nxyz")
    assert (model.text, model.caret) == ("abcd", 4)
    assert not model.set_text("abcd")


# -- caret movement and selection -------------------------------------------------------------


def test_left_right_home_end_and_shift_extension() -> None:
    model = TextEditModel("abcdef")
    assert model.caret == 6
    model.move_left()
    model.move_left(extend=True)
    model.move_left(extend=True)
    assert (model.selection, model.selected_text) == ((3, 5), "de")
    model.move_left()  # collapses to the start of the selection
    assert (model.caret, model.has_selection) == (3, False)
    model.move_right(extend=True)
    model.move_right()  # collapses to the end
    assert (model.caret, model.has_selection) == (4, False)
    model.home(extend=True)
    assert model.selection == (0, 4) and model.anchor == 4
    model.end(extend=True)
    assert model.selection == (4, 6)
    model.home()
    assert not model.move_left()  # already at the start: nothing changes


def test_ctrl_arrows_move_by_words() -> None:
    text = "Hello, brave  new_world!"
    model = TextEditModel(text)
    model.home()
    stops = []
    while model.move_right(word=True):
        stops.append(model.caret)
    assert stops == [5, 6, 12, 23, 24]
    back = []
    while model.move_left(word=True):
        back.append(model.caret)
    assert back == [23, 14, 7, 5, 0]


def test_word_boundaries() -> None:
    text = "one  two,three"
    assert previous_word_start(text, 5) == 0
    assert next_word_end(text, 3) == 8
    assert word_at(text, 1) == (0, 3)
    assert word_at(text, 3) == (0, 3)      # just past a word: the word
    assert word_at(text, 4) == (3, 5)      # inside the spaces: the spaces
    assert word_at(text, 8) == (8, 9)      # the comma
    assert word_at(text, 14) == (9, 14)    # at the end: the last word
    assert word_at("", 0) == (0, 0)


def test_double_click_selection_and_select_all() -> None:
    model = TextEditModel("pick one word")
    assert model.select_word_at(6)
    assert model.selected_text == "one" and model.caret == 8
    assert model.select_all()
    assert model.selection == (0, 13)
    assert not model.select_all()


# -- composition ------------------------------------------------------------------------------


def test_a_composition_is_shown_at_the_caret_but_is_not_text() -> None:
    model = TextEditModel("ab")
    model.move_to(1)
    assert model.set_composition("\u306b\u307b", 1, 1)
    assert model.text == "ab"
    assert model.display() == ("a\u306b\u307bb", 1, 2)
    assert model.composition.start == 1 and model.composition.length == 1
    assert model.insert("\u65e5\u672c")  # the input method commits
    assert model.composition is None
    assert (model.text, model.caret) == ("a\u65e5\u672cb", 3)


def test_a_composition_replaces_the_selection_on_screen_and_clamps() -> None:
    model = TextEditModel("abcd")
    model.move_to(1)
    model.move_to(3, extend=True)
    model.set_composition("xyz", 10, 10)
    assert model.composition.start == 3 and model.composition.length == 0
    assert model.display() == ("axyzd", 1, 3)
    assert model.set_composition("") and model.composition is None
    assert model.display() == ("abcd", 3, 0)
    assert not model.clear_composition()


# -- properties of every sequence of edits -----------------------------------------------------

_TEXT = st.text(alphabet=st.sampled_from("ab c,.\n\t\u00e9\u6f22\U0001f600"), max_size=12)

_ACTIONS = st.one_of(
    st.tuples(st.just("insert"), _TEXT),
    st.tuples(st.just("backspace"), st.booleans()),
    st.tuples(st.just("delete"), st.booleans()),
    st.tuples(st.just("left"), st.booleans(), st.booleans()),
    st.tuples(st.just("right"), st.booleans(), st.booleans()),
    st.tuples(st.just("home"), st.booleans()),
    st.tuples(st.just("end"), st.booleans()),
    st.tuples(st.just("move"), st.integers(-5, 30), st.booleans()),
    st.tuples(st.just("word"), st.integers(-5, 30)),
    st.tuples(st.just("all")),
    st.tuples(st.just("cut")),
    st.tuples(st.just("compose"), _TEXT, st.integers(-3, 15), st.integers(-3, 15)),
)


def _apply(model: TextEditModel, action: tuple) -> None:
    kind, *args = action
    if kind == "insert":
        model.insert(args[0])
    elif kind == "backspace":
        model.delete_backward(word=args[0])
    elif kind == "delete":
        model.delete_forward(word=args[0])
    elif kind == "left":
        model.move_left(extend=args[0], word=args[1])
    elif kind == "right":
        model.move_right(extend=args[0], word=args[1])
    elif kind == "home":
        model.home(extend=args[0])
    elif kind == "end":
        model.end(extend=args[0])
    elif kind == "move":
        model.move_to(args[0], extend=args[1])
    elif kind == "word":
        model.select_word_at(args[0])
    elif kind == "all":
        model.select_all()
    elif kind == "cut":
        model.cut()
    elif kind == "compose":
        model.set_composition(*args)


@settings(max_examples=300, deadline=None)
@given(start=_TEXT, max_length=st.none() | st.integers(0, 10),
       actions=st.lists(_ACTIONS, max_size=40), refuse=st.sampled_from(["", "x\u00e9"]))
def test_every_edit_sequence_keeps_the_model_consistent(start, max_length, actions,
                                                        refuse) -> None:
    def validate(new: str) -> bool:
        return not any(char in new for char in refuse)

    model = TextEditModel(single_line(start).translate({ord(c): None for c in refuse}),
                          max_length=max_length, validate=validate)
    for action in actions:
        before = model.text
        _apply(model, action)
        text = model.text
        assert 0 <= model.caret <= len(text) and 0 <= model.anchor <= len(text)
        start_sel, end_sel = model.selection
        assert start_sel <= end_sel and model.selected_text == text[start_sel:end_sel]
        assert model.has_selection == (start_sel != end_sel)
        if max_length is not None:
            assert len(text) <= max_length
        assert not any(char in text for char in "\n\r\t")
        if text != before:
            assert validate(text)  # only accepted edits ever land
        composition = model.composition
        if composition is not None:
            assert composition.text and 0 <= composition.start <= len(composition.text)
            assert composition.start + composition.length <= len(composition.text)
            shown, at, length = model.display()
            assert shown[at:at + length] == composition.text


@settings(max_examples=200, deadline=None)
@given(text=st.text(max_size=20), index=st.integers(-3, 25))
def test_word_moves_always_make_progress_and_stay_in_range(text, index) -> None:
    left = previous_word_start(text, index)
    right = next_word_end(text, index)
    clamped = max(0, min(index, len(text)))
    assert 0 <= left <= clamped <= right <= len(text)
    if clamped > 0:
        assert left < clamped
    if clamped < len(text):
        assert right > clamped
    start, end = word_at(text, index)
    assert 0 <= start <= end <= len(text)
    assert (start < end) == bool(text)
