"""The accessible tree as last sent, and what changed since: incremental updates.

`Mirror` gives every widget (and `Part`) a node id that stays the same while it
is in the tree, remembers the `Info` and child ids last sent for it, and on each
pass re-describes only what the renderer's change notification marks changed
(`source.is_dirty`): a clean subtree is skipped whole, so a pass over an
unchanged tree looks at its top and nothing else. A container that moved takes
its whole subtree with it (every child's window position changed).

The dirty flags miss a change made while the tree is drawn (a HUD that sets its
labels' texts in its `draw`, before drawing them: the same draw cleans the
flags), and a property that does not redraw (a tooltip). So the widgets' own
change notifications, their observable properties (`Component.bind`), are
watched as well: a widget whose text, value or tooltip changed is `touch`-ed and
described again on the next pass, wherever it is.

Node ids: 1 is the window; widgets get 2, 3, ... in the order they are first met,
and an id is never reused, so a screen reader never mistakes a new widget for a
gone one.
"""

from __future__ import annotations

import weakref
from typing import Any

from guikit.accessibility import source
from guikit.accessibility.describe import describe
from guikit.accessibility.info import Info, Part

WINDOW_ID = 1

Change = tuple[int, Info, tuple[int, ...]]
"""(node id, Info, child node ids): one node to send."""


class Mirror:
    """The last-sent tree of one window (see the module docstring)."""

    def __init__(self) -> None:
        self._ids: dict[Any, int] = {}
        self._keys: dict[int, Any] = {}
        self._sent: dict[Any, tuple[Info, tuple[int, ...]]] = {}
        self._parent: dict[Any, Any] = {}
        self._next_id = WINDOW_ID + 1
        self._window: tuple[Info, tuple[int, ...]] | None = None
        # The ids of the last session, given back to the widgets that are still there.
        self._previous: dict[Any, int] = {}
        self.touched: set[Any] = set()
        self._seen_this_pass: set[Any] = set()
        self._watched: weakref.WeakSet[Any] = weakref.WeakSet()

    def __len__(self) -> int:
        """The number of widget and part nodes known (the window not counted)."""
        return len(self._sent)

    def id_of(self, key: Any) -> int | None:
        """The node id of a widget or Part in the tree, or None."""
        return self._ids.get(key)

    def key_of(self, node_id: int) -> Any:
        """The widget or Part behind a node id, or None (gone, or never known)."""
        return self._keys.get(node_id)

    def new_id(self) -> int:
        """A node id never given before (for a node that is no widget: an announcement)."""
        node_id = self._next_id
        self._next_id += 1
        return node_id

    def touch(self, key: Any) -> None:
        """Describe `key` again on the next pass (its text, value or tooltip changed)."""
        self.touched.add(key)

    def reset(self) -> None:
        """Forget what was sent (a new screen reader session starts from a full tree).
        A widget still there on the next pass keeps its id; the ids of gone ones are
        never given again."""
        self._previous = self._ids
        self._ids = {}
        self._keys.clear()
        self._sent.clear()
        self._parent.clear()
        self._window = None

    def changes(self, window: Info, tops: list[Any], *, full: bool = False,
                extra: tuple[int, Info] | None = None) -> list[Change]:
        """The nodes to send: those that changed since the last call (all with `full`).

        Args:
            window: the window's own Info (its children are given by `tops`).
            tops: the top containers of the trees shown, and the popups over them,
                bottom first.
            full: re-describe and send everything (the first tree of a session).
            extra: (id, Info) of one more child of the window, that is no widget (the
                current announcement); sent whenever its id is new or `full`.
        """
        out: list[Change] = []
        if full:
            self.reset()
        touched, self.touched = self.touched, set()
        child_ids = []
        for top in tops:
            node_id = self._visit(top, None, full, out)
            if node_id is not None:
                child_ids.append(node_id)
        old_tops = {key for key, parent in self._parent.items() if parent is None}
        for key in old_tops.difference(tops):
            self._forget(key)
        for key in touched:
            # Changed without a dirty flag reaching the pass: described again in place,
            # if it is still in the tree (a gone screen's label is not).
            if key not in self._seen_this_pass and self._in_tree(key):
                self._visit(key, self._parent.get(key), False, out, touched=True)
        self._seen_this_pass.clear()
        self._previous = {}
        if extra is not None:
            extra_id, extra_info = extra
            if full or self._window is None or extra_id not in self._window[1]:
                out.append((extra_id, extra_info, ()))
            child_ids.append(extra_id)
        entry = (window, tuple(child_ids))
        if entry != self._window:
            self._window = entry
            out.append((WINDOW_ID, window, entry[1]))
        # AccessKit rejects (panics on) a node that no parent holds: send only live ones.
        keys = self._keys
        announced = None if extra is None else extra[0]
        return [change for change in out
                if change[0] == WINDOW_ID or change[0] in keys or change[0] == announced]

    def _in_tree(self, key: Any) -> bool:
        sent, parents = self._sent, self._parent
        node = key
        for _ in range(10_000):
            if node not in sent:
                return False
            parent = parents.get(node)
            if parent is None:
                return True
            node = parent
        return False

    def _visit(self, key: Any, parent: Any, force: bool, out: list[Change], *,
               touched: bool = False) -> int | None:
        sent = self._sent.get(key)
        if sent is not None and not force and not touched and not isinstance(key, Part) \
                and not source.is_dirty(key):
            self._parent[key] = parent
            return self._ids[key]
        self._seen_this_pass.add(key)
        if sent is None and not isinstance(key, Part) and key not in self._watched:
            self._watched.add(key)
            source.watch(key, self.touch)
        info = describe(key)
        if info is None:
            self._forget(key)
            return None
        self._parent[key] = parent
        # Children's window bounds follow a container that moved, and their disabled
        # state follows one that was disabled or enabled: both change a whole subtree.
        moved = (force or sent is None or _origin(sent[0]) != _origin(info)
                 or sent[0].disabled != info.disabled)
        child_ids = []
        for child in info.children:
            child_id = self._visit(child, key, moved, out)
            if child_id is not None:
                child_ids.append(child_id)
        if sent is not None:
            for old_child in set(self._children_keys(sent[1])).difference(info.children):
                if self._parent.get(old_child) is key:
                    self._forget(old_child)
        node_id = self._ids.get(key)
        if node_id is None:
            node_id = self._previous.pop(key, None)
            if node_id is None:
                node_id = self._next_id
                self._next_id += 1
            self._ids[key] = node_id
            self._keys[node_id] = key
        entry = (info, tuple(child_ids))
        if entry != sent:
            self._sent[key] = entry
            out.append((node_id, info, entry[1]))
        return node_id

    def _children_keys(self, child_ids: tuple[int, ...]) -> list[Any]:
        keys = self._keys
        return [keys[node_id] for node_id in child_ids if node_id in keys]

    def _forget(self, key: Any) -> None:
        stack = [key]
        while stack:
            current = stack.pop()
            sent = self._sent.pop(current, None)
            self._parent.pop(current, None)
            node_id = self._ids.pop(current, None)
            if node_id is not None:
                self._keys.pop(node_id, None)
            if sent is not None:
                stack.extend(self._children_keys(sent[1]))


def _origin(info: Info) -> tuple[float, float] | None:
    bounds = info.bounds
    return None if bounds is None else (bounds[0], bounds[1])


__all__ = ["WINDOW_ID", "Change", "Mirror"]
