"""The catalog tools (python -m guikit.i18n extract/init/update/compile/check) on a small game."""

from __future__ import annotations

from pathlib import Path

import pytest
from babel.messages.pofile import read_po, write_po
from i18n_support import fresh_i18n  # noqa: F401 (the fixture)

from guikit import i18n
from guikit.i18n import tools
from guikit.i18n.__main__ import main

GAME = '''\
from guikit.i18n import Msg, N_, PluralMsg, tr

CAPTIONS = (N_("Play"), N_("Quit"))
# TRANSLATORS: the score on the HUD
SCORE = Msg("Score {score}", score=0)
LEFT = PluralMsg("{n} orb left", "{n} orbs left", 3)
print(tr("Saved"))
'''


pytestmark = pytest.mark.usefixtures("fresh_i18n")


@pytest.fixture
def game(tmp_path, monkeypatch) -> tools.Layout:
    monkeypatch.chdir(tmp_path)
    (tmp_path / "game").mkdir()
    (tmp_path / "game" / "main.py").write_text(GAME, encoding="utf-8")
    return tools.Layout(Path("locale"), "game")


def _translate(path: Path, translations: dict[str, object]) -> None:
    with path.open("rb") as file:
        catalog = read_po(file)
    for message in catalog:
        key = message.id if isinstance(message.id, str) else message.id[0]
        if key in translations:
            message.string = translations[key]
            message.flags.discard("fuzzy")
    with path.open("wb") as file:
        write_po(file, catalog, include_lineno=False)


GERMAN = {"Play": "Spielen", "Quit": "Beenden", "Score {score}": "Punkte {score}",
          "{n} orb left": ("noch eine Kugel", "noch {n} Kugeln"), "Saved": "Gespeichert"}


def test_extract_finds_every_kind_of_message_with_translator_comments(game):
    assert tools.write_template(game, ["game"])
    text = game.template.read_text(encoding="utf-8")
    for line in ('msgid "Play"', 'msgid "Quit"', 'msgid "Score {score}"', 'msgid "Saved"',
                 'msgid "{n} orb left"', 'msgid_plural "{n} orbs left"',
                 "#. the score on the HUD", "#: game/main.py"):
        assert line in text
    assert "main.py:" not in text  # no line numbers: moving code does not touch the catalogs
    assert not tools.write_template(game, ["game"])  # the same messages: left as it is


def test_init_translate_compile_check_and_the_game_reads_it(game):
    tools.write_template(game, ["game"])
    po = tools.init_language(game, "de")
    assert "Plural-Forms: nplurals=2; plural=(n != 1);" in po.read_text(encoding="utf-8")
    assert sorted(problem.split(": ", 1)[1] for problem in tools.check(game, ["game"])) == [
        "'Play' is not translated", "'Quit' is not translated", "'Saved' is not translated",
        "'Score {score}' is not translated", "'{n} orb left' needs 2 plural form(s), has 0",
        "missing (run compile)"]
    _translate(po, GERMAN)
    assert tools.compile_all(game) == [game.mo("de")]
    assert tools.check(game, ["game"]) == []
    i18n.load_catalogs(game.folder, "game")
    i18n.set_language("de")
    assert i18n.tr("Score {score}", score=3) == "Punkte 3"
    assert i18n.ntr("{n} orb left", "{n} orbs left", 1) == "noch eine Kugel"


def test_arabic_starts_with_six_plural_forms(game):
    tools.write_template(game, ["game"])
    po = tools.init_language(game, "ar")
    assert "nplurals=6" in po.read_text(encoding="utf-8")
    _translate(po, {"{n} orb left": ("لا كرات", "كرة", "كرتان", "{n} كرات", "{n} كرة")})
    assert any("needs 6 plural form(s), has 5" in line for line in tools.check(game, ["game"]))
    with pytest.raises(FileExistsError, match="run update"):
        tools.init_language(game, "ar")


def test_check_finds_what_the_code_changed_and_update_carries_it(game):
    tools.write_template(game, ["game"])
    _translate(tools.init_language(game, "de"), GERMAN)
    tools.compile_all(game)
    source = Path("game") / "main.py"
    source.write_text(GAME.replace('tr("Saved")', 'tr("Saved to {path}", path="x")')
                      .replace('"Score {score}"', '"Score: {score}"'), encoding="utf-8")
    problems = tools.check(game, ["game"])
    assert any("lacks 'Saved to {path}'" in line for line in problems)
    assert any("keeps 'Saved'" in line for line in problems)
    tools.write_template(game, ["game"])
    assert tools.update(game) == [game.po("de")]
    problems = tools.check(game, ["game"])
    # Babel offers the old translation of a close message as a fuzzy guess, for a
    # translator to look at; a new message is untranslated; the .mo is behind.
    assert sorted(line.split(": ", 1)[1] for line in problems) == [
        "'Saved to {path}' is not translated",
        "'Score: {score}' is fuzzy (review it, then drop the fuzzy flag)",
        "differs from game.po (run compile)"]


def test_check_finds_fields_that_differ(game):
    tools.write_template(game, ["game"])
    _translate(tools.init_language(game, "de"), {**GERMAN, "Score {score}": "Punkte {punkte}"})
    tools.compile_all(game)
    assert tools.check(game, ["game"]) == [
        f"{game.po('de')}: 'Score {{score}}': the translation misses {{score}} and adds "
        "{punkte}"]


def test_an_arabic_translation_must_start_right_to_left(game):
    tools.write_template(game, ["game"])
    _translate(tools.init_language(game, "ar"), {
        "Play": "العب", "Quit": "خروج", "Saved": "Esc للحفظ",  # starts with a Latin word
        "Score {score}": "{score} نقطة",  # starts with a field (a number: neutral)
        "{n} orb left": ("\u200f{n} كرة", "كرة", "كرتان", "{n} كرات", "{n} كرة", "{n} كرة")})
    tools.compile_all(game)
    problems = [line.split(": ", 1)[1] for line in tools.check(game, ["game"])]
    starts = [line for line in problems if "starts left to right" in line]
    assert sorted(line.split("'")[1] for line in starts) == [
        "Saved", "Score {score}", "{n} orb left"]


def test_the_command_line(game, capsys):
    assert main(["extract", "--domain", "game", "--folder", "locale", "game"]) == 0
    assert main(["init", "--domain", "game", "--folder", "locale", "de"]) == 0
    assert main(["compile", "--domain", "game", "--folder", "locale"]) == 0
    assert main(["check", "--domain", "game", "--folder", "locale", "game"]) == 1
    assert "5 problem(s) in locale (game)" in capsys.readouterr().out
    assert main(["check", "--domain", "game", "--folder", "locale"]) == 2
