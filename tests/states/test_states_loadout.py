"""The Loadout screen played by the Driver: by the mouse, the keyboard and a controller,
animated, saved, and its perks taking effect in the round."""

from __future__ import annotations

import pytest

from demo import build_app
from demo.game import perks
from demo.game.preferences import preferences_path
from guikit import anim
from guikit.input.events import ControllerButton, Key
from guikit.testing import Driver
from states import GAME, LOADOUT, MENU

SIZE = (960, 540)


SAVED = perks.Loadout(("swift", "overtime", "magnet"))


@pytest.fixture
def app(tmp_path):
    perks.save_loadout(SAVED, preferences_path(tmp_path).parent)  # a player who chose before
    application = build_app(headless=True, size=SIZE, config_dir=tmp_path)
    application.context.intro_seen = True  # Start goes straight to the round (the intro's
    anim.reduce_motion = False             # own tests show it before a session's first)
    yield application
    application.close()


def ids(app):
    return [state.state_id for state in app.stack._states]


def to_loadout(drive, app):
    drive.tap(Key.RETURN)   # title -> menu
    drive.settle()
    drive.tap(Key.RETURN)   # Play
    drive.settle()
    assert ids(app) == [LOADOUT]
    return app.stack.top


def centre(widget):
    x, y = widget.absolute_position
    return x + widget.size[0] / 2, y + widget.size[1] / 2


def card(screen, perk_id):
    return next(c for c in screen.cards if c.perk.id == perk_id)


def test_mouse_drags_a_perk_in_it_eases_in_and_the_round_has_it(app, tmp_path):
    with Driver(app) as drive:
        screen = to_loadout(drive, app)
        assert screen.start_button.is_selected, "Start first: Return plays with the saved choice"
        slot = screen.slots[0]
        drive.drag(centre(card(screen, "bounty")), centre(slot), steps=5)
        assert screen.loadout.slots == ("bounty", "overtime", "magnet")
        # Let go at the slot's centre: the chip starts there; the easing ends it at rest.
        drive.step(30)
        assert slot.offset == (0.0, 0.0)
        saved = perks.load_loadout(preferences_path(tmp_path).parent)
        assert saved.slots == ("bounty", "overtime", "magnet")
        drive.click(*centre(screen.start_button))
        drive.settle()
        assert ids(app) == [GAME]
        game = app.stack.top
        assert game.perks.hard_points_factor == perks.BOUNTY_FACTOR
        assert game.perks.speed_factor == 1.0          # Swift left
        assert game.round.perks == ("Bounty", "Overtime", "Magnet")


def test_a_perk_dropped_off_centre_eases_from_where_it_was_let_go(app):
    with Driver(app) as drive:
        screen = to_loadout(drive, app)
        slot = screen.slots[2]
        x, y = centre(slot)
        drive.drag(centre(card(screen, "last_stand")), (x + 100, y + 20), steps=5)
        assert screen.loadout.slots[2] == "last_stand"
        first = slot.offset  # one update after the drop: just left (100, 20)
        assert 60 < first[0] < 100 and 12 < first[1] < 20
        assert first[1] / first[0] == pytest.approx(0.2)
        drive.step(4)
        assert 0 < slot.offset[0] < first[0]
        drive.step(30)
        assert slot.offset == (0.0, 0.0)


def test_a_refused_drop_shakes_the_slot(app):
    with Driver(app) as drive:
        screen = to_loadout(drive, app)
        slot = screen.slots[0]
        drive.drag(centre(card(screen, "magnet")), centre(slot), steps=5)  # Magnet is in slot 3
        assert screen.loadout.slots == ("swift", "overtime", "magnet")
        shaken = []
        for _ in range(8):
            drive.step(1)
            shaken.append(slot.offset[0])
        assert max(shaken) > 2 and min(shaken) < -2, shaken
        drive.step(30)
        assert slot.offset == (0.0, 0.0)
        assert "slot 3" in screen.notice.text


def test_slots_swap_and_a_perk_goes_back_to_the_cards(app):
    with Driver(app) as drive:
        screen = to_loadout(drive, app)
        drive.drag(centre(screen.slots[0]), centre(screen.slots[2]), steps=5)
        assert screen.loadout.slots == ("magnet", "overtime", "swift")
        drive.drag(centre(screen.slots[1]), centre(card(screen, "bounty")), steps=5)
        assert screen.loadout.slots == ("magnet", None, "swift")
        drive.click(*centre(screen.start_button))  # two perks are enough to play
        drive.settle()
        assert ids(app) == [GAME] and app.stack.top.round.perks == ("Magnet", "Swift")


