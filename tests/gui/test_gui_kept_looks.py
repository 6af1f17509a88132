"""A button shown again in a look it had reuses its recording, and nothing stale shows."""

from __future__ import annotations

import numpy as np
import pytest

from guikit import Button, Root, VBox, anim
from guikit.events import MouseMoved
from guikit.render.software import SoftwareRenderer
from guikit.theme import Theme

W, H = 240, 160


def frame(root: Root, renderer) -> np.ndarray:
    renderer.begin_frame(W, H)
    renderer.fill_rect((0, 0, W, H), (0, 0, 0, 1))
    root.draw(renderer)
    renderer.end_frame()
    return renderer.read_pixels()[..., :3].astype(int)


def screen(theme: str = "default") -> tuple[Root, list[Button]]:
    top = VBox(anchor="center", spacing=8)
    buttons = [top.pack(Button(name, size=(160, 36))) for name in ("One", "Two", "Three")]
    return Root(top, theme=Theme.builtin(theme), window_size=(W, H)), buttons


def hover(root: Root, button: Button) -> None:
    x, y = button.absolute_position
    root.handle_event(MouseMoved(x + 20, y + 10))


def fresh(root: Root, theme: Theme | None = None) -> np.ndarray:
    """The same screen state drawn by a renderer that has kept nothing."""
    return frame(root, SoftwareRenderer(theme=theme))


@pytest.fixture(autouse=True)
def motion():
    anim.reduce_motion = False
    yield
    anim.reduce_motion = False


def test_a_hover_going_back_and_forth_shows_what_a_fresh_draw_shows() -> None:
    root, buttons = screen()  # its time never runs: style fades snap
    renderer = SoftwareRenderer()
    for target in (buttons[1], buttons[2], buttons[1], buttons[0], buttons[2], buttons[1]):
        hover(root, target)
        assert np.array_equal(frame(root, renderer), fresh(root)), target.text
    assert buttons[1]._looks, "the looks seen were kept"


def test_a_kept_look_is_dropped_when_anything_else_changes() -> None:
    root, buttons = screen()
    renderer = SoftwareRenderer()
    hover(root, buttons[1])
    frame(root, renderer)
    hover(root, buttons[2])
    frame(root, renderer)
    buttons[1].text = "Renamed"  # not part of the look: the kept drawings go
    assert buttons[1]._looks is None
    hover(root, buttons[1])
    assert np.array_equal(frame(root, renderer), fresh(root))
    light = Theme.builtin("light")
    renderer.theme = light  # another theme: another cache key, nothing kept is shown
    hover(root, buttons[2])
    assert np.array_equal(frame(root, renderer), fresh(root, light))


def test_a_kept_look_never_skips_a_fade_once_the_trees_time_runs() -> None:
    root, buttons = screen()
    renderer = SoftwareRenderer()
    second = buttons[1]
    frame(root, renderer)
    x, y = second.absolute_position
    spot = (int(y + 8), int(x + 12))  # on the fill, clear of the caption
    normal = frame(root, renderer)[spot]
    second.grab_focus()
    selected = frame(root, renderer)[spot]
    buttons[0].grab_focus()
    frame(root, renderer)
    assert np.abs(selected - normal).max() > 40 and len(second._looks) == 2
    root.update(1 / 60)  # now the tree's time runs: a focus change fades
    second.grab_focus()
    assert np.abs(frame(root, renderer)[spot] - normal).max() <= 1, "starts from the old look"
    root.update(0.05)
    midway = frame(root, renderer)[spot]
    assert np.abs(midway - normal).max() > 5 and np.abs(midway - selected).max() > 5


def test_a_hover_back_to_a_kept_look_records_nothing(gl_context) -> None:
    from guikit.gl import Framebuffer, Texture2D
    from guikit.render.gl import GLRenderer

    root, buttons = screen()
    with Texture2D(W, H, "rgba8") as texture, Framebuffer(texture) as target, \
            GLRenderer() as renderer:
        def draw() -> np.ndarray:
            target.clear((0, 0, 0, 1))
            renderer.begin_frame(W, H)
            root.draw(renderer)
            renderer.end_frame()
            return target.read()

        hover(root, buttons[1])
        draw()
        hover(root, buttons[2])
        first_time = draw()
        assert renderer.stats.recorded == 2  # Three hovered for the first time, Two left
        hover(root, buttons[1])
        draw()
        hover(root, buttons[2])
        again = draw()
        assert renderer.stats.recorded == 0, "both looks were kept"
        assert np.array_equal(again, first_time)


def test_a_button_subclass_that_draws_more_is_recorded_afresh() -> None:
    class Counter(Button):
        frames = 0

        def draw(self, renderer) -> None:
            super().draw(renderer)
            Counter.frames += 1  # stands for anything drawn that no setter invalidates

    top = VBox(anchor="center", spacing=8)
    counters = [top.pack(Counter(name, size=(160, 36))) for name in ("A", "B")]
    root = Root(top, theme=Theme.builtin("default"), window_size=(W, H))
    renderer = SoftwareRenderer()
    for target in (*counters, *counters):
        hover(root, target)
        frame(root, renderer)
    assert counters[0]._looks is None and Counter.frames >= 6
