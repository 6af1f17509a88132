"""KeyBindings: swap on assign, reset, real-time checks, atomic save, forgiving load."""

from __future__ import annotations

import enum
import json
import logging
import os
from pathlib import Path

import pytest

from guikit import KeyBindings
from guikit.events import Key
from guikit.input import CONFIG_DIR_ENV, action_name, config_dir


class Move(enum.Enum):
    FORWARD = "Move Forward"
    BACK = "Move Back"
    LEFT = "Move Left"
    RIGHT = "Move Right"


DEFAULTS = {Move.FORWARD: Key.W, Move.BACK: Key.S, Move.LEFT: Key.A, Move.RIGHT: Key.D}


def saved_file(**keys):
    """The format-2 file content for actions with one key each and no buttons."""
    return {"version": 2,
            "bindings": {name: {"keys": [key], "buttons": []} for name, key in keys.items()}}


@pytest.fixture
def bindings():
    return KeyBindings(DEFAULTS)


def test_lookups_follow_the_defaults(bindings):
    assert bindings.actions == (Move.FORWARD, Move.BACK, Move.LEFT, Move.RIGHT)
    assert bindings.key_for(Move.LEFT) is Key.A
    assert bindings.action_for(Key.D) is Move.RIGHT
    assert bindings.action_for(Key.J) is None
    assert bindings.key_for("jump") is None


def test_assign_a_free_key_returns_none(bindings):
    assert bindings.assign(Move.FORWARD, Key.J) is None
    assert bindings.key_for(Move.FORWARD) is Key.J
    assert bindings.action_for(Key.W) is None


def test_assign_a_taken_key_swaps_so_no_action_is_left_unbound(bindings):
    other = bindings.assign(Move.LEFT, Key.D)
    assert other is Move.RIGHT
    assert bindings.key_for(Move.LEFT) is Key.D
    assert bindings.key_for(Move.RIGHT) is Key.A
    assert len({key for _, key in bindings.items()}) == len(bindings.actions)


def test_assign_the_key_an_action_already_has_changes_nothing(bindings):
    assert bindings.assign(Move.BACK, Key.S) is None
    assert bindings == KeyBindings(DEFAULTS)


def test_assign_accepts_keycodes_and_refuses_junk(bindings):
    bindings.assign(Move.BACK, 106)  # SDL keycode of J
    assert bindings.key_for(Move.BACK) is Key.J
    with pytest.raises(ValueError, match="'BACK'"):
        bindings.assign(Move.BACK, "J")
    with pytest.raises(KeyError, match="jump"):
        bindings.assign("jump", Key.SPACE)


def test_reset_restores_the_defaults(bindings):
    bindings.assign(Move.LEFT, Key.D)
    bindings.assign(Move.FORWARD, Key.UP)
    bindings.reset()
    assert bindings == KeyBindings(DEFAULTS)


def test_is_held_checks_the_bound_key_among_the_keys_down(bindings):
    assert bindings.is_held(Move.FORWARD, {Key.W, Key.LSHIFT})
    assert not bindings.is_held(Move.BACK, {Key.W})
    bindings.assign(Move.FORWARD, Key.J)
    assert not bindings.is_held(Move.FORWARD, {Key.W})
    assert bindings.is_held(Move.FORWARD, {int(Key.J)})
    assert not bindings.is_held("nothing", {Key.W})


def test_string_actions_work_too():
    b = KeyBindings({"jump": Key.SPACE, "fire": Key.LCTRL})
    assert b.assign("fire", Key.SPACE) == "jump"
    assert b.to_dict() == saved_file(jump="LCTRL", fire="SPACE")
    assert action_name("jump") == "jump"
    assert action_name(Move.LEFT) == "LEFT"


def test_bad_defaults_are_refused_with_names():
    with pytest.raises(ValueError, match="share the default key 'W'"):
        KeyBindings({"a": Key.W, "b": Key.W})
    with pytest.raises(TypeError, match="42"):
        KeyBindings({42: Key.W})
    with pytest.raises(ValueError, match="'a'"):
        KeyBindings({"a": "W"})

    class Twin(enum.Enum):
        A = 1

    with pytest.raises(ValueError, match="share the name 'A'"):
        KeyBindings({Twin.A: Key.A, "A": Key.B})


def test_save_and_load_round_trip(bindings, tmp_path):
    path = tmp_path / "sub" / "keys.json"
    bindings.assign(Move.FORWARD, Key.J)
    bindings.assign(Move.LEFT, Key.D)
    bindings.save(path)
    assert json.loads(path.read_text()) == saved_file(FORWARD="J", BACK="S", LEFT="D", RIGHT="A")
    loaded = KeyBindings.load(path, DEFAULTS)
    assert loaded == bindings
    assert loaded.problems == ()
    assert os.listdir(path.parent) == ["keys.json"]  # no temporary file left behind


def test_load_of_a_missing_file_gives_defaults_quietly(tmp_path, caplog):
    with caplog.at_level(logging.WARNING):
        loaded = KeyBindings.load(tmp_path / "none.json", DEFAULTS)
    assert loaded == KeyBindings(DEFAULTS)
    assert not caplog.records


