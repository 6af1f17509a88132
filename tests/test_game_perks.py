"""The perks and the loadout: slots, effects, and a saved choice that survives bad files."""

from __future__ import annotations

import json
import logging

import pytest

from states.perks import (
    DEFAULT_LOADOUT,
    LOADOUT_FILE,
    PERKS,
    Loadout,
    effects_of,
    load_loadout,
    save_loadout,
)


def test_six_perks_three_slots():
    assert len(PERKS) == 6 and len({p.id for p in PERKS}) == 6
    assert len(Loadout().slots) == 3 and not Loadout().full
    assert DEFAULT_LOADOUT.full


def test_putting_a_perk_moves_it_and_swaps_with_what_was_there():
    loadout = Loadout(("swift", None, "magnet"))
    moved = loadout.put(1, "swift")
    assert moved.slots == (None, "swift", "magnet")
    swapped = loadout.put(0, "magnet")
    assert swapped.slots == ("magnet", None, "swift")
    assert loadout.put(1, "bounty").cleared(0).slots == (None, "bounty", "magnet")
    with pytest.raises(ValueError, match="unknown perk 'wings'"):
        loadout.put(0, "wings")
    with pytest.raises(IndexError):
        loadout.put(3, "swift")
    with pytest.raises(ValueError, match="one slot only"):
        Loadout(("swift", "swift", None))


def test_effects_follow_the_chosen_perks():
    none = effects_of(Loadout())
    assert (none.speed_factor, none.extra_seconds, none.reach_bonus, none.compass,
            none.hard_points_factor) == (1.0, 0.0, 0.0, False, 1)
    assert none.clock_rate(5.0) == 1.0
    every = effects_of(Loadout(("last_stand", "compass", "bounty")))
    assert every.compass and every.hard_points_factor == 2
    assert every.clock_rate(30.0) == 1.0 and every.clock_rate(20.0) < 1.0
    assert effects_of(DEFAULT_LOADOUT).speed_factor > 1.0
    assert effects_of(DEFAULT_LOADOUT).extra_seconds == 15.0
    assert effects_of(None) == none


def test_the_choice_is_saved_and_read_back(tmp_path):
    chosen = Loadout(("bounty", None, "compass"))
    path = save_loadout(chosen, tmp_path)
    assert json.loads(path.read_text())["slots"] == ["bounty", None, "compass"]
    assert load_loadout(tmp_path) == chosen
    assert load_loadout(tmp_path / "nowhere") == DEFAULT_LOADOUT


def test_a_corrupt_file_is_kept_aside_and_the_default_used(tmp_path, caplog):
    (tmp_path / LOADOUT_FILE).write_text("{not json")
    with caplog.at_level(logging.WARNING):
        assert load_loadout(tmp_path) == DEFAULT_LOADOUT
    assert (tmp_path / f"{LOADOUT_FILE}.bad").read_text() == "{not json"
    assert "loadout.json" in caplog.text


def test_one_bad_slot_is_dropped_alone(tmp_path, caplog):
    (tmp_path / LOADOUT_FILE).write_text(json.dumps(
        {"version": 1, "slots": ["swift", "wings", "swift"]}))
    with caplog.at_level(logging.WARNING):
        assert load_loadout(tmp_path).slots == ("swift", None, None)
    assert "'wings'" in caplog.text
    (tmp_path / LOADOUT_FILE).write_text(json.dumps({"slots": "swift"}))
    assert load_loadout(tmp_path) == DEFAULT_LOADOUT
