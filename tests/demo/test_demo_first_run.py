"""A new player's first run: what the demo shows and says before anything is set.

The readout starts hidden and, shown, measures the frames the game draws; the
paused game is not rendered again; a machine without a sound card hears nothing
and reads one line; the command line names itself and its defaults as the
README does; the baker's help needs no numba.
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from game_support import demo_app, start_game

from demo import build_app
from demo.__main__ import build_parser
from guikit.events import Key, KeyPressed, KeyReleased
from states import GAME, PAUSE, SETTINGS

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture
def app(tmp_path):
    yield from demo_app(tmp_path / "config", (320, 180))


def tap(app, key, frames=2):
    app.post(KeyPressed(key))
    app.post(KeyReleased(key))
    app.run(frames=frames)


def test_the_readout_starts_hidden_for_a_new_player(app):
    game = start_game(app)
    assert app.context.preferences.show_frame_time is False
    assert game.scene_view.hud_lines() == [] and game.drawn_extras() == {}


def test_the_readout_measures_the_frames_drawn_not_the_time_spent_in_settings(app):
    game = start_game(app)
    tap(app, Key.F3)  # the readout on
    app.run(frames=20)
    before = game.scene_view.frame_ms
    tap(app, Key.ESCAPE)
    assert [s.state_id for s in app.stack.states] == [GAME, PAUSE]
    tap(app, Key.DOWN)
    tap(app, Key.RETURN)
    assert app.stack.top.state_id == SETTINGS
    app.run(frames=5)
    time.sleep(2.0)  # the player reads the settings for two seconds
    tap(app, Key.ESCAPE)
    tap(app, Key.ESCAPE)  # back to the game
    assert app.stack.top is game
    app.run(frames=3)
    after = game.scene_view.frame_ms
    # Counted as one frame, the two seconds would add 0.1 x 2000 ms to the average.
    assert after - before < 80.0, f"frame time {before:.0f} ms -> {after:.0f} ms"
    assert game.scene_view.hud_lines()[1][0].startswith("frame ")


def test_the_paused_game_is_shown_frozen_not_rendered_again(app):
    game = start_game(app)
    tap(app, Key.ESCAPE)
    scene = game.scene_view
    drawn = scene._drawn_frame
    app.run(frames=10)
    paused = app.read_frame()
    assert scene._drawn_frame == drawn, "the 3D scene was rendered again under the pause"
    middle = paused[40:140, 20:80, :3].astype(int)
    assert np.ptp(middle) > 12, "the frozen game shows under the veil (not a flat colour)"
    tap(app, Key.ESCAPE)
    app.run(frames=2)
    assert scene._drawn_frame > drawn, "playing again renders again"


def test_without_a_sound_card_there_is_one_line_and_no_alsa_noise(tmp_path):
    script = ("import logging; logging.basicConfig(level=logging.INFO)\n"
              "from guikit.audio import AudioPlayer\n"
              "player = AudioPlayer({})\n"
              "opened = player.open()\n"
              "player.close()\n"
              "print('OPENED' if opened else 'SILENT')\n")
    env = {**os.environ, "SDL_AUDIODRIVER": "alsa", "AUDIODEV": "hw:97"}
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True,
                          env=env, timeout=60, check=True)
    assert "ALSA lib" not in done.stderr, done.stderr
    if "SILENT" in done.stdout:
        lines = [line for line in done.stderr.splitlines() if "guikit.audio" in line]
        assert len(lines) == 1 and "no sound" in lines[0]


def test_the_help_names_the_command_it_was_started_as(monkeypatch):
    monkeypatch.setattr(sys, "argv", ["/usr/bin/guikit-demo", "--help"])
    text = build_parser().format_help()
    assert text.startswith("usage: guikit-demo")
    assert "python -m demo" not in text


def test_the_size_default_reads_the_same_in_help_and_the_docs():
    help_text = " ".join(build_parser().format_help().split())
    assert "default 1280x720, or the resolution chosen in Settings" in help_text
    readme = (ROOT / "docs" / "getting-started.md").read_text(encoding="utf-8")
    row = next(line for line in readme.splitlines() if line.startswith("| `--size WxH`"))
    assert "default 1280x720, or the resolution chosen in Settings" in row


def test_the_readme_sets_up_a_venv_plays_without_test_tools_and_times_the_suite():
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    assert "python -m venv .venv && . .venv/bin/activate" in readme
    assert re.search(r"pip install -e \.\s*&&\s*python -m demo", readme)
    assert re.search(r'pip install -e "\.\[test\]"\s*&&\s*python -m pytest', readme)
    assert re.search(r"takes\s+about \d+ minutes", readme)


def test_the_baker_s_help_works_without_numba():
    blocker = ("import sys, runpy\n"
               "sys.modules['numba'] = None  # as if the bake extra were not installed\n"
               "sys.argv = ['guikit.bake', '--help']\n"
               "runpy.run_module('guikit.bake', run_name='__main__')\n")
    done = subprocess.run([sys.executable, "-c", blocker], capture_output=True, text=True,
                          timeout=60, check=False)
    assert done.returncode == 0, done.stderr
    assert "python -m guikit.bake MESH.obj" in done.stdout
    assert 'pip install "guikit[bake]"' in done.stdout
    baking = subprocess.run([sys.executable, "-c", blocker.replace("'--help'", "'mesh.obj'")],
                            capture_output=True, text=True, timeout=60, check=False)
    assert baking.returncode == 1 and 'guikit[bake]' in baking.stderr


def test_the_debug_inset_is_drawn_under_the_time_panel_not_over_it(tmp_path):
    app = build_app(headless=True, size=(640, 360), config_dir=tmp_path / "config")
    with app:
        _inset_where_the_game_puts_it(app)


def test_the_debug_inset_hides_under_the_pause_and_in_a_small_window(tmp_path):
    """Under the pause the inset sat beside the menu's heading (at every size; at 320x180
    in Arabic the heading ran into it), and at 320x180 it is too small to read: the
    inset's rectangle shows the scene there, as with Debug View off."""
    from demo import screens

    app = build_app(headless=True, size=(640, 360), config_dir=tmp_path / "config")
    with app:
        game = start_game(app)
        view = game.scene_view
        view.lights_paused = True
        view.set_render_scale(0.5)

        def inset_pixels(debug_step: int, *, paused: bool) -> np.ndarray:
            if app.stack.top is not game:
                tap(app, Key.ESCAPE)  # resume: the next pause keeps a new frame
            view.debug_step = debug_step
            if paused:
                tap(app, Key.ESCAPE)
            x, y, w, h = rect
            return app.read_frame()[y:y + h, x:x + w, :3].astype(int)

        rect = game.debug_inset_rect(app.size)
        assert rect is not None and game.scene_extras() == {}  # Debug View off
        view.debug_step = 1
        assert game.scene_extras() == {"debug view inset": rect}  # playing at 640x360
        drawn = np.abs(inset_pixels(1, paused=False) - inset_pixels(0, paused=False))
        assert (drawn.max(axis=2) > 24).mean() > 0.3, "playing, the inset is drawn"
        paused = np.abs(inset_pixels(1, paused=True) - inset_pixels(0, paused=True))
        assert game.scene_extras() == {}
        # (the orbs bob between the two rounds: a few pixels change)
        assert (paused.max(axis=2) > 24).mean() < 0.1, "paused, it is not"
        tap(app, Key.ESCAPE)
        screens.resize(app, (320, 180))
        view.debug_step = 1
        assert game.debug_inset_rect(app.size) is None and game.scene_extras() == {}
        rect = (200, 40, 110, 62)  # where it was drawn, 107x60 under the time panel
        small = np.abs(inset_pixels(1, paused=False) - inset_pixels(0, paused=False))
        assert (small.max(axis=2) > 24).mean() < 0.1, "at 320x180 it is not drawn"


def _inset_where_the_game_puts_it(app):
    game = start_game(app)
    game.scene_view.lights_paused = True
    game.scene_view.set_render_scale(0.5)  # not Auto: both frames at one scale
    app.read_frame()
    off = app.read_frame()
    game.scene_view.debug_step = 1  # the ambient view, in its corner
    on = app.read_frame()
    changed = np.abs(on[..., :3].astype(int) - off[..., :3].astype(int)).max(axis=2) > 24
    x, y, w, h = game.debug_inset_rect(app.size)
    inside = np.zeros_like(changed)
    inside[y - 1: y + h + 1, x - 1: x + w + 1] = True
    assert changed[inside].mean() > 0.3, "the inset is drawn in its rectangle"
    assert not changed[~inside].any(), "and nowhere else"
    _, ty, _, th = (round(v) for v in game.hud.rects[1])
    assert y >= ty + th, "below the time panel"
