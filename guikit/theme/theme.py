"""`Theme`: a theme file's tables, its base font and background, and styles read on demand."""

from __future__ import annotations

import importlib
import os
import pkgutil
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
from guikit.theme.section import Section, ThemeContext, theme_fallbacks
from guikit.theme.style import Style, registered_sections, style_type_for
from guikit.theme.widget_styles import ButtonStyle, LabelStyle

if TYPE_CHECKING:
    from guikit.theme.watch import ThemeWatcher

S = TypeVar("S", bound=Style)

_THEME_SECTIONS = ("theme", "font")
_DEFAULT_BACKGROUND: Color = (0.06, 0.07, 0.1, 1.0)
# Imported before a file is checked, so the sections of guikit's own widgets are known
# even when a game loads its theme before it touches them.
_WIDGET_PACKAGES = ("guikit.gui",)


@dataclass(frozen=True, eq=False)
class Theme:
    """A theme: the parsed tables of a theme file plus what every widget shares.

    Widgets read their looks with `theme.style_for(widget)` (by the widget's
    `style_section`) or `theme.style(StyleType)`; styles are read once per theme and
    kept. Every section of the file is checked when the theme is loaded, so a bad
    value is a `ThemeError` then, never while drawing.

    Attributes:
        name: the theme's name.
        source: the file it was read from.
        background: a colour for the screen behind the menu (the app clears with it).
        font: the base font.
        text_size: the base text size in pixels.
        tables: the file's tables as parsed (read-only by convention).
    """

    name: str
    source: str
    background: Color
    font: Font
    text_size: int
    tables: Mapping[str, Any] = field(default_factory=dict, repr=False)
    folder: Path | None = field(default=None, repr=False)
    _styles: dict[tuple[type[Style], str], Style] = field(
        default_factory=dict, init=False, repr=False)

    # -- loading ----------------------------------------------------------------------------

    @classmethod
    def load(cls, path: str | os.PathLike[str]) -> Theme:
        """Read a theme file.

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
        return cls.from_toml(source.decode(data, str(path)), file=str(path), folder=path.parent)

    @classmethod
    def from_toml(cls, text: str, *, file: str = "<string>", folder: Path | None = None) -> Theme:
        """Build a theme from TOML text; `folder` resolves relative font and image paths.

        Raises:
            ThemeError: naming the file, the key and the value that are wrong.
        """
        return cls.from_tables(source.parse(text, file), file=file, folder=folder)

    @classmethod
    def from_tables(cls, tables: Mapping[str, Any], *, file: str = "<tables>",
                    folder: Path | None = None) -> Theme:
        """Build a theme from parsed tables and check every section.

        Raises:
            ThemeError: naming the file, the key and the value that are wrong.
        """
        _import_widget_modules()
        sections = registered_sections()
        context = ThemeContext(file, folder, default_font(), 18)
        head = _section(context, tables, "theme")
        app_sections = _app_sections(head)
        for name, value in tables.items():
            if name not in sections and name not in _THEME_SECTIONS and name not in app_sections:
                known = ", ".join(sorted([*_THEME_SECTIONS, *sections]))
                raise ThemeError(file, name, value, f"unknown section (known: {known}; a "
                                 "widget's style adds its section when its module is imported; "
                                 "an application's own go in [theme] app_sections)")
        name = head.string("name", Path(file).stem)
        background = head.color("background", _DEFAULT_BACKGROUND)
        head.check_unknown()
        base = _section(context, tables, "font")
        fallbacks = theme_fallbacks(context, tables, base)
        context = ThemeContext(file, folder, default_font(), 18, fallbacks)
        base = _section(context, tables, "font")
        base.lookup("fallbacks")
        font = base.font("font", "default")
        text_size = base.integer("size", 18, 1, 1024)
        base.check_unknown()
        theme = cls(name, file, background, font, text_size, dict(tables), folder)
        for section, kind in sections.items():
            theme.style(kind, section)
        return theme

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
                               self._fallbacks())
        own = _section(context, self.tables, section)
        chain = [own._tables[0]]
        chain += [(name, table) for name in kind.chain(section)[1:]
                  if isinstance(table := self.tables.get(name), dict)]
        reading = Section(context, chain)
        style = kind.read(reading)
        reading.check_unknown()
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
def _import_widget_modules() -> None:
    # Every module of the widget packages, not only the package: a widget declares its
    # style in its own module, and guikit.gui imports its modules lazily.
    for package_name in _WIDGET_PACKAGES:
        package = importlib.import_module(package_name)
        for module in pkgutil.iter_modules(getattr(package, "__path__", [])):
            if not module.name.startswith("_"):
                importlib.import_module(f"{package_name}.{module.name}")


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
    return Theme.from_toml(source.decode(data, file), file=file)
