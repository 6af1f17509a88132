"""The Results screen's name entry (a guikit TextInput) on a bare StateStack: what it
keeps, what it refuses, and which presses save, skip or fall through to the buttons."""

from __future__ import annotations

from types import SimpleNamespace

import pytest

from demo.game.actions import DEFAULT_KEYS
from demo.game.highscores import DEFAULT_NAME, HighScoreTable
from demo.game.objective import RoundResult
from guikit import StateStack, TextInput
from guikit.events import (
    ControllerButton,
    ControllerButtonPressed,
    ControllerButtonReleased,
    Key,
    KeyPressed,
    KeyReleased,
)
from guikit.events import TextTyped as Typed
from guikit.input import KeyBindings
from guikit.testing import Driver
from states import HIGHSCORES, RESULTS, register_states
from states.name_field import NameField

DT = 1 / 60


@pytest.fixture
def results(tmp_path):
    context = SimpleNamespace(bindings=KeyBindings(DEFAULT_KEYS),
                              bindings_path=tmp_path / "keys.json", window_size=(1280, 720),
                              last_result=RoundResult(300, 42.0, 3, 11, False))
    stack = StateStack(context)
    register_states(stack)
    stack.push(RESULTS)
    stack.apply_pending_changes()
    return stack, stack.top


def type_text(stack, text):
    for character in text:
        stack.handle_event(Typed(character))


def tap(stack, key):
    stack.handle_event(KeyPressed(key))
    stack.handle_event(KeyReleased(key))


def test_the_field_is_a_focused_text_input_with_the_last_name_selected(results):
    stack, state = results
    assert state.entering_name
    assert isinstance(state.field, TextInput) and state.gui.focused is state.field
    assert state.field.text == DEFAULT_NAME and state.field.selected_text == DEFAULT_NAME
    type_text(stack, "Z")
    assert state.field.text == "Z", "the first character typed replaces the selection"


def test_sixteen_characters_at_most_and_control_characters_refused(results):
    stack, state = results
    type_text(stack, "Ada\x07\x1b\u202e Lovelace, Countess of Lovelace")
    assert state.field.text == "Ada Lovelace, Co"
    tap(stack, Key.BACKSPACE)
    tap(stack, Key.BACKSPACE)
    state.field.handle_event(Typed("x\u200fy"))  # a bidi mark inside one event: refused whole
    assert state.field.text == "Ada Lovelace, "


def test_a_name_of_spaces_is_saved_as_the_default_name(results, tmp_path):
    stack, _state = results
    type_text(stack, "   ")
    tap(stack, Key.RETURN)
    table = HighScoreTable.load(tmp_path / "highscores.json")
    assert [e.name for e in table.entries] == [DEFAULT_NAME]


def test_return_saves_and_its_release_does_not_press_play_again(results, tmp_path):
    stack, state = results
    type_text(stack, "Grace")
    stack.handle_event(KeyPressed(Key.RETURN))
    assert not state.entering_name and state.rank == 0
    assert state.gui.focused is state.buttons["Play again"]
    stack.handle_event(KeyReleased(Key.RETURN))
    stack.update(DT)
    assert stack.top is state, "the release of the saving Return pressed nothing"
    tap(stack, Key.DOWN)
    assert state.gui.focused is state.buttons["High Scores"]
    tap(stack, Key.RETURN)
    stack.update(DT)
    assert [s.state_id for s in stack.states] == [RESULTS, HIGHSCORES]
    assert stack.top.rows[0][1] == "Grace"
    saved = HighScoreTable.load(tmp_path / "highscores.json").entries
    assert [(e.name, e.score, e.orbs) for e in saved] == [("Grace", 300, 3)]


@pytest.mark.parametrize("button, saved", [(ControllerButton.A, True),
                                            (ControllerButton.START, True),
                                            (ControllerButton.B, False)])
def test_a_controller_saves_with_a_or_start_and_skips_with_b(results, tmp_path, button, saved):
    stack, state = results
    type_text(stack, "Pad")
    stack.handle_event(ControllerButtonPressed(button))
    stack.handle_event(ControllerButtonReleased(button))
    stack.update(DT)
    assert stack.top is state and not state.entering_name
    names = [e.name for e in HighScoreTable.load(tmp_path / "highscores.json").entries]
    assert names == (["Pad"] if saved else [])
    assert state.gui.focused is state.buttons["Play again"]


def test_escape_skips_and_keeps_the_table_empty(results, tmp_path):
    stack, state = results
    type_text(stack, "Nobody")
    tap(stack, Key.ESCAPE)
    stack.update(DT)
    assert stack.top is state and not state.entering_name and state.rank is None
    assert not (tmp_path / "highscores.json").exists()


def test_the_field_draws_what_is_typed(tmp_path):
    # Real GL: the name entry's text field shows the typed name (pixels change as it grows).
    from demo import build_app

    app = build_app(headless=True, size=(640, 360), config_dir=tmp_path)
    app.context.last_result = RoundResult(300, 42.0, 3, 11, False)
    with app:
        app.stack.clear()
        app.stack.push(RESULTS)
        app.stack.apply_pending_changes()
        drive = Driver(app)
        drive.step(2)
        field = app.stack.top.field
        x, y = (int(v) for v in field.absolute_position)
        w, h = (int(v) for v in field.size)
        before = drive.frame_pixels()[y:y + h, x:x + w, :3].astype(int)
        drive.type_text("WWWWWWW")
        after = drive.frame_pixels()[y:y + h, x:x + w, :3].astype(int)
        assert field.text == "WWWWWWW"
        assert abs(after - before).max() > 100
        assert isinstance(field, NameField)


def test_the_name_entry_reads_top_down_prompt_field_keys(results):
    """The prompt asks above the field, the keys it takes are said below it."""
    _stack, state = results
    prompt, field, keys = state.prompt_label, state.field, state.keys_label
    assert state.name_box.children == (prompt, field, keys)
    assert prompt.absolute_position[1] + prompt.size[1] <= field.absolute_position[1]
    assert field.absolute_position[1] + field.size[1] <= keys.absolute_position[1]
