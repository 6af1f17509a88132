"""Tabs ease between their state skins (guikit.gui.kit.state_look, one fade per tab) over
the style's `transition`, sampled mid-way in both renderers; the retained GL renderer
repaints only the tab that changes."""

from __future__ import annotations

import numpy as np
import pytest

from guikit import Label, Root, Tabs, anim
from guikit.events import (
    Key,
    KeyPressed,
    KeyReleased,
    MouseButtonPressed,
    MouseButtonReleased,
    MouseMoved,
)
from guikit.gui.tabs import TabsStyle
from guikit.render.damage import changed_boxes
from guikit.render.software import SoftwareRenderer
from guikit.theme import Theme

W, H = 420, 160
SHARE = anim.EASINGS["out_quad"](0.5)  # how far a style transition is half-way through


@pytest.fixture
def tabs():
    anim.reduce_motion = False
    widget = Tabs([("Video", Label("Resolution")), ("Audio", Label("Volume")),
                   ("Controls", Label("Keys"))], anchor="center")
    root = Root(widget, theme=Theme.builtin("default"), window_size=(W, H))
    root.update(1 / 60)  # the tree's time runs
    root.layout()
    assert root.focused is widget.bar, "the bar takes the first focus"
    yield widget
    anim.reduce_motion = False


def seconds(tabs: Tabs) -> float:
    return tabs.layout_theme.style(TabsStyle).transition


def tab_box(tabs: Tabs, index: int) -> tuple[float, float, float, float]:
    """Tab `index`'s rectangle in window pixels, down to the bar's bottom."""
    bx, by = tabs.bar.absolute_position
    tx, ty, tw, _th = tabs.bar.tab_rects(tabs.layout_theme)[index]
    return bx + tx, by + ty, tw, tabs.bar.size[1] - ty


def face_box(tabs: Tabs, index: int) -> tuple[float, float, float, float]:
    """What tab `index` draws, in window pixels: its face reaches the corner radius past
    its rectangle (the line hides the lower corners)."""
    bx, by = tabs.bar.absolute_position
    tx, ty, tw, th = tabs.bar.tab_rects(tabs.layout_theme)[index]
    return bx + tx, by + ty, tw, th + tabs.layout_theme.style(TabsStyle).corner_radius


def probe(tabs: Tabs, index: int) -> tuple[int, int]:
    """(row, column) of a pixel on tab `index`'s face, clear of its title."""
    x, y, _w, _h = tab_box(tabs, index)
    return int(y + 5), int(x + 5)


def hover(tabs: Tabs, index: int) -> None:
    x, y, w, h = tab_box(tabs, index)
    tabs.root.handle_event(MouseMoved(x + w / 2, y + h / 2))


class Software:
    def __init__(self) -> None:
        self.renderer = SoftwareRenderer()

    def __call__(self, tabs: Tabs) -> np.ndarray:
        self.renderer.begin_frame(W, H)
        self.renderer.fill_rect((0, 0, W, H), (0, 0, 0, 1))
        tabs.root.draw(self.renderer)
        self.renderer.end_frame()
        return self.renderer.read_pixels()[..., :3].astype(float)

    def close(self) -> None:
        self.renderer.release()


class GL:
    def __init__(self) -> None:
        from guikit.gl import Framebuffer, Texture2D
        from guikit.render.gl import GLRenderer

        self.texture = Texture2D(W, H, "rgba8")
        self.target = Framebuffer(self.texture)
        self.renderer = GLRenderer(layer_cache=True)  # the damage-repaint path

    def __call__(self, tabs: Tabs) -> np.ndarray:
        self.target.use()
        self.target.clear((0, 0, 0, 1))
        self.renderer.begin_frame(W, H)
        tabs.root.draw(self.renderer)
        self.renderer.end_frame()
        return self.target.read()[..., :3].astype(float)

    def quads(self) -> np.ndarray:
        """The last frame's quads (the renderer keeps them per flush)."""
        return np.array(self.renderer._slots[0].quads, copy=True)

    def close(self) -> None:
        self.renderer.release()
        self.target.release()
        self.texture.release()


@pytest.fixture(params=["software", "gl"])
def draw(request):
    if request.param == "gl":
        request.getfixturevalue("gl_context")
        drawer = GL()
    else:
        drawer = Software()
    yield drawer
    drawer.close()


def test_bundled_themes_ease_tabs_in_a_tenth_of_a_second_and_high_contrast_snaps():
    for name in ("default", "light"):
        assert 0.08 <= Theme.builtin(name).style(TabsStyle).transition <= 0.12, name
    assert Theme.builtin("high_contrast").style(TabsStyle).transition == 0.0


