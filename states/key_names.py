"""Key and gamepad button names as the player reads them, in the language of the moment.

guikit names keys in English (`Key.display_name`: "Return", "Left Shift"), which is
also how the bindings file spells them. The demo shows the names that are words
translated ("Eingabe", "Umschalt links", "مسافة", "スペース"); letters, digits,
F-keys and the gamepad's lettered buttons (A, B, LB) stay as they are printed on
the keys.
"""

from __future__ import annotations

from guikit.events import ControllerButton, Key
from guikit.i18n import N_, Msg

WORDS = frozenset({
    N_("Return"), N_("Escape"), N_("Space"), N_("Backspace"), N_("Delete"), N_("Left"),
    N_("Right"), N_("Up"), N_("Down"), N_("Left Shift"), N_("Right Shift"), N_("Left Ctrl"),
    N_("Right Ctrl"), N_("Left Alt"), N_("Right Alt"), N_("Home"), N_("End"), N_("PageUp"),
    N_("PageDown"), N_("Insert"), N_("Left Shoulder"), N_("Right Shoulder"), N_("Left Stick"),
    N_("Right Stick"),
})
"""The English names (display names) that the demo's catalogs translate."""


def key_name(code: Key | ControllerButton) -> str | Msg:
    """`code`'s name for the player: a `Msg` for a name that is a word, else the name."""
    name = code.display_name
    return Msg(name) if name in WORDS else name


__all__ = ["WORDS", "key_name"]
