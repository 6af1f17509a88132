"""The demo game's states: title, menu, settings, game, pause, results and high scores.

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
RESULTS = "results"
HIGHSCORES = "highscores"
STATE_IDS = (TITLE, MENU, SETTINGS, GAME, PAUSE, RESULTS, HIGHSCORES)


def register_states(stack: StateStack) -> None:
    """Register the demo's states on `stack` under the ids above."""
    from states.game import GameState
    from states.highscores_state import HighScoresState
    from states.menu import MenuState
    from states.pause import PauseState
    from states.results import ResultsState
    from states.settings import SettingsState
    from states.title import TitleState

    stack.register(TITLE, TitleState)
    stack.register(MENU, MenuState)
    stack.register(SETTINGS, SettingsState)
    stack.register(GAME, GameState)
    stack.register(PAUSE, PauseState)
    stack.register(RESULTS, ResultsState)
    stack.register(HIGHSCORES, HighScoresState)


__all__ = ["GAME", "HIGHSCORES", "MENU", "PAUSE", "RESULTS", "SETTINGS", "STATE_IDS", "TITLE",
           "register_states"]
