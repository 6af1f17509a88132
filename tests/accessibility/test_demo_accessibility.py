"""The demo's Accessibility tab and what each of its settings does in play.

Real offscreen GL throughout: the tab is driven by keys through `guikit.testing.Driver`,
the game is played with held (or latched) keys, the orbs are drawn and read back.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from demo import build_app
from demo.game import assist
from demo.game.preferences import Preferences, preferences_path
from guikit.accessibility.colour import simulate
from guikit.accessibility.theme_contrast import contrast_report, failures, unlisted_text_keys
from guikit.events import Key, KeyPressed, KeyReleased
from guikit.gui.focus import tab_target
from guikit.testing import Driver
from guikit.theme import Theme
from states import GAME, MENU, SETTINGS

HIGH_CONTRAST = Path(__file__).resolve().parents[2] / "guikit/data/themes/high_contrast.toml"


@pytest.fixture
def app(tmp_path):
    application = build_app(headless=True, size=(1280, 720), config_dir=tmp_path)
    yield application
    application.close()


@pytest.fixture
def small_app(tmp_path):
    """A small window for the game's tests: a 3D frame costs little at this size."""
    application = build_app(headless=True, size=(480, 270), config_dir=tmp_path)
    yield application
    application.close()


STEP = 1 / 60


def play(game, steps):
    """Fixed updates of the round, as the Application runs them (no frames drawn)."""
    for _ in range(steps):
        game.update(STEP)
    game.hud.update(game.round, (480, 270), game.hints())


def open_settings(app, tab=3):
    app.stack.clear()
    app.stack.push(MENU)
    app.stack.push(SETTINGS)
    app.stack.apply_pending_changes()
    settings = app.stack.top
    settings.tabs.selected_index = tab
    app.run(frames=1)
    return settings


def start_game(app):
    app.stack.clear()
    app.stack.push(GAME)
    app.stack.apply_pending_changes()
    app.run(frames=2)
    return app.stack.top


# -- the settings themselves ------------------------------------------------------------------


def test_the_settings_are_checked_saved_and_a_bad_one_falls_back_alone(tmp_path):
    prefs = Preferences()
    with pytest.raises(ValueError, match=r"setting 'ui_scale' = 3: expected a number from "
                                         r"0.75 to 2"):
        prefs.set("ui_scale", 3)
    with pytest.raises(ValueError, match="setting 'captions' = 'yes': expected true or false"):
        prefs.set("captions", "yes")
    path = tmp_path / "settings.json"
    path.write_text(json.dumps({"version": 1, "settings": {
        "ui_scale": 9, "text_scale": 1.5, "high_contrast": True, "hold_to_toggle": "on",
        "reduce_motion": True}}))
    loaded = Preferences.load(path)
    assert loaded.ui_scale == 1.0 and loaded.hold_to_toggle is False  # the bad ones
    assert loaded.text_scale == 1.5 and loaded.high_contrast and loaded.reduce_motion


def test_the_tab_changes_and_saves_every_setting_by_keys(app, tmp_path):
    driver = Driver(app)
    settings = open_settings(app, tab=0)
    for _ in range(3):
        driver.tap(Key.E)
    assert settings.tabs.selected_index == 3
    page = settings.accessibility
    assert list(page.controls) == list(assist.ACCESSIBILITY_SETTINGS)
    for name in assist.ACCESSIBILITY_SETTINGS[2:]:
        box = page.checkbox(name)
        box.grab_focus()
        driver.tap(Key.RETURN)
        assert box.checked and box.text == "On", name
    saved = json.loads(preferences_path(tmp_path).read_text())["settings"]
    assert all(saved[name] is True for name in assist.ACCESSIBILITY_SETTINGS[2:])
    page.text_size.grab_focus()
    driver.tap(Key.RIGHT)
    assert app.context.preferences.text_scale == 1.05
    assert json.loads(preferences_path(tmp_path).read_text())["settings"]["text_scale"] == 1.05


