"""KeyBindings with several keys and controller buttons per action, and the file formats."""

from __future__ import annotations

import enum
import json
import logging

import pytest

from guikit.events import ControllerButton, ControllerButtonPressed, Key, KeyReleased
from guikit.input import RESERVED_BUTTONS, RESERVED_KEYS, KeyBindings, UnknownActionError


class Act(enum.Enum):
    JUMP = "Jump"
    FIRE = "Fire"
    PAUSE_LIGHTS = "Pause Lights"
    SHOW_MAP = "Show Map"


DEFAULTS = {
    Act.JUMP: (Key.SPACE, Key.W, ControllerButton.A),
    Act.FIRE: (Key.LCTRL, ControllerButton.X),
    Act.PAUSE_LIGHTS: Key.L,
    Act.SHOW_MAP: (Key.TAB, ControllerButton.LEFT_SHOULDER),
}


@pytest.fixture
def bindings() -> KeyBindings[Act]:
    return KeyBindings(DEFAULTS)


def test_several_keys_and_buttons_per_action(bindings):
    assert bindings.keys_for(Act.JUMP) == (Key.SPACE, Key.W)
    assert bindings.key_for(Act.JUMP) is Key.SPACE
    assert bindings.buttons_for(Act.JUMP) == (ControllerButton.A,)
    assert bindings.button_for(Act.PAUSE_LIGHTS) is None
    assert bindings.action_for(Key.W) is Act.JUMP
    assert bindings.action_for(ControllerButton.X) is Act.FIRE
    assert bindings.action_for_event(ControllerButtonPressed(ControllerButton.A)) is Act.JUMP
    assert bindings.action_for_event(KeyReleased(Key.LCTRL)) is Act.FIRE


def test_keys_and_buttons_that_share_a_number_stay_apart(bindings):
    # Key.TAB and ControllerButton.LEFT_SHOULDER are both 9; Key.BACKSPACE and RIGHT_STICK 8.
    assert int(Key.TAB) == int(ControllerButton.LEFT_SHOULDER)
    assert bindings.action_for(ControllerButton.RIGHT_STICK) is None
    assert bindings.action_for(Key.BACKSPACE) is None
    bindings.assign(Act.FIRE, ControllerButton.LEFT_SHOULDER)
    assert bindings.keys_for(Act.SHOW_MAP) == (Key.TAB,)  # the key is untouched
    assert bindings.buttons_for(Act.SHOW_MAP) == (ControllerButton.X,)  # the button swapped
    assert bindings.is_held(Act.SHOW_MAP, {Key.TAB})
    assert not bindings.is_held(Act.SHOW_MAP, set(), {ControllerButton.LEFT_SHOULDER})
    assert bindings.is_held(Act.FIRE, set(), {ControllerButton.LEFT_SHOULDER})


def test_assigning_a_button_swaps_like_a_key(bindings):
    assert bindings.assign(Act.JUMP, ControllerButton.X) is Act.FIRE
    assert bindings.buttons_for(Act.JUMP) == (ControllerButton.X,)
    assert bindings.buttons_for(Act.FIRE) == (ControllerButton.A,)
    # An action without a button gains one; the old owner just loses it.
    assert bindings.assign(Act.PAUSE_LIGHTS, ControllerButton.A) is Act.FIRE
    assert bindings.buttons_for(Act.FIRE) == ()
    assert bindings.buttons_for(Act.PAUSE_LIGHTS) == (ControllerButton.A,)


def test_assign_by_index_replaces_that_key(bindings):
    assert bindings.assign(Act.JUMP, Key.UP, index=1) is None
    assert bindings.keys_for(Act.JUMP) == (Key.SPACE, Key.UP)
    assert bindings.action_for(Key.W) is None
    assert bindings.assign(Act.JUMP, Key.DOWN, index=5) is None  # past the end: added
    assert bindings.keys_for(Act.JUMP) == (Key.SPACE, Key.UP, Key.DOWN)
    with pytest.raises(ValueError, match="negative"):
        bindings.assign(Act.JUMP, Key.J, index=-1)


def test_unbind_and_reset(bindings):
    assert bindings.unbind(Act.JUMP, Key.W)
    assert not bindings.unbind(Act.JUMP, Key.W)
    assert bindings.keys_for(Act.JUMP) == (Key.SPACE,)
    bindings.assign(Act.FIRE, ControllerButton.Y)
    bindings.reset()
    assert bindings == KeyBindings(DEFAULTS)


def test_reserved_inputs_are_refused(bindings):
    assert Key.ESCAPE in RESERVED_KEYS and Key.UNKNOWN in RESERVED_KEYS
    assert ControllerButton.B in RESERVED_BUTTONS
    for reserved in (Key.ESCAPE, Key.UNKNOWN, ControllerButton.B, ControllerButton.START):
        with pytest.raises(ValueError, match="reserved"):
            bindings.assign(Act.JUMP, reserved)
    with pytest.raises(ValueError, match="'Escape' is reserved"):
        KeyBindings({"quit": Key.ESCAPE})
    # A game may choose its own reserved set.
    free = KeyBindings({"quit": Key.ESCAPE}, reserved_keys=(), reserved_buttons=())
    assert free.assign("quit", ControllerButton.B) is None


