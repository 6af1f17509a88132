"""guikit: a retained-mode game GUI framework on SDL2 and OpenGL.

Importing guikit loads neither pysdl2, pygame nor PyOpenGL and touches no
display: the public names below are resolved lazily, on first use, and the
windowing and GL code lives in `guikit.backends` and `guikit.gl`. That keeps
guikit safe to embed in a pygame app, which brings its own SDL2.

The widget names come from `guikit.gui.EXPORTS` (the one list a new widget is
added to); the rest are listed here.
"""

from __future__ import annotations

import importlib
from typing import Any

from guikit.gui import EXPORTS as _WIDGET_EXPORTS

__version__ = "0.2.0.dev0"
"""guikit's version: the one place it is written (the build reads it from here)."""

_LAZY_EXPORTS = {
    **_WIDGET_EXPORTS,
    "State": "guikit.states",
    "StateStack": "guikit.states",
    "KeyBindings": "guikit.input",
    "Application": "guikit.app",
}


def __getattr__(name: str) -> Any:
    module_name = _LAZY_EXPORTS.get(name)
    if module_name is None:
        raise AttributeError(f"module 'guikit' has no attribute {name!r}")
    value = getattr(importlib.import_module(module_name), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted([*globals(), *_LAZY_EXPORTS])


__all__ = sorted([*_LAZY_EXPORTS, "__version__"])
