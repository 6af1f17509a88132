"""The platform adapter (AccessKit's), called only when it cannot deadlock.

AccessKit's Linux adapter runs a thread of its own that talks to AT-SPI. The
rules this module keeps (measured with accesskit 0.7.0 / accesskit_unix 0.17):

- **Every Adapter method holds the GIL while it waits for the adapter's lock, and
  AccessKit's thread holds that lock while it calls the activation handler, which
  needs the GIL.** A method called at the moment a screen reader switches
  accessibility on would hang the game for good. So the activation handler is
  `dict.clear` of a marker dict: a C call that takes the GIL, returns None and
  runs no Python code, so no other thread can run between its start and its end.
  Returning None leaves the adapter "pending"; the main thread sees the marker gone
  (which it can only see once the handler returned) and sends the whole tree with
  `update_if_active`, which activates the adapter. The tree is therefore always
  built on the main thread, never on AccessKit's, where the widgets are not safe
  to read.
- The deactivation handler runs with the adapter's lock released; it puts the
  marker back under `_gate`, a lock the main thread holds around each adapter
  call, so a deactivation and a following activation cannot slip in between the
  main thread's check of the marker and its call.
- **A Python exception in a handler makes the Rust side panic** and every later
  request time out: the action handler catches everything. It only appends the
  request to a bounded queue (drops past `limit` are counted and logged by the
  main thread) and returns at once, since AT-SPI's DoAction is answered only when
  it returns.
- Adapter methods are never called from a handler, and the update factory only
  returns a TreeUpdate built beforehand (an exception there would panic too).

A residual risk, outside guikit's reach: accesskit_unix calls the action handler
with its tree lock held for two AT-SPI requests, Component.ScrollToPoint and
Selection.SelectChild, and `update_if_active` waits for that lock holding the GIL.
guikit gives no selectable child a click action (a tab is chosen by focusing it),
so SelectChild never reaches the handler; ScrollToPoint (which Orca does not
send) remains. See docs/accessibility.md.
"""

from __future__ import annotations

import collections
import logging
import sys
import threading
from typing import Any

log = logging.getLogger("guikit.accessibility")

QUEUE_LIMIT = 256
"""The most action requests waiting for the main thread; more are dropped (and logged)."""


