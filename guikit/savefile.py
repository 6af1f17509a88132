"""Saving JSON files safely: atomic writes, forgiving reads, bad copies kept.

Every file a game saves (key bindings, settings, high scores) must survive
anything a disk, a text editor or a killed process can leave behind: bytes that
are not UTF-8, a byte-order mark, JSON nested deeper than Python's parser can
follow, a file far too large to be ours, and the temporaries of saves that were
killed before they could rename them. The readers here report problems as
strings for the caller's one warning and raise nothing but what
`write_json_atomically` documents.

Two game instances may save the same file at once. A file that several
processes update (high scores, settings) is re-read and merged under `locked`
(a lock file beside it) rather than written from what this process loaded, so
one instance's save never drops what the other saved since. A bad file is kept
aside under a new name each time (``.bad``, ``.bad.1``, ...), never over an
earlier copy. A rewritten file keeps its permission bits; a new one gets the
umask's, as any file the program opens for writing.
"""

from __future__ import annotations

import contextlib
import json
import os
import secrets
import stat
import sys
import time
from collections.abc import Iterator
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
    data, problems, _raw = read_json_file(target)
    return data, problems


def read_json_file(target: Path) -> tuple[dict[str, Any] | None, list[str], bytes | None]:
    """`read_json_object`, and the file's bytes (None when it could not be read whole)."""
    try:
        with target.open("rb") as stream:
            raw = stream.read(MAX_FILE_BYTES + 1)
    except FileNotFoundError:
        return None, [], None
    except OSError as error:
        return None, [f"cannot read it: {error}"], None
    if len(raw) > MAX_FILE_BYTES:
        return None, [f"it is larger than {MAX_FILE_BYTES} bytes"], None
    data, problems = parse_json_object(raw)
    return data, problems, raw


