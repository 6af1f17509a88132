"""ScrollView: wheel, thumb, keyboard, the focused widget kept in view, hit testing and
clipping (real GL pixels), retained drawing, and GL against the software renderer."""

from __future__ import annotations

import numpy as np
import pytest
from scroll_list_gallery import Gallery, render_gl, render_software

from guikit import Button, Container, Label, ScrollView, VBox
from guikit.events import (
    ControllerButton,
    ControllerButtonPressed,
    ControllerButtonReleased,
    Key,
    KeyPressed,
    KeyReleased,
    MouseButtonPressed,
    MouseButtonReleased,
    MouseMoved,
    MouseWheel,
)
from guikit.theme import Theme

VIEW = (200, 150)


def tap(root: Container, key: Key, *, repeat: bool = False) -> bool:
    consumed = root.handle_event(KeyPressed(key, repeat=repeat))
    root.handle_event(KeyReleased(key))
    return consumed


def buttons_view(count: int = 10) -> tuple[VBox, ScrollView, list[Button]]:
    """A column: a button above, a view of `count` 40-px buttons, a button below."""
    content = VBox(spacing=10, align="stretch")
    buttons = [content.pack(Button(f"B{i}", size=(150, 40))) for i in range(count)]
    root = VBox(spacing=4)
    root.pack(Button("Above", size=(150, 30)))
    view = root.pack(ScrollView(content, size=VIEW))
    root.pack(Button("Below", size=(150, 30)))
    root.layout()
    return root, view, buttons


def text_view() -> tuple[Container, ScrollView]:
    content = VBox(spacing=4)
    for i in range(20):
        content.pack(Label(f"line {i}", size=16))
    root = Container()
    view = root.pack(ScrollView(content, size=VIEW, position=(10, 10)))
    root.layout()
    return root, view


def test_moving_the_focus_down_scrolls_it_into_view_and_on_out() -> None:
    root, view, buttons = buttons_view()
    buttons[0].grab_focus()
    assert view.scroll_offset == 0
    for index in range(1, 10):
        tap(root, Key.DOWN)
        assert root.focused is buttons[index]
        top = buttons[index].absolute_position[1] - view.absolute_position[1]
        assert top >= 0 and top + 40 <= VIEW[1], f"B{index} fully visible"
    assert view.scroll_offset == view.max_scroll == 10 * 40 + 9 * 10 - VIEW[1]
    tap(root, Key.DOWN)
    assert root.focused.text == "Below"
    tap(root, Key.UP)
    assert root.focused is buttons[9]
    buttons[0].grab_focus()
    assert view.scroll_offset == 0


def test_tab_and_a_click_reveal_the_focused_widget() -> None:
    root, view, buttons = buttons_view()
    buttons[8].grab_focus()
    assert view.scroll_offset > 0
    buttons[2].grab_focus()
    top = buttons[2].absolute_position[1] - view.absolute_position[1]
    assert top == 0
    tap(root, Key.TAB)
    assert root.focused is buttons[3]


def test_the_wheel_scrolls_and_stops_at_the_ends() -> None:
    root, view = text_view()
    offsets = []
    view.on_scroll = offsets.append
    root.handle_event(MouseMoved(50, 50))
    assert root.handle_event(MouseWheel(0, -1))
    assert view.scroll_offset == 48 and offsets == [48]
    for _ in range(100):
        root.handle_event(MouseWheel(0, -1))
    assert view.scroll_offset == view.max_scroll > 0
    root.handle_event(MouseWheel(0, 100))
    assert view.scroll_offset == 0


