"""The demo's languages: its catalogs, the Language setting, and switching at once.

The catalogs (domain "demo") are compiled gettext files in the demo package's
``data/locale`` folder, made with ``python -m guikit.i18n`` (docs/i18n.md). The
Language setting is saved in settings.json; "" (the default) means the player's
system language when the demo has it, else English.
"""

from __future__ import annotations

import logging
from pathlib import Path
from typing import Any

from guikit import i18n

logger = logging.getLogger(__name__)

DOMAIN = "demo"
LANGUAGES = ("en", "de", "ar", "ja")
"""The languages the Language setting offers, in its order."""


def load_catalogs(folder: Path) -> list[str]:
    """Read the demo's compiled catalogs from `folder` (a missing folder warns once and the
    game plays in English)."""
    return i18n.load_catalogs(folder, DOMAIN)


def chosen(setting: str) -> str:
    """The language a Language setting means: itself, or for "" the system's (else English)."""
    if setting:
        return setting
    return i18n.system_language(i18n.available_languages(), default=i18n.SOURCE_LANGUAGE)


def apply(context: Any) -> str:
    """Show the game in the context's Language setting, at once; returns the language used.

    A language the catalogs cannot serve (a settings file naming one this build lacks)
    logs one warning and the game shows English.
    """
    setting = getattr(getattr(context, "preferences", None), "language", "")
    language = chosen(setting)
    try:
        i18n.set_language(language)
    except ValueError as error:
        logger.warning("the Language setting %r cannot be shown (%s); showing English",
                       setting, error)
        language = i18n.SOURCE_LANGUAGE
        i18n.set_language(language)
    return language


def options() -> list[tuple[str, str]]:
    """(code, the language's own name) for each language offered and available."""
    available = set(i18n.available_languages())
    return [(code, i18n.language_name(code)) for code in LANGUAGES if code in available]


__all__ = ["DOMAIN", "LANGUAGES", "apply", "chosen", "load_catalogs", "options"]
