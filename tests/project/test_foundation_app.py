"""The Application loop, its screenshots and its shutdown, on a real offscreen window."""

from __future__ import annotations

import numpy as np
import pytest
import sdl2
from OpenGL import GL

from guikit.app import TIME_PER_UPDATE, Application, fixed_steps
from guikit.events import Key, KeyPressed, Quit, Resized
from guikit.imageio import load_image


class ColourStack:
    """A minimal stack: clears to a colour, records what reaches it."""

    def __init__(self, colour=(0.2, 0.4, 0.6, 1.0), fail_on_update: int | None = None):
        self.colour = colour
        self.events: list[object] = []
        self.updates = 0
        self.fail_on_update = fail_on_update
        self.is_empty = False

    def handle_event(self, event):
        self.events.append(event)

    def update(self, dt):
        assert dt == TIME_PER_UPDATE
        self.updates += 1
        if self.updates == self.fail_on_update:
            raise RuntimeError("state failed")

    def draw(self, renderer):
        GL.glClearColor(*self.colour)
        GL.glClear(GL.GL_COLOR_BUFFER_BIT)


@pytest.fixture
def app():
    application = Application("test", (160, 90), headless=True, vsync=False,
                              stack=ColourStack(), fixed_step_per_frame=True)
    yield application
    application.close()


def test_fixed_steps_follow_the_clock_and_cap_a_stall():
    assert fixed_steps(0.0, 1 / 60, 5) == (0, 0.0)
    count, left = fixed_steps(2.5 / 60, 1 / 60, 5)
    assert count == 2 and left == pytest.approx(0.5 / 60)
    assert fixed_steps(3.0, 1 / 60, 5) == (5, 0.0)  # a 3 s stall: 5 steps, the rest dropped


def test_window_opens_a_core_context_and_reports_it(app):
    major = GL.glGetIntegerv(GL.GL_MAJOR_VERSION)
    minor = GL.glGetIntegerv(GL.GL_MINOR_VERSION)
    assert (major, minor) >= (3, 3)
    assert app.gl_info["renderer"]
    assert app.size == (160, 90)


def test_run_for_frames_updates_once_per_frame_and_stays_open(app):
    app.run(frames=7)
    assert app.stack.updates == 7
    assert app.frames == 7
    assert app.is_running


def test_tweens_outside_a_tree_run_on_the_applications_fixed_step(app):
    from guikit import anim

    class Thing:
        x = 0.0

    thing = Thing()
    anim.tween(thing, "x", 1.0, 10 / 60, ease="linear")
    app.run(frames=5)
    assert thing.x == pytest.approx(0.5)
    app.run(frames=5)
    assert thing.x == 1.0


def test_posted_events_arrive_next_frame_in_order(app):
    app.post(KeyPressed(Key.A))
    app.post(KeyPressed(Key.B))
    assert app.stack.events == []
    app.run(frames=1)
    assert app.stack.events == [KeyPressed(Key.A), KeyPressed(Key.B)]


def test_quit_event_closes_the_application(app):
    app.post(Quit())
    app.run()
    assert not app.is_running
    assert not app.window.is_open


def test_empty_stack_stops_the_loop(app):
    app.stack.is_empty = True
    app.run(frames=100)
    assert app.frames == 0
    assert not app.is_running


def test_exception_in_a_state_closes_everything_and_propagates():
    application = Application("test", (64, 64), headless=True, vsync=False,
                              stack=ColourStack(fail_on_update=3), fixed_step_per_frame=True)
    released = []
    application.on_close(lambda: released.append(True))
    with pytest.raises(RuntimeError, match="state failed"):
        application.run(frames=10)
    assert released == [True]
    assert not application.window.is_open
    application.close()  # a second close is harmless


def test_screenshot_has_the_window_size_and_colour(app, tmp_path):
    app.run(frames=2)
    path = app.screenshot(tmp_path / "shot.png")
    image = load_image(path)
    assert image.shape == (90, 160, 4)
    np.testing.assert_allclose(image[45, 80], [51, 102, 153, 255], atol=1)


def test_resize_reaches_the_stack_in_framebuffer_pixels(app):
    sdl2.SDL_SetWindowSize(app.window._window, 200, 120)
    app.run(frames=2)
    resized = [e for e in app.stack.events if isinstance(e, Resized)]
    assert resized and resized[-1] == Resized(200, 120)
    assert app.size == (200, 120)
    assert app.context.window_size == (200, 120)
