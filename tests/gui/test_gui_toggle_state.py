"""Toggle buttons stay consistent whatever removes, reselects or reconfigures them (issue 14)."""

from __future__ import annotations

from guikit import Button, ButtonState, Container, VBox
from guikit.events import Key, KeyPressed, KeyReleased, MouseButtonPressed, MouseButtonReleased


def tap(root, key: Key) -> None:
    root.handle_event(KeyPressed(key))
    root.handle_event(KeyReleased(key))


def latched(root: Container, button: Button) -> None:
    button.grab_focus()
    tap(root, Key.RETURN)
    assert button.is_active and button.state is ButtonState.PRESSED


def test_removing_a_latched_toggle_releases_it() -> None:
    c = Container()
    t = c.pack(Button("T", toggle=True))
    latched(c, t)
    c.remove(t)
    assert not t.is_active and t.state is ButtonState.NORMAL
    other = Container()
    a = other.pack(Button("A"))
    other.pack(t)
    b = other.pack(Button("B"))
    tap(other, Key.DOWN)
    tap(other, Key.DOWN)
    assert other.focused is b, "the removed toggle does not swallow its new container's keys"
    assert a.state is ButtonState.NORMAL


def test_selecting_another_child_releases_the_latched_one() -> None:
    for move in ("select_next", "select"):
        c = Container()
        t = c.pack(Button("T", toggle=True))
        other = c.pack(Button("O"))
        latched(c, t)
        if move == "select":
            c.select(1)
        else:
            c.select_next()
        assert c.focused is other
        assert not t.is_active and t.state is ButtonState.NORMAL
        assert other.state is ButtonState.SELECTED


def test_turning_toggle_off_while_latched_releases_and_the_container_works() -> None:
    c = Container()
    b = c.pack(Button("B", toggle=True))
    o = c.pack(Button("O"))
    latched(c, b)
    b.toggle = False
    assert not b.is_active and b.state is ButtonState.SELECTED
    tap(c, Key.DOWN)
    assert c.focused is o, "the container is not frozen"
    b.deactivate()
    assert b.state is ButtonState.NORMAL


def test_deactivate_after_anything_matches_the_flags() -> None:
    b = Button("B", toggle=True)
    b.select()
    b.activate()
    b.deactivate()
    assert b.state is ButtonState.SELECTED
    b.activate()
    b.toggle = False
    b.toggle = True
    b.deactivate()
    assert b.state is ButtonState.SELECTED and not b.is_active
    b.deselect()
    assert b.state is ButtonState.NORMAL


def test_a_disabled_or_hidden_latched_toggle_is_released() -> None:
    box = VBox()
    t = box.pack(Button("T", toggle=True, size=(50, 20)))
    o = box.pack(Button("O", size=(50, 20)))
    latched(box, t)
    t.enabled = False
    assert not t.is_active and box.focused is o
    t.enabled = True
    latched(box, t)
    box.visible = False
    box.visible = True
    assert t.is_active, "hiding the root is not a change of the children"
    t.visible = False
    assert not t.is_active and box.focused is o


def test_clicking_a_latched_toggle_releases_it() -> None:
    box = VBox(position=(10, 10))
    t = box.pack(Button("T", toggle=True, size=(50, 20)))
    box.layout()
    for _ in range(2):
        box.handle_event(MouseButtonPressed(20, 20))
        box.handle_event(MouseButtonReleased(20, 20))
    assert not t.is_active and t.state is ButtonState.SELECTED
