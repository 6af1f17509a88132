"""guikit.i18n: catalogs, tr/ntr, plural rules, Msg, pseudolocalization, the live registry and
bad catalogs (issue 23 item 4 and its bad-input cases)."""

from __future__ import annotations

import gc
import warnings

import pytest
from i18n_support import fresh_i18n, game_catalogs, write_catalog  # noqa: F401 (a fixture)

from guikit import i18n
from guikit.i18n import Msg, PluralMsg, TranslationWarning, live, ntr, tr

pytestmark = pytest.mark.usefixtures("fresh_i18n")


@pytest.fixture
def game(tmp_path):
    folder = game_catalogs(tmp_path / "locale")
    assert i18n.load_catalogs(folder, "game") == ["ar", "de", "ja"]
    return folder


def _orbs(n: int) -> str:
    return ntr("{n} orb left", "{n} orbs left", n)


# ------------------------------------------------------------------ languages and lookup
def test_the_source_language_shows_messages_as_written_with_their_fields():
    assert i18n.current_language() == "en"
    assert tr("Score {score}", score=120) == "Score 120"
    assert [_orbs(n) for n in (0, 1, 2)] == ["0 orbs left", "1 orb left", "2 orbs left"]


def test_a_loaded_language_translates_and_lists_itself(game):
    assert i18n.available_languages() == ["ar", "de", "en", "ja", "pseudo"]
    i18n.set_language("de")
    assert i18n.current_language() == "de"
    assert tr("Play") == "Spielen"
    assert tr("Score {score}", score=7) == "Punkte 7"
    assert tr("Not in the catalog") == "Not in the catalog"
    i18n.set_language("ja")
    assert tr("Play") == "プレイ"


def test_a_regional_code_is_served_by_its_language(game):
    i18n.set_language("de-AT")
    assert i18n.current_language() == "de_AT"
    assert tr("Play") == "Spielen"


def test_german_plural_forms(game):
    i18n.set_language("de")
    assert [_orbs(n) for n in (0, 1, 2, 21)] == [
        "noch 0 Kugeln", "noch eine Kugel", "noch 2 Kugeln", "noch 21 Kugeln"]


def test_arabic_has_six_plural_forms_chosen_by_its_rule(game):
    i18n.set_language("ar")
    forms = {n: _orbs(n) for n in (0, 1, 2, 3, 10, 11, 99, 100, 102, 103, 111)}
    assert forms[0] == "لم تبقَ أي كرة"
    assert forms[1] == "بقيت كرة واحدة"
    assert forms[2] == "بقيت كرتان"
    for n in (3, 10, 103):  # 3 to 10 (of each hundred): the plural
        assert forms[n] == f"بقيت {n} كرات"
    for n in (11, 99, 111, 100, 102):  # 11 to 99, and round hundreds: the singular noun
        assert forms[n] == f"بقيت {n} كرة"
    assert len({text.replace(str(n), "#") for n, text in forms.items()}) == 5  # 4 and 5 read alike


def test_japanese_has_one_form(game):
    i18n.set_language("ja")
    assert [_orbs(n) for n in (1, 5)] == ["残り1個", "残り5個"]


def test_direction_follows_the_language(game):
    assert i18n.direction() == "ltr"
    i18n.set_language("ar")
    assert i18n.direction() == "rtl"
    assert [i18n.direction(code) for code in ("he", "fa", "ur_PK", "de", "ja")] == [
        "rtl", "rtl", "rtl", "ltr", "ltr"]


# ------------------------------------------------------------------ Msg
def test_a_msg_is_translated_whenever_it_is_shown(game):
    play = Msg("Play")
    left = PluralMsg("{n} orb left", "{n} orbs left", 2)
    assert (str(play), str(left)) == ("Play", "2 orbs left")
    i18n.set_language("de")
    assert (str(play), str(left), f"{play:>9}") == ("Spielen", "noch 2 Kugeln", "  Spielen")
    assert str(left.with_fields(n=1)) == "noch eine Kugel"


def test_a_msg_field_may_be_a_msg(game):
    notice = Msg("{key}: rebind", key=Msg("Return"))
    i18n.set_language("de")
    assert str(notice) == "Eingabe: neu belegen"


def test_msgs_compare_by_text_and_fields():
    assert Msg("Play") == Msg("Play")
    assert Msg("Score {score}", score=1) != Msg("Score {score}", score=2)
    assert Msg("Play") != "Play"
    assert len({Msg("Play"), Msg("Play"), PluralMsg("{n} a", "{n} b", 1)}) == 2


