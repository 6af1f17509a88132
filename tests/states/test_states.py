"""StateStack semantics: deferred changes, pass-through, draw order, lifecycle, errors."""

from __future__ import annotations

import gc
import logging
import weakref
from types import SimpleNamespace

import pytest

from guikit import State, StateStack
from guikit.events import Key, KeyPressed


class Recorder(State):
    """A state that logs what happens to it and answers as configured."""

    def __init__(self, stack, context, *, name="?", passes=True, opaque=False):
        super().__init__(stack, context)
        self.name = name
        self.passes = passes
        self.opaque = opaque
        context.log.append(f"{name}:init")

    def handle_event(self, event):
        self.context.log.append(f"{self.name}:event")
        return self.passes

    def update(self, dt):
        self.context.log.append(f"{self.name}:update")
        return self.passes

    def draw(self, renderer):
        renderer.append(self.name)

    def on_activate(self):
        self.context.log.append(f"{self.name}:activate")

    def on_destroy(self):
        self.context.log.append(f"{self.name}:destroy")


@pytest.fixture
def stack():
    s = StateStack(SimpleNamespace(log=[]))
    for name in ("a", "b", "c"):
        s.register(name, Recorder, name=name)
    s.register("wall", Recorder, name="wall", passes=False)
    s.register("opaque", Recorder, name="opaque", opaque=True)
    return s


def names(stack):
    return [state.name for state in stack.states]


def build(stack, *ids):
    for state_id in ids:
        stack.push(state_id)
    stack.apply_pending_changes()
    stack.context.log.clear()


def test_requests_are_deferred_until_the_end_of_the_loop_call(stack):
    stack.push("a")
    stack.push("b")
    assert stack.is_empty and stack.top is None and stack.has_pending_changes
    stack.update(1 / 60)
    assert names(stack) == ["a", "b"]
    assert not stack.has_pending_changes
    assert stack.top.state_id == "b"
    assert not stack.is_empty


def test_a_state_pushing_during_an_event_is_not_walked_in_that_event(stack):
    class Pusher(Recorder):
        def handle_event(self, event):
            super().handle_event(event)
            self.request_stack_push("b")
            return True

    stack.register("pusher", Pusher, name="pusher")
    build(stack, "a", "pusher")
    stack.handle_event(KeyPressed(Key.A))
    # The walk saw the old stack; the push landed after it.
    assert stack.context.log == ["pusher:event", "a:event", "b:init"]
    assert names(stack) == ["a", "pusher", "b"]


def test_changes_are_applied_in_the_order_asked_for(stack):
    build(stack, "a", "b")
    stack.pop()
    stack.push("c")
    stack.pop()
    stack.push("b")
    stack.handle_event(KeyPressed(Key.A))
    assert names(stack) == ["a", "b"]
    log = stack.context.log
    assert log[2:] == ["b:destroy", "a:activate", "c:init", "c:destroy", "a:activate", "b:init"]


def test_changes_asked_for_during_draw_wait_for_the_next_call(stack):
    class DrawPopper(Recorder):
        def draw(self, renderer):
            super().draw(renderer)
            self.request_stack_pop()

    stack.register("dp", DrawPopper, name="dp")
    build(stack, "a", "dp")
    stack.draw([])
    assert names(stack) == ["a", "dp"]
    stack.update(0.0)
    assert names(stack) == ["a"]


def test_event_and_update_walk_top_down_and_stop_at_the_first_false(stack):
    build(stack, "a", "wall", "b", "c")
    stack.handle_event(KeyPressed(Key.A))
    stack.update(0.1)
    assert stack.context.log == [
        "c:event", "b:event", "wall:event",
        "c:update", "b:update", "wall:update",
    ]


def test_draw_goes_bottom_up_from_the_topmost_opaque_state(stack):
    build(stack, "a", "b")
    drawn = []
    stack.draw(drawn)
    assert drawn == ["a", "b"]
    build(stack, "opaque", "c", "opaque", "b")
    drawn = []
    stack.draw(drawn)
    assert drawn == ["opaque", "b"]
    assert names(stack) == ["a", "b", "opaque", "c", "opaque", "b"]


def test_opaque_is_a_class_attribute_defaulting_to_false():
    assert State.opaque is False

    class Cover(State):
        opaque = True

    s = StateStack()
    s.register("cover", Cover)
    s.register("plain", State)
    s.push("cover")
    s.push("plain")
    s.apply_pending_changes()
    assert [type(x).opaque for x in s.states] == [True, False]


def test_pop_destroys_the_top_then_activates_the_new_top(stack):
    build(stack, "a", "b", "c")
    stack.pop()
    stack.update(0.0)
    assert stack.context.log[-2:] == ["c:destroy", "b:activate"]
    # A push does not call on_activate on anything.
    stack.push("c")
    stack.update(0.0)
    assert "activate" not in " ".join(stack.context.log[-2:])


def test_clear_destroys_every_state_top_down(stack):
    build(stack, "a", "b", "c")
    stack.clear()
    stack.push("b")
    stack.handle_event(KeyPressed(Key.A))
    assert names(stack) == ["b"]
    assert stack.context.log[3:] == ["c:destroy", "b:destroy", "a:destroy", "b:init"]


