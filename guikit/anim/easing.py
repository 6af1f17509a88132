"""Easing curves: Robert Penner's set, named as Godot names its transitions and eases.

An easing maps the fraction of a tween's time that has passed, t in [0, 1], to
the fraction of the way from the start value to the end value. Every curve
starts at 0 and ends at 1; back and elastic overshoot in between (a tween lets
the value go past its end, as in Godot), bounce stays within [0, 1].

Names are ``"linear"`` and ``"<kind>_<family>"``: kind is ``in`` (slow start),
``out`` (slow end), ``in_out`` (both) or ``out_in`` (fast at both ends, slow in
the middle, Godot's EASE_OUT_IN); family is quad, cubic, quart, quint, sine,
expo, circ, back, elastic or bounce. ``ease("out_cubic")`` gives the function;
a callable is taken as it is.

The closed forms (t in [0, 1]):

| family | in(t) |
|---|---|
| quad, cubic, quart, quint | t**n, n = 2, 3, 4, 5 |
| sine | 1 - cos(t * pi / 2) |
| expo | 0 at t = 0, else 2**(10 t - 10) |
| circ | 1 - sqrt(1 - t**2) |
| back | (s + 1) t**3 - s t**2, s = 1.70158 (a 10 % overshoot) |
| elastic | 0 and 1 at the ends, else -2**(10 t - 10) sin((10 t - 10.75) 2 pi / 3) |
| bounce | 1 - out_bounce(1 - t) |

out(t) = 1 - in(1 - t). in_out(t) is in(2t) / 2 for t < 0.5 and
1 - in(2 - 2t) / 2 after, except for back and elastic, which use Penner's own
in_out curves (back with s * 1.525, elastic with a period of 0.45 instead of
0.3) so that the overshoot stays the size the name promises. out_in(t) is
out(2t) / 2, then 1/2 + in(2t - 1) / 2.

expo is Penner's curve without his 0.001 correction, as easings.net writes it:
it starts at exactly 0 and ends at exactly 1, and jumps by 2**-10 just inside
each end.
"""

from __future__ import annotations

import math
from collections.abc import Callable

Easing = Callable[[float], float]
"""A curve: the fraction of time passed (0 to 1) to the fraction of the way travelled."""

_BACK = 1.70158
_BACK_IN_OUT = _BACK * 1.525
_TAU = 2.0 * math.pi
_BOUNCE_GRAVITY = 7.5625
_BOUNCE_SPAN = 2.75


def linear(t: float) -> float:
    """No easing: the value moves at a constant rate."""
    return t


def _power(n: int) -> Easing:
    def ease_in(t: float) -> float:
        return t ** n

    return ease_in


def _power_out(n: int) -> Easing:
    # Written out rather than built by _out_of: out_cubic is the default easing, and one
    # call less per tween per frame shows when hundreds of widgets move.
    def ease_out(t: float) -> float:
        return 1.0 - (1.0 - t) ** n

    return ease_out


def _in_sine(t: float) -> float:
    return 1.0 - math.cos(t * math.pi / 2.0)


def _in_expo(t: float) -> float:
    return 0.0 if t <= 0.0 else 2.0 ** (10.0 * t - 10.0)


def _in_circ(t: float) -> float:
    return 1.0 - math.sqrt(max(0.0, 1.0 - t * t))


def _in_back(t: float) -> float:
    return (_BACK + 1.0) * t * t * t - _BACK * t * t


def _in_elastic(t: float) -> float:
    if t <= 0.0:
        return 0.0
    if t >= 1.0:
        return 1.0
    return -(2.0 ** (10.0 * t - 10.0)) * math.sin((10.0 * t - 10.75) * _TAU / 3.0)


def _out_bounce(t: float) -> float:
    # Four parabolas, each a quarter of the height of the last: a ball dropped on the end.
    if t < 1.0 / _BOUNCE_SPAN:
        return _BOUNCE_GRAVITY * t * t
    if t < 2.0 / _BOUNCE_SPAN:
        t -= 1.5 / _BOUNCE_SPAN
        return _BOUNCE_GRAVITY * t * t + 0.75
    if t < 2.5 / _BOUNCE_SPAN:
        t -= 2.25 / _BOUNCE_SPAN
        return _BOUNCE_GRAVITY * t * t + 0.9375
    t -= 2.625 / _BOUNCE_SPAN
    return _BOUNCE_GRAVITY * t * t + 0.984375


