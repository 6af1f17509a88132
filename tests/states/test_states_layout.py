"""The demo's Title, Menu and Pause screens are layout columns that fit any window."""

from __future__ import annotations

from types import SimpleNamespace

import pytest

from demo.game.actions import DEFAULT_KEYS
from guikit import StateStack
from guikit.events import Key, KeyPressed, Resized
from guikit.input import KeyBindings
from states import MENU, PAUSE, TITLE, register_states
from states.look import MAX_TEXT_SIZE, MIN_TEXT_SIZE


def walk(node):
    yield node
    for child in getattr(node, "children", ()):
        yield from walk(child)


def screen_of(state_id: str, size: tuple[int, int], tmp_path):
    context = SimpleNamespace(bindings=KeyBindings(DEFAULT_KEYS),
                              bindings_path=tmp_path / "keys.json", window_size=size)
    stack = StateStack(context)
    register_states(stack)
    stack.push(state_id)
    stack.apply_pending_changes()
    return stack, stack.top


@pytest.mark.parametrize("size", [(1280, 720), (320, 180), (200, 10250), (4000, 60)])
@pytest.mark.parametrize("state_id", [TITLE, MENU, PAUSE])
def test_screens_are_centred_columns_with_legible_drawable_text(state_id, size, tmp_path):
    _, state = screen_of(state_id, size, tmp_path)
    sizes = [w.text_size for w in walk(state.root) if getattr(w, "text_size", None)]
    assert sizes and all(MIN_TEXT_SIZE <= s <= MAX_TEXT_SIZE for s in sizes)
    x, _ = state.root.position
    width, height = state.root.size
    assert width > 0 and height > 0
    assert abs(x + width / 2 - size[0] / 2) <= 1


def test_the_menu_follows_a_resize_and_keeps_its_focus(tmp_path):
    stack, menu = screen_of(MENU, (1280, 720), tmp_path)
    stack.handle_event(KeyPressed(Key.DOWN))
    stack.handle_event(KeyPressed(Key.DOWN))
    settings = menu.buttons["Settings"]
    before = settings.absolute_position
    assert settings.size == (300, 52)  # the design size at 720 pixels high
    stack.context.window_size = (640, 360)  # what the Application does on a Resized
    stack.handle_event(Resized(640, 360))
    assert settings.absolute_position != before
    assert menu.container.focused is settings
    assert settings.size[0] == 150, "half as wide at half the height"
    assert 26 <= settings.size[1] < 52, "as tall as the design or as the caption needs"


@pytest.mark.parametrize("state_id", [TITLE, MENU, PAUSE])
def test_a_popped_screen_is_freed_at_once(state_id, tmp_path):
    import gc
    import weakref

    stack, state = screen_of(state_id, (1280, 720), tmp_path)
    ref = weakref.ref(state)
    buttons = [w for w in walk(state.root) if getattr(w, "on_click", None) is not None]
    del state
    gc.collect()
    gc.disable()
    try:
        stack.pop()
        stack.apply_pending_changes()
        assert ref() is None, "the widgets' callbacks kept the state alive"
        assert all(button.on_click is None for button in buttons)
    finally:
        gc.enable()
