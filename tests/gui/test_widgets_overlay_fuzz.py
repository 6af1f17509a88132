"""Stateful property tests: random trees with Dropdowns, Tabs and Dialogs under random events.

Invariants after every event: while a modal popup was open before an event, the tree
below keeps its focus and gets no clicks; a dropdown is open exactly when its list is in
the layer; each dialog answered at most once per opening; every root (the tree and each
popup) holds at most one selected widget; and dropping everything frees it with the cycle
collector off (no reference cycles through the popups).
"""

from __future__ import annotations

import gc
import math
import weakref

from hypothesis import HealthCheck, settings
from hypothesis import strategies as st
from hypothesis.stateful import RuleBasedStateMachine, initialize, invariant, rule

from guikit import Button, Container, Dialog, Dropdown, Tabs, VBox
from guikit.events import (
    ControllerButton,
    ControllerButtonPressed,
    ControllerButtonReleased,
    Key,
    KeyMod,
    KeyPressed,
    KeyReleased,
    MouseButtonPressed,
    MouseButtonReleased,
    MouseMoved,
    MouseWheel,
    Resized,
    TextTyped,
)

KEYS = [Key.UP, Key.DOWN, Key.LEFT, Key.RIGHT, Key.RETURN, Key.SPACE, Key.TAB, Key.ESCAPE,
        Key.Q, Key.E, Key.HOME, Key.END, Key.PAGEDOWN]
PAD = [ControllerButton.A, ControllerButton.B, ControllerButton.DPAD_UP,
       ControllerButton.DPAD_DOWN, ControllerButton.LEFT_SHOULDER,
       ControllerButton.RIGHT_SHOULDER]
COORD = st.one_of(st.floats(-50, 900, allow_nan=False),
                  st.sampled_from([math.inf, -math.inf, math.nan]))
EVENTS = st.one_of(
    st.builds(KeyPressed, st.sampled_from(KEYS), st.sampled_from([0, KeyMod.LSHIFT]),
              st.booleans()),
    st.builds(KeyReleased, st.sampled_from(KEYS), st.sampled_from([0, KeyMod.LSHIFT])),
    st.builds(ControllerButtonPressed, st.sampled_from(PAD), st.just(0), st.booleans()),
    st.builds(ControllerButtonReleased, st.sampled_from(PAD)),
    st.builds(MouseMoved, COORD, COORD),
    st.builds(MouseButtonPressed, COORD, COORD, st.sampled_from([1, 3])),
    st.builds(MouseButtonReleased, COORD, COORD, st.sampled_from([1, 3])),
    st.builds(MouseWheel, st.floats(-3, 3), st.floats(-3, 3)),
    st.builds(TextTyped, st.text(max_size=2)),
    st.builds(Resized, st.integers(0, 3000), st.integers(0, 3000)),
)


def walk(node):
    yield node
    if isinstance(node, Container):
        for child in node.children:
            yield from walk(child)


class OverlayTrees(RuleBasedStateMachine):
    @initialize()
    def start(self) -> None:
        self.root = VBox(anchor="center", spacing=4)
        self.root.handle_event(Resized(800, 600))
        self.clicks = 0
        self.dropdowns: list[Dropdown] = []
        self.dialogs: list[tuple[Dialog, list[str]]] = []

    def _click(self) -> None:
        self.clicks += 1

    def containers(self):
        return [n for n in walk(self.root) if isinstance(n, Container)]

    @rule(data=st.data(), what=st.sampled_from(["button", "dropdown", "tabs"]))
    def pack(self, data, what) -> None:
        if len(list(walk(self.root))) > 30:
            return
        parent = data.draw(st.sampled_from(self.containers()))
        if what == "button":
            child = Button("B", on_click=self._click)
        elif what == "dropdown":
            child = Dropdown([f"o{n}" for n in range(data.draw(st.integers(1, 12)))])
            self.dropdowns.append(child)
        else:
            pages = []
            for n in range(data.draw(st.integers(1, 3))):
                page = VBox()
                page.pack(Button(f"p{n}", on_click=self._click))
                if data.draw(st.booleans()):
                    dropdown = page.pack(Dropdown(["a", "b", "c"]))
                    self.dropdowns.append(dropdown)
                pages.append((f"T{n}", page))
            child = Tabs(pages)
        parent.pack(child)

    @rule(data=st.data(), enabled=st.booleans())
    def toggle_enabled(self, data, enabled) -> None:
        nodes = list(walk(self.root))[1:]
        if nodes:
            data.draw(st.sampled_from(nodes)).enabled = enabled

    @rule(count=st.integers(1, 3))
    def open_dialog(self, count) -> None:
        answers: list[str] = []
        dialog = Dialog("T", "Some text", [f"b{n}" for n in range(count)],
                        on_choice=answers.append)
        dialog.open(over=self.root)
        self.dialogs.append((dialog, answers))

    @rule(data=st.data())
    def open_a_dropdown(self, data) -> None:
        if self.dropdowns:
            data.draw(st.sampled_from(self.dropdowns)).open()

    @rule(events=st.lists(EVENTS, max_size=8))
    def send(self, events) -> None:
        layer = self.root.popups
        for event in events:
            modal = layer.has_modal
            focused, clicks = self.root.focused, self.clicks
            opened = [d for d in self.dropdowns if d.is_open]
            assert isinstance(self.root.handle_event(event), bool)
            if modal and not isinstance(event, Resized):
                assert self.root.focused is focused, "focus moved under a modal popup"
                if not opened:
                    assert self.clicks == clicks, "a click reached the tree under a dialog"

    @invariant()
    def consistent(self) -> None:
        layer = self.root.popups
        contents = [popup.content for popup in layer.popups]
        for dropdown in self.dropdowns:
            if dropdown.is_open:  # in its own root's layer (a hidden tab's page is one)
                own = [popup.content for popup in dropdown.root.popups.popups]
                assert dropdown._popup.content in own
        for dialog, answers in self.dialogs:
            assert dialog.is_open == (dialog in contents)
            assert len(answers) <= 1
            if answers:
                assert not dialog.is_open and dialog.choice == answers[0]
        for tree in [self.root, *contents]:
            selected = [n for n in walk(tree) if not isinstance(n, Container) and n.is_selected]
            assert len(selected) <= 1
            assert selected == ([] if tree.focused is None else [tree.focused])

    def teardown(self) -> None:
        if not hasattr(self, "root"):
            return
        gc.collect()
        gc.disable()
        try:
            contents = [popup.content for popup in self.root.popups.popups]
            refs = [weakref.ref(node) for tree in [self.root, *contents] for node in walk(tree)]
            refs += [weakref.ref(dialog) for dialog, _ in self.dialogs]
            refs += [weakref.ref(dropdown) for dropdown in self.dropdowns]
            del self.root, self.dialogs, self.dropdowns, contents
            assert [ref() for ref in refs if ref() is not None] == [], "a reference cycle"
        finally:
            gc.enable()


OverlayTrees.TestCase.settings = settings(
    max_examples=40, stateful_step_count=20, deadline=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much],
)
test_overlay_trees = OverlayTrees.TestCase