def test_dragging_the_thumb_and_clicking_the_track() -> None:
    root, view = text_view()
    x = 10 + VIEW[0] - 6
    root.handle_event(MouseButtonPressed(x, 10 + 5))
    assert root.pointer_capture is view
    root.handle_event(MouseMoved(x, 10 + 5 + 30))
    dragged = view.scroll_offset
    assert dragged > 0
    root.handle_event(MouseMoved(x + 300, 1000))  # anywhere: the captured drag goes on
    assert view.scroll_offset == view.max_scroll
    root.handle_event(MouseButtonReleased(x + 300, 1000))
    assert root.pointer_capture is None
    root.handle_event(MouseMoved(x, 12))
    assert view.scroll_offset == view.max_scroll
    root.handle_event(MouseButtonPressed(x, 12))  # the track above the thumb: a page up
    root.handle_event(MouseButtonReleased(x, 12))
    assert view.scroll_offset < view.max_scroll


def test_keys_scroll_content_with_nothing_focusable() -> None:
    root, view = text_view()
    assert root.focused is not None  # the view itself takes the focus
    assert tap(root, Key.DOWN)
    assert view.scroll_offset == 40
    tap(root, Key.PAGEDOWN)
    assert view.scroll_offset == 40 + VIEW[1] - 40
    tap(root, Key.END)
    assert view.scroll_offset == view.max_scroll
    assert tap(root, Key.DOWN, repeat=True)  # a held key stops at the end
    tap(root, Key.HOME)
    assert view.scroll_offset == 0
    tap(root, Key.PAGEUP)
    assert view.scroll_offset == 0
    root.handle_event(ControllerButtonPressed(ControllerButton.DPAD_DOWN))
    root.handle_event(ControllerButtonReleased(ControllerButton.DPAD_DOWN))
    assert view.scroll_offset == 40


def test_page_and_end_keys_move_the_focus_with_the_view() -> None:
    root, view, buttons = buttons_view(20)
    buttons[0].grab_focus()
    tap(root, Key.PAGEDOWN)
    moved = root.focused
    assert moved in buttons[2:5]
    assert view.scroll_offset > 0
    tap(root, Key.END)
    assert root.focused is buttons[-1] and view.scroll_offset == view.max_scroll
    tap(root, Key.HOME)
    assert root.focused is buttons[0] and view.scroll_offset == 0


def test_hit_testing_ignores_content_outside_the_view() -> None:
    root, view, buttons = buttons_view()
    buttons[0].grab_focus()
    hidden = buttons[5]  # below the view, but inside the content's rectangle
    x, y = hidden.absolute_position
    assert y > view.absolute_position[1] + VIEW[1]
    root.handle_event(MouseButtonPressed(x + 5, y + 5))
    root.handle_event(MouseButtonReleased(x + 5, y + 5))
    assert root.focused is not hidden


def test_a_disabled_view_takes_no_wheel() -> None:
    root, view = text_view()
    view.enabled = False
    root.handle_event(MouseMoved(50, 50))
    root.handle_event(MouseWheel(0, -1))
    assert view.scroll_offset == 0


def test_bad_input() -> None:
    with pytest.raises(TypeError, match="Component"):
        ScrollView("text", size=VIEW)
    with pytest.raises(ValueError, match="negative"):
        ScrollView(Label("x"), size=(-1, 10))
    view = ScrollView(Label("x"), size=VIEW)
    with pytest.raises(TypeError, match="content"):
        view.pack(Label("y"))
    with pytest.raises(ValueError, match="nan"):
        view.scroll_offset = float("nan")


def draw_gl(root, size, renderer, target) -> np.ndarray:
    target.clear((0, 0, 0, 1))
    renderer.begin_frame(*size)
    root.draw(renderer)
    renderer.end_frame()
    return target.read().astype(int)


