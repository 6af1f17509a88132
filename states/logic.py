"""The game's logic (demo/game/), reached from the screens under the name that fits.

The screens live in states/ and the game they show in demo/game/ (collision, the
round, the scene, high scores, preferences, sound...). In a checkout the two are
the top-level packages `states` and `demo`; installed, they are `guikit_demo.states`
and `guikit_demo` (see setup.py), and a relative import cannot go from the one to
the other in both. So the screens take the game's modules from here::

    from .logic import highscores, sound

Each name is the module of demo/game/ it names, imported on first use: under
`guikit_demo.game` when states/ was imported as `guikit_demo.states`, else under
`demo.game` (the checkout), the same module objects the rest of the demo and the
tests import.
"""

from __future__ import annotations

import importlib
from pathlib import Path
from types import ModuleType

_CHECKOUT_GAME = Path(__file__).resolve().parent.parent / "demo" / "game"

GAME_PACKAGE = "guikit_demo.game" if __name__.startswith("guikit_demo.") else "demo.game"
"""The import name of the game's package ("demo.game" in a checkout)."""


def game_module(name: str) -> ModuleType:
    """The module `name` of the game's package (demo/game/).

    Raises:
        ImportError: when there is no such module, or, in a checkout, when the name
            "demo" finds some other package (a `demo.py` earlier on the path).
    """
    module = importlib.import_module(f"{GAME_PACKAGE}.{name}")
    if GAME_PACKAGE == "demo.game" and _CHECKOUT_GAME.is_dir():
        found = Path(getattr(module, "__file__", None) or "?").resolve().parent
        if found != _CHECKOUT_GAME:
            raise ImportError(f"the demo's screens need its game package at {_CHECKOUT_GAME}, "
                              f"but {module.__name__} was found at {found}")
    return module


def __getattr__(name: str) -> ModuleType:
    if name.startswith("__"):
        raise AttributeError(name)
    try:
        module = game_module(name)
    except ModuleNotFoundError as error:
        if error.name != f"{GAME_PACKAGE}.{name}":
            raise
        raise AttributeError(f"the game package {GAME_PACKAGE} has no module {name!r}") from None
    globals()[name] = module
    return module


__all__ = ["GAME_PACKAGE", "game_module"]
