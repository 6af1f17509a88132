"""From a widget to its `Info`: role, name, description, value, states, bounds, actions.

Each widget class has a describer, found through the class's MRO, so a subclass
of Button is described as a button and a widget written outside guikit gets a
sensible node from the base class's describer. `register(cls, describer)` gives
a class its own. Only the widgets' public properties are read (plus the
duck-typed parts of two private classes: the Tabs bar and the open Dropdown
list, which are described as a tab list and a list).

The rules a user sees:
- the name is `accessible_name` when set, else the caption (`text`), else, for a
  widget without a caption (a Slider, a Selector, a TextInput), the text of the
  Label just before it in the same container ("Volume" in a settings row);
- the description is `accessible_description`, else the tooltip;
- `accessible_role` replaces the class's role;
- an Image without an accessible name is decorative: hidden from screen readers;
- layout containers (VBox, HBox, Grid, plain Containers) are generic containers,
  which screen readers skip over: their children appear in their place;
- hidden widgets and Spacers have no node.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from guikit.accessibility import source
from guikit.accessibility.info import Info, Part

Describer = Callable[[Any], "Info | None"]
"""`describer(widget) -> Info` (None: the widget has no accessible node)."""

_DESCRIBERS: dict[type, Describer] = {}
_RESOLVED: dict[type, Describer] = {}


def register(cls: type, describer: Describer) -> None:
    """Describe instances of `cls` (and its subclasses without their own) with `describer`."""
    _DESCRIBERS[cls] = describer
    _RESOLVED.clear()


def describer_for(cls: type) -> Describer:
    """The describer of `cls`: its own, or its nearest base class's."""
    found = _RESOLVED.get(cls)
    if found is None:
        _register_builtins()
        for base in cls.__mro__:
            found = _DESCRIBERS.get(base)
            if found is not None:
                break
        else:
            found = _describe_unknown
        _RESOLVED[cls] = found
    return found


def describe(key: Any) -> Info | None:
    """The Info of a widget or a `Part`, with the user's overrides applied."""
    if isinstance(key, Part):
        return _describe_part(key)
    info = describer_for(type(key))(key)
    if info is None:
        return None
    name = getattr(key, "_accessible_name", None)
    if name is not None:
        info.name = name
    description = getattr(key, "_accessible_description", None)
    if description is not None:
        info.description = description
    role = getattr(key, "_accessible_role", None)
    if role is not None:
        info.role = role
    if not info.disabled and _disabled(key):
        info.disabled = True
        info.actions = ()
    return info


# -- helpers ------------------------------------------------------------------------------


def bounds_of(widget: Any) -> tuple[float, float, float, float]:
    """(x0, y0, x1, y1) of a widget in window pixels."""
    x, y = widget.absolute_position
    width, height = widget.size
    return (x, y, x + width, y + height)


def visible_children(widget: Any) -> tuple[Any, ...]:
    """A container's children that are shown."""
    return tuple(child for child in widget.children if child.visible)


def _disabled(widget: Any) -> bool:
    node = widget
    while node is not None:
        if not node.enabled:
            return True
        node = node.parent
    return False


def _tooltip(widget: Any) -> str:
    text = getattr(widget, "tooltip", "")
    return text if isinstance(text, str) else ""


def _row_of(widget: Any) -> tuple[list[Any], int] | None:
    """The shown widgets of `widget`'s row and its place in it: its container's children,
    or, in a Grid, those of its row (None when it is not packed or not shown)."""
    from guikit.gui.layout import Grid

    parent = widget.parent
    if parent is None:
        return None
    shown = [child for child in parent.children if child.visible]
    if widget not in shown:
        return None
    index = shown.index(widget)
    if isinstance(parent, Grid):
        start = index - index % parent.columns
        return shown[start:start + parent.columns], index - start
    return shown, index


def label_before(widget: Any) -> str:
    """The text of the Label packed just before `widget` in its row ("" if none)."""
    from guikit.gui.label import Label

    row = _row_of(widget)
    if row is None or row[1] == 0:
        return ""
    previous = row[0][row[1] - 1]
    return previous.text if isinstance(previous, Label) else ""


def labels_after(widget: Any) -> str:
    """The texts of the Labels that follow `widget` in a row (an HBox, or a Grid's row)
    up to the next widget that is not a Label: what the row says of it ("80%", "W")."""
    from guikit.gui.label import Label
    from guikit.gui.layout import Grid, HBox

    if not isinstance(widget.parent, HBox | Grid):
        return ""
    row = _row_of(widget)
    if row is None:
        return ""
    texts = []
    for follower in row[0][row[1] + 1:]:
        if not isinstance(follower, Label):
            break
        if follower.text:
            texts.append(follower.text)
    return ", ".join(texts)


