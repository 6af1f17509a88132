"""The Root of a widget tree: made implicitly by a top Container or by hand, owning the input
state, popups, window size, theme, actions, text service and time; trees deeper than
MAX_DEPTH refused at pack; removal mid-drag and raising callbacks leave the tree usable."""

from __future__ import annotations

import ast
import contextlib
import gc
import sys
import weakref
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from guikit import (
    Button,
    Checkbox,
    Container,
    Label,
    ListView,
    ScrollView,
    Selector,
    Slider,
    TextInput,
    TooltipLayer,
    VBox,
)
from guikit.actions import UIAction, UIActions
from guikit.backends.text_service import MemoryTextService
from guikit.events import (
    Key,
    KeyPressed,
    KeyReleased,
    MouseButtonPressed,
    MouseButtonReleased,
    MouseMoved,
    Resized,
)
from guikit.gui.container import MAX_DEPTH
from guikit.gui.root import Root
from guikit.render.software import SoftwareRenderer
from guikit.theme import Theme

ROOT = Path(__file__).resolve().parents[2]


def tap(target, key: Key) -> None:
    target.handle_event(KeyPressed(key))
    target.handle_event(KeyReleased(key))


def click(target, x: float, y: float) -> None:
    target.handle_event(MouseButtonPressed(x, y))
    target.handle_event(MouseButtonReleased(x, y))


def centre(widget) -> tuple[float, float]:
    x, y = widget.absolute_position
    return x + widget.size[0] / 2, y + widget.size[1] / 2


# -- the Root a top container makes, and one made by hand ---------------------------------------


def test_a_plain_container_makes_its_root_and_every_widget_reports_it():
    menu = Container()
    inner = menu.pack(VBox(position=(0, 100)))
    play = inner.pack(Button("Play"))
    assert isinstance(menu.root, Root)
    assert play.root is menu.root and inner.root is menu.root
    assert menu.root.content is menu and play.top is menu
    assert Button("alone").root is None, "a widget in no container has no Root"
    assert menu.root.focused is play is menu.focused