def test_ui_scale_grows_the_widgets_and_text_size_only_the_text(app):
    settings = open_settings(app)
    slider = settings.accessibility.scale
    button = settings.back_button

    def measure():
        app.run(frames=1)
        return (button.size[1], _slider_width(settings),
                settings.accessibility.names["ui_scale"].text_size)

    height, width, text = measure()
    slider.value = 1.5  # as the arrows or a drag would leave it: on_change saves it
    settings.accessibility._change("ui_scale", 1.5)
    big_height, big_width, big_text = measure()
    assert big_height == pytest.approx(1.5 * height, abs=2)
    assert big_width == round(1.5 * width) and big_text == pytest.approx(1.5 * text, abs=1)
    settings.accessibility._change("ui_scale", 1.0)
    settings.accessibility._change("text_scale", 2.0)
    _, text_only_width, text_only = measure()
    assert text_only_width == width  # pixel sizes as they were
    assert text_only == pytest.approx(2 * text, abs=1)


def _slider_width(screen):
    from guikit.gui.slider import SliderStyle

    return screen.theme.style(SliderStyle).width  # the theme the screen draws with


def test_the_screen_below_settings_follows_the_new_scale_when_drawn_again(app):
    settings = open_settings(app)
    menu = app.stack.states[0]
    assert menu.scale == 1.0
    button = next(iter(menu.buttons.values()))
    height = button.size[1]
    settings.accessibility._change("ui_scale", 1.5)
    settings.accessibility._change("text_scale", 1.2)
    app.stack.pop()
    app.run(frames=1)  # drawn again: laid out at the player's scale (no Resized came)
    assert menu.scale == 1.5 and menu.theme.base is menu.base_theme
    assert menu.theme is menu.base_theme.scaled(1.5, text_factor=1.2, min_text_size=9)
    assert button.size[1] == pytest.approx(1.5 * height, abs=2)


def test_a_dropped_hud_is_freed_at_once_with_its_captions():
    import gc
    import weakref
    from types import SimpleNamespace

    from states.hud import GameHud

    gc.disable()  # freed by reference counting, not by a later gc pass: no cycle
    try:
        hud = GameHud(SimpleNamespace(window_size=(480, 270)))
        freed = weakref.ref(hud)
        del hud
        assert freed() is None
    finally:
        gc.enable()


def test_theme_scaled_scales_text_apart_from_pixels():
    from guikit.gui.dialog import DialogStyle
    from guikit.gui.slider import SliderStyle

    base = Theme.default()
    bigger_text = base.scaled(1.0, text_factor=1.5)
    assert bigger_text.text_size == 27 and bigger_text.style(SliderStyle).width == 240
    assert bigger_text.style(DialogStyle).text_size == 27  # 18 in the file
    assert bigger_text.style(DialogStyle).text_width == 440  # a width: as it was
    half = base.scaled(0.5, text_factor=2.0)
    assert half.style(SliderStyle).width == 120 and half.text_size == 18
    assert base.scaled(0.5, text_factor=2.0) is half and half.base is base
    with pytest.raises(ValueError, match="text factor must be a finite number > 0, got 0"):
        base.scaled(1.0, text_factor=0)


# -- high contrast -----------------------------------------------------------------------------


def test_the_high_contrast_theme_passes_wcag_aa_for_every_text_pair():
    pairs = contrast_report(HIGH_CONTRAST)  # strict: the theme gives every pair's colours
    assert unlisted_text_keys(HIGH_CONTRAST) == []
    assert len(pairs) > 50 and failures(pairs) == []
    assert min(pair.ratio for pair in pairs) >= 7.0  # AAA, in fact
    Theme.builtin("high_contrast").check()  # and every section reads
    # The check bites: the dark default theme's HUD over a bright sky does not pass.
    default = HIGH_CONTRAST.with_name("default.toml")
    assert failures(contrast_report(default, strict=False))


