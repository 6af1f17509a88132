"""The tabbed Settings screen played through `demo.build_app` and `guikit.testing.Driver`.

Keyboard and gamepad change a slider and a check box; a second run of the app
shows them again; settings reach the window and a running game at once; Settings
opened from Pause goes back to Pause. Real offscreen GL throughout.
"""

from __future__ import annotations

import json
import math

import pytest

from demo import build_app
from demo.game.preferences import Preferences, preferences_path
from guikit import Checkbox, Dropdown, Selector, Slider
from guikit.events import ControllerButton, Key
from guikit.imageio import load_image
from guikit.testing import Driver
from states import GAME, MENU, PAUSE, SETTINGS
from states.settings_pages import MODE_NAMES


def ids(app):
    return [state.state_id for state in app.stack.states]


def open_app(config_dir, size=(1280, 720)):
    app = build_app(headless=True, size=size, config_dir=config_dir)
    return app, Driver(app)


def to_settings_by_keys(app, driver):
    driver.tap(Key.RETURN)  # title -> menu
    driver.tap(Key.DOWN)  # High Scores
    driver.tap(Key.DOWN)  # Settings
    driver.tap(Key.RETURN)
    driver.step(2)
    assert ids(app) == [MENU, SETTINGS]
    return app.stack.top


def focus_by(driver, settings, target, step):
    """Move the focus with `step()` until `target` has it (at most 30 steps)."""
    for _ in range(30):
        if settings.root.focused is target:
            return
        step()
        driver.step(1)
    raise AssertionError(f"{target!r} never took the focus (it is on {settings.root.focused!r})")


def test_keyboard_changes_a_slider_and_a_checkbox_and_a_restart_restores_them(tmp_path):
    app, driver = open_app(tmp_path)
    try:
        settings = to_settings_by_keys(app, driver)
        assert settings.tabs.selected_index == 0  # Controls first
        driver.tap(Key.E)
        assert settings.tabs.selected_index == 1  # Graphics
        vsync = settings.graphics.controls["vsync"]
        assert isinstance(vsync, Checkbox) and vsync.checked
        focus_by(driver, settings, vsync, lambda: driver.tap(Key.DOWN))
        driver.tap(Key.RETURN)
        assert not vsync.checked and vsync.text == "Off"
        assert app.context.preferences.vsync is False
        assert app.window.vsync is False  # applied to the window at once
        driver.tap(Key.E)
        assert settings.tabs.selected_index == 2  # Audio
        music = settings.audio.controls["music_volume"]
        assert isinstance(music, Slider) and music.value == pytest.approx(0.5)
        focus_by(driver, settings, music, lambda: driver.tap(Key.DOWN))
        for _ in range(3):
            driver.tap(Key.RIGHT)
        assert music.value == pytest.approx(0.65)
        assert settings.audio._readouts["music_volume"][0].text == "65%"
        saved = json.loads(preferences_path(tmp_path).read_text())
        assert saved["settings"]["music_volume"] == pytest.approx(0.65)
        assert saved["settings"]["vsync"] is False
        driver.tap(Key.ESCAPE)
        assert ids(app) == [MENU]  # opened from the menu, back to the menu
    finally:
        app.close()

    app, driver = open_app(tmp_path)
    try:
        assert app.context.preferences.music_volume == pytest.approx(0.65)
        settings = to_settings_by_keys(app, driver)
        assert not settings.graphics.controls["vsync"].checked
        assert settings.audio.controls["music_volume"].value == pytest.approx(0.65)
    finally:
        app.close()


