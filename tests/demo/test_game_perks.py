"""The perks and the loadout: slots, effects, and a saved choice that survives bad files."""

from __future__ import annotations

import json
import logging

import pytest

from demo.game.perks import (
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
    assert DEFAULT_LOADOUT.perks == ()  # a new player starts with none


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
    assert (none.speed_factor, none.extra_seconds, none.reach_bonus, none.seconds_per_orb,
            none.hard_points_factor) == (1.0, 0.0, 0.0, 0.0, 1)
    assert none.clock_rate(5.0) == 1.0
    every = effects_of(Loadout(("last_stand", "second_wind", "bounty")))
    assert every.seconds_per_orb == 3.0 and every.hard_points_factor == 2
    assert every.clock_rate(30.0) == 1.0 and every.clock_rate(20.0) < 1.0
    assert effects_of(Loadout(("swift", "overtime", None))).speed_factor > 1.0
    assert effects_of(Loadout(("swift", "overtime", None))).extra_seconds == 15.0
    assert effects_of(DEFAULT_LOADOUT) == none
    assert effects_of(None) == none


def test_the_choice_is_saved_and_read_back(tmp_path):
    chosen = Loadout(("bounty", None, "second_wind"))
    path = save_loadout(chosen, tmp_path)
    assert json.loads(path.read_text())["slots"] == ["bounty", None, "second_wind"]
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


# -- the perks in a round ---------------------------------------------------------------------

from types import SimpleNamespace  # noqa: E402

from demo.game.actions import DEFAULT_KEYS  # noqa: E402
from demo.game.objective import HARD_POINTS, PICKUP_REACH, ROUND_SECONDS  # noqa: E402
from demo.game.perks import LAST_STAND_RATE, SPEED_FACTOR  # noqa: E402
from guikit import StateStack  # noqa: E402
from guikit.events import Key, KeyPressed  # noqa: E402
from guikit.input import KeyBindings  # noqa: E402
from states import GAME, register_states  # noqa: E402


def game_with(tmp_path, loadout):
    context = SimpleNamespace(bindings=KeyBindings(DEFAULT_KEYS), loadout=loadout,
                              bindings_path=tmp_path / "keys.json", window_size=(1280, 720))
    stack = StateStack(context)
    register_states(stack)
    stack.push(GAME)
    stack.apply_pending_changes()
    return stack.top


def flown(game, seconds):
    start = game.camera.position.copy()
    game.handle_event(KeyPressed(Key.W))
    for _ in range(round(seconds * 60)):
        game.update(1 / 60)
    return float(((game.camera.position - start) ** 2).sum() ** 0.5)


def test_no_perks_plain_round(tmp_path):
    game = game_with(tmp_path, None)
    assert game.round.duration == ROUND_SECONDS and game.round.reach == PICKUP_REACH
    assert game.round.perks == ()
    assert max(o.points for o in game.round.orbs if o.hard) == HARD_POINTS


def test_swift_overtime_and_magnet_change_the_round(tmp_path):
    plain = game_with(tmp_path, Loadout(("bounty", None, None)))
    boosted = game_with(tmp_path, Loadout(("swift", "overtime", "magnet")))
    assert boosted.round.duration == ROUND_SECONDS + 15
    assert boosted.round.reach > PICKUP_REACH
    assert boosted.round.perks == ("Swift", "Overtime", "Magnet")
    # The same keys, the same time: the swift camera flies 35 % further.
    assert flown(boosted, 0.5) == pytest.approx(SPEED_FACTOR * flown(plain, 0.5), rel=0.02)
    assert {o.points for o in plain.round.orbs if o.hard} == {2 * HARD_POINTS}


def test_last_stand_slows_the_clock_and_second_wind_adds_time(tmp_path):
    game = game_with(tmp_path, Loadout(("last_stand", "second_wind", None)))
    game.round.time_left = 30.0
    for _ in range(60):
        game.update(1 / 60)
    assert game.round.time_left == pytest.approx(29.0)
    game.round.time_left = 10.0
    for _ in range(60):
        game.update(1 / 60)
    assert game.round.time_left == pytest.approx(10.0 - LAST_STAND_RATE)
    orb = game.round.orbs[game.round.remaining[0]]
    game.camera.position[:] = orb.position  # fly into it
    before = game.round.time_left
    game.update(1 / 60)
    assert game.round.time_left == pytest.approx(before + 3.0 - LAST_STAND_RATE / 60)
