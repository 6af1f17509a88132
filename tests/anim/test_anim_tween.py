"""Tweens, sequences, parallels, loops: timing, weak targets, reduced motion, bad input."""

from __future__ import annotations

import gc
import math

import pytest

from guikit import anim
from guikit.gui.button import Button
from guikit.gui.container import Container
from guikit.gui.label import Label


class Thing:
    def __init__(self) -> None:
        self.x = 0.0
        self.y = 0.0
        self.count = 0
        self.color = (0.0, 0.0, 0.0, 1.0)
        self.pair = (0.0, 0.0)


@pytest.fixture
def clock():
    return anim.Animator()


@pytest.fixture(autouse=True)
def _motion_on():
    anim.reduce_motion = False
    yield
    anim.reduce_motion = False


def run(clock, seconds, dt):
    for _ in range(round(seconds / dt)):
        clock.update(dt)


# -- one tween ------------------------------------------------------------------------------


def test_a_tween_moves_a_plain_attribute_and_ends_exactly_on_its_value(clock):
    thing = Thing()
    done = []
    t = anim.tween(thing, "x", 8.0, 0.4, ease="linear", on_done=lambda: done.append(1),
                   animator=clock)
    clock.update(0.1)
    assert thing.x == pytest.approx(2.0)
    assert not t.done and t.elapsed == pytest.approx(0.1)
    clock.update(0.3)
    assert thing.x == 8.0 and t.done and not t.cancelled and done == [1]
    clock.update(0.1)
    assert thing.x == 8.0 and done == [1] and len(clock) == 0


def test_the_start_value_is_read_when_the_tween_starts_moving(clock):
    thing = Thing()
    anim.tween(thing, "x", 10.0, 1.0, ease="linear", delay=0.5, animator=clock)
    thing.x = 4.0  # changed before the delay ends: the tween starts from here
    clock.update(0.5)
    assert thing.x == 4.0
    clock.update(0.5)
    assert thing.x == pytest.approx(7.0)


def test_tuples_colours_and_ints_keep_their_kind(clock):
    thing = Thing()
    anim.tween(thing, "color", (1.0, 0.5, 0.0, 0.0), 1.0, ease="linear", animator=clock)
    anim.tween(thing, "pair", [10, 20], 1.0, ease="linear", animator=clock)
    anim.tween(thing, "count", 10, 1.0, ease="linear", animator=clock)
    clock.update(0.25)
    assert thing.color == pytest.approx((0.25, 0.125, 0.0, 0.75))
    assert thing.pair == pytest.approx((2.5, 5.0))
    assert thing.count == 2 and isinstance(thing.count, int)
    clock.update(0.75)
    assert thing.pair == (10.0, 20.0) and isinstance(thing.pair, tuple)
    assert thing.count == 10


def test_an_observable_widget_property_is_tweened_and_redraws(clock):
    label = Label("hi")
    box = Container()
    box.pack(label)
    box._mark_clean()
    label._mark_clean()
    anim.tween(label, "position", (40.0, 0.0), 0.2, ease="linear", animator=clock)
    clock.update(0.1)
    assert label.position == pytest.approx((20.0, 0.0))
    assert label.is_dirty and box.is_dirty


def test_a_zero_duration_tween_sets_the_end_value_on_the_next_update(clock):
    thing = Thing()
    t = anim.tween(thing, "x", 3.0, 0.0, animator=clock)
    assert thing.x == 0.0
    clock.update(0.0)
    assert thing.x == 3.0 and t.done


def test_cancel_leaves_the_value_and_finish_jumps_to_the_end(clock):
    thing = Thing()
    done = []
    a = anim.tween(thing, "x", 10.0, 1.0, ease="linear", animator=clock,
                   on_done=lambda: done.append("a"))
    b = anim.tween(thing, "y", 10.0, 1.0, ease="linear", animator=clock,
                   on_done=lambda: done.append("b"))
    clock.update(0.5)
    a.cancel()
    a.cancel()  # twice is fine
    b.finish()
    assert (thing.x, thing.y) == (pytest.approx(5.0), 10.0)
    assert a.done and a.cancelled and b.done and not b.cancelled
    assert done == ["b"]
    b.finish()
    clock.update(0.5)
    assert thing.x == pytest.approx(5.0) and done == ["b"] and len(clock) == 0


