"""Notes for a high score: a TextArea on the Results screen, kept with the row in the saved
table (through merges with another instance's saves), shown on the High Scores screen."""

from __future__ import annotations

import json
from types import SimpleNamespace

import pytest

from demo.game.actions import DEFAULT_KEYS
from demo.game.highscores import NOTES_LENGTH, HighScoreTable, clean_notes, context_path
from demo.game.objective import RoundResult
from guikit import StateStack, TextArea
from guikit.events import Key, KeyPressed, KeyReleased
from guikit.events import TextTyped as Typed
from guikit.input import KeyBindings
from states import HIGHSCORES, RESULTS, register_states


@pytest.fixture
def results(tmp_path):
    context = SimpleNamespace(bindings=KeyBindings(DEFAULT_KEYS),
                              bindings_path=tmp_path / "keys.json", window_size=(1280, 720),
                              last_result=RoundResult(300, 42.0, 3, 11, False))
    stack = StateStack(context)
    register_states(stack)
    stack.push(RESULTS)
    stack.apply_pending_changes()
    return stack, stack.top, context


def tap(stack, key, mods=0):
    stack.handle_event(KeyPressed(key, mods))
    stack.handle_event(KeyReleased(key, mods))


def type_text(stack, text):
    for character in text:
        stack.handle_event(Typed(character))


def saved_rows(context) -> list[dict]:
    return json.loads(context_path(context).read_text())["scores"]


def test_notes_are_asked_for_once_the_score_has_a_name_and_saved_on_leaving(results) -> None:
    stack, state, context = results
    assert isinstance(state.notes, TextArea) and not state.notes.visible
    tap(stack, Key.RETURN)  # the name as it is
    assert state.notes.visible and state.gui.focused is state.buttons["Play again"]
    tap(stack, Key.UP)
    assert state.gui.focused is state.notes
    type_text(stack, "Knot orb first")
    tap(stack, Key.RETURN)  # a new line in the notes, not a button
    type_text(stack, "then the corners")
    assert state.notes.text == "Knot orb first\nthen the corners"
    assert context.last_entry.notes == "Knot orb first\nthen the corners"
    assert "notes" not in saved_rows(context)[0]  # saved when the screen is left
    tap(stack, Key.TAB)  # out of the notes, onto the buttons
    tap(stack, Key.DOWN)
    tap(stack, Key.DOWN)
    assert state.gui.focused is state.buttons["Back to menu"]
    tap(stack, Key.RETURN)
    assert saved_rows(context)[0]["notes"] == "Knot orb first\nthen the corners"
    again = HighScoreTable.load(context_path(context))
    assert again.entries[0].notes == "Knot orb first\nthen the corners"


def test_the_high_scores_screen_shows_the_selected_rows_notes(results) -> None:
    stack, state, context = results
    tap(stack, Key.RETURN)
    state.notes.grab_focus()
    type_text(stack, "a    short\nnote")
    state.buttons["High Scores"].grab_focus()
    tap(stack, Key.RETURN)
    stack.apply_pending_changes()
    scores = stack.top
    assert scores.state_id == HIGHSCORES
    assert scores.notes_label.text == "a short note"
    assert saved_rows(context)[0]["notes"] == "a    short\nnote"


def test_notes_survive_a_merge_with_another_instances_save(tmp_path) -> None:
    path = tmp_path / "highscores.json"
    first = HighScoreTable()
    row = first.entries[first.add("Ada", 500, 30.0, 4)]
    first.save(path)
    other = HighScoreTable.load(path)
    other.add("Bob", 900, 20.0, 6)
    row = first.set_notes(row, "the pedestal route")
    other.save(path)  # another instance saves first: its row, Ada's without notes
    first.save(path)
    merged = HighScoreTable.load(path)
    assert [(e.name, e.notes) for e in merged.entries] == \
        [("Bob", ""), ("Ada", "the pedestal route")]
    assert first.entries[1] is row  # the row keeps its object through the save


def test_bad_notes_in_the_file_drop_that_row_alone(tmp_path) -> None:
    path = tmp_path / "highscores.json"
    path.write_text(json.dumps({"version": 1, "scores": [
        {"name": "Ada", "score": 500, "notes": ["not", "text"]},
        {"name": "Bob", "score": 300, "notes": "fine\r\nnotes\x07"}]}))
    table = HighScoreTable.load(path)
    assert [(e.name, e.notes) for e in table.entries] == [("Bob", "fine\nnotes")]
    assert "scores[0].notes is not text" in table.problems[0]


def test_notes_are_cut_to_their_length_and_cleaned() -> None:
    assert clean_notes("x" * (NOTES_LENGTH + 50)) == "x" * NOTES_LENGTH
    assert clean_notes("tab\tkept \u202e\n") == "tab\tkept"
    table = HighScoreTable()
    row = table.entries[table.add("Ada", 10)]
    with pytest.raises(ValueError, match="not a row of this table"):
        HighScoreTable().set_notes(row, "x")
