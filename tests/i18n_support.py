"""Catalogs for the i18n tests: .po text compiled with Babel into a gettext folder layout."""

from __future__ import annotations

import io
from pathlib import Path

import pytest
from babel.messages.mofile import write_mo
from babel.messages.pofile import read_po

from guikit import i18n


@pytest.fixture
def fresh_i18n():
    """English with no catalogs, before and after the test (the localizer is the process's)."""
    i18n.reset()
    yield
    i18n.reset()

PLURAL_FORMS = {
    "de": "nplurals=2; plural=(n != 1);",
    "ar": ("nplurals=6; plural=(n==0 ? 0 : n==1 ? 1 : n==2 ? 2 : n%100>=3 && n%100<=10 ? 3 : "
           "n%100>=11 ? 4 : 5);"),
    "ja": "nplurals=1; plural=0;",
}


def po_text(language: str, entries: str) -> str:
    """A .po file for `language` with its header and `entries` (msgid/msgstr lines)."""
    forms = PLURAL_FORMS.get(language, "nplurals=2; plural=(n != 1);")
    return (f'msgid ""\nmsgstr ""\n"Language: {language}\\n"\n'
            f'"Content-Type: text/plain; charset=UTF-8\\n"\n"Plural-Forms: {forms}\\n"\n\n'
            + entries)


def write_catalog(folder: Path, domain: str, language: str, entries: str) -> Path:
    """Compile `entries` into `<folder>/<language>/LC_MESSAGES/<domain>.mo`."""
    catalog = read_po(io.StringIO(po_text(language, entries)), locale=language)
    path = folder / language / "LC_MESSAGES" / f"{domain}.mo"
    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("wb") as file:
        write_mo(file, catalog)
    return path


GERMAN = '''
msgid "Play"
msgstr "Spielen"

msgid "Settings"
msgstr "Einstellungen"

msgid "Score {score}"
msgstr "Punkte {score}"

msgid "{name} is now on {key}"
msgstr "{name} liegt jetzt auf {key}"

msgid "Return"
msgstr "Eingabe"

msgid "{key}: rebind"
msgstr "{key}: neu belegen"

msgid "{n} orb left"
msgid_plural "{n} orbs left"
msgstr[0] "noch eine Kugel"
msgstr[1] "noch {n} Kugeln"
'''

ARABIC = '''
msgid "Play"
msgstr "العب"

msgid "{n} orb left"
msgid_plural "{n} orbs left"
msgstr[0] "لم تبقَ أي كرة"
msgstr[1] "بقيت كرة واحدة"
msgstr[2] "بقيت كرتان"
msgstr[3] "بقيت {n} كرات"
msgstr[4] "بقيت {n} كرة"
msgstr[5] "بقيت {n} كرة"
'''

JAPANESE = '''
msgid "Play"
msgstr "プレイ"

msgid "{n} orb left"
msgid_plural "{n} orbs left"
msgstr[0] "残り{n}個"
'''


def game_catalogs(folder: Path, domain: str = "game") -> Path:
    """German, Arabic and Japanese catalogs of a small game in `folder`."""
    write_catalog(folder, domain, "de", GERMAN)
    write_catalog(folder, domain, "ar", ARABIC)
    write_catalog(folder, domain, "ja", JAPANESE)
    return folder