# ------------------------------------------------------------------ the caller's mistakes
def test_a_field_the_caller_did_not_give_is_named_in_every_language(game):
    with pytest.raises(TypeError, match=r"'Score \{score\}' needs the field \{score\}"):
        tr("Score {score}", points=3)
    i18n.set_language("de")
    with pytest.raises(TypeError, match=r"\{score\}.*given: points"):
        str(Msg("Score {score}", points=3))


def test_a_plural_count_must_be_a_whole_number():
    assert ntr("{n} orb", "{n} orbs", 2.0) == "2 orbs"
    with pytest.raises(TypeError, match=r"whole number, got 2\.5"):
        ntr("{n} orb", "{n} orbs", 2.5)
    with pytest.raises(TypeError, match="whole number"):
        ntr("{n} orb", "{n} orbs", "2")


def test_messages_must_be_strings():
    with pytest.raises(TypeError, match="a string, got int"):
        Msg(3)
    with pytest.raises(TypeError, match="language code is a string"):
        i18n.set_language(None)


# ------------------------------------------------------------------ bad input
def test_an_unknown_language_raises_listing_the_available_ones(game):
    for code in ("xx", "klingon", "", "de_"):
        with pytest.raises(ValueError) as raised:
            i18n.set_language(code)
        assert "available languages are ar, de, en, ja, pseudo" in str(raised.value)
        assert repr(code) in str(raised.value)
    assert i18n.current_language() == "en"


def test_a_missing_catalog_falls_back_to_the_message_with_one_warning(game, tmp_path):
    write_catalog(tmp_path / "plugin", "plugin", "de", 'msgid "Bake"\nmsgstr "Backen"\n')
    i18n.load_catalogs(tmp_path / "plugin", "plugin")
    with pytest.warns(TranslationWarning) as caught:
        i18n.set_language("ja")
    assert len(caught) == 1
    text = str(caught[0].message)
    assert "no 'ja' catalog for the domain 'plugin'" in text
    assert str(tmp_path / "plugin" / "ja" / "LC_MESSAGES" / "plugin.mo") in text
    assert tr("Bake") == "Bake" and tr("Play") == "プレイ"
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        i18n.set_language("de")
        i18n.set_language("ja")  # reported once, not on every switch
        assert tr("Bake") == "Bake"


def test_a_folder_with_no_catalogs_is_one_warning_and_messages_show_untranslated(tmp_path):
    with pytest.warns(TranslationWarning, match="no catalogs for the domain 'game'.*does not "
                                                "exist") as caught:
        assert i18n.load_catalogs(tmp_path / "nowhere", "game") == []
    assert len(caught) == 1
    assert tr("Play") == "Play"
    write_catalog(tmp_path / "other", "other", "de", 'msgid "Play"\nmsgstr "Spielen"\n')
    i18n.load_catalogs(tmp_path / "other", "other")
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # the missing folder is not reported again
        i18n.set_language("de")
    assert tr("Play") == "Spielen"


def test_an_unreadable_catalog_is_named_and_the_others_load(tmp_path):
    folder = game_catalogs(tmp_path / "locale")
    broken = folder / "de" / "LC_MESSAGES" / "game.mo"
    broken.write_bytes(b"\x00garbage, not a catalog")
    with pytest.warns(TranslationWarning, match=r"cannot read a catalog.*de.LC_MESSAGES.game"
                                                r"\.mo"):
        assert i18n.load_catalogs(folder, "game") == ["ar", "ja"]
    i18n.set_language("ar")
    assert tr("Play") == "العب"
    with pytest.raises(ValueError, match="available languages are ar, en, ja, pseudo"):
        i18n.set_language("de")


def test_a_truncated_catalog_is_reported_not_raised(tmp_path):
    path = write_catalog(tmp_path, "game", "de", 'msgid "Play"\nmsgstr "Spielen"\n')
    path.write_bytes(path.read_bytes()[:30])
    with pytest.warns(TranslationWarning) as caught:
        assert i18n.load_catalogs(tmp_path, "game") == []
    assert [str(warning.message).split(":")[1] for warning in caught] == [
        " cannot read a catalog, left out", " no catalogs for the domain 'game'"]


