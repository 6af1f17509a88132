"""The player's accessibility settings of the operating system, as a game's defaults.

Godot reads them, and a game should: a player who turned animations off, high
contrast on or a screen reader on for the whole desktop should not have to find
the same switches again in every game. `system_preferences()` asks:

- Linux (GNOME's settings, which other desktops' portals mirror): ``gsettings``
  for org.gnome.desktop.interface ``enable-animations`` and
  ``text-scaling-factor``, org.gnome.desktop.a11y.interface ``high-contrast`` and
  org.gnome.desktop.a11y.applications ``screen-reader-enabled``;
- Windows: SystemParametersInfo (SPI_GETCLIENTAREAANIMATION, SPI_GETHIGHCONTRAST,
  SPI_GETSCREENREADER) and the "Make text bigger" factor in the registry;
- macOS: ``defaults read com.apple.universalaccess`` (reduceMotion,
  increaseContrast).

Each answer is None when the system does not say (no gsettings, no such key, an
unknown platform): the game keeps its own default then. Nothing here raises, and
each command has a short timeout, so asking never stalls a game's start.
"""

from __future__ import annotations

import logging
import shutil
import subprocess
import sys
from dataclasses import dataclass

log = logging.getLogger("guikit.accessibility")

TIMEOUT = 2.0
"""Seconds one settings command may take."""


@dataclass(frozen=True)
class SystemPreferences:
    """What the system says (None: it does not say)."""

    reduce_motion: bool | None = None
    high_contrast: bool | None = None
    screen_reader: bool | None = None
    text_scale: float | None = None  # 1.0: the normal size


def system_preferences() -> SystemPreferences:
    """The operating system's accessibility settings (see the module docstring)."""
    try:
        if sys.platform.startswith("win"):
            return _windows()
        if sys.platform == "darwin":
            return _macos()
        return _gnome()
    except Exception as error:  # the defaults are a nicety, never a failure
        log.info("the system's accessibility settings could not be read (%s)", error)
        return SystemPreferences()


def _run(command: list[str]) -> str | None:
    try:
        done = subprocess.run(command, capture_output=True, text=True, timeout=TIMEOUT,
                              check=False)
    except (OSError, subprocess.TimeoutExpired):
        return None
    return done.stdout.strip() if done.returncode == 0 else None


def _gsetting(schema: str, key: str) -> str | None:
    return _run(["gsettings", "get", schema, key])


def _boolean(text: str | None) -> bool | None:
    if text in ("true", "1"):
        return True
    if text in ("false", "0"):
        return False
    return None


def _number(text: str | None) -> float | None:
    try:
        value = float(text) if text is not None else None
    except ValueError:
        return None
    return value if value is not None and 0.25 <= value <= 8.0 else None


def _gnome() -> SystemPreferences:
    if shutil.which("gsettings") is None:
        return SystemPreferences()
    animations = _boolean(_gsetting("org.gnome.desktop.interface", "enable-animations"))
    return SystemPreferences(
        reduce_motion=None if animations is None else not animations,
        high_contrast=_boolean(_gsetting("org.gnome.desktop.a11y.interface", "high-contrast")),
        screen_reader=_boolean(_gsetting("org.gnome.desktop.a11y.applications",
                                         "screen-reader-enabled")),
        text_scale=_number(_gsetting("org.gnome.desktop.interface", "text-scaling-factor")),
    )


def _macos() -> SystemPreferences:
    def read(key: str) -> bool | None:
        return _boolean(_run(["defaults", "read", "com.apple.universalaccess", key]))

    return SystemPreferences(reduce_motion=read("reduceMotion"),
                             high_contrast=read("increaseContrast"))


def _windows() -> SystemPreferences:  # pragma: no cover - Windows only
    if sys.platform != "win32":  # for type checkers: winreg exists on Windows alone
        return SystemPreferences()
    import ctypes
    import winreg

    user32 = ctypes.windll.user32
    flag = ctypes.c_int(0)
    animations = None
    if user32.SystemParametersInfoW(0x1042, 0, ctypes.byref(flag), 0):
        animations = bool(flag.value)

    class HighContrast(ctypes.Structure):
        _fields_ = [("size", ctypes.c_uint), ("flags", ctypes.c_uint),
                    ("scheme", ctypes.c_wchar_p)]

    contrast = HighContrast(ctypes.sizeof(HighContrast), 0, None)
    high = None
    if user32.SystemParametersInfoW(0x0042, contrast.size, ctypes.byref(contrast), 0):
        high = bool(contrast.flags & 1)
    reader = ctypes.c_int(0)
    screen_reader = None
    if user32.SystemParametersInfoW(0x0046, 0, ctypes.byref(reader), 0):
        screen_reader = bool(reader.value)
    text_scale = None
    try:
        with winreg.OpenKey(winreg.HKEY_CURRENT_USER,
                            r"Software\Microsoft\Accessibility") as key:
            text_scale = _number(str(winreg.QueryValueEx(key, "TextScaleFactor")[0] / 100))
    except OSError:
        pass
    return SystemPreferences(reduce_motion=None if animations is None else not animations,
                             high_contrast=high, screen_reader=screen_reader,
                             text_scale=text_scale)


__all__ = ["SystemPreferences", "system_preferences"]
