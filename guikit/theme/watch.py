"""Live reload: re-read a theme file when it changes on disk, keep the last good one."""

from __future__ import annotations

import logging
import os
import time
from collections.abc import Callable
from pathlib import Path

from guikit.theme.errors import ThemeError
from guikit.theme.theme import Theme

log = logging.getLogger(__name__)

_Signature = tuple[int, int, int] | None


class ThemeWatcher:
    """Polls a theme file and loads it again when its modification time or size change.

    Call `poll()` once a frame (it looks at the disk at most every `interval`
    seconds). A file that fails to load leaves `theme` as it was and logs the
    error once per broken version of the file; the next good save applies.

    Args:
        path: the theme file.
        on_change: called with each newly loaded theme (e.g. to set `renderer.theme`).
        interval: seconds between looks at the file (0: every `poll()`).

    Attributes:
        theme: the last theme that loaded, or None before any did.
        error: the error of the current broken version of the file, or None.
    """

    def __init__(self, path: str | os.PathLike[str],
                 on_change: Callable[[Theme], object] | None = None, *,
                 interval: float = 0.25) -> None:
        self.path = Path(path)
        self.on_change = on_change
        self.interval = interval
        self.theme: Theme | None = None
        self.error: Exception | None = None
        self._signature: _Signature = None
        self._next_look = 0.0
        self._looked = False

    def poll(self) -> Theme | None:
        """Load the file if it changed since the last look; the new theme, or None."""
        now = time.monotonic()
        if self._looked and now < self._next_look:
            return None
        self._next_look = now + self.interval
        signature = self._stat()
        if self._looked and signature == self._signature:
            return None
        self._looked = True
        self._signature = signature
        return self._load()

    def _stat(self) -> _Signature:
        try:
            stat = self.path.stat()
        except OSError:
            return None
        # An editor that saves by renaming a new file over the old one changes the inode.
        return (stat.st_mtime_ns, stat.st_size, stat.st_ino)

    def _load(self) -> Theme | None:
        try:
            theme = Theme.load(self.path)
        except (ThemeError, OSError) as error:
            self.error = error
            kept = "the last good theme" if self.theme is not None else "the current theme"
            log.warning("theme %s not applied, keeping %s: %s", self.path, kept, error)
            return None
        self.error = None
        self.theme = theme
        if self.on_change is not None:
            self.on_change(theme)
        return theme
