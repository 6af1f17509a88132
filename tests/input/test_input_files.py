"""The bindings reader never raises: bad bytes, deep nesting, BOMs, reserved keys, killed saves."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from guikit.events import ControllerButton, Key
from guikit.input import KeyBindings

DEFAULTS = {"jump": (Key.SPACE, ControllerButton.A), "fire": Key.LCTRL, "duck": Key.S}
FUZZ = settings(max_examples=int(os.environ.get("GUIKIT_FUZZ_EXAMPLES", "150")), deadline=None,
                suppress_health_check=[HealthCheck.function_scoped_fixture])


def assert_consistent(bindings: KeyBindings) -> None:
    """Every action known, no input on two actions, nothing reserved bound."""
    keys = [k for a in bindings.actions for k in bindings.keys_for(a)]
    buttons = [b for a in bindings.actions for b in bindings.buttons_for(a)]
    assert len(keys) == len(set(keys)) and len(buttons) == len(set(buttons))
    assert not any(bindings.is_reserved(code) for code in (*keys, *buttons))
    assert set(bindings.actions) == set(DEFAULTS)


def test_deeply_nested_json_gives_defaults_and_a_bad_copy(tmp_path):
    path = tmp_path / "keys.json"
    path.write_text("[" * 100_000 + "]" * 100_000)
    loaded = KeyBindings.load(path, DEFAULTS)
    assert loaded == KeyBindings(DEFAULTS)
    assert "nested too deeply" in loaded.problems[0]
    assert (tmp_path / "keys.json.bad").exists() and not path.exists()
    assert KeyBindings.load(path, DEFAULTS).problems == ()  # the next start is clean


def test_a_utf8_byte_order_mark_is_accepted(tmp_path):
    path = tmp_path / "keys.json"
    path.write_bytes(b"\xef\xbb\xbf" + json.dumps({"jump": "J"}).encode())
    loaded = KeyBindings.load(path, DEFAULTS)
    assert loaded.key_for("jump") is Key.J
    assert loaded.problems == ()


@pytest.mark.parametrize("name", ["Unknown", "Escape", "esc", "UNKNOWN"])
def test_keys_the_settings_screen_cannot_produce_are_rejected(tmp_path, name):
    path = tmp_path / "keys.json"
    path.write_text(json.dumps({"jump": name, "fire": "J"}))
    loaded = KeyBindings.load(path, DEFAULTS)
    assert loaded.key_for("jump") is Key.SPACE
    assert loaded.key_for("fire") is Key.J
    assert loaded.problems == (f"action 'jump': key {name!r} is reserved",)


def test_a_file_too_large_to_be_bindings_is_not_read(tmp_path):
    path = tmp_path / "keys.json"
    path.write_bytes(b" " * (2 << 20) + b"{}")
    loaded = KeyBindings.load(path, DEFAULTS)
    assert "larger than" in loaded.problems[0]


def dead_pid() -> int:
    child = subprocess.Popen([sys.executable, "-c", "pass"])
    child.wait()
    return child.pid


def test_temporaries_of_dead_writers_are_cleaned_on_load_and_save(tmp_path):
    path = tmp_path / "keys.json"
    dead = tmp_path / f"keys.json.{dead_pid()}-x1.tmp"
    alive = tmp_path / f"keys.json.{os.getppid()}-x2.tmp"  # a running process: not touched
    old_style = tmp_path / "keys.json.abc123.tmp"          # no pid: cleaned once old
    fresh_old_style = tmp_path / "keys.json.def456.tmp"
    other = tmp_path / "scores.json.123-x.tmp"
    for made in (dead, alive, old_style, fresh_old_style, other):
        made.write_text("{")
    an_hour_ago = time.time() - 3600
    os.utime(old_style, (an_hour_ago, an_hour_ago))
    KeyBindings.load(path, DEFAULTS)
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(
        p.name for p in (alive, fresh_old_style, other))
    dead.write_text("{")
    KeyBindings(DEFAULTS).save(path)
    assert not dead.exists() and alive.exists() and path.exists()


SAVE_FOREVER = """
import sys
from guikit.events import Key
from guikit.input import KeyBindings
bindings = KeyBindings({"jump": Key.SPACE, "fire": Key.LCTRL, "duck": Key.S})
print("ready", flush=True)
while True:
    bindings.assign("jump", Key.J if bindings.key_for("jump") is Key.SPACE else Key.SPACE)
    bindings.save(sys.argv[1])
"""


def test_saves_killed_midway_leave_a_whole_file_and_no_temporaries(tmp_path):
    path = tmp_path / "keys.json"
    env = {**os.environ, "PYTHONPATH": str(Path(__file__).resolve().parents[2])}
    for delay in (0.05, 0.13, 0.21):
        child = subprocess.Popen([sys.executable, "-c", SAVE_FOREVER, str(path)], env=env,
                                 stdout=subprocess.PIPE, text=True)
        assert child.stdout.readline().strip() == "ready"
        time.sleep(delay)
        child.send_signal(signal.SIGKILL)
        child.wait()
        loaded = KeyBindings.load(path, DEFAULTS)
        assert loaded.problems == ()  # the file is always one whole save or the other
        assert loaded.key_for("jump") in (Key.SPACE, Key.J)
        assert [p.name for p in tmp_path.iterdir()] == ["keys.json"]


@FUZZ
@given(content=st.binary(max_size=300))
def test_random_bytes_never_raise(tmp_path, content):
    path = tmp_path / "keys.json"
    path.write_bytes(content)
    loaded = KeyBindings.load(path, DEFAULTS)
    assert_consistent(loaded)
    assert path.exists() != bool(loaded.problems)  # a bad file is always moved aside
    for leftover in tmp_path.iterdir():
        leftover.unlink()


json_values = st.recursive(
    st.none() | st.booleans() | st.integers() | st.floats(allow_nan=True)
    | st.sampled_from(["J", "Space", "Escape", "Unknown", "a", "dpad_up", "B", "jump", "fire",
                       "keys", "buttons", "version", "bindings"]) | st.text(max_size=5),
    lambda inner: st.lists(inner, max_size=4) | st.dictionaries(
        st.sampled_from(["jump", "fire", "duck", "keys", "buttons", "version", "bindings", "x"]),
        inner, max_size=4),
    max_leaves=12)


@FUZZ
@given(data=st.dictionaries(st.sampled_from(["jump", "fire", "duck", "version", "bindings", "x"]),
                            json_values, max_size=5))
def test_random_json_shapes_never_raise(tmp_path, data):
    path = tmp_path / "keys.json"
    path.write_text(json.dumps(data))
    loaded = KeyBindings.load(path, DEFAULTS)
    assert_consistent(loaded)
    if not loaded.problems:
        loaded.save(path)
        assert KeyBindings.load(path, DEFAULTS) == loaded
    for leftover in tmp_path.iterdir():
        leftover.unlink()
