"""TextArea's editing model: the chunked line store, edits, moves, selection and grouped undo."""

from __future__ import annotations

import random

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from guikit.gui.text_area_model import CHUNK_LINES, LineStore, TextAreaModel, normalise


class Clock:
    def __init__(self) -> None:
        self.now = 0.0

    def __call__(self) -> float:
        return self.now


def model(text: str = "", **options) -> TextAreaModel:
    return TextAreaModel(text, clock=Clock(), **options)


def type_text(m: TextAreaModel, text: str) -> None:
    for char in text:
        m.insert(char)


def test_the_store_follows_a_plain_list_through_random_edits() -> None:
    rng = random.Random(5)
    lines = [f"line {i}" for i in range(3 * CHUNK_LINES)]
    store = LineStore("\n".join(lines))
    for step in range(600):
        first = rng.randrange(len(lines))
        count = rng.randint(1, min(3 * CHUNK_LINES, len(lines) - first))
        new = [f"{step}.{k}" for k in range(rng.choice([0, 1, 1, 2, 3, CHUNK_LINES + 7]))]
        if not new and count == len(lines):
            new = [""]
        store.replace(first, count, new)
        lines[first:first + count] = new
        text = "\n".join(lines)
        assert store.line_count == len(lines) and store.length == len(text)
        probe = rng.randrange(len(lines))
        assert store.line(probe) == lines[probe]
        index = rng.randint(0, len(text))
        assert store.index_of(store.position(index)) == index
        if step % 50 == 0:
            assert store.text == text
            assert list(store.lines(probe, probe + 40)) == lines[probe:probe + 40]
    assert max(len(chunk) for chunk in store._chunks) <= 2 * CHUNK_LINES


def test_positions_and_indices_agree_at_every_line_break() -> None:
    store = LineStore("ab\n\ncd\n")
    assert [store.position(i) for i in range(8)] == \
        [(0, 0), (0, 1), (0, 2), (1, 0), (2, 0), (2, 1), (2, 2), (3, 0)]
    assert store.index_of((9, 9)) == store.length  # clamped


def test_line_breaks_are_normalised_and_control_characters_dropped() -> None:
    assert normalise("a\r\nb\rc\u2028d\x00e\tf") == "a\nb\nc\nde\tf"
    m = model("one\r\ntwo")
    assert m.line_count == 2 and m.text == "one\ntwo"


def test_typing_deleting_and_newlines() -> None:
    m = model("hello")
    m.move_to((0, 5))
    type_text(m, " world")
    m.insert("\n", kind="newline")
    type_text(m, "second")
    assert m.text == "hello world\nsecond" and m.caret_position == (1, 6)
    m.move_to((1, 0))
    assert m.delete_backward()  # joins the lines
    assert m.text == "hello worldsecond" and m.caret_position == (0, 11)
    assert m.delete_backward(word=True)
    assert m.text == "hello second"
    m.move_to((0, 0))
    assert m.delete_forward(word=True) and m.text == " second"
    m.move_to((0, 7))
    assert not m.delete_forward()


def test_selection_replaced_by_typing_and_across_lines() -> None:
    m = model("first line\nsecond line\nthird")
    m.select(6, 17)  # "line\nsecond"
    assert m.selected_text == "line\nsecond"
    assert m.selection == (6, 17)
    m.insert("X")
    assert m.text == "first X line\nthird" and m.line_count == 2


def test_max_length_counts_line_breaks_and_cuts_pastes() -> None:
    m = model("ab", max_length=5)
    m.move_to((0, 2))
    m.insert("\ncdef", kind="paste")
    assert m.text == "ab\ncd"
    assert not m.insert("z")


def test_read_only_refuses_edits_but_moves_and_selects() -> None:
    m = model("locked", read_only=True)
    assert not m.insert("x") and not m.delete_backward()
    assert m.select_all() and m.selected_text == "locked"
    assert not m.delete_selection()