def test_a_gamepad_switches_tabs_changes_settings_and_goes_back(tmp_path):
    app, driver = open_app(tmp_path)
    try:
        driver.tap(Key.RETURN)  # title -> menu (the title is not this test's)
        driver.tap_button(ControllerButton.DPAD_DOWN)  # High Scores
        driver.tap_button(ControllerButton.DPAD_DOWN)  # Settings
        driver.tap_button(ControllerButton.A)
        driver.step(2)
        assert ids(app) == [MENU, SETTINGS]
        settings = app.stack.top
        driver.tap_button(ControllerButton.RIGHT_SHOULDER)
        driver.tap_button(ControllerButton.RIGHT_SHOULDER)
        assert settings.tabs.selected_index == 2
        mute = settings.audio.controls["mute"]
        focus_by(driver, settings, mute, lambda: driver.tap_button(ControllerButton.DPAD_DOWN))
        driver.tap_button(ControllerButton.A)
        assert mute.checked and app.context.preferences.mute
        master = settings.audio.controls["master_volume"]
        focus_by(driver, settings, master, lambda: driver.tap_button(ControllerButton.DPAD_UP))
        driver.tap_button(ControllerButton.DPAD_LEFT)
        assert master.value == pytest.approx(0.75)
        driver.tap_button(ControllerButton.LEFT_SHOULDER)
        assert settings.tabs.selected_index == 1
        driver.tap_button(ControllerButton.B)
        assert ids(app) == [MENU]
    finally:
        app.close()
    prefs = Preferences.load(preferences_path(tmp_path))
    assert prefs.mute and prefs.master_volume == pytest.approx(0.75)


def test_settings_from_pause_returns_to_pause_and_the_game_has_the_new_ao_mode(tmp_path):
    app, driver = open_app(tmp_path, size=(640, 360))
    try:
        driver.tap(Key.RETURN)  # title -> menu
        driver.tap(Key.RETURN)  # Play
        driver.tap(Key.RETURN)  # Start, on the Loadout
        driver.tap(Key.ESCAPE)  # past the intro
        driver.step(2)
        assert ids(app) == [GAME]
        game = app.stack.top
        view = game._view
        assert view.mode == "ssao"
        assert game.camera.fov_y == pytest.approx(math.radians(45.0))
        driver.press(Key.ESCAPE)
        driver.release(Key.ESCAPE)
        pause = app.stack.top
        assert ids(app) == [GAME, PAUSE]
        assert [b.text for b in pause.container.children] == ["Resume", "Settings",
                                                              "Back to menu"]
        driver.tap(Key.DOWN)
        driver.tap(Key.RETURN)
        driver.step(2)
        assert ids(app) == [GAME, PAUSE, SETTINGS]
        settings = app.stack.top
        driver.tap(Key.E)
        mode = settings.graphics.controls["ao_mode"]
        assert isinstance(mode, Selector)
        focus_by(driver, settings, mode, lambda: driver.tap(Key.DOWN))
        driver.tap(Key.RIGHT)
        assert mode.value == MODE_NAMES["crytek"]
        assert app.context.preferences.ao_mode == "crytek"
        fov = settings.graphics.controls["fov"]
        focus_by(driver, settings, fov, lambda: driver.tap(Key.DOWN))
        driver.tap(Key.END)
        assert app.context.preferences.fov == 100.0
        driver.tap(Key.ESCAPE)
        assert ids(app) == [GAME, PAUSE]  # back where Settings was opened
        assert app.stack.top is pause
        driver.tap(Key.ESCAPE)  # resume: the game takes the new settings
        driver.step(3)
        assert ids(app) == [GAME] and view.mode == "crytek"
        assert game.camera.fov_y == pytest.approx(math.radians(100.0))
    finally:
        app.close()
    # The next game starts with them.
    app, driver = open_app(tmp_path, size=(640, 360))
    try:
        driver.tap(Key.RETURN)
        driver.tap(Key.RETURN)
        driver.tap(Key.RETURN)  # Start, on the Loadout
        driver.tap(Key.ESCAPE)  # past the intro
        driver.step(2)
        game = app.stack.top
        assert game._view.mode == "crytek"
        assert game.camera.fov_y == pytest.approx(math.radians(100.0))
    finally:
        app.close()