def parse_json_object(raw: bytes) -> tuple[dict[str, Any] | None, list[str]]:
    """The JSON object `raw` holds, or (None, problems)."""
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
    progress (see `remove_stale_temporaries`). The file keeps the mode of the
    one it replaces, and a new one gets the umask's (see `replacing`).

    Raises:
        OSError: when the directory or file cannot be written (the old file stays).
        TypeError, ValueError: when `data` is not what JSON can hold.
    """
    text = json.dumps(data, indent=2) + "\n"
    with replacing(target) as temp_name, open(temp_name, "w", encoding="utf-8",
                                              newline="\n") as stream:
        stream.write(text)


@contextlib.contextmanager
def replacing(target: Path, *, durable: bool = True, make_folders: bool = True
              ) -> Iterator[str]:
    """A temporary file beside `target` to write by name; on success it replaces `target`.

    The temporary (``target.<pid>-<random>.tmp``, created empty) already has the
    mode the result keeps: the replaced file's permission bits, or for a new file
    0666 less the process's umask, as `open` would give it (tempfile.mkstemp's
    0600 made every rewritten save private). On POSIX only; elsewhere the
    platform's defaults apply. With `durable`, the data is fsynced before the
    rename, so a power cut leaves the old file or the new one. With `make_folders`,
    missing folders are made; without, a missing folder is an OSError.

    Raises:
        OSError: when the folder or the file cannot be written; the old file stays
            whole and the temporary is removed.
    """
    target = Path(target)
    if make_folders:
        target.parent.mkdir(parents=True, exist_ok=True)
    remove_stale_temporaries(target)
    temp_name = _new_temporary(target)
    try:
        yield temp_name
        if durable:
            handle = os.open(temp_name, os.O_RDWR | getattr(os, "O_BINARY", 0))
            try:
                os.fsync(handle)
            finally:
                os.close(handle)
        os.replace(temp_name, target)
    except BaseException:
        _remove_quietly(temp_name)
        raise


def _new_temporary(target: Path) -> str:
    """Create an empty temporary beside `target` with the mode the saved file should keep."""
    flags = os.O_WRONLY | os.O_CREAT | os.O_EXCL | getattr(os, "O_BINARY", 0)
    for _ in range(100):
        name = str(target.parent / f"{_temporary_prefix(target)}{os.getpid()}-"
                                   f"{secrets.token_hex(4)}.tmp")
        try:
            handle = os.open(name, flags, 0o666)  # the kernel applies the umask
        except FileExistsError:
            continue
        try:
            _copy_mode(handle, target)
        except BaseException:
            os.close(handle)
            _remove_quietly(name)
            raise
        os.close(handle)
        return name
    raise FileExistsError(f"no free temporary name beside {target}")


def _copy_mode(handle: int, target: Path) -> None:
    if os.name != "posix":
        return
    try:
        mode = stat.S_IMODE(os.stat(target).st_mode)
    except OSError:
        return  # a new file: the umask's mode, given at creation
    os.fchmod(handle, mode)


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


MAX_ASIDE = 1000
"""How many bad copies of one file are kept (``.bad``, ``.bad.1`` ... ``.bad.999``)."""


def aside_name(target: Path, suffix: str, number: int) -> Path:
    """The name of the `number`-th copy kept aside: ``target + suffix``, then ``.1``, ``.2``..."""
    return Path(f"{target}{suffix}" if number == 0 else f"{target}{suffix}.{number}")


def move_aside(target: Path, suffix: str = ".bad") -> str:
    """Rename a bad file to the first free ``target.bad``, ``.bad.1``, ...; says where it went.

    An earlier bad copy is never overwritten: each one may be the only record of
    what was lost. Returns "kept as <path>", or why it could not be moved.
    """
    for number in range(MAX_ASIDE):
        aside = aside_name(target, suffix, number)
        try:
            _rename_without_overwrite(target, aside)
        except FileExistsError:
            continue
        except OSError as error:
            return f"could not be moved to {aside}: {error}"
        return f"kept as {aside}"
    return f"could not be moved aside: {MAX_ASIDE} copies of {target.name}{suffix} exist already"


def copy_aside(target: Path, content: bytes, suffix: str = ".bad") -> str:
    """Keep `content` (a bad file's bytes) in the first free ``target.bad``, ``.bad.1``, ...

    For a file that is partly good and stays where it is: the copy records what the
    next save drops. A copy with the same bytes already there is not made twice (a
    load and the save after it both meet the same bad file). Returns what happened:
    "kept as <path>", "already kept as <path>", or why it could not be copied.
    """
    for number in range(MAX_ASIDE):
        aside = aside_name(target, suffix, number)
        try:
            stream = aside.open("xb")
        except FileExistsError:
            if _same_bytes(aside, content):
                return f"already kept as {aside}"
            continue
        except OSError as error:
            return f"could not be copied to {aside}: {error}"
        try:
            with stream:
                stream.write(content)
        except OSError as error:  # a full disk: no half copy left to look like a whole one
            _remove_quietly(str(aside))
            return f"could not be copied to {aside}: {error}"
        return f"kept as {aside}"
    return f"could not be copied aside: {MAX_ASIDE} copies of {target.name}{suffix} exist"


def _same_bytes(path: Path, content: bytes) -> bool:
    try:
        if path.stat().st_size != len(content):
            return False
        with path.open("rb") as stream:
            return stream.read(len(content) + 1) == content
    except OSError:
        return False


def _rename_without_overwrite(source: Path, destination: Path) -> None:
    """os.rename that raises FileExistsError instead of replacing `destination`."""
    if os.name == "nt":
        os.rename(source, destination)  # Windows' rename never replaces a file
        return
    try:
        os.link(source, destination, follow_symlinks=False)
    except FileExistsError:
        raise
    except OSError:
        # No hard links here (FAT, some network shares) or `source` is a folder: a
        # check then a rename, which only a writer racing on the same name can beat.
        if os.path.lexists(destination):
            raise FileExistsError(destination) from None
        os.rename(source, destination)
        return
    os.unlink(source)


LOCK_TIMEOUT = 5.0
"""Seconds a save waits for another process's save of the same file before giving up."""


def lock_path(target: Path) -> Path:
    """The lock file beside `target` (``target + ".lock"``); it is left there on purpose."""
    return Path(f"{target}.lock")


@contextlib.contextmanager
def locked(target: Path, timeout: float | None = None) -> Iterator[None]:
    """Hold the exclusive lock of `target` between processes (for a read-merge-write).

    The lock is ``target.lock``: `fcntl.flock` on POSIX, `msvcrt.locking` of its
    first byte on Windows. Both are let go by the OS when their process dies, so a
    killed save never blocks the next one. The lock file stays (removing it would
    let two processes hold locks on two different files of the same name). Not
    re-entrant: a process must not take it twice at once.

    Args:
        target: the file the lock is for.
        timeout: seconds to wait for another process's lock; None: `LOCK_TIMEOUT`.

    Raises:
        OSError: when the lock file cannot be made or opened (a read-only folder),
            or TimeoutError (an OSError) after `timeout` seconds of waiting.
    """
    path = lock_path(target)
    path.parent.mkdir(parents=True, exist_ok=True)
    try:
        handle = os.open(path, os.O_RDWR | os.O_CREAT | getattr(os, "O_BINARY", 0), 0o666)
    except PermissionError:
        handle = os.open(path, os.O_RDONLY | getattr(os, "O_BINARY", 0))  # someone else's file
    try:
        _acquire(handle, path, LOCK_TIMEOUT if timeout is None else timeout)
        try:
            yield
        finally:
            _release(handle)
    finally:
        os.close(handle)


@contextlib.contextmanager
def locked_if_possible(target: Path, timeout: float | None = None) -> Iterator[bool]:
    """`locked`, or no lock when none can be had; yields whether it is held.

    For loads: a load never raises, and on a read-only disk, where no lock file can
    be made, nothing can be saved either, so there is no writer to wait for.
    """
    with contextlib.ExitStack() as stack:
        held = False
        if target.parent.is_dir():
            with contextlib.suppress(OSError):
                stack.enter_context(locked(target, timeout))
                held = True
        yield held


def _acquire(handle: int, path: Path, timeout: float) -> None:
    deadline = time.monotonic() + timeout
    pause = 0.001
    while not _try_lock(handle):
        if time.monotonic() >= deadline:
            raise TimeoutError(f"{path} is held by another process for more than {timeout:g} s")
        time.sleep(pause)
        pause = min(0.005, pause * 2)


def _try_lock(handle: int) -> bool:
    if sys.platform == "win32":
        import msvcrt

        os.lseek(handle, 0, os.SEEK_SET)
        try:
            msvcrt.locking(handle, msvcrt.LK_NBLCK, 1)
        except OSError:
            return False
        return True
    import fcntl

    try:
        fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        return False
    return True


def _release(handle: int) -> None:
    if sys.platform == "win32":
        import msvcrt

        os.lseek(handle, 0, os.SEEK_SET)
        msvcrt.locking(handle, msvcrt.LK_UNLCK, 1)
        return
    import fcntl

    fcntl.flock(handle, fcntl.LOCK_UN)


def _remove_quietly(name: str) -> int:
    with contextlib.suppress(OSError):
        os.unlink(name)
        return 1
    return 0



__all__ = ["LOCK_TIMEOUT", "MAX_ASIDE", "MAX_FILE_BYTES", "STALE_SECONDS", "aside_name",
           "copy_aside", "lock_path", "locked", "locked_if_possible", "move_aside",
           "parse_json_object", "read_json_file", "read_json_object",
           "remove_stale_temporaries", "replacing", "write_json_atomically"]
