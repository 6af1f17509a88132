"""Every widget text takes a Msg, and set_language re-lays out a live screen (issue 23 item 4)."""

from __future__ import annotations

import gc
import weakref

import pytest
from i18n_support import write_catalog

from guikit import (
    Button,
    Checkbox,
    Dialog,
    Dropdown,
    Label,
    Selector,
    Slider,
    Tabs,
    TextInput,
    VBox,
    i18n,
)
from guikit.i18n import Msg, PluralMsg, live

GERMAN = '''
msgid "Play"
msgstr "Spielen"

msgid "Settings"
msgstr "Einstellungen"

msgid "Audio"
msgstr "Audio"

msgid "Controls"
msgstr "Steuerung"

msgid "Low"
msgstr "Niedrig"

msgid "High"
msgstr "Hoch"

msgid "Fullscreen"
msgstr "Vollbild"

msgid "Quit the game?"
msgstr "Spiel beenden?"

msgid "Your scores are saved."
msgstr "Deine Punkte sind gespeichert."

msgid "Quit"
msgstr "Beenden"

msgid "Cancel"
msgstr "Abbrechen"

msgid "How loud"
msgstr "Wie laut"

msgid "Your name"
msgstr "Dein Name"

msgid "Score {score}"
msgstr "Punkte {score}"

msgid "{n} orb left"
msgid_plural "{n} orbs left"
msgstr[0] "noch eine Kugel"
msgstr[1] "noch {n} Kugeln"
'''


@pytest.fixture(autouse=True)
def _german(tmp_path):
    i18n.reset()
    write_catalog(tmp_path, "game", "de", GERMAN)
    i18n.load_catalogs(tmp_path, "game")
    yield
    i18n.reset()


class CountingLabel(Label):
    """A Label that counts how often layout measures it."""

    measured = 0

    def measure(self, theme):
        self.measured += 1
        return super().measure(theme)


def _screen():
    screen = VBox(anchor="top_left", align="start")
    widgets = {
        "title": screen.pack(CountingLabel(Msg("Settings"))),
        "same": screen.pack(CountingLabel(Msg("Audio"))),
        "plain": screen.pack(CountingLabel("Plain text")),
        "score": screen.pack(Label(Msg("Score {score}", score=12))),
        "left": screen.pack(Label(PluralMsg("{n} orb left", "{n} orbs left", 1))),
        "play": screen.pack(Button(Msg("Play"))),
        "box": screen.pack(Checkbox(Msg("Fullscreen"), tooltip=Msg("How loud"))),
        "quality": screen.pack(Selector([Msg("Low"), Msg("High"), "Ultra"], 1)),
        "list": screen.pack(Dropdown([Msg("Low"), Msg("High")], 1, tooltip=Msg("How loud"))),
        "volume": screen.pack(Slider(0, 1, 0.5, tooltip=Msg("How loud"))),
        "name": screen.pack(TextInput(placeholder=Msg("Your name"))),
        "tabs": screen.pack(Tabs([(Msg("Controls"), VBox()), (Msg("Audio"), VBox())])),
    }
    screen.window_size = (1280, 720)
    screen.layout()
    return screen, widgets


def test_widgets_show_messages_in_the_current_language():
    _, w = _screen()
    assert w["title"].text == "Settings" and w["play"].text == "Play"
    assert w["quality"].options == ("Low", "High", "Ultra") and w["quality"].value == "High"
    assert w["tabs"].titles == ("Controls", "Audio")
    i18n.set_language("de")
    assert w["title"].text == "Einstellungen"
    assert w["score"].text == "Punkte 12" and w["left"].text == "noch eine Kugel"
    assert w["play"].text == "Spielen" and w["box"].text == "Vollbild"
    assert w["box"].tooltip == w["volume"].tooltip == w["list"].tooltip == "Wie laut"
    assert w["quality"].options == ("Niedrig", "Hoch", "Ultra")
    assert w["list"].options == ("Niedrig", "Hoch")
    assert w["name"].placeholder == "Dein Name"
    assert w["tabs"].titles == ("Steuerung", "Audio")
    assert w["plain"].text == "Plain text"
    i18n.set_language("en")
    assert w["title"].text == "Settings" and w["quality"].value == "High"


