"""The widget hierarchy: Component, Container, Label, Button.

Widgets can be created, navigated and activated with no window and no GL
context; only drawing needs a Renderer.
"""

from __future__ import annotations

from guikit.gui.button import Button, ButtonState
from guikit.gui.component import Component
from guikit.gui.container import Container, NavigationKeys
from guikit.gui.label import Label

__all__ = ["Button", "ButtonState", "Component", "Container", "Label", "NavigationKeys"]
