"""The whole demo, offscreen with real GL, driven by posted events like a player would.

Each screen is saved as a PNG in the test's temporary folder and checked at a
few pixels, so a screen that silently stops drawing fails here.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from demo import build_app, build_context
from demo.game.actions import Action
from guikit.events import (
    Key,
    KeyPressed,
    KeyReleased,
    MouseButtonPressed,
    MouseButtonReleased,
    MouseMoved,
)
from guikit.imageio import load_image
from guikit.testing import Driver
from states import GAME, INTRO, LOADOUT, MENU, PAUSE, SETTINGS, TITLE
from states.look import BACKGROUND_TOP
from states.menu import MENU_ITEMS
from states.pause import OVERLAY_ALPHA

ROOT = Path(__file__).resolve().parents[2]
SIZE = (640, 360)


@pytest.fixture
def app(tmp_path):
    application = build_app(headless=True, size=SIZE, config_dir=tmp_path / "config")
    yield application
    application.close()


def ids(app):
    return [state.state_id for state in app.stack.states]


def tap(app, key, frames=2):
    app.post(KeyPressed(key))
    app.post(KeyReleased(key))
    app.run(frames=frames)


def click(app, component, frames=2):
    x, y = component.absolute_position
    w, h = component.size
    centre = (x + w / 2, y + h / 2)
    app.post(MouseMoved(*centre))
    app.post(MouseButtonPressed(*centre))
    app.post(MouseButtonReleased(*centre))
    app.run(frames=frames)


def shot(app, tmp_path, name):
    Driver(app).settle()  # a screen change fades or slides: look at where it ends
    path = app.screenshot(tmp_path / f"{name}.png")
    image = load_image(path)
    assert image.shape == (SIZE[1], SIZE[0], 4)
    return image


def rgb(image, x, y):
    return image[int(y), int(x), :3].astype(int)


def inside(component, dx=6):
    """A pixel inside a widget's skin, left of its centred text."""
    x, y = component.absolute_position
    return x + dx + 4, y + component.size[1] / 2


def is_amber(pixel):
    r, g, b = pixel
    return r > 180 and g > 110 and b < 110


def is_slate(pixel):
    r, g, b = pixel
    return max(r, g, b) < 90 and b >= r


def test_build_app_is_ready_but_not_running(app, tmp_path):
    assert ids(app) == [TITLE]
    assert app.frames == 0
    context = app.context
    assert context.bindings.key_for(Action.MOVE_FORWARD) is Key.W
    assert context.bindings_path == tmp_path / "config" / "keys.json"
    assert context.fonts.get("bold") is not None
    assert context.textures is not None


