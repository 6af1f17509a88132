"""Saving JSON files safely: atomic writes, forgiving reads, bad copies kept.

Every file a game saves (key bindings, settings, high scores) must survive
anything a disk, a text editor or a killed process can leave behind: bytes that
are not UTF-8, a byte-order mark, JSON nested deeper than Python's parser can
follow, a file far too large to be ours, and the temporaries of saves that were
killed before they could rename them. The readers here report problems as
strings for the caller's one warning and raise nothing but what
`write_json_atomically` documents.
"""

from __future__ import annotations

import contextlib
import json
import os
import time
from pathlib import Path
from typing import Any

MAX_FILE_BYTES = 1 << 20
"""A file larger than this (1 MiB) is refused unread: no settings file comes close."""

STALE_SECONDS = 60.0
"""A temporary whose writer cannot be identified counts as stale after this long."""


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



__all__ = ["MAX_FILE_BYTES", "STALE_SECONDS", "move_aside", "read_json_object",
           "remove_stale_temporaries", "write_json_atomically"]
