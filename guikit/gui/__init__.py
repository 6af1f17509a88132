"""The widget hierarchy: Component, Container, the layout boxes and the widgets.

Widgets can be created, navigated, laid out and activated with no window and no
GL context; only drawing needs a Renderer.

`EXPORTS` is the one list of public widget names: adding a widget is one module
plus one line here (guikit's own lazy exports are built from this table).
"""

from __future__ import annotations

import importlib
from typing import Any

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
    "ScrollView": "guikit.gui.scroll_view",
    "Selector": "guikit.gui.selector",
    "Slider": "guikit.gui.slider",
    "Spacer": "guikit.gui.spacer",
    "Tabs": "guikit.gui.tabs",
    "TextArea": "guikit.gui.text_area",
    "TextInput": "guikit.gui.text_input",
    "Tooltip": "guikit.gui.tooltip",
    "TooltipLayer": "guikit.gui.tooltip",
    "VBox": "guikit.gui.layout",
    "weak_callback": "guikit.gui.weak",
}
"""Public name -> the module that defines it."""


def __getattr__(name: str) -> Any:
    module_name = EXPORTS.get(name)
    if module_name is None:
        raise AttributeError(f"module 'guikit.gui' has no attribute {name!r}")
    value = getattr(importlib.import_module(module_name), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted([*globals(), *EXPORTS])


__all__ = sorted(EXPORTS)
