"""The player's-eye box checks at the Accessibility tab's extremes: every screen, at the six
window sizes, with the UI scale and the text size both at 75% and both at 200%.

`test_player_eye` looks at every screen at 100%; a player who sets "UI scale" and "Text
size" gets other layouts: at 200% the pause question was wider than the window and the
Settings footer ran off it, at 75% the HUD's hint line hugged the bottom edge and a link
wrapped onto two lines overlapped the link before it. The box and drawing checks need no
GL frame, so each (scales, size) costs well under a second; the pixels at these scales
were looked at by eye (see the CHANGELOG).

The other languages at 200% are looked at where their layouts change most (320x180,
640x360, 1280x720, and 4K in Japanese): German and Arabic put the pause menu over the
HUD's hint line, Japanese wrapped no question, pseudo left a Settings page one row.
"""

from __future__ import annotations

import numpy as np
import pytest

from demo import build_app, screens
from demo.game import assist, settings_apply
from guikit import i18n
from guikit.screencheck import Drawn

EXTREMES = ((0.75, 0.75), (2.0, 2.0))
"""(UI scale, text size): the least and the most the Accessibility tab's sliders give."""


@pytest.fixture(scope="module")
def app(tmp_path_factory):
    """One application for the module, its settings in a folder of its own."""
    application = build_app(headless=True, size=(1280, 720),
                            config_dir=tmp_path_factory.mktemp("config"), vsync=False)
    yield application
    for name in ("ui_scale", "text_scale"):
        settings_apply.change(application.context, name, 1.0)
    i18n.set_language("en")
    application.close()


def scaled(app, ui: float, text: float):
    settings_apply.change(app.context, "ui_scale", ui)
    settings_apply.change(app.context, "text_scale", text)
    assert assist.scales(app.context) == (ui, text)
    return app


@pytest.mark.parametrize("size", screens.SIZES, ids=lambda s: f"{s[0]}x{s[1]}")
@pytest.mark.parametrize(("ui", "text"), EXTREMES, ids=lambda v: f"{round(v * 100)}")
def test_every_screen_fits_its_window_at_the_extreme_scales(app, ui, text, size):
    scaled(app, ui, text)
    problems = []
    for name in screens.SCREENS:
        problems += screens.look_at(app, name, size).problems
    assert problems == []


def test_the_scales_reach_the_screens(app):
    """The check above looks at what the scales change: the pause question at 200% is
    drawn larger than at 100% (else it would pass by looking at 100% again), and still
    within the window."""
    heights = {}
    for factor in (1.0, 2.0):
        scaled(app, factor, factor)
        dialog = screens.show(app, "pause-question").dialog
        dialog.layout()
        x, y, width, height = dialog.rect
        assert x > 0 and y > 0 and x + width < 1280 and y + height < 720
        heights[factor] = dialog.buttons[0].size[1]
    assert heights[2.0] > 2 * heights[1.0]


LANGUAGE_SIZES = [(language, size) for language in ("de", "ar", "ja", "pseudo")
                  for size in ((320, 180), (640, 360), (1280, 720))] + [("ja", (3840, 2160))]


@pytest.mark.parametrize(("language", "size"), LANGUAGE_SIZES,
                         ids=lambda v: v if isinstance(v, str) else f"{v[0]}x{v[1]}")
def test_every_screen_fits_at_200_percent_in_every_language(app, language, size):
    scaled(app, 2.0, 2.0)
    problems = []
    for name in screens.SCREENS:
        problems += screens.look_at(app, name, size, language=language).problems
    assert problems == []


def test_every_screen_fits_at_ui_100_and_text_200_in_pseudo(app):
    """The text at 200% on a UI at 100% (a player who wants larger letters only), in the
    longest language at 640x360: the Controls page's key and gamepad labels ran out of
    their panel (the action buttons then shrink their text, and the labels theirs)."""
    scaled(app, 1.0, 2.0)
    problems = []
    for name in screens.SCREENS:
        problems += screens.look_at(app, name, (640, 360), language="pseudo").problems
    assert problems == []


def test_settings_tabs_keep_to_a_portrait_window_at_200_percent(app):
    """At 360x640 in pseudo with UI and text at 200%, "Accessibility" alone was wider than
    the tab bar and ran off the window: its title is drawn smaller (every tab's alike),
    each tab within the bar and the bar within the window."""
    scaled(app, 2.0, 2.0)
    size = (360, 640)
    look = screens.look_at(app, "settings-accessibility", size, language="pseudo")
    assert look.problems == []
    try:
        screens._resized(app, size)  # laid out at that size (no GL frame needed)
        bar = app.stack.top.tabs.bar
        (left, _top), (width, _height) = bar.absolute_position, bar.size
        rects = bar.tab_rects(bar.layout_theme)
        assert len({y for _x, y, _w, _h in rects}) > 1  # rows of tabs: a narrow bar
        assert all(x >= 0 and x + w <= width for x, _y, w, _h in rects)
        assert left >= 0 and left + width <= size[0]
        _problems, drawing = screens.probe(app, size)
        titles = [d for d in drawing.drawn if d.kind == "text" and d.layer == "settings"
                  and d.text in bar._tabs.titles]
        assert len(titles) == 4 and all(d.rect[0] + d.rect[2] <= size[0] for d in titles)
        assert len({round(d.rect[3]) for d in titles}) == 1  # one size for every title
    finally:
        screens._resized(app, (1280, 720))