@pytest.mark.parametrize(("translation", "problem"), [
    ("Punkte {points}", "misses {score} and adds {points}"),
    ("Punkte", "misses {score}"),
    ("Punkte {score} von {total}", "adds {total}"),
    ("Punkte {score", "malformed format string"),
    ("Punkte {0}", "positional field"),
])
def test_a_translation_whose_fields_differ_is_reported_and_the_message_shown(
        tmp_path, translation, problem):
    write_catalog(tmp_path, "game", "de", f'msgid "Score {{score}}"\nmsgstr "{translation}"\n')
    i18n.load_catalogs(tmp_path, "game")
    i18n.set_language("de")
    with pytest.warns(TranslationWarning) as caught:
        assert tr("Score {score}", score=5) == "Score 5"
        assert tr("Score {score}", score=6) == "Score 6"
    assert len(caught) == 1
    text = str(caught[0].message)
    assert "the 'de' translation of 'Score {score}'" in text and problem in text
    [line] = i18n.check_catalogs()
    assert line.startswith("game (de): the translation of 'Score {score}' ") and problem in line


def test_a_translation_that_cannot_be_filled_in_is_reported(tmp_path):
    write_catalog(tmp_path, "game", "de", 'msgid "Hi {name}"\nmsgstr "Hallo {name:d}"\n')
    i18n.load_catalogs(tmp_path, "game")
    i18n.set_language("de")
    with pytest.warns(TranslationWarning, match="'Hi {name}' cannot be filled in"):
        assert tr("Hi {name}", name="Ada") == "Hi Ada"


def test_a_plural_form_may_leave_out_the_count_but_not_another_field(tmp_path):
    entries = ('msgid "{name} has {n} orb"\nmsgid_plural "{name} has {n} orbs"\n'
               'msgstr[0] "{name} hat eine Kugel"\nmsgstr[1] "Sie hat {n} Kugeln"\n')
    write_catalog(tmp_path, "game", "de", entries)
    i18n.load_catalogs(tmp_path, "game")
    i18n.set_language("de")
    assert ntr("{name} has {n} orb", "{name} has {n} orbs", 1, name="Ada") == "Ada hat eine Kugel"
    with pytest.warns(TranslationWarning, match="misses {name}"):
        assert ntr("{name} has {n} orb", "{name} has {n} orbs", 3, name="Ada") == "Ada has 3 orbs"
    assert i18n.check_catalogs() == [
        "game (de): plural form 1 of '{name} has {n} orb' misses {name}"]


def test_loading_a_domain_again_replaces_it_and_shows_the_new_text(tmp_path):
    write_catalog(tmp_path, "game", "de", 'msgid "Play"\nmsgstr "Spielen"\n')
    i18n.load_catalogs(tmp_path, "game")
    i18n.set_language("de")
    play = Msg("Play")
    write_catalog(tmp_path, "game", "de", 'msgid "Play"\nmsgstr "Los"\n')
    i18n.load_catalogs(tmp_path, "game")
    assert str(play) == "Los"


def test_load_catalogs_checks_its_arguments(tmp_path):
    with pytest.raises(TypeError, match="folder must be a path"):
        i18n.load_catalogs(3, "game")
    with pytest.raises(TypeError, match="domain must be a string"):
        i18n.load_catalogs(tmp_path, None)
    for domain in ("", "a/b", ".."):
        with pytest.raises(ValueError, match="domain must be a file name"):
            i18n.load_catalogs(tmp_path, domain)


# ------------------------------------------------------------------ pseudolocalization
def test_pseudo_accents_lengthens_and_brackets_every_message():
    i18n.set_language("pseudo")
    for message in ("Play", "Quit the game?", "Return or A: rebind   Q/E or LB/RB: tabs",
                    "Mouse sensitivity"):
        shown = tr(message)
        assert shown.startswith("[") and shown.endswith("]")
        inner = shown[1:-1]
        assert len(inner) >= 1.4 * len(message)
        assert not any(char.isascii() and char.isalpha() for char in inner), shown
    assert tr("Play") == "[Ṕļààýý]"


def test_pseudo_keeps_fields_braces_and_plurals():
    i18n.set_language("pseudo")
    assert tr("Score {score}", score=12) == "[Šĉööŕéé 12~]"
    assert tr("{{literal}} {x}", x="X") == "[{ļííţééŕààļ} X ~]"
    assert _orbs(1).startswith("[1 ööŕƀ") and _orbs(3).startswith("[3 ööŕƀš")
    assert i18n.pseudolocalize("Tab\nnext") == "[Ţààƀ\nñééẋţ ~]"