def text_of(widget: Any) -> str:
    """What a widget shows as text, for a row or cell that has no name of its own: its
    accessible name, its `text`, its `texts` (columns, joined), or its children's."""
    name = getattr(widget, "_accessible_name", None)
    if name:
        return name
    text = getattr(widget, "text", None)
    if isinstance(text, str) and text:
        return text
    texts = getattr(widget, "texts", None)
    if isinstance(texts, tuple | list) and all(isinstance(part, str) for part in texts):
        return ", ".join(part for part in texts if part)
    if source.is_container(widget):
        return ", ".join(part for part in (text_of(child) for child in widget.children
                                           if child.visible) if part)
    return ""


def _control(widget: Any, role: str, *, name: str | None = None,
             actions: tuple[str, ...] = ("FOCUS", "CLICK")) -> Info:
    """The Info every focusable widget starts from."""
    disabled = _disabled(widget)
    description = ". ".join(part for part in (labels_after(widget), _tooltip(widget)) if part)
    return Info(role=role,
                name=name if name is not None else (getattr(widget, "text", "") or
                                                    label_before(widget)),
                description=description, bounds=bounds_of(widget), disabled=disabled,
                actions=() if disabled else actions)


# -- the built-in widgets -----------------------------------------------------------------


def _describe_unknown(widget: Any) -> Info:
    if source.is_container(widget):
        return _describe_container(widget)
    if widget.is_selectable:
        return _control(widget, "UNKNOWN")
    text = getattr(widget, "text", "")
    if isinstance(text, str) and text:
        return Info(role="LABEL", value=text, bounds=bounds_of(widget))
    return Info(role="GENERIC_CONTAINER", bounds=bounds_of(widget))


def _describe_container(widget: Any) -> Info:
    return Info(role="GENERIC_CONTAINER", bounds=bounds_of(widget),
                description=_tooltip(widget), children=visible_children(widget))


def _describe_label(widget: Any) -> Info | None:
    if not widget.text:
        return None  # an empty label (a flash not showing) says nothing
    return Info(role="LABEL", value=widget.text, description=_tooltip(widget),
                bounds=bounds_of(widget))


def _describe_button(widget: Any) -> Info:
    info = _control(widget, "BUTTON")
    if widget.toggle:
        info.toggled = widget.is_active
    return info


def _describe_checkbox(widget: Any) -> Info:
    info = _control(widget, "CHECK_BOX")
    info.toggled = widget.checked
    return info


def _describe_slider(widget: Any) -> Info:
    info = _control(widget, "SLIDER",
                    actions=("FOCUS", "INCREMENT", "DECREMENT", "SET_VALUE"))
    info.numeric = (widget.value, widget.minimum, widget.maximum, widget.small_step)
    info.value = f"{widget.value:g}"
    return info


def _choice(widget: Any, role: str, actions: tuple[str, ...]) -> Info:
    info = _control(widget, role, actions=actions)
    info.value = str(widget.value)
    # AT-SPI shows no text value without the Text interface (see docs/accessibility.md):
    # the choice reaches Linux screen readers at the head of the description.
    info.description = f"{info.value}. {info.description}" if info.description \
        else info.value
    info.position_in_set = widget.index + 1
    info.size_of_set = len(widget.options)
    return info


def _describe_selector(widget: Any) -> Info:
    return _choice(widget, "SPIN_BUTTON", ("FOCUS", "INCREMENT", "DECREMENT", "SET_VALUE"))


def _describe_dropdown(widget: Any) -> Info:
    info = _choice(widget, "COMBO_BOX",
                   ("FOCUS", "CLICK", "COLLAPSE" if widget.is_open else "EXPAND"))
    info.expanded = widget.is_open
    return info


def _describe_progress(widget: Any) -> Info:
    return Info(role="PROGRESS_INDICATOR", name=label_before(widget),
                description=_tooltip(widget), value=widget.percent_text,
                numeric=(widget.value * 100.0, 0.0, 100.0, 1.0), bounds=bounds_of(widget),
                read_only=True)


def _text_field(widget: Any, role: str, actions: tuple[str, ...], value: str) -> Info:
    # Its text is its value, never its name: the label before it, else its placeholder.
    info = _control(widget, role, name=label_before(widget), actions=actions)
    info.value = value
    info.placeholder = widget.placeholder
    if not info.name:
        info.name = widget.placeholder
    return info


def _describe_text_input(widget: Any) -> Info:
    return _text_field(widget, "TEXT_INPUT", ("FOCUS", "SET_VALUE"), widget.text)


