"""Style transitions: a widget's look eased from one state's skin to the next.

A style with a `transition` field (seconds, read from the widget's theme section:
[button], [checkbox], [toggle_switch], [dropdown], [selector], [slider],
[text_input], [text_area] transition) lets its widget cross-fade between its
skins instead of snapping when it goes from normal to selected (focused or
hovered), pressed or disabled: the old skin is drawn, the new one over it at the
transition's progress, and the caption's colour is blended. The fade runs on the
widget's tree's time (`root.update(dt)`, through `guikit.anim`), eased out
(quadratic), and `guikit.anim.reduce_motion` makes every change snap, as does a
tree whose `root.update` was never called (a picture drawn once: it would stay
mid-fade). Only the widget fading is redrawn while it runs; a widget whose state
does not change pays one comparison a draw.

A widget opts in with one call while drawing, giving the state it shows now (a widget
drawing several parts in states of their own, a tab bar's tabs, names each: `part=`)::

    look = state_look(self, style, skin_state(self, pressed=self.armed), self.enabled)
    look.skin(style.skins).draw(renderer, rect)         # the skin, cross-faded
    color = look.color(style.text, style.text_selected, style.text_disabled)
    for state, enabled in look.passes(renderer):        # anything else, drawn per state
        ...

`SkinFade` is the clock behind it (one per widget, made on first use).
"""

from __future__ import annotations

import weakref
from collections.abc import Hashable, Iterator
from typing import TYPE_CHECKING, Any

from guikit import anim

if TYPE_CHECKING:
    from guikit.anim import Tween
    from guikit.gui.component import Component
    from guikit.render.base import Renderer
    from guikit.theme import Color, Skin, Skins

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

    def snap(self, key: Hashable) -> None:
        """`key` is shown with no fade: what `step` does for a new key with no transition
        (a kept drawing shown instead of drawing, `settle_look`)."""
        if self._key is not None and key != self._key:
            if self._tween is not None:
                self._tween.cancel()
                self._tween = None
            self._from, self._progress = None, 1.0
        self._key = key


def blend(start: Color, end: Color, amount: float) -> Any:
    """The colour `amount` (0..1) of the way from `start` to `end`, as a tuple."""
    return tuple(a + (b - a) * amount for a, b in zip(start, end, strict=True))


class FadedSkin:
    """Two skins drawn as one mid-transition: `old`, then `new` over it at `progress`.

    Drawn like a `Skin` (`draw(renderer, rect)`); its `text_color` is the blend.
    """

    __slots__ = ("new", "old", "progress", "text_color")

    def __init__(self, old: Skin, new: Skin, progress: float) -> None:
        self.old, self.new, self.progress = old, new, progress
        self.text_color: Color = blend(old.text_color, new.text_color, progress)

    def draw(self, renderer: Renderer, rect: tuple[float, float, float, float]) -> None:
        """The old skin, and the new one over it at the progress."""
        self.old.draw(renderer, rect)
        with renderer.effect(opacity=self.progress):
            self.new.draw(renderer, rect)


StateKey = tuple[str, bool]
"""(skin state, enabled): what a style transition fades between."""


class Look:
    """The state a widget draws this frame, and the one fading out (see the module doc).

    Attributes:
        state: the skin state shown now ("normal", "selected", "pressed", "focused").
        enabled: whether it is drawn enabled.
        previous: the (state, enabled) fading out, or None when no transition runs.
        progress: how far the transition is, 0 (all `previous`) .. 1 (all now).
    """

    __slots__ = ("enabled", "previous", "progress", "state")

    def __init__(self, state: str, enabled: bool, previous: StateKey | None,
                 progress: float) -> None:
        self.state, self.enabled = state, enabled
        self.previous, self.progress = previous, progress

    def skin(self, skins: Skins) -> Skin | FadedSkin:
        """The state's skin from `skins`, cross-faded from the previous state's."""
        skin = skins.for_state(self.state, enabled=self.enabled)
        if self.previous is None:
            return skin
        old = skins.for_state(self.previous[0], enabled=self.previous[1])
        return FadedSkin(old, skin, self.progress)

    def color(self, normal: Color, selected: Color, disabled: Color) -> Color:
        """A caption's colour: `disabled` when disabled, `selected` when not normal
        (focused, hovered, pressed), else `normal`; blended mid-transition."""
        now = _pick(self.state, self.enabled, normal, selected, disabled)
        if self.previous is None:
            return now
        before = _pick(self.previous[0], self.previous[1], normal, selected, disabled)
        return blend(before, now, self.progress)

    def share(self, state: str) -> float:
        """How much of `state` (enabled) shows: 1 or 0, or part way mid-transition."""
        now = 1.0 if self.state == state and self.enabled else 0.0
        if self.previous is None:
            return now
        before = 1.0 if self.previous == (state, True) else 0.0
        return before + (now - before) * self.progress

    def passes(self, renderer: Renderer) -> Iterator[StateKey]:
        """The states to draw a part in: the current one alone, or mid-transition the
        previous one, then the current one (under the renderer's opacity effect)."""
        if self.previous is None:
            yield self.state, self.enabled
            return
        yield self.previous
        with renderer.effect(opacity=self.progress):
            yield self.state, self.enabled


def _pick(state: str, enabled: bool, normal: Color, selected: Color, disabled: Color) -> Color:
    if not enabled:
        return disabled
    return normal if state == "normal" else selected


def state_look(widget: Component, style: object, state: str, enabled: bool, *,
               part: Hashable = None) -> Look:
    """What `widget` draws for `state` now, fading from the state drawn before over its
    style's `transition` seconds (none: a style without the field snaps).

    Args:
        widget: the widget drawing (its fade is kept on it, made on first use).
        style: its style; its `transition` (seconds) when it has one.
        state: the skin state it shows now.
        enabled: whether it shows enabled.
        part: for a widget that draws several parts in states of their own (a tab bar's
            tabs), which one: each part fades on its own. None: the widget as a whole.
    """
    store = widget.__dict__
    if part is None:
        fade = store.get("_look_fade")
        if fade is None:
            fade = store["_look_fade"] = SkinFade()
    else:
        fades = store.get("_part_fades")
        if fades is None:
            fades = store["_part_fades"] = {}
        fade = fades.get(part)
        if fade is None:
            fade = fades[part] = SkinFade()
    previous, progress = fade.step(widget, (state, enabled), getattr(style, "transition", 0.0))
    return Look(state, enabled, previous, progress)  # type: ignore[arg-type]


def settle_look(widget: Component, state: str, enabled: bool, transition: float) -> bool:
    """Whether `widget` may show `state` without drawing (a kept drawing of it): only when
    `state_look` would show it with no fade (no `transition`, motion reduced, or a tree
    whose time never ran). Then its fade learns the state, as `state_look` would tell it.
    """
    if transition > 0:
        root = widget.root
        if not (anim.reduce_motion or root is None or not root.time):
            return False  # a fade would start: draw it
    fade = widget.__dict__.get("_look_fade")
    if fade is not None:
        fade.snap((state, enabled))
    return True


__all__ = ["EASE", "FadedSkin", "Look", "SkinFade", "StateKey", "blend", "settle_look",
           "state_look"]