def test_a_root_made_by_hand_holds_its_content_and_routes_and_draws_it():
    pressed: list[str] = []
    theme = Theme.builtin("light")
    root = Root(VBox(anchor="center", spacing=4), theme=theme, window_size=(400, 300))
    first = root.content.pack(Button("One", on_click=lambda: pressed.append("one")))
    second = root.content.pack(Button("Two", on_click=lambda: pressed.append("two")))
    assert root.content.theme is theme and first.layout_theme is theme
    root.layout()
    box = root.content
    assert box.position == ((400 - box.size[0]) // 2, (300 - box.size[1]) // 2)
    tap(root, Key.DOWN)
    assert root.focused is second
    tap(root, Key.RETURN)
    assert pressed == ["two"]
    renderer = SoftwareRenderer(theme)
    renderer.begin_frame(400, 300)
    root.draw(renderer)
    renderer.end_frame()
    pixels = renderer.read_pixels()
    x, y = (int(v) for v in centre(second))
    assert pixels[y, x, 3] > 0, "the tree was drawn through its Root"


def test_the_content_of_a_hand_made_root_cannot_be_packed_elsewhere():
    root = Root(VBox())
    with pytest.raises(ValueError, match="content of"):
        Container().pack(root.content)
    with pytest.raises(ValueError, match="packed into"):
        outer = Container()
        Root(outer.pack(VBox()))
    with pytest.raises(TypeError, match="must be a Container"):
        Root(Button("x"))  # type: ignore[arg-type]


def test_replacing_the_content_clears_the_input_state_and_popups():
    root = Root(Container())
    slider = root.content.pack(Slider(size=(200, 30)))
    root.handle_event(MouseButtonPressed(100, 15))
    assert root.pointer_capture is slider
    popup = root.popups.open(Container(size=(10, 10)), modal=False)
    old = root.content
    root.content = VBox()
    assert root.pointer_capture is None and not popup.is_open
    assert old.root is not root, "the old content makes a Root of its own"


def test_no_reference_cycle_with_either_kind_of_root_or_a_tooltip_ticker():
    gc.collect()
    gc.disable()
    try:
        made = Container()
        made.pack(Button("Play", on_click=print))
        made.root.handle_event(MouseMoved(5, 5))
        by_hand = Root(VBox(), theme=Theme.default())
        by_hand.content.pack(Slider())
        tips = TooltipLayer(made)
        refs = [weakref.ref(obj) for obj in (made, made.root, by_hand, by_hand.content, tips)]
        del made, by_hand, tips
        assert [ref() for ref in refs] == [None] * len(refs)
    finally:
        gc.enable()


def test_the_root_carries_the_configuration_a_top_container_was_given():
    actions = UIActions(keys={UIAction.DOWN: ["j"]})
    theme = Theme.builtin("light")
    service = MemoryTextService()
    menu = VBox(actions=actions, theme=theme)
    menu.window_size = (320, 200)
    menu.text_service = service
    field = menu.pack(TextInput())
    assert menu.root.theme is theme and menu.root.window_size == (320.0, 200.0)
    assert field.actions is actions and menu.root.text_service is service
    field.grab_focus()
    assert service.active, "the field started text input on its Root's service"
    menu.handle_event(Resized(640, 480))
    assert menu.root.window_size == (640.0, 480.0) == menu.window_size


def test_a_popup_has_a_root_of_its_own_with_the_trees_actions_and_theme():
    actions = UIActions()
    menu = Container(actions=actions, theme=Theme.builtin("light"))
    menu.root.actions = actions
    content = Container(size=(50, 50))
    menu.popups.open(content)
    assert content.root is not menu.root
    assert content.root.actions is actions and content.root.theme is menu.root.theme


# -- time -----------------------------------------------------------------------------------


def test_tickers_run_on_update_until_cancelled_owner_gone_or_object_dropped():
    menu = Container()
    button = menu.pack(Button("x"))
    seen: list[tuple[str, float]] = []

    class Clock:
        def tick(self, dt: float) -> None:
            seen.append(("clock", dt))

    clock = Clock()
    plain = menu.root.add_ticker(lambda dt: seen.append(("plain", dt)))
    held_weakly = menu.root.add_ticker(clock.tick)
    owned = menu.root.add_ticker(lambda dt: seen.append(("owned", dt)), owner=button)
    menu.update(0.25)
    assert seen == [("plain", 0.25), ("clock", 0.25), ("owned", 0.25)]
    seen.clear()
    del clock
    menu.remove(button)
    menu.root.update(0.5)
    assert seen == [("plain", 0.5)]
    assert not held_weakly.active and not owned.active and plain.active
    plain.cancel()
    plain.cancel()  # twice is fine
    menu.root.update(0.5)
    assert seen == [("plain", 0.5)]
    with pytest.raises(ValueError, match="dt"):
        menu.root.update(float("nan"))
    with pytest.raises(TypeError, match="callable"):
        menu.root.add_ticker(42)  # type: ignore[arg-type]


def test_the_tooltip_clock_runs_on_the_roots_time():
    menu = Container()
    play = menu.pack(Button("Play", position=(10, 10), size=(100, 30)))
    play.tooltip = "Starts a game"
    tips = TooltipLayer(menu, delay=0.5)
    tips.handle_event(MouseMoved(20, 20))
    menu.update(0.3)
    assert tips.text is None
    menu.root.update(0.3)  # the tree's time alone runs the hover clock
    assert tips.text == "Starts a game"
    tips.hide()
    tips.handle_event(MouseMoved(200, 200))
    tips.handle_event(MouseMoved(21, 21))
    tips.update(0.6)  # the layer's update advances the root's time once, not twice
    assert tips.text == "Starts a game"


# -- depth ----------------------------------------------------------------------------------


def nested(levels: int) -> tuple[VBox, Button]:
    top = VBox()
    box = top
    for _ in range(levels - 1):
        box = box.pack(VBox())
    return top, box.pack(Button("deep"))


def with_stack_used(frames: int, work):
    """Run `work` with `frames` Python frames already on the stack (a game's own loop)."""
    if frames == 0:
        return work()
    return with_stack_used(frames - 1, work)


def test_a_tree_at_the_depth_limit_packs_lays_out_draws_and_routes():
    def exercise() -> None:
        top, deep = nested(MAX_DEPTH)
        renderer = SoftwareRenderer()
        renderer.begin_frame(400, 300)
        top.draw(renderer)
        renderer.end_frame()
        assert top.focused is deep
        click(top, *centre(deep))
        tap(top, Key.TAB)
        tap(top, Key.DOWN)
        assert top.focused is deep
        deep.parent.remove(deep)
        assert top.focused is None

    with_stack_used(150, exercise)


def test_packing_past_the_depth_limit_is_refused_naming_it():
    top, deep = nested(MAX_DEPTH)
    last = deep.parent.pack(VBox())  # as deep as the button: allowed, but empty
    with pytest.raises(ValueError, match=f"MAX_DEPTH = {MAX_DEPTH}"):
        last.pack(Label("too deep"))
    # Built from the bottom up, the subtree's own depth counts.
    inner, _ = nested(MAX_DEPTH)
    with pytest.raises(ValueError, match="levels deep"):
        VBox().pack(inner)
    # The book's 200 nested boxes: refused at pack with that message, not a RecursionError.
    boxes = [VBox()]
    with pytest.raises(ValueError, match="MAX_DEPTH"):
        for _ in range(200):
            boxes.append(boxes[-1].pack(VBox()))  # each parent kept: children hold them weakly
    assert len(boxes) == MAX_DEPTH + 1  # the top and MAX_DEPTH levels below it
    # Removing a deep branch makes room again for a subtree of that height.
    branch = deep.parent.parent
    holder = branch.parent
    holder.remove(branch)
    replacement, _ = nested(2)
    holder.pack(replacement)
    assert replacement.children[0].children[0].root is top.root


# -- removal mid-drag (issue 19, item 20) -----------------------------------------------------


def test_removing_a_slider_mid_drag_ends_the_drag_and_the_capture():
    menu = Container()
    slider = menu.pack(Slider(0, 100, 50, size=(200, 30)))
    menu.handle_event(MouseButtonPressed(100, 15))
    menu.handle_event(MouseMoved(150, 15))
    assert slider.dragging and menu.pointer_capture is slider
    menu.remove(slider)
    assert not slider.dragging and menu.pointer_capture is None
    menu.pack(slider)
    before = slider.value
    menu.handle_event(MouseMoved(20, 15))  # no button held: it must not follow
    assert slider.value == before and not slider.dragging


def test_removing_a_scroll_view_or_list_mid_drag_ends_the_thumb_drag():
    menu = Container()
    column = VBox()
    for index in range(30):
        column.pack(Label(f"line {index}"))
    view = menu.pack(ScrollView(column, size=(200, 150)))
    items = menu.pack(ListView(range(500), row_height=20, size=(200, 150)))
    items.position = (0, 200)
    menu.layout()
    for widget in (view, items):
        x, y = widget.absolute_position
        grab = (x + widget.size[0] - 4, y + 6)  # the thumb, at the top of the bar
        menu.handle_event(MouseButtonPressed(*grab))
        menu.handle_event(MouseMoved(grab[0], grab[1] + 40))
        assert menu.pointer_capture is widget
        offset = widget.scroll_offset
        assert offset > 0, "the thumb drag scrolled"
        menu.remove(widget)
        assert menu.pointer_capture is None
        menu.pack(widget)
        menu.handle_event(MouseMoved(grab[0], grab[1] + 100))
        assert widget.scroll_offset == offset, "packed again, it does not follow the pointer"


# -- raising callbacks (issue 19, item 21) ----------------------------------------------------


def test_a_raising_on_click_propagates_and_leaves_the_tree_consistent():
    def fail() -> None:
        raise RuntimeError("on_click failed")

    menu = VBox()
    broken = menu.pack(Button("Broken", on_click=fail))
    fine = menu.pack(Button("Fine"))
    box = menu.pack(Checkbox("Box", on_change=lambda _: fail()))
    selector = menu.pack(Selector(["a", "b"], on_change=lambda _: fail()))
    menu.layout()
    menu.handle_event(KeyPressed(Key.RETURN))
    with pytest.raises(RuntimeError, match="on_click failed"):
        menu.handle_event(KeyReleased(Key.RETURN))
    assert not broken.is_active
    tap(menu, Key.DOWN)
    assert menu.focused is fine, "later events are routed as usual"
    for widget in (box, selector):
        widget.grab_focus()
        menu.handle_event(KeyPressed(Key.RETURN))
        with pytest.raises(RuntimeError):
            menu.handle_event(KeyReleased(Key.RETURN))
        assert not widget.is_active
    with pytest.raises(RuntimeError):
        click(menu, *centre(broken))
    assert menu.pointer_capture is None and not broken.is_active
    tap(menu, Key.DOWN)
    assert menu.focused is fine


def build_tree(draw: st.DrawFn) -> tuple[Container, list]:
    def maybe_fail(value: object = None) -> None:
        if draw_fail():
            raise RuntimeError("callback failed")

    fails = iter(draw(st.lists(st.booleans(), min_size=64, max_size=64)))

    def draw_fail() -> bool:
        return next(fails, False)

    menu = Container()
    widgets: list = []
    column = menu.pack(VBox(position=(0, 0)))
    for index in range(draw(st.integers(2, 6))):
        kind = draw(st.sampled_from(["slider", "button", "checkbox", "box"]))
        if kind == "slider":
            widget = Slider(0, 10, on_change=maybe_fail, size=(200, 30))
        elif kind == "button":
            widget = Button(f"b{index}", on_click=maybe_fail, size=(200, 30))
        elif kind == "checkbox":
            widget = Checkbox(f"c{index}", on_change=maybe_fail, size=(200, 30))
        else:
            widget = VBox()
            widget.pack(Slider(0, 10, on_change=maybe_fail, size=(200, 30)))
        widgets.append(column.pack(widget))
    return menu, widgets


@settings(max_examples=40, deadline=None)
@given(st.data())
def test_random_trees_survive_removals_mid_drag_and_raising_callbacks(data):
    menu, widgets = build_tree(data.draw)
    menu.layout()
    for _ in range(data.draw(st.integers(1, 12))):
        step = data.draw(st.sampled_from(["press", "move", "release", "remove", "key"]))
        live = [w for w in widgets if w.parent is not None]
        try:
            if step == "press" and live:
                target = data.draw(st.sampled_from(live))
                menu.handle_event(MouseButtonPressed(*centre(target)))
            elif step == "move":
                menu.handle_event(MouseMoved(data.draw(st.integers(0, 220)),
                                             data.draw(st.integers(0, 200))))
            elif step == "release":
                menu.handle_event(MouseButtonReleased(10, 10))
            elif step == "remove" and live:
                target = data.draw(st.sampled_from(live))
                target.parent.remove(target)
                assert not getattr(target, "dragging", False)
            elif step == "key":
                tap(menu, data.draw(st.sampled_from([Key.DOWN, Key.RETURN, Key.RIGHT])))
        except RuntimeError as error:
            assert "callback failed" in str(error)
        capture = menu.pointer_capture
        assert capture is None or capture.root is menu.root, "the capture is in the tree"
        for widget in widgets:
            if widget.parent is None:
                assert not getattr(widget, "dragging", False), "a removed slider drags"
            if isinstance(widget, Button | Checkbox):
                assert not widget.is_active, "a momentary widget stayed active"
    # Whatever happened, the tree still navigates.
    focusable = [w for w in widgets if w.parent is not None and not w.is_container]
    if focusable:
        with contextlib.suppress(RuntimeError):
            menu.handle_event(MouseButtonReleased(10, 10))
        focusable[0].grab_focus()
        assert menu.focused is focusable[0]


# -- no module reaches into another's private state -------------------------------------------

TREE_MODULES = ("root", "routing", "focus", "navigation", "popup")


def private_reads(path: Path) -> list[str]:
    """`x._name` reads where x is not self/cls and `_name` is not defined in that module."""
    tree = ast.parse(path.read_text())
    own = {node.attr for node in ast.walk(tree)
           if isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name)
           and node.value.id in ("self", "cls") and node.attr.startswith("_")}
    own |= {node.name for node in ast.walk(tree)
            if isinstance(node, ast.FunctionDef | ast.ClassDef)}
    own |= {target.attr for node in ast.walk(tree) if isinstance(node, ast.Assign)
            for target in node.targets if isinstance(target, ast.Attribute)}
    found = []
    for node in ast.walk(tree):
        if (isinstance(node, ast.Attribute) and node.attr.startswith("_")
                and not node.attr.startswith("__") and node.attr not in own
                and not (isinstance(node.value, ast.Name) and node.value.id in ("self", "cls"))):
            found.append(f"{path.name}:{node.lineno} .{node.attr}")
    return found


def test_the_tree_modules_and_the_demo_use_only_public_api_of_each_other():
    paths = [ROOT / "guikit" / "gui" / f"{name}.py" for name in TREE_MODULES]
    paths += sorted((ROOT / "states").glob("*.py"))
    found = [read for path in paths for read in private_reads(path)]
    assert found == [], "\n".join(found)


def test_the_depth_limit_leaves_room_in_pythons_recursion_limit():
    assert sys.getrecursionlimit() >= 1000
    assert MAX_DEPTH >= 150, "150 nested boxes worked before the limit: keep them working"
