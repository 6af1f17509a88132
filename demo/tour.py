"""The offscreen tour: the demo played from Title to Exit with posted events.

With no display nobody can press keys, so `python -m demo` plays this instead:
every screen is visited the way a player would (keyboard for the menus, a held
key to fly the camera) and a screenshot of each is saved.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING

from guikit.events import Key, KeyPressed, KeyReleased

from ._layout import states_module

Action = states_module("actions").Action

if TYPE_CHECKING:
    from guikit.app import Application

SETTLE_FRAMES = 4
"""Frames run after each input, so the screen shows its result."""


class Tour:
    """Drives an Application with posted events and saves screenshots.

    Args:
        app: an application built by `demo.build_app`, showing the title.
        out_dir: where the screenshots go (created if missing).
        report: called with each screenshot's path as it is saved.
    """

    def __init__(self, app: Application, out_dir: Path,
                 report: Callable[[Path], None] | None = None) -> None:
        self.app = app
        self.out_dir = Path(out_dir)
        self.report = report
        self.shots: list[Path] = []

    def tap(self, key: Key, frames: int = SETTLE_FRAMES) -> None:
        """Press and release a key, then run a few frames."""
        self.app.post(KeyPressed(key))
        self.app.post(KeyReleased(key))
        self.app.run(frames=frames)

    def hold(self, key: Key, frames: int) -> None:
        """Hold a key down for `frames` frames, then release it."""
        self.app.post(KeyPressed(key))
        self.app.run(frames=frames)
        self.app.post(KeyReleased(key))
        self.app.run(frames=1)

    def shot(self, name: str) -> Path:
        """Save what the window shows as ``NN-name.png``."""
        self.out_dir.mkdir(parents=True, exist_ok=True)
        path = self.app.screenshot(self.out_dir / f"{len(self.shots) + 1:02d}-{name}.png")
        self.shots.append(path)
        if self.report is not None:
            self.report(path)
        return path

    def play(self) -> list[Path]:
        """Title, menu, settings (rebind Move Forward; each tab), game, pause (and its
        back-to-menu question), menu, exit."""
        app = self.app
        bindings = app.context.bindings
        app.run(frames=SETTLE_FRAMES)
        self.shot("title")
        self.tap(Key.RETURN)
        self.shot("menu")
        self.tap(Key.DOWN)
        self.tap(Key.RETURN)
        self.shot("settings")
        self.tap(Key.RETURN)  # Move Forward waits for its new key
        new_key = Key.J if bindings.key_for(Action.MOVE_FORWARD) != Key.J else Key.W
        self.tap(new_key)
        self.shot("settings-rebound")
        self.tap(Key.E)  # the next tab: Graphics
        self.shot("settings-graphics")
        self.tap(Key.E)  # Audio
        self.shot("settings-audio")
        self.tap(Key.ESCAPE)  # back to the menu, where Settings is still selected
        self.tap(Key.UP)
        self.tap(Key.RETURN)  # Play
        self.hold(new_key, 45)
        self.shot("game")
        app.post(KeyPressed(Key.ESCAPE))
        app.post(KeyReleased(Key.ESCAPE))
        app.run(frames=SETTLE_FRAMES)
        self.shot("pause")
        self.tap(Key.DOWN)
        self.tap(Key.DOWN)
        self.tap(Key.RETURN)  # Back to menu: a dialog asks first
        self.shot("pause-confirm")
        self.tap(Key.RETURN)  # its first button: Back to menu
        self.shot("menu-again")
        self.tap(Key.DOWN)
        self.tap(Key.DOWN)
        self.tap(Key.RETURN)  # Exit: the stack empties and the application closes
        return self.shots


__all__ = ["SETTLE_FRAMES", "Tour"]