def test_the_tour_from_title_to_exit(app, tmp_path):
    # Title: background, a white title, the prompt blinking every 0.5 s.
    app.run(frames=2)
    title = shot(app, tmp_path, "title")
    assert np.abs(rgb(title, 4, 4) - np.array(BACKGROUND_TOP[:3]) * 255).max() <= 3
    title_band = title[int(SIZE[1] * 0.30): int(SIZE[1] * 0.40), :, :3]
    assert title_band.min(axis=2).max() > 240  # white glyph pixels
    prompt_band = (slice(int(SIZE[1] * 0.72), int(SIZE[1] * 0.80)), slice(None))
    assert any(is_amber(p) for p in title[prompt_band][:, :, :3].reshape(-1, 3))
    app.run(frames=30)
    assert not app.stack.top.show_prompt
    blinked = shot(app, tmp_path, "title-blink")
    assert not any(is_amber(p) for p in blinked[prompt_band][:, :, :3].reshape(-1, 3))

    # Menu: Play selected (amber), the others slate.
    tap(app, Key.RETURN)
    assert ids(app) == [MENU]
    menu_state = app.stack.top
    menu = shot(app, tmp_path, "menu")
    assert is_amber(rgb(menu, *inside(menu_state.buttons["Play"])))
    assert is_slate(rgb(menu, *inside(menu_state.buttons["Settings"])))

    # Settings: rebind Move Forward to J.
    tap(app, Key.DOWN)
    tap(app, Key.DOWN)
    tap(app, Key.RETURN)
    assert ids(app) == [MENU, SETTINGS]
    settings_state = app.stack.top
    settings = shot(app, tmp_path, "settings")
    assert is_amber(rgb(settings, *inside(settings_state.binding_buttons[Action.MOVE_FORWARD])))
    assert is_slate(rgb(settings, *inside(settings_state.binding_buttons[Action.MOVE_BACK])))
    tap(app, Key.RETURN)
    assert settings_state.waiting_action is Action.MOVE_FORWARD
    tap(app, Key.J)
    assert app.context.bindings.key_for(Action.MOVE_FORWARD) is Key.J
    assert settings_state.key_labels[Action.MOVE_FORWARD].text == "J"
    saved = json.loads((tmp_path / "config" / "keys.json").read_text())
    assert saved["bindings"]["MOVE_FORWARD"]["keys"] == ["J"]
    rebound = shot(app, tmp_path, "settings-rebound")
    label = settings_state.key_labels[Action.MOVE_FORWARD]
    lx, ly = label.absolute_position
    lw, lh = label.size
    glyphs = rebound[int(ly): int(ly + lh), int(lx): int(lx + lw), :3].reshape(-1, 3)
    assert any(is_amber(p) for p in glyphs)  # the "J" is drawn in the accent colour

    # Back, then Play.
    tap(app, Key.ESCAPE)
    assert ids(app) == [MENU]
    tap(app, Key.UP)
    tap(app, Key.UP)
    tap(app, Key.RETURN)
    assert ids(app) == [LOADOUT]
    tap(app, Key.RETURN)  # Start
    assert ids(app) == [INTRO]  # the first round of the session: the intro first
    tap(app, Key.ESCAPE)  # straight to the round
    assert ids(app) == [GAME]
    game_state = app.stack.top

    # The camera moves while J is held, and not with the old key W.
    start = game_state.camera.position.copy()
    app.post(KeyPressed(Key.W))
    app.run(frames=10)
    app.post(KeyReleased(Key.W))
    assert np.array_equal(game_state.camera.position, start)
    app.post(KeyPressed(Key.J))
    app.run(frames=30)
    moving = game_state.camera.position.copy()
    assert moving[2] - start[2] > 2.0  # about 3 units in half a second
    app.post(KeyReleased(Key.J))
    app.run(frames=5)
    stopped = game_state.camera.position.copy()
    app.run(frames=5)
    assert np.array_equal(game_state.camera.position, stopped)
    game = shot(app, tmp_path, "game")
    sky = rgb(game, SIZE[0] * 0.6, 8)  # right of the SSAO scene's HUD, left of the columns
    assert sky[2] > 150 and sky[2] > sky[0]  # a blue sky
    ground = rgb(game, 8, SIZE[1] - 8)
    assert np.abs(ground - sky).max() > 20 and ground.max() < sky.max()

    # Escape pauses: the game stays drawn beneath a darker overlay and its clock stops.
    app.post(KeyPressed(Key.ESCAPE))
    app.run(frames=1)
    assert ids(app) == [GAME, PAUSE]
    clock = game_state.clock
    app.post(KeyReleased(Key.ESCAPE))
    app.post(KeyPressed(Key.J))
    app.run(frames=20)
    app.post(KeyReleased(Key.J))
    app.run(frames=1)
    assert game_state.clock == clock
    assert np.array_equal(game_state.camera.position, stopped)
    paused = shot(app, tmp_path, "pause")
    keep = 1 - OVERLAY_ALPHA / 255
    for x, y in ((8, 8), (8, SIZE[1] - 8), (SIZE[0] - 8, SIZE[1] / 2)):
        assert np.abs(rgb(paused, x, y) - rgb(game, x, y) * keep).max() <= 3, (x, y)
    heading = paused[int(SIZE[1] * 0.30): int(SIZE[1] * 0.42), :, :3]
    assert heading.min(axis=2).max() > 240  # "Game Paused" in white
    pause_state = app.stack.top
    assert is_amber(rgb(paused, *inside(pause_state.buttons["Resume"])))

    # Back to menu asks first, then clears the stack; Exit empties it and the app closes.
    tap(app, Key.DOWN)
    tap(app, Key.DOWN)
    tap(app, Key.RETURN)
    assert ids(app) == [GAME, PAUSE] and pause_state.dialog_open
    tap(app, Key.LEFT)  # from Keep playing, where the focus starts, to Back to menu
    tap(app, Key.RETURN)
    assert ids(app) == [MENU]
    Driver(app).settle()  # the menu fades in over the game, destroyed at the end
    assert game_state._view._gl is None  # on_destroy released the scene's GL objects
    for _ in range(MENU_ITEMS.index("Exit")):
        tap(app, Key.DOWN)
    tap(app, Key.RETURN)
    assert ids(app) == [MENU] and app.stack.top.dialog_open, "Exit asks first"
    tap(app, Key.LEFT)  # from Cancel, where the focus starts, to Quit
    tap(app, Key.RETURN, frames=5)
    assert app.stack.is_empty
    assert not app.is_running
    assert sorted(p.name for p in tmp_path.glob("*.png")) == [
        "game.png", "menu.png", "pause.png", "settings-rebound.png", "settings.png",
        "title-blink.png", "title.png",
    ]

    # The next start loads the changed key.
    assert build_context(tmp_path / "config").bindings.key_for(Action.MOVE_FORWARD) is Key.J


