"""`Theme`: a theme file's tables, its base font and background, and styles read on demand.

A widget's style type registers its section when the widget's module is imported
(`guikit.theme.style`); the theme package imports no widget. A theme reads (and
checks) the sections whose styles are registered when it is built; a section no
style has claimed yet is checked when a style first asks for it, or by
`Theme.check()`, which also rejects sections no style reads.

`Theme.load` / `from_toml` / `from_tables` call `check()` unless told
`check=False`: a file a user wrote is checked whole at once (guikit's own widget
modules are imported for that). A game with widgets of its own loads with
`check=False` before importing them, and calls `check()` after. The bundled themes
(`Theme.default()`, `Theme.builtin`) are not checked when built, so they import no
widget module; the test suite checks them.
"""

from __future__ import annotations

import importlib
import math
import os
import weakref
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from functools import cache
from importlib import resources
from pathlib import Path
from typing import TYPE_CHECKING, Any, TypeVar, overload

from guikit.text.font import Font, default_font
from guikit.theme import source
from guikit.theme.color import Color
from guikit.theme.errors import ThemeError
from guikit.theme.palette import ROLES
from guikit.theme.section import Section, ThemeContext, theme_fallbacks
from guikit.theme.style import Style, registered_sections, style_type_for
from guikit.theme.widget_styles import ButtonStyle, LabelStyle

if TYPE_CHECKING:
    from guikit.theme.watch import ThemeWatcher

S = TypeVar("S", bound=Style)

_THEME_SECTIONS = ("theme", "font")
_DEFAULT_BACKGROUND: Color = (0.06, 0.07, 0.1, 1.0)


