"""Orb placement, the round's clock and score, without a window."""

from __future__ import annotations

import numpy as np
import pytest

from demo.game.collision import arena_for_scene
from demo.game.game_scene import shared_demo_scene
from demo.game.objective import (
    EASY_POINTS,
    HARD_POINTS,
    ORB_RADIUS,
    PICKUP_REACH,
    TIME_BONUS_PER_SECOND,
    Orb,
    Round,
    RoundResult,
    format_time,
    place_orbs,
)


@pytest.fixture(scope="module")
def arena():
    return arena_for_scene(shared_demo_scene())


def test_a_seed_gives_the_same_layout_and_another_seed_a_different_one(arena):
    first, again, other = place_orbs(arena, 3), place_orbs(arena, 3), place_orbs(arena, 4)
    assert first == again
    assert [o.position for o in first] != [o.position for o in other]


def test_every_orb_is_reachable_and_a_few_are_hard(arena):
    for seed in range(20):
        orbs = place_orbs(arena, seed)
        assert sum(o.hard for o in orbs) == 3 and len(orbs) == 11
        for orb in orbs:
            # The camera's sphere fits where the orb floats, inside the arena.
            assert arena.is_clear(orb.position), (seed, orb)
        hard_heights = [o.position[1] for o in orbs if o.hard]
        easy_heights = [o.position[1] for o in orbs if not o.hard]
        assert max(easy_heights) < 2.5  # flying height; the hard ones want a climb or a dive
        assert all(h > 3.0 or h < 0.8 for h in hard_heights), seed
        positions = np.array([o.position for o in orbs])
        gaps = np.linalg.norm(positions[:, None] - positions[None], axis=2) + np.eye(len(orbs)) * 99
        assert gaps.min() > 1.0  # no two orbs on top of each other


def test_touching_an_orb_scores_it_once():
    game = Round([Orb((0.0, 1.0, 0.0), EASY_POINTS), Orb((5.0, 1.0, 0.0), HARD_POINTS, True)],
                 duration=30.0)
    reach = 0.3 + ORB_RADIUS + PICKUP_REACH
    assert game.collect_near((0.0, 1.0, reach + 0.01), 0.3) == []
    assert game.collect_near((0.0, 1.0, reach - 0.01), 0.3) == [0]
    assert game.collect_near((0.0, 1.0, 0.0), 0.3) == []  # already taken
    assert game.score == EASY_POINTS and not game.finished
    game.tick(10.0)
    assert game.collect_near((5.0, 1.0, 0.0), 0.3) == [1]
    assert game.cleared and game.finished
    assert game.bonus == 20 * TIME_BONUS_PER_SECOND
    assert game.score == EASY_POINTS + HARD_POINTS + game.bonus
    result = RoundResult.of(game)
    assert (result.collected, result.total, result.seconds) == (2, 2, 10.0)


def test_the_clock_runs_out_and_warns_on_the_last_seconds():
    game = Round([Orb((0.0, 1.0, 0.0), EASY_POINTS)], duration=12.0)
    marks = []
    for _ in range(12 * 60 + 5):
        marks += game.tick(1 / 60)
    assert marks == [10, 5, 4, 3, 2, 1]
    assert game.time_left == 0.0 and game.finished and not game.cleared
    assert game.collect_near((0.0, 1.0, 0.0), 0.3) == []  # too late
    assert game.tick(float("nan")) == [] and game.tick(-1) == []


def test_a_round_needs_a_positive_finite_length():
    for bad in (0.0, -5.0, float("inf"), float("nan")):
        with pytest.raises(ValueError, match="positive time"):
            Round([], duration=bad)


def test_time_reads_as_minutes_and_seconds_rounded_up():
    assert format_time(90.0) == "1:30"
    assert format_time(59.01) == "1:00"
    assert format_time(0.2) == "0:01"
    assert format_time(0.0) == "0:00"
    assert format_time(float("nan")) == "0:00"
