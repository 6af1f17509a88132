"""The top-10 high-score table, saved as versioned JSON beside the key bindings.

The same guarantees as the bindings and settings files, through the same
helpers (`guikit.savefile`): `save` writes atomically (a temporary file beside
the target, fsync, os.replace), and `load` never raises: a missing
file is an empty table; a corrupt, truncated or unreadable one gives an empty
table, is moved aside to ``highscores.json.bad`` and logs one warning; a file
from a newer version of the game is moved to ``highscores.json.newer`` (it is
not corrupt, just not ours to read) with one warning. Temporary files left by a
save that was killed are removed on the next load.

Rows that are bad one by one (a score of -5, a name that is a number) are
dropped alone: the table keeps the good rows, and a copy of the file as it was
goes to ``highscores.json.bad``. Bad copies are numbered (``.bad.1``, ``.bad.2``
...) and never overwrite an earlier one.

Two game instances may run at once. `save` does not write the table this
instance loaded: under the file's lock (`guikit.savefile.locked`) it reads the
table on disk now, adds the scores this instance added since its last save, and
writes that, so neither instance's new scores are lost; the table in memory
becomes the merged one.
"""

from __future__ import annotations

import logging
import math
import numbers
import os
import unicodedata
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

from guikit import savefile
from guikit.errors import shown
from guikit.input import config_dir

logger = logging.getLogger(__name__)

HIGHSCORES_FILE = "highscores.json"
FORMAT_VERSION = 1
TABLE_SIZE = 10
NAME_LENGTH = 16
"""Longest name kept, in characters."""
NOTES_LENGTH = 2000
"""Longest notes kept with a score, in characters (line breaks count)."""

DEFAULT_NAME = "Player"


def clean_name(name: str) -> str:
    """`name` without control or format characters, trimmed, at most NAME_LENGTH long.

    A name that is empty once cleaned becomes DEFAULT_NAME.
    """
    kept = "".join(ch for ch in str(name) if unicodedata.category(ch)[0] != "C")
    kept = " ".join(kept.split())[:NAME_LENGTH].strip()
    return kept or DEFAULT_NAME


def clean_notes(notes: str) -> str:
    """`notes` as the table keeps them: line breaks as "\n", no other control or format
    characters but tabs, trailing space trimmed, at most NOTES_LENGTH long."""
    text = str(notes).replace("\r\n", "\n").replace("\r", "\n")
    kept = "".join(ch for ch in text
                   if ch in "\n\t" or unicodedata.category(ch)[0] != "C")
    return kept[:NOTES_LENGTH].rstrip()


@dataclass(frozen=True)
class Score:
    """One row of the table.

    `notes` (the player's, from the Results screen) are not part of what makes two rows
    the same round: a save merging another instance's file matches rows without them.
    """

    name: str
    score: int
    seconds: float = 0.0
    orbs: int = 0
    notes: str = field(default="", compare=False)

    def to_dict(self) -> dict[str, Any]:
        row: dict[str, Any] = {"name": self.name, "score": self.score,
                               "seconds": round(self.seconds, 2), "orbs": self.orbs}
        if self.notes:
            row["notes"] = self.notes
        return row


def highscores_path(directory: str | os.PathLike[str] | None = None) -> Path:
    """Where the demo keeps its high scores (beside keys.json)."""
    from .actions import APP_NAME

    return config_dir(APP_NAME, directory) / HIGHSCORES_FILE


