"""`SkinFade`: a widget's look eased from one state's skin to the next (style transitions).

A style with a `transition` field (seconds; ButtonStyle's is read from the theme's
[button] transition) lets a widget cross-fade between its skins instead of
snapping when it goes from normal to selected, pressed or disabled: the old skin is
drawn, the new one over it at the transition's progress, and the caption's colour
is blended. The fade runs on the widget's tree's time (`root.update(dt)`, through
`guikit.anim`), eased out (quadratic), and `guikit.anim.reduce_motion` makes every
change snap, as does a tree whose `root.update` was never called (a picture drawn
once: it would stay mid-fade). Only the widget fading is redrawn while it runs.

A widget keeps one `SkinFade` and asks it, while drawing, what to draw::

    previous, progress = self._fade.step(self, (state, enabled), style.transition)
"""

from __future__ import annotations

import weakref
from collections.abc import Hashable
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from guikit.anim import Tween
    from guikit.gui.component import Component
    from guikit.theme import Color

EASE = "out_quad"
"""How a style transition eases."""


class SkinFade:
    """Where one widget's look is between two skins (see the module docstring)."""

    __slots__ = ("__weakref__", "_from", "_key", "_progress", "_tween", "_widget")

    def __init__(self) -> None:
        self._key: Hashable | None = None
        self._from: Hashable | None = None
        self._progress = 1.0
        self._tween: Tween | None = None
        self._widget: weakref.ref[Component] | None = None

    @property
    def progress(self) -> float:
        """0 (the previous skin) .. 1 (the current one, and no fade running)."""
        return self._progress

    @progress.setter
    def progress(self, value: float) -> None:
        self._progress = min(1.0, max(0.0, float(value)))
        widget = None if self._widget is None else self._widget()
        if widget is not None:
            widget.invalidate()
        if self._progress >= 1.0:
            self._from = None

    @property
    def running(self) -> bool:
        """Whether a fade is under way."""
        return self._from is not None

    def step(self, widget: Component, key: Hashable, seconds: float) -> tuple[Hashable | None,
                                                                             float]:
        """The skin key to fade from (None: draw `key`'s skin alone) and the progress.

        A new `key` starts a fade of `seconds` from the key drawn before (none when
        `seconds` is 0, motion is reduced, or the widget is in no tree).
        """
        from guikit import anim

        if self._key is None or key == self._key:
            self._key = key
            return self._from, self._progress
        previous, self._key = self._key, key
        if self._tween is not None:
            self._tween.cancel()
            self._tween = None
        root = widget.root
        if seconds <= 0 or anim.reduce_motion or root is None or not root.time:
            # A tree whose time never ran (nobody calls root.update) would stay mid-fade.
            self._from, self._progress = None, 1.0
            return None, 1.0
        self._widget = weakref.ref(widget)
        self._from, self._progress = previous, 0.0
        self._tween = anim.tween(self, "progress", 1.0, seconds, ease=EASE,
                                 animator=anim.animator_for(widget))
        return self._from, 0.0


def blend(start: Color, end: Color, amount: float) -> Any:
    """The colour `amount` (0..1) of the way from `start` to `end`, as a tuple."""
    return tuple(a + (b - a) * amount for a, b in zip(start, end, strict=True))


__all__ = ["EASE", "SkinFade", "blend"]
