"""Reading and writing key-binding files: never crash on a bad file, never leave a half one.

The bindings reader must survive anything a disk, a text editor or a killed
process can leave behind: bytes that are not UTF-8, a byte-order mark, JSON
nested deeper than Python's parser can follow, a file far too large to be
bindings, and the temporaries of saves that were killed before they could
rename them. Everything here reports problems as strings for the caller's one
warning and raises nothing but what `write_json_atomically` documents.
"""

from __future__ import annotations

import contextlib
import json
import os
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

MAX_FILE_BYTES = 1 << 20
"""A bindings file larger than this (1 MiB) is refused unread: no real one comes close."""

STALE_SECONDS = 60.0
"""A temporary whose writer cannot be identified counts as stale after this long."""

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


def read_json_object(target: Path) -> tuple[dict[str, Any] | None, list[str]]:
    """The JSON object in `target`; (None, []) when there is no file, (None, problems) if bad.

    A UTF-8 byte-order mark is accepted (Windows editors write one).
    """
    try:
        with target.open("rb") as stream:
            raw = stream.read(MAX_FILE_BYTES + 1)
    except FileNotFoundError:
        return None, []
    except OSError as error:
        return None, [f"cannot read it: {error}"]
    if len(raw) > MAX_FILE_BYTES:
        return None, [f"it is larger than {MAX_FILE_BYTES} bytes"]
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError as error:
        return None, [f"it is not UTF-8 text: {error}"]
    try:
        data = json.loads(text)
    except json.JSONDecodeError as error:
        return None, [f"not valid JSON: {error}"]
    except RecursionError:
        return None, ["not valid JSON: nested too deeply"]
    except ValueError as error:  # e.g. an integer with more digits than Python converts
        return None, [f"not valid JSON: {error}"]
    if not isinstance(data, dict):
        return None, [f"expected a JSON object, found {type(data).__name__}"]
    return data, []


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


# -- writing ---------------------------------------------------------------------------------


def _temporary_prefix(target: Path) -> str:
    return f"{target.name}."


def write_json_atomically(target: Path, data: Any) -> None:
    """Write `data` as JSON to `target` through a temporary file and os.replace.

    The temporary's name carries the writer's process id, so a later load or
    save can tell a killed writer's leftovers from another process's save in
    progress (see `remove_stale_temporaries`).

    Raises:
        OSError: when the directory or file cannot be written (the old file stays).
        TypeError, ValueError: when `data` is not what JSON can hold.
    """
    import tempfile

    target.parent.mkdir(parents=True, exist_ok=True)
    remove_stale_temporaries(target)
    handle, temp_name = tempfile.mkstemp(prefix=f"{_temporary_prefix(target)}{os.getpid()}-",
                                         suffix=".tmp", dir=target.parent)
    try:
        with os.fdopen(handle, "w", encoding="utf-8") as stream:
            json.dump(data, stream, indent=2)
            stream.write("\n")
            stream.flush()
            os.fsync(stream.fileno())
        os.replace(temp_name, target)
    except BaseException:
        _remove_quietly(temp_name)
        raise


def remove_stale_temporaries(target: Path) -> int:
    """Delete the ``target.*.tmp`` files that killed saves left; returns how many went.

    A temporary whose name holds a process id is stale once that process is
    gone (on POSIX; elsewhere by age); one without (older guikit versions) is
    stale after `STALE_SECONDS`. Anything that cannot be listed or removed is
    left alone: cleaning up is never worth failing a load or save for.
    """
    prefix = _temporary_prefix(target)
    try:
        names = os.listdir(target.parent)
    except OSError:
        return 0
    removed = 0
    for name in names:
        if not (name.startswith(prefix) and name.endswith(".tmp")):
            continue
        path = target.parent / name
        if _is_stale(name[len(prefix):-len(".tmp")], path):
            removed += _remove_quietly(str(path))
    return removed


def _is_stale(middle: str, path: Path) -> bool:
    pid_text, dash, _ = middle.partition("-")
    if dash and pid_text.isdigit() and os.name == "posix":
        return not _process_exists(int(pid_text))
    try:
        age = time.time() - path.stat().st_mtime
    except OSError:
        return False
    return age > STALE_SECONDS


def _process_exists(pid: int) -> bool:
    if pid == os.getpid():
        return False  # this process writes one save at a time: its leftovers are dead
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except (PermissionError, OverflowError, OSError):
        return True  # someone else's process, or a number we cannot ask about: leave it
    return True


def move_aside(target: Path) -> str:
    """Rename a bad file to ``target + ".bad"``; says where it went (or why it could not)."""
    bad = Path(str(target) + ".bad")
    try:
        os.replace(target, bad)
    except OSError as error:
        return f"could not be moved to {bad}: {error}"
    return f"kept as {bad}"


def _remove_quietly(name: str) -> int:
    with contextlib.suppress(OSError):
        os.unlink(name)
        return 1
    return 0