@dataclass(frozen=True, eq=False)
class Theme:
    """A theme: the parsed tables of a theme file plus what every widget shares.

    Widgets read their looks with `theme.style_for(widget)` (by the widget's
    `style_section`) or `theme.style(StyleType)`; styles are read once per theme and
    kept. The sections of every style registered when the theme is loaded are checked
    then, so a bad value in them is a `ThemeError` at load; call `check()` to check
    the rest too (a game does, after importing its own widgets).

    Attributes:
        name: the theme's name.
        source: the file it was read from.
        background: a colour for the screen behind the menu (the app clears with it).
        font: the base font.
        text_size: the base text size in pixels (scaled with the theme).
        tables: the file's tables as parsed (read-only by convention).
        folder: where the file's relative paths start.
        palette: role -> colour, from [theme] (see `guikit.theme.palette`).
        scale: what pixel and text sizes were multiplied by (`scaled`); 1 as written.
        text_limits: (smallest, largest) text size a scaled theme keeps to.
        base: the unscaled theme this one was scaled from (itself when unscaled).
        text_scale: what text sizes were multiplied by on top of `scale` (`scaled`'s
            `text_factor`, a player's text-size setting); 1 as written.
    """

    name: str
    source: str
    background: Color
    font: Font
    text_size: int
    tables: Mapping[str, Any] = field(default_factory=dict, repr=False)
    folder: Path | None = field(default=None, repr=False)
    palette: Mapping[str, Color] = field(default_factory=dict, repr=False)
    scale: float = 1.0
    text_limits: tuple[int, int] = (1, 1024)
    unscaled: Theme | None = field(default=None, repr=False)
    text_scale: float = 1.0
    _styles: dict[tuple[type[Style], str], Style] = field(
        default_factory=dict, init=False, repr=False)
    _scaled: weakref.WeakValueDictionary[tuple[float, float, int, int], Theme] = field(
        default_factory=weakref.WeakValueDictionary, init=False, repr=False)

    # -- loading ----------------------------------------------------------------------------

    @classmethod
    def load(cls, path: str | os.PathLike[str], *, check: bool = True) -> Theme:
        """Read a theme file (and `check()` it whole, unless `check=False`).

        Raises:
            FileNotFoundError: naming the path when there is no such file.
            ThemeError: naming the file, and the key and value that are wrong.
        """
        path = Path(path)
        if not path.is_file():
            raise FileNotFoundError(f"theme file not found: {path}")
        try:
            data = path.read_bytes()
        except OSError as error:
            raise ThemeError(str(path), None, None, f"cannot be read: {error}") from None
        return cls.from_toml(source.decode(data, str(path)), file=str(path), folder=path.parent,
                             check=check)

    @classmethod
    def from_toml(cls, text: str, *, file: str = "<string>", folder: Path | None = None,
                  check: bool = True) -> Theme:
        """Build a theme from TOML text; `folder` resolves relative font and image paths.

        Raises:
            ThemeError: naming the file, the key and the value that are wrong.
        """
        return cls.from_tables(source.parse(text, file), file=file, folder=folder, check=check)

    @classmethod
    def from_tables(cls, tables: Mapping[str, Any], *, file: str = "<tables>",
                    folder: Path | None = None, check: bool = True) -> Theme:
        """Build a theme from parsed tables.

        Args:
            tables: the file's tables.
            file: its name, for messages.
            folder: where relative font and image paths start.
            check: check every section now (`check()`); with False only the sections of
                styles registered now are read, the others when a style first asks.

        Raises:
            ThemeError: naming the file, the key and the value that are wrong.
        """
        theme = cls._build(tables, file, folder, 1.0, (1, 1024), None)
        return theme.check() if check else theme

    @classmethod
    def _build(cls, tables: Mapping[str, Any], file: str, folder: Path | None, scale: float,
               text_limits: tuple[int, int], unscaled: Theme | None,
               text_scale: float = 1.0) -> Theme:
        context = ThemeContext(file, folder, default_font(), 18)
        head = _section(context, tables, "theme")
        _app_sections(head)  # checked here; `check()` reads it again
        name = head.string("name", Path(file).stem)
        background = head.color("background", _DEFAULT_BACKGROUND)
        palette = {role: head.color(role, ROLES[role]) for role in ROLES if role != "background"}
        palette["background"] = background
        head.check_unknown()
        base = _section(context, tables, "font")
        fallbacks = theme_fallbacks(context, tables, base)
        context = ThemeContext(file, folder, default_font(), 18, fallbacks)
        base = _section(context, tables, "font")
        base.lookup("fallbacks")
        font = base.font("font", "default")
        text_size = base.integer("size", 18, 1, 1024)
        base.check_unknown()
        if scale * text_scale != 1.0:
            low, high = text_limits
            text_size = min(max(low, round(text_size * scale * text_scale)), high)
        theme = cls(name, file, background, font, text_size, dict(tables), folder, palette,
                    scale, text_limits, unscaled, text_scale)
        for section, kind in registered_sections().items():
            theme.style(kind, section)
        return theme

    def check(self) -> Theme:
        """Check every section of the theme now; returns the theme.

        guikit's own widget modules are imported first (so their sections are known);
        import your own widgets before calling it. Every section must be read by a
        registered style, and read without error, or be one of `[theme] app_sections`
        (an application's own, which its style checks when it reads them).

        Raises:
            ThemeError: for a section no style reads (naming the known ones), or a bad
                key or value in any section.
        """
        _import_guikit_widgets()
        sections = registered_sections()
        context = ThemeContext(self.source, self.folder, self.font, self.text_size)
        app_sections = _app_sections(_section(context, self.tables, "theme"))
        for name, value in self.tables.items():
            if name not in sections and name not in _THEME_SECTIONS and name not in app_sections:
                known = ", ".join(sorted([*_THEME_SECTIONS, *sections]))
                raise ThemeError(self.source, name, value, f"unknown section (known: {known}; "
                                 "a widget's style adds its section when its module is "
                                 "imported; an application's own go in [theme] app_sections)")
        for section, kind in sections.items():
            self.style(kind, section)
        return self

    def scaled(self, factor: float, *, text_factor: float = 1.0, min_text_size: int = 1,
               max_text_size: int = 1024) -> Theme:
        """This theme with every size multiplied by `factor`, exactly as each field says.

        Pixel sizes (`fields.pixels`, paddings, the skins' corners, borders and glows)
        and text sizes scale, defaults included; counts, fractions, colours and fonts do
        not. A size that was not 0 stays at least 1 pixel, and text sizes stay within
        `min_text_size`..`max_text_size`. Scaling a scaled theme scales its base by the
        product. A copy is kept (weakly) per factor and limits, so asking again is cheap
        while the copy is in use.

        `text_factor` multiplies the text sizes alone, on top of `factor` (a player's
        text-size setting, apart from the UI scale); a scaled theme's own text factor is
        replaced, not multiplied.

        Raises:
            ValueError: when factor or text_factor is not a finite number > 0 or the
                limits are wrong.
        """
        number = float(factor)
        if not (math.isfinite(number) and number > 0):
            raise ValueError(f"a theme scale must be a finite number > 0, got {factor!r}")
        text_number = float(text_factor)
        if not (math.isfinite(text_number) and text_number > 0):
            raise ValueError(f"a theme's text factor must be a finite number > 0, got "
                             f"{text_factor!r}")
        if not (isinstance(min_text_size, int) and isinstance(max_text_size, int)
                and 1 <= min_text_size <= max_text_size <= 1024):
            raise ValueError("text size limits must be whole numbers with 1 <= min_text_size "
                             f"<= max_text_size <= 1024, got {min_text_size!r}, "
                             f"{max_text_size!r}")
        base = self.base
        number *= self.scale
        limits = (min_text_size, max_text_size)
        if number == 1.0 and text_number == 1.0 and limits == (1, 1024):
            return base
        key = (number, text_number, *limits)
        theme = base._scaled.get(key)
        if theme is None:
            theme = Theme._build(base.tables, base.source, base.folder, number, limits, base,
                                 text_number)
            base._scaled[key] = theme
        return theme

    @property
    def base(self) -> Theme:
        """The unscaled theme this one was scaled from (itself when not scaled)."""
        return self.unscaled if self.unscaled is not None else self

    @classmethod
    def default(cls) -> Theme:
        """The theme that ships with guikit (built once)."""
        return cls.builtin("default")

    @classmethod
    def builtin(cls, name: str) -> Theme:
        """A theme that ships with guikit, by name ("default", "light"); built once.

        Raises:
            ValueError: naming the theme and the bundled ones.
        """
        if name not in cls.builtin_names():
            raise ValueError(f"no bundled theme {name!r} (bundled: "
                             f"{', '.join(cls.builtin_names())})")
        return _builtin(name)

    @staticmethod
    def builtin_names() -> tuple[str, ...]:
        """The names of the bundled themes."""
        return _builtin_names()

    @staticmethod
    def watch(path: str | os.PathLike[str], on_change: Callable[[Theme], object] | None = None,
              *, interval: float = 0.25) -> ThemeWatcher:
        """A ThemeWatcher that re-reads `path` when it changes on disk (call its `poll()`)."""
        from guikit.theme.watch import ThemeWatcher

        return ThemeWatcher(path, on_change, interval=interval)

    # -- styles -----------------------------------------------------------------------------

    @overload
    def style(self, kind: type[S], section: str | None = None) -> S: ...

    @overload
    def style(self, kind: str, section: None = None) -> Style: ...

    def style(self, kind: type[Style] | str, section: str | None = None) -> Style:
        """The style of a type (its own section, or `section`), or of a section by name.

        Raises:
            KeyError: for a section no style type reads.
            ValueError: for a section another style type reads.
            ThemeError: when the theme's tables give a bad value for it.
        """
        if isinstance(kind, str):
            section, kind = kind, style_type_for(kind)
        elif section is None:
            section = kind.section
        key = (kind, section)
        style = self._styles.get(key)
        if style is None:
            style = self._read_style(kind, section)
            self._styles[key] = style
        return style

    @overload
    def style_for(self, widget: object, kind: type[S]) -> S: ...

    @overload
    def style_for(self, widget: object, kind: None = None) -> Any: ...

    def style_for(self, widget: object, kind: type[S] | None = None) -> Any:
        """The style of a widget, by its `style_section` (a class or instance attribute).

        Args:
            widget: anything with a `style_section` naming a registered section.
            kind: the style type the caller expects (checked), for a typed result.

        Raises:
            TypeError: when the widget names no section or it is read by another type.
        """
        section = getattr(widget, "style_section", None)
        if not isinstance(section, str):
            raise TypeError(f"{type(widget).__name__} has no style_section naming its "
                            "theme section")
        style = self.style(section)
        if kind is not None and not isinstance(style, kind):
            raise TypeError(f"{type(widget).__name__}: section {section!r} gives a "
                            f"{type(style).__name__}, not a {kind.__name__}")
        return style

    def _fallbacks(self) -> tuple[Font, ...] | None:
        """[font] fallbacks (checked when the theme was loaded)."""
        bare = ThemeContext(self.source, self.folder, self.font, self.text_size)
        return theme_fallbacks(bare, self.tables)

    def _read_style(self, kind: type[Style], section: str) -> Style:
        registered = registered_sections().get(section)
        if registered is not None and not issubclass(registered, kind):
            raise ValueError(f"theme section {section!r} is read by {registered.__name__}, "
                             f"not {kind.__name__}")
        context = ThemeContext(self.source, self.folder, self.font, self.text_size,
                               self._fallbacks(), self.palette, self.scale, self.text_limits,
                               self.text_scale)
        own = _section(context, self.tables, section)
        chain = [own._tables[0]]
        chain += [(name, table) for name in kind.chain(section)[1:]
                  if isinstance(table := self.tables.get(name), dict)]
        reading = Section(context, chain)
        style = kind.read(reading)
        reading.check_unknown(kind.moved)
        return style

    # -- the book's widgets -----------------------------------------------------------------

    @property
    def label(self) -> LabelStyle:
        """Label style ([label])."""
        return self.style(LabelStyle)

    @property
    def title(self) -> LabelStyle:
        """Style of large headings ([title], falling back to [label])."""
        return self.style(LabelStyle, "title")

    @property
    def button(self) -> ButtonStyle:
        """Button style ([button] and its state tables)."""
        return self.style(ButtonStyle)


