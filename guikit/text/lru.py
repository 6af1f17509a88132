"""A least-recently-used cache bounded by entries and by weight (no GL, no fonts).

The per-string text caches (a font's layouts and measurements, a renderer's text
quads) must hold every string of a real screen, at a few sizes, yet not grow by
one entry per one-off string: a timer or frame-time readout makes a new string on
every refresh. Least recently used goes first, so the strings a screen shows keep
their entries while one-off strings push each other out. A weight bound (glyphs,
bytes) keeps a few very long strings from taking megabytes.

Glyphs themselves are not cached here: a font's glyph tables and the atlas keep
every glyph seen (digits included), so rebuilding an evicted string is cheap.
"""

from __future__ import annotations

from collections import OrderedDict
from collections.abc import Callable, Hashable
from typing import Generic, TypeVar

K = TypeVar("K", bound=Hashable)
V = TypeVar("V")


class LRUCache(Generic[K, V]):
    """A mapping that forgets its least recently used entries past its bounds.

    Args:
        max_entries: the most entries it holds (at least 1).
        max_weight: the most total weight it holds, or None for no weight bound. An
            entry heavier than this on its own is not kept at all.
        weigh: an entry's weight (its value's glyphs or bytes); 1 per entry when None.

    Raises:
        ValueError: for a `max_entries` below 1 or a negative `max_weight`.
    """

    __slots__ = ("_entries", "_max_entries", "_max_weight", "_plain", "_weigh", "_weight",
                 "_weights")

    def __init__(self, max_entries: int, *, max_weight: int | None = None,
                 weigh: Callable[[V], int] | None = None) -> None:
        if max_entries < 1:
            raise ValueError(f"max_entries must be at least 1, got {max_entries!r}")
        if max_weight is not None and max_weight < 0:
            raise ValueError(f"max_weight must not be negative, got {max_weight!r}")
        self._max_entries = int(max_entries)
        self._max_weight = max_weight
        self._weigh = weigh
        self._entries: OrderedDict[K, V] = OrderedDict()
        self._weights: dict[K, int] = {}  # (kept only when entries have weights)
        self._weight = 0
        self._plain = weigh is None and max_weight is None

    @property
    def max_entries(self) -> int:
        """The most entries the cache holds."""
        return self._max_entries

    @property
    def max_weight(self) -> int | None:
        """The most total weight the cache holds (None: unbounded by weight)."""
        return self._max_weight

    @property
    def weight(self) -> int:
        """The total weight of the entries held now."""
        return len(self._entries) if self._plain else self._weight

    def __len__(self) -> int:
        return len(self._entries)

    def __contains__(self, key: object) -> bool:
        return key in self._entries

    def get(self, key: K) -> V | None:
        """The value for `key` (now the most recently used), or None when not held."""
        entries = self._entries
        value = entries.get(key)
        if value is not None:
            entries.move_to_end(key)
        return value

    def put(self, key: K, value: V) -> None:
        """Keep `value` under `key` as the most recently used, forgetting the least recently
        used entries until both bounds hold again."""
        entries = self._entries
        if self._plain:
            # Counted by entries only (most caches): one dict write and at most one eviction
            # (every entry weighs 1, so no weights are kept).
            if key in entries:
                entries.move_to_end(key)
            entries[key] = value
            if len(entries) > self._max_entries:
                entries.popitem(last=False)
            return
        if key in entries:
            self._forget(key)
        weigh = self._weigh
        weight = 1 if weigh is None else int(weigh(value))
        heaviest = self._max_weight
        if heaviest is not None and weight > heaviest:
            return  # one entry bigger than the whole budget would empty the cache for nothing
        weights = self._weights
        entries[key] = value
        weights[key] = weight
        total = self._weight + weight
        limit = self._max_entries
        while len(entries) > limit or (heaviest is not None and total > heaviest):
            oldest, _ = entries.popitem(last=False)
            total -= weights.pop(oldest)
        self._weight = total

    def clear(self) -> None:
        """Forget every entry."""
        self._entries.clear()
        self._weights.clear()
        self._weight = 0

    def _forget(self, key: K) -> None:
        del self._entries[key]
        self._weight -= self._weights.pop(key)


__all__ = ["LRUCache"]
