"""Helpers for the game tests: fly the camera to a point with held movement keys."""

from __future__ import annotations

import numpy as np

from states.actions import Action
from states.game import MOVE_SPEED

FRAME = 1.0 / 60.0


def key_holds(game, target) -> list[tuple[object, int]]:
    """(key, frames) holds that take the game's camera to `target`: sideways, up, then forward.

    The camera's axes do not change while it only moves, so the three holds add
    up to the displacement (each rounded to whole frames).
    """
    camera = game.camera
    delta = np.asarray(target, dtype=np.float64) - camera.position
    step = MOVE_SPEED * FRAME
    key = game.bindings.key_for
    holds = []
    for axis, plus, minus in ((camera.right, Action.MOVE_RIGHT, Action.MOVE_LEFT),
                              (camera.up, Action.MOVE_UP, Action.MOVE_DOWN),
                              (camera.forward, Action.MOVE_FORWARD, Action.MOVE_BACK)):
        amount = float(delta @ axis)
        frames = round(abs(amount) / step)
        if frames:
            holds.append((key(plus if amount > 0 else minus), frames))
    return holds


def fly_to(drive, game, target) -> None:
    """Hold the movement keys that take the camera to `target` (through the Driver)."""
    for key, frames in key_holds(game, target):
        drive.hold(key, frames)