class HighScoreTable:
    """The best `TABLE_SIZE` scores, highest first (ties: the earlier one stays ahead).

    Attributes:
        entries: the rows, best first.
        problems: what was wrong with the file this table was loaded from.
    """

    def __init__(self, entries: list[Score] | None = None) -> None:
        self.entries: list[Score] = []
        self.problems: tuple[str, ...] = ()
        # Rows added since the table was loaded or saved: what `save` merges into the
        # file as it is then (a table made from `entries` has not been saved either).
        self._unsaved: list[Score] = []
        for entry in entries or ():
            self.add(entry.name, entry.score, entry.seconds, entry.orbs)

    def qualifies(self, score: int) -> bool:
        """True when `score` would enter the table (a zero never does)."""
        if score <= 0:
            return False
        return len(self.entries) < TABLE_SIZE or score > self.entries[-1].score

    def add(self, name: str, score: int, seconds: float = 0.0, orbs: int = 0) -> int | None:
        """Insert a score (the name cleaned); its row index, or None when it did not enter.

        Raises:
            TypeError: when `score` or `orbs` is not an int.
            ValueError: for a negative score or a non-finite time.
        """
        if isinstance(score, bool) or not isinstance(score, int):
            raise TypeError(f"score must be an int, got {score!r}")
        if isinstance(orbs, bool) or not isinstance(orbs, int) or orbs < 0:
            raise TypeError(f"orbs must be a non-negative int, got {orbs!r}")
        if score < 0:
            raise ValueError(f"score must not be negative, got {score}")
        if not _is_time(seconds):
            raise ValueError(f"seconds must be finite and not negative, got {seconds!r}")
        entry = Score(clean_name(name), score, float(seconds), orbs)
        row = self._insert(entry)
        if row is not None:
            self._unsaved.append(entry)
        return row

    def set_notes(self, entry: Score, notes: str) -> Score:
        """Give the row `entry` (this table's object) these notes; returns the row as it is
        now (a new object, in the table in `entry`'s place). Saved by the next `save`.

        Raises:
            ValueError: when `entry` is not a row of this table.
        """
        new = replace(entry, notes=clean_notes(notes))
        found = False
        for rows in (self.entries, self._unsaved):
            for index, row in enumerate(rows):
                if row is entry:
                    rows[index] = new
                    found = True
        if not found:
            raise ValueError(f"{entry!r} is not a row of this table")
        return new

    def _insert(self, entry: Score) -> int | None:
        if not self.qualifies(entry.score):
            return None
        row = next((i for i, e in enumerate(self.entries) if entry.score > e.score),
                   len(self.entries))
        self.entries.insert(row, entry)
        del self.entries[TABLE_SIZE:]
        return row

    def to_dict(self) -> dict[str, Any]:
        return {"version": FORMAT_VERSION, "scores": [e.to_dict() for e in self.entries]}

    def save(self, path: str | os.PathLike[str]) -> None:
        """Merge this table's new rows into the file as it is now, atomically, under its lock.

        What another instance saved since this table was loaded stays: the file is
        re-read under `guikit.savefile.locked`, the rows added here since the last
        save go in, and the result (the best `TABLE_SIZE`) is written and becomes
        `entries`. Missing folders are made. A bad file met here is kept aside as in
        `load` (a file that cannot be read at all is not overwritten: OSError).

        Raises:
            OSError: when it cannot be written (the old file stays whole).
        """
        target = Path(path)
        with savefile.locked(target):
            on_disk = _read(target)
            if on_disk.unreadable:
                raise OSError(f"cannot read {target} to merge the new scores into it "
                              f"({on_disk.problem})")
            if on_disk.problem is not None:
                _keep_aside(target, on_disk, "the scores saved now replace it")
            merged = HighScoreTable()
            for entry in [*self._same_objects(on_disk.entries), *self._unsaved]:
                merged._insert(entry)
            savefile.write_json_atomically(target, merged.to_dict())
        self.entries = merged.entries
        self._unsaved = []

    def _same_objects(self, entries: tuple[Score, ...]) -> list[Score]:
        """`entries`, each row this table holds already as the object it holds.

        Callers tell rows apart with `is` (the Results screen's new row, highlighted
        on the High Scores screen), so a save keeps the objects of unchanged rows.
        """
        unsaved = {id(entry) for entry in self._unsaved}  # those go in once, after the file's
        mine: dict[Score, list[Score]] = {}
        for entry in reversed(self.entries):
            if id(entry) not in unsaved:
                mine.setdefault(entry, []).append(entry)
        return [mine[entry].pop() if mine.get(entry) else entry for entry in entries]

    @classmethod
    def load(cls, path: str | os.PathLike[str]) -> HighScoreTable:
        """Read a saved table; never raises (see the module documentation)."""
        target = Path(path)
        with savefile.locked_if_possible(target):
            savefile.remove_stale_temporaries(target)
            on_disk = _read(target)
            table = cls()
            for entry in on_disk.entries:
                table._insert(entry)
            if on_disk.problem is not None:
                table.problems = (on_disk.problem,)
                _keep_aside(target, on_disk, "starting an empty table" if not on_disk.entries
                            else f"keeping its {len(on_disk.entries)} good rows")
        return table


@dataclass(frozen=True)
class _OnDisk:
    """What a high-score file holds: its good rows, and what is wrong with it.

    `aside` is where the file goes when something is: ".bad" (moved, or copied when
    good rows are kept from it), ".newer", or None (left where it is: unreadable).
    """

    entries: tuple[Score, ...] = ()
    problem: str | None = None
    aside: str | None = None
    raw: bytes | None = None
    unreadable: bool = False


