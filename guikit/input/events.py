"""Backend-neutral input events and key codes.

Every backend (SDL, pygame, the testing helper) translates its native events
into these frozen dataclasses, so widgets and states never see a library type.
`Key` values are SDL2 keycodes; pygame 2 uses the same numbers, so translation
from either library is a plain ``Key(code)``.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass
from typing import TYPE_CHECKING

from guikit._deprecated import renamed

_SCANCODE_MASK = 1 << 30


def _sc(scancode: int) -> int:
    """SDL keycode of a key that has no character (SDL_SCANCODE_TO_KEYCODE)."""
    return scancode | _SCANCODE_MASK


class Key(enum.IntEnum):
    """A keyboard key, valued as its SDL2 keycode (pygame uses the same values)."""

    UNKNOWN = 0
    RETURN = 13
    ESCAPE = 27
    BACKSPACE = 8
    TAB = 9
    SPACE = 32
    QUOTE = 39
    COMMA = 44
    MINUS = 45
    PERIOD = 46
    SLASH = 47
    NUM_0 = 48
    NUM_1 = 49
    NUM_2 = 50
    NUM_3 = 51
    NUM_4 = 52
    NUM_5 = 53
    NUM_6 = 54
    NUM_7 = 55
    NUM_8 = 56
    NUM_9 = 57
    SEMICOLON = 59
    EQUALS = 61
    LEFTBRACKET = 91
    BACKSLASH = 92
    RIGHTBRACKET = 93
    BACKQUOTE = 96
    A = 97
    B = 98
    C = 99
    D = 100
    E = 101
    F = 102
    G = 103
    H = 104
    I = 105  # noqa: E741 - the key is called I
    J = 106
    K = 107
    L = 108
    M = 109
    N = 110
    O = 111  # noqa: E741 - the key is called O
    P = 112
    Q = 113
    R = 114
    S = 115
    T = 116
    U = 117
    V = 118
    W = 119
    X = 120
    Y = 121
    Z = 122
    DELETE = 127
    CAPSLOCK = _sc(57)
    F1 = _sc(58)
    F2 = _sc(59)
    F3 = _sc(60)
    F4 = _sc(61)
    F5 = _sc(62)
    F6 = _sc(63)
    F7 = _sc(64)
    F8 = _sc(65)
    F9 = _sc(66)
    F10 = _sc(67)
    F11 = _sc(68)
    F12 = _sc(69)
    PRINTSCREEN = _sc(70)
    SCROLLLOCK = _sc(71)
    PAUSE = _sc(72)
    INSERT = _sc(73)
    HOME = _sc(74)
    PAGEUP = _sc(75)
    END = _sc(77)
    PAGEDOWN = _sc(78)
    RIGHT = _sc(79)
    LEFT = _sc(80)
    DOWN = _sc(81)
    UP = _sc(82)
    NUMLOCK = _sc(83)
    KP_DIVIDE = _sc(84)
    KP_MULTIPLY = _sc(85)
    KP_MINUS = _sc(86)
    KP_PLUS = _sc(87)
    KP_ENTER = _sc(88)
    KP_1 = _sc(89)
    KP_2 = _sc(90)
    KP_3 = _sc(91)
    KP_4 = _sc(92)
    KP_5 = _sc(93)
    KP_6 = _sc(94)
    KP_7 = _sc(95)
    KP_8 = _sc(96)
    KP_9 = _sc(97)
    KP_0 = _sc(98)
    KP_PERIOD = _sc(99)
    LCTRL = _sc(224)
    LSHIFT = _sc(225)
    LALT = _sc(226)
    LGUI = _sc(227)
    RCTRL = _sc(228)
    RSHIFT = _sc(229)
    RALT = _sc(230)
    RGUI = _sc(231)

    @property
    def display_name(self) -> str:
        """The name shown to people, as SDL_GetKeyName spells it ("Up", "A", "Left Shift")."""
        return _DISPLAY_NAMES[self]

    @classmethod
    def from_name(cls, text: str) -> Key:
        """Parse a display name or a member name back into a Key.

        Matching ignores case and surrounding space, so "left shift", "Left Shift"
        and "LSHIFT" all give `Key.LSHIFT`.

        Args:
            text: the name to parse.

        Raises:
            ValueError: naming the text when no key has that name.
        """
        wanted = text.strip().casefold()
        key = _KEYS_BY_NAME.get(wanted)
        if key is None:
            raise ValueError(f"unknown key name {text!r}")
        return key

    @classmethod
    def from_code(cls, code: int) -> Key:
        """The Key for an SDL or pygame keycode, or `Key.UNKNOWN` for one guikit lacks."""
        try:
            return cls(code)
        except ValueError:
            return cls.UNKNOWN


def _build_display_names() -> dict[Key, str]:
    special = {
        Key.UNKNOWN: "Unknown",
        Key.RETURN: "Return",
        Key.ESCAPE: "Escape",
        Key.BACKSPACE: "Backspace",
        Key.TAB: "Tab",
        Key.SPACE: "Space",
        Key.DELETE: "Delete",
        Key.CAPSLOCK: "CapsLock",
        Key.PRINTSCREEN: "PrintScreen",
        Key.SCROLLLOCK: "ScrollLock",
        Key.PAUSE: "Pause",
        Key.INSERT: "Insert",
        Key.HOME: "Home",
        Key.PAGEUP: "PageUp",
        Key.END: "End",
        Key.PAGEDOWN: "PageDown",
        Key.RIGHT: "Right",
        Key.LEFT: "Left",
        Key.DOWN: "Down",
        Key.UP: "Up",
        Key.NUMLOCK: "Numlock",
        Key.KP_DIVIDE: "Keypad /",
        Key.KP_MULTIPLY: "Keypad *",
        Key.KP_MINUS: "Keypad -",
        Key.KP_PLUS: "Keypad +",
        Key.KP_ENTER: "Keypad Enter",
        Key.KP_PERIOD: "Keypad .",
        Key.LCTRL: "Left Ctrl",
        Key.LSHIFT: "Left Shift",
        Key.LALT: "Left Alt",
        Key.LGUI: "Left GUI",
        Key.RCTRL: "Right Ctrl",
        Key.RSHIFT: "Right Shift",
        Key.RALT: "Right Alt",
        Key.RGUI: "Right GUI",
    }
    names: dict[Key, str] = {}
    for key in Key:
        if key in special:
            names[key] = special[key]
        elif key.name.startswith("KP_"):
            names[key] = "Keypad " + key.name[3:]
        elif key.name.startswith("F") and key.name[1:].isdigit():
            names[key] = key.name
        elif 32 < key.value < 127:
            names[key] = chr(key.value).upper()
    return names


_DISPLAY_NAMES = _build_display_names()

_KEYS_BY_NAME: dict[str, Key] = {}
for _key in Key:
    _KEYS_BY_NAME.setdefault(_key.name.casefold(), _key)
for _key, _name in _DISPLAY_NAMES.items():
    _KEYS_BY_NAME[_name.casefold()] = _key
# Words people type for the punctuation keys, besides the characters themselves.
for _key in (Key.QUOTE, Key.COMMA, Key.MINUS, Key.PERIOD, Key.SLASH, Key.SEMICOLON, Key.EQUALS,
             Key.LEFTBRACKET, Key.BACKSLASH, Key.RIGHTBRACKET, Key.BACKQUOTE):
    _KEYS_BY_NAME[_key.name.casefold()] = _key
_KEYS_BY_NAME["enter"] = Key.RETURN
_KEYS_BY_NAME["esc"] = Key.ESCAPE
del _key, _name


class KeyMod(enum.IntFlag):
    """Modifier bits, valued as SDL's KMOD_* (pygame uses the same values)."""

    NONE = 0
    LSHIFT = 0x0001
    RSHIFT = 0x0002
    LCTRL = 0x0040
    RCTRL = 0x0080
    LALT = 0x0100
    RALT = 0x0200
    LGUI = 0x0400
    RGUI = 0x0800
    NUM = 0x1000
    CAPS = 0x2000
    SHIFT = LSHIFT | RSHIFT
    CTRL = LCTRL | RCTRL
    ALT = LALT | RALT
    GUI = LGUI | RGUI


