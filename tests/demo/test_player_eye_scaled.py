"""The player's-eye box checks at the Accessibility tab's extremes: every screen, at the six
window sizes, with the UI scale and the text size both at 75% and both at 200%.

`test_player_eye` looks at every screen at 100%; a player who sets "UI scale" and "Text
size" gets other layouts: at 200% the pause question was wider than the window and the
Settings footer ran off it, at 75% the HUD's hint line hugged the bottom edge and a link
wrapped onto two lines overlapped the link before it. The box and drawing checks need no
GL frame, so each (scales, size) costs well under a second; the pixels at these scales
were looked at by eye (see the CHANGELOG).
"""

from __future__ import annotations

import pytest

from demo import build_app, screens
from demo.game import assist, settings_apply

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
