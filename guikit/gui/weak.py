"""Callbacks that do not keep their owners alive.

A screen keeps its widgets and a widget keeps its callbacks; a callback that held
the screen strongly would close a reference cycle, so a closed screen (and its GL
objects) would live on until the cycle collector ran. Widgets therefore hold bound
methods weakly (`CallbackSlot`, `weak_ref_callable`), and `weak_callback` wraps a
bound method plus arguments into a plain callable that holds its object weakly.
"""

from __future__ import annotations

import types
import weakref
from collections.abc import Callable
from typing import Any

Callback = Callable[..., Any]


def weak_callback(method: Callable[..., Any], *args: Any) -> Callable[[], None]:
    """A callback that calls a bound method without keeping its object alive.

    Once the object is gone the callback does nothing.

    Args:
        method: a bound method, e.g. ``self._on_play``.
        *args: arguments to call it with (held strongly: pass values, not owners).

    Returns:
        A plain callable taking no arguments.

    Raises:
        TypeError: when `method` is not a bound method of a weakly referenceable object.
    """
    if not isinstance(method, types.MethodType):
        raise TypeError(f"weak_callback needs a bound method, got {method!r}")
    weak_method = weakref.WeakMethod(method)

    def call() -> None:
        bound = weak_method()
        if bound is not None:
            bound(*args)

    return call


def weak_ref_callable(callback: Callback) -> Callable[[], Callback | None]:
    """A reference to `callback`: weak for a bound method, strong for anything else.

    A plain function or lambda has no owner to keep alive (unless it closes over one:
    use `weak_callback` then); a bound method is held through `weakref.WeakMethod`.

    Returns:
        A zero-argument function returning the callback, or None once its object is gone.
    """
    if isinstance(callback, types.MethodType):
        try:
            return weakref.WeakMethod(callback)
        except TypeError:  # an object without __weakref__: it cannot be held weakly
            pass
    return lambda: callback


class CallbackSlot:
    """A descriptor for a widget's callback attribute that holds bound methods weakly.

    ``on_click = CallbackSlot()`` in a widget class makes ``button.on_click =
    self._on_play`` safe: the button does not keep the screen alive, and once the
    screen is gone `button.on_click` reads as None.
    """

    def __set_name__(self, owner: type, name: str) -> None:
        self._attr = f"_{name}_ref"
        self.__doc__ = f"The {name} callback (a bound method is held weakly), or None."

    def __get__(self, obj: Any, owner: type | None = None) -> Any:
        if obj is None:
            return self
        ref = getattr(obj, self._attr, None)
        return None if ref is None else ref()

    def __set__(self, obj: Any, value: Callback | None) -> None:
        if value is not None and not callable(value):
            raise TypeError(f"a callback must be callable or None, got {value!r}")
        setattr(obj, self._attr, None if value is None else weak_ref_callable(value))


__all__ = ["CallbackSlot", "weak_callback", "weak_ref_callable"]
