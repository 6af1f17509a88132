"""Bindings a player can change: keys and controller buttons per action, saved as JSON.

`KeyBindings` maps actions to the inputs that trigger them, after the SFML
book's Player key map, with its hole fixed: assigning an input that another
action already has *swaps* the two, so no action is ever silently left
unbound. Each action may have several keys and several controller buttons
(`UIActions` in guikit.actions is one of these, so a game rebinds its menu
keys and gamepad buttons exactly as it rebinds its own actions).

Actions are strings or Enum members. In the file an action is written by its
name: a string as itself, an Enum member as its `.name` (so renaming the label
an Enum carries as its value never invalidates saved files). Keys are written
by their `Key` member name ("W", "LSHIFT") and buttons by their
`ControllerButton` name ("DPAD_UP"); loading also accepts display names
("Left Shift", "D-pad Up"), so a hand-edited file may use either. Files of the
first, key-only format (``{"MOVE_FORWARD": "W"}``) keep loading.

Reserved inputs can never be bound: by default `Key.UNKNOWN` (no name to save
it under), `Key.ESCAPE` (it cancels a rebinding and opens the game's menu) and
the controller buttons B (cancels, as Escape does), START (the menu button) and
GUIDE (the system takes it). `UIActions` reserves only `Key.UNKNOWN`, since
Escape and B are the UI's own cancel.
"""

from __future__ import annotations

import enum
import logging
import os
from collections.abc import Collection, Iterable, Iterator, Mapping
from pathlib import Path
from typing import Any, Generic, TypeVar, cast

from guikit import savefile
from guikit.input import _bindings_io as files
from guikit.input.events import (
    ControllerButton,
    ControllerButtonPressed,
    ControllerButtonReleased,
    Key,
    KeyPressed,
    KeyReleased,
)

# The name it logged under before the move into guikit/input/ (hosts may filter on it).
logger = logging.getLogger("guikit.input")

Action = TypeVar("Action")

Input = Key | ControllerButton
"""Something a player presses: a keyboard key or a game controller button."""

Binding = Key | ControllerButton | int | Iterable[Key | ControllerButton | int]
"""What the defaults give an action: one input, or several (an int is a keycode)."""

RESERVED_KEYS: frozenset[Key] = frozenset({Key.UNKNOWN, Key.ESCAPE})
"""Keys `KeyBindings` refuses by default (see the module documentation)."""

RESERVED_BUTTONS: frozenset[ControllerButton] = frozenset(
    {ControllerButton.B, ControllerButton.START, ControllerButton.GUIDE})
"""Controller buttons `KeyBindings` refuses by default."""

CONFIG_DIR_ENV = "GUIKIT_CONFIG_DIR"
"""Environment variable that overrides `config_dir` for every application."""


def config_dir(app_name: str, override: str | os.PathLike[str] | None = None) -> Path:
    """The directory an application keeps its settings in (not created here).

    The first that applies wins: `override`; the environment variable
    ``GUIKIT_CONFIG_DIR``; platformdirs' user configuration directory for
    `app_name`; the XDG rule (``$XDG_CONFIG_HOME/app_name`` or
    ``~/.config/app_name``) where platformdirs is not installed.

    Args:
        app_name: the application's directory name, e.g. "guikit-demo".
        override: an explicit directory, e.g. from a ``--config-dir`` option.

    Returns:
        The directory path.
    """
    if override is not None:
        return Path(override)
    from_env = os.environ.get(CONFIG_DIR_ENV)
    if from_env:
        return Path(from_env)
    try:
        import platformdirs
    except ImportError:
        base = os.environ.get("XDG_CONFIG_HOME") or os.path.join(os.path.expanduser("~"), ".config")
        return Path(base) / app_name
    return Path(platformdirs.user_config_dir(app_name, appauthor=False))


def action_name(action: Any) -> str:
    """The name an action is saved under: an Enum member's name, or the string itself."""
    if isinstance(action, enum.Enum):
        return action.name
    return str(action)



class UnknownActionError(KeyError, ValueError):
    """An action these bindings do not have (a KeyError for old callers, a ValueError too)."""

    def __str__(self) -> str:
        return str(self.args[0]) if self.args else "unknown action"