class MouseButton(enum.IntEnum):
    """Mouse buttons, numbered as SDL and pygame number them."""

    LEFT = 1
    MIDDLE = 2
    RIGHT = 3


class ControllerButton(enum.IntEnum):
    """A game controller button, valued as SDL's SDL_CONTROLLER_BUTTON_* (Xbox layout names)."""

    A = 0
    B = 1
    X = 2
    Y = 3
    BACK = 4
    GUIDE = 5
    START = 6
    LEFT_STICK = 7
    RIGHT_STICK = 8
    LEFT_SHOULDER = 9
    RIGHT_SHOULDER = 10
    DPAD_UP = 11
    DPAD_DOWN = 12
    DPAD_LEFT = 13
    DPAD_RIGHT = 14

    @property
    def display_name(self) -> str:
        """The name shown to people ("A", "Left Shoulder", "D-pad Up")."""
        return _BUTTON_DISPLAY_NAMES.get(self) or self.name.replace("_", " ").title()

    @classmethod
    def from_name(cls, text: str) -> ControllerButton:
        """The button called `text` ("a", "dpad_up", "Left Shoulder", "D-pad Up"...).

        Matching ignores case, spaces, dashes and underscores.

        Raises:
            ValueError: naming the text and the known buttons.
        """
        button = _BUTTONS_BY_NAME.get(_squash(str(text)))
        if button is None:
            known = ", ".join(button.name.lower() for button in cls)
            raise ValueError(f"unknown controller button {text!r}; known: {known}")
        return button


