"""`Accessibility`: one window's widget trees, told to the platform's screen readers.

Two calls a frame, both on the main thread:

- `process_requests()` at the start of the frame's event pass performs what
  assistive technologies asked for since the last frame (queued by AccessKit's
  thread), as if the user had done it;
- `update(renderer)` after the events and updates, before the draw, sends what
  changed: nothing at all when no screen reader listens, and when one does, a
  frame where nothing changed costs a handful of attribute reads.
"""

from __future__ import annotations

import logging
from collections.abc import Callable
from typing import Any

from guikit.accessibility import source
from guikit.accessibility.describe import focus_key
from guikit.accessibility.info import Info, Part
from guikit.accessibility.mirror import WINDOW_ID, Mirror
from guikit.accessibility.requests import action_name, perform

log = logging.getLogger("guikit.accessibility")

TreesSource = Callable[[], list[Any]]
"""`trees() -> [top, ...]`: the trees a window shows now, bottom first (Roots or tops)."""


class Accessibility:
    """Exposes the widget trees of one window to assistive technology.

    Make one with `guikit.accessibility.enable(...)` (or let the Application make
    it); without the `accesskit` package it is never made (see `enable`).

    Args:
        adapter: the `PlatformAdapter` (or anything with its methods).
        nodes: the `NodeBuilder`.
        trees: what the window shows (see `TreesSource`).
        title: `title() -> str`, the window's accessible name (its title).
        focused: `focused() -> bool`, whether the window has the keyboard focus.
        size: `size() -> (width, height)`, the window's drawable size in pixels (None:
            unknown; the window then has no bounds and trees are laid out as they are).
        pixel_scale: `pixel_scale() -> (x, y)`, drawing pixels per screen unit (None: 1).
    """

    def __init__(self, adapter: Any, nodes: Any, trees: TreesSource, *,
                 title: Callable[[], str], focused: Callable[[], bool],
                 size: Callable[[], tuple[int, int] | None] | None = None,
                 pixel_scale: Callable[[], tuple[float, float]] | None = None) -> None:
        self._adapter = adapter
        self._nodes = nodes
        self._trees = trees
        self._title = title
        self._focused = focused
        self._size = size
        self._pixel_scale = pixel_scale
        self.mirror = Mirror()
        self._last_tops: list[Any] = []
        self._last_focus: int | None = None
        self._last_title: str | None = None
        self._announcement: tuple[int, Info] | None = None
        self._announcement_sent = True
        self.updates_sent = 0
        self.requests_done = 0
        self.requests_dropped = 0

    @property
    def active(self) -> bool:
        """Whether an assistive technology is listening now."""
        return self._adapter is not None and self._adapter.active

    # -- requests -------------------------------------------------------------------------

    def process_requests(self) -> int:
        """Perform the queued action requests; returns how many were done."""
        adapter = self._adapter
        if adapter is None:
            return 0
        done = 0
        for request in adapter.take_requests():
            try:
                done += self._perform(request)
            except Exception:
                # A widget's own callback failed: the game's error, reported like one
                # from a key press would be, but it must not stop the other requests.
                log.exception("an accessibility action request failed: %r", request)
        self.requests_done += done
        return done

    def _perform(self, request: Any) -> bool:
        action = action_name(request.action)
        key = self.mirror.key_of(int(request.target))
        if key is None:
            self.requests_dropped += 1
            log.info("dropped an accessibility %s request for node %s: it is no longer on "
                     "screen", action, request.target)
            return False
        if _behind_modal(key):
            self.requests_dropped += 1
            log.info("dropped an accessibility %s request for %r: a modal popup covers it",
                     action, key)
            return False
        if perform(key, action, request.data):
            return True
        self.requests_dropped += 1
        log.info("dropped an accessibility %s request for %r: it cannot do that now",
                 action, key)
        return False

    # -- announcements --------------------------------------------------------------------

    def announce(self, text: str, *, assertive: bool = False) -> None:
        """Have screen readers say `text` (a score read on request, "[10 seconds left]").

        Sent with the next `update`; a polite announcement waits for the screen reader
        to finish what it is saying, an assertive one interrupts it. The text stays in
        the tree (as a label under the window) until the next announcement.
        """
        text = str(text)
        if not text:
            return
        node_id = self.mirror.new_id()
        self._announcement = (node_id, Info(role="LABEL", value=text,
                                            live="ASSERTIVE" if assertive else "POLITE"))
        self._announcement_sent = False

    # -- updates --------------------------------------------------------------------------

    def update(self, renderer: Any = None) -> bool:
        """Send what changed since the last update; returns whether anything was sent.

        Call it after the frame's events and updates, before its draw. The trees'
        layout is brought up to date first (anchored in the window), so the bounds
        sent are the ones drawn.

        Args:
            renderer: the renderer the trees are about to be drawn with (unused today;
                kept so a future theme-aware layout can use it).
        """
        adapter = self._adapter
        if adapter is None or not adapter.active:
            return False
        try:
            return self._update(adapter)
        except Exception:
            # A describer that fails (a custom widget's, say) must not stop the game, nor
            # fail again every frame: one report, and this window goes quiet.
            log.exception("accessibility is off: describing the widgets failed")
            self.close()
            return False

    def _update(self, adapter: Any) -> bool:
        full = adapter.take_activation()
        if full:
            adapter.forget_window_state()
            if self._announcement_sent:
                self._announcement = None  # a reader that just came must not hear old news
        adapter.set_window_focused(bool(self._focused()))
        size = self._size() if self._size is not None else None
        tops = self._tops(size)
        focus = self._focus_widget(tops)
        title = self._title()
        if not full and tops == self._last_tops and title == self._last_title \
                and not self.mirror.touched and self._announcement_sent \
                and not any(source.is_dirty(top) for top in tops) \
                and self._focus_id(focus) == self._last_focus:
            return False
        scale = self._pixel_scale() if self._pixel_scale is not None else None
        window = Info(role="WINDOW", name=title,
                      bounds=(0.0, 0.0, float(size[0]), float(size[1])) if size else None,
                      pixel_scale=None if scale is None or tuple(scale) == (1.0, 1.0)
                      else (float(scale[0]), float(scale[1])))
        changes = self.mirror.changes(window, tops, full=full, extra=self._announcement)
        self._announcement_sent = True
        focus_id = self._focus_id(focus)
        self._last_tops = tops
        self._last_title = title
        if not changes and focus_id == self._last_focus:
            return False
        self._last_focus = focus_id
        update = self._nodes.update(changes, focus_id, full=full)
        sent = adapter.send(update)
        if sent:
            self.updates_sent += 1
        return sent

    def _tops(self, size: tuple[int, int] | None) -> list[Any]:
        tops: list[Any] = []
        for tree in self._trees():
            top = source.top_of(tree)
            if top is None or not top.visible:
                continue
            source.prepare(top, size)
            tops.append(top)
            for content, _modal in source.open_popups(top):
                tops.append(content)
        return tops

    def _focus_widget(self, tops: list[Any]) -> Any:
        # The topmost tree with a focus has the keyboard: a modal popup's tree when one is
        # open over it (the popups follow their tree in `tops`).
        for top in reversed(tops):
            focused = source.focused_in(top)
            if focused is not None:
                return focused
        return None

    def _focus_id(self, widget: Any) -> int:
        if widget is None:
            return WINDOW_ID
        mirror = self.mirror
        node_id = mirror.id_of(focus_key(widget))
        node = widget
        while node_id is None and node is not None:
            node_id = mirror.id_of(node)
            node = node.parent
        return WINDOW_ID if node_id is None else node_id

    def close(self) -> None:
        """Stop exposing the window (safe to call twice)."""
        adapter, self._adapter = self._adapter, None
        if adapter is not None:
            adapter.close()


def _behind_modal(key: Any) -> bool:
    """Whether a modal popup (a Dialog, an open Dropdown list) is open over the tree of
    `key`: the user cannot reach it, so a screen reader may not either."""
    widget = key.owner if isinstance(key, Part) else key
    top = widget
    while top.parent is not None:
        top = top.parent
    return any(modal for _content, modal in source.open_popups(top))


__all__ = ["Accessibility", "TreesSource"]
