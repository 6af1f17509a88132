"""Perks: three of six small advantages a player takes into a round, chosen on the Loadout.

`PERKS` are the six; a `Loadout` is the three slots, each empty or holding one
perk (a perk is in at most one slot). `effects_of(loadout)` says what the
chosen perks change in a round (`PerkEffects`): the Game state reads it.

The choice is saved as ``loadout.json`` beside the settings, with the same
guarantees (guikit.savefile): written atomically, and `load_loadout` never
raises. A missing file gives the default loadout; a corrupt one gives it too,
is moved aside to ``loadout.json.bad`` and logs one warning; an unknown or
repeated perk id is dropped alone (one warning), the rest kept.
"""

from __future__ import annotations

import dataclasses
import logging
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from guikit import savefile
from guikit.i18n import N_

logger = logging.getLogger(__name__)

LOADOUT_FILE = "loadout.json"
FORMAT_VERSION = 1
SLOTS = 3
"""How many perks a round takes."""


@dataclass(frozen=True)
class Perk:
    """One perk: its id (saved), its name and line of text (English messages, shown through
    `guikit.i18n.tr`), and its colour."""

    id: str
    name: str
    summary: str
    color: tuple[float, float, float, float]


PERKS: tuple[Perk, ...] = (
    Perk("swift", N_("Swift"), N_("Fly 35% faster"), (0.36, 0.78, 1.0, 1.0)),
    Perk("overtime", N_("Overtime"), N_("+15 s on the clock"), (1.0, 0.78, 0.30, 1.0)),
    Perk("magnet", N_("Magnet"), N_("Take orbs from further away"), (0.55, 0.90, 0.45, 1.0)),
    Perk("last_stand", N_("Last Stand"), N_("The clock slows in the last 20 s"),
         (0.95, 0.45, 0.40, 1.0)),
    Perk("second_wind", N_("Second Wind"), N_("Each orb adds 3 s to the clock"),
         (0.80, 0.80, 0.86, 1.0)),
    Perk("bounty", N_("Bounty"), N_("Magenta orbs are worth double"), (0.95, 0.40, 0.95, 1.0)),
)
"""The six perks, in the order the Loadout shows them."""

PERK_BY_ID = {perk.id: perk for perk in PERKS}

SPEED_FACTOR = 1.35
EXTRA_SECONDS = 15.0
REACH_BONUS = 0.6
"""Scene units added to the pickup reach (the base reach is demo.game.objective.PICKUP_REACH)."""
LAST_STAND_SECONDS = 20.0
LAST_STAND_RATE = 0.6
"""How fast the clock runs during the last stand (0.6: a second of play takes 0.6 s off)."""
BOUNTY_FACTOR = 2
SECONDS_PER_ORB = 3.0


@dataclass(frozen=True)
class Loadout:
    """The three slots, each a perk id or None."""

    slots: tuple[str | None, ...] = (None,) * SLOTS

    def __post_init__(self) -> None:
        if len(self.slots) != SLOTS:
            raise ValueError(f"a loadout has {SLOTS} slots, got {len(self.slots)}")
        chosen = [perk for perk in self.slots if perk is not None]
        unknown = [perk for perk in chosen if perk not in PERK_BY_ID]
        if unknown:
            raise ValueError(f"unknown perk(s) {unknown}; known: {', '.join(PERK_BY_ID)}")
        if len(set(chosen)) != len(chosen):
            raise ValueError(f"a perk may fill one slot only, got {self.slots}")

    @property
    def perks(self) -> tuple[Perk, ...]:
        """The chosen perks, in slot order."""
        return tuple(PERK_BY_ID[perk] for perk in self.slots if perk is not None)

    @property
    def full(self) -> bool:
        """Whether every slot holds a perk."""
        return all(perk is not None for perk in self.slots)

    def slot_of(self, perk_id: str) -> int | None:
        """The slot holding the perk, or None."""
        return self.slots.index(perk_id) if perk_id in self.slots else None

    def put(self, slot: int, perk_id: str) -> Loadout:
        """The loadout with `perk_id` in `slot`; from another slot it moves (the two swap).

        Raises:
            IndexError: for a slot out of range.
            ValueError: for an unknown perk.
        """
        if not 0 <= slot < SLOTS:
            raise IndexError(f"slot {slot} out of range 0..{SLOTS - 1}")
        if perk_id not in PERK_BY_ID:
            raise ValueError(f"unknown perk {perk_id!r}; known: {', '.join(PERK_BY_ID)}")
        slots = list(self.slots)
        came_from = self.slot_of(perk_id)
        if came_from is not None:
            slots[came_from] = slots[slot]
        slots[slot] = perk_id
        return Loadout(tuple(slots))

    def cleared(self, slot: int) -> Loadout:
        """The loadout with `slot` empty."""
        slots = list(self.slots)
        slots[slot] = None
        return Loadout(tuple(slots))


