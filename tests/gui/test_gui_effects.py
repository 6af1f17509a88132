"""Component.opacity and Component.offset: drawn by both renderers, layout untouched, and
only the moved widget re-recorded."""

from __future__ import annotations

import numpy as np
import pytest
from gallery_support import draw_with_gl, draw_with_software

from guikit import Container, Root, VBox, anim
from guikit.gui.component import Component
from guikit.render.software import SoftwareRenderer

W, H = 120, 80
RED = (1.0, 0.0, 0.0, 1.0)


class Block(Component):
    """A red rectangle that counts its draws."""

    def __init__(self, **options) -> None:
        super().__init__(size=(20, 20), **options)
        self.draws = 0

    @property
    def is_selectable(self) -> bool:
        return False

    def draw(self, renderer) -> None:
        self.draws += 1
        renderer.fill_rect((*self.position, *self.size), RED)


def scene():
    top = Container()
    moved = top.pack(Block(position=(10, 10)))
    still = top.pack(Block(position=(60, 10)))
    return Root(top, window_size=(W, H)), moved, still


class OnBlack:
    """Draws a tree over a black window (what the probes compare against)."""

    def __init__(self, root) -> None:
        self.root = root

    def draw(self, renderer) -> None:
        renderer.fill_rect((0, 0, W, H), (0, 0, 0, 1))
        self.root.draw(renderer)


def frame_gl(root) -> np.ndarray:
    return draw_with_gl(None, OnBlack(root), (W, H))


def frame_software(root, renderer=None) -> np.ndarray:
    if renderer is None:
        return draw_with_software(None, OnBlack(root), (W, H))
    renderer.begin_frame(W, H)
    OnBlack(root).draw(renderer)
    renderer.end_frame()
    return renderer.read_pixels()


@pytest.fixture(params=["gl", "software"])
def frame(request):
    if request.param == "gl":
        request.getfixturevalue("gl_context")
        return frame_gl
    return frame_software


def test_offset_moves_the_drawing_not_the_layout(frame):
    root, moved, _still = scene()
    moved.offset = (15, 30)
    pixels = frame(root)
    assert pixels[45, 30, 0] > 200 and pixels[15, 15, 0] < 30
    assert moved.position == (10, 10)
    assert root.content.hit(15, 15) is moved  # hit tests keep the laid-out place


def test_opacity_fades_a_subtree(frame):
    top = VBox(position=(0, 0))
    inner = top.pack(VBox())
    inner.pack(Block())
    root = Root(top, window_size=(W, H))
    inner.opacity = 0.5
    pixels = frame(root)
    assert abs(int(pixels[10, 10, 0]) - 128) <= 3
    top.opacity = 0.5  # the top's own effect multiplies with its child's
    assert abs(int(frame(root)[10, 10, 0]) - 64) <= 3


def test_an_offset_tween_redraws_only_the_moved_widget():
    root, moved, still = scene()
    renderer = SoftwareRenderer()
    frame_software(root, renderer)
    moved_before, still_before = moved.draws, still.draws
    anim.reduce_motion = False
    anim.tween(moved, "offset", (0.0, 40.0), 0.5, ease="linear")
    for _ in range(5):
        root.update(0.1)
        frame_software(root, renderer)
    assert moved.offset == (0.0, 40.0)
    assert moved.draws - moved_before == 5 and still.draws == still_before


def test_bad_effect_values():
    block = Block()
    with pytest.raises(ValueError, match="opacity"):
        block.opacity = 1.5
    with pytest.raises(ValueError, match="opacity"):
        block.opacity = float("nan")
    with pytest.raises(ValueError, match="offset"):
        block.offset = (1.0, float("inf"))
    with pytest.raises(ValueError, match="offset"):
        block.offset = "ab"
