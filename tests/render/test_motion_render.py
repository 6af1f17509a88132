"""Motion drawn by both real renderers: a state transition shows both states mid-way."""

from __future__ import annotations

import numpy as np
import pytest
from gallery_support import draw_with_gl, draw_with_software

from guikit import anim
from guikit.states import State, StateStack

W, H = 200, 100
BLUE = (0.0, 0.0, 1.0, 1.0)
GREEN = (0.0, 1.0, 0.0, 1.0)


class Colour(State):
    opaque = True

    def __init__(self, stack, context, color=BLUE) -> None:
        super().__init__(stack, context)
        self.color = color

    def draw(self, renderer) -> None:
        renderer.fill_rect((0, 0, *renderer.size), self.color)


def frame_gl(stack) -> np.ndarray:
    return draw_with_gl(None, stack, (W, H), clear=(0, 0, 0, 1))


def frame_software(stack) -> np.ndarray:
    return draw_with_software(None, stack, (W, H))


@pytest.fixture(params=["gl", "software"])
def frame(request):
    if request.param == "gl":
        request.getfixturevalue("gl_context")
        return frame_gl
    return frame_software


@pytest.fixture
def stack():
    anim.reduce_motion = False
    made = StateStack()
    made.register("blue", Colour, color=BLUE)
    made.register("green", Colour, color=GREEN)
    made.push("blue")
    made.apply_pending_changes()
    return made


def test_a_slide_shows_both_states_side_by_side_mid_way(stack, frame):
    stack.push("green", transition="slide_left", duration=1.0)
    stack.apply_pending_changes()
    stack.update(0.5)
    p = anim.ease("out_cubic")(0.5)          # 0.875: the new state is 7/8 of the way in
    edge = round(W * (1 - p))                  # where blue ends and green starts: x = 25
    pixels = frame(stack)
    assert tuple(pixels[50, edge - 3][:3]) == (0, 0, 255)
    assert tuple(pixels[50, edge + 3][:3]) == (0, 255, 0)
    assert (pixels[:, :edge - 1, 2] == 255).all() and (pixels[:, edge + 1:, 1] == 255).all()
    stack.update(0.5)
    assert (frame(stack)[..., 1] == 255).all()  # the end: green alone


def test_a_fade_blends_the_two_mid_way(stack, frame):
    stack.push("green", transition="fade", duration=1.0)
    stack.apply_pending_changes()
    stack.update(0.5)                          # in_out_quad: exactly half-way
    pixels = frame(stack).astype(int)
    assert np.abs(pixels[..., 1] - 128).max() <= 1
    assert np.abs(pixels[..., 2] - 127).max() <= 1
