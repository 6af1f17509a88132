"""Stateful property tests of widget trees: random building, editing and events (issue 14).

GUIKIT_FUZZ_LONG=1 runs many more and longer examples.

Invariants after every step: each container's selected index is valid or None; the
selected child of a container is the only selected one of its children; exactly the
focus path is selected, so a root holds at most one selected widget, and it holds one
whenever anything in it can take focus; active widgets are selected; a button's state
follows its flags; every child's weak parent is its container; and dropping the tree
frees it with the cycle collector off (no reference cycles).
"""

from __future__ import annotations

import gc
import math
import os
import weakref

from hypothesis import HealthCheck, settings
from hypothesis import strategies as st
from hypothesis.stateful import RuleBasedStateMachine, initialize, invariant, precondition, rule

from guikit import (
    Button,
    ButtonState,
    Checkbox,
    Container,
    Grid,
    HBox,
    Label,
    ListView,
    Panel,
    ProgressBar,
    ScrollView,
    Selector,
    Slider,
    VBox,
)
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
    TextInput,
)
from guikit.gui.container import _can_take_focus

LONG = bool(os.environ.get("GUIKIT_FUZZ_LONG"))
KEYS = [Key.UP, Key.DOWN, Key.LEFT, Key.RIGHT, Key.W, Key.S, Key.RETURN, Key.SPACE, Key.TAB,
        Key.ESCAPE, Key.A]
PAD = [ControllerButton.A, ControllerButton.B, ControllerButton.DPAD_UP,
       ControllerButton.DPAD_DOWN, ControllerButton.DPAD_LEFT, ControllerButton.DPAD_RIGHT]
COORD = st.floats(-50, 700, allow_nan=False)
EXTREME = st.one_of(COORD, st.sampled_from([math.inf, -math.inf, math.nan, 1e308, -1e308]))
EVENTS = st.one_of(
    st.builds(KeyPressed, st.sampled_from(KEYS), st.sampled_from([0, KeyMod.LSHIFT]),
              st.booleans()),
    st.builds(KeyReleased, st.sampled_from(KEYS), st.sampled_from([0, KeyMod.LSHIFT])),
    st.builds(ControllerButtonPressed, st.sampled_from(PAD), st.just(0), st.booleans()),
    st.builds(ControllerButtonReleased, st.sampled_from(PAD)),
    st.builds(MouseMoved, EXTREME, EXTREME),
    st.builds(MouseButtonPressed, EXTREME, EXTREME, st.sampled_from([1, 3])),
    st.builds(MouseButtonReleased, EXTREME, EXTREME, st.sampled_from([1, 3])),
    st.builds(MouseWheel, st.floats(-3, 3), st.floats(-3, 3)),
    st.builds(TextInput, st.text(max_size=3)),
    st.builds(Resized, st.integers(0, 20000), st.integers(0, 20000)),
)
CONTAINERS = [Container, VBox, HBox, lambda: Grid(2, spacing=3), lambda: Panel("P")]
NUMBER = st.floats(-1e6, 1e6, allow_nan=False)
WIDGETS = {
    # The widget set, each with random settings (values outside the range included).
    "slider": lambda data: Slider(0.0, data.draw(st.sampled_from([1.0, 10.0, 1e-9])),
                                  data.draw(NUMBER), step=data.draw(st.sampled_from([0, 0.1, 5]))),
    "checkbox": lambda data: Checkbox(data.draw(st.text(max_size=5)), data.draw(st.booleans())),
    "selector": lambda data: Selector(data.draw(st.lists(st.text(max_size=4), min_size=1,
                                                         max_size=4)),
                                      wrap=data.draw(st.booleans())),
    "progress": lambda data: ProgressBar(data.draw(st.floats(0, 1)),
                                         show_text=data.draw(st.booleans())),
}


def walk(node):
    yield node
    if isinstance(node, Container):
        for child in node.children:
            yield from walk(child)


