"""The typewriter intro before the first round: it types itself out on the tree's time,
Return, A or a click show it all, the next one (or Escape, B, Start) starts the round,
and it shows once a session."""

from __future__ import annotations

from types import SimpleNamespace

import pytest

from demo.game.actions import DEFAULT_BINDINGS
from guikit.events import (
    ControllerButton,
    ControllerButtonPressed,
    ControllerButtonReleased,
    Key,
    KeyPressed,
    KeyReleased,
    MouseButtonPressed,
    MouseButtonReleased,
)
from guikit.input import KeyBindings
from guikit.states import StateStack
from states import GAME, INTRO, MENU, register_states
from states.intro import HOLD_SECONDS, REVEAL_SPEED

DT = 1 / 60


@pytest.fixture
def stack(tmp_path):
    context = SimpleNamespace(bindings=KeyBindings(DEFAULT_BINDINGS),
                              bindings_path=tmp_path / "keys.json", window_size=(1280, 720))
    stack = StateStack(context)
    register_states(stack)
    stack.push(MENU)
    stack.apply_pending_changes()
    tap(stack, Key.RETURN)  # Play
    tap(stack, Key.RETURN)  # Start, on the Loadout
    stack.update(DT)
    return stack


def tap(stack, key):
    stack.handle_event(KeyPressed(key))
    stack.handle_event(KeyReleased(key))


def ids(stack):
    return [state.state_id for state in stack.states]


def test_the_first_play_shows_the_intro_typing_itself_out(stack) -> None:
    assert ids(stack) == [INTRO]
    intro = stack.top
    assert intro.text.revealing and intro.text.visible_characters <= 1
    for _ in range(60):
        stack.update(DT)
    shown = intro.text.visible_characters
    assert REVEAL_SPEED * 0.8 <= shown <= REVEAL_SPEED * 1.2  # a second's worth
    assert intro.hint.text.startswith("Return or A shows it all")


def test_return_shows_it_all_then_starts_the_round_and_only_once(stack) -> None:
    intro = stack.top
    tap(stack, Key.RETURN)
    assert not intro.text.revealing and ids(stack) == [INTRO]
    assert intro.hint.text == "Return or A starts the round"
    tap(stack, Key.RETURN)
    stack.update(DT)
    assert ids(stack) == [GAME]
    stack.clear()
    stack.push(MENU)
    stack.apply_pending_changes()
    tap(stack, Key.RETURN)
    tap(stack, Key.RETURN)  # Start, on the Loadout
    stack.update(DT)
    assert ids(stack) == [GAME]  # the intro was seen this session


@pytest.mark.parametrize("skip", ["escape", "b", "start"])
def test_escape_b_or_start_go_straight_to_the_round(stack, skip) -> None:
    if skip == "escape":
        tap(stack, Key.ESCAPE)
    else:
        button = ControllerButton.B if skip == "b" else ControllerButton.START
        stack.handle_event(ControllerButtonPressed(button))
        stack.handle_event(ControllerButtonReleased(button))
    stack.update(DT)
    assert ids(stack) == [GAME]


def test_a_gamepad_a_and_clicks_skip_like_return(stack) -> None:
    intro = stack.top
    stack.handle_event(ControllerButtonPressed(ControllerButton.A))
    stack.handle_event(ControllerButtonReleased(ControllerButton.A))
    assert not intro.text.revealing
    stack.handle_event(MouseButtonPressed(5, 5))
    stack.handle_event(MouseButtonReleased(5, 5))
    stack.update(DT)
    assert ids(stack) == [GAME]


def test_the_round_starts_by_itself_once_the_text_has_stayed_a_while(stack) -> None:
    intro = stack.top
    seconds = len(intro.text.plain_text) / REVEAL_SPEED
    frames = int((seconds + HOLD_SECONDS) / DT) + 10
    for _ in range(frames):
        stack.update(DT)
        if ids(stack) != [INTRO]:
            break
    stack.update(DT)
    assert ids(stack) == [GAME]
