"""Key bindings a player can change, saved as JSON, and where to keep them.

`KeyBindings` maps game actions to keys, after the SFML book's Player key map,
with its hole fixed: assigning a key that another action already has *swaps*
the two actions' keys, so no action is ever silently left unbound.

Actions are strings or Enum members. In the file an action is written by its
name: a string as itself, an Enum member as its `.name` (so renaming the label
an Enum carries as its value never invalidates saved files). Keys are written
by their `Key` member name ("W", "LSHIFT"); loading also accepts display names
("Left Shift"), so a hand-edited file may use either.
"""

from __future__ import annotations

import contextlib
import enum
import json
import logging
import os
import tempfile
from collections.abc import Collection, Iterator, Mapping
from pathlib import Path
from typing import Any, Generic, TypeVar

from guikit.events import Key

logger = logging.getLogger(__name__)

Action = TypeVar("Action")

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


def _coerce_key(key: Key | int, what: str) -> Key:
    if isinstance(key, Key):
        return key
    if isinstance(key, int) and not isinstance(key, bool):
        try:
            return Key(key)
        except ValueError:
            pass
    raise ValueError(f"{what}: {key!r} is not a guikit.events.Key")


class KeyBindings(Generic[Action]):
    """Which key triggers each action.

    Args:
        defaults: action to Key, in the order the actions should be listed. Each
            action must be a string or an Enum member; no two actions may share a key.

    Raises:
        TypeError: when an action is neither a string nor an Enum member.
        ValueError: when a value is not a Key, two actions share a key, or two
            actions would be saved under the same name.
    """

    problems: tuple[str, ...] = ()
    """What `load` found wrong with the file it read (empty when all was well)."""

    def __init__(self, defaults: Mapping[Action, Key]) -> None:
        checked: dict[Action, Key] = {}
        names: dict[str, Action] = {}
        owners: dict[Key, Action] = {}
        for action, key in defaults.items():
            if not isinstance(action, str | enum.Enum):
                raise TypeError(f"action {action!r} is neither a string nor an Enum member")
            key = _coerce_key(key, f"default key of action {action_name(action)!r}")
            name = action_name(action)
            if name in names:
                raise ValueError(f"actions {names[name]!r} and {action!r} share the name {name!r}")
            if key in owners:
                raise ValueError(f"actions {owners[key]!r} and {action!r} share the default key "
                                 f"{key.display_name!r}")
            names[name] = action
            owners[key] = action
            checked[action] = key
        self._defaults: dict[Action, Key] = checked
        self._by_name = names
        self._keys: dict[Action, Key] = dict(checked)

    # -- lookups ------------------------------------------------------------------------------

    @property
    def actions(self) -> tuple[Action, ...]:
        """The actions, in the order of the defaults."""
        return tuple(self._defaults)

    @property
    def defaults(self) -> dict[Action, Key]:
        """A copy of the default keys."""
        return dict(self._defaults)

    def key_for(self, action: Action) -> Key | None:
        """The key bound to `action`, or None for an action these bindings do not have."""
        return self._keys.get(action)

    def action_for(self, key: Key | int) -> Action | None:
        """The action bound to `key`, or None when no action has it."""
        for action, bound in self._keys.items():
            if bound == key:
                return action
        return None

    def action_named(self, name: str) -> Action | None:
        """The action saved under `name` (see `action_name`), or None."""
        return self._by_name.get(name)

    def is_held(self, action: Action, keys_down: Collection[Key | int]) -> bool:
        """True when the key bound to `action` is among `keys_down` (real-time input).

        Args:
            action: the action to test.
            keys_down: the keys held now, e.g. tracked from KeyPressed/KeyReleased.
        """
        key = self._keys.get(action)
        return key is not None and key in keys_down

    def items(self) -> Iterator[tuple[Action, Key]]:
        """(action, key) pairs, in the order of the actions."""
        return iter(list(self._keys.items()))

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, KeyBindings):
            return NotImplemented
        return list(self._keys.items()) == list(other._keys.items())

    __hash__ = None  # type: ignore[assignment]  # mutable

    def __repr__(self) -> str:
        pairs = ", ".join(f"{action_name(a)}={k.name}" for a, k in self._keys.items())
        return f"KeyBindings({pairs})"

    # -- changes ------------------------------------------------------------------------------

    def assign(self, action: Action, key: Key | int) -> Action | None:
        """Bind `key` to `action`, swapping with the action that had it.

        Args:
            action: the action to rebind.
            key: its new key.

        Returns:
            The other action that had `key` (it now has `action`'s old key), or None
            when no other action had it.

        Raises:
            KeyError: naming the action and the known ones, for an unknown action.
            ValueError: when `key` is not a Key.
        """
        if action not in self._keys:
            known = ", ".join(repr(a) for a in self._keys)
            raise KeyError(f"unknown action {action!r} (known: {known})")
        key = _coerce_key(key, f"key for action {action_name(action)!r}")
        previous = self._keys[action]
        other = self.action_for(key)
        if other == action:
            return None
        self._keys[action] = key
        if other is not None:
            self._keys[other] = previous
        return other

    def reset(self) -> None:
        """Bind every action to its default key again."""
        self._keys = dict(self._defaults)

    # -- files --------------------------------------------------------------------------------

    def to_dict(self) -> dict[str, Any]:
        """What `save` writes: action name to Key member name, in action order."""
        return {action_name(action): key.name for action, key in self._keys.items()}

    def save(self, path: str | os.PathLike[str]) -> None:
        """Write the bindings as JSON, atomically.

        The JSON goes to a temporary file beside `path`, is flushed to disk, and then
        replaces `path` with os.replace, so a crash or error mid-write leaves the
        previous file whole. Missing parent directories are created.

        Args:
            path: the file to write.

        Raises:
            OSError: when the directory or file cannot be written (the old file stays).
            TypeError, ValueError: when `to_dict` gives what JSON cannot hold.
        """
        target = Path(path)
        target.parent.mkdir(parents=True, exist_ok=True)
        handle, temp_name = tempfile.mkstemp(prefix=target.name + ".", suffix=".tmp",
                                             dir=target.parent)
        try:
            with os.fdopen(handle, "w", encoding="utf-8") as stream:
                json.dump(self.to_dict(), stream, indent=2)
                stream.write("\n")
                stream.flush()
                os.fsync(stream.fileno())
            os.replace(temp_name, target)
        except BaseException:
            _remove_quietly(temp_name)
            raise

    @classmethod
    def load(cls, path: str | os.PathLike[str],
             defaults: Mapping[Action, Key]) -> KeyBindings[Action]:
        """Read bindings saved by `save`; never raises for a bad or missing file.

        A missing file gives the defaults. A file that cannot be read or parsed, or
        entries naming an unknown action or key (or giving one key to two actions),
        give the defaults for what is bad: the good entries are kept, the bad file is
        moved aside to ``path + ".bad"`` for the player to inspect, and a warning
        naming the file and the bad entries is logged. Save again to write a clean
        file (the demo does so at once).

        Args:
            path: the file to read.
            defaults: as for the constructor.

        Returns:
            The loaded bindings; `problems` on it lists what was wrong with the file.
        """
        bindings = cls(defaults)
        target = Path(path)
        try:
            text = target.read_text(encoding="utf-8")
        except FileNotFoundError:
            return bindings
        except (OSError, UnicodeDecodeError) as error:
            bindings._reject_file(target, [f"cannot read it: {error}"])
            return bindings
        try:
            data = json.loads(text)
        except json.JSONDecodeError as error:
            bindings._reject_file(target, [f"not valid JSON: {error}"])
            return bindings
        if not isinstance(data, dict):
            bindings._reject_file(target, [f"expected a JSON object, found {type(data).__name__}"])
            return bindings
        problems = bindings._apply_saved(data)
        if problems:
            bindings._reject_file(target, problems)
        return bindings

    def _apply_saved(self, data: dict[str, Any]) -> list[str]:
        problems: list[str] = []
        wanted: dict[Action, Key] = {}
        claimed: dict[Key, str] = {}
        for name, key_name in data.items():
            action = self._by_name.get(name)
            if action is None:
                problems.append(f"unknown action {name!r}")
                continue
            if not isinstance(key_name, str):
                problems.append(f"action {name!r}: key {key_name!r} is not a key name")
                continue
            try:
                key = Key.from_name(key_name)
            except ValueError:
                problems.append(f"action {name!r}: unknown key name {key_name!r}")
                continue
            if key in claimed:
                problems.append(f"action {name!r}: key {key_name!r} is already bound to "
                                f"{claimed[key]!r}")
                continue
            claimed[key] = name
            wanted[action] = key
        # Good entries win over defaults; assign's swap keeps every action bound.
        for action, key in wanted.items():
            self.assign(action, key)
        return problems

    def _reject_file(self, target: Path, problems: list[str]) -> None:
        self.problems = tuple(problems)
        bad = Path(str(target) + ".bad")
        try:
            os.replace(target, bad)
            kept = f"kept as {bad}"
        except OSError as error:
            kept = f"could not be moved to {bad}: {error}"
        logger.warning("key bindings file %s is bad (%s); using defaults for what is bad; "
                       "the file %s", target, "; ".join(problems), kept)


def _remove_quietly(name: str) -> None:
    with contextlib.suppress(OSError):
        os.unlink(name)


__all__ = ["CONFIG_DIR_ENV", "KeyBindings", "action_name", "config_dir"]
