"""Doing what an assistive technology asked, on the main thread, as the user would.

A screen reader's "click" on a button activates it as Return does (`activate()`),
"focus" moves the focus there (`grab_focus()`), "increment" steps a Slider or a
Selector as an arrow key does, "set value" sets a Slider's value or a TextInput's
text, "expand" and "collapse" open and close a Dropdown, "scroll into view"
scrolls the ScrollViews (or the ListView) holding it. A tab of a tab bar is
chosen by focusing or clicking it; a row of a list or an option of an open
Dropdown list is selected by focusing it and chosen by clicking it.

A request for a node that is gone (the screen changed since the screen reader
read it), for a widget that is hidden or disabled, or for an action the widget
does not have is dropped with one log line: it never raises into the game.
"""

from __future__ import annotations

import logging
from typing import Any

from guikit.accessibility.info import Part

log = logging.getLogger("guikit.accessibility")


def action_name(action: Any) -> str:
    """"CLICK" for accesskit.Action.CLICK (and for the string itself)."""
    return str(getattr(action, "name", None) or action).rsplit(".", 1)[-1].upper()


def perform(key: Any, action: str, data: Any) -> bool:
    """Do `action` (an accesskit.Action name) to a widget or Part; False when it could not.

    Args:
        key: the widget or `Part` the request's node stands for.
        action: "CLICK", "FOCUS", "INCREMENT", ...
        data: the request's data: None, or (accesskit.ActionDataKind, value).
    """
    if isinstance(key, Part):
        return _perform_part(key, action)
    if not (key.visible and _enabled(key)):
        return False
    if action == "FOCUS":
        return key.grab_focus()
    if action == "CLICK":
        if not key.can_be_selected:
            return False
        key.activate()
        return True
    if action in ("INCREMENT", "DECREMENT"):
        return _step(key, 1 if action == "INCREMENT" else -1)
    if action == "SET_VALUE":
        return _set_value(key, _payload(data))
    if action in ("EXPAND", "COLLAPSE"):
        return _expand(key, action == "EXPAND")
    if action == "SCROLL_INTO_VIEW":
        return _scroll_into_view(key)
    return False


def _enabled(widget: Any) -> bool:
    node = widget
    while node is not None:
        if not (node.enabled and node.visible):
            return False
        node = node.parent
    return True


def _payload(data: Any) -> Any:
    if isinstance(data, tuple) and len(data) == 2:
        return data[1]
    return data


def _step(widget: Any, direction: int) -> bool:
    from guikit.gui.selector import Selector
    from guikit.gui.slider import Slider

    if isinstance(widget, Slider):
        before = widget.value
        widget.value = before + direction * widget.small_step
        return widget.value != before
    if isinstance(widget, Selector):
        return widget.step(direction)
    return False


def _set_value(widget: Any, value: Any) -> bool:
    from guikit.gui.dropdown import Dropdown
    from guikit.gui.selector import Selector
    from guikit.gui.slider import Slider
    from guikit.gui.text_input import TextInput

    if isinstance(widget, Slider) and isinstance(value, int | float) \
            and not isinstance(value, bool):
        widget.value = float(value)
        return True
    if isinstance(widget, TextInput) and isinstance(value, str):
        widget.text = value
        return True
    if isinstance(widget, Selector | Dropdown) and isinstance(value, str):
        for index, option in enumerate(widget.options):
            if str(option) == value:
                widget.index = index
                return True
    return False


def _expand(widget: Any, expand: bool) -> bool:
    from guikit.gui.dropdown import Dropdown

    if not isinstance(widget, Dropdown):
        return False
    if expand:
        return widget.open()
    widget.close()
    return True


def _scroll_into_view(widget: Any) -> bool:
    from guikit.gui.scroll_view import ScrollView

    moved = False
    node, parent = widget, widget.parent
    while parent is not None:
        if isinstance(parent, ScrollView):
            before = parent.scroll_offset
            parent.scroll_into_view(node)
            moved = moved or parent.scroll_offset != before
        node, parent = parent, parent.parent
    return moved


def _perform_part(part: Part, action: str) -> bool:
    owner, kind, index = part
    if not (owner.visible and _enabled(owner)):
        return False
    if kind == "tab" and action in ("FOCUS", "CLICK"):
        tabs = owner._tabs
        if index >= len(tabs.titles):
            return False
        owner.grab_focus()
        tabs.selected_index = index
        return True
    if kind == "row" and action in ("FOCUS", "CLICK", "SCROLL_INTO_VIEW"):
        if index >= len(owner.items):
            return False
        if action == "SCROLL_INTO_VIEW":
            owner.scroll_to_index(index)
            return True
        owner.grab_focus()
        owner.selected_index = index
        if action == "CLICK":
            owner.activate()
        return True
    if kind == "option" and action in ("FOCUS", "CLICK"):
        dropdown = owner.owner
        if dropdown is None or index >= len(dropdown.options):
            return False
        if action == "FOCUS":
            owner._move_to(index)
        else:
            dropdown.close()
            dropdown.index = index
        return True
    return False


__all__ = ["action_name", "perform"]
