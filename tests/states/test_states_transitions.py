"""StateStack transitions: both pictures draw, in the right order, faded or moved.

These tests check the stack's part (which states draw, in which order, with
which opacity and offset, when the removed ones are destroyed, where input
goes) through a renderer that records the effect each state is drawn under.
The pixels of a transition, drawn by both real renderers, are checked in
test_motion_render.py.
"""

from __future__ import annotations

from contextlib import contextmanager

import pytest

from guikit import anim
from guikit.events import Key, KeyPressed, Resized
from guikit.states import State, StateStack


class Recorder:
    """A renderer stand-in: its size, and the (opacity, offset) each draw happens under."""

    def __init__(self, size=(200, 100)) -> None:
        self.size = size
        self.effects = [(1.0, (0.0, 0.0))]
        self.drawn: list[tuple[str, float, tuple[float, float]]] = []

    @contextmanager
    def effect(self, *, opacity=1.0, offset=(0.0, 0.0)):
        alpha, (x, y) = self.effects[-1]
        self.effects.append((alpha * opacity, (x + offset[0], y + offset[1])))
        try:
            yield
        finally:
            self.effects.pop()

    def frame(self, stack):
        self.drawn = []
        stack.draw(self)
        return self.drawn


class Screen(State):
    opaque = True
    log: list[str] = []

    def __init__(self, stack, context, name="screen") -> None:
        super().__init__(stack, context)
        self.name = name
        self.events = []

    def draw(self, renderer) -> None:
        alpha, offset = renderer.effects[-1]
        renderer.drawn.append((self.name, round(alpha, 6),
                               (round(offset[0], 6), round(offset[1], 6))))

    def handle_event(self, event) -> bool:
        self.events.append(event)
        return False

    def on_destroy(self) -> None:
        Screen.log.append(f"destroy {self.name}")

    def on_activate(self) -> None:
        Screen.log.append(f"activate {self.name}")


class Panel(Screen):
    opaque = False


@pytest.fixture
def stack():
    Screen.log = []
    anim.reduce_motion = False
    s = StateStack()
    s.register("a", Screen, name="a")
    s.register("b", Screen, name="b")
    s.register("panel", Panel, name="panel")
    s.push("a")
    s.apply_pending_changes()
    yield s
    anim.reduce_motion = False


def test_a_fade_push_draws_the_old_screen_under_the_new_one_fading_in(stack):
    renderer = Recorder()
    stack.push("b", transition="fade", duration=0.2)
    stack.update(0.0)
    assert [s.name for s in stack.states] == ["a", "b"]
    # At progress 0 the new screen is fully transparent, so it is not drawn at all.
    assert renderer.frame(stack) == [("a", 1.0, (0, 0))]
    stack.update(0.1)
    frame = renderer.frame(stack)
    assert [name for name, *_ in frame] == ["a", "b"]
    assert frame[1][1] == pytest.approx(0.5)  # in_out_quad is half-way at half time
    stack.update(0.1)
    assert stack.transition is None
    assert renderer.frame(stack) == [("b", 1.0, (0, 0))]


def test_a_fade_pop_draws_the_leaving_screen_on_top_and_destroys_it_at_the_end(stack):
    renderer = Recorder()
    stack.push("b")
    stack.apply_pending_changes()
    Screen.log.clear()
    stack.pop(transition="fade", duration=0.2)
    stack.apply_pending_changes()
    assert [s.name for s in stack.states] == ["a"]
    assert Screen.log == ["activate a"]  # the uncovered state is the top at once
    stack.update(0.1)
    frame = renderer.frame(stack)
    assert [name for name, *_ in frame] == ["a", "b"]
    assert frame[0][1] == 1.0 and frame[1][1] == pytest.approx(0.5)
    stack.update(0.1)
    assert Screen.log == ["activate a", "destroy b"]
    assert renderer.frame(stack) == [("a", 1.0, (0, 0))]