def _read(target: Path) -> _OnDisk:
    data, problems, raw = savefile.read_json_file(target)
    if data is None:
        if not problems or "Not a directory" in problems[0]:
            # Nothing saved yet (a file where the folder should be: saving says so).
            return _OnDisk()
        unreadable = problems[0].startswith("cannot read it")
        return _OnDisk(problem=problems[0], aside=None if unreadable else ".bad",
                       unreadable=unreadable)
    version = data.get("version")
    if isinstance(version, int) and not isinstance(version, bool) and \
            version > FORMAT_VERSION:
        return _OnDisk(problem=f"written by a newer version of the game (format {version}, "
                               f"this one reads {FORMAT_VERSION})", aside=".newer")
    if version != FORMAT_VERSION:
        return _OnDisk(problem=f"unknown format version {version!r}", aside=".bad")
    rows = data.get("scores")
    if not isinstance(rows, list):
        return _OnDisk(problem=f"'scores' must be a list, found {type(rows).__name__}",
                       aside=".bad")
    entries, bad = _parse_entries(rows)
    if not bad:
        return _OnDisk(tuple(entries))
    return _OnDisk(tuple(entries), "; ".join(bad), ".bad", raw)


def _keep_aside(target: Path, on_disk: _OnDisk, outcome: str) -> None:
    """Move (or, when good rows were kept from it, copy) a bad file aside; one warning."""
    if on_disk.aside is None:
        kept = "left where it is"
    elif on_disk.entries and on_disk.raw is not None:
        kept = savefile.copy_aside(target, on_disk.raw, on_disk.aside)
        if kept.startswith("already"):
            return  # the load said so: the save after it meets the same file
    else:
        kept = savefile.move_aside(target, on_disk.aside)
    if on_disk.entries:
        logger.warning("high-score file %s has bad rows (%s); %s; the file as it was is %s",
                       target, on_disk.problem, outcome, kept)
    else:
        logger.warning("high-score file %s is unusable (%s); %s; the file %s", target,
                       on_disk.problem, outcome, kept)


def context_path(context: Any) -> Path:
    """The table's file for the demo's context: beside its bindings file."""
    bindings = getattr(context, "bindings_path", None)
    if bindings is not None:
        return Path(bindings).with_name(HIGHSCORES_FILE)
    return highscores_path()


def table_for(context: Any) -> HighScoreTable:
    """The context's table, loaded from its file on first use (``context.highscores``)."""
    table = getattr(context, "highscores", None)
    if table is None:
        table = HighScoreTable.load(context_path(context))
        context.highscores = table
    return table


def save_for(context: Any) -> bool:
    """Save the context's table; False (with one warning) when it cannot be written."""
    path = context_path(context)
    try:
        table_for(context).save(path)
    except OSError as error:
        logger.warning("cannot save the high scores to %s (%s); they last until the game "
                       "closes", path, error)
        return False
    return True


def _parse_entries(rows: list[Any]) -> tuple[list[Score], list[str]]:
    """The good rows, and what is wrong with each bad one (a bad row is dropped alone)."""
    entries, problems = [], []
    for index, row in enumerate(rows[:TABLE_SIZE * 4]):
        try:
            entries.append(_parse_row(row))
        except ValueError as error:
            problems.append(f"scores[{index}]{error}")
    return entries, problems


def _parse_row(row: Any) -> Score:
    if not isinstance(row, dict):
        raise ValueError(" is not an object")
    name = row.get("name")
    if not isinstance(name, str):
        raise ValueError(".name is not text")
    score = _whole(row.get("score"), "score")
    orbs = _whole(row.get("orbs", 0), "orbs")
    seconds = row.get("seconds", 0.0)
    if isinstance(seconds, bool) or not _is_time(seconds):
        raise ValueError(f".seconds {shown(seconds)} is not a time")
    notes = row.get("notes", "")
    if not isinstance(notes, str):
        raise ValueError(".notes is not text")
    return Score(name, score, float(seconds), orbs, clean_notes(notes))


def _whole(value: Any, field: str) -> int:
    """A non-negative integer field; a whole float such as 1200.0 is that integer."""
    if isinstance(value, float) and value.is_integer() and value >= 0:
        return int(value)
    if isinstance(value, bool) or not isinstance(value, int) or value < 0:
        raise ValueError(f".{field} {shown(value)} is not a non-negative integer")
    return value


def _is_time(value: Any) -> bool:
    """A finite, non-negative number of seconds (an int too long for a float is not one)."""
    if not isinstance(value, numbers.Real):
        return False
    try:
        number = float(value)
    except OverflowError:
        return False
    return math.isfinite(number) and number >= 0


__all__ = ["DEFAULT_NAME", "FORMAT_VERSION", "HIGHSCORES_FILE", "NAME_LENGTH", "NOTES_LENGTH",
           "TABLE_SIZE", "HighScoreTable", "Score", "clean_name", "clean_notes", "context_path",
           "highscores_path", "save_for", "table_for"]
