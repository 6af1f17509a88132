"""The game's objective: glowing orbs to collect among the columns before the time runs out.

`place_orbs(arena, seed)` puts them at spots picked from hand-made candidate
areas (the aisles between the columns, the outer lanes, and a few hard ones:
on top of the spheres, above the knot, up in the corners), jittered by a seeded
random generator, so a seed gives the same layout on every machine. `Round`
keeps the score and the clock; it is pure logic, ticked by the Game state.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass, field

import numpy as np

from .collision import Arena

ROUND_SECONDS = 90.0
"""How long a round lasts."""

ORB_RADIUS = 0.22
"""How big an orb is drawn; it is picked up when the camera's sphere touches its glow."""

PICKUP_REACH = 0.35
"""Extra distance beyond both radii at which an orb counts as touched."""

EASY_POINTS = 100
HARD_POINTS = 250
TIME_BONUS_PER_SECOND = 10
"""Points for every whole second left when the last orb is taken."""

WARNING_SECONDS = (10, 5, 4, 3, 2, 1)
"""Seconds left at which the time-running-out cue sounds."""

DEFAULT_SEED = 7
EASY_COUNT = 8
HARD_COUNT = 3

# Candidate centres (x, y, z) before jitter. Easy: flying height in the open.
_EASY_SPOTS = (
    *((x, y, z)
      for z in (-10.0, -5.0, 0.0, 5.0, 10.0)
      for x, y in ((-2.5, 1.6), (2.5, 1.6), (-7.5, 1.2), (7.5, 1.2))),
    (0.0, 1.5, -7.5), (0.0, 1.5, 7.5),
)
# Hard: on top of a sphere (fly up and over), above the knot, high in a corner, tucked
# low between a column and the pedestal.
_HARD_SPOTS = (
    (-5.0, 4.45, -5.0), (5.0, 4.45, 0.0), (-5.0, 4.45, 10.0), (5.0, 4.45, -10.0),
    (0.0, 3.3, 0.0), (-9.3, 6.5, 14.3), (9.3, 6.5, -14.3), (2.8, 0.45, 1.8),
)
_JITTER = 0.45


@dataclass(frozen=True)
class Orb:
    """One orb: where it floats and what it is worth."""

    position: tuple[float, float, float]
    points: int
    hard: bool = False


def place_orbs(arena: Arena, seed: int = DEFAULT_SEED, easy: int = EASY_COUNT,
               hard: int = HARD_COUNT) -> list[Orb]:
    """Pick `easy` + `hard` orb spots for `seed` (the same seed, the same layout).

    Every spot is where the camera can reach it: its sphere fits there, so
    flying into the orb is possible.

    Raises:
        ValueError: for more orbs than candidate spots.
    """
    if easy > len(_EASY_SPOTS) or hard > len(_HARD_SPOTS) or easy < 0 or hard < 0:
        raise ValueError(f"cannot place {easy} easy and {hard} hard orbs: there are "
                         f"{len(_EASY_SPOTS)} and {len(_HARD_SPOTS)} spots")
    rng = np.random.default_rng(seed)
    orbs = [Orb(spot, EASY_POINTS) for spot in _pick(rng, arena, _EASY_SPOTS, easy)]
    orbs += [Orb(spot, HARD_POINTS, hard=True) for spot in _pick(rng, arena, _HARD_SPOTS, hard)]
    return orbs


def _pick(rng: np.random.Generator, arena: Arena, spots: tuple[tuple[float, float, float], ...],
          count: int) -> list[tuple[float, float, float]]:
    chosen: list[tuple[float, float, float]] = []
    for index in rng.permutation(len(spots))[:count]:
        base = np.array(spots[int(index)])
        for _ in range(8):  # jitter, but never into a collider: fall back to the spot itself
            spot = arena.clamp(base + rng.uniform(-_JITTER, _JITTER, 3) * (1.0, 0.4, 1.0))
            if arena.is_clear(spot):
                break
        else:
            spot = arena.resolve(base)
        chosen.append((round(float(spot[0]), 3), round(float(spot[1]), 3),
                       round(float(spot[2]), 3)))
    return chosen


