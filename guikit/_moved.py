"""Modules that moved into packages keep their old import paths.

`import guikit.events` (and `actions`, `repeat`, `event_guard`) gives the module that
now lives in `guikit.input`: the same module object, so classes and enums are the
same under either name. There is no file at the old path on purpose: with one, git
would not see the move, and a change made elsewhere to the old file would not
follow it into the new one. Type checkers read the `.pyi` stub left at each old path.
"""

from __future__ import annotations

import importlib
import importlib.abc
import importlib.machinery
import importlib.util
import sys
from collections.abc import Sequence
from types import ModuleType

MOVED = {
    "guikit.events": "guikit.input.events",
    "guikit.actions": "guikit.input.actions",
    "guikit.repeat": "guikit.input.repeat",
    "guikit.event_guard": "guikit.input.event_guard",
    "guikit._bindings_io": "guikit.input._bindings_io",
}
"""Old module name -> where the module lives now."""


class MovedModules(importlib.abc.MetaPathFinder, importlib.abc.Loader):
    """Finds an old module name and answers with the module at its new place."""

    def find_spec(self, fullname: str, path: Sequence[str] | None,
                  target: ModuleType | None = None) -> importlib.machinery.ModuleSpec | None:
        if fullname not in MOVED:
            return None
        return importlib.util.spec_from_loader(fullname, self)

    def create_module(self, spec: importlib.machinery.ModuleSpec) -> ModuleType:
        return importlib.import_module(MOVED[spec.name])

    def exec_module(self, module: ModuleType) -> None:
        """Nothing: the module ran when it was imported under its new name."""


def install() -> None:
    """Put the finder in front of the import system (once)."""
    if not any(isinstance(finder, MovedModules) for finder in sys.meta_path):
        sys.meta_path.insert(0, MovedModules())