def test_high_contrast_switches_the_theme_and_back(app):
    settings = open_settings(app)
    before = settings.base_theme
    settings.accessibility._change("high_contrast", True)
    app.run(frames=1)
    assert settings.base_theme is Theme.builtin("high_contrast")
    assert settings.theme.base is Theme.builtin("high_contrast")
    frame = app.read_frame()
    assert frame[5, 5, :3].tolist() == [0, 0, 0]  # the black page
    settings.accessibility._change("high_contrast", False)
    app.run(frames=1)
    assert settings.base_theme is before


# -- orbs ---------------------------------------------------------------------------------------


def test_the_safe_orb_colours_stay_apart_with_deuteranopia_and_protanopia():
    from guikit.accessibility.colour import delta_e

    easy, hard = assist.SAFE_ORB_COLOURS
    for kind in ("deuteranopia", "protanopia"):
        assert delta_e(simulate(easy, kind), simulate(hard, kind)) >= assist.SAFE_MIN_DISTANCE
    # The standard cyan and magenta nearly merge for a deuteranope: why the setting exists.
    easy, hard = assist.STANDARD_ORB_COLOURS
    assert delta_e(simulate(easy, "deuteranopia"), simulate(hard, "deuteranopia")) < 15


def _orb_frame(app, game, clock):
    game.clock = clock
    app.renderer.begin_frame(*app.size)
    game.draw_scene(app.renderer)
    app.renderer.end_frame()
    return app.read_frame()[..., :3].astype(int)


def test_the_orbs_are_drawn_in_the_safe_pair_and_hold_still_under_reduce_motion(small_app):
    app = small_app
    game = start_game(app)
    plain = _orb_frame(app, game, 0.0)
    prefs = app.context.preferences
    prefs.safe_orb_colours = True
    safe = _orb_frame(app, game, 0.0)
    changed = np.abs(plain - safe).sum(axis=-1) > 30
    # Only the orbs change (a few small glows), and the magenta ones lose their blue: amber.
    assert 40 < changed.sum() < 0.02 * changed.size
    assert ((plain[..., 2] - safe[..., 2]) > 30).sum() > 40
    moving = np.abs(_orb_frame(app, game, 1.0) - _orb_frame(app, game, 1.9)).max()
    prefs.reduce_motion = True
    still = np.abs(_orb_frame(app, game, 1.0) - _orb_frame(app, game, 1.9)).max()
    # No bob, no pulse. (The HUD over the scene may be drawn straight onto one frame and
    # through the renderer's layer onto the next, as it measures which costs less: the two
    # paths agree within 2 levels on translucent panels.)
    assert moving > 60 and still <= 2


def _icon_hue(picture):
    """The icon's mean colour where its halo is (half transparent, away from the white core)."""
    pixels = picture.pixels.astype(float)
    halo = (pixels[..., 3] > 40) & (pixels[..., 3] < 200)
    return pixels[..., :3][halo].mean(axis=0)


def test_the_hud_orb_icon_takes_the_easy_orbs_colour_of_the_safe_pair(small_app):
    game = start_game(small_app)
    standard = _icon_hue(game.hud.orb_icon.image)
    assert standard[2] > standard[1] > standard[0] + 80  # the standard cyan
    small_app.context.preferences.safe_orb_colours = True
    play(game, 1)
    safe = _icon_hue(game.hud.orb_icon.image)
    easy = np.array([int(assist.SAFE_ORB_COLOURS[0][i:i + 2], 16) for i in (1, 3, 5)])
    # The halo is the easy orb's blue, lightened toward the core: greener cyan no more.
    assert standard[1] - safe[1] > 15
    assert np.abs(safe - (easy + (255 - easy) * (safe[0] - easy[0]) / (255 - easy[0]))).max() < 12
    small_app.context.preferences.safe_orb_colours = False
    play(game, 1)
    assert np.abs(_icon_hue(game.hud.orb_icon.image) - standard).max() < 1


# -- held inputs --------------------------------------------------------------------------------


def tap(game, key):
    game.handle_event(KeyPressed(key))
    game.handle_event(KeyReleased(key))


