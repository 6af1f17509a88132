"""The demo's states on a bare StateStack, with no window: the logic of each screen."""

from __future__ import annotations

import gc
import json
import weakref
from types import SimpleNamespace

import numpy as np
import pytest

from demo.game.actions import DEFAULT_KEYS, Action, bindings_path, load_bindings
from guikit import StateStack
from guikit.events import (
    ControllerButton,
    ControllerButtonPressed,
    ControllerButtonReleased,
    Key,
    KeyPressed,
    KeyReleased,
    MouseButtonReleased,
    MouseMoved,
)
from guikit.input import KeyBindings
from states import (
    GAME,
    HIGHSCORES,
    INTRO,
    LOADOUT,
    MENU,
    PAUSE,
    SETTINGS,
    STATE_IDS,
    TITLE,
    register_states,
)
from states.menu import MENU_ITEMS, QUIT_NO, QUIT_TITLE, QUIT_YES
from states.settings import WAITING_TEXT
from states.title import BLINK_SECONDS

DT = 1 / 60


@pytest.fixture
def context(tmp_path):
    return SimpleNamespace(bindings=KeyBindings(DEFAULT_KEYS),
                           bindings_path=tmp_path / "keys.json", window_size=(1280, 720))


def make_stack(context, *ids):
    stack = StateStack(context)
    register_states(stack)
    for state_id in ids:
        stack.push(state_id)
    stack.apply_pending_changes()
    return stack


def tap(stack, key):
    stack.handle_event(KeyPressed(key))
    stack.handle_event(KeyReleased(key))


def ids(stack):
    return [state.state_id for state in stack.states]


def test_all_five_ids_are_registered(context):
    assert make_stack(context).registered_ids == STATE_IDS


def test_actions_are_listed_in_the_issue_order():
    labels = [action.label for action in KeyBindings(DEFAULT_KEYS).actions]
    assert labels == ["Move Forward", "Move Back", "Move Left", "Move Right", "Move Up",
                      "Move Down", "Next AO Mode", "Debug View", "Pause Lights", "Toggle Panel"]
    assert DEFAULT_KEYS[Action.MOVE_FORWARD] is Key.W
    assert DEFAULT_KEYS[Action.TOGGLE_PANEL] is Key.TAB


# -- title -------------------------------------------------------------------------------------


def test_title_blinks_every_half_second(context):
    stack = make_stack(context, TITLE)
    title = stack.top
    seen = []
    for _ in range(round(2 * BLINK_SECONDS / DT)):
        stack.update(DT)
        seen.append(title.show_prompt)
    half = round(BLINK_SECONDS / DT)
    assert all(seen[: half - 1]) and not any(seen[half:2 * half - 1])


def test_title_leaves_for_the_menu_on_a_key_release_only(context):
    stack = make_stack(context, TITLE)
    stack.handle_event(KeyPressed(Key.A))
    assert ids(stack) == [TITLE]
    stack.handle_event(KeyReleased(Key.A))
    assert ids(stack) == [MENU]


def test_title_leaves_for_the_menu_on_a_controller_button(context):
    # A player with only a gamepad must get past the title screen.
    from guikit.events import ControllerButton, ControllerButtonPressed, ControllerButtonReleased

    stack = make_stack(context, TITLE)
    stack.handle_event(ControllerButtonPressed(ControllerButton.A))
    assert ids(stack) == [TITLE]
    stack.handle_event(ControllerButtonReleased(ControllerButton.A))
    assert ids(stack) == [MENU]


def test_title_leaves_for_the_menu_on_a_click(context):
    stack = make_stack(context, TITLE)
    stack.handle_event(MouseButtonReleased(10, 10))
    assert ids(stack) == [MENU]


# -- menu --------------------------------------------------------------------------------------


def test_menu_buttons_in_order_and_play(context):
    stack = make_stack(context, MENU)
    menu = stack.top
    assert [b.text for b in menu.container.children] == list(MENU_ITEMS)
    assert MENU_ITEMS == ("Play", "High Scores", "Settings", "How to Play", "Exit")
    assert menu.container.selected is menu.buttons["Play"]
    tap(stack, Key.RETURN)
    assert ids(stack) == [LOADOUT]
    tap(stack, Key.RETURN)  # Start, focused first
    assert ids(stack) == [INTRO]  # before the first round of the session
    tap(stack, Key.ESCAPE)
    stack.update(DT)
    assert ids(stack) == [GAME]
    stack = make_stack(context, MENU)
    tap(stack, Key.RETURN)
    tap(stack, Key.RETURN)  # Start
    assert ids(stack) == [GAME]  # and only then


