"""The game in English, German, Arabic and Japanese (issue 23 item 6): the Language setting
switches every screen at once and is saved; every screen passes the player's-eye checks in
every language and pseudolocalized; the menu, Settings and HUD are drawn in each."""

from __future__ import annotations

import json
import logging
import os
import re
from pathlib import Path

import pytest

from demo import build_app, screens
from demo.game.preferences import preferences_path
from guikit import Selector, i18n
from guikit.events import Key
from guikit.imageio import load_image
from guikit.testing import Driver
from states import MENU, SETTINGS

LOOKED_AT = ("de", "ar", "ja", "pseudo")
BOX_SIZES = ((320, 180), (640, 360), (1280, 720), (1920, 1080))
"""The sizes the box checks run at in each language (English runs all six in
test_player_eye); the smallest is where a longer language runs out of room."""


@pytest.fixture(scope="module")
def app(tmp_path_factory):
    config = tmp_path_factory.mktemp("config")
    application = build_app(headless=True, size=(1280, 720), config_dir=config, vsync=False)
    yield application
    application.close()
    i18n.set_language("en")


@pytest.fixture(scope="module")
def shots_dir(tmp_path_factory) -> Path:
    wanted = os.environ.get("GUIKIT_SHOTS_DIR")
    return Path(wanted) if wanted else tmp_path_factory.mktemp("shots")


@pytest.mark.parametrize("language", LOOKED_AT)
def test_every_screen_fits_its_window_in_every_language(app, language):
    problems = []
    for size in BOX_SIZES:
        for name in screens.SCREENS:
            problems += screens.look_at(app, name, size, language=language).problems
    assert problems == []


@pytest.mark.parametrize("tab", ["settings-controls", "settings-graphics"])
def test_pseudo_at_320x180_stacks_each_settings_name_above_its_control(app, tab):
    look = screens.look_at(app, tab, (320, 180), language="pseudo", pixels=True)
    assert look.problems == []
    settings = app.stack.top
    page = settings.controls if tab == "settings-controls" else settings.graphics
    rows = page.rows
    assert all(row.stacked for row in rows)
    for row in rows:
        name, control = row.children[0], row.children[1]
        assert control.position[1] >= name.position[1] + name.size[1]  # under its name
    look = screens.look_at(app, tab, (1280, 720), language="pseudo", pixels=True)
    assert look.problems == [] and not any(row.stacked for row in page.rows)


HOW_TO_PLAY_WORDS = {"en": ("Flying", "Glowing orbs"), "de": ("Fliegen", "Leuchtende Kugeln"),
                     "ar": ("الطيران", "كرات متوهجة"), "ja": ("飛行", "光るオーブ")}


@pytest.mark.parametrize("language", sorted(HOW_TO_PLAY_WORDS))
def test_how_to_play_and_the_intro_show_their_markup_translated_and_within_bounds(app, language):
    for size in ((320, 180), (640, 360)):
        look = screens.look_at(app, "howtoplay", size, language=language, pixels=True)
        assert look.problems == []
    page = app.stack.top.page
    heading, paragraph = HOW_TO_PLAY_WORDS[language]
    assert heading in page.plain_text and paragraph in page.plain_text
    assert page.parse_errors == ()  # the translations kept their tags whole
    assert "[" not in page.plain_text  # no tag shown as text
    i18n.set_language("en" if language != "en" else "de")  # a live switch re-translates
    assert heading not in page.plain_text
    look = screens.look_at(app, "intro", (1280, 720), language=language)
    assert look.problems == []  # Japanese too: its lines are spaced by Noto Sans CJK
    intro = app.stack.top.text
    assert intro.parse_errors == () and "[" not in intro.plain_text
    assert (language == "en") == ("The arena wakes." in intro.plain_text)


def test_pseudo_keeps_the_markup_of_a_message_written_in_markup(app):
    screens.look_at(app, "howtoplay", (640, 360), language="pseudo")
    page = app.stack.top.page
    # Every message, those whose tags come only from their fields ("{escape} pauses")
    # too, is bracketed with [lb] and [rb]: no bare "[" starts a tag that is none.
    assert page.parse_errors == () and "Ƒļýý" in page.plain_text
    assert page.plain_text.count("[") == page.plain_text.count("]") == 8  # 8 messages
    assert "[url=" not in page.plain_text and len(page.links) >= 2


def test_pseudo_at_320x180_wraps_the_results_line_and_drops_the_score_tables_details(app):
    results = screens.look_at(app, "results", (320, 180), language="pseudo", pixels=True)
    assert results.problems == []
    saved = app.stack.top.detail_labels[2]
    assert saved.text.count("\n") == 1 and "WWWW" in saved.text  # two lines, both shown
    i18n.set_language("de")  # the wrapped line keeps its message: German, one line
    screens.frame(app)
    assert saved.text.startswith("Gespeichert als") and "\n" not in saved.text
    table = screens.look_at(app, "highscores", (320, 180), language="pseudo", pixels=True)
    assert table.problems == []
    rows = _score_rows(app)
    assert rows and all(row.texts[3] == "" for row in rows)  # no room for orbs and time
    screens.look_at(app, "highscores", (640, 360), language="pseudo", pixels=True)
    assert all(row.texts[3] != "" for row in _score_rows(app))
    i18n.set_language("en")


