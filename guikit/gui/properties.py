"""Observable widget properties: compare, invalidate, notify, in one descriptor.

A widget declares ``text = Observable("", convert=str, layout=True)`` and its
setter is that one line: assigning a different value stores it, redraws the
widget (`invalidate`), re-lays it out when the value affects its size
(`invalidate_layout`) and tells whoever `bind`-ed to the property. Assigning an
equal value does nothing at all, so retained drawing stays cheap.

The value lives in the instance attribute ``_<name>`` (``_text`` for ``text``),
so the widget's own code may read it directly. It is read and written as an attribute
(`getattr`/`setattr`), never through the instance's ``__dict__``: on CPython 3.11
reading ``__dict__`` makes the instance give up its inline attribute values for a real
dict for good, after which every attribute read and write on that widget, plain ones
included, costs several times as much (bench/attr_access.py).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any, Generic, TypeVar, overload

from guikit.errors import shown
from guikit.i18n.live import localize

T = TypeVar("T")
_MISSING: Any = object()


class Observable(Generic[T]):
    """A property that invalidates its widget and notifies observers when it changes.

    Args:
        default: the value before the first assignment.
        convert: applied to every assigned value (e.g. `str`, `float`).
        validate: called with the converted value; raises ValueError/TypeError on bad input.
        layout: whether the value affects the widget's preferred size.
        placement: whether the value changes where the parent places the widget (expand,
            alignment, anchor) without changing its preferred size.
        redraw: whether the value affects how the widget looks.
        identity: compare with `is` instead of `==` (fonts, images, skins).
        notify: the name of a callback attribute (e.g. "on_change") called with the new
            value after every change.
        localized: the value is text that may be a `guikit.i18n.Msg` (or a list or tuple
            holding some): the text of the current language is stored, and the widget is
            given the message again on every `set_language` (`guikit.i18n.live`).
        doc: the docstring.
    """

    def __init__(
        self,
        default: T = None,  # type: ignore[assignment]  # None until convert says; typed by T
        *,
        convert: Callable[[Any], T] | None = None,
        validate: Callable[[T], None] | None = None,
        layout: bool = False,
        placement: bool = False,
        redraw: bool = True,
        identity: bool = False,
        notify: str | None = None,
        localized: bool = False,
        doc: str | None = None,
    ) -> None:
        self.default = default
        self.convert = convert
        self.validate = validate
        self.layout = layout
        self.placement = placement
        self.redraw = redraw
        self.identity = identity
        self.notify = notify
        self.localized = localized
        self.__doc__ = doc
        self.name = ""
        self.attr = ""

    def __set_name__(self, owner: type, name: str) -> None:
        self.name = name
        self.attr = f"_{name}"

    @overload
    def __get__(self, obj: None, owner: type | None = None) -> Observable[T]: ...

    @overload
    def __get__(self, obj: object, owner: type | None = None) -> T: ...

    def __get__(self, obj: Any, owner: type | None = None) -> Any:
        if obj is None:
            return self
        return getattr(obj, self.attr, self.default)

    def __set__(self, obj: Any, value: Any) -> None:
        if self.localized:
            value = localize(obj, self.name, value)
        if self.convert is not None:
            value = self.convert(value)
        if self.validate is not None:
            self.validate(value)
        old = getattr(obj, self.attr, _MISSING)
        if old is not _MISSING and (old is value if self.identity else old == value):
            return
        setattr(obj, self.attr, value)
        if old is _MISSING:
            return  # the first assignment (in __init__) is not a change
        if self.redraw:
            obj.invalidate()
        if self.layout:
            obj.invalidate_layout()
        if self.placement:
            obj._placement_changed()
        obj._property_changed(self.name, value)
        if self.notify is not None:
            callback = getattr(obj, self.notify, None)
            if callback is not None:
                callback(value)


def non_negative_size(value: tuple[float, float]) -> None:
    """Validate a (width, height) pair: two numbers, neither negative (infinity allowed)."""
    width, height = value
    if not (width >= 0 and height >= 0):
        raise ValueError(f"size must be two non-negative numbers, got {value!r}")


def finite_size(value: tuple[float, float]) -> None:
    """Validate a (width, height) pair: two finite numbers, neither negative."""
    non_negative_size(value)
    if not all(math.isfinite(side) for side in value):
        raise ValueError(f"size must be two finite numbers, got {value!r}")


def as_size(value: Any) -> tuple[float, float]:
    """(width, height) as floats, from any pair of numbers."""
    try:
        width, height = value
        return float(width), float(height)
    except (TypeError, ValueError, OverflowError):
        raise TypeError(f"a size is a (width, height) pair of numbers, got {shown(value)}"
                        ) from None


def as_point(value: Any, name: str = "position") -> tuple[float, float]:
    """(x, y) as floats, from a pair of finite numbers (a position, an offset).

    Raises:
        TypeError: when it is not a pair of numbers.
        ValueError: naming `name` and the value when a number is NaN, infinite or too
            large for a float (10**400).
    """
    try:
        x, y = value
    except (TypeError, ValueError):
        raise TypeError(f"{name} must be an (x, y) pair of numbers, got {shown(value)}"
                        ) from None
    try:
        point = (float(x), float(y))
    except OverflowError:
        point = (math.inf, math.inf)
    except (TypeError, ValueError):
        raise TypeError(f"{name} must be an (x, y) pair of numbers, got {shown(value)}"
                        ) from None
    if not (math.isfinite(point[0]) and math.isfinite(point[1])):
        raise ValueError(f"{name} must be two finite numbers, got {shown(value)}")
    return point


__all__ = ["Observable", "as_point", "as_size", "finite_size", "non_negative_size"]