class PlatformAdapter:
    """One window's AccessKit adapter, with the threading rules above.

    Args:
        accesskit: the imported `accesskit` module.
        window_handle: the native window (HWND on Windows, NSWindow on macOS; unused on
            Linux, where AT-SPI needs none).
        limit: the action queue's bound.

    Raises:
        RuntimeError: when the platform has no AccessKit adapter in this wheel.
    """

    def __init__(self, accesskit: Any, window_handle: Any = None, *,
                 limit: int = QUEUE_LIMIT) -> None:
        self._ak = accesskit
        self._marker = {"inactive": True}
        self._gate = threading.Lock()
        self._requests: collections.deque[Any] = collections.deque()
        self._limit = int(limit)
        self.dropped = 0
        self._logged_drops = 0
        self._focused: bool | None = None
        self._bounds: tuple[Any, Any] | None = None
        self._closed = False
        self._pending_full = False
        self._adapter = self._make(window_handle)

    # -- the handlers: AccessKit's thread -------------------------------------------------

    def _on_action(self, request: Any) -> None:
        try:
            if len(self._requests) < self._limit:
                self._requests.append(request)
            else:
                self.dropped += 1
        except BaseException:
            pass

    def _on_deactivate(self) -> None:
        try:
            with self._gate:
                self._marker["inactive"] = True
        except BaseException:
            pass

    def _make(self, window_handle: Any) -> Any:
        ak = self._ak
        if sys.platform.startswith("win"):
            windows = getattr(ak, "windows", None)
            if windows is None or window_handle is None:
                raise RuntimeError("this accesskit wheel has no Windows adapter, or the "
                                   "window has no HWND")
            # The subclassing adapter is asked for the tree on the window's own thread
            # (WM_GETOBJECT); it stays pending until the first full tree is sent.
            self._marker.clear()
            return windows.SubclassingAdapter(window_handle, self._marker.clear,
                                              self._on_action)
        if sys.platform == "darwin":
            macos = getattr(ak, "macos", None)
            if macos is None or window_handle is None:
                raise RuntimeError("this accesskit wheel has no macOS adapter, or the "
                                   "window has no NSWindow")
            self._marker.clear()
            # SDL's window class must forward focus to AccessKit's view (as AccessKit's
            # pygame example does); harmless for other hosts.
            macos.add_focus_forwarder_to_window_class("SDLWindow")
            return macos.SubclassingAdapter.for_window(window_handle, self._marker.clear,
                                                       self._on_action)
        unix = getattr(ak, "unix", None)
        if unix is None:
            raise RuntimeError(f"this accesskit wheel has no adapter for {sys.platform}")
        return unix.Adapter(self._marker.clear, self._on_action, self._on_deactivate)

    # -- the main thread ------------------------------------------------------------------

    @property
    def active(self) -> bool:
        """Whether a screen reader (or another assistive technology) is listening."""
        return not self._marker and not self._closed

    def take_activation(self) -> bool:
        """True once per activation: the caller must send a full tree now."""
        if self.active:
            if not self._pending_full:
                self._pending_full = True
                return True
        elif self._pending_full:
            self._pending_full = False  # deactivated: the next activation needs a full tree
        return False

    def send(self, update: Any) -> bool:
        """Send a TreeUpdate (when active). Returns whether it was sent."""
        with self._gate:
            if not self.active:
                return False
            try:
                events = self._adapter.update_if_active(lambda: update)
                if events is not None:  # Windows and macOS: events raised after the lock
                    events.raise_events()
            except (KeyboardInterrupt, SystemExit):
                raise
            except BaseException as error:
                # AccessKit refused the update (a panic, which may have poisoned its
                # locks): stop exposing this window rather than the game.
                self._closed = True
                self._adapter = None
                log.error("accessibility is off: AccessKit rejected an update (%s)", error)
                return False
        return True

    def set_window_focused(self, focused: bool) -> None:
        """Tell the adapter whether the window has the keyboard focus (when it changed)."""
        if focused == self._focused:
            return
        with self._gate:
            if not self.active:
                return
            self._focused = focused
            method = getattr(self._adapter, "update_window_focus_state", None) \
                or getattr(self._adapter, "update_view_focus_state", None)
            events = method(focused) if method is not None else None
        if events is not None:
            events.raise_events()

    def forget_window_state(self) -> None:
        """After a reactivation, send the window's focus and bounds again."""
        self._focused = None
        self._bounds = None

    def set_window_bounds(self, outer: tuple[float, float, float, float],
                          inner: tuple[float, float, float, float]) -> None:
        """The window's outer and inner rectangles on screen (Linux: X11 only)."""
        method = getattr(self._adapter, "set_root_window_bounds", None)
        if method is None or (outer, inner) == self._bounds:
            return
        with self._gate:
            if not self.active:
                return
            self._bounds = (outer, inner)
            method(self._ak.Rect(*outer), self._ak.Rect(*inner))

    def take_requests(self) -> list[Any]:
        """The action requests that arrived since the last call, oldest first."""
        requests = []
        queue = self._requests
        while queue:
            requests.append(queue.popleft())
        if self.dropped != self._logged_drops:
            log.warning("dropped %d accessibility action requests: more than %d were "
                        "waiting for the next frame", self.dropped - self._logged_drops,
                        self._limit)
            self._logged_drops = self.dropped
        return requests

    def close(self) -> None:
        """Stop sending; the adapter is dropped (AccessKit removes the window)."""
        with self._gate:
            self._closed = True
            self._adapter = None
        self._requests.clear()


__all__ = ["QUEUE_LIMIT", "PlatformAdapter"]
