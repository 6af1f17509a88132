"""What a tween can move: a number, a tuple of numbers, or a Color (a 4-tuple).

`lerper(current, to, where)` checks, once when a tween is made, that the
property's value and the end value are the same kind, and returns the function
that mixes two such values. An int property gets whole numbers back (rounded),
so a tweened score or pixel count stays an int; a tuple keeps its length.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from numbers import Real
from typing import Any

Lerp = Callable[[Any, Any, float], Any]
"""`lerp(start, end, amount)`: amount 0 gives start, 1 gives end (and beyond, for overshoot)."""


def _is_number(value: object) -> bool:
    # bool is an int in Python; tweening a flag from False to True is a mistake, not 0 to 1.
    return isinstance(value, Real) and not isinstance(value, bool)


def _lerp_float(start: float, end: float, amount: float) -> float:
    return start + (end - start) * amount


def _lerp_int(start: int, end: int, amount: float) -> int:
    return round(start + (end - start) * amount)


def _lerp_tuple(start: tuple[float, ...], end: tuple[float, ...], amount: float
                ) -> tuple[float, ...]:
    return tuple(a + (b - a) * amount for a, b in zip(start, end, strict=True))


def _lerp_pair(start: tuple[float, float], end: tuple[float, float], amount: float
               ) -> tuple[float, float]:
    # Positions, sizes and offsets are pairs: the common case, without the generator.
    return (start[0] + (end[0] - start[0]) * amount, start[1] + (end[1] - start[1]) * amount)


def _finite(value: Any) -> bool:
    return math.isfinite(float(value))


def lerper(current: Any, to: Any, where: str) -> Lerp:
    """The mixing function for a property holding `current`, tweened to `to`.

    Args:
        current: the property's value now.
        to: the value the tween ends at.
        where: names the property in errors, e.g. "Button.opacity".

    Raises:
        TypeError: when the property does not hold a number, a tuple of numbers or a
            Color, or when `to` is not the same kind (or length) of value.
        ValueError: when `to` holds a NaN or an infinity.
    """
    if _is_number(current):
        if not _is_number(to):
            raise TypeError(f"cannot tween {where} to {to!r}: it holds a number "
                            f"({current!r}), so the end value must be one too")
        if not _finite(to):
            raise ValueError(f"cannot tween {where} to {to!r}: not a finite number")
        both_int = isinstance(current, int) and isinstance(to, int)
        return _lerp_int if both_int else _lerp_float
    if isinstance(current, tuple) and current and all(_is_number(c) for c in current):
        if not (isinstance(to, tuple | list) and len(to) == len(current)
                and all(_is_number(c) for c in to)):
            raise TypeError(f"cannot tween {where} to {to!r}: it holds {len(current)} "
                            f"numbers ({current!r}), so the end value must be "
                            f"{len(current)} numbers too")
        if not all(_finite(c) for c in to):
            raise ValueError(f"cannot tween {where} to {to!r}: not all finite numbers")
        return _lerp_pair if len(current) == 2 else _lerp_tuple
    raise TypeError(f"cannot tween {where}: it holds {current!r}, not a number, a tuple of "
                    "numbers or a Color")


Write = Callable[[Any, float], None]
"""`write(target, amount)`: set the tweened property to the value mixed at `amount`."""


def writer(name: str, start: Any, end: Any, lerp: Lerp,
           store: Callable[[Any, Any], None] | None = None) -> Write:
    """The write a tween makes each frame, made once when it starts: it sets
    `target.<name>` to exactly `lerp(start, end, amount)`, with the mixing written out
    (the differences taken once) for the kinds `lerper` returns.

    Args:
        name: the property.
        start: its value at the tween's start; end: the value at its end (both checked
            by `lerper`).
        lerp: what `lerper` returned for them.
        store: a trusted setter `store(target, value)` taking the mixed value as it is
            (a widget's position, offset or opacity); None: `setattr`, through the
            property's own conversion and checks.
    """
    if lerp is _lerp_pair:
        sx, sy = start
        dx, dy = end[0] - sx, end[1] - sy
        if store is not None:
            def write_pair(target: Any, amount: float) -> None:
                store(target, (sx + dx * amount, sy + dy * amount))
            return write_pair

        def set_pair(target: Any, amount: float) -> None:
            setattr(target, name, (sx + dx * amount, sy + dy * amount))
        return set_pair
    if lerp is _lerp_float:
        delta = end - start
        if store is not None:
            def write_float(target: Any, amount: float) -> None:
                store(target, start + delta * amount)
            return write_float

        def set_float(target: Any, amount: float) -> None:
            setattr(target, name, start + delta * amount)
        return set_float
    if lerp is _lerp_int:
        steps = end - start

        def set_int(target: Any, amount: float) -> None:
            setattr(target, name, round(start + steps * amount))
        return set_int
    if lerp is _lerp_tuple:
        pairs = tuple((a, b - a) for a, b in zip(start, end, strict=True))

        def set_tuple(target: Any, amount: float) -> None:
            setattr(target, name, tuple(a + d * amount for a, d in pairs))
        return set_tuple

    def set_mixed(target: Any, amount: float) -> None:  # a lerp from elsewhere
        setattr(target, name, lerp(start, end, amount))
    return set_mixed


def as_end_value(current: Any, to: Any) -> Any:
    """`to` in the shape the property keeps (a list given for a tuple becomes a tuple)."""
    if isinstance(current, tuple) and isinstance(to, list):
        return tuple(float(c) for c in to)
    return to


__all__ = ["Lerp", "Write", "as_end_value", "lerper", "writer"]
