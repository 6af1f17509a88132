"""Key holds that fly the Game state's camera to a point: for the offscreen tour and tests.

The camera's axes do not change while it only moves (turning is what changes
them), so holding the sideways, up and forward keys one after the other adds
up to the displacement. Each hold is rounded to whole fixed steps. Sideways
and up come first, so a path to an orb among the columns runs along an aisle
before it closes in.
"""

from __future__ import annotations

from collections.abc import Iterable

import numpy as np

from guikit.events import Key

from .._layout import states_module
from .actions import Action

MOVE_SPEED = states_module("game").MOVE_SPEED

STEP_SECONDS = 1.0 / 60.0
"""The Application's fixed step: one key-held frame moves the camera this long."""


def key_holds(game: object, target: Iterable[float]) -> list[tuple[Key, int]]:
    """(key, frames) holds that take `game`'s camera to `target` with the bound keys.

    Args:
        game: the Game state (`states.game.GameState`).
        target: the point to reach, in scene units.
    """
    camera = game.camera
    delta = np.asarray(tuple(target), dtype=np.float64) - camera.position
    # The round's perks may speed the flight up (Swift): the holds follow the game as played.
    step = MOVE_SPEED * getattr(getattr(game, "perks", None), "speed_factor", 1.0) * STEP_SECONDS
    holds = []
    for axis, plus, minus in ((camera.right, Action.MOVE_RIGHT, Action.MOVE_LEFT),
                              (camera.up, Action.MOVE_UP, Action.MOVE_DOWN),
                              (camera.forward, Action.MOVE_FORWARD, Action.MOVE_BACK)):
        amount = float(delta @ axis)
        frames = round(abs(amount) / step)
        key = game.bindings.key_for(plus if amount > 0 else minus)
        if frames and key is not None:
            holds.append((key, frames))
    return holds


def nearest_orb(game: object) -> tuple[float, float, float] | None:
    """The position of the uncollected orb nearest the camera, or None when none is left."""
    remaining = [game.round.orbs[i].position for i in game.round.remaining]
    if not remaining:
        return None
    here = game.camera.position
    return min(remaining, key=lambda p: float(np.linalg.norm(np.asarray(p) - here)))


__all__ = ["STEP_SECONDS", "key_holds", "nearest_orb"]
