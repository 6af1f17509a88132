"""The demo's settings file: round trip, bad values, corrupt, newer and unwritable files."""

from __future__ import annotations

import json
import logging

import pytest

from demo.game.preferences import FORMAT_VERSION, Preferences, preferences_path


def test_settings_round_trip_through_the_file(tmp_path):
    path = preferences_path(tmp_path)
    prefs = Preferences()
    prefs.set("ao_mode", "gtao")
    prefs.set("render_scale", 0.5)
    prefs.set("music_volume", 0.25)
    prefs.set("mute", True)
    assert prefs.save(path)
    again = Preferences.load(path)
    assert again == prefs
    assert json.loads(path.read_text("utf-8"))["version"] == FORMAT_VERSION


def test_set_names_the_setting_and_the_value():
    prefs = Preferences()
    with pytest.raises(ValueError, match=r"'master_volume' = 7: expected a number from 0 to 1"):
        prefs.set("master_volume", 7)
    with pytest.raises(ValueError, match="unknown setting 'volume'"):
        prefs.set("volume", 0.5)
    with pytest.raises(ValueError, match="'vsync' = 1"):
        prefs.set("vsync", 1)
    assert prefs == Preferences()


def test_one_bad_value_falls_back_alone(tmp_path, caplog):
    path = preferences_path(tmp_path)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps({"version": FORMAT_VERSION, "settings": {
        "fov": 70, "master_volume": 7, "ao_mode": "rtx"}}))
    with caplog.at_level(logging.WARNING):
        prefs = Preferences.load(path)
    assert prefs.fov == 70.0
    assert prefs.master_volume == Preferences().master_volume
    assert prefs.ao_mode == Preferences().ao_mode
    assert "master_volume" in caplog.text and "'ao_mode' = 'rtx'" in caplog.text
    assert path.exists() and not path.with_name(path.name + ".bad").exists()


@pytest.mark.parametrize("content", [b"{\"version\": 1, \"sett", b"\xff\xfe\x00", b"[" * 5000,
                                     b"42"])
def test_a_corrupt_file_gives_defaults_and_a_bad_copy(tmp_path, caplog, content):
    path = preferences_path(tmp_path)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(content)
    with caplog.at_level(logging.WARNING):
        assert Preferences.load(path) == Preferences()
    bad = path.with_name(path.name + ".bad")
    assert bad.read_bytes() == content
    assert not path.exists()
    assert len([r for r in caplog.records if r.levelno >= logging.WARNING]) == 1


def test_a_newer_file_is_left_alone(tmp_path, caplog):
    path = preferences_path(tmp_path)
    path.parent.mkdir(parents=True, exist_ok=True)
    text = json.dumps({"version": FORMAT_VERSION + 1, "settings": {"fov": 90}})
    path.write_text(text)
    with caplog.at_level(logging.WARNING):
        assert Preferences.load(path) == Preferences()
    assert path.read_text() == text
    assert "newer version" in caplog.text


def test_an_unwritable_target_warns_and_goes_on(tmp_path, caplog):
    # A directory where the file should be cannot be replaced, even by root.
    target = tmp_path / "settings.json"
    target.mkdir()
    with caplog.at_level(logging.WARNING):
        assert not Preferences().save(target)
    assert "settings not saved" in caplog.text
    assert target.is_dir()
