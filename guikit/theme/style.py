"""Styles: typed dataclasses a widget reads its looks from, one per theme section.

A style type names the theme section it reads (`section = "slider"`), optionally
sections it borrows missing keys from (`fallback = ("button",)`) and further
sections of the same shape (`variants = ("title",)`), and declares its fields with
the readers of `guikit.theme.fields`. Defining the class registers its sections, so
a theme file may hold them; nothing in the theme package changes for a new widget::

    @dataclass(frozen=True, eq=False)
    class SliderStyle(Style):
        section = "slider"
        fallback = ("button",)

        track: Color = fields.color("#2c3447")
        thickness: int = fields.integer(6, 1, 64)

A style that needs more than one reader per field overrides `read(section)`.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Mapping
from typing import Any, ClassVar, TypeVar

from guikit.theme.section import Section

S = TypeVar("S", bound="Style")

_READER = "guikit.theme.reader"
_registry: dict[str, type[Style]] = {}


class Style:
    """Base of every style type (subclasses are frozen dataclasses).

    Class attributes:
        section: the theme section (top-level table) the style reads.
        fallback: sections whose values fill keys missing from `section`, in order.
        variants: more sections read by this style type (a variant falls back to
            `section` first, e.g. "title" to "label").
        moved: keys a former release read -> where they went (a theme that still gives
            one fails with that advice, not a bare "unknown key").
    """

    section: ClassVar[str]
    fallback: ClassVar[tuple[str, ...]] = ()
    variants: ClassVar[tuple[str, ...]] = ()
    moved: ClassVar[Mapping[str, str]] = {}

    def __init_subclass__(cls, **kwargs: Any) -> None:
        super().__init_subclass__(**kwargs)
        # Read from the class body (not inherited), so a subclass that names no section
        # of its own registers nothing, and a dataclass(slots=True) copy re-registers.
        own = cls.__dict__
        if isinstance(own.get("fallback"), str):
            cls.fallback = (own["fallback"],)
        if "section" in own:
            _register(own["section"], cls)
        for variant in own.get("variants", ()):
            _register(variant, cls)

    @classmethod
    def add_variant(cls, section: str) -> None:
        """Let theme files hold another section of this style type (e.g. "danger_button")."""
        _register(section, cls)
        cls.variants = (*cls.variants, section)

    @classmethod
    def read(cls: type[S], section: Section) -> S:
        """Build the style from a theme section, one reader per declared field."""
        if not dataclasses.is_dataclass(cls):
            raise TypeError(f"{cls.__name__} is not a dataclass: declare it with "
                            "@dataclass(frozen=True, eq=False) or override read()")
        values = {}
        for field in dataclasses.fields(cls):
            spec = field.metadata.get(_READER)
            if spec is None:
                raise TypeError(f"{cls.__name__}.{field.name} has no theme reader: declare it "
                                "with guikit.theme.fields or override read()")
            reader, key = spec
            values[field.name] = reader(section, key or field.name)
        return cls(**values)

    @classmethod
    def chain(cls, section: str) -> tuple[str, ...]:
        """The sections a lookup of `section` reads, own first, without repeats."""
        names = [section]
        if section != cls.section:
            names.append(cls.section)
        names.extend(cls.fallback)
        return tuple(dict.fromkeys(names))


def _register(section: str, style: type[Style]) -> None:
    if not isinstance(section, str) or not section.isidentifier():
        raise TypeError(f"{style.__name__}: a style section is a plain name, got {section!r}")
    if section in ("theme", "font"):
        raise TypeError(f"{style.__name__}: [{section}] belongs to the theme itself")
    current = _registry.get(section)
    same = current is not None and (current.__module__, current.__qualname__) == (
        style.__module__, style.__qualname__)
    if current is not None and not same and current is not style:
        raise TypeError(f"theme section {section!r} is already read by "
                        f"{current.__module__}.{current.__qualname__}")
    _registry[section] = style


def style_type_for(section: str) -> type[Style]:
    """The style type registered for a section.

    Raises:
        KeyError: naming the section and the registered ones.
    """
    try:
        return _registry[section]
    except KeyError:
        raise KeyError(f"no style reads theme section {section!r} (registered: "
                       f"{', '.join(sorted(_registry))})") from None


def registered_sections() -> dict[str, type[Style]]:
    """Every section a style type reads -> that type (a copy)."""
    return dict(_registry)


def reader_field(reader: Callable[[Section, str], Any], key: str | None = None) -> Any:
    """A dataclass field read by `reader(section, key)`; `key` defaults to the field's name."""
    return dataclasses.field(metadata={_READER: (reader, key)})