def test_menu_high_scores_pushes_the_table_and_back_returns(context):
    stack = make_stack(context, MENU)
    tap(stack, Key.DOWN)
    tap(stack, Key.RETURN)
    assert ids(stack) == [MENU, HIGHSCORES]
    tap(stack, Key.ESCAPE)
    stack.update(DT)
    assert ids(stack) == [MENU]


def test_menu_settings_then_exit_asks_then_empties_the_stack(context):
    stack = make_stack(context, MENU)
    tap(stack, Key.DOWN)
    tap(stack, Key.DOWN)
    tap(stack, Key.RETURN)
    assert ids(stack) == [MENU, SETTINGS]
    stack.pop()
    stack.update(DT)
    tap(stack, Key.S)  # past How to Play
    tap(stack, Key.S)
    tap(stack, Key.RETURN)
    menu = stack.top
    assert ids(stack) == [MENU] and menu.dialog_open
    assert menu.dialog.title == QUIT_TITLE and menu.dialog.labels == (QUIT_YES, QUIT_NO)
    assert menu.dialog.buttons[1].is_selected, "the focus starts on the harmless Cancel"
    tap(stack, Key.RETURN)
    assert ids(stack) == [MENU] and not menu.dialog_open, "a double Return must not quit"
    tap(stack, Key.RETURN)  # Exit again
    tap(stack, Key.LEFT)  # to Quit
    tap(stack, Key.RETURN)
    assert stack.is_empty


@pytest.mark.parametrize("cancel", ["escape", "b", "cancel-button"])
def test_the_quit_question_cancels_by_escape_b_or_its_button(context, cancel):
    stack = make_stack(context, MENU)
    menu = stack.top
    for _ in range(MENU_ITEMS.index("Exit")):
        tap(stack, Key.DOWN)
    assert menu.container.selected is menu.buttons["Exit"]
    tap(stack, Key.RETURN)
    assert menu.dialog_open
    tap(stack, Key.DOWN)  # the dialog holds the focus: the menu does not move
    assert menu.container.selected is menu.buttons["Exit"]
    if cancel == "escape":
        tap(stack, Key.ESCAPE)
    elif cancel == "b":
        stack.handle_event(ControllerButtonPressed(ControllerButton.B))
        stack.handle_event(ControllerButtonReleased(ControllerButton.B))
    else:
        tap(stack, Key.RETURN)  # Cancel, which has the focus
    stack.update(DT)
    assert ids(stack) == [MENU] and not menu.dialog_open
    assert menu.container.selected is menu.buttons["Exit"]
    tap(stack, Key.UP)
    assert menu.container.selected is menu.buttons["How to Play"], "the menu has its keys back"


def test_menu_works_with_the_mouse(context):
    stack = make_stack(context, MENU)
    settings = stack.top.buttons["Settings"]
    x, y = settings.absolute_position
    w, h = settings.size
    stack.handle_event(MouseMoved(x + w / 2, y + h / 2))
    assert stack.top.container.selected is settings
    from guikit.events import MouseButtonPressed

    stack.handle_event(MouseButtonPressed(x + w / 2, y + h / 2))
    stack.handle_event(MouseButtonReleased(x + w / 2, y + h / 2))
    assert ids(stack) == [MENU, SETTINGS]


def test_menu_stops_events_from_reaching_states_below(context):
    stack = make_stack(context, GAME, MENU)
    stack.handle_event(KeyPressed(Key.W))
    assert stack.states[0].keys_down == set()


def test_a_popped_menu_is_freed_without_the_cycle_collector(context):
    stack = make_stack(context, MENU)
    menu_ref = weakref.ref(stack.top)
    gc.disable()
    try:
        tap(stack, Key.RETURN)  # Play: pop the menu, which fades out over the game
        assert menu_ref() is not None and stack.transition is not None
        stack.update(1.0)  # the fade ends: the menu is destroyed and dropped
        assert menu_ref() is None
    finally:
        gc.enable()


@pytest.mark.parametrize("state_id", STATE_IDS)
def test_every_state_is_freed_on_pop_without_the_cycle_collector(context, state_id):
    stack = make_stack(context, GAME, state_id)
    state_ref = weakref.ref(stack.top)
    gc.collect()
    gc.disable()
    try:
        stack.pop()
        stack.apply_pending_changes()
        assert state_ref() is None
    finally:
        gc.enable()


# -- settings ----------------------------------------------------------------------------------


def settings_stack(context):
    stack = make_stack(context, MENU, SETTINGS)
    return stack, stack.top


