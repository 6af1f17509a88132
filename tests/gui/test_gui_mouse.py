"""Mouse hover and click, including through nested containers' positions."""

from __future__ import annotations

from guikit import Button, ButtonState, Container, Label
from guikit.events import MouseButtonPressed, MouseButtonReleased, MouseMoved


def click(root: Container, x: float, y: float, button: int = 1) -> tuple[bool, bool]:
    return (root.handle_event(MouseButtonPressed(x, y, button)),
            root.handle_event(MouseButtonReleased(x, y, button)))


def build() -> tuple[Container, Container, list[str], dict[str, Button]]:
    clicks: list[str] = []
    root = Container(position=(100, 50))
    buttons = {}
    for row, name in enumerate(("Play", "Exit")):
        buttons[name] = root.pack(Button(name, position=(0, 60 * row), size=(200, 40),
                                         on_click=lambda n=name: clicks.append(n)))
    side = root.pack(Container(position=(300, 20)))
    side.pack(Label("Options"))
    for row, name in enumerate(("Sound", "Video")):
        buttons[name] = side.pack(Button(name, position=(10, 30 + 50 * row), size=(100, 30),
                                         on_click=lambda n=name: clicks.append(n)))
    return root, side, clicks, buttons


def test_hover_selects_the_button_under_the_pointer() -> None:
    root, _, _, buttons = build()
    assert root.selected is buttons["Play"]
    assert root.handle_event(MouseMoved(150, 60 + 60 + 10))
    assert root.selected is buttons["Exit"]
    assert buttons["Exit"].state is ButtonState.SELECTED
    assert buttons["Play"].state is ButtonState.NORMAL
    assert not root.handle_event(MouseMoved(5, 5)), "empty space is not consumed"
    assert root.selected is buttons["Exit"], "leaving keeps the selection"


def test_hover_and_click_reach_buttons_of_a_nested_container() -> None:
    root, side, clicks, buttons = build()
    # Video: root (100, 50) + side (300, 20) + button (10, 80) -> window (410, 150).
    assert root.handle_event(MouseMoved(415, 155))
    assert side.selected is buttons["Video"]
    assert click(root, 415, 155) == (True, True)
    assert clicks == ["Video"]
    # Just outside Video's rectangle (it ends at x = 510).
    assert click(root, 511, 155) == (False, False)
    assert clicks == ["Video"]


def test_press_and_release_must_be_on_the_same_button() -> None:
    root, _, clicks, _ = build()
    root.handle_event(MouseButtonPressed(110, 60))  # on Play
    root.handle_event(MouseButtonReleased(110, 125))  # on Exit
    assert clicks == []
    assert click(root, 110, 60) == (True, True)
    assert clicks == ["Play"]


def test_right_button_and_disabled_buttons_do_nothing() -> None:
    root, _, clicks, buttons = build()
    click(root, 110, 60, button=3)
    buttons["Exit"].enabled = False
    root.handle_event(MouseMoved(110, 125))
    click(root, 110, 125)
    assert clicks == []
    assert root.selected is buttons["Play"]


def test_hidden_buttons_are_not_hit() -> None:
    root, _, clicks, buttons = build()
    buttons["Play"].visible = False
    assert root.selected is buttons["Exit"]
    click(root, 110, 60)
    assert clicks == []


def test_a_clicked_toggle_button_latches_then_a_second_click_releases_it() -> None:
    root, _, clicks, buttons = build()
    play = buttons["Play"]
    play.toggle = True
    click(root, 110, 60)
    assert play.is_active and play.state is ButtonState.PRESSED
    # While active it takes every event: hovering Exit does not move the selection.
    root.handle_event(MouseMoved(110, 125))
    assert root.selected is play
    click(root, 110, 60)
    assert not play.is_active and play.state is ButtonState.SELECTED
    assert clicks == ["Play"]


def test_moving_a_container_moves_its_hit_area() -> None:
    root, side, clicks, _ = build()
    side.position = (0, 200)
    assert click(root, 100 + 10 + 5, 50 + 200 + 30 + 5) == (True, True)
    assert clicks == ["Sound"]
