"""SDL's default (US layout) scancodes for guikit keys, without importing any SDL.

Synthetic key events need a scancode as well as a keycode. SDL can look one up
(SDL_GetScancodeFromKey) only while its keyboard is set up, which a test that
starts nothing but SDL's event queue lacks; pygame has no lookup at all. This
is SDL's own default keymap, so both backends fill in the same numbers.
"""

from __future__ import annotations

from guikit.events import Key

_SCANCODE_MASK = 1 << 30

_PUNCTUATION: dict[int, int] = {
    Key.RETURN: 40, Key.ESCAPE: 41, Key.BACKSPACE: 42, Key.TAB: 43, Key.SPACE: 44,
    Key.MINUS: 45, Key.EQUALS: 46, Key.LEFTBRACKET: 47, Key.RIGHTBRACKET: 48,
    Key.BACKSLASH: 49, Key.SEMICOLON: 51, Key.QUOTE: 52, Key.BACKQUOTE: 53, Key.COMMA: 54,
    Key.PERIOD: 55, Key.SLASH: 56, Key.DELETE: 76,
}


def default_scancode(key: int) -> int:
    """The scancode SDL's default keymap gives `key`, or 0 when it has none."""
    if key & _SCANCODE_MASK:
        return key & ~_SCANCODE_MASK  # keys without a character are their scancode
    if Key.A <= key <= Key.Z:
        return 4 + key - Key.A
    if Key.NUM_1 <= key <= Key.NUM_9:
        return 30 + key - Key.NUM_1
    if key == Key.NUM_0:
        return 39
    return _PUNCTUATION.get(key, 0)
