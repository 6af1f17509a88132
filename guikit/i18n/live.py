"""Who shows a `Msg` now: the live registry that `set_language` walks.

An attribute that may hold a message calls ``localize(owner, name, value)`` in its
setter and stores what it returns: the text in the current language. When
`value` holds a `Msg` (itself, or among the items of a list or tuple, such as a
Selector's options) the owner is remembered, weakly, with the value as given; on
every change of language the registry assigns that value again
(``setattr(owner, name, value)``), so the setter resolves it in the new language
and does what it does for any new text: an Observable compares, redraws and
re-lays out only when the text changed. Assigning a plain string forgets the
message.

Widgets are held weakly: a widget that is gone leaves the registry with it.
"""

from __future__ import annotations

import weakref
from collections.abc import Callable
from typing import Any

from guikit.errors import shown
from guikit.i18n import localizer
from guikit.i18n.message import Msg

_held: dict[int, tuple[weakref.ref[Any], dict[str, Any]]] = {}


def holds_message(value: object) -> bool:
    """Whether `value` is a `Msg` or a list or tuple with one among its items."""
    if isinstance(value, Msg):
        return True
    return isinstance(value, list | tuple) and any(isinstance(item, Msg) for item in value)


def resolve(value: Any) -> Any:
    """`value` with every `Msg` in it turned into its text now (a list stays a list)."""
    if isinstance(value, Msg):
        return value.text()
    if isinstance(value, list | tuple) and any(isinstance(item, Msg) for item in value):
        return type(value)(item.text() if isinstance(item, Msg) else item for item in value)
    return value


def localize(owner: object, name: str, value: Any) -> Any:
    """What the attribute `name` of `owner` shows for `value`: `value` resolved, with the
    owner remembered (weakly) when it holds a message, forgotten when it holds none.

    Raises:
        TypeError: when `value` holds a message and `owner` cannot be weakly referenced.
    """
    if value.__class__ is str:
        if _held and id(owner) in _held:
            forget(owner, name)
        return value
    if not holds_message(value):
        if _held and id(owner) in _held:
            forget(owner, name)
        return value
    text = resolve(value)
    key = id(owner)
    entry = _held.get(key)
    if entry is None or entry[0]() is not owner:
        try:
            ref = weakref.ref(owner, _dropper(key))
        except TypeError:
            raise TypeError(f"{shown(owner)} cannot hold a Msg: guikit.i18n keeps message "
                            "holders by weak reference") from None
        entry = (ref, {})
        _held[key] = entry
    entry[1][name] = value
    return text


def forget(owner: object, name: str | None = None) -> None:
    """Stop re-resolving `owner`'s attribute `name` (None: all of them)."""
    entry = _held.get(id(owner))
    if entry is None or entry[0]() is not owner:
        return
    if name is None:
        entry[1].clear()
    else:
        entry[1].pop(name, None)
    if not entry[1]:
        _held.pop(id(owner), None)


def message_of(owner: object, name: str) -> Any:
    """The value holding a message that `owner.name` was given, or None."""
    entry = _held.get(id(owner))
    if entry is None or entry[0]() is not owner:
        return None
    return entry[1].get(name)


def holders() -> list[object]:
    """Every live object showing a message now."""
    return [owner for ref, _names in list(_held.values()) if (owner := ref()) is not None]


def _named(owner: object) -> str:
    return f"a {type(owner).__qualname__} ({shown(owner)})"


def _dropper(key: int) -> Callable[[weakref.ref[Any]], None]:
    def drop(_gone: weakref.ref[Any]) -> None:
        _held.pop(key, None)

    return drop


def relocalize() -> None:
    """Assign every held message again, so its holder shows it in the current language.

    A setter that raises is reported (a `TranslationWarning` naming the holder and the
    attribute) and the others go on.
    """
    for ref, names in list(_held.values()):
        owner = ref()
        if owner is None:
            continue
        for name, value in list(names.items()):
            try:
                setattr(owner, name, value)
            except Exception as exc:  # one bad holder must not leave the rest untranslated
                localizer._warn(f"could not show the {name} of {_named(owner)} in the new "
                                f"language: {type(exc).__name__}: {exc}")


localizer.default.add_relocalizer(relocalize)


__all__ = ["forget", "holders", "holds_message", "localize", "message_of", "relocalize",
           "resolve"]
