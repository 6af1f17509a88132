"""The demo's How to Play page: rich text with the current bindings in the accent colour,
links to Settings and the High Scores, scrolling, and Back."""

from __future__ import annotations

from types import SimpleNamespace

import pytest

from demo.game.actions import DEFAULT_BINDINGS, Action
from guikit.events import Key, KeyPressed, KeyReleased, MouseMoved, MouseWheel
from guikit.input import KeyBindings
from guikit.states import StateStack
from guikit.text.markup import parse_markup
from states import HOWTOPLAY, MENU, SETTINGS, register_states
from states.howtoplay import page_markup
from states.look import colors
from states.menu import MENU_ITEMS


@pytest.fixture
def context(tmp_path):
    return SimpleNamespace(bindings=KeyBindings(DEFAULT_BINDINGS),
                           bindings_path=tmp_path / "keys.json", window_size=(1280, 720))


def stack_with(context, *ids):
    stack = StateStack(context)
    register_states(stack)
    for state_id in ids:
        stack.push(state_id)
    stack.apply_pending_changes()
    return stack


def tap(stack, key):
    stack.handle_event(KeyPressed(key))
    stack.handle_event(KeyReleased(key))


def coloured(markup: str, colour: str) -> list[str]:
    return [text for text, form in parse_markup(markup).runs
            if isinstance(text, str) and form.color == colour]


def test_the_keys_bound_now_are_named_in_the_accent_colour(context) -> None:
    markup = page_markup(context.bindings, (1.0, 0.5, 0.0, 1.0))
    assert parse_markup(markup).errors == ()
    keys = coloured(markup, "#ff8000")
    assert {"W", "A", "S", "D", "E", "Q", "M", "V", "L", "Tab", "Escape"} <= set(keys)
    context.bindings.assign(Action.MOVE_FORWARD, Key.J)
    context.bindings.assign(Action.MOVE_UP, Key.LEFTBRACKET)  # a bracket, escaped
    markup = page_markup(context.bindings, (1.0, 0.5, 0.0, 1.0))
    keys = coloured(markup, "#ff8000")
    assert parse_markup(markup).errors == ()
    assert "J" in keys and "W" not in keys and "[" in keys


def test_the_menu_opens_the_page_and_it_follows_rebinding(context) -> None:
    stack = stack_with(context, MENU)
    for _ in range(MENU_ITEMS.index("How to Play")):
        tap(stack, Key.DOWN)
    tap(stack, Key.RETURN)
    assert [s.state_id for s in stack.states] == [MENU, HOWTOPLAY]
    page = stack.top
    accent = colors(context).accent
    hex_accent = "#" + "".join(f"{round(c * 255):02x}" for c in accent[:3])
    assert "W" in coloured(page.page.markup, hex_accent)
    context.bindings.assign(Action.MOVE_FORWARD, Key.K)
    page.on_activate()  # as when Settings pops back to it
    assert "K" in coloured(page.page.markup, hex_accent)


def test_its_links_open_settings_and_back_returns(context) -> None:
    stack = stack_with(context, MENU, HOWTOPLAY)
    page = stack.top
    assert page.page.links[0] == "settings"
    link = page.page.children[1]
    link.grab_focus()
    tap(stack, Key.RETURN)
    stack.apply_pending_changes()
    assert stack.top.state_id == SETTINGS
    stack.pop()
    stack.apply_pending_changes()
    assert stack.top is page
    tap(stack, Key.ESCAPE)
    stack.apply_pending_changes()
    assert [s.state_id for s in stack.states] == [MENU]


def test_a_short_window_scrolls_the_page(context) -> None:
    context.window_size = (640, 360)
    stack = stack_with(context, MENU, HOWTOPLAY)
    page = stack.top
    assert page.view.max_scroll > 0
    x, y = page.view.absolute_position
    stack.handle_event(MouseMoved(x + 40, y + 40))
    stack.handle_event(MouseWheel(0, -3))
    assert page.view.scroll_offset > 0


@pytest.mark.parametrize("size", [(60, 720), (1, 1), (5116, 1)])
def test_a_window_narrower_than_its_margins_still_lays_the_page_out(context, size) -> None:
    context.window_size = size
    stack = stack_with(context, MENU, HOWTOPLAY)
    tap(stack, Key.DOWN)  # an event lays the screen out for the window
    page = stack.top
    assert page.view.size[0] > 0 and page.view.size[1] > 0
    assert page.page.width >= 40