def _squash(text: str) -> str:
    return "".join(char for char in text.casefold() if char not in " -_")


_BUTTON_DISPLAY_NAMES = {
    ControllerButton.DPAD_UP: "D-pad Up",
    ControllerButton.DPAD_DOWN: "D-pad Down",
    ControllerButton.DPAD_LEFT: "D-pad Left",
    ControllerButton.DPAD_RIGHT: "D-pad Right",
}
_BUTTONS_BY_NAME = {_squash(button.name): button for button in ControllerButton}
_BUTTONS_BY_NAME.update({_squash(name): button for button, name in _BUTTON_DISPLAY_NAMES.items()})


class ControllerAxis(enum.IntEnum):
    """A game controller axis, valued as SDL's SDL_CONTROLLER_AXIS_*."""

    LEFT_X = 0
    LEFT_Y = 1
    RIGHT_X = 2
    RIGHT_Y = 3
    TRIGGER_LEFT = 4
    TRIGGER_RIGHT = 5

    @classmethod
    def from_name(cls, text: str) -> ControllerAxis:
        """The axis called `text` ("left_x", "Trigger Left"...), case-insensitive.

        Raises:
            ValueError: naming the text and the known axes.
        """
        wanted = _squash(str(text))
        for axis in cls:
            if _squash(axis.name) == wanted:
                return axis
        known = ", ".join(axis.name.lower() for axis in cls)
        raise ValueError(f"unknown controller axis {text!r}; known: {known}")


@dataclass(frozen=True, slots=True)
class KeyPressed:
    """A key went down. `repeat` is True for the auto-repeat presses a held key makes."""

    key: Key
    mods: int = 0
    repeat: bool = False
    scancode: int = 0


@dataclass(frozen=True, slots=True)
class KeyReleased:
    """A key came up."""

    key: Key
    mods: int = 0
    scancode: int = 0


@dataclass(frozen=True, slots=True)
class TextTyped:
    """Text typed by the user, already composed by the platform (UTF-8 decoded).

    (Called TextInput before, a name it shared with the widget `guikit.TextInput`; the old
    name still works for one release, with a DeprecationWarning.)
    """

    text: str


