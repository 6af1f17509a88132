"""guikit: a retained-mode game GUI framework on SDL2 and OpenGL.

Importing guikit loads neither pysdl2, pygame nor PyOpenGL and touches no
display: the public names below are resolved lazily, on first use, and the
windowing and GL code lives in `guikit.backends` and `guikit.gl`. That keeps
guikit safe to embed in a pygame app, which brings its own SDL2.

The widget names come from `guikit.gui.EXPORTS` (the table a new widget is added
to); the rest are listed here. Type checkers read the imports under
TYPE_CHECKING (tests/project/test_foundation_package.py keeps them equal to the tables).
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

from guikit import _moved

_moved.install()  # before anything imports guikit.events, guikit.actions... (see _moved)

from guikit import gui  # noqa: E402 - after the old module names are installed
from guikit.gui import EXPORTS as _WIDGET_EXPORTS  # noqa: E402

if TYPE_CHECKING:
    from guikit.app import Application
    from guikit.gui import *  # noqa: F403 - every name of guikit.gui.__all__
    from guikit.input import KeyBindings
    from guikit.states import Screen, State, StateStack

__version__ = "0.2.0.dev0"
"""guikit's version: the one place it is written (the build reads it from here)."""

_OWN_EXPORTS = {
    "Screen": "guikit.states",
    "State": "guikit.states",
    "StateStack": "guikit.states",
    "KeyBindings": "guikit.input",
    "Application": "guikit.app",
}
_LAZY_EXPORTS = {**_WIDGET_EXPORTS, **_OWN_EXPORTS}


def __getattr__(name: str) -> Any:
    module_name = _LAZY_EXPORTS.get(name)
    if module_name is None:
        if name in gui.__all__:  # CATALOG, EXPORTS: guikit.gui's own
            return getattr(gui, name)
        raise AttributeError(f"module 'guikit' has no attribute {name!r}")
    value = getattr(importlib.import_module(module_name), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted({*globals(), *_LAZY_EXPORTS, *gui.__all__})


__all__ = ["Application", "KeyBindings", "Screen", "State", "StateStack", "__version__"]
__all__ += gui.__all__