def test_unknown_actions_and_names_say_what_is_known(bindings):
    with pytest.raises(ValueError, match=r"unknown action 'DANCE'; known: JUMP, FIRE"):
        bindings.action_from_name("DANCE")
    with pytest.raises(KeyError, match="dance"):
        bindings.assign("dance", Key.J)
    with pytest.raises(ValueError, match="dance"):  # also a ValueError
        bindings.assign("dance", Key.J)
    assert issubclass(UnknownActionError, KeyError) and issubclass(UnknownActionError, ValueError)
    with pytest.raises(ValueError, match="share the default button 'A'"):
        KeyBindings({"a": ControllerButton.A, "b": (Key.B, ControllerButton.A)})
    with pytest.raises(ValueError, match="'a'"):
        KeyBindings({"a": "space"})


def test_save_writes_format_2_and_loads_it_back(bindings, tmp_path):
    path = tmp_path / "keys.json"
    bindings.assign(Act.JUMP, ControllerButton.Y)
    bindings.assign(Act.FIRE, Key.J)
    bindings.save(path)
    data = json.loads(path.read_text())
    assert data["version"] == 2
    assert data["bindings"]["JUMP"] == {"keys": ["SPACE", "W"], "buttons": ["Y"]}
    assert data["bindings"]["FIRE"] == {"keys": ["J"], "buttons": ["X"]}
    loaded = KeyBindings.load(path, DEFAULTS)
    assert loaded == bindings
    assert loaded.problems == ()


def test_an_old_key_only_file_is_migrated(tmp_path, caplog):
    path = tmp_path / "keys.json"
    path.write_text(json.dumps({"JUMP": "J", "FIRE": "Left Shift"}))
    with caplog.at_level(logging.WARNING):
        loaded = KeyBindings.load(path, DEFAULTS)
    assert loaded.keys_for(Act.JUMP) == (Key.J, Key.W)  # the first key replaced, as it was
    assert loaded.key_for(Act.FIRE) is Key.LSHIFT
    assert loaded.buttons_for(Act.JUMP) == (ControllerButton.A,)  # buttons: the defaults
    assert loaded.problems == () and not caplog.records
    loaded.save(path)
    assert KeyBindings.load(path, DEFAULTS) == loaded


def test_format_2_lists_replace_and_an_empty_list_unbinds(tmp_path):
    path = tmp_path / "keys.json"
    path.write_text(json.dumps({"version": 2, "bindings": {
        "JUMP": {"keys": ["Up"], "buttons": ["d-pad up", "Right Shoulder"]},
        "FIRE": {"buttons": []},
    }}))
    loaded = KeyBindings.load(path, DEFAULTS)
    assert loaded.keys_for(Act.JUMP) == (Key.UP,)
    assert loaded.buttons_for(Act.JUMP) == (ControllerButton.DPAD_UP,
                                            ControllerButton.RIGHT_SHOULDER)
    assert loaded.keys_for(Act.FIRE) == (Key.LCTRL,)  # no "keys": the defaults
    assert loaded.buttons_for(Act.FIRE) == ()
    assert loaded.problems == ()


def test_bad_format_2_entries_fall_back_and_are_named(tmp_path, caplog):
    path = tmp_path / "keys.json"
    path.write_text(json.dumps({"version": 2, "bindings": {
        "JUMP": {"keys": ["Escape"], "buttons": ["b"]},     # reserved key and button
        "FIRE": {"keys": "J"},                               # not a list
        "SHOW_MAP": {"buttons": ["trigger"]},                # no such button
        "PAUSE_LIGHTS": 5,                                   # not an entry
        "DANCE": {"keys": ["D"]},                            # no such action
    }}))
    with caplog.at_level(logging.WARNING, logger="guikit.input"):
        loaded = KeyBindings.load(path, DEFAULTS)
    assert loaded == KeyBindings(DEFAULTS)
    message = caplog.records[-1].getMessage()
    for part in ("'Escape' is reserved", "'b' is reserved", "'keys' must be a list",
                 "unknown button name 'trigger'", "'PAUSE_LIGHTS'", "unknown action 'DANCE'"):
        assert part in message
    assert (tmp_path / "keys.json.bad").exists()


@pytest.mark.parametrize("version", [3, "2", True, None])
def test_an_unknown_version_is_refused(tmp_path, version):
    path = tmp_path / "keys.json"
    path.write_text(json.dumps({"version": version, "bindings": {}}))
    loaded = KeyBindings.load(path, DEFAULTS)
    assert loaded == KeyBindings(DEFAULTS)
    assert "unsupported version" in loaded.problems[0]
