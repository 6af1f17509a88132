"""Helpers for the game tests: the demo on its own configuration, a round started, flying."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path
from typing import Any

from demo import build_app
from demo.game.autopilot import key_holds
from states import GAME


def demo_app(config: Path, size: tuple[int, int] = (640, 360)) -> Iterator[Any]:
    """The demo offscreen at `size`, keeping its settings in `config`; closed after (a fixture
    body: ``yield from demo_app(...)``)."""
    application = build_app(headless=True, size=size, config_dir=config)
    yield application
    application.close()


def start_game(app: Any, frames: int = 2) -> Any:
    """A fresh round on top of an empty stack, `frames` frames in; returns the GameState."""
    app.stack.clear()
    app.stack.push(GAME)
    app.stack.apply_pending_changes()
    app.run(frames=frames)
    return app.stack.top


def fly_to(drive, game, target) -> None:
    """Hold the movement keys that take the camera to `target` (through the Driver)."""
    for key, frames in key_holds(game, target):
        drive.hold(key, frames)