def test_a_language_switch_re_lays_out_what_changed_and_only_that():
    screen, w = _screen()
    before = {name: w[name].size for name in ("title", "play", "tabs")}
    measured = {name: w[name].measured for name in ("title", "same", "plain")}
    i18n.set_language("de")
    screen.layout()
    assert w["title"].size[0] > before["title"][0]  # "Einstellungen" is wider than "Settings"
    assert w["play"].size[0] >= before["play"][0]
    tab_rects = w["tabs"].bar.tab_rects(screen.layout_theme)
    assert tab_rects[0][2] > 0 and w["tabs"].titles[0] == "Steuerung"
    assert w["title"].measured > measured["title"]
    # "Audio" is "Audio" in German too, and the plain label holds no message: neither is
    # measured again.
    assert w["same"].measured == measured["same"]
    assert w["plain"].measured == measured["plain"]


def test_a_selection_survives_the_switch_without_a_change_callback():
    changes = []
    selector = Selector([Msg("Low"), Msg("High")], 1, on_change=changes.append)
    dropdown = Dropdown([Msg("Low"), Msg("High")], 1, on_change=changes.append)
    i18n.set_language("de")
    assert (selector.index, selector.value) == (1, "Hoch")
    assert (dropdown.index, dropdown.value) == (1, "Hoch")
    assert changes == []
    selector.index = 0
    assert changes == ["Niedrig"]


def test_a_dialog_in_messages_answers_with_what_it_was_given():
    screen, _ = _screen()
    chosen = []
    dialog = Dialog(Msg("Quit the game?"), Msg("Your scores are saved."),
                    (Msg("Quit"), Msg("Cancel")), on_choice=chosen.append)
    dialog.open(over=screen)
    i18n.set_language("de")
    assert dialog.title == "Spiel beenden?" and dialog.text == "Deine Punkte sind gespeichert."
    assert dialog.labels == ("Beenden", "Abbrechen")
    dialog.choose("Beenden")  # the text shown names the answer too
    assert chosen == [Msg("Quit")]
    dialog.open(over=screen)
    dialog.choose(Msg("Cancel"))
    assert chosen == [Msg("Quit"), Msg("Cancel")]
    with pytest.raises(ValueError, match="not one of the buttons"):
        dialog.choose("Quit")  # English is not shown now


def test_a_plain_string_ends_a_widgets_message():
    label = Label(Msg("Play"))
    label.text = "Custom"
    i18n.set_language("de")
    assert label.text == "Custom"


def test_widgets_that_are_gone_leave_the_registry():
    alive = list(live.holders())  # held while the screen is made: no id is reused
    before = {id(holder) for holder in alive}
    screen, _ = _screen()
    made = [weakref.ref(holder) for holder in live.holders() if id(holder) not in before]
    del alive
    assert any(isinstance(ref(), Label | Button) for ref in made)
    del screen, _
    gc.collect()
    # Its own widgets only: another test's screen may still be held (by pytest, say).
    assert not [ref() for ref in made if ref() is not None]


def test_bad_titles_and_labels_are_refused():
    with pytest.raises(TypeError, match="a tab title must be a string"):
        Tabs([(3, VBox())])
    with pytest.raises(TypeError, match="must hold strings"):
        Dialog("t", "x", (Msg("Quit"), 3))
    tabs = Tabs([(Msg("Controls"), VBox())])
    with pytest.raises(TypeError, match="titles must be 1 strings"):
        tabs.titles = ("a", "b")


def test_a_panel_title_takes_a_message_and_grows_with_the_translation():
    from guikit import Panel

    root = VBox(anchor="top_left", align="start")
    panel = root.pack(Panel(Msg("Settings")))
    panel.pack(Label("x"))
    root.window_size = (1280, 720)
    root.layout()
    width = panel.size[0]
    assert panel.title == "Settings"
    i18n.set_language("de")
    root.layout()
    assert panel.title == "Einstellungen"
    assert panel.size[0] > width  # the wider title widened the panel
    panel.title = "Plain"
    i18n.set_language("en")
    assert panel.title == "Plain"  # a plain string ends the panel's message