def test_the_demo_by_mouse(app, tmp_path):
    app.post(MouseButtonPressed(10, 10))
    app.post(MouseButtonReleased(10, 10))
    app.run(frames=1)
    assert ids(app) == [MENU]
    click(app, app.stack.top.buttons["Settings"])
    assert ids(app) == [MENU, SETTINGS]
    settings_state = app.stack.top
    click(app, settings_state.binding_buttons[Action.MOVE_RIGHT])
    assert settings_state.waiting_action is Action.MOVE_RIGHT
    tap(app, Key.A)  # Move Left's key: the two swap
    assert app.context.bindings.key_for(Action.MOVE_LEFT) is Key.D
    assert settings_state.notice == "Move Left is now on D"
    swapped = shot(app, tmp_path, "settings-swap")
    assert swapped[:, :, :3].std() > 10
    click(app, settings_state.reset_button)
    assert app.context.bindings.key_for(Action.MOVE_LEFT) is Key.A
    click(app, settings_state.back_button)
    assert ids(app) == [MENU]
    click(app, app.stack.top.buttons["Play"])
    assert ids(app) == [LOADOUT]
    click(app, app.stack.top.start_button)
    assert ids(app) == [INTRO]
    for _ in range(2):  # a click shows the whole intro, the next starts the round
        app.post(MouseButtonPressed(10, 10))
        app.post(MouseButtonReleased(10, 10))
        app.run(frames=1)
    assert ids(app) == [GAME]
    app.post(KeyPressed(Key.ESCAPE))
    app.run(frames=1)
    click(app, app.stack.top.buttons["Resume"])
    assert ids(app) == [GAME]
    app.post(KeyPressed(Key.ESCAPE))
    app.run(frames=1)
    pause_state = app.stack.top
    click(app, pause_state.buttons["Back to menu"])
    assert pause_state.dialog_open
    click(app, pause_state.dialog.buttons[0])
    assert ids(app) == [MENU]
    menu_state = app.stack.top
    menu = shot(app, tmp_path, "menu")
    click(app, menu_state.buttons["Exit"])
    assert ids(app) == [MENU] and menu_state.dialog_open, "Exit asks first"
    asked = shot(app, tmp_path, "menu-quit")
    dx, dy = menu_state.dialog.absolute_position
    dw, dh = menu_state.dialog.size
    assert rgb(asked, 4, 4).sum() < rgb(menu, 4, 4).sum(), "the menu is dimmed behind it"
    inside_dialog = asked[int(dy): int(dy + dh), int(dx): int(dx + dw), :3]
    assert inside_dialog.std() > 10, "its title, text and buttons are drawn"
    click(app, menu_state.dialog.buttons[0])  # Quit
    assert not app.is_running


def test_a_resize_lays_the_menu_out_again(app, tmp_path):
    from guikit.events import Resized

    tap(app, Key.RETURN)
    play = app.stack.top.buttons["Play"]
    before = play.absolute_position
    app.post(Resized(1280, 720))
    app.run(frames=1)
    assert play.absolute_position != before
    assert play.size[1] == pytest.approx(52)