def test_slide_left_moves_both_screens_left_on_push_and_on_pop(stack):
    renderer = Recorder(size=(200, 100))
    stack.push("b", transition="slide_left", duration=1.0)
    stack.apply_pending_changes()
    stack.update(0.5)
    p = anim.ease("out_cubic")(0.5)
    frame = renderer.frame(stack)
    assert frame == [("a", 1.0, (pytest.approx(-200 * p), 0)),
                     ("b", 1.0, (pytest.approx(200 * (1 - p)), 0))]
    stack.update(0.5)
    stack.pop(transition="slide_left", duration=1.0)
    stack.apply_pending_changes()
    stack.update(0.5)
    frame = renderer.frame(stack)
    # Popping: the uncovered screen comes in from the right, the leaving one goes left.
    assert frame == [("a", 1.0, (pytest.approx(200 * (1 - p)), 0)),
                     ("b", 1.0, (pytest.approx(-200 * p), 0))]


@pytest.mark.parametrize(("kind", "sign"), [("slide_right", (1, 0)), ("slide_up", (0, -1))])
def test_the_other_slides_move_their_way(stack, kind, sign):
    renderer = Recorder(size=(200, 100))
    stack.push("b", transition=kind, duration=1.0)
    stack.apply_pending_changes()
    stack.update(1.0 - 1e-6)
    stack.update(0.0)
    (_, _, old), (_, _, new) = renderer.frame(stack)
    extent = (200, 100)
    for axis in (0, 1):
        assert old[axis] == pytest.approx(sign[axis] * extent[axis], abs=1e-3)
        assert new[axis] == pytest.approx(0, abs=1e-3)


def test_a_translucent_panel_slides_over_a_game_that_stays_put(stack):
    renderer = Recorder()
    stack.push("panel", transition="slide_up", duration=1.0)
    stack.apply_pending_changes()
    stack.update(0.5)
    frame = renderer.frame(stack)
    assert frame[0] == ("a", 1.0, (0, 0))
    assert frame[1][0] == "panel" and frame[1][2][1] > 0


def test_a_clear_and_push_with_a_transition_shows_the_old_screen_until_it_ends(stack):
    renderer = Recorder()
    stack.clear()
    stack.push("b", transition="fade", duration=0.3)
    stack.apply_pending_changes()
    assert [s.name for s in stack.states] == ["b"]
    assert "destroy a" not in Screen.log
    stack.update(0.15)
    assert [name for name, *_ in renderer.frame(stack)] == ["a", "b"]
    stack.update(0.15)
    assert Screen.log == ["destroy a"]


def test_input_goes_to_the_new_state_during_a_transition_by_default(stack):
    stack.push("b", transition="fade", duration=0.3)
    stack.apply_pending_changes()
    event = KeyPressed(Key.RETURN)
    stack.handle_event(event)
    assert stack.top.events == [event]
    assert stack.states[0].events == []


def test_held_input_waits_for_the_end_and_arrives_in_order(stack):
    stack.input_during_transition = "hold"
    stack.push("b", transition="fade", duration=0.3)
    stack.apply_pending_changes()
    first, second, resize = KeyPressed(Key.A), KeyPressed(Key.B), Resized(10, 10)
    stack.handle_event(first)
    stack.handle_event(resize)  # window events are never held
    stack.handle_event(second)
    assert stack.top.events == [resize]
    stack.update(0.3)
    assert stack.transition is None
    assert stack.top.events == [resize, first, second]


def test_a_change_during_a_transition_ends_it_first(stack):
    stack.push("b", transition="fade", duration=1.0)
    stack.apply_pending_changes()
    stack.update(0.2)
    stack.pop(transition="slide_left", duration=1.0)
    stack.apply_pending_changes()
    assert stack.transition is not None and stack.transition.kind == "slide_left"
    assert Screen.log == ["activate a"]
    stack.update(1.0)
    assert Screen.log == ["activate a", "destroy b"]


def test_no_transition_means_the_old_behaviour(stack):
    renderer = Recorder()
    stack.push("b")
    stack.apply_pending_changes()
    assert stack.transition is None
    assert renderer.frame(stack) == [("b", 1.0, (0, 0))]
    stack.pop(transition="fade", duration=0.0)  # no time: also at once
    stack.apply_pending_changes()
    assert stack.transition is None and Screen.log == ["destroy b", "activate a"]


def test_reduce_motion_shows_every_change_at_once(stack):
    anim.reduce_motion = True
    stack.push("b", transition="fade", duration=1.0)
    stack.apply_pending_changes()
    assert stack.transition is None


def test_close_destroys_the_leaving_states_too(stack):
    stack.push("b")
    stack.apply_pending_changes()
    stack.pop(transition="fade")
    stack.apply_pending_changes()
    Screen.log.clear()
    stack.close()
    assert sorted(Screen.log) == ["destroy a", "destroy b"]
    assert stack.transition is None


