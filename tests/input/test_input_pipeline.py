"""One input pipeline, the event guard then the repeat timer, in the Application and in the
overlays: an embedded GUI gets clamped, repeated input exactly as an Application's states."""

from __future__ import annotations

import ctypes

import sdl2

from guikit.backends.sdl import GLOverlay, to_sdl_event
from guikit.input import events as ev
from guikit.input.event_guard import MAX_COORDINATE, MAX_WINDOW_SIDE
from guikit.input.pipeline import InputPipeline


class Recorder:
    """A GUI root that keeps what it is given (what the overlay lets through)."""

    def __init__(self) -> None:
        self.seen: list[ev.Event] = []

    def handle_event(self, event: ev.Event) -> bool:
        self.seen.append(event)
        return False

    def draw(self, renderer) -> None:
        return None


def test_the_pipeline_guards_first_then_repeats():
    pipeline = InputPipeline()
    assert pipeline.feed(ev.MouseMoved(float("nan"), 3.0)) == [], "not a number: dropped"
    assert pipeline.feed(ev.Resized(99999, 0)) == [ev.Resized(MAX_WINDOW_SIDE, 1)]
    # A stick pushed past 1 is clamped to 1, and then presses the D-pad.
    out = pipeline.feed(ev.ControllerAxisMoved(ev.ControllerAxis.LEFT_Y, 7.0))
    assert out[0] == ev.ControllerAxisMoved(ev.ControllerAxis.LEFT_Y, 1.0)
    presses = [e for e in out if isinstance(e, ev.ControllerButtonPressed)]
    assert [e.button for e in presses] == [ev.ControllerButton.DPAD_DOWN]
    repeats = pipeline.update(pipeline.repeat.delay + 0.01)
    assert [(e.button, e.repeat) for e in repeats] == [(ev.ControllerButton.DPAD_DOWN, True)]
    assert pipeline.feed_all([ev.Quit(), ev.MouseMoved(float("inf"), 0)]) == [ev.Quit()]


def test_a_pysdl2_overlay_guards_real_sdl_events(gl_context):
    sdl2.SDL_FlushEvents(sdl2.SDL_FIRSTEVENT, sdl2.SDL_LASTEVENT)
    root = Recorder()
    overlay = GLOverlay(root, gamepads=False)
    try:
        for event in (ev.MouseMoved(2_000_000_000, 5), ev.Resized(640, 0)):
            made = to_sdl_event(event)
            assert sdl2.SDL_PushEvent(ctypes.byref(made)) == 1, sdl2.SDL_GetError()
        out = sdl2.SDL_Event()
        while sdl2.SDL_PollEvent(ctypes.byref(out)):
            if out.type in (sdl2.SDL_MOUSEMOTION, sdl2.SDL_WINDOWEVENT):
                overlay.handle_event(out)
        assert isinstance(overlay.input, InputPipeline)
        assert overlay.repeat is overlay.input.repeat, "the repeat timer is the pipeline's"
    finally:
        overlay.release()
    assert ev.MouseMoved(MAX_COORDINATE, 5) in root.seen, root.seen
    assert ev.Resized(640, 1) in root.seen, "a minimised window's 0 height is clamped to 1"
