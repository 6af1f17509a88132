"""The software renderer's retained canvas: repainted only where a frame changed, and
always the same, pixel for pixel, as a canvas drawn from scratch."""

from __future__ import annotations

import random

import numpy as np
import pytest

from guikit import Button, Container, Label, ListView, ScrollView, Slider, VBox
from guikit.events import MouseButtonPressed, MouseButtonReleased, MouseMoved
from guikit.render.software import SoftwareRenderer

W, H = 480, 340


class Screen:
    """Buttons, labels, a slider, a scrolled list and a scroll view (clips), and a text
    drawn into the frame under a clip of its own."""

    def __init__(self) -> None:
        self.root = Container()
        self.root.window_size = (W, H)
        column = VBox(spacing=6, position=(10, 10))
        self.buttons = [column.pack(Button(f"Button {i}", size=(120, 26))) for i in range(3)]
        self.label = column.pack(Label("Score 0", size=14))
        self.slider = column.pack(Slider(0, 10, 3, step=1, size=(120, 24)))
        self.root.pack(column)
        self.list = self.root.pack(ListView([f"Row {i}" for i in range(50)], row_height=20,
                                            size=(140, 120), position=(190, 10)))
        inner = VBox(spacing=4)
        for i in range(6):
            inner.pack(Label(f"Line {i}", size=12))
        self.scroll = self.root.pack(ScrollView(inner, size=(140, 60), position=(190, 150)))
        self.hint = self.root.pack(Label("Press A to jump", size=12, position=(360, 20)))
        self.caption = "frame text, clipped"
        self.blink = False

    def draw(self, renderer: SoftwareRenderer) -> None:
        renderer.fill_rect((0, 0, W, H), (0.05, 0.06, 0.09, 1.0))
        self.root.draw(renderer)
        renderer.push_clip((10, 230, 110, 20))
        renderer.text(self.caption, (12, 228), size=14)
        renderer.pop_clip()
        if self.blink:  # a mark over the middle of the clipped caption
            renderer.fill_rect((60, 232, 6, 12), (0.9, 0.3, 0.2, 0.8))


def _act(screen: Screen, action: int, value: int) -> None:
    """One change a player or a game makes."""
    if action == 0:
        screen.label.text = f"Score {value}"  # a text, often of another length
    elif action == 1:
        x, y = screen.buttons[value % 3].absolute_position
        screen.root.handle_event(MouseMoved(x + 20, y + 10))  # the hover moves
    elif action == 2:
        screen.slider.value = value % 11
    elif action == 3:
        screen.list.scroll_offset = (value % 12) * 7.0
    elif action == 4:
        screen.buttons[value % 3].visible = not screen.buttons[value % 3].visible
    elif action == 5:
        screen.scroll.scroll_offset = value % 40
    elif action == 6:
        screen.caption = f"frame {value}"
    elif action == 7:
        screen.root.handle_event(MouseMoved(330, 250))  # off every widget
    elif action == 8:
        x, y = screen.slider.absolute_position
        screen.root.handle_event(MouseButtonPressed(x + 5 + value % 100, y + 12, 1))
        screen.root.handle_event(MouseButtonReleased(x + 5 + value % 100, y + 12, 1))
    elif action == 9:
        screen.hint.visible = not screen.hint.visible  # the frame's list changes length
    elif action == 10:
        screen.blink = not screen.blink


def _fresh(screen: Screen) -> np.ndarray:
    renderer = SoftwareRenderer()
    renderer.begin_frame(W, H)
    screen.draw(renderer)
    renderer.end_frame()
    return renderer.read_pixels()


@pytest.mark.parametrize("order", ["RGBA", "BGRA"])
def test_a_retained_canvas_always_equals_one_drawn_from_scratch(order: str) -> None:
    # Two identical screens take the same changes: one is drawn by a renderer that keeps
    # its canvas across frames, the other from scratch every frame.
    kept, reference = Screen(), Screen()
    renderer = SoftwareRenderer(channel_order=order)
    rng = random.Random(2024)
    partial = 0
    for frame in range(45):
        action, value = rng.randrange(11), rng.randrange(1000)
        for screen in (kept, reference):
            _act(screen, action, value)
        renderer.begin_frame(W, H)
        kept.draw(renderer)
        renderer.end_frame()
        partial += renderer.stats.damage_rects > 0
        np.testing.assert_array_equal(renderer.read_pixels(), _fresh(reference),
                                      err_msg=f"frame {frame}, action {action}")
    assert partial > 20, "most frames were repainted in part, not whole"


def test_a_change_repaints_only_its_own_rectangles() -> None:
    screen = Screen()
    renderer = SoftwareRenderer()
    for _ in range(2):
        renderer.begin_frame(W, H)
        screen.draw(renderer)
        renderer.end_frame()
    assert renderer.stats.skipped == 1 and renderer.damage == []
    screen.label.text = "Score 12345"
    renderer.begin_frame(W, H)
    screen.draw(renderer)
    renderer.end_frame()
    (x, y, w, h), = renderer.damage
    lx, ly = screen.label.absolute_position
    assert x <= lx < x + w and y <= ly < y + h
    assert w * h < 3000 and renderer.stats.repainted_pixels == w * h
    assert renderer.stats.quads <= 3  # the backdrop under the label, the label (and a neighbour)


def test_the_cover_holds_every_pixel_drawn_and_little_else() -> None:
    screen = Screen()
    renderer = SoftwareRenderer()
    renderer.begin_frame(W, H)
    screen.root.draw(renderer)  # no backdrop: the widgets alone
    renderer.end_frame()
    drawn = renderer.read_pixels()[..., 3] > 0
    covered = np.zeros_like(drawn)
    for x, y, w, h in renderer.cover:
        assert not covered[y:y + h, x:x + w].any(), "cover rectangles do not overlap"
        covered[y:y + h, x:x + w] = True
    assert not (drawn & ~covered).any()
    assert covered.sum() < 0.6 * W * H


def test_a_canvas_in_bgra_order_holds_the_same_colours() -> None:
    screen = Screen()
    rgba, bgra = SoftwareRenderer(), SoftwareRenderer(channel_order="BGRA")
    for renderer in (rgba, bgra):
        renderer.begin_frame(W, H)
        screen.draw(renderer)
        renderer.end_frame()
    np.testing.assert_array_equal(rgba.read_pixels(), bgra.read_pixels())
    np.testing.assert_array_equal(bgra.canvas[..., [2, 1, 0, 3]], rgba.canvas)
    with pytest.raises(ValueError, match="ARGB"):
        SoftwareRenderer(channel_order="ARGB")