def test_the_keyboard_picks_up_moves_and_drops(app):
    with Driver(app) as drive:
        screen = to_loadout(drive, app)
        card(screen, "second_wind").grab_focus()
        drive.tap(Key.RETURN)                      # pick up Second Wind
        assert screen.gui.dragging
        drive.tap(Key.DOWN)                        # to the slot below it
        assert screen.gui.drag.target is screen.slots[1]
        drive.tap(Key.RETURN)
        assert screen.loadout.slots == ("swift", "second_wind", "magnet")
        assert screen.slots[1].offset[1] < 0, "eases down from the card"
        drive.step(30)
        card(screen, "bounty").grab_focus()
        drive.tap(Key.RETURN)
        drive.tap(Key.DOWN)
        drive.tap(Key.ESCAPE)                      # put back: nothing changes
        assert screen.loadout.slots == ("swift", "second_wind", "magnet")
        assert ids(app) == [LOADOUT], "the Escape went to the drag, not to Back"
        drive.tap(Key.ESCAPE)
        drive.settle()
        assert ids(app) == [MENU]


def test_a_new_player_has_no_perks_and_return_plays_the_plain_round(tmp_path):
    application = build_app(headless=True, size=SIZE, config_dir=tmp_path / "new")
    application.context.intro_seen = True
    try:
        with Driver(application) as drive:
            screen = to_loadout(drive, application)
            assert screen.loadout.slots == (None, None, None)
            drive.tap(Key.RETURN)
            drive.settle()
            assert ids(application) == [GAME]
            assert application.stack.top.perks == perks.effects_of(None)
    finally:
        application.close()


def test_a_controller_plays_it(app):
    with Driver(app) as drive:
        screen = to_loadout(drive, app)
        card(screen, "swift").grab_focus()
        drive.tap_button(ControllerButton.A)        # pick up Swift (in slot 1)
        drive.tap_button(ControllerButton.DPAD_DOWN)
        drive.tap_button(ControllerButton.DPAD_RIGHT)
        assert screen.gui.drag.target is screen.slots[1]
        drive.tap_button(ControllerButton.A)        # refused: Swift fills slot 1
        assert screen.loadout.slots[1] == "overtime" and screen.gui.dragging
        drive.tap_button(ControllerButton.B)
        screen.slots[0].grab_focus()
        drive.tap_button(ControllerButton.A)        # pick up slot 1's Swift
        drive.tap_button(ControllerButton.DPAD_RIGHT)
        drive.tap_button(ControllerButton.A)        # slots 1 and 2 swap
        assert screen.loadout.slots == ("overtime", "swift", "magnet")
        screen.start_button.grab_focus()
        drive.tap_button(ControllerButton.A)
        drive.settle()
        assert ids(app) == [GAME]
        assert app.stack.top.round.perks == ("Overtime", "Swift", "Magnet")


def test_a_language_change_redraws_the_cards_and_slots_in_it(app):
    from guikit import i18n
    from guikit.render.software import SoftwareRenderer

    with Driver(app) as drive:
        screen = to_loadout(drive, app)
        renderer = SoftwareRenderer()
        renderer.begin_frame(*SIZE)
        screen.draw(renderer)
        renderer.end_frame()
        assert not any(w.is_dirty for w in (*screen.cards, *screen.slots))
        try:
            i18n.set_language("de")
            assert all(w.is_dirty for w in (*screen.cards, *screen.slots))
            assert screen.heading.text == "Ausrüstung"
            assert i18n.tr(screen.cards[0].perk.name) == "Flink"
        finally:
            i18n.set_language("en")


def test_a_tall_narrow_window_keeps_every_card_and_slot_inside_it(tmp_path):
    size = (800, 800)  # scaled by its height alone, the three cards were wider than this
    application = build_app(headless=True, size=size, config_dir=tmp_path)
    try:
        drive = Driver(application)
        screen = to_loadout(drive, application)
        for widget in (*screen.cards, *screen.slots, screen.start_button, screen.back_button):
            x, y = widget.absolute_position
            assert x >= 0 and y >= 0, widget
            assert x + widget.size[0] <= size[0] and y + widget.size[1] <= size[1], widget
    finally:
        application.close()


def test_a_screen_reader_hears_each_card_and_slot_by_name(app):
    # The AT-SPI transcript once listed the six cards and three slots as nameless
    # "unknown" nodes: custom Components need their own names.
    from guikit.accessibility.describe import describe

    with Driver(app) as drive:
        screen = to_loadout(drive, app)
        cards = {card.perk.id: describe(card) for card in screen.cards}
        assert cards["swift"].role == "BUTTON" and cards["swift"].name.startswith("Swift, ")
        assert cards["bounty"].name == "Bounty" and cards["bounty"].description
        slot = describe(screen.slots[0])
        assert slot.role == "BUTTON" and slot.name == "Slot 1: Swift"
        drive.drag(centre(card(screen, "bounty")), centre(screen.slots[0]), steps=5)
        drive.settle()
        assert describe(screen.slots[0]).name == "Slot 1: Bounty"
        assert describe(card(screen, "bounty")).name.startswith("Bounty, ")
