"""Style transitions: a button eases between its skins over its style's `transition`."""

from __future__ import annotations

import numpy as np
import pytest

from guikit import Button, Root, VBox, anim
from guikit.render.software import SoftwareRenderer
from guikit.theme import ButtonStyle, Theme

W, H = 240, 120


def frame(root, renderer) -> np.ndarray:
    renderer.begin_frame(W, H)
    renderer.fill_rect((0, 0, W, H), (0, 0, 0, 1))
    root.draw(renderer)
    renderer.end_frame()
    return renderer.read_pixels()[..., :3].astype(float)


@pytest.fixture
def scene():
    anim.reduce_motion = False
    top = VBox(anchor="center", spacing=10)
    first = top.pack(Button("First", size=(160, 40)))
    second = top.pack(Button("Second", size=(160, 40)))
    root = Root(top, theme=Theme.builtin("default"), window_size=(W, H))
    root.update(1 / 60)  # the tree's time runs
    yield root, first, second
    anim.reduce_motion = False


def probe(button):
    x, y = button.absolute_position
    return int(y + 8), int(x + 12)  # on the fill, clear of the caption


def test_bundled_themes_fade_buttons_in_about_a_tenth_of_a_second():
    for name in ("default", "light"):
        seconds = Theme.builtin(name).style(ButtonStyle).transition
        assert 0.08 <= seconds <= 0.12, (name, seconds)


def test_a_focus_change_eases_and_is_sampled_mid_way(scene):
    root, first, second = scene
    renderer = SoftwareRenderer()
    normal = frame(root, renderer)[probe(second)]
    second.grab_focus()
    at_start = frame(root, renderer)[probe(second)]
    assert np.allclose(at_start, normal, atol=1), "the change starts from the old look"
    seconds = root.layout_theme.style(ButtonStyle).transition
    root.update(seconds / 2)
    midway = frame(root, renderer)[probe(second)]
    root.update(seconds / 2)
    selected = frame(root, renderer)[probe(second)]
    assert np.abs(selected - normal).max() > 40, "the two skins differ there"
    share = anim.EASINGS["out_quad"](0.5)
    expected = normal + (selected - normal) * share
    assert np.abs(midway - expected).max() <= 3, (midway, expected)
    # The button that lost the focus eased the other way at the same time.
    assert np.abs(frame(root, renderer)[probe(first)] - normal).max() <= 1


def test_reduce_motion_and_a_tree_without_time_snap(scene):
    root, _first, second = scene
    renderer = SoftwareRenderer()
    frame(root, renderer)
    anim.reduce_motion = True
    second.grab_focus()
    snapped = frame(root, renderer)[probe(second)]
    anim.reduce_motion = False
    still = VBox(anchor="center", spacing=10)
    still.pack(Button("First", size=(160, 40)))
    other = still.pack(Button("Second", size=(160, 40)))
    unticked = Root(still, theme=Theme.builtin("default"), window_size=(W, H))
    frame(unticked, renderer)
    other.grab_focus()
    assert np.abs(frame(unticked, renderer)[probe(other)] - snapped).max() <= 1


def test_only_the_fading_buttons_are_redrawn(scene):
    root, first, second = scene
    renderer = SoftwareRenderer()
    frame(root, renderer)
    third = root.content.pack(Button("Third", size=(160, 40)))
    frame(root, renderer)
    draws = []
    for button in (first, second, third):
        button.draw = (lambda b, original: lambda r: (draws.append(b.text), original(r)))(
            button, button.draw)
    second.grab_focus()
    for _ in range(8):
        root.update(1 / 60)
        frame(root, renderer)
    assert "Third" not in draws and draws.count("Second") >= 6
