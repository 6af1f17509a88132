"""The window changing size under the player: every screen lays out again, nothing breaks.

A window resized to any size from 1x1 up, several times a frame, while a question
is open, while the tabs switch or while a key is being rebound, must lay out
without an exception, and once it settles at a real size the screen must pass
the player's-eye checks there. The Graphics tab shows the window's real size.
"""

from __future__ import annotations

import random

import pytest
from game_support import demo_app

from demo import screens
from guikit.events import Key, KeyPressed, KeyReleased, Resized

SIZES = [(1, 1), (3, 2), (2, 900), (1600, 1), (17, 9), (320, 180), (5000, 40), (640, 360)]


@pytest.fixture(scope="module")
def app(tmp_path_factory):
    yield from demo_app(tmp_path_factory.mktemp("config"))


def tap(app, key):
    app.post(KeyPressed(key))
    app.post(KeyReleased(key))


def storm(app, seed, between=None):
    """Bursts of Resized events, several a frame, the window itself resized too."""
    chooser = random.Random(seed)
    for burst in range(6):
        for _ in range(3):
            app.post(Resized(*chooser.choice(SIZES)))
        if between is not None:
            between(burst)
        app.window.resize(*chooser.choice([(64, 36), (320, 180), (200, 600)]))
        app.run(frames=1)
    app.window.resize(640, 360)
    app.run(frames=2)


@pytest.mark.parametrize("name", ["exit-question", "pause-question", "settings-controls",
                                  "settings-graphics", "results-name", "highscores", "game"])
def test_a_resize_storm_lays_out_and_the_screen_comes_back_whole(app, name):
    top = screens.show(app, name)

    def poke(burst):
        if name.startswith("settings"):
            tap(app, Key.E)  # a tab switch in the storm
        elif name == "results-name":
            app.post(KeyPressed(Key.W))

    storm(app, hash(name), poke)
    assert app.stack.top is top, "the screen is still the one shown"
    problems, _ = screens.probe(app, (640, 360))
    assert problems == []


def test_a_resize_storm_during_a_rebind_capture(app):
    settings = screens.show(app, "settings-controls")
    tap(app, Key.RETURN)  # Move Forward waits for its key
    app.run(frames=1)
    assert settings.waiting_action is not None
    storm(app, 7)
    assert settings.waiting_action is not None, "the capture goes on"
    app.post(KeyPressed(Key.I))
    app.post(KeyReleased(Key.I))
    app.run(frames=1)
    assert settings.key_labels[next(iter(settings.key_labels))].text == "I"
    assert screens.probe(app, (640, 360))[0] == []


def test_the_graphics_tab_shows_the_window_s_real_size(app):
    settings = screens.show(app, "settings-graphics")
    resolution = settings.graphics.resolution
    app.window.resize(900, 500)
    app.run(frames=2)
    assert resolution.value == "900 x 500", "a size of the player's own drag"
    assert app.context.preferences.resolution == "1280x720", "showing it saves nothing"
    app.window.resize(960, 540)
    app.run(frames=2)
    assert resolution.value == "960 x 540" and len(resolution.options) == 6
    app.window.resize(640, 360)
    app.run(frames=2)
