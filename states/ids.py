"""The ids the demo's states are registered under (`states.register_states`).

Screens push each other by these constants, never by string literals, so a
misspelt id is a NameError where it is written, not a KeyError at the push.
"""

from __future__ import annotations

TITLE = "title"
MENU = "menu"
SETTINGS = "settings"
GAME = "game"
PAUSE = "pause"
RESULTS = "results"
HIGHSCORES = "highscores"
HOWTOPLAY = "howtoplay"
INTRO = "intro"
LOADOUT = "loadout"
STATE_IDS = (TITLE, MENU, SETTINGS, GAME, PAUSE, RESULTS, HIGHSCORES, HOWTOPLAY, INTRO,
             LOADOUT)

__all__ = ["GAME", "HIGHSCORES", "HOWTOPLAY", "INTRO", "LOADOUT", "MENU", "PAUSE", "RESULTS",
           "SETTINGS", "STATE_IDS", "TITLE"]
