"""Input: guikit's events, UI actions, key bindings, repeat and the event guard.

- `events`: the backend-neutral events (`KeyPressed`, `MouseMoved`, `ControllerButton`...).
- `actions`: UI actions (`UIAction`, `UIActions`): what an input means to the GUI.
- `bindings`: `KeyBindings`, actions bound to keys and controller buttons, saved safely.
- `repeat`: `RepeatTimer`, repeats of held controller buttons and the stick as a D-pad.
- `event_guard`: `EventGuard`, events with impossible numbers clamped or dropped.

The old module paths (`guikit.events`, `guikit.actions`, `guikit.repeat`,
`guikit.event_guard`) still import the same modules (see `guikit._moved`), and
`guikit.input` itself still offers what it did: the key bindings' names.
"""

from __future__ import annotations

from guikit.input.bindings import (
    CONFIG_DIR_ENV,
    RESERVED_BUTTONS,
    RESERVED_KEYS,
    Binding,
    Input,
    KeyBindings,
    UnknownActionError,
    action_name,
    as_input,
    config_dir,
)

__all__ = [
    "CONFIG_DIR_ENV",
    "RESERVED_BUTTONS",
    "RESERVED_KEYS",
    "Binding",
    "Input",
    "KeyBindings",
    "UnknownActionError",
    "action_name",
    "as_input",
    "config_dir",
]
