"""The player's-eye checks: every screen of the demo, at six window sizes, in every bundled theme.

`demo.screens` reaches each screen with its longest content; `guikit.screencheck`
looks at it: every widget inside the window with a margin and inside its panel,
no two interactive widgets (or leaf widgets, or texts) over each other, nothing
of a layer covering the HUD below it, no text cut by its clip.

Every combination (14 screens x 6 sizes x 3 themes) gets the box and drawing
check: it needs no GL frame at its size, so it costs milliseconds. A real GL
frame, checked pixel by pixel (the edge band against the background alone, each
text found in its colour with a contrast that reads) and saved as a PNG, is
drawn for the sizes where layouts change most: the smallest and the design size
in the default theme, and a middle size in the light one. `python -m demo
--shots DIR` draws all 156 (a minute or two).

The screenshots go to $GUIKIT_SHOTS_DIR when it is set (to open them), else to
the test's temporary folder.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest

from demo import build_app, screens
from guikit.imageio import load_image

GL_LOOKS = (("default", (320, 180)), ("default", (1280, 720)), ("light", (640, 360)),
            ("high_contrast", (320, 180)), ("high_contrast", (1280, 720)))
"""The (theme, size) pairs drawn with GL and checked pixel by pixel in the suite."""


@pytest.fixture(scope="module")
def app(tmp_path_factory):
    """One application for the module (one GL context), opened at the largest GL size."""
    config = tmp_path_factory.mktemp("config")
    application = build_app(headless=True, size=screens.largest(size for _, size in GL_LOOKS),
                            config_dir=config, vsync=False)
    yield application
    application.close()


@pytest.fixture(scope="module")
def shots_dir(tmp_path_factory) -> Path:
    wanted = os.environ.get("GUIKIT_SHOTS_DIR")
    return Path(wanted) if wanted else tmp_path_factory.mktemp("shots")


@pytest.mark.parametrize("theme", screens.THEMES)
@pytest.mark.parametrize("size", screens.SIZES, ids=lambda s: f"{s[0]}x{s[1]}")
def test_every_screen_fits_its_window(app, size, theme):
    problems = []
    for name in screens.SCREENS:
        problems += screens.look_at(app, name, size, theme).problems
    assert problems == []


@pytest.mark.parametrize("size", screens.PORTRAIT_SIZES, ids=lambda s: f"{s[0]}x{s[1]}")
def test_every_screen_fits_a_portrait_window(app, size):
    """At 360x640 the title ran 200 px off both edges, the render-scale row's Auto and the
    audio readouts stuck out of the Settings page, the score's "+250" sat on the time
    panel. The box check (the default theme: the others lay out alike)."""
    problems = []
    for name in screens.SCREENS:
        problems += screens.look_at(app, name, size).problems
    assert problems == []


@pytest.mark.parametrize(("theme", "size"), GL_LOOKS, ids=lambda v: v if isinstance(v, str)
                         else f"{v[0]}x{v[1]}")
def test_every_screen_drawn_with_gl_reads_well_and_is_saved(app, theme, size, shots_dir):
    problems = []
    for name in screens.SCREENS:
        look = screens.look_at(app, name, size, theme, shots=shots_dir)
        problems += look.problems
        image = load_image(look.shot)
        assert image.shape[:2] == (size[1], size[0])
        assert np.ptp(image[..., :3]) > 40, f"{look.shot} is one flat colour"
    assert problems == []


def test_the_screens_are_every_screen_of_the_game():
    assert set(screens.SCREENS) >= {
        "title", "menu", "highscores", "settings-controls", "settings-graphics",
        "settings-audio", "settings-accessibility", "game", "pause", "pause-question",
        "results-name", "results", "exit-question"}
    assert screens.SIZES == ((320, 180), (640, 360), (900, 500), (1280, 720), (1920, 1080),
                             (3840, 2160))


def test_each_screen_is_reached_as_named(app):
    ids = {"title": "title", "menu": "menu", "highscores": "highscores", "game": "game",
           "pause": "pause", "results": "results", "results-name": "results"}
    for name, state_id in ids.items():
        assert screens.show(app, name).state_id == state_id
    assert screens.show(app, "results-name").entering_name
    assert not screens.show(app, "results").entering_name
    for index, tab in enumerate(("controls", "graphics", "audio", "accessibility")):
        assert screens.show(app, f"settings-{tab}").tabs.selected_index == index
    assert screens.show(app, "exit-question").dialog_open
    assert screens.show(app, "pause-question").dialog_open
    with pytest.raises(KeyError, match="no screen 'nowhere'"):
        screens.show(app, "nowhere")