def _in_bounce(t: float) -> float:
    return 1.0 - _out_bounce(1.0 - t)


def _in_out_back(t: float) -> float:
    s = _BACK_IN_OUT
    if t < 0.5:
        u = 2.0 * t
        return u * u * ((s + 1.0) * u - s) / 2.0
    u = 2.0 * t - 2.0
    return (u * u * ((s + 1.0) * u + s) + 2.0) / 2.0


def _in_out_elastic(t: float) -> float:
    if t <= 0.0:
        return 0.0
    if t >= 1.0:
        return 1.0
    wave = math.sin((20.0 * t - 11.125) * _TAU / 4.5)
    if t < 0.5:
        return -(2.0 ** (20.0 * t - 10.0)) * wave / 2.0
    return 2.0 ** (-20.0 * t + 10.0) * wave / 2.0 + 1.0


def _out_of(ease_in: Easing) -> Easing:
    def ease_out(t: float) -> float:
        return 1.0 - ease_in(1.0 - t)

    return ease_out


def _in_out_of(ease_in: Easing) -> Easing:
    def ease_in_out(t: float) -> float:
        if t < 0.5:
            return ease_in(2.0 * t) / 2.0
        return 1.0 - ease_in(2.0 - 2.0 * t) / 2.0

    return ease_in_out


def _out_in_of(ease_in: Easing, ease_out: Easing) -> Easing:
    def ease_out_in(t: float) -> float:
        if t < 0.5:
            return ease_out(2.0 * t) / 2.0
        return 0.5 + ease_in(2.0 * t - 1.0) / 2.0

    return ease_out_in


_IN_CURVES: dict[str, Easing] = {
    "quad": _power(2),
    "cubic": _power(3),
    "quart": _power(4),
    "quint": _power(5),
    "sine": _in_sine,
    "expo": _in_expo,
    "circ": _in_circ,
    "back": _in_back,
    "elastic": _in_elastic,
    "bounce": _in_bounce,
}
"""Each family's `in` curve; the other three kinds are built from it."""

_OWN_IN_OUT: dict[str, Easing] = {"back": _in_out_back, "elastic": _in_out_elastic}
_OWN_OUT: dict[str, Easing] = {"bounce": _out_bounce, "quad": _power_out(2),
                               "cubic": _power_out(3), "quart": _power_out(4),
                               "quint": _power_out(5)}

FAMILIES = tuple(_IN_CURVES)
"""The curve families, after Godot's TransitionType (less LINEAR and SPRING)."""

KINDS = ("in", "out", "in_out", "out_in")
"""The ways a family is applied, after Godot's EaseType."""


def _build_table() -> dict[str, Easing]:
    table: dict[str, Easing] = {"linear": linear}
    for family, ease_in in _IN_CURVES.items():
        ease_out = _OWN_OUT.get(family) or _out_of(ease_in)
        curves = {
            "in": ease_in,
            "out": ease_out,
            "in_out": _OWN_IN_OUT.get(family) or _in_out_of(ease_in),
            "out_in": _out_in_of(ease_in, ease_out),
        }
        for kind, curve in curves.items():
            name = f"{kind}_{family}"
            curve.__name__ = curve.__qualname__ = name
            table[name] = curve
    return table


EASINGS: dict[str, Easing] = _build_table()
"""Every named easing: "linear" plus "<kind>_<family>" for each kind and family."""


def ease(curve: str | Easing) -> Easing:
    """The easing function for a name, or `curve` itself when it is a callable.

    Raises:
        ValueError: for an unknown name (the message lists the known ones).
        TypeError: when `curve` is neither a string nor callable.
    """
    if isinstance(curve, str):
        found = EASINGS.get(curve.strip().lower().replace("-", "_"))
        if found is None:
            families = ", ".join(FAMILIES)
            raise ValueError(f"unknown easing {curve!r}: use 'linear' or '<kind>_<family>' "
                             f"with kind in, out, in_out or out_in and family one of "
                             f"{families} (for example 'out_cubic')")
        return found
    if callable(curve):
        return curve
    raise TypeError(f"an easing is a name such as 'out_cubic' or a callable, got {curve!r}")


__all__ = ["EASINGS", "FAMILIES", "KINDS", "Easing", "ease", "linear"]
