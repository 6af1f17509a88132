"""Languages by their own names (autonyms), for a language menu, and the system's language."""

from __future__ import annotations

import os
from collections.abc import Iterable

from guikit.i18n.catalogs import fallbacks, normal_code

AUTONYMS = {
    "ar": "العربية", "bg": "Български", "bn": "বাংলা", "ca": "Català", "cs": "Čeština",
    "da": "Dansk", "de": "Deutsch", "el": "Ελληνικά", "en": "English", "es": "Español",
    "et": "Eesti", "fa": "فارسی", "fi": "Suomi", "fr": "Français", "he": "עברית",
    "hi": "हिन्दी", "hr": "Hrvatski", "hu": "Magyar", "id": "Bahasa Indonesia",
    "it": "Italiano", "ja": "日本語", "ko": "한국어", "lt": "Lietuvių", "lv": "Latviešu",
    "ms": "Bahasa Melayu", "nb": "Norsk bokmål", "nl": "Nederlands", "pl": "Polski",
    "pt": "Português", "pt_BR": "Português (Brasil)", "ro": "Română", "ru": "Русский",
    "sk": "Slovenčina", "sl": "Slovenščina", "sr": "Српски", "sv": "Svenska", "th": "ไทย",
    "tr": "Türkçe", "uk": "Українська", "ur": "اردو", "vi": "Tiếng Việt",
    "zh_CN": "简体中文", "zh_TW": "繁體中文", "pseudo": "[Ṕšééüüďöö]",
}
"""Each language in its own script, as a language menu lists it (generated once with
Babel's CLDR data, capitalised as a menu item starts)."""


def language_name(code: str) -> str:
    """`code`'s language in its own words ("de" -> "Deutsch"); the code itself when the table
    has no name for it (nor for its base language)."""
    normal = normal_code(code) if code != "pseudo" else "pseudo"
    if normal is None:
        return code
    for candidate in fallbacks(normal):
        if candidate in AUTONYMS:
            return AUTONYMS[candidate]
    return code


def system_language(available: Iterable[str], default: str = "en") -> str:
    """The first of the user's preferred languages that `available` serves, else `default`.

    Reads what gettext reads, in its order: LANGUAGE (a colon-separated list), LC_ALL,
    LC_MESSAGES, LANG ("de_DE.UTF-8" -> de_DE, served by "de").
    """
    offered = set(available)
    wanted: list[str] = []
    for variable in ("LANGUAGE", "LC_ALL", "LC_MESSAGES", "LANG"):
        value = os.environ.get(variable, "")
        if value:
            wanted.extend(value.split(":") if variable == "LANGUAGE" else [value])
            if variable != "LANGUAGE":
                break
    for entry in wanted:
        code = normal_code(entry.split(".", 1)[0])
        if code is None:
            continue  # "C", "POSIX"
        for candidate in fallbacks(code):
            if candidate in offered:
                return candidate
    return default


__all__ = ["AUTONYMS", "language_name", "system_language"]
