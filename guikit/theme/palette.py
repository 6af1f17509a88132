"""The palette: a theme's named colours, which widget styles default to.

A style field declares its default as a palette role, ``fields.color("@accent")``,
not as a colour: the theme's [theme] table gives the roles (``accent = "#3b7bf0"``),
so a widget whose own section a theme does not mention still matches that theme.
A theme file may name a role too (``fill = "@surface"``), and either may fade it:
``"@accent/0.35"`` is the accent at 35 % of its alpha. Roles a [theme] table does
not give keep the values below (the default theme's).
"""

from __future__ import annotations

from collections.abc import Mapping
from types import MappingProxyType

ROLES: Mapping[str, str] = MappingProxyType({
    "background": "#0f121a",
    "text": "#d5dae4",
    "text_bright": "#ffffff",
    "text_disabled": "#5d6475",
    "accent": "#f6bd4a",
    "accent_text": "#22170a",
    "field": "#1e2433",
    "field_border": "#46526d",
    "surface": "#161b26",
    "surface_text": "#c9d1e1",
    "panel": "#12161fdb",
    "base": "#141922",
    "line": "#2a303d",
    "disabled": "#3a4152",
    "inverse": "#f3f5fa",
    "inverse_text": "#161b26",
    "inverse_border": "#0d1017",
})
"""Every role and its value when a theme does not give it:

- background: the page behind the GUI ([theme] background, which the app clears with).
- text, text_bright, text_disabled: text on the page; focused or hovered; disabled.
- accent, accent_text: the selection's fill (a slider's value, a chosen row), and
  text drawn on it.
- field, field_border: the inside of a control (a track, a list, an input box) and
  its frame.
- surface, surface_text: a raised panel (a dialog) and its body text.
- panel: the see-through card behind a group of widgets (a Panel).
- base: the darkest fill behind rows (a list's background).
- line: thin frames and separators.
- disabled: a disabled control's fill.
- inverse, inverse_text, inverse_border: a bubble that stands out from the page
  (a tooltip).
"""

PREFIX = "@"
"""What starts a role reference in a colour value: "@accent"."""


def role_of(value: object) -> str | None:
    """The role named by a colour value ("@accent" -> "accent"), or None."""
    if isinstance(value, str) and value.startswith(PREFIX):
        return value[len(PREFIX):]
    return None


__all__ = ["PREFIX", "ROLES", "role_of"]
