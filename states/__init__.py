"""The demo game's states: title, menu, settings, game and pause.

`register_states(stack)` registers them all under their ids, so
``stack.push(TITLE)`` starts the game.
"""

from __future__ import annotations

from guikit.states import StateStack

TITLE = "title"
MENU = "menu"
SETTINGS = "settings"
GAME = "game"
PAUSE = "pause"
STATE_IDS = (TITLE, MENU, SETTINGS, GAME, PAUSE)


def register_states(stack: StateStack) -> None:
    """Register the demo's five states on `stack` under the ids above."""
    from .game import GameState
    from .menu import MenuState
    from .pause import PauseState
    from .settings import SettingsState
    from .title import TitleState

    stack.register(TITLE, TitleState)
    stack.register(MENU, MenuState)
    stack.register(SETTINGS, SettingsState)
    stack.register(GAME, GameState)
    stack.register(PAUSE, PauseState)


__all__ = ["GAME", "MENU", "PAUSE", "SETTINGS", "STATE_IDS", "TITLE", "register_states"]