def test_hold_to_toggle_keeps_moving_until_pressed_again(small_app):
    game = start_game(small_app)
    start = game.camera.position.copy()
    tap(game, Key.W)  # pressed and let go at once
    play(game, 10)
    assert np.linalg.norm(game.camera.position - start) < 1e-6  # held keys: a tap is nothing
    small_app.context.preferences.hold_to_toggle = True
    tap(game, Key.W)
    play(game, 10)
    moved = game.camera.position.copy()
    assert np.linalg.norm(moved - start) > 0.5  # latched: it goes on after the release
    tap(game, Key.S)  # the other way stops it (no second press of W needed)
    play(game, 10)
    assert np.linalg.norm(game.camera.position - moved) < 1e-6
    tap(game, Key.A)
    play(game, 5)
    tap(game, Key.A)  # a second press lets go
    stopped = game.camera.position.copy()
    assert np.linalg.norm(stopped - moved) > 0.2
    play(game, 10)
    assert np.linalg.norm(game.camera.position - stopped) < 1e-6
    game.handle_event(KeyPressed(Key.M))  # other keys are as they were (M: next AO mode)
    assert not game.keys_down


def test_the_hold_toggle_ignores_key_repeats_and_leaves_other_inputs_held():
    held: set[str] = set()
    toggle = assist.HoldToggle(held, lambda: True, lambda k: k in "ws",
                               lambda k: ("s",) if k == "w" else ("w",))
    toggle.press("w")
    toggle.release("w")
    toggle.press("w", repeat=True)
    assert held == {"w"}
    toggle.press("x")
    toggle.release("x")
    assert held == {"w"}
    toggle.press("s")
    assert held == set()


# -- captions and the screen reader ----------------------------------------------------------


def test_sound_cues_are_captioned_in_the_hud_when_asked(small_app):
    game = start_game(small_app)
    captions = game.hud.captions
    captions.cue("pickup")
    assert captions.text == ""  # off by default
    small_app.context.preferences.captions = True
    game.round.time_left = 10.05
    play(game, 10)
    assert captions.text == "[10 seconds left]"
    captions.cue("pickup")
    play(game, 1)
    assert captions.text == "[orb collected]"
    panel = captions.panel
    (x, y), (w, h) = panel.absolute_position, panel.size
    hint_top = game.hud.hint_panel.absolute_position[1]
    assert w > 0 and y + h <= hint_top and abs(x + w / 2 - 240) < 2  # above the hint line
    play(game, int(assist.CAPTION_SECONDS / STEP) + 5)
    assert captions.text == "" and not panel.visible
    assert assist.caption_for("warning", n=1) == "[1 second left]"
    with pytest.raises(ValueError, match=r"the caption of cue 'warning' does not take \[\]"):
        assist.caption_for("warning")


def test_screen_reader_mode_focuses_each_new_screen_and_reads_the_hud(small_app):
    app = small_app
    settings = open_settings(app, tab=0)
    first = tab_target(settings.root, None, 1)
    assert settings.root.focused is not first  # a binding button, normally
    app.context.preferences.screen_reader = True
    settings = open_settings(app, tab=0)
    assert settings.root.focused is tab_target(settings.root, None, 1)
    game = start_game(app)
    tap(game, Key.R)
    assert game.hud.captions.spoken == "Score 0, orbs 0 of 11, 1:30 left"
    assert game.hud.captions.text == game.hud.captions.spoken


@pytest.mark.parametrize(("ui", "text"), [(2.0, 1.0), (1.0, 2.0), (1.5, 1.5), (1.0, 0.75)])
def test_the_menus_still_fit_their_window_at_the_scale_extremes(app, ui, text):
    """The player's-eye box checks (no GL frame: milliseconds) at the big scales and the
    small text."""
    from demo import screens

    prefs = app.context.preferences
    prefs.ui_scale, prefs.text_scale = ui, text
    problems = []
    for size in ((1280, 720), (640, 360), (320, 180)):
        for name in ("title", "menu", "highscores", "settings-accessibility", "results",
                     "exit-question"):
            problems += screens.look_at(app, name, size, "high_contrast").problems
    assert problems == []
