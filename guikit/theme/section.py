"""`Section`: one table of a theme file as a style reads it, typed and checked.

A style reads its fields through a Section: `section.color("fill", "@field")`,
`section.pixels("border_width", 2, 0, 32)`, `section.font()`, `section.skins()`...
Each reader returns the value from the section's own table, else from its fallback
sections (in order), else the default, and raises `ThemeError` naming the file, the
dotted key and the value when a value is wrong. Keys the style never asked for are
reported as unknown once the style is read (`check_unknown`), so a typo in a theme
file is an error, with no list of allowed keys to keep by hand.

Scaling (`Theme.scaled`): pixel sizes (`pixels`, `padding`, the skins' shape) and
text sizes (`text_size`) are multiplied by the theme's scale as they are read,
defaults included; counts (`integer`), numbers, colours and fonts are not.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from functools import cache
from pathlib import Path
from typing import Any

from guikit.resources import Picture
from guikit.text.font import (
    PACKAGED_FONTS,
    Font,
    default_font,
    packaged_fallbacks,
    packaged_font,
)
from guikit.theme.color import Color, parse_color
from guikit.theme.errors import ThemeError
from guikit.theme.palette import ROLES, role_of
from guikit.theme.raster import cached_box
from guikit.theme.skins import Skin, Skins

_NOT_GIVEN: Any = object()
BUTTON_STATES = ("normal", "selected", "pressed")
"""The states a button-like widget draws; "disabled" is read when a theme gives it."""

_BOX_KEYS = ("fill", "fill_bottom", "border", "glow", "highlight")
_IMAGE_KEYS = ("image", "slice")


@dataclass(frozen=True)
class ThemeContext:
    """What every section can read from the theme around it.

    Attributes:
        file: the theme file's name, for error messages.
        folder: where relative font and image paths start (None: they must be absolute).
        font: the theme's base font ([font] font).
        text_size: the theme's base text size ([font] size), already scaled.
        fallbacks: the theme's fallback fonts in order ([font] fallbacks), or None for
            guikit's (guikit.text.font.DEFAULT_FALLBACKS).
        palette: role -> colour (`guikit.theme.palette`).
        scale: what pixel and text sizes are multiplied by (1: as written).
        text_limits: the (smallest, largest) a scaled text size may become.
        text_scale: what text sizes are multiplied by on top of `scale` (a player's
            text-size setting; 1: as the pixel sizes).
    """

    file: str
    folder: Path | None
    font: Font
    text_size: int
    fallbacks: tuple[Font, ...] | None = None
    palette: Mapping[str, Color] | None = None
    scale: float = 1.0
    text_limits: tuple[int, int] = (1, 1024)
    text_scale: float = 1.0

    def pixels(self, value: float) -> int:
        """A pixel size scaled; one that was not 0 stays at least 1 (hairlines stay)."""
        if self.scale == 1.0:
            return round(value)
        scaled = round(value * self.scale)
        return max(1, scaled) if value > 0 else max(0, scaled)

    def text(self, value: int) -> int:
        """A text size scaled, within `text_limits`."""
        factor = self.scale * self.text_scale
        if factor == 1.0:
            return value
        low, high = self.text_limits
        return min(max(low, round(value * factor)), high)

    def role(self, name: str) -> Color | None:
        """The palette colour of a role, or None when there is no such role."""
        palette = self.palette
        if palette is not None and name in palette:
            return palette[name]
        default = ROLES.get(name)
        return None if default is None else parse_color(default)


def _is_int(value: object) -> bool:
    # bool is an int in Python: `padding = [true, false]` must not read as [1, 0].
    return isinstance(value, int) and not isinstance(value, bool)


class Section:
    """A theme table and its fallbacks, read by one style.

    Args:
        context: the theme around it (file, folder, base font and size).
        tables: (dotted name, table) pairs: the section's own table first, then the
            tables whose values it falls back to, in order.
    """

    def __init__(self, context: ThemeContext, tables: Sequence[tuple[str, Mapping[str, Any]]]):
        self.context = context
        self.name, self._own = tables[0]
        self._tables = list(tables)
        self._known: set[str] = set()
        self._children: list[Section] = []

    # -- the raw lookup ---------------------------------------------------------------------

    def fail(self, key: str, value: object, problem: str) -> ThemeError:
        """A ThemeError for `key` of this section (a dotted key below it is fine)."""
        return ThemeError(self.context.file, f"{self.name}.{key}", value, problem)

    def allow(self, *keys: str) -> None:
        """Accept these keys in the file even when this style did not read them."""
        self._known.update(keys)

    def has(self, key: str) -> bool:
        """Whether the section or one of its fallbacks gives `key`."""
        return any(key in table for _, table in self._tables)

    def lookup(self, key: str) -> tuple[str, Any] | None:
        """(dotted key, value) from the first table that gives `key`, or None.

        Marks `key` as known, so the file may give it.
        """
        self._known.add(key)
        for name, table in self._tables:
            if key in table:
                return f"{name}.{key}", table[key]
        return None

    def _error(self, where: str, value: object, problem: str) -> ThemeError:
        return ThemeError(self.context.file, where, value, problem)

    # -- typed readers ----------------------------------------------------------------------

    def color(self, key: str, default: Color | str | Sequence[int] | None = _NOT_GIVEN) -> Any:
        """A colour ("#rrggbb", "#rrggbbaa", "#rgb", [r, g, b(, a)] 0-255, or a palette
        role such as "@accent", `guikit.theme.palette`).

        Args:
            key: the key.
            default: the colour when no table gives it (a Color, or written as in a
                file, a role included); None makes the colour optional (None when absent).
        """
        found = self.lookup(key)
        if found is None:
            if default is _NOT_GIVEN:
                raise self.fail(key, None, "missing (a colour is required)")
            if default is None or (isinstance(default, tuple) and len(default) == 4
                                   and all(isinstance(c, float) for c in default)):
                return default
            return self._parse_color(f"{self.name}.{key}", default)
        where, value = found
        return self._parse_color(where, value)

    def _parse_color(self, where: str, value: Any) -> Color:
        role = role_of(value)
        if role is not None:
            name, _, alpha_text = role.partition("/")
            color = self.context.role(name)
            if color is None:
                known = ", ".join(f"@{name}" for name in ROLES)
                raise self._error(where, value, f"unknown palette role (known: {known})")
            if not alpha_text:
                return color
            try:
                alpha = float(alpha_text)
            except ValueError:
                alpha = -1.0
            if not 0.0 <= alpha <= 1.0:
                raise self._error(where, value, "a role's alpha is '@role/0.35': a number "
                                  "from 0 to 1 that multiplies the colour's alpha")
            return (color[0], color[1], color[2], color[3] * alpha)
        try:
            return parse_color(value)
        except ValueError as error:
            raise self._error(where, value, str(error)) from None

    def number(self, key: str, default: float, low: float = 0.0, high: float = 1.0) -> float:
        """A number (whole or not) from `low` to `high`."""
        found = self.lookup(key)
        if found is None:
            return float(default)
        where, value = found
        if isinstance(value, bool) or not isinstance(value, int | float) \
                or not low <= value <= high:
            raise self._error(where, value, f"must be a number from {low:g} to {high:g}")
        return float(value)

    def integer(self, key: str, default: int, low: int = 0, high: int = 512) -> int:
        """A whole number from `low` to `high` (a count: never scaled)."""
        found = self.lookup(key)
        if found is None:
            return default
        where, value = found
        if not _is_int(value) or not low <= value <= high:
            raise self._error(where, value, f"must be a whole number from {low} to {high}")
        return int(value)

    def pixels(self, key: str, default: int, low: int = 0, high: int = 512) -> int:
        """A size in whole pixels from `low` to `high` as written, then scaled with the
        theme (`Theme.scaled`); one that was not 0 stays at least 1."""
        return self.context.pixels(self.integer(key, default, low, high))

    def boolean(self, key: str, default: bool) -> bool:
        """true or false."""
        found = self.lookup(key)
        if found is None:
            return default
        where, value = found
        if not isinstance(value, bool):
            raise self._error(where, value, "must be true or false")
        return value

    def string(self, key: str, default: str, choices: Sequence[str] | None = None) -> str:
        """A string, one of `choices` when given."""
        found = self.lookup(key)
        if found is None:
            return default
        where, value = found
        if not isinstance(value, str):
            raise self._error(where, value, "must be a string")
        if choices is not None and value not in choices:
            raise self._error(where, value, f"must be one of {', '.join(choices)}")
        return value

    def padding(self, key: str = "padding", default: tuple[int, int] = (16, 8),
                high: int = 512) -> tuple[int, int]:
        """[horizontal, vertical] pixels, each from 0 to `high`."""
        found = self.lookup(key)
        if found is None:
            pair = default
        else:
            where, value = found
            if (not isinstance(value, list) or len(value) != 2
                    or not all(_is_int(p) and 0 <= p <= high for p in value)):
                raise self._error(where, value,
                                  f"must be [horizontal, vertical] whole pixels from 0 to {high}")
            pair = (value[0], value[1])
        return (self.context.pixels(pair[0]), self.context.pixels(pair[1]))

    def font(self, key: str = "font", default: str | None = None) -> Font:
        """A font: "default", "default-bold", a packaged font's name or a path (relative to
        the theme file); or a table ``{ file = ..., fallbacks = [...] }`` giving that font
        its own ordered fallback list. Other fonts fall back on [font] fallbacks.

        Args:
            key: the key.
            default: "default" or "default-bold" when no table gives it; None means
                the theme's base font ([font] font).
        """
        found = self.lookup(key)
        if found is None:
            if default is None:
                return self.context.font
            return self._fallen_back(self._named_font(f"{self.name}.{key}", default), None)
        where, value = found
        own: tuple[Font, ...] | None = None
        if isinstance(value, dict):
            unknown = set(value) - {"file", "fallbacks"}
            if unknown or "file" not in value:
                raise self._error(where, value, "a font table has 'file' and optionally "
                                  "'fallbacks' (a list of fonts)")
            own = self.font_list(f"{where}.fallbacks", value.get("fallbacks", []))
            where, value = f"{where}.file", value["file"]
        return self._fallen_back(self._named_font(where, value), own)

    def font_list(self, where: str, value: Any) -> tuple[Font, ...]:
        """An ordered list of fonts (names or paths), as [font] fallbacks gives it."""
        if not isinstance(value, list):
            raise self._error(where, value, "must be a list of font names or paths")
        return tuple(self._named_font(f"{where}[{index}]", item)
                     for index, item in enumerate(value))

    def _named_font(self, where: str, value: Any) -> Font:
        if value == "default":
            return default_font()
        if value == "default-bold":
            return default_font(bold=True)
        if value == "default-italic":
            return default_font(italic=True)
        if value == "default-bold-italic":
            return default_font(bold=True, italic=True)
        if not isinstance(value, str):
            raise self._error(where, value, "must be 'default', 'default-bold', a packaged "
                              f"font ({', '.join(PACKAGED_FONTS)}) or a path")
        if value in PACKAGED_FONTS:
            return packaged_font(value)
        try:
            return _load_font(str(self._path(value)))
        except (OSError, ValueError) as error:
            raise self._error(where, value, str(error)) from None

    def _fallen_back(self, font: Font, own: tuple[Font, ...] | None) -> Font:
        """`font` with its own fallbacks, else the theme's, else guikit's."""
        chain = own if own is not None else self.context.fallbacks
        if chain is None:
            chain = packaged_fallbacks()
        chain = tuple(other for other in chain if other is not font)
        return font if font.fallbacks == chain else _with_fallbacks(font, chain)

    def text_size(self, key: str = "text_size", default: int | None = None) -> int:
        """A text size in pixels (1..1024) as written, then scaled with the theme; by
        default the theme's base size (scaled already)."""
        if default is None and not self.has(key):
            self._known.add(key)
            return self.context.text_size
        return self.context.text(self.integer(key, self.context.text_size if default is None
                                              else default, 1, 1024))

    def image(self, key: str = "image") -> Picture | None:
        """An image file (a path relative to the theme file), or None when not given."""
        found = self.lookup(key)
        if found is None:
            return None
        where, value = found
        if not isinstance(value, str):
            raise self._error(where, value, "must be a path to an image file")
        try:
            return Picture.load(self._path(value))
        except (OSError, ValueError) as error:
            raise self._error(where, value, str(error)) from None

    def _path(self, value: str) -> Path:
        path = Path(value)
        if not path.is_absolute() and self.context.folder is not None:
            path = self.context.folder / path
        return path

    # -- nested tables and skins ------------------------------------------------------------

    def table(self, key: str) -> Section:
        """The sub-table `key` ([name.key] in the file), following the same fallbacks."""
        self._known.add(key)
        tables: list[tuple[str, Mapping[str, Any]]] = []
        for index, (name, table) in enumerate(self._tables):
            value = table.get(key, {} if index == 0 else None)
            if isinstance(value, dict):
                tables.append((f"{name}.{key}", value))
            elif index == 0:
                raise self.fail(key, value, "must be a table")
        child = Section(self.context, tables)
        self._children.append(child)
        return child

    def skin(self, key: str, *, shape: Section | None = None, fill: str = "@field",
             text: str = "@text_bright") -> Skin:
        """One state's skin from the sub-table `key`: a rounded box or a 9-slice image.

        A box skin reads fill, fill_bottom, border, glow, highlight, text and tint; its
        corner_radius, border_width and glow_size come from `shape` (this section by
        default). An image skin reads image, slice, text and tint. `fill` and `text` are
        the colours a table that does not give them gets (palette roles by default).
        """
        shape = shape or self
        radius = shape.pixels("corner_radius", 8, 0, 64)
        border_width = shape.pixels("border_width", 2, 0, 32)
        glow_size = shape.pixels("glow_size", 0, 0, 64)
        table = self.table(key)
        table.allow(*_BOX_KEYS, *_IMAGE_KEYS)
        text_color = table.color("text", text)
        tint = table.color("tint", (1.0, 1.0, 1.0, 1.0))
        image = table.image()
        if image is not None:
            return Skin(image, table._slice(image), text_color, 0, tint)
        glow = table.color("glow", None)
        image, margins = cached_box(
            table.color("fill", fill), table.color("fill_bottom", None),
            table.color("border", None), border_width, radius, glow, glow_size,
            table.number("highlight", 0.0),
        )
        return Skin(image, margins, text_color, glow_size if glow is not None else 0, tint)

    def _slice(self, image: Picture) -> tuple[int, int, int, int]:
        found = self.lookup("slice")
        where, edges = found if found is not None else (f"{self.name}.slice", 0)
        if _is_int(edges):
            edges = [edges] * 4
        if (not isinstance(edges, list) or len(edges) != 4
                or not all(_is_int(e) and 0 <= e <= 4096 for e in edges)
                or edges[0] + edges[2] > image.width or edges[1] + edges[3] > image.height):
            raise self._error(where, found[1] if found else 0,
                              "must be one margin or [left, top, right, bottom] that fit the image")
        return (edges[0], edges[1], edges[2], edges[3])

    def skins(
        self,
        states: Sequence[str] = BUTTON_STATES,
        *,
        optional: Sequence[str] = ("disabled",),
        kind: type[Skins] = Skins,
        defaults: Mapping[str, tuple[str, str]] | None = None,
    ) -> Any:
        """Skins for `states` from the sub-tables [name.state], plus `optional` ones given.

        Args:
            states: state names always read (a missing table gives the default look).
            optional: state names read only when some table gives them.
            kind: the Skins class to build (its `from_states` takes name -> Skin).
            defaults: state name -> (fill, text) a table that lacks them gets (colours
                or palette roles), so that a theme without the tables still tells the
                states apart; other states get "@field" and "@text_bright".
        """
        looks = defaults or {}
        found = {}
        for state in (*states, *optional):
            self._known.add(state)
            if state in states or self.has(state):
                fill, text = looks.get(state, ("@field", "@text_bright"))
                found[state] = self.skin(state, fill=fill, text=text)
        return kind.from_states(found)

    # -- after reading ----------------------------------------------------------------------

    def check_unknown(self, moved: Mapping[str, str] | None = None) -> None:
        """Raise ThemeError for the first key of the own table that no reader asked for.

        Args:
            moved: keys a former version read -> where their value goes now; such a key
                is reported with that advice instead of the list of known keys.
        """
        for key, value in self._own.items():
            if key in self._known:
                continue
            if moved and key in moved:
                raise self.fail(key, value, f"no longer read: {moved[key]}")
            known = ", ".join(sorted(self._known)) or "none"
            raise self.fail(key, value, f"unknown key (known: {known})")
        for child in self._children:
            child.check_unknown()


@cache
def _load_font(path: str) -> Font:
    return Font(path)


@cache
def _with_fallbacks(font: Font, fallbacks: tuple[Font, ...]) -> Font:
    return font.with_fallbacks(fallbacks)


def theme_fallbacks(context: ThemeContext, tables: Mapping[str, Any],
                    section: Section | None = None) -> tuple[Font, ...] | None:
    """[font] fallbacks of a theme's tables (None when it gives none)."""
    table = tables.get("font", {})
    reader = section or Section(context, [("font", table if isinstance(table, dict) else {})])
    found = reader.lookup("fallbacks")
    return None if found is None else reader.font_list(*found)
