"""The demo game's states: title, menu, settings, loadout, game, pause, results, high scores
and the how-to-play page and the intro before the first round.

`register_states(stack)` registers them all under their ids, so
``stack.push(TITLE)`` starts the game.
"""

from __future__ import annotations

from guikit.states import StateStack

from .ids import (
    GAME,
    HIGHSCORES,
    HOWTOPLAY,
    INTRO,
    LOADOUT,
    MENU,
    PAUSE,
    RESULTS,
    SETTINGS,
    STATE_IDS,
    TITLE,
)


def register_states(stack: StateStack) -> None:
    """Register the demo's states on `stack` under the ids above."""
    from .game import GameState
    from .highscores_state import HighScoresState
    from .howtoplay import HowToPlayState
    from .intro import IntroState
    from .loadout import LoadoutScreen
    from .logic import assist
    from .menu import MenuState
    from .pause import PauseState
    from .results import ResultsState
    from .settings import SettingsState
    from .title import TitleState

    # In screen-reader mode each new screen starts with the focus on its first control.
    first = assist.first_focus
    stack.register(TITLE, first(TitleState))
    stack.register(MENU, first(MenuState))
    stack.register(SETTINGS, first(SettingsState))
    stack.register(GAME, first(GameState))
    stack.register(PAUSE, first(PauseState))
    stack.register(RESULTS, first(ResultsState))
    stack.register(HIGHSCORES, first(HighScoresState))
    stack.register(HOWTOPLAY, first(HowToPlayState))
    stack.register(INTRO, first(IntroState))
    stack.register(LOADOUT, first(LoadoutScreen))


__all__ = ["GAME", "HIGHSCORES", "HOWTOPLAY", "INTRO", "LOADOUT", "MENU", "PAUSE", "RESULTS",
           "SETTINGS", "STATE_IDS", "TITLE", "register_states"]
