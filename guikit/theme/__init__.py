"""Themes: colours, fonts, per-state skins and per-widget styles, read from TOML.

A theme file looks like guikit/data/themes/default.toml: a [theme] and a [font]
table, then one section per widget style ([label], [title], [button], and what
any other widget's style declares). Every key is checked: an unknown key or a bad
value raises `ThemeError` naming the file, the key and the value.

The package, one concern a module:

- `color`: `Color`, `parse_color`.
- `errors`: `ThemeError`.
- `raster`: `rounded_box`, the anti-aliased 9-slice box skins are drawn from.
- `skins`: `Skin`, `Skins` (by state name), `ButtonSkins`.
- `section`: `Section`, the typed, checked reading of one theme table.
- `style`, `fields`: `Style` (the base of every widget style) and its field readers.
- `widget_styles`: `LabelStyle`, `ButtonStyle`.
- `source`: theme bytes to tables (UTF-8, BOM, bounded nesting).
- `theme`: `Theme` (loading, bundled themes, style lookup).
- `watch`: `ThemeWatcher`, live reload.
"""

from __future__ import annotations

from guikit.theme import fields
from guikit.theme.color import BLACK, WHITE, Color, parse_color
from guikit.theme.errors import ThemeError
from guikit.theme.raster import rounded_box
from guikit.theme.section import Section
from guikit.theme.skins import ButtonSkins, Skin, Skins
from guikit.theme.style import Style, registered_sections
from guikit.theme.theme import Theme
from guikit.theme.watch import ThemeWatcher
from guikit.theme.widget_styles import ButtonStyle, LabelStyle

__all__ = [
    "BLACK",
    "WHITE",
    "ButtonSkins",
    "ButtonStyle",
    "Color",
    "LabelStyle",
    "Section",
    "Skin",
    "Skins",
    "Style",
    "Theme",
    "ThemeError",
    "ThemeWatcher",
    "fields",
    "parse_color",
    "registered_sections",
    "rounded_box",
]