def test_a_renderer_without_effects_draws_both_in_place(stack):
    class Plain:
        size = (10, 10)
        effects = [(1.0, (0.0, 0.0))]
        drawn: list = []

    stack.push("b", transition="slide_left", duration=1.0)
    stack.apply_pending_changes()
    stack.update(0.5)
    stack.draw(Plain)
    assert [name for name, *_ in Plain.drawn] == ["a", "b"]


def test_bad_transitions_are_refused_at_the_request(stack):
    with pytest.raises(ValueError, match=r"unknown transition 'wipe'.*slide_left"):
        stack.push("b", transition="wipe")
    with pytest.raises(ValueError, match="duration"):
        stack.pop(transition="fade", duration=-1)
    with pytest.raises(ValueError, match="duration"):
        stack.clear(transition="fade", duration=float("nan"))
    with pytest.raises(ValueError, match="input_during_transition"):
        StateStack(input_during_transition="drop")
    assert not stack.has_pending_changes


def test_a_state_asks_for_a_transition(stack):
    stack.top.request_stack_push("b", "slide_right", 0.4)
    stack.apply_pending_changes()
    assert stack.transition.kind == "slide_right"
    assert stack.transition.duration == 0.4


class Scene3D(Screen):
    """Draws with GL itself: a transition can neither fade nor move it."""

    draws_directly = True


def test_a_state_that_draws_directly_is_drawn_still_underneath(stack):
    stack.register("scene", Scene3D, name="scene")
    renderer = Recorder()
    stack.push("scene", transition="fade", duration=1.0)
    stack.apply_pending_changes()
    stack.update(0.5)
    # The scene comes in: it is drawn first and still, the menu fades out over it.
    assert renderer.frame(stack) == [("scene", 1.0, (0, 0)), ("a", 0.5, (0, 0))]
    stack.update(0.5)
    stack.pop(transition="slide_left", duration=1.0)
    stack.apply_pending_changes()
    stack.update(0.5)
    frame = renderer.frame(stack)
    p = anim.ease("out_cubic")(0.5)
    # The scene goes out: still, underneath; the uncovered menu slides in over it.
    assert frame == [("scene", 1.0, (0, 0)), ("a", 1.0, (pytest.approx(200 * (1 - p)), 0))]


class Still(Screen):
    def needs_redraw(self) -> bool:
        return False


def test_an_idle_stack_redraws_while_a_transition_runs_and_once_after():
    anim.is_animating()  # forget what other tests moved
    stack = StateStack()
    stack.register("a", Still, name="a")
    stack.register("b", Still, name="b")
    stack.push("a")
    stack.apply_pending_changes()
    renderer = Recorder()
    renderer.frame(stack)
    assert not stack.needs_redraw()
    stack.push("b", transition="fade", duration=0.1)
    stack.apply_pending_changes()
    renderer.frame(stack)
    stack.update(0.05)
    assert stack.needs_redraw()
    renderer.frame(stack)
    stack.update(0.05)  # ends it: the last frame drawn still showed it mid-way
    assert stack.transition is None and stack.needs_redraw()
    renderer.frame(stack)
    assert not stack.needs_redraw()


def test_a_running_tween_asks_for_frames_and_a_frozen_one_does_not():
    class Thing:
        x = 0.0

    anim.is_animating()
    clock = anim.Animator()
    anim.tween(Thing(), "x", 1.0, 1.0, animator=clock)
    assert not anim.is_animating()  # made, but not run yet
    clock.update(0.1)
    assert anim.is_animating()
    assert not anim.is_animating()  # asked: forgotten until the next update moves it


def test_a_stack_dropped_mid_transition_is_freed_without_the_cycle_collector():
    import gc
    import weakref

    anim.reduce_motion = False
    made = StateStack()
    made.register("a", Screen, name="a")
    made.register("b", Screen, name="b")
    made.push("a")
    made.apply_pending_changes()
    made.push("b", transition="fade", duration=0.5)
    made.update(0.1)
    assert made.transition is not None
    refs = [weakref.ref(made), weakref.ref(made.top)]
    gc.collect()
    gc.disable()
    try:
        del made
        assert [ref() for ref in refs] == [None, None]
    finally:
        gc.enable()