DEFAULT_LOADOUT = Loadout()
"""A new player's loadout: no perks until they choose some (a round without any plays as
the plain game)."""


@dataclass(frozen=True)
class PerkEffects:
    """What a round's perks change (the neutral values: no perks)."""

    speed_factor: float = 1.0
    extra_seconds: float = 0.0
    reach_bonus: float = 0.0
    last_stand_seconds: float = 0.0
    last_stand_rate: float = 1.0
    seconds_per_orb: float = 0.0
    hard_points_factor: int = 1

    def clock_rate(self, seconds_left: float) -> float:
        """How fast the round's clock runs with `seconds_left` on it."""
        if seconds_left <= self.last_stand_seconds:
            return self.last_stand_rate
        return 1.0


def effects_of(loadout: Loadout | None) -> PerkEffects:
    """The effects of the loadout's perks (none for None)."""
    chosen = set() if loadout is None else {perk.id for perk in loadout.perks}
    return PerkEffects(
        speed_factor=SPEED_FACTOR if "swift" in chosen else 1.0,
        extra_seconds=EXTRA_SECONDS if "overtime" in chosen else 0.0,
        reach_bonus=REACH_BONUS if "magnet" in chosen else 0.0,
        last_stand_seconds=LAST_STAND_SECONDS if "last_stand" in chosen else 0.0,
        last_stand_rate=LAST_STAND_RATE if "last_stand" in chosen else 1.0,
        seconds_per_orb=SECONDS_PER_ORB if "second_wind" in chosen else 0.0,
        hard_points_factor=BOUNTY_FACTOR if "bounty" in chosen else 1,
    )


def boosted_orbs(orbs: list[Any], effects: PerkEffects) -> list[Any]:
    """The round's orbs with the hard (magenta) ones worth what the perks make them."""
    factor = effects.hard_points_factor
    if factor == 1:
        return orbs
    return [dataclasses.replace(orb, points=orb.points * factor) if orb.hard else orb
            for orb in orbs]


# -- saving -------------------------------------------------------------------------------------


def save_loadout(loadout: Loadout, directory: str | Path) -> Path:
    """Write the loadout atomically to `directory`/loadout.json and return the path."""
    target = Path(directory) / LOADOUT_FILE
    savefile.write_json_atomically(target, {"version": FORMAT_VERSION,
                                            "slots": list(loadout.slots)})
    return target


def load_loadout(directory: str | Path) -> Loadout:
    """The saved loadout, or the default one (never raises; see the module docstring)."""
    target = Path(directory) / LOADOUT_FILE
    data, problems = savefile.read_json_object(target)
    if data is None:
        if problems:
            kept = savefile.move_aside(target)
            logger.warning("ignored %s (%s); %s; using the default loadout",
                           target, "; ".join(problems), kept)
        return DEFAULT_LOADOUT
    slots = data.get("slots")
    if not isinstance(slots, list) or len(slots) != SLOTS:
        logger.warning("ignored %s: 'slots' is not a list of %d perk ids; using the default "
                       "loadout", target, SLOTS)
        return DEFAULT_LOADOUT
    kept_slots: list[str | None] = []
    for value in slots:
        good = isinstance(value, str) and value in PERK_BY_ID and value not in kept_slots
        if value is not None and not good:
            logger.warning("%s: dropped slot value %r (not a perk id, or repeated)", target,
                           value)
        kept_slots.append(value if good else None)
    return Loadout(tuple(kept_slots))


__all__ = ["DEFAULT_LOADOUT", "LOADOUT_FILE", "PERKS", "PERK_BY_ID", "SLOTS", "Loadout", "Perk",
           "PerkEffects", "boosted_orbs", "effects_of", "load_loadout", "save_loadout"]