def test_a_hovered_tab_eases_into_its_skin_and_is_sampled_mid_way(tabs, draw):
    at = probe(tabs, 1)
    normal = draw(tabs)[at]
    hover(tabs, 1)
    assert np.abs(draw(tabs)[at] - normal).max() <= 1, "the change starts from the old look"
    tabs.root.update(seconds(tabs) / 2)
    midway = draw(tabs)[at]
    tabs.root.update(seconds(tabs) / 2)
    hovered = draw(tabs)[at]
    assert np.abs(hovered - normal).max() >= 10, "the two skins differ there"
    expected = normal + (hovered - normal) * SHARE
    assert np.abs(midway - expected).max() <= 2, (midway, expected)


def test_switching_tabs_fades_one_out_and_the_next_in_with_its_place_on_the_line(tabs,
                                                                                 draw):
    old, new = probe(tabs, 0), probe(tabs, 1)
    x, y, w, h = tab_box(tabs, 0)
    on_line = int(y + h - 1), int(x + w / 2)  # the lit segment under the tab shown
    before = draw(tabs)
    tabs.bar.handle_event(KeyPressed(Key.RIGHT))
    tabs.bar.handle_event(KeyReleased(Key.RIGHT))
    assert tabs.selected_index == 1
    draw(tabs)
    tabs.root.update(seconds(tabs) / 2)
    midway = draw(tabs)
    tabs.root.update(seconds(tabs) / 2)
    after = draw(tabs)
    for point in (old, new, on_line):
        assert np.abs(after[point] - before[point]).max() > 40, point
        expected = before[point] + (after[point] - before[point]) * SHARE
        assert np.abs(midway[point] - expected).max() <= 2, (point, midway[point], expected)


def test_a_pressed_tab_shows_its_pressed_skin_and_eases_to_focused_on_release(tabs):
    draw = Software()
    at = probe(tabs, 2)
    x, y, w, h = tab_box(tabs, 2)
    centre = (x + w / 2, y + h / 2)
    normal = draw(tabs)[at]
    tabs.root.handle_event(MouseMoved(*centre))
    tabs.root.handle_event(MouseButtonPressed(*centre))
    assert tabs.selected_index == 2, "a press switches at once"
    draw(tabs)
    tabs.root.update(1.0)
    pressed = draw(tabs)[at]
    tabs.root.handle_event(MouseButtonReleased(*centre))
    draw(tabs)
    tabs.root.update(seconds(tabs) / 2)
    midway = draw(tabs)[at]
    tabs.root.update(1.0)
    focused = draw(tabs)[at]
    # Three looks: normal, the dark amber while held, the amber of the focused bar's tab.
    assert min(np.abs(pressed - normal).max(), np.abs(focused - pressed).max()) > 40
    expected = pressed + (focused - pressed) * SHARE
    assert np.abs(midway - expected).max() <= 2, (midway, expected)


def test_reduce_motion_snaps_a_tab(tabs):
    draw = Software()
    draw(tabs)
    anim.reduce_motion = True
    hover(tabs, 2)
    snapped = draw(tabs)[probe(tabs, 2)]
    tabs.root.update(1.0)
    assert np.abs(draw(tabs)[probe(tabs, 2)] - snapped).max() <= 1


def test_a_hover_transition_repaints_only_that_tab(gl_context, tabs):
    draw = GL()
    try:
        for _ in range(2):
            draw(tabs)
        previous = draw.quads()
        hover(tabs, 2)
        x, y, w, h = face_box(tabs, 2)
        changed_frames = 0
        for _ in range(round(seconds(tabs) * 60) + 1):
            tabs.root.update(1 / 60)
            draw(tabs)
            quads = draw.quads()
            stats = draw.renderer.stats
            # Mid-fade the tab draws two faces (the old skin under the new one), so the
            # frame may hold a quad more: the quads before and after it are the same.
            boxes = changed_boxes(previous, quads)
            assert boxes is not None
            if len(boxes):
                changed_frames += 1
                assert boxes[:, 0].min() >= x - 1 and boxes[:, 1].min() >= y - 1
                assert boxes[:, 2].max() <= x + w + 1 and boxes[:, 3].max() <= y + h + 1
                # The tab's faces and its title's glyphs (a hovered title brightens: 5.7:1
                # on its face), then and now.
                assert len(boxes) <= 2 * (2 + len(tabs.titles[2])), len(boxes)
                assert 0 < stats.repainted_quads < len(quads) / 3, stats.repainted_quads
            previous = quads
        assert changed_frames >= 4, "it eased over several frames"
    finally:
        draw.close()