def test_settings_lists_every_action_then_reset_and_back(context):
    _, settings = settings_stack(context)
    assert settings.tabs.titles == ("Controls", "Graphics", "Audio", "Accessibility")
    assert settings.tabs.selected_index == 0
    rows = settings.container.children[1:]  # under the heading row
    assert [row.children[0].text for row in rows] == [a.label for a in context.bindings.actions]
    assert [row.children[0] for row in rows] == list(settings.binding_buttons.values())
    assert (settings.reset_button.text, settings.back_button.text) == ("Reset to defaults", "Back")
    assert settings.root.focused is settings.binding_buttons[Action.MOVE_FORWARD]
    assert all(settings.binding_buttons[a].toggle for a in context.bindings.actions)
    assert settings.key_labels[Action.MOVE_LEFT].text == "A"
    assert settings.key_labels[Action.TOGGLE_PANEL].text == "Tab"


def test_rebinding_waits_for_the_next_key_release_and_saves(context):
    stack, settings = settings_stack(context)
    tap(stack, Key.RETURN)  # activate Move Forward
    assert settings.waiting_action is Action.MOVE_FORWARD
    assert settings.key_labels[Action.MOVE_FORWARD].text == WAITING_TEXT
    stack.handle_event(KeyPressed(Key.J))
    assert settings.waiting_action is Action.MOVE_FORWARD  # a press is not enough
    stack.handle_event(KeyReleased(Key.J))
    assert settings.waiting_action is None
    assert context.bindings.key_for(Action.MOVE_FORWARD) is Key.J
    assert settings.key_labels[Action.MOVE_FORWARD].text == "J"
    assert settings.notice == "Move Forward is now on J"
    saved = json.loads(context.bindings_path.read_text())
    assert saved["bindings"]["MOVE_FORWARD"]["keys"] == ["J"]


def test_escape_while_waiting_cancels_and_keeps_the_old_key(context):
    stack, settings = settings_stack(context)
    tap(stack, Key.RETURN)
    tap(stack, Key.ESCAPE)
    assert settings.waiting_action is None
    assert context.bindings.key_for(Action.MOVE_FORWARD) is Key.W
    assert settings.key_labels[Action.MOVE_FORWARD].text == "W"
    assert settings.notice == "Move Forward stays on W"
    assert ids(stack) == [MENU, SETTINGS]  # the Escape did not also leave the screen
    assert not context.bindings_path.exists()  # nothing changed, nothing written


def test_binding_a_taken_key_swaps_and_says_so(context):
    stack, settings = settings_stack(context)
    for _ in range(3):
        tap(stack, Key.DOWN)  # Move Right
    tap(stack, Key.RETURN)
    tap(stack, Key.A)  # Move Left's key
    assert context.bindings.key_for(Action.MOVE_RIGHT) is Key.A
    assert context.bindings.key_for(Action.MOVE_LEFT) is Key.D
    assert settings.notice == "Move Left is now on D"
    assert settings.key_labels[Action.MOVE_LEFT].text == "D"
    assert settings.key_labels[Action.MOVE_RIGHT].text == "A"


def test_reset_to_defaults_and_back(context):
    stack, settings = settings_stack(context)
    context.bindings.assign(Action.MOVE_UP, Key.SPACE)
    for _ in range(len(context.bindings.actions)):
        tap(stack, Key.DOWN)
    assert settings.root.focused is settings.reset_button
    tap(stack, Key.RETURN)
    assert context.bindings == KeyBindings(DEFAULT_KEYS)
    assert json.loads(context.bindings_path.read_text())["bindings"]["MOVE_UP"]["keys"] == ["E"]
    tap(stack, Key.RIGHT)  # Back sits beside Reset
    assert settings.root.focused is settings.back_button
    tap(stack, Key.RETURN)
    assert ids(stack) == [MENU]


def test_a_click_on_the_waiting_button_cancels(context):
    stack, settings = settings_stack(context)
    button = settings.binding_buttons[Action.MOVE_BACK]
    x, y = button.absolute_position
    centre = (x + 10, y + 10)
    from guikit.events import MouseButtonPressed

    stack.handle_event(MouseMoved(*centre))
    stack.handle_event(MouseButtonPressed(*centre))
    stack.handle_event(MouseButtonReleased(*centre))
    assert settings.waiting_action is Action.MOVE_BACK
    stack.handle_event(MouseButtonPressed(*centre))
    stack.handle_event(MouseButtonReleased(*centre))
    assert settings.waiting_action is None
    assert settings.key_labels[Action.MOVE_BACK].text == "S"
    assert settings.notice == "Move Back stays on S"


def test_escape_leaves_settings_when_not_waiting(context):
    stack, _ = settings_stack(context)
    tap(stack, Key.ESCAPE)
    assert ids(stack) == [MENU]