def test_push_of_an_unknown_id_raises_at_the_request_naming_the_ids(stack):
    with pytest.raises(KeyError) as info:
        stack.push("nope")
    message = str(info.value)
    assert "'nope'" in message
    for known in ("'a'", "'b'", "'c'", "'wall'", "'opaque'"):
        assert known in message
    assert not stack.has_pending_changes
    # From a state too, at the request, not later.
    build(stack, "a")
    with pytest.raises(KeyError, match="nope"):
        stack.top.request_stack_push("nope")


def test_pop_on_an_empty_stack_does_nothing_and_warns(stack, caplog):
    build(stack, "a")
    stack.pop()
    stack.pop()
    with caplog.at_level(logging.WARNING, logger="guikit.states"):
        stack.apply_pending_changes()
    assert stack.is_empty
    assert stack.context.log == ["a:destroy"]
    assert any("empty" in r.getMessage() for r in caplog.records)


def test_a_factory_that_raises_leaves_the_stack_as_before_that_change(stack):
    class Broken(State):
        def __init__(self, stack, context):
            super().__init__(stack, context)
            raise RuntimeError("cannot load level")

    stack.register("broken", Broken)
    build(stack, "a")
    stack.push("b")
    stack.push("broken")
    stack.push("c")
    with pytest.raises(RuntimeError, match="cannot load level"):
        stack.update(0.0)
    # The push before the failure stands; the failed one and those after it do not.
    assert names(stack) == ["a", "b"]
    assert not stack.has_pending_changes


def test_a_state_whose_on_destroy_raises_stays_on_the_stack(stack):
    class Sticky(Recorder):
        def on_destroy(self):
            raise OSError("disk gone")

    stack.register("sticky", Sticky, name="sticky")
    build(stack, "a", "sticky")
    stack.pop()
    with pytest.raises(OSError):
        stack.update(0.0)
    assert names(stack) == ["a", "sticky"]
    build(stack, "b")
    stack.clear()
    with pytest.raises(OSError):
        stack.update(0.0)
    assert names(stack) == ["a", "sticky", "b"]


def test_register_passes_kwargs_and_sets_state_id():
    seen = {}

    class WithParam(State):
        def __init__(self, stack, context, *, level):
            super().__init__(stack, context)
            seen["id_in_init"] = self.state_id
            self.level = level

    s = StateStack(context="ctx")
    s.register("level", WithParam, level=3)
    s.push("level")
    s.apply_pending_changes()
    assert s.top.level == 3
    assert s.top.context == "ctx"
    assert s.top.state_id == "level"
    assert seen["id_in_init"] == "level"
    assert s.registered_ids == ("level",)


def test_a_plain_function_can_be_a_factory():
    def make(stack, context, colour):
        state = State(stack, context)
        state.colour = colour
        return state

    s = StateStack()
    s.register("f", make, colour="red")
    s.push("f")
    s.apply_pending_changes()
    assert s.top.colour == "red"
    assert s.top.state_id == "f"


def test_bad_factories_are_refused():
    s = StateStack()
    with pytest.raises(TypeError, match="'x'"):
        s.register("x", 42)
    s.register("not_a_state", lambda stack, context: object())
    s.push("not_a_state")
    with pytest.raises(TypeError, match="not_a_state"):
        s.apply_pending_changes()
    assert s.is_empty


def test_states_tuple_is_a_snapshot(stack):
    build(stack, "a")
    snapshot = stack.states
    assert isinstance(snapshot, tuple)
    build(stack, "b")
    assert len(snapshot) == 1
    assert len(stack.states) == 2


def test_the_stack_frees_its_states_without_the_cycle_collector():
    s = StateStack()
    s.register("plain", State)
    s.push("plain")
    s.apply_pending_changes()
    state_ref = weakref.ref(s.top)
    stack_ref = weakref.ref(s)
    gc.disable()
    try:
        del s
        assert stack_ref() is None
        assert state_ref() is None
    finally:
        gc.enable()


def test_a_state_outliving_its_stack_says_so():
    s = StateStack()
    s.register("plain", State)
    s.push("plain")
    s.apply_pending_changes()
    state = s.top
    del s
    gc.collect()
    with pytest.raises(RuntimeError, match="no longer exists"):
        state.request_stack_pop()


def test_default_state_lets_everything_through():
    s = StateStack()
    s.register("plain", State)
    s.register("rec", Recorder, name="r")
    s.context = SimpleNamespace(log=[])
    s.push("rec")
    s.push("plain")
    s.apply_pending_changes()
    s.handle_event(KeyPressed(Key.A))
    s.update(0.5)
    assert s.context.log == ["r:init", "r:event", "r:update"]


def test_close_destroys_everything_at_once_even_past_a_failure(stack, caplog):
    class Sticky(Recorder):
        def on_destroy(self):
            super().on_destroy()
            raise OSError("disk gone")

    stack.register("sticky", Sticky, name="sticky")
    build(stack, "a", "sticky", "b")
    stack.push("c")
    with caplog.at_level(logging.ERROR, logger="guikit.states"):
        stack.close()
    assert stack.is_empty and not stack.has_pending_changes
    assert stack.context.log == ["b:destroy", "sticky:destroy", "a:destroy"]
    assert any("sticky" in r.getMessage() for r in caplog.records)
