"""The demo's player actions and their default keys and gamepad buttons.

Settings lists the actions in this order. In the bindings file an action is
saved by its member name (MOVE_FORWARD), so the label it shows ("Move Forward")
can change without invalidating saved files.
"""

from __future__ import annotations

import contextlib
import enum
from pathlib import Path

from guikit.events import ControllerButton, Key
from guikit.i18n import N_, Msg
from guikit.input import KeyBindings, config_dir

APP_NAME = "guikit-demo"
"""The directory name of the demo's settings in the user's configuration directory."""

BINDINGS_FILE = "keys.json"
"""The bindings file's name inside the configuration directory."""


class Action(enum.Enum):
    """What the player can do in the demo; the value is the label people see."""

    MOVE_FORWARD = N_("Move Forward")
    MOVE_BACK = N_("Move Back")
    MOVE_LEFT = N_("Move Left")
    MOVE_RIGHT = N_("Move Right")
    MOVE_UP = N_("Move Up")
    MOVE_DOWN = N_("Move Down")
    NEXT_AO_MODE = N_("Next AO Mode")
    DEBUG_VIEW = N_("Debug View")
    PAUSE_LIGHTS = N_("Pause Lights")
    TOGGLE_PANEL = N_("Toggle Panel")

    @property
    def label(self) -> str:
        """The name shown to the player, in English (the msgid of `message`)."""
        return self.value

    @property
    def message(self) -> Msg:
        """The name shown to the player, in the language of the moment."""
        return Msg(self.value)


DEFAULT_KEYS: dict[Action, Key] = {
    Action.MOVE_FORWARD: Key.W,
    Action.MOVE_BACK: Key.S,
    Action.MOVE_LEFT: Key.A,
    Action.MOVE_RIGHT: Key.D,
    Action.MOVE_UP: Key.E,
    Action.MOVE_DOWN: Key.Q,
    Action.NEXT_AO_MODE: Key.M,
    Action.DEBUG_VIEW: Key.V,
    Action.PAUSE_LIGHTS: Key.L,
    Action.TOGGLE_PANEL: Key.TAB,
}
"""The keys a new player starts with, in the order Settings lists them."""

DEFAULT_BUTTONS: dict[Action, ControllerButton] = {
    Action.MOVE_FORWARD: ControllerButton.DPAD_UP,
    Action.MOVE_BACK: ControllerButton.DPAD_DOWN,
    Action.MOVE_LEFT: ControllerButton.DPAD_LEFT,
    Action.MOVE_RIGHT: ControllerButton.DPAD_RIGHT,
    Action.MOVE_UP: ControllerButton.RIGHT_SHOULDER,
    Action.MOVE_DOWN: ControllerButton.LEFT_SHOULDER,
    Action.NEXT_AO_MODE: ControllerButton.Y,
    Action.DEBUG_VIEW: ControllerButton.BACK,
    Action.PAUSE_LIGHTS: ControllerButton.X,
    Action.TOGGLE_PANEL: ControllerButton.LEFT_STICK,
}
"""The gamepad buttons a new player starts with (B and Start stay free: back and pause)."""

DEFAULT_BINDINGS: dict[Action, tuple[Key | ControllerButton, ...]] = {
    action: (key, DEFAULT_BUTTONS[action]) for action, key in DEFAULT_KEYS.items()
}
"""Every action's default key and gamepad button: what the demo's bindings start from."""


def bindings_path(directory: str | Path | None = None) -> Path:
    """Where the demo keeps its key bindings.

    Args:
        directory: the configuration directory to use instead of the user's one.
    """
    return config_dir(APP_NAME, directory) / BINDINGS_FILE


def load_bindings(path: Path) -> KeyBindings[Action]:
    """The saved bindings, or the defaults; a bad file is set aside and rewritten clean."""
    bindings = KeyBindings.load(path, DEFAULT_BINDINGS)
    if bindings.problems:
        # load already logged the bad file; if the clean copy cannot be written
        # either, the game plays on with what it has.
        with contextlib.suppress(OSError):
            bindings.save(path)
    return bindings


__all__ = ["APP_NAME", "BINDINGS_FILE", "DEFAULT_BINDINGS", "DEFAULT_BUTTONS", "DEFAULT_KEYS",
           "Action", "bindings_path", "load_bindings"]
