"""`CATALOG`: every exported widget, with a typical instance of it.

Built from `guikit.gui.EXPORTS` and the widgets themselves: each concrete Component
among the exports is an entry, made by its class's `example()` and grouped by its
`family`. A new widget is in the catalog (so in the galleries, the tree fuzz and
the render tests) as soon as its export line is, with no list to edit.

    from guikit.gui import CATALOG

    for name, entry in CATALOG.items():
        widget = entry.make()          # a fresh, typical instance
    values = CATALOG.family("value")   # the gallery's rows
"""

from __future__ import annotations

import importlib
import inspect
from collections.abc import Iterator, Mapping
from dataclasses import dataclass
from functools import cached_property

from guikit.gui.component import Component


@dataclass(frozen=True)
class CatalogEntry:
    """One exported widget.

    Attributes:
        name: its exported name ("Slider").
        kind: its class.
        family: its group ("value", "overlay", "scroll", "text", "layout", "widget").
    """

    name: str
    kind: type[Component]
    family: str

    def make(self) -> Component:
        """A fresh typical instance (`kind.example()`)."""
        return self.kind.example()


class Catalog(Mapping[str, CatalogEntry]):
    """The exported widgets by name, in EXPORTS order; read on first use (importing them)."""

    @cached_property
    def _entries(self) -> dict[str, CatalogEntry]:
        from guikit.gui import EXPORTS

        entries = {}
        for name, module in EXPORTS.items():
            value = getattr(importlib.import_module(module), name)
            if isinstance(value, type) and issubclass(value, Component) \
                    and not inspect.isabstract(value):
                entries[name] = CatalogEntry(name, value, value.family)
        return entries

    def __getitem__(self, name: str) -> CatalogEntry:
        return self._entries[name]

    def __iter__(self) -> Iterator[str]:
        return iter(self._entries)

    def __len__(self) -> int:
        return len(self._entries)

    def family(self, family: str) -> list[CatalogEntry]:
        """The entries of one family, in catalog order."""
        return [entry for entry in self._entries.values() if entry.family == family]

    def __repr__(self) -> str:
        return f"<Catalog of {len(self)} widgets>"


CATALOG = Catalog()
"""Every exported widget by name (see the module docstring)."""

__all__ = ["CATALOG", "Catalog", "CatalogEntry"]
