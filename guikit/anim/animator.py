"""Animators: the clocks tweens run on, and which one a tween gets.

An `Animator` runs its tweens each `update(dt)`, in the order they were made,
and forgets them once they end. A tween made during an update (by a `call`
step, or an `on_done`) starts on the next one.

Which clock a tween runs on, unless it is given one (`animator=`):

- a widget in a tree with a `Root` (guikit.gui.Root): that Root's animator,
  made on first use and advanced by `root.update(dt)`. So a state that stops
  updating its tree (a game under a pause screen) stops its tweens too;
- anything else (a plain object, a widget not packed yet): `default_animator`,
  which `guikit.Application` advances once per fixed update and the pygame and
  SDL overlays once per `update(dt)`. A game with its own loop calls
  ``guikit.anim.default_animator.update(dt)`` once a frame.
"""

from __future__ import annotations

import weakref
from typing import TYPE_CHECKING, Any

from guikit.anim.tween import _RUN, CANCELLED, Tween, checked_seconds, reduced_motion

if TYPE_CHECKING:
    from collections.abc import Iterator


class Animator:
    """A clock that runs tweens: call `update(dt)` once per frame or fixed step."""

    def __init__(self) -> None:
        # Insertion-ordered, with O(1) removal when a step joins a sequence. The value is
        # the tween's running leaf (Tween._running_leaf), stepped directly while it runs
        # on; None: step the whole tween (a new one, or one running a parallel).
        self._tweens: dict[Tween, Tween | None] = {}
        self._time = 0.0
        self._ticker: Any = None
        # Whether an update ran a tween since `is_animating` last looked.
        self._advanced = False
        _every_animator.add(self)

    def __repr__(self) -> str:
        return f"<Animator with {len(self)} running tween(s) at {self._time:g} s>"

    @property
    def time(self) -> float:
        """The seconds this animator has been advanced by, in all."""
        return self._time

    @property
    def tweens(self) -> tuple[Tween, ...]:
        """The outermost tweens running on it, oldest first."""
        return tuple(t for t in self._tweens if t._state == _RUN)

    def __len__(self) -> int:
        return sum(1 for t in self._tweens if t._state == _RUN)

    def __iter__(self) -> Iterator[Tween]:
        return iter(self.tweens)

    def update(self, dt: float) -> None:
        """Advance every running tween by `dt` seconds.

        With `guikit.anim.reduce_motion` set, every tween jumps to its end instead.

        Raises:
            ValueError: when dt is negative, NaN or infinite.
        """
        seconds = checked_seconds(dt, "dt")
        self._time += seconds
        tweens = self._tweens
        if not tweens:
            return
        jump = reduced_motion()
        self._advanced = True
        for tween, leaf in list(tweens.items()):
            if tween._state != _RUN or tween._paused:
                pass
            elif jump:
                tween._jump()
            else:
                if leaf is None:
                    left = tween._step(seconds)
                    moved_on = True
                else:
                    # Through its running leaf: a sequence or loop only hands its time
                    # to the step it runs, so while that step runs on, the layers above
                    # have nothing to do. When it ends, each goes on from there.
                    left = leaf._step(seconds)
                    moved_on = left >= 0.0
                    if moved_on:
                        left = _climb(leaf, tween, left)
                if left == CANCELLED:  # its target went away
                    tween._cancel_tree()
                elif moved_on and tween._state == _RUN:
                    tweens[tween] = tween._running_leaf()  # the step it runs now
            if tween._state != _RUN:
                tweens.pop(tween, None)

    def cancel_all(self, target: object | None = None) -> int:
        """Cancel every running tween (with `target`: every one that moves a property of it).

        Returns:
            How many outermost tweens were cancelled.
        """
        cancelled = 0
        for tween in self.tweens:
            if target is None or _moves(tween, target):
                tween.cancel()
                cancelled += 1
        return cancelled

    def finish_all(self) -> None:
        """Jump every running tween to its end (as `Tween.finish`)."""
        for tween in self.tweens:
            tween.finish()

    def _add(self, tween: Tween) -> Tween:
        tween._animator = weakref.ref(self)
        self._tweens[tween] = None
        return tween

    def _forget(self, tween: Tween) -> None:
        self._tweens.pop(tween, None)


def _climb(leaf: Tween, top: Tween, left: float) -> float:
    """`leaf` (run by `top`) ended `left` seconds over: each layer above it goes on from
    there, innermost first (`Tween._after_step`); what `top._step` would have returned."""
    node = leaf
    while left >= 0.0 and node is not top:
        parent = node._parent
        if parent is None:  # not reached: a leaf comes from its outermost tween
            break
        node = parent
        left = node._after_step(left)
    return left


def _moves(tween: Tween, target: object) -> bool:
    from guikit.anim.tween import PropertyTween, _Group

    if isinstance(tween, PropertyTween):
        return tween.target is target
    if isinstance(tween, _Group):
        return any(_moves(step, target) for step in tween.steps)
    return False


_every_animator: weakref.WeakSet[Animator] = weakref.WeakSet()

default_animator = Animator()
"""The clock for tweens outside any Root's tree (see the module docstring)."""


def is_animating() -> bool:
    """Whether any animator ran a tween since the last call (which forgets it).

    For a loop that skips drawing frames in which nothing changed (the Application's
    idle frames): a tween that moved something since the last frame means the next
    frame must be drawn. An animator that is not updated (a game frozen under a pause
    screen) does not count, however many tweens wait on it.
    """
    moved = False
    for animator in list(_every_animator):
        if animator._advanced:
            animator._advanced = False
            moved = True
    return moved

_root_animators: weakref.WeakKeyDictionary[Any, Animator] = weakref.WeakKeyDictionary()


def animator_for(target: object) -> Animator:
    """The animator a tween of `target` runs on when it is given none.

    A widget in a tree with a Root gets that Root's animator (ticked by
    `root.update`); anything else gets `default_animator`.
    """
    from guikit.gui.component import Component

    if isinstance(target, Component):
        root = target.root
        add_ticker = getattr(root, "add_ticker", None)
        if add_ticker is not None and not isinstance(root, Component):
            found = _root_animators.get(root)
            if found is None:
                found = Animator()
                found._ticker = add_ticker(found.update)
                _root_animators[root] = found
            return found
    return default_animator


__all__ = ["Animator", "animator_for", "default_animator", "is_animating"]
