"""The demo's catalogs: German, Arabic and Japanese complete, their fields right, compiled."""

from __future__ import annotations

from pathlib import Path

import pytest
from i18n_support import fresh_i18n  # noqa: F401 (the fixture)

from guikit import i18n
from guikit.i18n import tools

ROOT = Path(__file__).resolve().parents[2]
LAYOUT = tools.Layout(ROOT / "demo" / "data" / "locale", "demo")


pytestmark = pytest.mark.usefixtures("fresh_i18n")


def test_the_demo_ships_german_arabic_and_japanese():
    assert LAYOUT.languages() == ["ar", "de", "ja"]
    assert i18n.load_catalogs(LAYOUT.folder, "demo") == ["ar", "de", "ja"]
    assert i18n.check_catalogs() == []


def test_every_message_of_the_code_is_extracted_translated_and_compiled():
    # A message added to the demo without its three translations fails here: run
    # python -m guikit.i18n extract/update, translate, compile (docs/i18n.md).
    assert tools.check(LAYOUT, [ROOT / "demo", ROOT / "states"], base=ROOT) == []


def test_the_plural_rules_are_the_languages_own():
    i18n.load_catalogs(LAYOUT.folder, "demo")
    forms = {}
    for language in ("de", "ar", "ja"):
        i18n.set_language(language)
        forms[language] = [i18n.ntr("{n} orb  {time}", "{n} orbs  {time}", n, time="1:05")
                           for n in (0, 1, 2, 3, 11, 100)]
    assert forms["de"][:3] == ["0 Kugeln  1:05", "1 Kugel  1:05", "2 Kugeln  1:05"]
    rlm = "\u200f"  # the right-to-left mark before a form that starts with its number
    assert forms["ar"] == [f"{rlm}0 كرة  1:05", "كرة واحدة  1:05", "كرتان  1:05",
                           f"{rlm}3 كرات  1:05", f"{rlm}11 كرة  1:05", f"{rlm}100 كرة  1:05"]
    assert forms["ja"][1:3] == ["オーブ1  1:05", "オーブ2  1:05"]


@pytest.mark.parametrize("bold", [False, True])
def test_every_translated_character_has_a_glyph_in_the_shipped_fonts(bold):
    from babel.messages.pofile import read_po

    from guikit.text.font import default_font

    font = default_font(bold=bold)
    missing = {}
    for language in LAYOUT.languages():
        with LAYOUT.po(language).open("rb") as file:
            catalog = read_po(file)
        for message in catalog:
            texts = [message.string] if isinstance(message.string, str) else message.string
            for char in "".join(texts or []):
                if not char.isspace() and font.resolve(char) is None:
                    missing.setdefault(language, set()).add(char)
    assert missing == {}
