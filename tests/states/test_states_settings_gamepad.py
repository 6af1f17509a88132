"""The Settings screen with gamepad buttons: capture on release, B cancels, swaps, reset."""

from __future__ import annotations

import json
from types import SimpleNamespace

import pytest

from demo.game.actions import DEFAULT_BINDINGS, Action, load_bindings
from guikit import StateStack
from guikit.events import (
    ControllerButton,
    ControllerButtonPressed,
    ControllerButtonReleased,
    Key,
    KeyPressed,
    KeyReleased,
)
from guikit.input import KeyBindings
from states import MENU, SETTINGS, register_states
from states.settings import WAITING_BUTTON_TEXT, WAITING_TEXT

Y, B, START = ControllerButton.Y, ControllerButton.B, ControllerButton.START


@pytest.fixture
def context(tmp_path):
    return SimpleNamespace(bindings=KeyBindings(DEFAULT_BINDINGS),
                           bindings_path=tmp_path / "keys.json", window_size=(1280, 720))


@pytest.fixture
def screen(context):
    stack = StateStack(context)
    register_states(stack)
    stack.push(MENU)
    stack.push(SETTINGS)
    stack.apply_pending_changes()
    return stack, stack.top


def tap(stack, key):
    stack.handle_event(KeyPressed(key))
    stack.handle_event(KeyReleased(key))


def tap_button(stack, button):
    stack.handle_event(ControllerButtonPressed(button))
    stack.handle_event(ControllerButtonReleased(button))


def start_waiting(settings, action=Action.MOVE_FORWARD):
    """Begin a capture the way a button that acts on the press does (the key is still down)."""
    settings.binding_buttons[action].activate()
    assert settings.waiting_action is action


def test_the_release_of_the_key_that_began_the_capture_is_not_captured(screen, context):
    stack, settings = screen
    stack.handle_event(KeyPressed(Key.RETURN))
    start_waiting(settings)  # a press-activated button: Return is still held
    stack.handle_event(KeyReleased(Key.RETURN))
    assert settings.waiting_action is Action.MOVE_FORWARD
    assert settings.key_labels[Action.MOVE_FORWARD].text == WAITING_TEXT
    assert settings.button_labels[Action.MOVE_FORWARD].text == WAITING_BUTTON_TEXT
    stack.handle_event(KeyPressed(Key.J, repeat=True))  # a repeat is no fresh press
    stack.handle_event(KeyReleased(Key.J))
    assert settings.waiting_action is Action.MOVE_FORWARD
    tap(stack, Key.J)
    assert context.bindings.key_for(Action.MOVE_FORWARD) is Key.J


def test_the_gamepad_button_that_began_the_capture_is_not_captured_either(screen, context):
    stack, settings = screen
    stack.handle_event(ControllerButtonPressed(ControllerButton.A))
    start_waiting(settings)
    stack.handle_event(ControllerButtonReleased(ControllerButton.A))
    assert settings.waiting_action is Action.MOVE_FORWARD
    tap_button(stack, ControllerButton.A)  # a fresh press of A binds it
    assert context.bindings.button_for(Action.MOVE_FORWARD) is ControllerButton.A
    assert settings.button_labels[Action.MOVE_FORWARD].text == "A"
    assert settings.key_labels[Action.MOVE_FORWARD].text == "W"  # the key is untouched


def test_a_taken_button_swaps_and_says_so_and_is_saved(screen, context):
    stack, settings = screen
    start_waiting(settings)
    tap_button(stack, Y)  # Next AO Mode's button
    assert context.bindings.button_for(Action.MOVE_FORWARD) is Y
    assert context.bindings.button_for(Action.NEXT_AO_MODE) is ControllerButton.DPAD_UP
    assert settings.notice == "Next AO Mode is now on D-pad Up"
    assert settings.button_labels[Action.NEXT_AO_MODE].text == "D-pad Up"
    saved = json.loads(context.bindings_path.read_text())
    assert saved["bindings"]["MOVE_FORWARD"] == {"keys": ["W"], "buttons": ["Y"]}
    assert load_bindings(context.bindings_path) == context.bindings


def test_b_cancels_a_capture_and_then_leaves_the_screen(screen, context):
    stack, settings = screen
    start_waiting(settings, Action.PAUSE_LIGHTS)
    tap_button(stack, B)
    assert settings.waiting_action is None
    assert context.bindings.button_for(Action.PAUSE_LIGHTS) is ControllerButton.X
    assert settings.notice == "Pause Lights stays on X"
    assert settings.button_labels[Action.PAUSE_LIGHTS].text == "X"
    assert [state.state_id for state in stack.states] == [MENU, SETTINGS]
    assert not context.bindings_path.exists()
    tap_button(stack, B)
    stack.apply_pending_changes()
    assert [state.state_id for state in stack.states] == [MENU]


def test_reserved_buttons_are_refused_and_the_wait_goes_on(screen, context):
    stack, settings = screen
    start_waiting(settings)
    tap_button(stack, START)
    assert settings.waiting_action is Action.MOVE_FORWARD
    assert settings.notice.startswith("Start cannot be bound")
    tap(stack, Key.UNKNOWN)
    assert settings.waiting_action is Action.MOVE_FORWARD
    tap_button(stack, ControllerButton.RIGHT_STICK)
    assert context.bindings.button_for(Action.MOVE_FORWARD) is ControllerButton.RIGHT_STICK


def test_taking_a_button_from_an_action_without_one_says_it_has_none_now(context, screen):
    stack, settings = screen
    context.bindings.unbind(Action.MOVE_BACK, ControllerButton.DPAD_DOWN)
    settings.controls.update_labels()
    assert settings.button_labels[Action.MOVE_BACK].text == "-"
    start_waiting(settings, Action.MOVE_BACK)
    tap_button(stack, ControllerButton.X)  # Pause Lights's
    assert context.bindings.button_for(Action.MOVE_BACK) is ControllerButton.X
    assert settings.notice == "Pause Lights has no gamepad button now"
    assert settings.button_labels[Action.PAUSE_LIGHTS].text == "-"


def test_reset_to_defaults_puts_back_keys_and_buttons(screen, context):
    stack, settings = screen
    start_waiting(settings)
    tap_button(stack, Y)
    start_waiting(settings, Action.MOVE_BACK)
    tap(stack, Key.J)
    settings.reset_button.activate()
    assert context.bindings == KeyBindings(DEFAULT_BINDINGS)
    assert settings.button_labels[Action.MOVE_FORWARD].text == "D-pad Up"
    assert settings.notice == "All keys and buttons are back to their defaults"