def test_pseudo_in_markup_brackets_with_lb_and_rb_even_when_only_the_fields_bring_tags():
    from guikit import RichText

    i18n.set_language("pseudo")
    key = "[color=#ffcc00][b]Escape[/b][/color]"
    plain = tr("{key} pauses", key=key)
    assert plain.startswith("[[color=")  # as plain text: bare brackets (a Label's)
    with i18n.markup_messages():
        assert tr("{key} pauses", key=key) == f"[lb]{key} ṕààüüšééš[rb]"
        assert tr("[b]Play[/b]") == "[b][lb]Ṕļààýý[rb][/b]"  # tags of its own: as before
        assert ntr("{n} orb", "{n} orbs", 3).startswith("[lb]3 ööŕƀš")
        # a message among the fields is resolved as markup too
        assert tr("{what} now", what=Msg("{key} pauses", key=key)).startswith("[lb][lb][color=")
    assert tr("{key} pauses", key=key) == plain  # outside the block: plain again
    text = RichText([Msg("{key} pauses", key=key), "\n", Msg("Play")])
    assert text.parse_errors == ()
    assert text.plain_text == "[Escape ṕààüüšééš]\n[Ṕļààýý]"
    i18n.set_language("en")
    assert text.plain_text == "Escape pauses\nPlay"


# ------------------------------------------------------------------ the live registry
class Holder:
    """Anything with an attribute set through `live.localize`, as widget texts are."""

    def __init__(self, text):
        self.changes = 0
        self.text = text

    @property
    def text(self):
        return self._text

    @text.setter
    def text(self, value):
        value = live.localize(self, "text", value)
        if getattr(self, "_text", None) != value:
            self._text = value
            self.changes += 1


def test_set_language_shows_every_live_message_again(game):
    play, options = Holder(Msg("Play")), Holder([Msg("Play"), "fixed"])
    plain = Holder("Play")
    i18n.set_language("de")
    assert play.text == "Spielen" and options.text == ["Spielen", "fixed"]
    assert plain.text == "Play"
    changes = play.changes
    i18n.set_language("de")  # no change, no work
    i18n.set_language("de_DE")  # another code, the same text: the holder sees no change
    assert play.changes == changes
    i18n.set_language("en")
    assert play.text == "Play" and options.text == ["Play", "fixed"]


def test_a_plain_string_ends_the_message(game):
    holder = Holder(Msg("Play"))
    holder.text = "Custom"
    assert holder not in live.holders()
    i18n.set_language("de")
    assert holder.text == "Custom"


def test_holders_are_held_weakly(game):
    holders = [Holder(Msg("Play")) for _ in range(3)]
    assert all(holder in live.holders() for holder in holders)
    del holders
    gc.collect()
    assert not any(isinstance(holder, Holder) for holder in live.holders())
    i18n.set_language("de")


def test_a_holder_that_raises_is_reported_and_the_others_still_change(game):
    class Fussy(Holder):
        @Holder.text.setter
        def text(self, value):
            if getattr(self, "_text", None) is not None and live.resolve(value) != "Play":
                raise ValueError("no translations here")
            Holder.text.fset(self, value)

    fussy, fine = Fussy(Msg("Play")), Holder(Msg("Play"))
    with pytest.warns(TranslationWarning,
                      match="could not show the text of a .*Fussy .*no translations"):
        i18n.set_language("de")
    assert fine.text == "Spielen" and fussy.text == "Play"


def test_language_change_listeners(game):
    seen = []

    class Screen:
        def changed(self, language):
            seen.append(language)

    screen = Screen()
    subscription = i18n.on_language_change(screen.changed)
    i18n.set_language("ar")
    assert seen == ["ar"] and subscription.active
    del screen
    gc.collect()
    i18n.set_language("de")
    assert seen == ["ar"] and not subscription.active
    calls = []
    other = i18n.on_language_change(calls.append)
    i18n.set_language("ja")
    other.cancel()
    other.cancel()
    i18n.set_language("de")
    assert calls == ["ja"]


# ------------------------------------------------------------------ names
def test_language_names_and_the_system_language(monkeypatch):
    assert [i18n.language_name(code) for code in ("en", "de", "ar", "ja", "de_AT", "zz")] == [
        "English", "Deutsch", "العربية", "日本語", "Deutsch", "zz"]
    for variable in ("LANGUAGE", "LC_ALL", "LC_MESSAGES", "LANG"):
        monkeypatch.delenv(variable, raising=False)
    assert i18n.system_language(["de", "en"]) == "en"
    monkeypatch.setenv("LANG", "de_AT.UTF-8")
    assert i18n.system_language(["de", "en"]) == "de"
    monkeypatch.setenv("LANGUAGE", "fr:ja")
    assert i18n.system_language(["de", "en", "ja"]) == "ja"
    monkeypatch.setenv("LANGUAGE", "")
    monkeypatch.setenv("LC_ALL", "C")
    assert i18n.system_language(["de", "en"], default="en") == "en"