# -- sequences, parallels, loops ------------------------------------------------------------


def test_a_sequence_carries_leftover_time_into_the_next_step(clock):
    thing = Thing()
    seq = anim.sequence(
        anim.tween(thing, "x", 1.0, 0.1, ease="linear"),
        anim.tween(thing, "x", 0.0, 0.2, ease="linear"),
        animator=clock)
    clock.update(0.15)  # 0.1 s for the first step, 0.05 s into the second
    assert thing.x == pytest.approx(0.75)
    clock.update(0.15)
    assert thing.x == 0.0 and seq.done
    assert seq.duration == pytest.approx(0.3)


def test_a_sequence_ends_in_the_update_its_summed_duration_names(clock):
    # 1/60 is not exact in binary; 0.1 + 0.2 + 0.05 s at 60 Hz is exactly 21 updates.
    thing = Thing()
    fired = []
    seq = anim.sequence(
        anim.tween(thing, "x", 1.0, 0.1),
        anim.wait(0.2),
        anim.call(lambda: fired.append(clock.time)),
        anim.tween(thing, "y", 1.0, 0.05),
        animator=clock)
    for update in range(1, 22):
        clock.update(1 / 60)
        assert seq.done == (update == 21), update
        if update < 18:
            assert not fired
    assert fired == [pytest.approx(0.3)]


def test_sequence_timing_matches_a_single_tween_of_the_same_length():
    for dt in (1 / 60, 1 / 30, 0.07, 1 / 144):
        one, two = anim.Animator(), anim.Animator()
        a, b = Thing(), Thing()
        single = anim.tween(a, "x", 1.0, 0.6, animator=one)
        chain = anim.sequence(*(anim.wait(0.1) for _ in range(6)), animator=two)
        updates = 0
        while not single.done:
            one.update(dt)
            two.update(dt)
            updates += 1
            assert chain.done == single.done, (dt, updates)
        assert updates == math.ceil(0.6 / dt - 1e-9)
        del b


def test_a_parallel_ends_with_its_longest_step_and_hands_on_the_rest(clock):
    thing = Thing()
    seq = anim.sequence(
        anim.parallel(
            anim.tween(thing, "x", 1.0, 0.1, ease="linear"),
            anim.tween(thing, "y", 1.0, 0.3, ease="linear"),
        ),
        anim.tween(thing, "count", 100, 0.1, ease="linear"),
        animator=clock)
    clock.update(0.2)
    assert thing.x == 1.0 and thing.y == pytest.approx(2 / 3) and thing.count == 0
    clock.update(0.15)  # 0.1 s ends the parallel, 0.05 s moves the count
    assert thing.y == 1.0 and thing.count == 50
    assert seq.steps[0].duration == pytest.approx(0.3)
    clock.update(0.05)
    assert seq.done


def test_calls_run_in_order_within_one_update(clock):
    order = []
    anim.sequence(anim.call(lambda: order.append(1)), anim.wait(0.1),
                  anim.call(lambda: order.append(2)), anim.call(lambda: order.append(3)),
                  animator=clock)
    clock.update(0.05)
    assert order == [1]
    clock.update(1.0)
    assert order == [1, 2, 3]


def test_a_loop_restarts_each_run_from_the_first_start_value(clock):
    thing = Thing()
    pulse = anim.loop(anim.tween(thing, "x", 1.0, 0.1, ease="linear"), 3, animator=clock)
    clock.update(0.05)
    assert thing.x == pytest.approx(0.5)
    clock.update(0.1)  # ends run 1, 0.05 s into run 2
    assert thing.x == pytest.approx(0.5) and pulse.count == 1
    clock.update(0.15)
    assert pulse.done and thing.x == 1.0 and pulse.count == 3
    assert pulse.duration == pytest.approx(0.3)


