"""Helpers for the game tests: fly the camera to a point with held movement keys."""

from __future__ import annotations

from demo.game.autopilot import key_holds


def fly_to(drive, game, target) -> None:
    """Hold the movement keys that take the camera to `target` (through the Driver)."""
    for key, frames in key_holds(game, target):
        drive.hold(key, frames)