def _describe_text_area(widget: Any) -> Info:
    # No SET_VALUE: the value is the lines in view, not the whole text (a 100,000-line
    # text is megabytes, sent again at every keystroke; the caret's line is among them, as
    # the view follows it), so setting it would replace the text with a part of it.
    first = widget.first_visible_line
    shown = len(widget.view.visible(widget._inner()[3]))
    lines = "\n".join(widget.line(number) for number in range(first, first + shown))
    info = _text_field(widget, "MULTILINE_TEXT_INPUT", ("FOCUS",), lines)
    info.read_only = widget.read_only
    return info


def _describe_rich_text(widget: Any) -> Info:
    # Its text as a label's, its links as children (each a link of its own).
    # Links not revealed yet are not there, nor, once revealed, what took the focus then.
    children = tuple(child for child in visible_children(widget) if child.is_selectable)
    return Info(role="LABEL", value=widget.plain_text.replace("\ufffc", ""),
                description=_tooltip(widget), bounds=bounds_of(widget), children=children)


def _describe_reveal_focus(widget: Any) -> Info:
    # What has the focus while a text types itself out: the text, read whole.
    rich = widget.parent
    text = rich.plain_text.replace("\ufffc", "") if rich is not None else ""
    return Info(role="LABEL", value=text, bounds=bounds_of(widget), actions=("FOCUS", "CLICK"))


def _describe_link(widget: Any) -> Info:
    rich = widget.rich
    span = rich._parsed.links[widget.index] if rich is not None else None
    name = rich.plain_text[span.start:span.end] if span is not None else ""
    info = _control(widget, "LINK", name=name)
    info.description = widget.target
    return info


def _describe_image(widget: Any) -> Info:
    # Decorative unless named: an unnamed picture tells a screen reader nothing.
    named = getattr(widget, "_accessible_name", None) is not None
    return Info(role="IMAGE", description=_tooltip(widget), bounds=bounds_of(widget),
                hidden=not named)


def _describe_list_view(widget: Any) -> Info:
    first = widget.first_visible_index
    count = min(widget.visible_rows + 1, len(widget.items) - first)
    info = _control(widget, "LIST", name=label_before(widget), actions=("FOCUS",))
    info.clips_children = True
    info.size_of_set = len(widget.items)
    info.children = tuple(Part(widget, "row", first + i) for i in range(max(0, count)))
    return info


def _describe_tabs(widget: Any) -> Info:
    return Info(role="GENERIC_CONTAINER", bounds=bounds_of(widget),
                children=(widget.bar, Part(widget, "panel", widget.selected_index)))


def _describe_tab_bar(widget: Any) -> Info:
    tabs = widget._tabs
    info = _control(widget, "TAB_LIST", name="", actions=())
    info.children = tuple(Part(widget, "tab", i) for i in range(len(tabs.titles)))
    return info


def _describe_dialog(widget: Any) -> Info:
    return Info(role="DIALOG", name=widget.title, description=widget.text,
                bounds=bounds_of(widget), modal=widget.is_open,
                children=(*widget.buttons,))


def _describe_panel(widget: Any) -> Info:
    info = _describe_container(widget)
    if widget.title:
        info.role = "GROUP"
        info.name = widget.title
    return info


def _describe_scroll_view(widget: Any) -> Info:
    return Info(role="SCROLL_VIEW", bounds=bounds_of(widget), clips_children=True,
                description=_tooltip(widget),
                children=(widget.content,) if widget.content.visible else ())


def _describe_option_list(widget: Any) -> Info:
    owner = widget.owner
    options = owner.options if owner is not None else ()
    info = _control(widget, "LIST", name=owner.accessible_name or label_before(owner)
                    if owner is not None else "", actions=("FOCUS",))
    info.size_of_set = len(options)
    info.children = tuple(Part(widget, "option", i) for i in range(len(options)))
    return info


def _nothing(_widget: Any) -> None:
    return None


# -- parts --------------------------------------------------------------------------------


def _describe_part(part: Part) -> Info | None:
    owner, kind, index = part
    if kind == "tab":
        tabs = owner._tabs
        theme = owner.layout_theme
        x, y = owner.absolute_position
        rects = owner.tab_rects(theme)
        if index >= len(rects):
            return None
        tx, ty, tw, th = rects[index]
        disabled = _disabled(owner)
        return Info(role="TAB", name=tabs.titles[index], bounds=(x + tx, y + ty, x + tx + tw,
                                                                   y + ty + th),
                    selected=index == tabs.selected_index, disabled=disabled,
                    position_in_set=index + 1, size_of_set=len(tabs.titles),
                    # No click: a selectable child with one gets AT-SPI's SelectChild,
                    # which accesskit_unix calls under its tree lock (see adapter.py).
                    # Focusing a tab chooses it, as the arrow keys do.
                    actions=() if disabled else ("FOCUS",))
    if kind == "panel":
        page = owner.page
        return Info(role="TAB_PANEL", name=owner.titles[owner.selected_index],
                    bounds=bounds_of(page), children=(page,) if page.visible else ())
    if kind == "row":
        return _describe_row(owner, index)
    if kind == "option":
        return _describe_option(owner, index)
    return None