def test_a_loop_with_a_long_dt_runs_every_iteration_due(clock):
    seen = []
    anim.loop(anim.sequence(anim.call(lambda: seen.append(1)), anim.wait(0.1)), 5,
              animator=clock)
    clock.update(0.35)
    assert len(seen) == 4
    clock.update(10.0)
    assert len(seen) == 5


def test_an_endless_loop_runs_until_cancelled(clock):
    thing = Thing()
    forever = anim.loop(anim.sequence(anim.tween(thing, "x", 1.0, 0.5),
                                      anim.tween(thing, "x", 0.0, 0.5)), animator=clock)
    run(clock, 100.0, 0.25)
    assert not forever.done and forever.count == 100
    assert forever.duration == math.inf
    forever.cancel()
    assert forever.done and len(clock) == 0


def test_the_same_run_twice_gives_the_same_values():
    def trace():
        clock = anim.Animator()
        thing = Thing()
        anim.loop(anim.sequence(anim.tween(thing, "x", 5.0, 0.13, ease="out_elastic"),
                                anim.parallel(anim.tween(thing, "y", 2.0, 0.07),
                                              anim.wait(0.11)),
                                anim.tween(thing, "x", -1.0, 0.05, ease="in_back")), 7,
                  animator=clock)
        values = []
        for _ in range(100):
            clock.update(1 / 60)
            values.append((thing.x, thing.y))
        return values
    assert trace() == trace()


def test_steps_cannot_be_reused_or_adopted_after_starting(clock):
    thing = Thing()
    t = anim.tween(thing, "x", 1.0, 1.0, animator=clock)
    clock.update(0.1)
    with pytest.raises(ValueError, match="already started"):
        anim.sequence(t)
    w = anim.wait(1.0)
    anim.sequence(w)
    with pytest.raises(ValueError, match="already part of"):
        anim.parallel(w)
    x = anim.wait(1.0)
    with pytest.raises(ValueError, match="same step twice"):
        anim.sequence(x, x)
    with pytest.raises(TypeError, match="takes tweens"):
        anim.sequence(anim.wait(1.0), lambda: None)


def test_steps_put_in_a_sequence_leave_the_animator(clock):
    thing = Thing()
    a = anim.tween(thing, "x", 1.0, 1.0, animator=clock)
    b = anim.wait(1.0, animator=clock)
    assert len(clock) == 2
    seq = anim.sequence(a, b)
    assert clock.tweens == (seq,)
    assert a.animator is clock


def test_cancelling_a_step_inside_cancels_the_whole(clock):
    thing = Thing()
    step = anim.tween(thing, "x", 1.0, 1.0)
    seq = anim.sequence(step, anim.call(lambda: pytest.fail("must not run")), animator=clock)
    clock.update(0.5)
    step.cancel()
    assert seq.cancelled and step.cancelled
    clock.update(5.0)


def test_finish_runs_the_remaining_calls_in_order_and_sets_every_end_value(clock):
    thing = Thing()
    order = []
    seq = anim.sequence(anim.tween(thing, "x", 1.0, 1.0), anim.call(lambda: order.append("a")),
                        anim.loop(anim.sequence(anim.tween(thing, "y", 2.0, 1.0),
                                                anim.call(lambda: order.append("b"))), 2),
                        on_done=lambda: order.append("done"), animator=clock)
    clock.update(0.5)
    seq.finish()
    assert (thing.x, thing.y) == (1.0, 2.0)
    assert order == ["a", "b", "b", "done"]


def test_two_tweens_of_one_property_the_later_one_wins(clock):
    thing = Thing()
    slow = anim.tween(thing, "x", 100.0, 1.0, ease="linear", animator=clock)
    clock.update(0.5)
    anim.tween(thing, "x", 0.0, 0.2, ease="linear", animator=clock)
    # The new one starts from where the old one put the value in this update (60).
    clock.update(0.1)
    assert thing.x == pytest.approx(30.0)
    clock.update(0.1)
    assert thing.x == 0.0
    clock.update(0.5)  # the slow one ends muted: it does not put back its 100
    assert thing.x == 0.0 and slow.done and not slow.cancelled


