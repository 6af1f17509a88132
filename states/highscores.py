"""The top-10 high-score table, saved as versioned JSON beside the key bindings.

The same guarantees as the bindings and settings files, through the same
helpers (`guikit.savefile`): `save` writes atomically (a temporary file beside
the target, fsync, os.replace), and `load` never raises: a missing
file is an empty table; a corrupt, truncated or unreadable one gives an empty
table, is moved aside to ``highscores.json.bad`` and logs one warning; a file
from a newer version of the game is moved to ``highscores.json.newer`` (it is
not corrupt, just not ours to read) with one warning. Temporary files left by a
save that was killed are removed on the next load.
"""

from __future__ import annotations

import logging
import math
import os
import unicodedata
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from guikit import savefile
from guikit.input import config_dir

logger = logging.getLogger(__name__)

HIGHSCORES_FILE = "highscores.json"
FORMAT_VERSION = 1
TABLE_SIZE = 10
NAME_LENGTH = 16
"""Longest name kept, in characters."""

DEFAULT_NAME = "Player"


def clean_name(name: str) -> str:
    """`name` without control or format characters, trimmed, at most NAME_LENGTH long.

    A name that is empty once cleaned becomes DEFAULT_NAME.
    """
    kept = "".join(ch for ch in str(name) if unicodedata.category(ch)[0] != "C")
    kept = " ".join(kept.split())[:NAME_LENGTH].strip()
    return kept or DEFAULT_NAME


@dataclass(frozen=True)
class Score:
    """One row of the table."""

    name: str
    score: int
    seconds: float = 0.0
    orbs: int = 0

    def to_dict(self) -> dict[str, Any]:
        return {"name": self.name, "score": self.score, "seconds": round(self.seconds, 2),
                "orbs": self.orbs}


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
        if not math.isfinite(seconds) or seconds < 0:
            raise ValueError(f"seconds must be finite and not negative, got {seconds!r}")
        if not self.qualifies(score):
            return None
        row = next((i for i, e in enumerate(self.entries) if score > e.score), len(self.entries))
        self.entries.insert(row, Score(clean_name(name), score, float(seconds), orbs))
        del self.entries[TABLE_SIZE:]
        return row

    def to_dict(self) -> dict[str, Any]:
        return {"version": FORMAT_VERSION, "scores": [e.to_dict() for e in self.entries]}

    def save(self, path: str | os.PathLike[str]) -> None:
        """Write the table atomically (missing folders are made; guikit.savefile).

        Raises:
            OSError: when it cannot be written (the old file stays whole).
        """
        savefile.write_json_atomically(Path(path), self.to_dict())

    @classmethod
    def load(cls, path: str | os.PathLike[str]) -> HighScoreTable:
        """Read a saved table; never raises (see the module documentation)."""
        target = Path(path)
        savefile.remove_stale_temporaries(target)
        data, problems = savefile.read_json_object(target)
        if data is None:
            if not problems or "Not a directory" in problems[0]:
                # Nothing saved yet (a file where the folder should be: saving says so).
                return cls()
            unreadable = problems[0].startswith("cannot read it")
            return _unusable(target, problems[0], suffix=None if unreadable else ".bad")
        version = data.get("version")
        if isinstance(version, int) and not isinstance(version, bool) and \
                version > FORMAT_VERSION:
            return _unusable(target, f"written by a newer version of the game (format "
                             f"{version}, this one reads {FORMAT_VERSION})", suffix=".newer")
        if version != FORMAT_VERSION:
            return _unusable(target, f"unknown format version {version!r}")
        try:
            entries = _parse_entries(data.get("scores"))
        except ValueError as error:
            return _unusable(target, str(error))
        return cls(entries)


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


def _parse_entries(rows: Any) -> list[Score]:
    if not isinstance(rows, list):
        raise ValueError(f"'scores' must be a list, found {type(rows).__name__}")
    entries = []
    for index, row in enumerate(rows[:TABLE_SIZE * 4]):
        if not isinstance(row, dict):
            raise ValueError(f"scores[{index}] is not an object")
        name, score = row.get("name"), row.get("score")
        seconds, orbs = row.get("seconds", 0.0), row.get("orbs", 0)
        if not isinstance(name, str):
            raise ValueError(f"scores[{index}].name is not text")
        if isinstance(score, bool) or not isinstance(score, int) or score < 0:
            raise ValueError(f"scores[{index}].score {score!r} is not a non-negative integer")
        if isinstance(orbs, bool) or not isinstance(orbs, int) or orbs < 0:
            raise ValueError(f"scores[{index}].orbs {orbs!r} is not a non-negative integer")
        if isinstance(seconds, bool) or not isinstance(seconds, int | float) or \
                not math.isfinite(seconds) or seconds < 0:
            raise ValueError(f"scores[{index}].seconds {seconds!r} is not a time")
        entries.append(Score(name, score, float(seconds), orbs))
    return entries


def _unusable(target: Path, problem: str, suffix: str | None = ".bad") -> HighScoreTable:
    """An empty table for a file that cannot be used; the file moved aside to `suffix`."""
    table = HighScoreTable()
    table.problems = (problem,)
    kept = "left where it is"
    if suffix is not None:
        aside = Path(str(target) + suffix)
        try:
            os.replace(target, aside)
            kept = f"kept as {aside}"
        except OSError as error:
            kept = f"could not be moved to {aside}: {error}"
    logger.warning("high-score file %s is unusable (%s); starting an empty table; the file %s",
                   target, problem, kept)
    return table


__all__ = ["DEFAULT_NAME", "FORMAT_VERSION", "HIGHSCORES_FILE", "NAME_LENGTH", "TABLE_SIZE",
           "HighScoreTable", "Score", "clean_name", "context_path", "highscores_path",
           "save_for", "table_for"]
