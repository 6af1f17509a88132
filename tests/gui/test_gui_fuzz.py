"""Stateful property tests of widget trees: random building, editing and events (issue 14).

Every widget of the widget set is packed (Button, Label, Slider, Checkbox, Selector,
ProgressBar, Image, Dropdown, Tabs, TextInput, ScrollView, ListView, the containers and
Panel), Dialogs are opened over the tree and closed. `pytest --fuzz-long` (or
GUIKIT_FUZZ_LONG=1) runs many more and longer examples.

Invariants after every step: each container's selected index is valid or None; the
selected child of a container is the only selected one of its children; exactly the
focus path is selected, so a root holds at most one selected widget, and it holds one
whenever anything in it can take focus; active widgets are selected; a button's state
follows its flags; every child's weak parent is its container; and dropping the tree
frees it with the cycle collector off (no reference cycles). Each widget keeps its own
promise: a Slider's value in range and on its grid, a Selector's, Dropdown's and Tabs'
index valid, a TextInput's caret and selection within its one-line text and its
max_length held, a ListView's children only its visible rows, a ProgressBar in 0..1; a
Dropdown is open exactly when its list is in its root's popup layer, a Dialog exactly
while it is in the tree's layer, and it answers at most once.
"""

from __future__ import annotations

import gc
import math
import weakref

import numpy as np
from fuzz_support import fuzz_scale
from hypothesis import HealthCheck, settings
from hypothesis import strategies as st
from hypothesis.stateful import RuleBasedStateMachine, initialize, invariant, precondition, rule

from guikit import (
    Button,
    ButtonState,
    Checkbox,
    Container,
    Dialog,
    Dropdown,
    Grid,
    HBox,
    Image,
    Label,
    ListView,
    Panel,
    ProgressBar,
    RichText,
    ScrollView,
    Selector,
    Slider,
    Tabs,
    TextInput,
    VBox,
    Window,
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
    TextEditing,
    TextTyped,
)
from guikit.gui import CATALOG
from guikit.gui.container import _can_take_focus
from guikit.resources import Picture

LONG = fuzz_scale() > 1
KEYS = [Key.UP, Key.DOWN, Key.LEFT, Key.RIGHT, Key.W, Key.S, Key.RETURN, Key.SPACE, Key.TAB,
        Key.ESCAPE, Key.A, Key.HOME, Key.END, Key.PAGEDOWN, Key.BACKSPACE, Key.DELETE, Key.Q,
        Key.E, Key.V]
PAD = [ControllerButton.A, ControllerButton.B, ControllerButton.DPAD_UP,
       ControllerButton.DPAD_DOWN, ControllerButton.DPAD_LEFT, ControllerButton.DPAD_RIGHT]
