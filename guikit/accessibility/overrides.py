"""`accessible_name`, `accessible_description` and `accessible_role` on every Component.

Each is None until set, which means "what the widget says itself" (its caption,
its tooltip, the role of its class). Setting one to a different value marks the
widget changed, so the next accessibility pass sends it; a role is checked
against AccessKit's role names when it is set.

This module imports nothing heavy: `guikit.gui.component` declares the three
properties with it.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from guikit.accessibility.info import role_name


def _text(value: object) -> str | None:
    if value is None:
        return None
    if not isinstance(value, str):
        raise TypeError(f"an accessible name or description must be a str or None, "
                        f"got {value!r}")
    return value


def _role(value: object) -> str | None:
    return None if value is None else role_name(value)


class AccessibleOverride:
    """A property that is None by default and marks its widget changed when set.

    Unlike `Observable`, the first assignment counts as a change: the override is
    usually set after the widget was built, and maybe after it was exposed.
    """

    def __init__(self, convert: Callable[[object], Any], doc: str) -> None:
        self.convert = convert
        self.__doc__ = doc
        self.attr = ""

    def __set_name__(self, owner: type, name: str) -> None:
        self.attr = f"_{name}"

    def __get__(self, obj: Any, owner: type | None = None) -> Any:
        if obj is None:
            return self
        return getattr(obj, self.attr, None)

    def __set__(self, obj: Any, value: Any) -> None:
        new = self.convert(value)
        if getattr(obj, self.attr, None) != new:
            setattr(obj, self.attr, new)
            obj.invalidate()


def accessible_name() -> AccessibleOverride:
    """The `accessible_name` property."""
    return AccessibleOverride(_text, "What a screen reader calls this widget (None: its "
                                     "caption, or the label before it).")


def accessible_description() -> AccessibleOverride:
    """The `accessible_description` property."""
    return AccessibleOverride(_text, "What a screen reader adds after the name (None: the "
                                     "tooltip).")


def accessible_role() -> AccessibleOverride:
    """The `accessible_role` property."""
    return AccessibleOverride(_role, "The accessible role, an accesskit.Role name such as "
                                     "'button' (None: the role of the widget's class).")


__all__ = ["AccessibleOverride", "accessible_description", "accessible_name",
           "accessible_role"]
