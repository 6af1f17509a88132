"""UIActions: one map from keys and controller buttons to UI actions, backed by KeyBindings."""

from __future__ import annotations

import json

import pytest

from guikit.actions import DEFAULT_ACTIONS, UIAction, UIActions, default_bindings, is_press
from guikit.events import (
    ControllerButton,
    ControllerButtonPressed,
    ControllerButtonReleased,
    Key,
    KeyMod,
    KeyPressed,
    KeyReleased,
    MouseMoved,
)
from guikit.input import KeyBindings


def test_keyboard_and_gamepad_mean_the_same_actions():
    actions = UIActions()
    assert actions.action_for(KeyPressed(Key.DOWN)) is UIAction.DOWN
    assert actions.action_for(KeyPressed(Key.S, repeat=True)) is UIAction.DOWN
    assert actions.action_for(ControllerButtonPressed(ControllerButton.DPAD_DOWN)) is UIAction.DOWN
    assert actions.action_for(KeyReleased(Key.RETURN)) is UIAction.ACCEPT
    assert actions.action_for(ControllerButtonReleased(ControllerButton.A)) is UIAction.ACCEPT
    assert actions.action_for(ControllerButtonPressed(ControllerButton.B)) is UIAction.CANCEL
    assert actions.action_for(KeyPressed(Key.ESCAPE)) is UIAction.CANCEL
    assert actions.action_for(KeyPressed(Key.TAB)) is UIAction.FOCUS_NEXT
    assert actions.action_for(KeyPressed(Key.TAB, KeyMod.LSHIFT)) is UIAction.FOCUS_PREVIOUS
    assert actions.action_for(KeyPressed(Key.J)) is None
    assert actions.action_for(MouseMoved(1, 2)) is None
    assert is_press(ControllerButtonPressed(ControllerButton.A)) and not is_press(
        KeyReleased(Key.A))


def test_the_actions_are_key_bindings_and_rebinding_is_live():
    actions = UIActions()
    assert isinstance(actions.bindings, KeyBindings)
    assert actions.bindings.assign(UIAction.ACCEPT, ControllerButton.X) is None
    assert actions.action_for(ControllerButtonPressed(ControllerButton.X)) is UIAction.ACCEPT
    assert actions.action_for(ControllerButtonPressed(ControllerButton.A)) is None
    # Taking another action's key swaps, as for a game's own bindings.
    assert actions.bindings.assign(UIAction.UP, Key.S, index=1) is UIAction.DOWN
    assert actions.keys_for("ui_up") == (Key.UP, Key.S)
    assert actions.keys_for(UIAction.DOWN) == (Key.DOWN, Key.W)
    assert actions.buttons_for("accept") == (ControllerButton.X,)


def test_custom_tables_accept_names_and_refuse_unknown_ones():
    actions = UIActions(keys={"ui_up": ["k"], UIAction.DOWN: (Key.J,)},
                        buttons={"accept": ["y"]})
    assert actions.action_for(KeyPressed(Key.K)) is UIAction.UP
    assert actions.action_for(KeyPressed(Key.UP)) is None  # the table replaced the defaults
    assert actions.action_for(ControllerButtonPressed(ControllerButton.Y)) is UIAction.ACCEPT
    with pytest.raises(ValueError, match=r"unknown UI action 'ui_jump'; known: ui_up, ui_down"):
        UIActions(keys={"ui_jump": [Key.J]})
    with pytest.raises(ValueError, match=r"unknown controller button 'trigger'; known: a, b"):
        UIActions(buttons={"ui_accept": ["trigger"]})
    with pytest.raises(ValueError, match="ui_dance"):
        DEFAULT_ACTIONS.keys_for("ui_dance")
    with pytest.raises(ValueError, match="either bindings or keys"):
        UIActions(keys={}, bindings=UIActions().bindings)


def test_escape_and_b_are_the_uis_own_cancel_not_reserved():
    defaults = default_bindings()
    assert Key.ESCAPE in defaults[UIAction.CANCEL]
    assert ControllerButton.B in defaults[UIAction.CANCEL]
    assert defaults[UIAction.FOCUS_PREVIOUS] == ()  # Shift+Tab, worked out by action_for
    with pytest.raises(ValueError, match="reserved"):
        UIActions().bindings.assign(UIAction.ACCEPT, Key.UNKNOWN)


def test_ui_bindings_save_and_load(tmp_path):
    path = tmp_path / "ui.json"
    actions = UIActions()
    actions.bindings.assign(UIAction.NEXT_TAB, ControllerButton.Y)
    actions.save(path)
    assert json.loads(path.read_text())["bindings"]["NEXT_TAB"]["buttons"] == ["Y"]
    loaded = UIActions.load(path)
    assert loaded == actions
    assert loaded.action_for(ControllerButtonPressed(ControllerButton.Y)) is UIAction.NEXT_TAB
    path.write_text("{not json")
    assert UIActions.load(path) == UIActions()
    assert (tmp_path / "ui.json.bad").exists()


@pytest.mark.parametrize("module", ["guikit.actions", "guikit.repeat", "guikit.testing"])
def test_input_modules_load_no_sdl_pygame_or_opengl(module):
    import subprocess
    import sys

    code = (f"import sys, {module}; "
            "print([m for m in ('sdl2', 'pygame', 'OpenGL') if m in sys.modules])")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          check=False)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "[]"


def test_an_event_is_looked_up_once_however_many_containers_it_bubbles_through():
    from guikit import Button, VBox
    from guikit.actions import UI_RESERVED_BUTTONS, UI_RESERVED_KEYS

    class CountingBindings(KeyBindings):
        lookups = 0

        def action_for_event(self, event):
            CountingBindings.lookups += 1
            return super().action_for_event(event)

    bindings = CountingBindings(default_bindings(), reserved_keys=UI_RESERVED_KEYS,
                                reserved_buttons=UI_RESERVED_BUTTONS)
    actions = UIActions(bindings=bindings)
    outer = VBox(actions=actions)
    inner = outer.pack(VBox())
    first = inner.pack(Button("a"))
    second = inner.pack(Button("b"))
    outer.layout()
    down = KeyPressed(Key.DOWN)
    outer.handle_event(down)
    assert outer.focused is second and CountingBindings.lookups == 1
    # A rebinding between two questions about the same event is seen at once.
    bindings.assign(UIAction.UP, Key.DOWN)
    assert actions.action_for(down) is UIAction.UP
    outer.handle_event(KeyReleased(Key.DOWN))
    outer.handle_event(KeyPressed(Key.DOWN))  # now up
    assert outer.focused is first