def test_load_accepts_display_names(tmp_path):
    path = tmp_path / "keys.json"
    path.write_text(json.dumps({"FORWARD": "Left Shift", "BACK": "up"}))
    loaded = KeyBindings.load(path, DEFAULTS)
    assert loaded.key_for(Move.FORWARD) is Key.LSHIFT
    assert loaded.key_for(Move.BACK) is Key.UP
    assert path.exists() and not Path(str(path) + ".bad").exists()


@pytest.mark.parametrize("content", [
    b'{"FORWARD": "J", "BACK": ',      # cut short
    b"\xff\xfe not text",               # not UTF-8
    b'["FORWARD", "J"]',                # valid JSON, wrong shape
    b"",                                # empty
])
def test_a_corrupt_file_gives_defaults_and_is_kept_as_bad(tmp_path, caplog, content):
    path = tmp_path / "keys.json"
    path.write_bytes(content)
    with caplog.at_level(logging.WARNING, logger="guikit.input"):
        loaded = KeyBindings.load(path, DEFAULTS)
    assert loaded == KeyBindings(DEFAULTS)
    bad = tmp_path / "keys.json.bad"
    assert bad.read_bytes() == content
    assert not path.exists()
    assert loaded.problems
    messages = " ".join(r.getMessage() for r in caplog.records)
    assert str(path) in messages and str(bad) in messages


def test_bad_entries_fall_back_to_defaults_and_good_ones_stay(tmp_path, caplog):
    path = tmp_path / "keys.json"
    entries = {
        "FORWARD": "J",        # good
        "JUMP": "SPACE",       # unknown action
        "BACK": "NOT_A_KEY",   # unknown key
        "LEFT": 7,             # not a name
        "RIGHT": "J",          # key already claimed by FORWARD in this file
    }
    path.write_text(json.dumps(entries))
    with caplog.at_level(logging.WARNING, logger="guikit.input"):
        loaded = KeyBindings.load(path, DEFAULTS)
    assert loaded.key_for(Move.FORWARD) is Key.J
    assert loaded.key_for(Move.BACK) is Key.S
    assert loaded.key_for(Move.LEFT) is Key.A
    assert loaded.key_for(Move.RIGHT) is Key.D
    assert len(loaded.problems) == 4
    message = caplog.records[-1].getMessage()
    for name in ("'JUMP'", "'NOT_A_KEY'", "'LEFT'", "'RIGHT'"):
        assert name in message
    assert json.loads((tmp_path / "keys.json.bad").read_text()) == entries


def test_a_good_entry_taking_a_default_key_swaps(tmp_path):
    path = tmp_path / "keys.json"
    path.write_text(json.dumps({"FORWARD": "S"}))  # BACK is missing: it gets W
    loaded = KeyBindings.load(path, DEFAULTS)
    assert (loaded.key_for(Move.FORWARD), loaded.key_for(Move.BACK)) == (Key.S, Key.W)
    assert loaded.problems == ()


def test_an_unreadable_path_gives_defaults(tmp_path):
    (tmp_path / "keys.json").mkdir()  # a directory where the file should be
    loaded = KeyBindings.load(tmp_path / "keys.json", DEFAULTS)
    assert loaded == KeyBindings(DEFAULTS)
    assert loaded.problems


class BrokenBindings(KeyBindings):
    """Serialises half the entries, then a value JSON cannot hold: a real mid-write failure."""

    def to_dict(self):
        entries = super().to_dict()
        entries["BROKEN"] = object()
        return entries


def test_a_failure_during_the_write_leaves_the_old_file_whole(tmp_path):
    path = tmp_path / "keys.json"
    KeyBindings(DEFAULTS).save(path)
    before = path.read_bytes()
    broken = BrokenBindings(DEFAULTS)
    broken.assign(Move.FORWARD, Key.J)
    with pytest.raises(TypeError, match="not JSON serializable"):
        broken.save(path)
    assert path.read_bytes() == before
    assert os.listdir(tmp_path) == ["keys.json"]


def test_a_write_into_an_impossible_place_raises_and_keeps_the_old_file(tmp_path):
    blocker = tmp_path / "not_a_dir"
    blocker.write_text("I am a file")
    with pytest.raises(OSError):
        KeyBindings(DEFAULTS).save(blocker / "keys.json")
    assert blocker.read_text() == "I am a file"


def test_config_dir_override_order(tmp_path, monkeypatch):
    monkeypatch.delenv(CONFIG_DIR_ENV, raising=False)
    assert config_dir("guikit-demo", override=tmp_path) == tmp_path
    natural = config_dir("guikit-demo")
    assert natural.name == "guikit-demo"
    monkeypatch.setenv(CONFIG_DIR_ENV, str(tmp_path / "env"))
    assert config_dir("guikit-demo") == tmp_path / "env"
    assert config_dir("guikit-demo", override=tmp_path / "arg") == tmp_path / "arg"
