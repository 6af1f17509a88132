"""What a screen reader is told about one widget, as plain data (no AccessKit here).

`Info` is one accessible node: its role (an AccessKit `Role` member name such as
"BUTTON"), its name, description, value, range, states, bounds and actions, and
the keys of its children. Two Infos compare equal when a screen reader would
see no difference, which is how an incremental update decides what to send.

A child key is the child widget itself, or a `Part` for an accessible node that
is not a widget of its own (a tab of a tab bar, a visible row of a ListView, an
option of an open Dropdown list).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, NamedTuple

ROLES = frozenset((
    "ABBR", "ALERT", "ALERT_DIALOG", "APPLICATION", "ARTICLE", "AUDIO", "BANNER", "BLOCKQUOTE",
    "BUTTON", "CANVAS", "CAPTION", "CARET", "CELL", "CHECK_BOX", "CODE", "COLOR_WELL",
    "COLUMN_HEADER", "COMBO_BOX", "COMMENT", "COMPLEMENTARY", "CONTENT_DELETION", "CONTENT_INFO",
    "CONTENT_INSERTION", "DATE_INPUT", "DATE_TIME_INPUT", "DEFAULT_BUTTON", "DEFINITION",
    "DESCRIPTION_LIST", "DESCRIPTION_LIST_DETAIL", "DESCRIPTION_LIST_TERM", "DETAILS", "DIALOG",
    "DIRECTORY", "DISCLOSURE_TRIANGLE", "DOCUMENT", "EDITABLE_COMBO_BOX", "EMAIL_INPUT",
    "EMBEDDED_OBJECT", "EMPHASIS", "FEED", "FIGURE", "FIGURE_CAPTION", "FOOTER",
    "FOOTER_AS_NON_LANDMARK", "FORM", "GENERIC_CONTAINER", "GRAPHICS_DOCUMENT", "GRAPHICS_OBJECT",
    "GRAPHICS_SYMBOL", "GRID", "GROUP", "HEADER", "HEADER_AS_NON_LANDMARK", "HEADING", "IFRAME",
    "IFRAME_PRESENTATIONAL", "IMAGE", "IME_CANDIDATE", "KEYBOARD", "LABEL", "LAYOUT_TABLE",
    "LAYOUT_TABLE_CELL", "LAYOUT_TABLE_ROW", "LEGEND", "LINE_BREAK", "LINK", "LIST", "LIST_BOX",
    "LIST_BOX_OPTION", "LIST_GRID", "LIST_ITEM", "LIST_MARKER", "LOG", "MAIN", "MARK", "MARQUEE",
    "MATH", "MENU", "MENU_BAR", "MENU_ITEM", "MENU_ITEM_CHECK_BOX", "MENU_ITEM_RADIO",
    "MENU_LIST_OPTION", "MENU_LIST_POPUP", "METER", "MONTH_INPUT", "MULTILINE_TEXT_INPUT",
    "NAVIGATION", "NOTE", "NUMBER_INPUT", "PANE", "PARAGRAPH", "PASSWORD_INPUT",
    "PHONE_NUMBER_INPUT", "PLUGIN_OBJECT", "PORTAL", "PRE", "PROGRESS_INDICATOR", "RADIO_BUTTON",
    "RADIO_GROUP", "REGION", "ROW", "ROW_GROUP", "ROW_HEADER", "RUBY", "RUBY_ANNOTATION",
    "SCROLL_BAR", "SCROLL_VIEW", "SEARCH", "SEARCH_INPUT", "SECTION", "SLIDER", "SPIN_BUTTON",
    "SPLITTER", "STATUS", "STRONG", "SUGGESTION", "SWITCH", "TAB", "TABLE", "TAB_LIST",
    "TAB_PANEL", "TERM", "TERMINAL", "TEXT_INPUT", "TIME", "TIMER", "TIME_INPUT", "TITLE_BAR",
    "TOOLBAR", "TOOLTIP", "TREE", "TREE_GRID", "TREE_ITEM", "UNKNOWN", "URL_INPUT", "VIDEO",
    "WINDOW",
))
"""Every role name `accessible_role` accepts: AccessKit's `Role` members (case-insensitive)."""

ACTIONS = ("CLICK", "FOCUS", "INCREMENT", "DECREMENT", "SET_VALUE", "EXPAND", "COLLAPSE",
           "SCROLL_INTO_VIEW")
"""The AccessKit actions guikit performs (other requests are dropped with a log line)."""


def role_name(value: object) -> str:
    """An accessible role given by name ("button", "CHECK_BOX", "tab list") or as an
    `accesskit.Role` member, as the member's name.

    Raises:
        ValueError: when it names no AccessKit role.
    """
    text = str(getattr(value, "name", None) or value)
    text = text.rsplit(".", 1)[-1]  # "Role.BUTTON" as str() prints an accesskit.Role
    name = text.strip().upper().replace(" ", "_").replace("-", "_")
    if name not in ROLES:
        raise ValueError(f"unknown accessible role {value!r}; use an accesskit.Role name "
                         "such as 'button', 'check_box', 'slider' or 'label'")
    return name


class Part(NamedTuple):
    """An accessible node that is part of a widget: number `item` of `kind` in `owner`
    (tab 2 of a tab bar, row 40 of a ListView)."""

    owner: Any
    kind: str
    item: int


@dataclass(slots=True)
class Info:
    """One accessible node (see the module docstring). Only `role` is required."""

    role: str
    name: str = ""
    description: str = ""
    value: str | None = None
    numeric: tuple[float, float, float, float] | None = None  # value, minimum, maximum, step
    placeholder: str = ""
    bounds: tuple[float, float, float, float] | None = None  # x0, y0, x1, y1 in window pixels
    disabled: bool = False
    toggled: bool | None = None
    expanded: bool | None = None
    selected: bool | None = None
    modal: bool = False
    hidden: bool = False
    read_only: bool = False
    clips_children: bool = False
    pixel_scale: tuple[float, float] | None = None  # a window's drawing pixels per screen unit
    live: str | None = None  # "POLITE" or "ASSERTIVE": a screen reader speaks it when added
    position_in_set: int | None = None
    size_of_set: int | None = None
    actions: tuple[str, ...] = ()
    children: tuple[Any, ...] = ()
