"""Keyboard navigation, activation and event routing of Container, Button and Label."""

from __future__ import annotations

import copy

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from guikit import Button, ButtonState, Container, Label
from guikit.events import Key, KeyPressed, KeyReleased, MouseMoved
from guikit.gui.container import NavigationKeys


def tap(container: Container, key: Key) -> None:
    container.handle_event(KeyPressed(key))
    container.handle_event(KeyReleased(key))


def make_menu(*names: str) -> tuple[Container, list[Button]]:
    menu = Container()
    buttons = [menu.pack(Button(name)) for name in names]
    return menu, buttons


def test_pack_selects_first_selectable_child_and_skips_labels() -> None:
    menu = Container()
    menu.pack(Label("Title"))
    assert menu.selected_index is None
    play = menu.pack(Button("Play"))
    menu.pack(Button("Exit"))
    assert menu.selected is play
    assert menu.selected_index == 1
    assert play.state is ButtonState.SELECTED and play.is_selected


def test_next_and_previous_wrap_and_skip_labels() -> None:
    menu = Container()
    a = menu.pack(Button("A"))
    menu.pack(Label("between"))
    b = menu.pack(Button("B"))
    menu.select_next()
    assert menu.selected is b
    menu.select_next()
    assert menu.selected is a
    menu.select_previous()
    assert menu.selected is b
    assert a.state is ButtonState.NORMAL and not a.is_selected


def test_next_skips_hidden_and_disabled_children() -> None:
    menu, (a, b, c, d) = make_menu("A", "B", "C", "D")
    b.visible = False
    c.enabled = False
    menu.select_next()
    assert menu.selected is d
    menu.select_next()
    assert menu.selected is a
    menu.select_previous()
    assert menu.selected is d


def test_nothing_selectable_does_nothing_and_terminates() -> None:
    menu = Container()
    menu.pack(Label("one"))
    menu.pack(Label("two"))
    menu.select_next()
    menu.select_previous()
    tap(menu, Key.DOWN)
    tap(menu, Key.RETURN)
    assert menu.selected is None
    empty = Container()
    empty.select_next()
    empty.select_previous()
    assert empty.selected_index is None


def test_all_buttons_disabled_after_selection_leaves_nothing_selected() -> None:
    menu, (a, b) = make_menu("A", "B")
    a.enabled = False
    assert menu.selected is b
    b.enabled = False
    assert menu.selected is None
    menu.select_next()
    assert menu.selected is None
    b.enabled = True
    assert menu.selected is b


def test_navigation_moves_on_each_press_and_repeat_not_on_release() -> None:
    # Issue 10 moved navigation to the press (held keys repeat); a tap is still one step.
    menu, (a, b, c) = make_menu("A", "B", "C")
    assert menu.handle_event(KeyPressed(Key.DOWN)) is True
    assert menu.selected is b, "the press moves"
    assert menu.handle_event(KeyPressed(Key.DOWN, repeat=True)) is True
    assert menu.selected is c, "a held key's repeat moves again"
    assert menu.handle_event(KeyReleased(Key.DOWN)) is True, "the release is consumed too"
    assert menu.selected is c, "the release does not move"
    tap(menu, Key.S)
    assert menu.selected is a
    tap(menu, Key.W)
    tap(menu, Key.UP)
    assert menu.selected is b


def test_the_books_release_timing_is_an_option() -> None:
    menu = Container(keys=NavigationKeys(on_release=True))
    a, b, c = (menu.pack(Button(name)) for name in "ABC")
    assert menu.handle_event(KeyPressed(Key.DOWN)) is True
    assert menu.selected is a, "the press alone must not move the selection"
    menu.handle_event(KeyPressed(Key.DOWN, repeat=True))
    menu.handle_event(KeyReleased(Key.DOWN))
    assert menu.selected is b
    tap(menu, Key.S)
    assert menu.selected is c
    tap(menu, Key.W)
    tap(menu, Key.UP)
    assert menu.selected is a


def test_return_and_space_activate_on_release() -> None:
    clicks: list[str] = []
    menu = Container()
    menu.pack(Button("Play", on_click=lambda: clicks.append("play")))
    menu.handle_event(KeyPressed(Key.RETURN))
    assert clicks == []
    menu.handle_event(KeyReleased(Key.RETURN))
    tap(menu, Key.SPACE)
    assert clicks == ["play", "play"]


def test_keys_are_configurable_per_container() -> None:
    menu = Container(keys=NavigationKeys.of(previous=[Key.LEFT], next=[Key.RIGHT],
                                            activate=[Key.E]))
    clicks: list[int] = []
    a = menu.pack(Button("A"))
    b = menu.pack(Button("B", on_click=lambda: clicks.append(1)))
    tap(menu, Key.DOWN)
    assert menu.selected is a
    tap(menu, Key.RIGHT)
    assert menu.selected is b
    tap(menu, Key.RETURN)
    tap(menu, Key.E)
    assert clicks == [1]
    tap(menu, Key.LEFT)
    assert menu.selected is a


def test_button_book_semantics_non_toggle() -> None:
    seen: list[tuple[ButtonState, bool]] = []
    button = Button("Go")
    button.on_click = lambda: seen.append((button.state, button.is_active))
    button.select()
    button.activate()
    assert seen == [(ButtonState.SELECTED, True)]
    assert button.state is ButtonState.SELECTED
    assert not button.is_active
    button.deselect()
    assert button.state is ButtonState.NORMAL