class WidgetTrees(RuleBasedStateMachine):
    """Random trees of containers, buttons and labels, driven by random events."""

    @initialize(kind=st.sampled_from(range(len(CONTAINERS))))
    def start(self, kind: int) -> None:
        self.root = CONTAINERS[kind]()
        self.loose: list = []
        self.clicks = 0
        self.unfocused = False

    def nodes(self):
        return list(walk(self.root))

    def containers(self):
        return [n for n in self.nodes() if isinstance(n, Container)]

    def widgets(self):
        return [n for n in self.nodes() if n is not self.root]

    def _click(self) -> None:
        self.clicks += 1

    @rule(data=st.data(), what=st.sampled_from(["button", "toggle", "label", "box", "slider",
                                                "checkbox", "selector", "progress", "scroll",
                                                "list"]))
    def pack(self, data, what) -> None:
        parent = data.draw(st.sampled_from(
            [c for c in self.containers() if not isinstance(c, ScrollView)]))
        if len(self.nodes()) > 40:
            return
        if what in WIDGETS:
            child = WIDGETS[what](data)
            child.tooltip = data.draw(st.sampled_from(["", "tip"]))
        elif what == "scroll":
            content = VBox()
            content.pack(Button("in view", size=(40, 90)))
            child = ScrollView(content, size=data.draw(st.sampled_from([(0, 0), (60, 50)])))
        elif what == "list":
            child = ListView(range(data.draw(st.sampled_from([0, 3, 100_000]))), row_height=12,
                             size=data.draw(st.sampled_from([None, (0, 0), (80, 40)])))
        elif what == "box":
            child = CONTAINERS[data.draw(st.integers(0, len(CONTAINERS) - 1))]()
        elif what == "label":
            child = Label(data.draw(st.text(max_size=5)))
        else:
            size = data.draw(st.sampled_from([None, (40, 20), (0, 0), (300, 80)]))
            child = Button(data.draw(st.text(max_size=6)), toggle=what == "toggle",
                           size=size, position=(data.draw(COORD), data.draw(COORD)))
            child.on_click = self._click
        parent.pack(child)

    @rule(data=st.data())
    def pack_loose(self, data) -> None:
        if self.loose:
            child = self.loose.pop()
            data.draw(st.sampled_from(
                [c for c in self.containers() if not isinstance(c, ScrollView)])).pack(child)

    @precondition(lambda self: len(self.nodes()) > 1)
    @rule(data=st.data())
    def remove(self, data) -> None:
        child = data.draw(st.sampled_from(
            [w for w in self.widgets() if not isinstance(w.parent, ScrollView)]))
        child.parent.remove(child)
        self.loose.append(child)

    @precondition(lambda self: len(self.nodes()) > 1)
    @rule(data=st.data(), flag=st.sampled_from(["visible", "enabled", "toggle"]),
          value=st.booleans())
    def set_flag(self, data, flag, value) -> None:
        widget = data.draw(st.sampled_from(self.widgets()))
        if flag == "toggle" and not isinstance(widget, Button):
            return
        setattr(widget, flag, value)

    @precondition(lambda self: len(self.nodes()) > 1)
    @rule(data=st.data(), how=st.sampled_from(["activate", "deactivate", "select", "deselect",
                                                "grab_focus", "text"]))
    def poke(self, data, how) -> None:
        widget = data.draw(st.sampled_from(self.widgets()))
        if isinstance(widget, Container):
            if how == "select" and len(widget):
                widget.select(data.draw(st.integers(0, len(widget) - 1)))
            elif how == "activate":
                getattr(widget, data.draw(st.sampled_from(["select_next", "select_previous"])))()
            return
        if how == "text":
            if hasattr(widget, "text"):
                widget.text = data.draw(st.text(max_size=8))
        else:
            if how == "deselect" and widget is self.root.focused:
                self.unfocused = True  # by API, the only focusable may leave none focused
            getattr(widget, how)()

    @rule(events=st.lists(EVENTS, max_size=6))
    def send(self, events) -> None:
        for event in events:
            assert isinstance(self.root.handle_event(event), bool)

    @rule()
    def lay_out(self) -> None:
        self.root.layout()
        for node in self.nodes():
            width, height = node.size
            assert width >= 0 and height >= 0

    @invariant()
    def tree_is_consistent(self) -> None:
        if self.root.focused is not None:
            self.unfocused = False
        for tree in [self.root, *self.loose]:
            self.check_tree(tree)

    def check_tree(self, root) -> None:
        selected_leaves = []
        for node in walk(root):
            if isinstance(node, Container):
                index = node.selected_index
                assert index is None or 0 <= index < len(node)
                for i, child in enumerate(node.children):
                    assert child.parent is node
                    assert child.is_selected == (i == index), (node, child)
                on_path = node.parent is None or node.is_selected
                if not on_path:
                    assert index is None, "a container off the focus path selects nothing"
                elif index is None and node.visible and node.enabled and not (
                        node is self.root and self.unfocused):
                    assert not any(_can_take_focus(c) for c in node.children), \
                        "something could take focus but nothing has it"
            else:
                if node.is_selected:
                    selected_leaves.append(node)
                if node.is_active and node.parent is not None:
                    assert node.is_selected, "an active widget is the selected one"
                if isinstance(node, Button):
                    expected = (ButtonState.PRESSED if node.is_active and node.toggle else
                                ButtonState.SELECTED if node.is_selected else ButtonState.NORMAL)
                    assert node.state is expected
        if isinstance(root, Container):
            assert len(selected_leaves) <= 1
            assert selected_leaves == ([] if root.focused is None else [root.focused])

    def teardown(self) -> None:
        if not hasattr(self, "root"):
            return
        gc.collect()
        gc.disable()
        try:
            refs = [weakref.ref(node) for tree in [self.root, *self.loose] for node in walk(tree)]
            del self.root, self.loose
            assert [ref() for ref in refs if ref() is not None] == [], "a reference cycle"
        finally:
            gc.enable()


WidgetTrees.TestCase.settings = settings(
    max_examples=400 if LONG else 60, stateful_step_count=60 if LONG else 25, deadline=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much],
)
test_widget_trees = WidgetTrees.TestCase
