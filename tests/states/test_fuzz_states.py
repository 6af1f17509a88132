"""The StateStack under random push, pop and clear, asked for from outside its loop and from
inside it (a state's handle_event, update, draw, constructor, on_destroy and on_activate),
checked against a model of the deferred-change rules after every step.

Invariants: the stack's ids match the model's; every state built is destroyed at most
once and only when it leaves the stack; on_activate runs on the state a pop uncovers;
and with the cycle collector off, a state that left the stack is freed at once (the
state holds its stack only weakly).
"""

from __future__ import annotations

import gc
import weakref

from fuzz_support import fuzz_examples
from hypothesis import settings
from hypothesis import strategies as st
from hypothesis.stateful import RuleBasedStateMachine, invariant, rule

from guikit.states import State, StateStack

IDS = ("plain", "pushes_on_build", "pushes_on_destroy", "pops_on_activate")
REQUEST = st.one_of(st.tuples(st.just("push"), st.sampled_from(IDS)),
                    st.just(("pop", None)), st.just(("clear", None)))
REQUESTS = st.lists(REQUEST, max_size=4)


class Probe(State):
    """A state that records what happens to it and makes the requests it is given."""

    journal: list[tuple[str, int]]  # set on the class per machine run

    def __init__(self, stack, context):
        super().__init__(stack, context)
        self.serial = context.next_serial()
        self.destroyed = False
        self.script: list[tuple[str, str | None]] = []
        context.log.append(("build", self.serial, self.state_id))
        if self.state_id == "pushes_on_build":
            self.request_stack_push("plain")

    def perform(self, requests):
        for kind, state_id in requests:
            if kind == "push":
                self.request_stack_push(state_id)
            elif kind == "pop":
                self.request_stack_pop()
            else:
                self.request_state_clear()

    def handle_event(self, event):
        requests, consume = event
        self.perform(requests)
        return not consume

    def update(self, dt):
        self.perform(self.script)
        self.script = []
        return True

    def draw(self, renderer):
        self.perform(renderer)

    def on_activate(self):
        self.context.log.append(("activate", self.serial, self.state_id))
        if self.state_id == "pops_on_activate":
            self.request_stack_pop()

    def on_destroy(self):
        assert not self.destroyed, f"state {self.serial} destroyed twice"
        self.destroyed = True
        self.context.log.append(("destroy", self.serial, self.state_id))
        if self.state_id == "pushes_on_destroy":
            self.request_stack_push("plain")


class Context:
    def __init__(self):
        self.log: list[tuple[str, int, str]] = []
        self._serial = 0

    def next_serial(self):
        self._serial += 1
        return self._serial


class Model:
    """The deferred-change rules, on plain lists: what the stack must end up holding."""

    def __init__(self):
        self.ids: list[str] = []
        self.pending: list[tuple[str, str | None]] = []

    def apply(self):
        pending, self.pending = self.pending, []
        later: list[tuple[str, str | None]] = []
        for kind, state_id in pending:
            if kind == "push":
                self.ids.append(state_id)
                if state_id == "pushes_on_build":
                    later.append(("push", "plain"))
            elif kind == "pop":
                if self.ids:
                    gone = self.ids.pop()
                    if gone == "pushes_on_destroy":
                        later.append(("push", "plain"))
                    if self.ids and self.ids[-1] == "pops_on_activate":
                        later.append(("pop", None))
            else:
                for gone in reversed(self.ids):
                    if gone == "pushes_on_destroy":
                        later.append(("push", "plain"))
                self.ids = []
        self.pending = later


class StackMachine(RuleBasedStateMachine):
    def __init__(self):
        super().__init__()
        gc.disable()
        self.context = Context()
        self.stack = StateStack(self.context)
        for state_id in IDS:
            self.stack.register(state_id, Probe)
        self.model = Model()
        self.freed_checks: list[weakref.ref] = []

    def teardown(self):
        self.stack.close()
        gc.enable()

    # ----------------------------------------------------- outside the loop
    @rule(state_id=st.sampled_from(IDS))
    def push_from_outside(self, state_id):
        self.stack.push(state_id)
        self.model.pending.append(("push", state_id))

    @rule()
    def pop_from_outside(self):
        self.stack.pop()
        self.model.pending.append(("pop", None))

    @rule()
    def clear_from_outside(self):
        self.stack.clear()
        self.model.pending.append(("clear", None))

    @rule()
    def apply(self):
        self._apply(self.stack.apply_pending_changes)

    # ------------------------------------------------------ inside the loop
    @rule(requests=REQUESTS, consume=st.booleans())
    def event_handled_by_the_top_state(self, requests, consume):
        # Every state the walk reaches makes the requests: the top one, and those below
        # it while the ones above let the event through.
        walked = self._walk(consume)
        self.model.pending += requests * walked
        self._apply(lambda: self.stack.handle_event((requests, consume)))

    @rule(requests=REQUESTS)
    def update_of_the_top_state(self, requests):
        top = self.stack.top
        if top is not None:
            top.script = list(requests)
            self.model.pending += requests
        self._apply(lambda: self.stack.update(1 / 60))

    @rule(requests=REQUESTS)
    def draw_requests_wait_for_the_next_apply(self, requests):
        drawn = self._drawn_count()
        before = [state.state_id for state in self.stack.states]
        self.stack.draw(requests)
        assert [state.state_id for state in self.stack.states] == before
        self.model.pending += requests * drawn

    # ---------------------------------------------------------------- checks
    def _walk(self, consume):
        return min(1, len(self.stack.states)) if consume else len(self.stack.states)

    def _drawn_count(self):
        states = self.stack.states
        first = max((i for i, s in enumerate(states) if s.opaque), default=0)
        return len(states[first:])

    def _apply(self, action):
        leaving = {id(state): weakref.ref(state) for state in self.stack.states}
        action()
        self.model.apply()
        staying = {id(state) for state in self.stack.states}
        self.freed_checks += [ref for key, ref in leaving.items() if key not in staying]

    @invariant()
    def the_stack_matches_the_model(self):
        assert [state.state_id for state in self.stack.states] == self.model.ids
        assert self.stack.has_pending_changes == bool(self.model.pending)

    @invariant()
    def states_are_destroyed_once_and_only_off_the_stack(self):
        for state in self.stack.states:
            assert not state.destroyed
        destroyed = [serial for kind, serial, _ in self.context.log if kind == "destroy"]
        assert len(destroyed) == len(set(destroyed))

    @invariant()
    def a_state_that_left_is_freed_without_the_cycle_collector(self):
        for ref in self.freed_checks:
            assert ref() is None, f"state {ref()!r} outlived its removal (a reference cycle)"
        self.freed_checks = []


StackMachine.TestCase.settings = settings(max_examples=fuzz_examples(60),
                                          stateful_step_count=30, deadline=None,
                                          database=None)
TestStateStackUnderRandomChanges = StackMachine.TestCase


def test_the_state_a_pop_uncovers_is_activated_once():
    context = Context()
    stack = StateStack(context)
    for state_id in IDS:
        stack.register(state_id, Probe)
    stack.push("plain")
    stack.push("plain")
    stack.apply_pending_changes()
    first = stack.states[0].serial
    stack.pop()
    stack.apply_pending_changes()
    assert [entry for entry in context.log if entry[0] == "activate"] == [
        ("activate", first, "plain")]
    stack.close()
