"""Every easing against Penner's closed forms, sampled through real tweens.

The reference curves below are written the way Penner wrote them, as
f(t, b, c, d) (time, start, change, duration), independently of
guikit.anim.easing's normalised [0, 1] forms; the tests drive tweens from 10
to 30 over 2 s and compare the property at given times.
"""

from __future__ import annotations

import math

import pytest

from guikit import anim
from guikit.anim.easing import EASINGS, FAMILIES, KINDS, ease


def _power_in(n):
    return lambda t, b, c, d: c * (t / d) ** n + b


def _power_out(n):
    return lambda t, b, c, d: b + c - c * (1 - t / d) ** n


def _power_in_out(n):
    def curve(t, b, c, d):
        t /= d / 2
        if t < 1:
            return c / 2 * t ** n + b
        return b + c - c / 2 * (2 - t) ** n
    return curve


def in_sine(t, b, c, d):
    return -c * math.cos(t / d * (math.pi / 2)) + c + b


def out_sine(t, b, c, d):
    return c * math.sin(t / d * (math.pi / 2)) + b


def in_out_sine(t, b, c, d):
    return -c / 2 * (math.cos(math.pi * t / d) - 1) + b


def in_expo(t, b, c, d):
    return b if t == 0 else c * 2 ** (10 * (t / d - 1)) + b


def out_expo(t, b, c, d):
    return b + c if t == d else c * (-(2 ** (-10 * t / d)) + 1) + b


def in_out_expo(t, b, c, d):
    if t == 0:
        return b
    if t == d:
        return b + c
    t /= d / 2
    if t < 1:
        return c / 2 * 2 ** (10 * (t - 1)) + b
    t -= 1
    return c / 2 * (-(2 ** (-10 * t)) + 2) + b


def in_circ(t, b, c, d):
    t /= d
    return -c * (math.sqrt(1 - t * t) - 1) + b


def out_circ(t, b, c, d):
    t = t / d - 1
    return c * math.sqrt(1 - t * t) + b


def in_out_circ(t, b, c, d):
    t /= d / 2
    if t < 1:
        return -c / 2 * (math.sqrt(1 - t * t) - 1) + b
    t -= 2
    return c / 2 * (math.sqrt(1 - t * t) + 1) + b


S = 1.70158


def in_back(t, b, c, d):
    t /= d
    return c * t * t * ((S + 1) * t - S) + b


def out_back(t, b, c, d):
    t = t / d - 1
    return c * (t * t * ((S + 1) * t + S) + 1) + b


def in_out_back(t, b, c, d):
    s = S * 1.525
    t /= d / 2
    if t < 1:
        return c / 2 * (t * t * ((s + 1) * t - s)) + b
    t -= 2
    return c / 2 * (t * t * ((s + 1) * t + s) + 2) + b


def in_elastic(t, b, c, d):
    if t == 0:
        return b
    t /= d
    if t == 1:
        return b + c
    p = d * 0.3
    s = p / 4
    t -= 1
    return -(c * 2 ** (10 * t) * math.sin((t * d - s) * (2 * math.pi) / p)) + b


def out_elastic(t, b, c, d):
    if t == 0:
        return b
    t /= d
    if t == 1:
        return b + c
    p = d * 0.3
    s = p / 4
    return c * 2 ** (-10 * t) * math.sin((t * d - s) * (2 * math.pi) / p) + c + b


def in_out_elastic(t, b, c, d):
    if t == 0:
        return b
    t /= d / 2
    if t == 2:
        return b + c
    p = d * (0.3 * 1.5)
    s = p / 4
    if t < 1:
        t -= 1
        return -0.5 * (c * 2 ** (10 * t) * math.sin((t * d - s) * (2 * math.pi) / p)) + b
    t -= 1
    return c * 2 ** (-10 * t) * math.sin((t * d - s) * (2 * math.pi) / p) * 0.5 + c + b


def out_bounce(t, b, c, d):
    t /= d
    if t < 1 / 2.75:
        return c * (7.5625 * t * t) + b
    if t < 2 / 2.75:
        t -= 1.5 / 2.75
        return c * (7.5625 * t * t + 0.75) + b
    if t < 2.5 / 2.75:
        t -= 2.25 / 2.75
        return c * (7.5625 * t * t + 0.9375) + b
    t -= 2.625 / 2.75
    return c * (7.5625 * t * t + 0.984375) + b


def in_bounce(t, b, c, d):
    return c - out_bounce(d - t, 0, c, d) + b


def in_out_bounce(t, b, c, d):
    if t < d / 2:
        return in_bounce(t * 2, 0, c, d) * 0.5 + b
    return out_bounce(t * 2 - d, 0, c, d) * 0.5 + c * 0.5 + b