TOUR_STEMS = ["01-title", "02-menu", "03-highscores-empty", "04-settings", "05-loadout",
              "06-intro", "07-game", "08-game-orb-collected", "09-pause", "10-pause-confirm",
              "11-results-name", "12-results", "13-highscores", "14-menu-quit"]


def _tour_stems(names):
    """The stems, with Settings' tabs (when it has them) folded into one "settings" entry."""
    stems, settings = [], False
    for name in names:
        bare = name.split("-", 1)[1]
        if bare.startswith("settings"):
            if settings:
                continue
            settings, bare = True, "settings"
        stems.append(f"{len(stems) + 1:02d}-{bare}")
    return stems


def test_the_tour_plays_a_real_round_and_saves_its_high_score(app, tmp_path):
    from demo.game.highscores import HighScoreTable
    from demo.tour import TOUR_NAME, Tour

    tour = Tour(app, tmp_path / "tour")
    shots = tour.play()
    assert not app.is_running, "the tour ends by quitting through the Exit dialog"
    assert tour.collected >= 1
    assert tour.auto_scale is not None, "a fresh configuration plays at the Auto scale"
    # The shot waits for Auto to settle (two of its windows with no change). Which scale
    # it settles at, and where it goes once flying begins, depends on the machine's load,
    # so only the wait is checked here; tests/demo/test_orbs_on_screen.py shows orbs at each.
    assert tour.settle_frames >= 20, "the game shot waits for Auto to settle"
    assert tour.game_shot_scale is not None and tour.game_shot_scale <= 1.0
    assert _tour_stems([p.stem for p in shots]) == TOUR_STEMS
    table = HighScoreTable.load(tmp_path / "config" / "highscores.json")
    assert [(e.name, e.orbs) for e in table.entries] == [(TOUR_NAME, tour.collected)]
    assert [p.stem.split("-", 1)[1] for p in shots][3:6] == [
        "settings-controls", "settings-graphics", "settings-audio"], "each Settings tab"
    images = {p.stem.split("-", 1)[1]: load_image(p) for p in shots}
    for name, image in images.items():
        assert image.shape == (SIZE[1], SIZE[0], 4), name
        assert image[:, :, :3].std() > 5, name
    # The game shots show the scene (a blue sky), the quit shot the dimmed menu.
    assert images["game"][4:40, :, 2].max() > 150
    assert images["menu-quit"][:, :, :3].mean() < images["menu"][:, :, :3].mean()


def test_python_m_demo_with_no_display_tours_and_saves_a_screenshot_per_screen(tmp_path):
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    env.pop("SDL_VIDEODRIVER", None)
    result = subprocess.run(
        [sys.executable, "-m", "demo", "--tour-dir", str(tmp_path / "tour"), "--size", "320x180"],
        capture_output=True, text=True, timeout=300, cwd=ROOT, env=env)
    assert result.returncode == 0, result.stderr
    assert "running offscreen" in result.stdout
    paths = [Path(line.split(": ", 1)[1]) for line in result.stdout.splitlines()
             if line.startswith("screenshot: ")]
    assert _tour_stems([p.stem for p in paths]) == TOUR_STEMS
    for path in paths:
        image = load_image(path)
        assert image.shape == (180, 320, 4)
        assert image[:, :, :3].std() > 5, path


@pytest.mark.parametrize("size", [(320, 180), (1280, 720)])
def test_the_quit_question_fits_the_window_and_gives_the_theme_back(tmp_path, size):
    application = build_app(headless=True, size=size, config_dir=tmp_path)
    with application:
        theme = application.renderer.theme
        tap(application, Key.RETURN)
        menu_state = application.stack.top
        for _ in range(MENU_ITEMS.index("Exit")):
            tap(application, Key.DOWN)
        tap(application, Key.RETURN)
        assert menu_state.dialog_open
        x, y = menu_state.dialog.absolute_position
        w, h = menu_state.dialog.size
        assert w > 0 and h > 0
        assert x >= 0 and x + w <= size[0] and y >= 0 and y + h <= size[1], (x, y, w, h)
        assert w <= size[0] * 0.9, "a box with room around it"
        tap(application, Key.ESCAPE)
        assert not menu_state.dialog_open and application.renderer.theme is theme