@pytest.mark.parametrize(("ui", "text"), [(1.0, 2.0), (2.0, 2.0)], ids=["100-200", "200"])
def test_a_settings_selector_draws_its_longest_option_inside_a_narrow_page(app, ui, text):
    """At 320x360 in pseudo with the text at 200%, the AO mode's "Baked (texture)" needs
    311 pixels (353 at a UI of 200%) on a page of 304 (288): the Selector keeps to the
    page and draws that option smaller, whole and inside its box."""
    scaled(app, ui, text)
    size = (320, 360)
    assert screens.look_at(app, "settings-graphics", size, language="pseudo").problems == []
    try:
        screens.resize(app, size)
        settings = app.stack.top
        selector = settings.graphics.mode
        assert "ţééẋţüüŕéé" in str(selector.value)  # the screen shows its longest option
        assert selector.measure(selector.layout_theme)[0] > settings.tabs.page.size[0]
        _problems, drawing = screens.probe(app, size)
        (x, y), (width, height) = selector.absolute_position, selector.size
        (page_x, _), (page_width, _) = settings.tabs.page.absolute_position, \
            settings.tabs.page.size
        assert page_x <= x and x + width <= page_x + page_width
        [option] = [d for d in drawing.drawn if d.kind == "text" and d.text == selector.value]
        left, top, text_width, text_height = option.rect
        assert x < left and left + text_width < x + width
        assert y <= top and top + text_height <= y + height
        if option.clip is not None:  # the page's: the option is whole inside it
            assert option.clip[0] <= left and left + text_width <= option.clip[0] + option.clip[2]
    finally:
        screens.resize(app, (1280, 720))


def test_the_pause_menu_keeps_to_the_room_the_hud_leaves(app):
    """Between the score and time panels and the hint line, at 200% in German (where the
    column, fitted to the window, covered the hint line)."""
    scaled(app, 2.0, 2.0)
    screens.look_at(app, "pause", (1280, 720), language="de")  # the app's own size
    game, pause = app.stack.states[0], app.stack.top
    x, y, width, height = game.hud.free_area
    (left, top), (column_width, column_height) = pause.root.absolute_position, pause.root.size
    assert height > 0 and y <= top and top + column_height <= y + height
    assert x <= left and left + column_width <= x + width


def test_a_squeezed_column_keeps_its_rhythm(app):
    """Squeezed into that room, the pause heading keeps a gap over its first button at
    least as tall as the gaps between the buttons (it sat on the button, the buttons
    still far apart, when the gaps gave up their room before the spacing)."""
    scaled(app, 2.0, 2.0)
    screens.look_at(app, "pause", (1280, 720), language="de")
    pause = app.stack.top
    heading_bottom = pause.heading.absolute_position[1] + pause.heading.size[1]
    buttons = [pause.buttons[name] for name in ("Resume", "Settings", "Back to menu")]
    tops = [button.absolute_position[1] for button in buttons]
    spacing = tops[1] - (tops[0] + buttons[0].size[1])
    assert spacing >= 1 and tops[0] - heading_bottom >= spacing


def _veiled(luminance: np.ndarray) -> tuple[np.ndarray, list[Drawn]]:
    """A 320x180 frame of grey `luminance` rows, under the pause's veil and a dialog's
    backdrop, with a dialog over its middle."""
    image = np.repeat(np.repeat(luminance[:, None, None], 320, axis=1), 4, axis=2)
    window = (0.0, 0.0, 320.0, 180.0)
    drawn = [Drawn("fill", window, None, "pause", color=(0, 0, 0, 150 / 255)),
             Drawn("fill", window, None, "pause", color=(0, 0, 0, 0.5)),
             Drawn("fill", (10.0, 30.0, 300.0, 120.0), None, "pause", color=(0.2, 0.2, 0.2, 1))]
    return image.astype(np.uint8), drawn


def test_the_view_check_judges_the_view_under_its_veils():
    """Under two veils, strips of sky and floor 11 levels apart on screen are a view (50
    levels apart without the veils); a flat one is still no view."""
    rows = np.linspace(40, 51, 180)
    assert screens.view_problems(*_veiled(rows)) == []
    flat = screens.view_problems(*_veiled(np.full(180, 40.0)))
    assert len(flat) == 1 and "does not show" in flat[0]
