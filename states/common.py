"""Callbacks that do not keep the demo's states alive."""

from __future__ import annotations

import weakref
from collections.abc import Callable
from typing import Any


def weak_callback(method: Callable[..., Any], *args: Any) -> Callable[[], None]:
    """A callback that calls a bound method without keeping its object alive.

    A state stores its buttons, and a button stores its callback; a callback that
    held the state strongly would make a reference cycle, keeping a popped state
    (and its GL objects) alive until the cycle collector ran. Once the object is
    gone the callback does nothing.

    Args:
        method: a bound method, e.g. ``self._on_play``.
        *args: arguments to call it with (held strongly: pass values, not owners).

    Returns:
        A plain callable taking no arguments.
    """
    weak_method = weakref.WeakMethod(method)

    def call() -> None:
        bound = weak_method()
        if bound is not None:
            bound(*args)

    return call


__all__ = ["weak_callback"]
