"""Field declarations for style dataclasses: each names the reader and the default.

Every function returns a dataclass field whose value the theme reads from the
style's section (the key is the field's name unless `key=` says otherwise)::

    fill: Color = fields.color("@field")          # a palette role: matches any theme
    radius: int = fields.pixels(8, 0, 64, key="corner_radius")
    rows: int = fields.integer(8, 1, 200)          # a count

Sizes in pixels are `pixels`, `padding` and `text_size`: `Theme.scaled` multiplies
them (defaults too). `integer` and `number` are never scaled: use them for counts
and fractions. A colour default is best a palette role ("@accent"; see
`guikit.theme.palette`), so the widget matches every theme with no TOML edit.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

from guikit.theme.color import Color
from guikit.theme.section import BUTTON_STATES
from guikit.theme.skins import Skins
from guikit.theme.style import Style, reader_field


def color(default: Color | str | Sequence[int] | None, *, key: str | None = None) -> Any:
    """A colour; `default` as in a file ("#rrggbb", a palette role "@accent") or a Color;
    None: optional (None)."""
    return reader_field(lambda section, name: section.color(name, default), key)


def number(default: float, low: float = 0.0, high: float = 1.0, *, key: str | None = None) -> Any:
    """A number from `low` to `high`."""
    return reader_field(lambda section, name: section.number(name, default, low, high), key)


def integer(default: int, low: int = 0, high: int = 512, *, key: str | None = None) -> Any:
    """A whole number from `low` to `high`, never scaled: a count (true/false are not
    numbers here)."""
    return reader_field(lambda section, name: section.integer(name, default, low, high), key)


def pixels(default: int, low: int = 0, high: int = 512, *, key: str | None = None) -> Any:
    """A size in whole pixels from `low` to `high` as written; `Theme.scaled` scales it."""
    return reader_field(lambda section, name: section.pixels(name, default, low, high), key)


def boolean(default: bool, *, key: str | None = None) -> Any:
    """true or false."""
    return reader_field(lambda section, name: section.boolean(name, default), key)


def string(default: str, choices: Sequence[str] | None = None, *, key: str | None = None) -> Any:
    """A string, one of `choices` when given."""
    return reader_field(lambda section, name: section.string(name, default, choices), key)


def padding(default: tuple[int, int] = (16, 8), high: int = 512, *,
            key: str | None = None) -> Any:
    """[horizontal, vertical] pixels."""
    return reader_field(lambda section, name: section.padding(name, default, high), key)


def font(default: str | None = None, *, key: str | None = None) -> Any:
    """A font; None: the theme's base font, or "default" / "default-bold"."""
    return reader_field(lambda section, name: section.font(name, default), key)


def text_size(default: int | None = None, *, key: str | None = None) -> Any:
    """A text size in pixels (1..1024); None: the theme's base size."""
    return reader_field(lambda section, name: section.text_size(name, default), key)


def skins(states: Sequence[str] = BUTTON_STATES, *, optional: Sequence[str] = ("disabled",),
          kind: type[Skins] = Skins,
          defaults: Mapping[str, tuple[str, str]] | None = None) -> Any:
    """Per-state skins from the sub-tables [section.state] (the field's name is no key);
    `defaults` gives a state's (fill, text) where its table does not (Section.skins)."""
    return reader_field(lambda section, _name: section.skins(states, optional=optional,
                                                             kind=kind, defaults=defaults))


def table(style: type[Style], *, key: str | None = None) -> Any:
    """A nested style read from the sub-table [section.key] by `style.read`."""
    return reader_field(lambda section, name: style.read(section.table(name)), key)
