"""Screen readers and other assistive technology, through AccessKit (the `a11y` extra).

guikit describes every widget to the platform's accessibility API: AT-SPI on
Linux (which Orca reads), UI Automation on Windows, NSAccessibility on macOS,
through AccessKit's adapters (PyPI `accesskit`, ``pip install "guikit[a11y]"``).

- `guikit.Application` turns it on by default when `accesskit` can be imported
  (``Application(accessibility=False)`` turns it off, ``True`` insists and logs
  why when it cannot); every state's widgets are exposed with no other code.
- An overlay in a host's window: ``overlay.enable_accessibility(title="My game")``.
- Anything else: `enable(trees, title=...)`, then call `process_requests()` at the
  start of each frame's event pass and `update(renderer)` before each draw.

Without `accesskit` (or, on Linux, without a D-Bus session), `enable` logs one
line and returns None, and everything else goes on as before. When no screen
reader listens, nothing is built or sent.

Per widget: `accessible_name`, `accessible_description` and `accessible_role`
override what the widget says itself (see `guikit.accessibility.describe` for
the rules), and `register(cls, describer)` describes a widget class of your own.
docs/accessibility.md has the whole story.

This package imports no AccessKit, SDL, pygame or OpenGL until `enable` runs.
"""

from __future__ import annotations

import logging
import os
import sys
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, Any

from guikit.accessibility.describe import describe, register
from guikit.accessibility.info import ACTIONS, ROLES, Info, Part, role_name

if TYPE_CHECKING:
    from guikit.accessibility.bridge import Accessibility, TreesSource

log = logging.getLogger("guikit.accessibility")

_ACCESSKIT: Any = None
_IMPORT_FAILED: str | None = None


def load_accesskit() -> Any:
    """The `accesskit` module, or None when it cannot be imported (the reason is kept
    for `unavailable_reason`)."""
    global _ACCESSKIT, _IMPORT_FAILED
    if _ACCESSKIT is None and _IMPORT_FAILED is None:
        try:
            import accesskit
        except ImportError as error:
            _IMPORT_FAILED = f"the accesskit package is not installed ({error}); " \
                             'pip install "guikit[a11y]"'
        else:
            _ACCESSKIT = accesskit
    return _ACCESSKIT


def is_available() -> bool:
    """Whether `accesskit` can be imported."""
    return load_accesskit() is not None


def unavailable_reason() -> str | None:
    """Why `enable` would return None now, or None when it would work."""
    if load_accesskit() is None:
        return _IMPORT_FAILED
    if sys.platform.startswith("linux") and not _session_bus_reachable():
        return "there is no D-Bus session bus (DBUS_SESSION_BUS_ADDRESS is unset and " \
               "$XDG_RUNTIME_DIR/bus does not exist), so no screen reader can reach the app"
    return None


def _session_bus_reachable() -> bool:
    if os.environ.get("DBUS_SESSION_BUS_ADDRESS"):
        return True
    runtime = os.environ.get("XDG_RUNTIME_DIR")
    return runtime is not None and runtime != "" and (Path(runtime) / "bus").exists()


def enable(trees: TreesSource, *, title: str | Callable[[], str],
           focused: Callable[[], bool] | None = None,
           size: Callable[[], tuple[int, int] | None] | None = None,
           pixel_scale: Callable[[], tuple[float, float]] | None = None,
           window_handle: Any = None,
           queue_limit: int | None = None) -> Accessibility | None:
    """Expose the widget trees of one window to assistive technology.

    Args:
        trees: `trees() -> [tree, ...]`: the Roots (or top containers) the window shows
            now, bottom first. Called once a frame.
        title: the window's accessible name, or a function returning it.
        focused: whether the window has the keyboard focus (None: always).
        size: the window's drawable size in pixels (None: unknown).
        pixel_scale: drawing pixels per screen unit, (x, y) (None: 1; a high-DPI
            window's bounds are scaled down to screen units with it).
        window_handle: the native window, needed on Windows (HWND) and macOS (NSWindow).
        queue_limit: the most action requests waiting for a frame (None: 256).

    Returns:
        The `Accessibility`, or None (after one log line) when `accesskit` is not
        installed, there is no D-Bus session, or the platform has no adapter.
    """
    from guikit.accessibility.adapter import QUEUE_LIMIT, PlatformAdapter
    from guikit.accessibility.bridge import Accessibility
    from guikit.accessibility.nodes import NodeBuilder

    reason = unavailable_reason()
    if reason is not None:
        log.info("accessibility is off: %s", reason)
        return None
    accesskit = load_accesskit()
    try:
        adapter = PlatformAdapter(accesskit, window_handle,
                                  limit=QUEUE_LIMIT if queue_limit is None else queue_limit)
    except (KeyboardInterrupt, SystemExit):
        raise
    except BaseException as error:  # a Rust panic is a BaseException: the game goes on
        log.info("accessibility is off: AccessKit's adapter could not start (%s)", error)
        return None
    name = title if callable(title) else (lambda: str(title))
    return Accessibility(adapter, NodeBuilder(accesskit), trees, title=name,
                         focused=focused or (lambda: True), size=size,
                         pixel_scale=pixel_scale)


__all__ = ["ACTIONS", "ROLES", "Info", "Part", "describe", "enable", "is_available",
           "load_accesskit", "register", "role_name", "unavailable_reason"]