def test_the_resolution_dropdown_resizes_the_window_and_fullscreen_disables_it(tmp_path):
    app, driver = open_app(tmp_path, size=(1280, 720))
    try:
        settings = to_settings_by_keys(app, driver)
        driver.tap(Key.E)
        resolution = settings.graphics.controls["resolution"]
        assert isinstance(resolution, Dropdown) and resolution.value == "1280 x 720"
        focus_by(driver, settings, resolution, lambda: driver.tap(Key.DOWN))
        driver.tap(Key.RETURN)
        assert resolution.is_open
        driver.tap(Key.ESCAPE)  # closes the list only: the screen stays
        assert not resolution.is_open and ids(app) == [MENU, SETTINGS]
        driver.tap(Key.RETURN)
        driver.tap(Key.HOME)
        driver.tap(Key.RETURN)
        driver.step(3)
        assert resolution.value == "640 x 360"
        assert app.window.window_size == (640, 360)
        assert app.context.window_size == (640, 360)  # the Resized event went round
        assert app.context.preferences.resolution == "640x360"
        fullscreen = settings.graphics.controls["fullscreen"]
        focus_by(driver, settings, fullscreen, lambda: driver.tap(Key.DOWN))
        driver.tap(Key.RETURN)
        assert app.context.preferences.fullscreen and app.window.fullscreen
        assert not resolution.enabled
        driver.tap(Key.RETURN)
        assert not app.window.fullscreen and resolution.enabled
    finally:
        app.close()