COORD = st.floats(-50, 700, allow_nan=False)
EXTREME = st.one_of(COORD, st.sampled_from([math.inf, -math.inf, math.nan, 1e308, -1e308]))
EVENTS = st.one_of(
    st.builds(KeyPressed, st.sampled_from(KEYS),
              st.sampled_from([0, KeyMod.LSHIFT, KeyMod.LCTRL]), st.booleans()),
    st.builds(KeyReleased, st.sampled_from(KEYS), st.sampled_from([0, KeyMod.LSHIFT])),
    st.builds(ControllerButtonPressed, st.sampled_from(PAD), st.just(0), st.booleans()),
    st.builds(ControllerButtonReleased, st.sampled_from(PAD)),
    st.builds(MouseMoved, EXTREME, EXTREME),
    st.builds(MouseButtonPressed, EXTREME, EXTREME, st.sampled_from([1, 3])),
    st.builds(MouseButtonReleased, EXTREME, EXTREME, st.sampled_from([1, 3])),
    st.builds(MouseWheel, st.floats(-3, 3), st.floats(-3, 3)),
    st.builds(TextTyped, st.text(max_size=3)),
    st.builds(TextEditing, st.text(max_size=3), st.integers(-2, 5), st.integers(-2, 5)),
    st.builds(Resized, st.integers(0, 20000), st.integers(0, 20000)),
)
CONTAINERS = [Container, VBox, HBox, lambda: Grid(2, spacing=3), lambda: Panel("P")]
NUMBER = st.floats(-1e6, 1e6, allow_nan=False)
RANDOM = {
    # Widgets with random settings (values outside the range included); the rest of the
    # catalog is packed as its typical instance.
    "Slider": lambda data: Slider(0.0, data.draw(st.sampled_from([1.0, 10.0, 1e-9])),
                                  data.draw(NUMBER), step=data.draw(st.sampled_from([0, 0.1, 5]))),
    "Checkbox": lambda data: Checkbox(data.draw(st.text(max_size=5)), data.draw(st.booleans())),
    "Selector": lambda data: Selector(data.draw(st.lists(st.text(max_size=4), min_size=1,
                                                         max_size=4)),
                                      wrap=data.draw(st.booleans())),
    "ProgressBar": lambda data: ProgressBar(data.draw(st.floats(0, 1)),
                                         show_text=data.draw(st.booleans())),
    "Image": lambda data: Image(PICTURE, size=data.draw(st.sampled_from([None, (0, 0), (30, 9)])),
                                scale_mode=data.draw(st.sampled_from(["fit", "fill", "stretch"]))),
    "Dropdown": lambda data: Dropdown([f"o{n}" for n in range(data.draw(st.integers(1, 12)))],
                                      data.draw(st.integers(0, 0))),
    "TextInput": lambda data: text_input(data.draw(st.text(max_size=6)),
                                          data.draw(st.sampled_from([None, 0, 3, 8]))),
    "ListView": lambda data: ListView(range(data.draw(st.sampled_from([0, 3, 100_000]))),
                                  row_height=data.draw(st.sampled_from([12, 1, 300])),
                                  size=data.draw(st.sampled_from([None, (0, 0), (80, 40)]))),
}
BUILT_HERE = {"Button", "Label", "ScrollView", "Tabs", "Dialog", *(
    name for name, entry in CATALOG.items() if entry.family == "layout" and name != "Spacer")}
"""Catalog widgets the rules below build themselves (buttons, labels, boxes, scroll views,
tabs, dialogs); every other exported widget is packed through WIDGETS."""
WIDGETS = {name: RANDOM.get(name, lambda _data, entry=entry: entry.make())
           for name, entry in CATALOG.items() if name not in BUILT_HERE}
PICTURE = Picture(np.full((6, 10, 4), 200, np.uint8), name="fuzz")
FOCUS_INDEX = Container.selected_index.fget
"""A container's focused child (Tabs' own `selected_index` is the selected tab)."""
SEALED = (ScrollView, Tabs, RichText, Window)
"""Containers that keep their own children (a RichText its links): nothing is packed into or
removed from them."""


def test_the_fuzz_packs_every_exported_widget():
    assert set(CATALOG) == set(WIDGETS) | BUILT_HERE, "a widget the fuzz never builds"
    assert set(RANDOM) <= set(WIDGETS)


def text_input(text: str, max_length: int | None) -> TextInput:
    return TextInput(text if max_length is None else text[:max_length], max_length=max_length,
                     placeholder="name")


def walk(node):
    yield node
    if isinstance(node, Container):
        for child in node.children:
            yield from walk(child)