def test_toggle_button_shows_pressed_then_returns_by_selection() -> None:
    seen: list[ButtonState] = []
    button = Button("Bind", toggle=True)
    button.on_click = lambda: seen.append(button.state)
    button.select()
    button.activate()
    assert seen == [ButtonState.PRESSED], "the callback runs after the PRESSED skin is shown"
    assert button.is_active and button.state is ButtonState.PRESSED
    button.deactivate()
    assert button.state is ButtonState.SELECTED
    button.activate()
    button.deselect()
    button.deactivate()
    assert button.state is ButtonState.NORMAL


def test_toggle_can_be_set_later() -> None:
    button = Button("x")
    button.toggle = True
    button.activate()
    assert button.is_active and button.state is ButtonState.PRESSED


def test_active_child_takes_every_event() -> None:
    menu, (a, b) = make_menu("A", "B")
    a.toggle = True
    tap(menu, Key.RETURN)
    assert a.is_active
    tap(menu, Key.DOWN)
    tap(menu, Key.DOWN)
    assert menu.selected is a, "navigation must not run while the child is active"
    menu.handle_event(MouseMoved(b.position[0] + 5, b.position[1] + 5))
    assert menu.selected is a
    a.deactivate()
    tap(menu, Key.DOWN)
    assert menu.selected is b


def test_events_reach_the_active_child_handler() -> None:
    got: list[object] = []

    class Recorder(Button):
        def handle_event(self, event: object) -> bool:
            got.append(event)
            return True

    menu = Container()
    rec = menu.pack(Recorder("r", toggle=True))
    tap(menu, Key.RETURN)
    assert rec.is_active
    event = KeyReleased(Key.ESCAPE)
    assert menu.handle_event(event) is True
    assert got[-1] is event


def test_remove_moves_selection_and_clears_parent() -> None:
    menu, (a, b, c) = make_menu("A", "B", "C")
    menu.select(1)
    menu.remove(b)
    assert b.parent is None and not b.is_selected
    assert menu.selected is c
    assert menu.children == (a, c)
    with pytest.raises(ValueError, match="not a child"):
        menu.remove(b)


def test_remove_before_selected_keeps_selection() -> None:
    menu, (a, _b, c) = make_menu("A", "B", "C")
    menu.select(2)
    menu.remove(a)
    assert menu.selected is c and menu.selected_index == 1


def test_pack_rejects_a_component_that_has_a_parent() -> None:
    first, (button,) = make_menu("A")
    second = Container()
    with pytest.raises(ValueError, match="already packed"):
        second.pack(button)
    with pytest.raises(ValueError):
        first.pack(first)


def test_select_index_checks() -> None:
    menu = Container()
    menu.pack(Label("L"))
    b = menu.pack(Button("B"))
    assert menu.select(0) is False
    assert menu.selected is b
    with pytest.raises(IndexError):
        menu.select(5)
    assert menu.select(-1) is True


def test_container_is_not_selectable_and_children_is_read_only() -> None:
    menu, _ = make_menu("A")
    assert menu.is_selectable is False
    with pytest.raises(AttributeError):
        menu.children.append(Button())  # type: ignore[attr-defined]
    assert Label("x").is_selectable is False


def test_components_cannot_be_copied() -> None:
    for component in (Button("A"), Label("B"), Container()):
        with pytest.raises(TypeError):
            copy.copy(component)
        with pytest.raises(TypeError):
            copy.deepcopy(component)


def test_label_text_can_be_set_and_measures() -> None:
    label = Label("Hi", size=16)
    width, height = label.size
    label.text = "Hi there"
    assert label.text == "Hi there"
    assert label.size[0] > width > 0 and height > 0
    assert label.text_size == 16


def test_setters_mark_dirty_only_on_change() -> None:
    menu, (a,) = make_menu("A")
    a._dirty = False
    menu._dirty = False
    a.text = "A"
    a.position = (0, 0)
    a.select()
    assert not a.is_dirty and not menu.is_dirty
    a.text = "B"
    assert a.is_dirty and menu.is_dirty

KINDS = st.sampled_from(["button", "label", "hidden", "disabled"])


@settings(max_examples=60, deadline=None)
@given(st.lists(KINDS, max_size=8), st.lists(st.sampled_from(["next", "previous"]), max_size=12))
def test_navigation_visits_candidates_in_cyclic_order(kinds, moves) -> None:
    menu = Container()
    for kind in kinds:
        child = menu.pack(Label(kind) if kind == "label" else Button(kind))
        if kind == "hidden":
            child.visible = False
        elif kind == "disabled":
            child.enabled = False
    candidates = [i for i, kind in enumerate(kinds) if kind == "button"]
    if not candidates:
        for move in moves:
            getattr(menu, f"select_{move}")()
        assert menu.selected is None
        return
    assert menu.selected_index == candidates[0]
    for move in moves:
        position = candidates.index(menu.selected_index)
        getattr(menu, f"select_{move}")()
        step = 1 if move == "next" else -1
        assert menu.selected_index == candidates[(position + step) % len(candidates)]
        selected = [child for child in menu.children if child.is_selected]
        assert selected == [menu.selected]