def test_a_save_that_fails_shows_a_notice_and_keeps_playing(context, tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("not a directory")
    context.bindings_path = blocker / "keys.json"
    stack, settings = settings_stack(context)
    tap(stack, Key.RETURN)
    tap(stack, Key.K)
    assert context.bindings.key_for(Action.MOVE_FORWARD) is Key.K
    assert settings.notice.startswith("Could not save the keys")


def test_bindings_are_loaded_from_the_config_dir_and_bad_files_rewritten(tmp_path):
    path = bindings_path(tmp_path)
    assert path == tmp_path / "keys.json"
    path.write_text('{"MOVE_FORWARD": "J", "MOVE_BACK": "NO_SUCH_KEY"}')
    bindings = load_bindings(path)
    assert bindings.key_for(Action.MOVE_FORWARD) is Key.J
    assert bindings.key_for(Action.MOVE_BACK) is Key.S
    assert (tmp_path / "keys.json.bad").exists()
    saved = json.loads(path.read_text())
    assert saved["bindings"]["MOVE_BACK"]["keys"] == ["S"]  # a clean copy was written


# -- game and pause ----------------------------------------------------------------------------


def test_game_moves_the_camera_while_bound_keys_are_held(context):
    stack = make_stack(context, GAME)
    game = stack.top
    start = game.camera.position.copy()
    stack.handle_event(KeyPressed(Key.W))
    for _ in range(60):
        stack.update(DT)
    moved = game.camera.position - start
    assert moved[2] == pytest.approx(6.0 * np.cos(0.12), rel=1e-3)  # 1 s forward at 6 units/s
    stack.handle_event(KeyReleased(Key.W))
    here = game.camera.position.copy()
    stack.update(DT)
    assert np.array_equal(game.camera.position, here)
    stack.handle_event(KeyPressed(Key.D))
    stack.handle_event(KeyPressed(Key.E))
    stack.update(DT)
    step = game.camera.position - here
    assert step[0] < 0 and step[1] > 0  # right is -x when facing +z; E goes up


def test_game_follows_rebound_keys(context):
    context.bindings.assign(Action.MOVE_FORWARD, Key.J)
    stack = make_stack(context, GAME)
    game = stack.top
    start = game.camera.position.copy()
    stack.handle_event(KeyPressed(Key.W))
    stack.update(DT)
    assert np.array_equal(game.camera.position, start)
    stack.handle_event(KeyPressed(Key.J))
    stack.update(DT)
    assert game.camera.position[2] > start[2]


def test_escape_pressed_pauses_and_the_clock_stops(context):
    stack = make_stack(context, GAME)
    game = stack.top
    for _ in range(10):
        stack.update(DT)
    assert game.clock == pytest.approx(10 * DT)
    stack.handle_event(KeyPressed(Key.ESCAPE))
    assert ids(stack) == [GAME, PAUSE]
    stack.handle_event(KeyReleased(Key.ESCAPE))  # the same key's release: still paused
    assert ids(stack) == [GAME, PAUSE]
    stack.handle_event(KeyPressed(Key.J))
    for _ in range(10):
        stack.update(DT)
    assert game.clock == pytest.approx(10 * DT)
    assert game.keys_down == set()  # pause took the key
    stack.handle_event(KeyPressed(Key.ESCAPE))  # Escape resumes
    assert ids(stack) == [GAME]
    stack.update(DT)
    assert game.clock == pytest.approx(11 * DT)


def test_keys_held_when_pausing_are_forgotten_on_resume(context):
    stack = make_stack(context, GAME)
    game = stack.top
    stack.handle_event(KeyPressed(Key.W))
    stack.handle_event(KeyPressed(Key.ESCAPE))
    stack.handle_event(KeyReleased(Key.W))  # released while paused: the game never sees it
    tap(stack, Key.RETURN)  # Resume
    assert ids(stack) == [GAME]
    assert game.keys_down == set()


def test_pause_back_to_menu_clears_the_stack(context):
    stack = make_stack(context, GAME, PAUSE)
    pause = stack.top
    assert [b.text for b in pause.container.children] == ["Resume", "Settings", "Back to menu"]
    tap(stack, Key.S)
    tap(stack, Key.S)
    tap(stack, Key.RETURN)
    assert ids(stack) == [GAME, PAUSE]  # a dialog asks first
    assert pause.dialog_open and pause.dialog.labels == ("Back to menu", "Keep playing")
    tap(stack, Key.ESCAPE)  # Escape answers the dialog (keep playing), not the pause
    assert ids(stack) == [GAME, PAUSE] and not pause.dialog_open
    tap(stack, Key.RETURN)
    assert pause.dialog.buttons[1].is_selected, "the focus starts on Keep playing"
    tap(stack, Key.LEFT)
    tap(stack, Key.RETURN)
    assert ids(stack) == [MENU]