class WidgetTrees(RuleBasedStateMachine):
    """Random trees of every widget, edited through the API and driven by random events."""

    @initialize(kind=st.sampled_from(range(len(CONTAINERS))))
    def start(self, kind: int) -> None:
        self.root = CONTAINERS[kind]()
        self.loose: list = []
        self.clicks = 0
        self.unfocused = False
        self.made = weakref.WeakSet([self.root])  # what the test built (not widgets' insides)
        self.dialogs: list[tuple[Dialog, list[str]]] = []

    def nodes(self):
        return list(walk(self.root))

    def containers(self):
        return [n for n in self.nodes()
                if isinstance(n, Container) and not isinstance(n, SEALED) and n in self.made]

    def widgets(self):
        """What the test packed and may edit or remove: not a sealed container's own parts."""
        return [n for n in self.nodes() if n is not self.root and n in self.made
                and not isinstance(n.parent, SEALED)]

    def _click(self) -> None:
        self.clicks += 1

    def _page(self, data) -> Container:
        page = data.draw(st.sampled_from(CONTAINERS))()
        self.made.add(page)
        if data.draw(st.booleans()):
            button = page.pack(Button("in", size=(40, data.draw(st.sampled_from([10, 90])))))
            button.on_click = self._click
            self.made.add(button)
        return page

    @rule(data=st.data(), what=st.sampled_from(["button", "toggle", "label", "box", *WIDGETS,
                                                "scroll", "tabs"]))
    def pack(self, data, what) -> None:
        parent = data.draw(st.sampled_from(self.containers()))
        if len(self.nodes()) > 40:
            return
        if what in WIDGETS:
            child = WIDGETS[what](data)
            child.tooltip = data.draw(st.sampled_from(["", "tip"]))
        elif what == "scroll":
            child = ScrollView(self._page(data),
                               size=data.draw(st.sampled_from([(0, 0), (60, 50)])))
        elif what == "tabs":
            child = Tabs([(f"T{n}", self._page(data)) for n in range(data.draw(st.integers(1, 3)))])
        elif what == "box":
            child = CONTAINERS[data.draw(st.integers(0, len(CONTAINERS) - 1))]()
        elif what == "label":
            child = Label(data.draw(st.text(max_size=5)))
        else:
            size = data.draw(st.sampled_from([None, (40, 20), (0, 0), (300, 80)]))
            child = Button(data.draw(st.text(max_size=6)), toggle=what == "toggle",
                           size=size, position=(data.draw(COORD), data.draw(COORD)))
            child.on_click = self._click
        self.made.add(child)
        parent.pack(child)

    @rule(data=st.data())
    def pack_loose(self, data) -> None:
        if self.loose:
            child = self.loose.pop()
            data.draw(st.sampled_from(self.containers())).pack(child)

    @precondition(lambda self: len(self.nodes()) > 1)
    @rule(data=st.data())
    def remove(self, data) -> None:
        widgets = self.widgets()
        if widgets:
            child = data.draw(st.sampled_from(widgets))
            child.parent.remove(child)
            self.loose.append(child)

    @precondition(lambda self: len(self.nodes()) > 1)
    @rule(data=st.data(), flag=st.sampled_from(["visible", "enabled", "toggle"]),
          value=st.booleans())
    def set_flag(self, data, flag, value) -> None:
        widgets = self.widgets()
        if not widgets:
            return
        widget = data.draw(st.sampled_from(widgets))
        if flag == "toggle" and not isinstance(widget, Button):
            return
        setattr(widget, flag, value)

    @precondition(lambda self: len(self.nodes()) > 1)
    @rule(data=st.data(), how=st.sampled_from(["activate", "deactivate", "select", "deselect",
                                                "grab_focus", "text", "value"]))
    def poke(self, data, how) -> None:
        widgets = self.widgets()
        if not widgets:
            return
        widget = data.draw(st.sampled_from(widgets))
        if isinstance(widget, SEALED) and how not in ("value", "grab_focus"):
            return  # a ScrollView or Tabs is worked through its own API and events
        if isinstance(widget, Container) and not isinstance(widget, SEALED):
            if how == "select" and len(widget):
                widget.select(data.draw(st.integers(0, len(widget) - 1)))
            elif how == "activate":
                getattr(widget, data.draw(st.sampled_from(["select_next", "select_previous"])))()
            return
        if how == "text":
            if hasattr(widget, "text"):
                widget.text = data.draw(st.text(max_size=8))
        elif how == "value":
            self.set_value(data, widget)
        else:
            if how == "deselect" and widget is self.root.focused:
                self.unfocused = True  # by API, the only focusable may leave none focused
            getattr(widget, how)()

    def set_value(self, data, widget) -> None:
        """The widget's own setters, with values in and out of range."""
        if isinstance(widget, Slider | ProgressBar):
            widget.value = data.draw(NUMBER)
        elif isinstance(widget, Selector | Dropdown):
            widget.index = data.draw(st.integers(0, len(widget.options) - 1))
        elif isinstance(widget, Tabs):
            widget.selected_index = data.draw(st.integers(0, len(widget.pages) - 1))
        elif isinstance(widget, TextInput):
            widget.max_length = data.draw(st.sampled_from([None, 0, 2, 5]))
        elif isinstance(widget, ListView):
            count = len(widget.items)
            if data.draw(st.booleans()) or not count:
                widget.items = range(data.draw(st.sampled_from([0, 2, 50, 100_000])))
            else:
                widget.selected_index = data.draw(st.integers(0, count - 1))
        elif isinstance(widget, Dropdown):
            widget.open()

    @rule(data=st.data())
    def open_a_dropdown(self, data) -> None:
        dropdowns = [n for n in self.nodes() if isinstance(n, Dropdown)]
        if dropdowns:
            data.draw(st.sampled_from(dropdowns)).open()

    @rule(count=st.integers(1, 3))
    def open_dialog(self, count) -> None:
        answers: list[str] = []
        dialog = Dialog("T", "Some text", [f"b{n}" for n in range(count)],
                        on_choice=answers.append)
        dialog.open(over=self.root)
        self.dialogs.append((dialog, answers))

    @rule(data=st.data())
    def close_dialog(self, data) -> None:
        open_ones = [(d, a) for d, a in self.dialogs if d.is_open]
        if open_ones:
            dialog, _ = data.draw(st.sampled_from(open_ones))
            if data.draw(st.booleans()):
                dialog.close()
            else:
                dialog.choose(data.draw(st.sampled_from(dialog.labels)))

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
        layer = self.root.popups
        contents = [popup.content for popup in layer.popups]
        for dialog, answers in self.dialogs:
            assert dialog.is_open == (dialog in contents)
            assert len(answers) <= 1, "a dialog answered twice"
            if answers:
                assert dialog.choice == answers[0]

    def check_tree(self, root) -> None:
        selected_leaves = []
        for node in walk(root):
            check_widget(node)
            if isinstance(node, Container):
                index = FOCUS_INDEX(node)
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
            trees = [self.root, *self.loose]
            trees += [popup.content for popup in self.root.popups.popups]
            refs = [weakref.ref(node) for tree in trees for node in walk(tree)]
            refs += [weakref.ref(dialog) for dialog, _ in self.dialogs]
            del self.root, self.loose, self.dialogs, self.made, trees
            assert [ref() for ref in refs if ref() is not None] == [], "a reference cycle"
        finally:
            gc.enable()