def test_an_unwritable_settings_folder_says_so_and_the_setting_still_applies(tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    app, driver = open_app(blocker)
    try:
        settings = to_settings_by_keys(app, driver)
        driver.tap(Key.E)
        driver.tap(Key.E)
        mute = settings.audio.controls["mute"]
        focus_by(driver, settings, mute, lambda: driver.tap(Key.DOWN))
        driver.tap(Key.RETURN)
        assert app.context.preferences.mute
        assert settings.notice.startswith("Could not save the settings")
    finally:
        app.close()


@pytest.mark.parametrize("size", [(1280, 720), (320, 180)])
def test_every_tab_draws_inside_the_window_and_the_focus_stays_visible(tmp_path, size):
    app, driver = open_app(tmp_path / "config", size=size)
    try:
        settings = to_settings_by_keys(app, driver)
        width, height = size
        for index, title in enumerate(settings.tabs.titles):
            settings.tabs.selected_index = index
            page = settings.page
            driver.step(2)
            view = settings.tabs.page
            vx, vy = view.absolute_position
            assert vx >= 0 and vx + view.size[0] <= width and vy + view.size[1] <= height
            rows = page.rows if hasattr(page, "rows") else []
            for row in rows:  # nothing sticks out sideways of the page
                rx = row.absolute_position[0]
                assert vx <= rx and rx + row.size[0] <= vx + view.size[0], (title, row)
            # Walk down the page: whatever has the focus is inside the visible view.
            for _ in range(12):
                driver.tap(Key.DOWN)
                focused = settings.root.focused
                _, fy = focused.absolute_position
                if focused in (settings.back_button, settings.reset_button):
                    break
                assert vy - 1 <= fy and fy + focused.size[1] <= vy + view.size[1] + 1, \
                    (title, focused)
            path = driver.screenshot(tmp_path / f"settings-{title.lower()}.png")
            image = load_image(path)
            assert image.shape == (height, width, 4)
            assert image[:, :, :3].std() > 8
            settings.tabs.bar.grab_focus()
        # A rebind's notice (the longest line the screen shows) fits on one line.
        settings.tabs.selected_index = 0
        settings.binding_buttons[next(iter(settings.binding_buttons))].grab_focus()
        driver.tap(Key.RETURN)
        driver.step(1)
        assert settings.waiting_action is not None
        label = settings.notice_label
        assert label.text == settings.notice and label.size[0] <= width
        driver.tap(Key.ESCAPE)  # cancels the wait
        assert settings.waiting_action is None
    finally:
        app.close()


def test_the_screen_theme_keeps_text_legible_and_follows_the_window(tmp_path):
    """Settings draws in the theme scaled to the window (a Screen's own, exact by field)."""
    from types import SimpleNamespace

    from demo.game.actions import DEFAULT_KEYS
    from guikit import StateStack
    from guikit.events import Resized
    from guikit.gui.slider import SliderStyle
    from guikit.input import KeyBindings
    from guikit.theme import Theme
    from states import register_states
    from states.look import MIN_TEXT_SIZE

    base = Theme.default()
    context = SimpleNamespace(bindings=KeyBindings(DEFAULT_KEYS), window_size=(1280, 720),
                              bindings_path=tmp_path / "keys.json", config_dir=tmp_path)
    stack = StateStack(context)
    register_states(stack)
    stack.push(SETTINGS)
    stack.apply_pending_changes()
    settings = stack.top
    assert settings.scale == 1.0
    assert settings.theme is base.scaled(1.0, min_text_size=MIN_TEXT_SIZE)
    stack.handle_event(Resized(320, 180))
    small = settings.theme
    assert settings.scale == 0.5 and small is base.scaled(0.5, min_text_size=MIN_TEXT_SIZE)
    for section in ("checkbox", "selector", "tabs", "dropdown", "dialog"):
        style = small.style_for(type("W", (), {"style_section": section})())
        assert getattr(style, "text_size", MIN_TEXT_SIZE) >= MIN_TEXT_SIZE
    # Scaled exactly as the style's fields say (Theme.scaled): 240 px at half size.
    assert small.style(SliderStyle).width == 120 < base.style(SliderStyle).width
    assert small.base is base and small.scale == 0.5
    assert small.style_for(settings.tabs).text_size < base.style_for(settings.tabs).text_size
    for view in settings.tabs.pages:  # the pages not shown measure in it too
        assert view.layout_theme is small
    stack.handle_event(Resized(1280, 720))
    assert settings.theme is base.scaled(1.0, min_text_size=MIN_TEXT_SIZE)


def test_hovering_a_setting_explains_it_in_a_tooltip(tmp_path):
    app, driver = open_app(tmp_path)
    try:
        settings = to_settings_by_keys(app, driver)
        driver.tap(Key.E)  # Graphics
        driver.step(2)
        vsync = settings.graphics.controls["vsync"]
        x, y = vsync.absolute_position
        w, h = vsync.size
        driver.move_mouse(x + w / 2, y + h / 2)
        driver.step(2)
        assert settings.tooltips.text is None  # not before the hover delay
        driver.step(40)  # 0.67 s at 60 frames a second
        assert settings.tooltips.target is vsync
        assert "refresh" in settings.tooltips.text
        before = driver.frame_pixels().copy()
        driver.move_mouse(2, 2)  # off every widget: the bubble goes
        driver.step(2)
        assert settings.tooltips.text is None
        assert (driver.frame_pixels() != before).any()
    finally:
        app.close()


def test_reduce_motion_turns_transitions_off_at_once_and_after_a_restart(tmp_path):
    from guikit import anim

    app, driver = open_app(tmp_path)
    try:
        settings = to_settings_by_keys(app, driver)
        driver.tap(Key.E)  # Graphics
        box = settings.graphics.controls["reduce_motion"]
        assert isinstance(box, Checkbox) and not box.checked and not anim.reduce_motion
        focus_by(driver, settings, box, lambda: driver.tap(Key.DOWN))
        driver.tap(Key.RETURN)
        assert box.checked and anim.reduce_motion
        driver.tap(Key.ESCAPE)
        assert ids(app) == [MENU] and app.stack.transition is None  # no slide back
    finally:
        app.close()
        anim.reduce_motion = False

    app, driver = open_app(tmp_path)
    try:
        assert anim.reduce_motion  # applied at start from the saved settings
        driver.tap(Key.RETURN)  # title -> menu: at once
        assert ids(app) == [MENU] and app.stack.transition is None
    finally:
        app.close()
        anim.reduce_motion = False