@cache
def _import_guikit_widgets() -> None:
    # Only `check()` does this: every module that defines an exported widget declares
    # its style there (guikit.gui imports its modules lazily).
    widgets = importlib.import_module("guikit.gui")
    for module in sorted(set(widgets.EXPORTS.values())):
        importlib.import_module(module)


def _app_sections(head: Section) -> frozenset[str]:
    """[theme] app_sections: sections an application reads with a style of its own.

    A program that never registers that style (guikit alone, another game) loads the
    theme all the same; the application's style checks its section when it reads it.
    """
    found = head.lookup("app_sections")
    if found is None:
        return frozenset()
    where, value = found
    if not isinstance(value, list) or not all(isinstance(v, str) and v.isidentifier()
                                              for v in value):
        raise ThemeError(head.context.file, where, value, "must be a list of section names")
    return frozenset(value)


def _section(context: ThemeContext, tables: Mapping[str, Any], name: str) -> Section:
    value = tables.get(name, {})
    if not isinstance(value, dict):
        raise ThemeError(context.file, name, value, "must be a table")
    return Section(context, [(name, value)])


def _themes_folder() -> Any:
    return resources.files("guikit").joinpath("data", "themes")


@cache
def _builtin_names() -> tuple[str, ...]:
    names = [entry.name.removesuffix(".toml") for entry in _themes_folder().iterdir()
             if entry.name.endswith(".toml")]
    return tuple(sorted(names, key=lambda name: (name != "default", name)))


@cache
def _builtin(name: str) -> Theme:
    file = f"guikit/data/themes/{name}.toml"
    data = _themes_folder().joinpath(f"{name}.toml").read_bytes()
    # Not checked here (that would import every widget module): the tests check them.
    return Theme.from_toml(source.decode(data, file), file=file, check=False)