def check_widget(node) -> None:
    """The promises of each widget's own API (issue 11), whatever was done to it."""
    if isinstance(node, Slider):
        low, high, value = node.minimum, node.maximum, node.value
        assert low <= value <= high, (low, value, high)
        grid = node._grid  # the step, or 0 where it is finer than floats resolve
        if grid > 0:
            steps = (value - low) / grid
            assert math.isclose(steps, round(steps), abs_tol=1e-6), (value, low, grid)
    elif isinstance(node, Selector | Dropdown):
        assert 0 <= node.index < len(node.options) and node.value == node.options[node.index]
    elif isinstance(node, ProgressBar):
        assert 0.0 <= node.value <= 1.0
    elif isinstance(node, Tabs):
        assert 0 <= node.selected_index < len(node.pages)
        assert node.page is node.pages[node.selected_index] and node.page.parent is node
        assert [p for p in node.pages if p.parent is node] == [node.page]
    elif isinstance(node, TextInput):
        text, (start, end) = node.text, node.selection
        assert 0 <= node.caret <= len(text) and 0 <= start <= end <= len(text)
        assert node.max_length is None or len(text) <= node.max_length
        assert "\n" not in text and "\r" not in text
    elif isinstance(node, ListView):
        rows = node.children
        count = len(node.items)
        assert len(rows) <= min(count, node.visible_rows + 2), (len(rows), node.visible_rows)
        first = node.first_visible_index
        shown = sorted(node._rows)  # the item index of each row widget
        assert all(first <= index <= first + node.visible_rows + 1 for index in shown), \
            (first, node.visible_rows, shown)
        assert node.selected_index is None or 0 <= node.selected_index < count
    if isinstance(node, Dropdown) and node.is_open:
        assert node.root is not None, "an open dropdown outside any tree"
        own = [popup.content for popup in node.root.popups.popups]
        assert node._popup.content in own, "an open dropdown's list is in its root's layer"


WidgetTrees.TestCase.settings = settings(
    max_examples=80 * fuzz_scale() // 20 if LONG else 50,
    stateful_step_count=60 if LONG else 25, deadline=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much],
)
test_widget_trees = WidgetTrees.TestCase
