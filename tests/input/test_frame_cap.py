"""The frame cap: when the swap does not wait for the display, the loop sleeps instead.

An offscreen window's swap never waits (whatever swap interval the driver accepts),
which is exactly the case of a driver refusing vsync on screen: these run the real
Application loop there and time it.
"""

from __future__ import annotations

import time

import pytest

from demo import build_app
from demo.game import settings_apply
from guikit.app import Application
from guikit.frame_cap import FrameCap, checked_fps

FRAMES = 12


@pytest.fixture
def title_app(tmp_path):
    def make(**options):
        app = build_app(headless=True, size=(64, 36), config_dir=tmp_path / "config", **options)
        made.append(app)
        return app
    made: list[Application] = []
    yield make
    for app in made:
        app.close()


def timed_run(app, frames=FRAMES):
    app.run(frames=2)  # the first frames make the GL objects
    wall, cpu = time.perf_counter(), time.process_time()
    app.run(frames=frames)
    return time.perf_counter() - wall, time.process_time() - cpu


def test_a_cap_holds_the_loop_to_its_rate_and_the_cpu_rests(title_app):
    app = title_app(fps_cap=30)
    assert app.effective_fps_cap == 30
    wall, cpu = timed_run(app)
    assert wall >= (FRAMES - 1) / 30 * 0.95, f"{FRAMES} frames at 30 fps took {wall:.3f} s"
    assert app.frame_cap.slept > wall * 0.5, "most of the time is spent asleep"
    assert cpu < wall * 0.6


def test_offscreen_there_is_no_cap_unless_one_is_asked_for(title_app):
    app = title_app()
    assert app.fps_cap is None and app.effective_fps_cap == 0
    wall, _ = timed_run(app, frames=30)
    assert app.frame_cap.slept == 0.0
    assert wall < 30 / 60, "uncapped, 30 tiny frames take far less than half a second"


def test_a_cap_also_holds_when_vsync_is_accepted_but_the_swap_does_not_wait(title_app):
    app = title_app(fps_cap=40, vsync=True)
    app.window.vsync = True  # as a driver that accepts swap interval 1 and ignores it
    wall, _ = timed_run(app, frames=20)
    assert wall >= 19 / 40 * 0.9


def test_the_frame_cap_setting_reaches_the_loop(title_app):
    app = title_app()
    settings_apply.change(app.context, "fps_cap", 30.0)
    assert app.fps_cap == 30 and app.effective_fps_cap == 30
    settings_apply.change(app.context, "fps_cap", 0.0)
    assert app.effective_fps_cap == 0
    settings_apply.change(app.context, "fps_cap", "auto")
    assert app.fps_cap is None


def test_a_cap_from_the_command_line_wins_over_the_saved_one(title_app, tmp_path):
    app = title_app()
    settings_apply.change(app.context, "fps_cap", 30.0)
    app.close()
    again = title_app(fps_cap=50)
    assert again.context.preferences.fps_cap == 30.0
    assert again.effective_fps_cap == 50


@pytest.mark.parametrize("bad", [-1, float("nan"), float("inf"), "60", True])
def test_a_bad_cap_is_refused_naming_it(bad):
    with pytest.raises(ValueError, match="fps_cap must be 0"):
        checked_fps(bad)


def test_a_frame_slower_than_the_period_is_not_slowed_further():
    cap = FrameCap(100.0)
    cap.wait()  # the first frame sets the deadline
    time.sleep(0.03)  # three periods late
    start = time.perf_counter()
    assert cap.wait() == 0.0
    assert time.perf_counter() - start < 0.005


def test_an_idle_menu_is_not_drawn_again_until_something_changes(title_app):
    from guikit.events import Key, KeyPressed, KeyReleased
    from states import MENU

    app = title_app()
    app.stack.clear()
    app.stack.push(MENU)
    app.stack.apply_pending_changes()
    app.run(frames=3)
    drawn = app.frames_drawn
    app.run(frames=30)
    assert app.frames_drawn == drawn, "nothing moved: nothing to draw"
    app.post(KeyPressed(Key.DOWN))
    app.post(KeyReleased(Key.DOWN))
    app.run(frames=1)
    assert app.frames_drawn == drawn + 1, "a key redraws it"
    app.window.resize(48, 30)
    app.run(frames=2)
    assert app.frames_drawn >= drawn + 2, "a new window size redraws it"
    app.redraw_when_idle = True
    before = app.frames_drawn
    app.run(frames=5)
    assert app.frames_drawn == before + 5


def test_the_title_is_drawn_when_its_prompt_blinks_only(title_app):
    app = title_app()
    app.run(frames=2)
    drawn = app.frames_drawn
    app.run(frames=60)  # one second of fixed steps: the prompt blinks twice
    assert app.frames_drawn - drawn == 2