def _describe_row(view: Any, index: int) -> Info | None:
    items = view.items
    if index >= len(items):
        return None
    x, y = view.absolute_position
    top = y + index * view.row_height - view.scroll_offset
    name = ""
    rows = view.children  # the visible rows, top to bottom, from the first visible index
    slot = index - view.first_visible_index
    if 0 <= slot < len(rows):
        name = text_of(rows[slot])
    if not name:
        name = str(items[index])
    disabled = _disabled(view)
    return Info(role="LIST_ITEM", name=name,
                bounds=(x, top, x + view.size[0], top + view.row_height),
                selected=index == view.selected_index, disabled=disabled,
                position_in_set=index + 1, size_of_set=len(items),
                actions=() if disabled else ("FOCUS", "CLICK", "SCROLL_INTO_VIEW"))


def _describe_option(option_list: Any, index: int) -> Info | None:
    owner = option_list.owner
    if owner is None or index >= len(owner.options):
        return None
    x, y = option_list.absolute_position
    width = option_list.size[0]
    row = option_list.size[1] / max(1, option_list.rows)
    top = y + (index - option_list.first) * row
    return Info(role="LIST_ITEM", name=str(owner.options[index]),
                bounds=(x, top, x + width, top + row),
                selected=index == option_list.highlight, position_in_set=index + 1,
                size_of_set=len(owner.options), actions=("FOCUS", "CLICK"))


def focus_key(widget: Any) -> Any:
    """The key whose node a screen reader should see focused when `widget` has the focus:
    the selected tab of a tab bar, the selected row of a list, the highlighted option of
    an open Dropdown list, else the widget."""
    kind = type(widget).__name__
    if kind == "_TabBar":
        return Part(widget, "tab", widget._tabs.selected_index)
    if kind == "_OptionList":
        return Part(widget, "option", widget.highlight)
    from guikit.gui.list_view import ListView

    if isinstance(widget, ListView) and widget.selected_index is not None:
        first = widget.first_visible_index
        if first <= widget.selected_index <= first + widget.visible_rows:
            return Part(widget, "row", widget.selected_index)
    return widget


_BUILTINS_DONE = False


def _register_builtins() -> None:
    global _BUILTINS_DONE
    if _BUILTINS_DONE:
        return
    _BUILTINS_DONE = True
    from guikit.gui import (
        Button,
        Checkbox,
        Dialog,
        Dropdown,
        Image,
        Label,
        ListView,
        Panel,
        ProgressBar,
        RichText,
        ScrollView,
        Selector,
        Slider,
        Spacer,
        Tabs,
        TextArea,
        TextInput,
    )
    from guikit.gui.component import Component
    from guikit.gui.container import Container
    from guikit.gui.dialog import _TextBlock
    from guikit.gui.dropdown import _OptionList
    from guikit.gui.rich_text import _Link, _RevealFocus
    from guikit.gui.scroll_view import _ViewFocus
    from guikit.gui.tabs import _TabBar

    builtins: dict[type, Describer] = {
        Component: _describe_unknown, Container: _describe_container, Label: _describe_label,
        Button: _describe_button, Checkbox: _describe_checkbox, Slider: _describe_slider,
        Selector: _describe_selector, Dropdown: _describe_dropdown,
        ProgressBar: _describe_progress, TextInput: _describe_text_input,
        Image: _describe_image, ListView: _describe_list_view, Tabs: _describe_tabs,
        _TabBar: _describe_tab_bar, Dialog: _describe_dialog, Panel: _describe_panel,
        ScrollView: _describe_scroll_view, _OptionList: _describe_option_list,
        Spacer: _nothing, _ViewFocus: _nothing, _TextBlock: _nothing,
        TextArea: _describe_text_area, RichText: _describe_rich_text, _Link: _describe_link,
        _RevealFocus: _describe_reveal_focus,
    }
    for cls, describer in builtins.items():
        _DESCRIBERS.setdefault(cls, describer)


__all__ = ["Describer", "bounds_of", "describe", "describer_for", "focus_key", "label_before",
           "labels_after", "register", "text_of", "visible_children"]
