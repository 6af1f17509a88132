"""Old public names kept one release after a rename, with a DeprecationWarning on use."""

from __future__ import annotations

import warnings
from collections.abc import Callable


def renamed(module: str, old: str, new: str, value: object, why: str) -> Callable[[str], object]:
    """A module-level `__getattr__` that serves `old` as `value`, warning on each use.

    Args:
        module: the module's name, for messages ("guikit.events").
        old: the former name.
        new: the name to use now.
        value: what the old name gives.
        why: the reason in a few words (what the old name clashed with).
    """

    def old_name(name: str) -> object:
        if name == old:
            warnings.warn(f"{module}.{old} is now {module}.{new} ({why}); the old name will be "
                          "removed in the next release", DeprecationWarning, stacklevel=2)
            return value
        raise AttributeError(f"module {module!r} has no attribute {name!r}")

    return old_name
