"""guikit: a retained-mode game GUI framework on SDL2 and OpenGL.

Importing guikit loads neither pysdl2, pygame nor PyOpenGL and touches no
display: the public names below are resolved lazily, on first use, and the
windowing and GL code lives in `guikit.backends` and `guikit.gl`. That keeps
guikit safe to embed in a pygame app, which brings its own SDL2.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

__version__ = "0.1.0"

_LAZY_EXPORTS = {
    "Component": "guikit.gui.component",
    "Container": "guikit.gui.container",
    "Label": "guikit.gui.label",
    "Button": "guikit.gui.button",
    "ButtonState": "guikit.gui.button",
    "State": "guikit.states",
    "StateStack": "guikit.states",
    "KeyBindings": "guikit.input",
    "Application": "guikit.app",
}

if TYPE_CHECKING:
    from guikit.app import Application
    from guikit.gui.button import Button, ButtonState
    from guikit.gui.component import Component
    from guikit.gui.container import Container
    from guikit.gui.label import Label
    from guikit.input import KeyBindings
    from guikit.states import State, StateStack


def __getattr__(name: str) -> Any:
    module_name = _LAZY_EXPORTS.get(name)
    if module_name is None:
        raise AttributeError(f"module 'guikit' has no attribute {name!r}")
    value = getattr(importlib.import_module(module_name), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted([*globals(), *_LAZY_EXPORTS])


__all__ = [
    "Application",
    "Button",
    "ButtonState",
    "Component",
    "Container",
    "KeyBindings",
    "Label",
    "State",
    "StateStack",
    "__version__",
]