# -- weak targets ---------------------------------------------------------------------------


def test_a_freed_target_ends_its_tween_and_the_sequence_around_it(clock):
    thing = Thing()
    other = Thing()
    seq = anim.sequence(anim.tween(thing, "x", 1.0, 1.0),
                        anim.tween(other, "x", 1.0, 1.0), animator=clock)
    clock.update(0.5)
    del thing
    gc.collect()
    clock.update(0.1)
    assert seq.cancelled and len(clock) == 0
    clock.update(2.0)
    assert other.x == 0.0


def test_a_tween_does_not_keep_its_target_alive(clock):
    gc.disable()
    try:
        thing = Thing()
        anim.tween(thing, "x", 1.0, 1.0, animator=clock)
        import weakref
        ref = weakref.ref(thing)
        del thing
        assert ref() is None  # freed at once, with the collector off
    finally:
        gc.enable()


def test_a_widget_removed_from_its_tree_ends_its_tween(clock):
    box = Container()
    button = box.pack(Button("Play"))
    t = anim.tween(button, "position", (50.0, 0.0), 1.0, animator=clock)
    clock.update(0.25)
    moved = button.position
    box.remove(button)
    clock.update(0.25)
    assert t.cancelled and button.position == moved


def test_a_widget_whose_container_leaves_the_tree_ends_its_tween(clock):
    top = Container()
    inner = top.pack(Container())
    label = inner.pack(Label("x"))
    t = anim.tween(label, "position", (50.0, 0.0), 1.0, animator=clock)
    clock.update(0.25)
    top.remove(inner)
    clock.update(0.25)
    assert t.cancelled


def test_a_widget_tweened_before_it_is_packed_keeps_moving_once_packed(clock):
    button = Button("Later")
    t = anim.tween(button, "position", (10.0, 0.0), 1.0, ease="linear", animator=clock)
    clock.update(0.25)
    box = Container()
    box.pack(button)
    button.position = button.position  # packing may lay it out; the tween goes on
    clock.update(0.25)
    assert not t.done and button.position[0] == pytest.approx(5.0)
    box.remove(button)
    clock.update(0.25)
    assert t.cancelled


def test_a_widget_moved_within_its_tree_keeps_its_tween(clock):
    top = Container()
    a = top.pack(Container())
    b = top.pack(Container())
    label = a.pack(Label("x"))
    t = anim.tween(label, "position", (10.0, 0.0), 1.0, animator=clock)
    clock.update(0.25)
    a.remove(label)
    b.pack(label)
    clock.update(0.25)
    assert not t.done


# -- reduced motion -------------------------------------------------------------------------


def test_reduce_motion_jumps_every_tween_to_its_end_with_its_callbacks(clock):
    thing = Thing()
    order = []
    anim.reduce_motion = True
    seq = anim.sequence(anim.tween(thing, "x", 4.0, 2.0), anim.call(lambda: order.append(1)),
                        anim.wait(5.0), animator=clock)
    pulse = anim.loop(anim.tween(thing, "y", 1.0, 0.5), animator=clock)
    clock.update(1 / 60)
    assert thing.x == 4.0 and thing.y == 1.0 and order == [1]
    assert seq.done and pulse.done and len(clock) == 0


def test_reduce_motion_set_mid_tween_finishes_it_at_the_next_update(clock):
    thing = Thing()
    t = anim.tween(thing, "x", 4.0, 2.0, ease="linear", animator=clock)
    clock.update(0.5)
    assert thing.x == pytest.approx(1.0)
    anim.reduce_motion = True
    clock.update(1 / 60)
    assert thing.x == 4.0 and t.done


# -- bad input ------------------------------------------------------------------------------