def test_the_tour_draws_the_menu_settings_and_the_hud_in_each_language(app, shots_dir):
    from demo.tour import LANGUAGE_SCREENS, LANGUAGE_SHOTS, Tour

    # Each one checked pixel by pixel as a player sees it (a problem raises TourError).
    shots = Tour(app, shots_dir).languages()
    languages, sizes = LANGUAGE_SHOTS
    assert languages == ("en", "de", "ar", "ja") and sizes == ((1280, 720), (320, 180))
    assert len(shots) == len(languages) * len(sizes) * len(LANGUAGE_SCREENS) == 24
    for path in shots:
        width, height = map(int, re.search(r"-(\d+)x(\d+)-", path.stem).groups())
        assert load_image(path).shape[:2] == (height, width)
    assert i18n.current_language() == "en"  # handed back as it was
    assert app.stack.top.state_id == "title"


def test_the_screens_speak_the_language_they_are_shown_in(app):
    menu = screens.show(app, "menu")
    i18n.set_language("ja")
    assert menu.heading.text == "メインメニュー"
    assert [button.text for button in menu.container.children] == [
        "プレイ", "ハイスコア", "設定", "遊び方", "終了"]
    i18n.set_language("ar")
    assert menu.heading.text == "القائمة الرئيسية"
    assert menu.root.is_layout_rtl
    settings = screens.show(app, "settings-graphics")
    settings.root.layout()
    names = settings.graphics.names
    assert names["language"].text == "اللغة" and names["fov"].text == "مجال الرؤية"
    assert settings.tabs.titles == ("التحكم", "الرسومات", "الصوت", "إمكانية الوصول")
    # Right to left: each row's name is right of its control.
    row_name, control = names["fov"], settings.graphics.controls["fov"]
    assert row_name.absolute_position[0] > control.absolute_position[0]
    game = screens.show(app, "game")
    app.run(frames=2)
    assert game.hud.score_label.text.startswith("النقاط")
    i18n.set_language("en")


def _score_rows(app):
    from states.highscores_state import ScoreRow

    return [row for row in app.stack.top.list_view.children if isinstance(row, ScoreRow)]


def _ids(app):
    return [state.state_id for state in app.stack.states]


def test_the_language_setting_switches_at_once_and_is_saved(tmp_path):
    app = build_app(headless=True, size=(1280, 720), config_dir=tmp_path, vsync=False)
    driver = Driver(app)
    try:
        assert i18n.current_language() == "en"
        driver.tap(Key.RETURN)  # title -> menu
        for _ in range(2):
            driver.tap(Key.DOWN)
        driver.tap(Key.RETURN)  # Settings
        driver.step(2)
        assert _ids(app) == [MENU, SETTINGS]
        settings = app.stack.top
        driver.tap(Key.E)  # Graphics
        chooser = settings.graphics.controls["language"]
        assert isinstance(chooser, Selector)
        assert chooser.options == ("English", "Deutsch", "العربية", "日本語")
        chooser.grab_focus()
        driver.tap(Key.RIGHT)  # Deutsch
        assert i18n.current_language() == "de"
        assert settings.heading.text == "Einstellungen"
        assert settings.back_button.text == "Zurück"
        assert chooser.value == "Deutsch"  # the chooser keeps its place
        saved = json.loads(preferences_path(tmp_path).read_text(encoding="utf-8"))
        assert saved["settings"]["language"] == "de"
        driver.tap(Key.ESCAPE)
        driver.step(2)
        assert app.stack.top.heading.text == "Hauptmenü"
    finally:
        app.close()
    i18n.set_language("en")
    again = build_app(headless=True, size=(640, 360), config_dir=tmp_path, vsync=False)
    try:
        assert i18n.current_language() == "de"  # the next start is German too
    finally:
        again.close()


def test_a_language_the_game_lacks_plays_in_english_with_one_warning(tmp_path, caplog):
    path = preferences_path(tmp_path)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps({"version": 1, "settings": {"language": "fr"}}),
                    encoding="utf-8")
    with caplog.at_level(logging.WARNING):
        app = build_app(headless=True, size=(320, 180), config_dir=tmp_path, vsync=False)
    try:
        assert i18n.current_language() == "en"
        lines = [r.getMessage() for r in caplog.records if "Language setting" in r.getMessage()]
        assert len(lines) == 1 and "'fr'" in lines[0] and "ar, de, en, ja" in lines[0]
    finally:
        app.close()


def test_a_bad_language_value_is_refused_and_the_rest_kept(tmp_path, caplog):
    path = preferences_path(tmp_path)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps({"version": 1, "settings": {"language": 12, "fov": 60}}),
                    encoding="utf-8")
    with caplog.at_level(logging.WARNING):
        app = build_app(headless=True, size=(320, 180), config_dir=tmp_path, vsync=False)
    try:
        assert app.context.preferences.language == "" and app.context.preferences.fov == 60
        assert any("language" in r.getMessage() for r in caplog.records)
    finally:
        app.close()