@dataclass(frozen=True, slots=True)
class TextEditing:
    """An IME composition in progress (SDL_TEXTEDITING): not yet text, shown underlined.

    Attributes:
        text: the composition so far ("" when it was cancelled or committed).
        start: where the caret sits inside the composition, in characters.
        length: how many characters from `start` are selected in the composition.
    """

    text: str
    start: int = 0
    length: int = 0


@dataclass(frozen=True, slots=True)
class MouseMoved:
    """The pointer moved to (x, y), in window pixels from the top-left corner."""

    x: float
    y: float


@dataclass(frozen=True, slots=True)
class MouseButtonPressed:
    """A mouse button went down at (x, y), in window pixels."""

    x: float
    y: float
    button: int = 1


@dataclass(frozen=True, slots=True)
class MouseButtonReleased:
    """A mouse button came up at (x, y), in window pixels."""

    x: float
    y: float
    button: int = 1


@dataclass(frozen=True, slots=True)
class MouseWheel:
    """The wheel turned; positive dy scrolls up (away from the user)."""

    dx: float
    dy: float


@dataclass(frozen=True, slots=True)
class Resized:
    """The window's drawable area changed size (in framebuffer pixels)."""

    width: int
    height: int


@dataclass(frozen=True, slots=True)
class ControllerButtonPressed:
    """A controller button went down; `repeat` marks guikit's own auto-repeat of a held one.

    Attributes:
        button: which button (a ControllerButton value).
        controller: SDL's joystick instance id of the controller.
        repeat: True for the repeats guikit's timer makes while the button is held.
        from_stick: True when guikit's repeat timer made it from the left stick leaning
            (a D-pad direction for menu navigation), not from the button itself; a game
            reads the stick as an axis and skips these.
    """

    button: ControllerButton
    controller: int = 0
    repeat: bool = False
    from_stick: bool = False


@dataclass(frozen=True, slots=True)
class ControllerButtonReleased:
    """A controller button came up (`from_stick`: the left stick stopped leaning that way)."""

    button: ControllerButton
    controller: int = 0
    from_stick: bool = False


@dataclass(frozen=True, slots=True)
class ControllerAxisMoved:
    """A controller axis moved; `value` is in -1..1 (triggers 0..1), y down is positive."""

    axis: ControllerAxis
    value: float
    controller: int = 0


@dataclass(frozen=True, slots=True)
class ControllerAdded:
    """A game controller was plugged in (or found at start); `controller` is its instance id."""

    controller: int


@dataclass(frozen=True, slots=True)
class ControllerRemoved:
    """A game controller was unplugged."""

    controller: int


@dataclass(frozen=True, slots=True)
class Quit:
    """The user asked to close the window."""


Event = (
    KeyPressed
    | KeyReleased
    | TextTyped
    | TextEditing
    | MouseMoved
    | MouseButtonPressed
    | MouseButtonReleased
    | MouseWheel
    | Resized
    | ControllerButtonPressed
    | ControllerButtonReleased
    | ControllerAxisMoved
    | ControllerAdded
    | ControllerRemoved
    | Quit
)
"""Any guikit event."""

__all__ = [
    "ControllerAdded",
    "ControllerAxis",
    "ControllerAxisMoved",
    "ControllerButton",
    "ControllerButtonPressed",
    "ControllerButtonReleased",
    "ControllerRemoved",
    "Event",
    "Key",
    "KeyMod",
    "KeyPressed",
    "KeyReleased",
    "MouseButton",
    "MouseButtonPressed",
    "MouseButtonReleased",
    "MouseMoved",
    "MouseWheel",
    "Quit",
    "Resized",
    "TextEditing",
    "TextTyped",
]

if TYPE_CHECKING:
    TextInput = TextTyped
    """Deprecated: `TextTyped` (the widget of that name is `guikit.TextInput`)."""
else:
    __getattr__ = renamed("guikit.events", "TextInput", "TextTyped", TextTyped,
                          "the widget keeps the name guikit.TextInput")