def as_input(code: Key | ControllerButton | int, what: str) -> Input:
    """The Key or ControllerButton `code` stands for; a plain int is read as an SDL keycode.

    Raises:
        ValueError: naming `what` and the value when it is neither.
    """
    if isinstance(code, Key | ControllerButton):
        return code
    if isinstance(code, int) and not isinstance(code, bool):
        try:
            return Key(code)
        except ValueError:
            pass
    raise ValueError(f"{what}: {code!r} is not a guikit.events.Key or ControllerButton")


def _inputs_of(binding: Binding, what: str) -> tuple[Input, ...]:
    if isinstance(binding, int):
        return (as_input(binding, what),)
    if isinstance(binding, str | bytes) or not isinstance(binding, Iterable):
        raise ValueError(f"{what}: {binding!r} is not a guikit.events.Key or ControllerButton")
    return tuple(as_input(code, what) for code in binding)


def _display(code: Input) -> str:
    return code.display_name


def _kind(code: Input) -> str:
    return "buttons" if isinstance(code, ControllerButton) else "keys"


class KeyBindings(Generic[Action]):
    """Which keys and controller buttons trigger each action.

    Args:
        defaults: action to its default input(s): a Key, a ControllerButton, or
            an iterable of both, in the order the actions should be listed. Each
            action must be a string or an Enum member; no two actions may share
            an input; an action may have none.
        reserved_keys: keys that may never be bound (`RESERVED_KEYS` if None).
        reserved_buttons: controller buttons that may never be bound
            (`RESERVED_BUTTONS` if None).

    Raises:
        TypeError: when an action is neither a string nor an Enum member.
        ValueError: when a value is not a Key or ControllerButton, two actions
            share an input, a default is reserved, or two actions would be saved
            under the same name.
    """

    problems: tuple[str, ...] = ()
    """What `load` found wrong with the file it read (empty when all was well)."""

    def __init__(self, defaults: Mapping[Action, Binding], *,
                 reserved_keys: Collection[Key] | None = None,
                 reserved_buttons: Collection[ControllerButton] | None = None) -> None:
        # Kept apart: Key.TAB == ControllerButton.LEFT_SHOULDER == 9, so one set would merge them.
        self._reserved_keys = frozenset(
            Key(as_input(key, "reserved key")) for key in
            (RESERVED_KEYS if reserved_keys is None else reserved_keys))
        self._reserved_buttons = frozenset(
            ControllerButton(button) for button in
            (RESERVED_BUTTONS if reserved_buttons is None else reserved_buttons))
        checked: dict[Action, tuple[Input, ...]] = {}
        names: dict[str, Action] = {}
        owners: dict[tuple[str, Input], Action] = {}
        for action, binding in defaults.items():
            if not isinstance(action, str | enum.Enum):
                raise TypeError(f"action {action!r} is neither a string nor an Enum member")
            name = action_name(action)
            inputs = _inputs_of(binding, f"default input of action {name!r}")
            if name in names:
                raise ValueError(f"actions {names[name]!r} and {action!r} share the name {name!r}")
            for code in inputs:
                self._refuse_reserved(code, f"default of action {name!r}")
                owner = owners.setdefault((_kind(code), code), action)
                if owner != action:
                    what = "key" if isinstance(code, Key) else "button"
                    raise ValueError(f"actions {owner!r} and {action!r} share the default {what} "
                                     f"{_display(code)!r}")
            names[name] = action
            # Deduplicated by kind too: Key.TAB == ControllerButton.LEFT_SHOULDER == 9.
            checked[action] = tuple({(_kind(c), c): c for c in inputs}.values())
        self._defaults = checked
        self._by_name = names
        self._set_all(checked)

    def _set_all(self, table: Mapping[Action, tuple[Input, ...]]) -> None:
        self._keys: dict[Action, list[Key]] = {}
        self._buttons: dict[Action, list[ControllerButton]] = {}
        for action, inputs in table.items():
            self._keys[action] = [code for code in inputs if isinstance(code, Key)]
            self._buttons[action] = [code for code in inputs if isinstance(code, ControllerButton)]
        self._reindex()

    def _reindex(self) -> None:
        """Rebuild the input -> action lookups (an event lookup is one dict access)."""
        self._key_owner = {key: a for a, keys in self._keys.items() for key in keys}
        self._button_owner = {b: a for a, buttons in self._buttons.items() for b in buttons}
        self._version = getattr(self, "_version", 0) + 1

    @property
    def version(self) -> int:
        """A number that grows with every change of the bindings (for caches of lookups)."""
        return self._version

    def _refuse_reserved(self, code: Input, what: str) -> None:
        if self.is_reserved(code):
            reserved = ", ".join(_display(c) for c in self.reserved)
            raise ValueError(f"{what}: {_display(code)!r} is reserved and cannot be bound "
                             f"(reserved: {reserved})")

    # -- lookups ------------------------------------------------------------------------------

    @property
    def actions(self) -> tuple[Action, ...]:
        """The actions, in the order of the defaults."""
        return tuple(self._defaults)

    @property
    def defaults(self) -> dict[Action, tuple[Input, ...]]:
        """A copy of the default inputs of each action (keys and buttons)."""
        return dict(self._defaults)

    @property
    def reserved(self) -> tuple[Input, ...]:
        """The keys and controller buttons that can never be bound."""
        return (*sorted(self._reserved_keys), *sorted(self._reserved_buttons))

    def is_reserved(self, code: Input) -> bool:
        """Whether `code` (a Key or ControllerButton) is one that cannot be bound."""
        if isinstance(code, ControllerButton):
            return code in self._reserved_buttons
        return code in self._reserved_keys

    def key_for(self, action: Action) -> Key | None:
        """The first key bound to `action`, or None (no key, or an action these lack)."""
        keys = self._keys.get(action)
        return keys[0] if keys else None

    def keys_for(self, action: Action) -> tuple[Key, ...]:
        """Every key bound to `action`, first first (empty for an unknown action)."""
        return tuple(self._keys.get(action, ()))

    def button_for(self, action: Action) -> ControllerButton | None:
        """The first controller button bound to `action`, or None."""
        buttons = self._buttons.get(action)
        return buttons[0] if buttons else None

    def buttons_for(self, action: Action) -> tuple[ControllerButton, ...]:
        """Every controller button bound to `action`."""
        return tuple(self._buttons.get(action, ()))

    def action_for(self, code: Key | ControllerButton | int) -> Action | None:
        """The action bound to a key or controller button, or None when no action has it.

        A plain int is read as a keycode; pass a ControllerButton for a button.
        """
        if isinstance(code, ControllerButton):
            return self._button_owner.get(code)
        # A plain int finds its Key: an IntEnum member hashes and compares as its value.
        return cast("dict[int, Action]", self._key_owner).get(code)

    def action_for_event(self, event: object) -> Action | None:
        """The action a key or controller button event (press or release) is bound to."""
        if isinstance(event, KeyPressed | KeyReleased):
            return self._key_owner.get(event.key)
        if isinstance(event, ControllerButtonPressed | ControllerButtonReleased):
            return self._button_owner.get(event.button)
        return None

    def action_named(self, name: str) -> Action | None:
        """The action saved under `name` (see `action_name`), or None."""
        return self._by_name.get(name)

    def action_from_name(self, name: str) -> Action:
        """The action saved under `name`.

        Raises:
            ValueError: naming `name` and the known action names.
        """
        action = self._by_name.get(name)
        if action is None:
            raise UnknownActionError(f"unknown action {name!r}; known: {', '.join(self._by_name)}")
        return action

    def is_held(self, action: Action, keys_down: Collection[Key | int],
                buttons_down: Collection[ControllerButton] = ()) -> bool:
        """True when a key or button bound to `action` is held (real-time input).

        Args:
            action: the action to test.
            keys_down: the keys held now, e.g. tracked from KeyPressed/KeyReleased.
            buttons_down: the controller buttons held now.
        """
        keys = self._keys.get(action, ())
        buttons = self._buttons.get(action, ())
        return any(key in keys_down for key in keys) or any(b in buttons_down for b in buttons)

    def items(self) -> Iterator[tuple[Action, Key | None]]:
        """(action, first key) pairs, in the order of the actions."""
        return iter([(action, self.key_for(action)) for action in self._defaults])

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, KeyBindings):
            return NotImplemented
        return (list(self._keys.items()) == list(other._keys.items())
                and list(self._buttons.items()) == list(other._buttons.items()))

    __hash__ = None  # type: ignore[assignment]  # mutable

    def __repr__(self) -> str:
        parts = []
        for action in self._defaults:
            inputs = [k.name for k in self._keys[action]] + [b.name for b in self._buttons[action]]
            parts.append(f"{action_name(action)}={'+'.join(inputs) or '-'}")
        return f"KeyBindings({', '.join(parts)})"

    # -- changes ------------------------------------------------------------------------------

    def _check_action(self, action: Action) -> None:
        if action not in self._keys:
            known = ", ".join(repr(a) for a in self._keys)
            raise UnknownActionError(f"unknown action {action!r} (known: {known})")

    def assign(self, action: Action, code: Key | ControllerButton | int,
               index: int = 0) -> Action | None:
        """Bind a key or button to `action`, swapping with the action that had it.

        `code` replaces the `index`-th input of its kind (key or button) that
        `action` has, or is added when `action` has fewer. The action that had
        `code` gets the input it replaced; when there was none (a new slot) it
        just loses `code`.

        Args:
            action: the action to rebind.
            code: its new key (a Key or keycode) or controller button.
            index: which of the action's keys (or buttons) to replace; 0 is the first.

        Returns:
            The other action that had `code`, or None when no other action had it.

        Raises:
            UnknownActionError: (a KeyError and a ValueError) naming the action
                and the known ones, for an unknown action.
            ValueError: when `code` is neither a Key nor a ControllerButton, is
                reserved, or `index` is negative.
        """
        self._check_action(action)
        code = as_input(code, f"input for action {action_name(action)!r}")
        self._refuse_reserved(code, f"input for action {action_name(action)!r}")
        if index < 0:
            raise ValueError(f"index must not be negative, got {index}")
        table = self._buttons if isinstance(code, ControllerButton) else self._keys
        mine: list[Any] = table[action]
        if code in mine:
            return None
        replaced = mine[index] if index < len(mine) else None
        other = self.action_for(code)
        if replaced is None:
            mine.append(code)
        else:
            mine[index] = code
        if other is not None:
            theirs: list[Any] = table[other]
            slot = theirs.index(code)
            if replaced is None or replaced in theirs:
                del theirs[slot]
            else:
                theirs[slot] = replaced
        self._reindex()
        return other

    def unbind(self, action: Action, code: Key | ControllerButton | int) -> bool:
        """Take `code` away from `action`; True when it had it.

        Raises:
            UnknownActionError: for an unknown action.
        """
        self._check_action(action)
        code = as_input(code, f"input for action {action_name(action)!r}")
        if isinstance(code, ControllerButton):
            if code not in self._buttons[action]:
                return False
            self._buttons[action].remove(code)
        else:
            if code not in self._keys[action]:
                return False
            self._keys[action].remove(code)
        self._reindex()
        return True

    def reset(self) -> None:
        """Bind every action to its default inputs again."""
        self._set_all(self._defaults)

    # -- files --------------------------------------------------------------------------------

    def to_dict(self) -> dict[str, Any]:
        """What `save` writes (format 2): every action's key and button names, in order."""
        return files.format_2({
            action_name(action): {"keys": [key.name for key in self._keys[action]],
                                  "buttons": [b.name for b in self._buttons[action]]}
            for action in self._defaults
        })

    def save(self, path: str | os.PathLike[str]) -> None:
        """Write the bindings as JSON, atomically.

        The JSON goes to a temporary file beside `path`, is flushed to disk, and then
        replaces `path` with os.replace, so a crash or error mid-write leaves the
        previous file whole. Missing parent directories are created, and the
        temporaries of earlier saves that were killed mid-write are removed.

        Args:
            path: the file to write.

        Raises:
            OSError: when the directory or file cannot be written (the old file stays).
            TypeError, ValueError: when `to_dict` gives what JSON cannot hold.
        """
        savefile.write_json_atomically(Path(path), self.to_dict())

    @classmethod
    def load(cls, path: str | os.PathLike[str], defaults: Mapping[Action, Binding], *,
             reserved_keys: Collection[Key] | None = None,
             reserved_buttons: Collection[ControllerButton] | None = None,
             ) -> KeyBindings[Action]:
        """Read bindings saved by `save` (or by older guikit); never raises for a bad file.

        A missing file gives the defaults. A file that cannot be read or parsed
        (not UTF-8, not JSON, nested too deeply, over 1 MiB), or entries naming
        an unknown action, key or button, a reserved one, or one that another
        entry already took, give the defaults for what is bad: the good entries
        are kept, the bad file is moved aside to ``path + ".bad"`` for the
        player to inspect, and one warning naming the file and the bad entries
        is logged. A UTF-8 byte-order mark is fine. Temporaries that killed
        saves left beside the file are removed. Save again to write a clean
        file (the demo does so at once).

        Args:
            path: the file to read.
            defaults: as for the constructor.
            reserved_keys, reserved_buttons: as for the constructor.

        Returns:
            The loaded bindings; `problems` on it lists what was wrong with the file.

        Raises:
            TypeError, ValueError: only for bad `defaults` (a programming error).
        """
        bindings = cls(defaults, reserved_keys=reserved_keys, reserved_buttons=reserved_buttons)
        target = Path(path)
        savefile.remove_stale_temporaries(target)
        try:
            problems = bindings._read(target)
        except Exception as error:  # a settings file must never stop a game
            problems = [f"cannot be read: {type(error).__name__}: {error}"]
            bindings.reset()
        if problems:
            bindings._reject_file(target, problems)
        return bindings

    def _read(self, target: Path) -> list[str]:
        data, problems = savefile.read_json_object(target)
        if data is None:
            return problems
        entries, problems = files.saved_entries(data)
        return problems + self._apply_saved(entries)

    def _apply_saved(self, entries: list[files.SavedEntry]) -> list[str]:
        problems: list[str] = []
        wanted: list[tuple[Action, list[Input], str, bool]] = []
        claimed: dict[tuple[str, Input], str] = {}
        for entry in entries:
            action = self._by_name.get(entry.name)
            if action is None:
                problems.append(f"unknown action {entry.name!r}")
                continue
            for part, names in (("keys", entry.keys), ("buttons", entry.buttons)):
                if names is None:
                    continue
                good = self._parse_names(entry.name, part, names, claimed, problems)
                if good or not names:  # all-bad lists keep the defaults; [] unbinds on purpose
                    wanted.append((action, good, part, entry.whole))
        # Good entries win over defaults; assign's swap keeps the other actions bound.
        for action, inputs, part, whole in wanted:
            for index, code in enumerate(inputs):
                self.assign(action, code, index)
            if whole:  # the list is all the action has; a format-1 key replaces the first only
                table: dict[Action, list[Any]] = self._buttons if part == "buttons" else self._keys
                del table[action][len(inputs):]
        self._reindex()
        return problems

    def _parse_names(self, name: str, part: str, names: list[Any],
                     claimed: dict[tuple[str, Input], str], problems: list[str]) -> list[Input]:
        good: list[Input] = []
        what = "key" if part == "keys" else "button"
        for text in names:
            if not isinstance(text, str):
                problems.append(f"action {name!r}: {what} {text!r} is not a {what} name")
                continue
            try:
                code: Input = (Key.from_name(text) if part == "keys"
                               else ControllerButton.from_name(text))
            except ValueError:
                problems.append(f"action {name!r}: unknown {what} name {text!r}")
                continue
            if self.is_reserved(code):
                problems.append(f"action {name!r}: {what} {text!r} is reserved")
                continue
            owner = claimed.setdefault((part, code), name)
            if owner != name:
                problems.append(f"action {name!r}: {what} {text!r} is already bound to {owner!r}")
                continue
            if code not in good:
                good.append(code)
        return good

    def _reject_file(self, target: Path, problems: list[str]) -> None:
        self.problems = tuple(problems)
        kept = savefile.move_aside(target)
        logger.warning("key bindings file %s is bad (%s); using defaults for what is bad; "
                       "the file %s", target, "; ".join(problems), kept)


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
