"""The key-binding file's two formats (the safe reading and writing is guikit.savefile)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

FORMAT_VERSION = 2
"""The version number `save` writes (files without one are the first, key-only format)."""


@dataclass(frozen=True)
class SavedEntry:
    """One action's entry in a file, not yet checked against the bindings.

    Attributes:
        name: the action's saved name.
        keys: the key names given, or None when the entry leaves the keys alone.
        buttons: the controller button names given, or None likewise.
        whole: the lists are everything the action has (format 2); a format-1
            key replaces only the action's first key.
    """

    name: str
    keys: list[Any] | None
    buttons: list[Any] | None
    whole: bool = True


def saved_entries(data: dict[str, Any]) -> tuple[list[SavedEntry], list[str]]:
    """The entries of a file in either format, and what is wrong with its shape.

    Format 1 (guikit before gamepads) maps action names to one key name each:
    ``{"MOVE_FORWARD": "W"}``. Format 2 has a version and per action lists of
    keys and controller buttons:
    ``{"version": 2, "bindings": {"MOVE_FORWARD": {"keys": ["W"], "buttons": ["DPAD_UP"]}}}``.
    """
    if "version" not in data:
        return _format_1_entries(data)
    version = data["version"]
    if version != FORMAT_VERSION or isinstance(version, bool):
        return [], [f"unsupported version {version!r} (this guikit reads 1 and {FORMAT_VERSION})"]
    table = data.get("bindings")
    if not isinstance(table, dict):
        return [], [f"'bindings' must be a JSON object, found {type(table).__name__}"]
    entries: list[SavedEntry] = []
    problems: list[str] = []
    for name, value in table.items():
        if isinstance(value, str):  # a hand-edited "ACTION": "W" inside format 2
            entries.append(SavedEntry(name, [value], None, whole=False))
            continue
        if not isinstance(value, dict):
            problems.append(f"action {name!r}: expected an object with 'keys' and 'buttons'")
            continue
        lists = {}
        for part in ("keys", "buttons"):
            given = value.get(part)
            if given is not None and not isinstance(given, list):
                problems.append(f"action {name!r}: {part!r} must be a list of names")
                given = None
            lists[part] = given
        entries.append(SavedEntry(name, lists["keys"], lists["buttons"]))
    return entries, problems


def _format_1_entries(data: dict[str, Any]) -> tuple[list[SavedEntry], list[str]]:
    return [SavedEntry(name, [value], None, whole=False) for name, value in data.items()], []


def format_2(table: dict[str, dict[str, list[str]]]) -> dict[str, Any]:
    """The file content `save` writes for action name -> {"keys": [...], "buttons": [...]}."""
    return {"version": FORMAT_VERSION, "bindings": table}