REFERENCE = {
    "linear": lambda t, b, c, d: c * t / d + b,
    "in_sine": in_sine, "out_sine": out_sine, "in_out_sine": in_out_sine,
    "in_expo": in_expo, "out_expo": out_expo, "in_out_expo": in_out_expo,
    "in_circ": in_circ, "out_circ": out_circ, "in_out_circ": in_out_circ,
    "in_back": in_back, "out_back": out_back, "in_out_back": in_out_back,
    "in_elastic": in_elastic, "out_elastic": out_elastic, "in_out_elastic": in_out_elastic,
    "in_bounce": in_bounce, "out_bounce": out_bounce, "in_out_bounce": in_out_bounce,
}
for _n, _family in ((2, "quad"), (3, "cubic"), (4, "quart"), (5, "quint")):
    REFERENCE[f"in_{_family}"] = _power_in(_n)
    REFERENCE[f"out_{_family}"] = _power_out(_n)
    REFERENCE[f"in_out_{_family}"] = _power_in_out(_n)


def out_in_reference(family):
    # Godot's EASE_OUT_IN: the out curve over the first half, the in curve over the second.
    out, into = REFERENCE[f"out_{family}"], REFERENCE[f"in_{family}"]

    def curve(t, b, c, d):
        if t < d / 2:
            return out(t * 2, b, c / 2, d)
        return into(t * 2 - d, b + c / 2, c / 2, d)
    return curve


for _family in FAMILIES:
    REFERENCE[f"out_in_{_family}"] = out_in_reference(_family)

TIMES = (0.0, 0.1, 0.25, 0.5, 0.7, 1.0, 1.3, 1.5, 1.75, 1.9, 2.0)
"""Seconds into a 2 s tween at which the value is compared."""


class Thing:
    value = 10.0


def test_every_named_easing_has_a_reference_curve():
    expected = {"linear"} | {f"{k}_{f}" for k in KINDS for f in FAMILIES}
    assert set(EASINGS) == expected
    assert set(REFERENCE) == expected
    assert len(FAMILIES) == 10


@pytest.mark.parametrize("name", sorted(REFERENCE))
def test_a_tween_follows_the_closed_form(name):
    thing = Thing()
    clock = anim.Animator()
    tween = anim.tween(thing, "value", 30.0, 2.0, ease=name, animator=clock)
    previous = 0.0
    for at in TIMES:
        clock.update(at - previous)
        previous = at
        assert thing.value == pytest.approx(REFERENCE[name](at, 10.0, 20.0, 2.0),
                                            abs=1e-9), f"{name} at {at} s"
    assert tween.done and thing.value == 30.0


@pytest.mark.parametrize("name", sorted(EASINGS))
def test_every_curve_starts_at_0_and_ends_at_exactly_1(name):
    curve = ease(name)
    assert curve(0.0) == pytest.approx(0.0, abs=1e-12)
    assert curve(1.0) == pytest.approx(1.0, abs=1e-12)


def test_overshoot_is_the_size_the_names_promise():
    samples = [i / 1000 for i in range(1001)]
    # back: Penner's s = 1.70158 is a 10 % overshoot; the in_out curve keeps it 10 %.
    assert max(ease("out_back")(t) for t in samples) == pytest.approx(1.1, abs=0.001)
    assert max(ease("in_out_back")(t) for t in samples) == pytest.approx(1.1, abs=0.001)
    assert min(ease("in_back")(t) for t in samples) == pytest.approx(-0.1, abs=0.001)
    # bounce never leaves [0, 1]; elastic does.
    assert all(0.0 <= ease("out_bounce")(t) <= 1.0 for t in samples)
    assert max(ease("out_elastic")(t) for t in samples) > 1.3


def test_names_are_read_leniently_and_unknown_ones_are_refused():
    assert ease("Out-Cubic") is EASINGS["out_cubic"]
    assert ease(" in_out_quad ") is EASINGS["in_out_quad"]
    with pytest.raises(ValueError, match=r"unknown easing 'out_cubc'.*out_cubic"):
        ease("out_cubc")
    with pytest.raises(TypeError, match="an easing is a name"):
        ease(3)


def test_a_callable_easing_is_used_as_it_is():
    thing = Thing()
    clock = anim.Animator()
    anim.tween(thing, "value", 30.0, 1.0, ease=lambda t: t * t * t * t * t * t, animator=clock)
    clock.update(0.5)
    assert thing.value == pytest.approx(10.0 + 20.0 * 0.5 ** 6)
