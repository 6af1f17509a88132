"""guikit.i18n: translated widget text on gettext, switched live, with pseudolocalization.

A game loads its compiled catalogs once, gives its widgets `Msg`s, and sets the
language whenever the player picks one::

    from guikit.i18n import Msg, PluralMsg, load_catalogs, set_language

    load_catalogs(Path(__file__).parent / "locale", "mygame")
    play = Button(Msg("Play"))
    orbs = Label(PluralMsg("{n} orb left", "{n} orbs left", 3))
    set_language("de")          # every live Msg is shown again in German, at once

- `tr(msgid, **fields)` and `ntr(singular, plural, n, **fields)` translate now and
  return a string; `Msg` and `PluralMsg` translate whenever they are shown.
- Plural forms follow each catalog's `Plural-Forms` rule (German two, Japanese
  one, Arabic six).
- `set_language("pseudo")` shows every message accented, about 40% longer and in
  brackets, to find text that a longer language would cut off (`[lb]`/`[rb]` in
  messages resolved as RichText markup: `markup_messages()`).
- `direction()` is "rtl" for Arabic, Hebrew, Persian, Urdu...: layouts mirror.
- Bad catalogs never stop a game: a missing or unreadable catalog, or a
  translation whose `{fields}` differ from its message's, is reported once (a
  `TranslationWarning`) and the message shows in English. An unknown language
  code raises a ValueError listing the available ones.

docs/i18n.md has the whole story: catalogs and their tools, plural rules,
pseudolocalization and right-to-left layouts.
"""

from __future__ import annotations

import os
from collections.abc import Callable
from contextlib import AbstractContextManager

from guikit.i18n import live
from guikit.i18n.fields import FieldError, field_names
from guikit.i18n.localizer import (
    PSEUDO,
    RTL_LANGUAGES,
    SOURCE_LANGUAGE,
    Localizer,
    Subscription,
    TranslationWarning,
    default,
)
from guikit.i18n.message import N_, Msg, PluralMsg, ntr, tr
from guikit.i18n.names import AUTONYMS, language_name, system_language
from guikit.i18n.pseudo import pseudolocalize


def load_catalogs(folder: str | os.PathLike[str], domain: str) -> list[str]:
    """Read `domain`'s compiled catalogs from `folder` (`<folder>/<lang>/LC_MESSAGES/
    <domain>.mo`) and return the languages found.

    Loading a domain again replaces its catalogs (and shows live messages again when
    the current language's changed). A missing folder, or a domain with no catalog
    there, is reported once and its messages show untranslated. See
    `Localizer.load_catalogs`.
    """
    return default.load_catalogs(folder, domain)


def set_language(code: str) -> None:
    """Show every message in `code` from now on, live widgets at once.

    Raises:
        ValueError: when no loaded catalog serves `code` (the message lists the
            available languages).

    See `Localizer.set_language`.
    """
    default.set_language(code)


def current_language() -> str:
    """The language messages are shown in ("en" until `set_language`)."""
    return default.current_language()


def available_languages() -> list[str]:
    """Every language `set_language` takes now, sorted (always "en" and "pseudo")."""
    return default.available_languages()


def direction(code: str | None = None) -> str:
    """"rtl" when `code` (None: the current language) is written right to left, else "ltr"."""
    return default.direction(code)


def on_language_change(callback: Callable[[str], object]) -> Subscription:
    """Call `callback(language)` after each change of language (a bound method is held
    weakly). Widgets given `Msg`s need none: they follow by themselves."""
    return default.on_language_change(callback)


def check_catalogs() -> list[str]:
    """Every problem of the loaded catalogs, one line each (translations whose fields differ
    from their message's, unreadable files); empty when all is well."""
    return default.check_catalogs()


def markup_messages() -> AbstractContextManager[None]:
    """A `with` block whose messages are resolved as RichText markup: pseudolocalization
    brackets them with ``[lb]``/``[rb]`` (RichText's markup setter resolves its messages
    in one). See `Localizer.markup`."""
    return default.markup()


def reset() -> None:
    """Back to English with no catalogs loaded (for tests and tools)."""
    default.reset()


__all__ = [
    "AUTONYMS",
    "N_",
    "PSEUDO",
    "RTL_LANGUAGES",
    "SOURCE_LANGUAGE",
    "FieldError",
    "Localizer",
    "Msg",
    "PluralMsg",
    "Subscription",
    "TranslationWarning",
    "available_languages",
    "check_catalogs",
    "current_language",
    "direction",
    "field_names",
    "language_name",
    "live",
    "load_catalogs",
    "markup_messages",
    "ntr",
    "on_language_change",
    "pseudolocalize",
    "reset",
    "set_language",
    "system_language",
    "tr",
]
