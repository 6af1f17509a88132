"""The widget hierarchy: Component, Container, the layout boxes and the widgets.

Widgets can be created, navigated, laid out and activated with no window and no
GL context; only drawing needs a Renderer.

`EXPORTS` is the one list of public widget names: adding a widget is one module
plus one line here (guikit's own lazy exports are built from this table).
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    # What type checkers see: the same names as EXPORTS (tests/project/test_foundation_package.py
    # keeps the two equal); at run time each is imported on first use.
    from guikit.gui.button import Button, ButtonState
    from guikit.gui.catalog import CATALOG
    from guikit.gui.checkbox import Checkbox
    from guikit.gui.component import Component
    from guikit.gui.container import Container, NavigationKeys
    from guikit.gui.dialog import Dialog
    from guikit.gui.dropdown import Dropdown
    from guikit.gui.image import Image
    from guikit.gui.label import Label
    from guikit.gui.layout import Grid, HBox, LayoutBox, VBox
    from guikit.gui.list_view import ListView
    from guikit.gui.panel import Panel, PanelStyle
    from guikit.gui.popup import Popup, PopupLayer
    from guikit.gui.progress_bar import ProgressBar
    from guikit.gui.properties import Observable
    from guikit.gui.rich_text import RichText
    from guikit.gui.root import Root
    from guikit.gui.scroll_view import ScrollView
    from guikit.gui.selector import Selector
    from guikit.gui.slider import Slider
    from guikit.gui.spacer import Spacer
    from guikit.gui.tabs import Tabs
    from guikit.gui.text_area import TextArea
    from guikit.gui.text_input import TextInput
    from guikit.gui.toggle_switch import ToggleSwitch
    from guikit.gui.tooltip import Tooltip, TooltipLayer
    from guikit.gui.weak import CallbackSlot, weak_callback
    from guikit.gui.window import Window, WindowLayer, WindowStyle

EXPORTS = {
    "Button": "guikit.gui.button",
    "ButtonState": "guikit.gui.button",
    "CallbackSlot": "guikit.gui.weak",
    "Checkbox": "guikit.gui.checkbox",
    "Component": "guikit.gui.component",
    "Container": "guikit.gui.container",
    "Dialog": "guikit.gui.dialog",
    "Dropdown": "guikit.gui.dropdown",
    "Grid": "guikit.gui.layout",
    "HBox": "guikit.gui.layout",
    "Image": "guikit.gui.image",
    "Label": "guikit.gui.label",
    "LayoutBox": "guikit.gui.layout",
    "ListView": "guikit.gui.list_view",
    "NavigationKeys": "guikit.gui.container",
    "Observable": "guikit.gui.properties",
    "Panel": "guikit.gui.panel",
    "PanelStyle": "guikit.gui.panel",
    "Popup": "guikit.gui.popup",
    "PopupLayer": "guikit.gui.popup",
    "ProgressBar": "guikit.gui.progress_bar",
    "RichText": "guikit.gui.rich_text",
    "Root": "guikit.gui.root",
    "ScrollView": "guikit.gui.scroll_view",
    "Selector": "guikit.gui.selector",
    "Slider": "guikit.gui.slider",
    "Spacer": "guikit.gui.spacer",
    "Tabs": "guikit.gui.tabs",
    "TextArea": "guikit.gui.text_area",
    "TextInput": "guikit.gui.text_input",
    "ToggleSwitch": "guikit.gui.toggle_switch",
    "Tooltip": "guikit.gui.tooltip",
    "TooltipLayer": "guikit.gui.tooltip",
    "VBox": "guikit.gui.layout",
    "Window": "guikit.gui.window",
    "WindowLayer": "guikit.gui.window",
    "WindowStyle": "guikit.gui.window",
    "weak_callback": "guikit.gui.weak",
}
"""Public name -> the module that defines it."""


def __getattr__(name: str) -> Any:
    if name == "CATALOG":  # not a widget: the table of them (guikit.gui.catalog)
        value = importlib.import_module("guikit.gui.catalog").CATALOG
        globals()[name] = value
        return value
    module_name = EXPORTS.get(name)
    if module_name is None:
        raise AttributeError(f"module 'guikit.gui' has no attribute {name!r}")
    value = getattr(importlib.import_module(module_name), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted({*globals(), *EXPORTS, "CATALOG"})


__all__ = [
    "CATALOG",
    "EXPORTS",
    "Button",
    "ButtonState",
    "CallbackSlot",
    "Checkbox",
    "Component",
    "Container",
    "Dialog",
    "Dropdown",
    "Grid",
    "HBox",
    "Image",
    "Label",
    "LayoutBox",
    "ListView",
    "NavigationKeys",
    "Observable",
    "Panel",
    "PanelStyle",
    "Popup",
    "PopupLayer",
    "ProgressBar",
    "RichText",
    "Root",
    "ScrollView",
    "Selector",
    "Slider",
    "Spacer",
    "Tabs",
    "TextArea",
    "TextInput",
    "ToggleSwitch",
    "Tooltip",
    "TooltipLayer",
    "VBox",
    "Window",
    "WindowLayer",
    "WindowStyle",
    "weak_callback",
]