def test_a_property_that_is_not_a_number_is_a_type_error_naming_it(clock):
    label = Label("hello")
    with pytest.raises(TypeError, match=r"Label\.text.*'hello'.*not a number"):
        anim.tween(label, "text", "bye", 1.0, animator=clock)
    thing = Thing()
    with pytest.raises(TypeError, match=r"Thing\.x.*'far'"):
        anim.tween(thing, "x", "far", 1.0, animator=clock)
    with pytest.raises(TypeError, match=r"Thing\.pair.*2 numbers"):
        anim.tween(thing, "pair", (1.0, 2.0, 3.0), 1.0, animator=clock)
    with pytest.raises(TypeError, match=r"Thing\.x.*number"):
        anim.tween(thing, "x", True, 1.0, animator=clock)
    with pytest.raises(AttributeError, match=r"Thing\.nope"):
        anim.tween(thing, "nope", 1.0, 1.0, animator=clock)
    assert len(clock) == 0


@pytest.mark.parametrize("seconds", [-1.0, math.nan, math.inf, -math.inf])
def test_bad_durations_delays_and_waits_are_value_errors(clock, seconds):
    thing = Thing()
    with pytest.raises(ValueError, match="duration"):
        anim.tween(thing, "x", 1.0, seconds, animator=clock)
    with pytest.raises(ValueError, match="delay"):
        anim.tween(thing, "x", 1.0, 1.0, delay=seconds, animator=clock)
    with pytest.raises(ValueError, match="wait"):
        anim.wait(seconds, animator=clock)
    with pytest.raises(ValueError, match="dt"):
        clock.update(seconds)


def test_other_bad_input(clock):
    thing = Thing()
    with pytest.raises(ValueError, match="not a finite number"):
        anim.tween(thing, "x", math.nan, 1.0, animator=clock)
    with pytest.raises(ValueError, match="unknown easing"):
        anim.tween(thing, "x", 1.0, 1.0, ease="wobbly", animator=clock)
    with pytest.raises(TypeError, match="on_done"):
        anim.tween(thing, "x", 1.0, 1.0, on_done=3, animator=clock)
    with pytest.raises(TypeError, match="callable"):
        anim.call(None, animator=clock)
    with pytest.raises(ValueError, match="times"):
        anim.loop(anim.wait(1.0), 0)
    with pytest.raises(ValueError, match="never"):
        anim.loop(anim.call(print))
    with pytest.raises(TypeError, match="seconds"):
        anim.wait("1")


# -- which clock ----------------------------------------------------------------------------


def test_a_plain_object_runs_on_the_default_animator():
    thing = Thing()
    t = anim.tween(thing, "x", 1.0, 0.5)
    try:
        assert t.animator is anim.default_animator
        anim.default_animator.update(0.5)
        assert thing.x == 1.0
    finally:
        t.cancel()


def test_cancel_all_for_one_target(clock):
    a, b = Thing(), Thing()
    anim.tween(a, "x", 1.0, 1.0, animator=clock)
    anim.sequence(anim.wait(0.1), anim.tween(a, "y", 1.0, 1.0), animator=clock)
    keep = anim.tween(b, "x", 1.0, 1.0, animator=clock)
    assert clock.cancel_all(a) == 2
    assert clock.tweens == (keep,)
    clock.finish_all()
    assert b.x == 1.0 and len(clock) == 0


# -- timing invariants, over random trees of steps ------------------------------------------

from hypothesis import given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

_SECONDS = st.integers(0, 40).map(lambda n: n / 20)  # 0 to 2 s in 0.05 s steps


def _steps(depth: int = 0):
    leaf = st.one_of(_SECONDS.map(lambda s: ("wait", s)), st.just(("call", 0.0)),
                     _SECONDS.map(lambda s: ("tween", s)))
    if depth >= 2:
        return leaf
    inner = st.deferred(lambda: _steps(depth + 1))
    return st.one_of(leaf,
                     st.lists(inner, min_size=1, max_size=4).map(lambda xs: ("seq", xs)),
                     st.lists(inner, min_size=1, max_size=4).map(lambda xs: ("par", xs)),
                     st.tuples(inner, st.integers(1, 3)).map(lambda x: ("loop", x)))