def test_clipping_and_scrolling_by_offset_with_gl(gl_context) -> None:
    from guikit.gl import Framebuffer, Texture2D
    from guikit.render.gl import GLRenderer

    content = VBox(spacing=10, align="stretch")
    for i in range(12):
        content.pack(Button(f"Button {i}", size=(150, 40)))
    root = Container()
    view = root.pack(ScrollView(content, size=VIEW, position=(20, 30)))
    size = (260, 260)
    with Texture2D(*size, "rgba8") as texture, Framebuffer(texture) as target, \
            GLRenderer() as renderer:
        pixels = draw_gl(root, size, renderer, target)
        # Content runs far below the view, but nothing is drawn outside it.
        outside = np.ones(pixels.shape[:2], bool)
        outside[30:30 + VIEW[1], 20:20 + VIEW[0]] = False
        assert pixels[outside][:, :3].max() == 0
        inside = pixels[31:30 + VIEW[1] - 1, 21:20 + VIEW[0] - 1, :3]
        assert (inside.max(axis=2) > 60).sum() > 3000
        # Scrolling re-records no button: the content is replayed at the new offset.
        view.scroll_by(25)
        pixels = draw_gl(root, size, renderer, target)
        assert renderer.stats.recorded <= 2
        assert pixels[outside][:, :3].max() == 0
        # The first button moved up by 25 pixels: its top edge is gone from view.
        first = content.children[0]
        assert first.absolute_position[1] == 30 - 25
        draw_gl(root, size, renderer, target)
        assert renderer.stats.recorded == 0


@pytest.mark.parametrize("name", ["default", "light"])
def test_gl_and_software_draw_both_widgets_within_two_levels(gl_context, tmp_path,
                                                             name: str) -> None:
    from guikit.imageio import save_png

    theme = Theme.builtin(name)
    gl_pixels = render_gl(theme)
    software = render_software(theme)
    save_png(tmp_path / f"widgets_scroll_list_{name}.png", gl_pixels)
    assert not ((gl_pixels[..., 0] == 255) & (gl_pixels[..., 1] == 0)
                & (gl_pixels[..., 2] == 255)).any(), "the GL frame covers the target"
    difference = np.abs(gl_pixels.astype(int) - software.astype(int))
    assert difference.max() <= 2, np.argwhere(difference.max(axis=2) > 2)[:10]
    gallery = Gallery()
    looks = {}
    for key, widget in gallery.cells.items():
        x, y = (int(v) for v in widget.absolute_position)
        w, h = (int(v) for v in widget.size)
        looks[key] = gl_pixels[y:y + h, x:x + w, :3].astype(int)
    for widget in ("ScrollView", "ListView"):
        normal, focused, disabled = (looks[(widget, c)] for c in ("normal", "focused",
                                                                   "disabled"))
        assert np.abs(normal - disabled).max() > 40, f"{widget} disabled look"
        assert np.abs(normal - focused).max() > 60, f"{widget} focus look"


def test_clipping_a_nine_slice_keeps_painters_order() -> None:
    from guikit.render.quads import QUAD_FLOATS, R, X, clip_quads

    skin = np.zeros((1, QUAD_FLOATS), np.float32)
    skin[0, :8] = (0, 0, 40, 40, 0, 0, 12, 12)
    skin[0, 8:12] = 4  # 9-slice margins
    caption = np.zeros((1, QUAD_FLOATS), np.float32)
    caption[0, :4] = (10, 10, 10, 10)
    caption[0, R] = 1.0
    clipped = clip_quads(np.concatenate([skin, caption]), (0, 5, 100, 100))
    assert len(clipped) > 2
    assert clipped[-1, R] == 1.0 and clipped[-1, X] == 10  # the caption is still on top


def test_driven_through_real_sdl_events() -> None:
    from guikit.testing import Driver

    root, view, buttons = buttons_view()
    buttons[0].grab_focus()
    with Driver(root, through_sdl=True) as drive:
        for _ in range(6):
            drive.tap("Down")
        assert root.focused is buttons[6] and view.scroll_offset > 0
        drive.tap("Home")
        assert root.focused is buttons[0] and view.scroll_offset == 0
        x, y = view.absolute_position
        drive.move_mouse(x + 20, y + 20)
        drive.scroll(0, -1)
        assert view.scroll_offset == 48