def test_typing_is_undone_word_by_word_and_redone() -> None:
    m = model()
    type_text(m, "one two three")
    assert m.undo() and m.text == "one two "
    assert m.undo() and m.text == "one "
    assert m.redo() and m.text == "one two "
    assert m.redo() and m.text == "one two three"
    assert not m.redo()


def test_undo_steps_end_at_a_move_a_kind_change_or_a_pause() -> None:
    clock = Clock()
    m = TextAreaModel("", clock=clock)
    type_text(m, "abc")
    m.delete_backward()
    m.delete_backward()  # backspaces group with each other, not with the typing
    type_text(m, "xy")
    clock.now = 5.0  # a pause
    type_text(m, "z")
    m.move_to((0, 0))
    type_text(m, "q")
    assert m.text == "qaxyz"
    expected = ["axyz", "axy", "a", "abc", ""]
    for text in expected:
        assert m.undo()
        assert m.text == text
    assert not m.undo()


def test_a_paste_and_a_newline_are_steps_of_their_own_and_selection_comes_back() -> None:
    m = model("keep this")
    m.select(5, 9)
    m.insert("that\nand more", kind="paste")
    assert m.text == "keep that\nand more"
    m.insert("\n", kind="newline")
    m.undo()
    assert m.text == "keep that\nand more"
    m.undo()
    assert m.text == "keep this" and m.selection == (5, 9) and m.selected_text == "this"


def test_moves_by_character_word_and_document() -> None:
    m = model("ab cd\nef")
    m.move_to((0, 5))
    m.step(1)
    assert m.caret_position == (1, 0)
    m.step(-1)
    assert m.caret_position == (0, 5)
    m.word_step(-1)
    assert m.caret_position == (0, 3)
    m.word_step(1, extend=True)
    assert m.selected_text == "cd"
    m.document_edge(True)
    assert m.caret_position == (1, 2) and not m.has_selection
    m.document_edge(False, extend=True)
    assert m.selected_text == "ab cd\nef"


def test_double_and_triple_click_selections() -> None:
    m = model("say hello there\nnext")
    m.select_word_at((0, 6))
    assert m.selected_text == "hello"
    m.select_line(0)
    assert m.selected_text == "say hello there\n"


def test_a_composition_is_kept_beside_the_text() -> None:
    m = model("ab")
    m.document_edge(True)
    assert m.set_composition("\u306b\u307b", 2, 0)
    assert m.text == "ab" and m.composition.text == "\u306b\u307b"
    m.insert("\u65e5\u672c")
    assert m.text == "ab\u65e5\u672c" and m.composition is None


@pytest.mark.parametrize("lines", [1, CHUNK_LINES + 3])
def test_set_text_forgets_the_history(lines: int) -> None:
    m = model("x")
    type_text(m, "yz")
    assert m.set_text("\n".join(["l"] * lines))
    assert m.line_count == lines and not m.can_undo and m.caret_position == (0, 0)


_EDITS = st.lists(st.tuples(st.sampled_from(["type", "paste", "back", "del", "move", "undo",
                                             "redo", "select"]),
                            st.integers(0, 200), st.sampled_from(["a", " ", "\n", "b\nc", ""])),
                  max_size=40)


@settings(max_examples=150, deadline=None)
@given(_EDITS)
def test_undoing_everything_gives_the_first_text_back(edits) -> None:
    start = "first\nsecond line\n\nlast"
    m = model(start)
    for kind, number, piece in edits:
        if kind == "type":
            m.insert(piece)
        elif kind == "paste":
            m.insert(piece, kind="paste")
        elif kind == "back":
            m.delete_backward(word=number % 2 == 0)
        elif kind == "del":
            m.delete_forward(word=number % 2 == 0)
        elif kind == "move":
            m.move_to_index(number, extend=number % 3 == 0)
        elif kind == "select":
            m.select(number // 2, number)
        elif kind == "undo":
            m.undo()
        else:
            m.redo()
        assert m.store.text == "\n".join(m.store.lines(0, m.line_count))
        assert 0 <= m.caret <= m.store.length
    while m.undo():
        pass
    assert m.text == start