def _build(spec, thing, calls, ends=None):
    """The steps of `spec`, and their duration; `ends` (an iterator) gives each tween its
    own end value (else each moves thing.x by 1)."""
    kind, arg = spec
    if kind == "wait":
        return anim.wait(arg), arg
    if kind == "call":
        return anim.call(lambda: calls.append(1)), 0.0
    if kind == "tween":
        end = thing.x + 1.0 if ends is None else next(ends)
        return anim.tween(thing, "x", end, arg), arg
    if kind == "loop":
        (body, seconds), times = _build(arg[0], thing, calls, ends), arg[1]
        return anim.loop(body, times), seconds * times
    built = [_build(item, thing, calls, ends) for item in arg]
    steps = [step for step, _ in built]
    total = (sum if kind == "seq" else max)(seconds for _, seconds in built)
    return (anim.sequence(*steps) if kind == "seq" else anim.parallel(*steps)), total


@settings(max_examples=60, deadline=None)
@given(spec=_steps(), dt=st.sampled_from([1 / 60, 1 / 30, 0.05, 0.07, 1 / 144]))
def test_any_tree_of_steps_ends_in_the_update_its_duration_names(spec, dt):
    thing = Thing()
    calls: list[int] = []
    clock = anim.Animator()
    tween, seconds = _build(spec, thing, calls)
    anim.default_animator._forget(tween)  # built on the default clock: run it on ours
    clock._add(tween)
    assert tween.duration == pytest.approx(seconds)
    # It ends in update ceil(seconds / dt) (at least the first), never earlier or later.
    due = max(1, math.ceil(seconds / dt - 1e-7))
    for update in range(1, due + 1):
        assert not tween.done, (update, due)
        clock.update(dt)
    assert tween.done and not tween.cancelled
    assert tween.elapsed == pytest.approx(seconds)


_LOOPED = ("loop", (("seq", [("tween", 0.1), ("wait", 0.05), ("call", 0.0), ("tween", 0.2)]),
                    3))


@settings(max_examples=60, deadline=None)
@given(spec=st.one_of(st.just(_LOOPED), _steps()),
       dt=st.sampled_from([1 / 60, 0.05, 0.07, 0.3]))
def test_stepping_through_the_running_leaf_is_stepping_the_whole(spec, dt):
    # The Animator steps a sequence's or loop's running step directly (Tween._running_leaf)
    # and climbs its parents only when it ends: every value, call and end must be the
    # ones that stepping the whole tree every update gives.
    def trace(whole: bool) -> list[tuple[float, int, bool, float]]:
        thing, calls, clock = Thing(), [], anim.Animator()
        tween, seconds = _build(spec, thing, calls, ends=iter(range(2, 1000, 3)))
        anim.default_animator._forget(tween)
        clock._add(tween)
        seen = []
        for _ in range(max(2, math.ceil(seconds / dt) + 2)):
            if whole:
                clock._tweens = dict.fromkeys(clock._tweens)  # no leaf: the whole tree
            clock.update(dt)
            seen.append((thing.x, len(calls), tween.done, tween.elapsed))
        return seen

    assert trace(whole=False) == trace(whole=True)


def test_a_paused_tween_holds_and_resumes_where_it_was(clock):
    thing = Thing()
    seq = anim.sequence(anim.tween(thing, "x", 1.0, 1.0, ease="linear"), anim.wait(1.0),
                        animator=clock)
    clock.update(0.25)
    seq.steps[0].pause()  # a step inside pauses the whole
    assert seq.paused
    clock.update(5.0)
    assert thing.x == pytest.approx(0.25) and not seq.done
    seq.resume()
    clock.update(0.25)
    assert thing.x == pytest.approx(0.5)


def test_an_explicit_start_value(clock):
    thing = Thing()
    thing.x = 7.0
    t = anim.tween(thing, "x", 1.0, 1.0, ease="linear", start=0.0, animator=clock)
    anim.sequence(t)  # a step with a start value has not started either
    clock.update(0.5)
    assert thing.x == pytest.approx(0.5)
    with pytest.raises(TypeError, match="start value"):
        anim.tween(thing, "x", 1.0, 1.0, start="zero", animator=clock)
    with pytest.raises(TypeError, match=r"Thing\.pair"):
        anim.tween(thing, "pair", (1.0, 1.0), 1.0, start=(0.0, 0.0, 0.0), animator=clock)