@dataclass
class Round:
    """Score, clock and orbs of one round.

    Attributes:
        orbs: every orb of the round.
        collected: indices of the orbs taken so far.
        score: points so far (orbs, plus the time bonus at a clear).
        time_left: seconds left on the clock.
        duration: the round's length in seconds.
        reach: how far beyond the camera's and the orb's radii an orb is taken.
        perks: the names of the perks the round was played with (demo.game.perks).
    """

    orbs: list[Orb]
    duration: float = ROUND_SECONDS
    collected: set[int] = field(default_factory=set)
    score: int = 0
    time_left: float = -1.0
    bonus: int = 0
    reach: float = PICKUP_REACH
    perks: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        if not (math.isfinite(self.duration) and self.duration > 0):
            raise ValueError(f"a round must last a positive time, got {self.duration!r} s")
        if self.time_left < 0:
            self.time_left = self.duration

    @property
    def remaining(self) -> list[int]:
        """Indices of the orbs still to take."""
        return [i for i in range(len(self.orbs)) if i not in self.collected]

    @property
    def finished(self) -> bool:
        """True once the clock has run out or every orb is taken."""
        return self.time_left <= 0.0 or not self.remaining

    @property
    def cleared(self) -> bool:
        """True when every orb was taken."""
        return not self.remaining

    @property
    def elapsed(self) -> float:
        """Seconds played."""
        return self.duration - max(0.0, self.time_left)

    def tick(self, dt: float) -> list[int]:
        """Run the clock by `dt`; the warning marks (whole seconds left) it crossed."""
        if self.finished or not (dt > 0 and math.isfinite(dt)):
            return []
        before = self.time_left
        self.time_left = max(0.0, before - dt)
        return [mark for mark in WARNING_SECONDS if self.time_left < mark <= before]

    def collect_near(self, position: Iterable[float], camera_radius: float) -> list[int]:
        """Take every orb the camera's sphere at `position` touches; their indices."""
        if self.finished:
            return []
        p = np.asarray(tuple(position), dtype=np.float64)
        reach = camera_radius + ORB_RADIUS + self.reach
        taken = []
        for index in self.remaining:
            if float(np.linalg.norm(p - np.asarray(self.orbs[index].position))) <= reach:
                self.collected.add(index)
                self.score += self.orbs[index].points
                taken.append(index)
        if taken and self.cleared:
            self.bonus = TIME_BONUS_PER_SECOND * int(self.time_left)
            self.score += self.bonus
        return taken


@dataclass(frozen=True)
class RoundResult:
    """What the Results screen shows: the score, the time, the orbs."""

    score: int
    seconds: float
    collected: int
    total: int
    cleared: bool
    bonus: int = 0
    perks: tuple[str, ...] = ()

    @classmethod
    def of(cls, game_round: Round) -> RoundResult:
        """The result of a finished (or abandoned) round."""
        return cls(game_round.score, game_round.elapsed, len(game_round.collected),
                   len(game_round.orbs), game_round.cleared, game_round.bonus,
                   game_round.perks)


def format_time(seconds: float) -> str:
    """Seconds as M:SS (rounded up, so 0:01 shows until the clock really ends)."""
    whole = max(0, math.ceil(seconds - 1e-9)) if math.isfinite(seconds) else 0
    return f"{whole // 60}:{whole % 60:02d}"


__all__ = ["DEFAULT_SEED", "EASY_POINTS", "HARD_POINTS", "ORB_RADIUS", "PICKUP_REACH",
           "ROUND_SECONDS", "TIME_BONUS_PER_SECOND", "WARNING_SECONDS", "Orb", "Round",
           "RoundResult", "format_time", "place_orbs"]
