"""Dropdown, Dialog and Tabs drawn with real GL and by the software renderer, both themes.

The open list is drawn above a sibling packed later and outside its container's
rectangle (read back from GL); unchanged frames with a popup open re-record nothing.
docs/images/widgets_{dropdown,dialog,tabs}_*.png come from tests/overlay_gallery.py.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from embedding_support import run_python
from overlay_gallery import SCENES, W, render_gl, render_software, scene

import guikit
from guikit.gui.dialog import DialogStyle
from guikit.gui.dropdown import DropdownStyle
from guikit.imageio import save_png
from guikit.theme import Theme


def rgb(color) -> np.ndarray:
    return np.round(np.array(color[:3]) * 255).astype(int)


def pixel(pixels: np.ndarray, x: float, y: float) -> np.ndarray:
    return pixels[int(y), int(x), :3].astype(int)


def crop(pixels: np.ndarray, rect) -> np.ndarray:
    x, y, w, h = (int(v) for v in rect)
    return pixels[max(0, y):y + h, max(0, x):x + w, :3].astype(int)


@pytest.mark.parametrize("theme_name", ["default", "light"])
@pytest.mark.parametrize("name", SCENES)
def test_gl_and_software_draw_within_two_levels(gl_context, tmp_path, name, theme_name):
    theme = Theme.builtin(theme_name)
    gl_pixels = render_gl(theme, scene(name))
    software = render_software(theme, scene(name))
    save_png(tmp_path / f"widgets_{name}_{theme_name}.png", gl_pixels)
    assert not ((gl_pixels[..., 0] == 255) & (gl_pixels[..., 1] == 0)
                & (gl_pixels[..., 2] == 255)).any(), "the GL frame covers the target"
    difference = np.abs(gl_pixels.astype(int) - software.astype(int))
    assert difference.max() <= 2, np.argwhere(difference.max(axis=2) > 2)[:10]
    background = rgb(theme.background)
    ink = np.abs(gl_pixels[..., :3].astype(int) - background).max(axis=2) > 40
    assert ink.sum() > 5000, "the scene draws something"


@pytest.mark.parametrize("theme_name", ["default", "light"])
def test_the_open_list_covers_a_later_sibling_outside_its_container(gl_context, theme_name):
    theme = Theme.builtin(theme_name)
    style = theme.style(DropdownStyle)
    drawn = scene("dropdown")
    opened, box, sibling = drawn["opened"], drawn["box"], drawn["sibling"]
    x, y, w, h = opened.list_rect
    _bx, by = box.absolute_position
    assert y + h > by + box.size[1], "the list reaches outside its container"
    rows = opened._popup.content.children[0]
    row_h = rows.row_height(style)
    # The highlighted row (the chosen option, index 1) lies over the Apply button.
    row_y = y + 1 + row_h * 1.5
    _sx, sy = sibling.absolute_position
    assert sy <= row_y < sy + sibling.size[1]
    probe = (x + w - 12, row_y)  # right of the text, inside the button too
    open_pixels = render_gl(theme, drawn)
    assert np.abs(pixel(open_pixels, *probe) - rgb(style.row_highlight)).max() <= 3
    # Below the container and past the sibling: the list's own fill (over the background).
    last_row = (x + w - 12, y + h - row_h / 2)
    assert not (sy <= last_row[1] < sy + sibling.size[1])
    list_fill = np.array(style.list_fill[:3]) * style.list_fill[3] + np.array(
        theme.background[:3]) * (1 - style.list_fill[3])
    assert np.abs(pixel(open_pixels, *last_row) - np.round(list_fill * 255)).max() <= 3
    opened.close()
    closed_pixels = render_gl(theme, drawn)
    assert np.abs(pixel(closed_pixels, *probe) - pixel(open_pixels, *probe)).max() > 60, \
        "closed, the button shows there again"


def test_focus_disabled_and_open_looks_differ(gl_context):
    theme = Theme.default()
    drawn = scene("dropdown")
    pixels = render_gl(theme, drawn)
    states = drawn.roots[1].children
    looks = [crop(pixels, (*d.absolute_position, *d.size)) for d in states]
    normal, focused, disabled = looks
    assert np.abs(normal - focused).max() > 60, "focus look"
    assert np.abs(normal - disabled).mean() > 3, "disabled look"
    assert disabled.max() < normal.max(), "disabled is dimmer"
    opened = drawn["opened"]
    open_look = crop(pixels, (*opened.absolute_position, *focused.shape[1::-1]))
    assert np.abs(open_look - focused).max() > 40, "an open dropdown looks pressed"


def test_tabs_show_the_focused_bar_in_the_selection_colour(gl_context):
    from guikit.accessibility.theme_contrast import load
    from guikit.theme import parse_color

    theme = Theme.default()
    colours = load(Path(guikit.__file__).parent / "data" / "themes" / "default.toml")
    drawn = scene("tabs")
    pixels = render_gl(theme, drawn)

    def shown_tab_fill(tabs) -> np.ndarray:
        bx, by = tabs.bar.absolute_position
        tx, ty, _tw, th = tabs.bar.tab_rects(theme)[tabs.selected_index]
        return pixel(pixels, bx + tx + 4, by + ty + th / 2)

    def fill(state: str) -> np.ndarray:
        return rgb(parse_color(colours[f"tabs.{state}.fill"]))

    # The shown tab in the [tabs.focused] skin while the bar has the focus, else
    # [tabs.active]; and each stands lit on the line.
    for tabs, state in ((drawn["bar_focused"], "focused"), (drawn["page_focused"], "active")):
        assert np.abs(shown_tab_fill(tabs) - fill(state)).max() <= 3
        bx, by = tabs.bar.absolute_position
        tx, _ty, tw, _th = tabs.bar.tab_rects(theme)[tabs.selected_index]
        line_y = by + tabs.bar.size[1] - 1
        assert np.abs(pixel(pixels, bx + tx + tw / 2, line_y) - fill(state)).max() <= 3
        other = tabs.bar.tab_rects(theme)[1 - tabs.selected_index]
        assert np.abs(pixel(pixels, bx + other[0] + other[2] / 2, line_y)
                      - rgb(parse_color(colours["tabs.line"]))).max() <= 3


def test_a_dialog_dims_the_menu_and_sits_in_the_middle(gl_context):
    theme = Theme.default()
    style = theme.style(DialogStyle)
    drawn = scene("dialog")
    dialog = drawn["dialog"]
    pixels = render_gl(theme, drawn)
    x, y = dialog.position
    w, h = dialog.size
    assert abs(x + w / 2 - W / 2) <= 1
    inside = pixel(pixels, x + 12, y + h - 12)
    assert np.abs(inside - rgb(style.fill)).max() <= 3
    veiled = pixel(pixels, 3, 3)
    assert veiled.sum() < rgb(theme.background).sum(), "the window is dimmed"
    dialog.choose("Stay")
    assert drawn["chosen"] == ["Stay"]
    after = render_gl(theme, drawn)
    assert np.abs(pixel(after, 3, 3) - rgb(theme.background)).max() <= 2


def test_unchanged_frames_with_popups_open_record_nothing(gl_context):
    from guikit.gl import Framebuffer, Texture2D
    from guikit.render.gl import GLRenderer

    for name in ("dropdown", "dialog"):
        drawn = scene(name)
        with Texture2D(W, 400, "rgba8") as texture, Framebuffer(texture) as target, \
                GLRenderer() as renderer:
            def frame(drawn=drawn, target=target, renderer=renderer) -> None:
                target.clear((0, 0, 0, 1))
                renderer.begin_frame(W, 400)
                drawn.draw(renderer)
                renderer.end_frame()

            frame()
            frame()
            assert renderer.stats.recorded == 0, name
            assert renderer.stats.vertex_rebuilds == 0, name


def test_the_widgets_work_with_no_gl_context_and_load_no_gl():
    result = run_python("""
        import sys
        from guikit import Dialog, Dropdown, Tabs, VBox, Button
        from guikit.events import Key, KeyPressed, KeyReleased, Resized

        def tap(root, key):
            root.handle_event(KeyPressed(key)); root.handle_event(KeyReleased(key))

        root = VBox(anchor="center")
        page = VBox()
        dropdown = page.pack(Dropdown(["Low", "High"]))
        tabs = root.pack(Tabs([("Video", page), ("Audio", VBox())]))
        root.handle_event(Resized(640, 480))
        tap(root, Key.DOWN)
        tap(root, Key.RETURN)
        opened = dropdown.is_open
        tap(root, Key.DOWN)
        tap(root, Key.RETURN)
        chosen = []
        Dialog("Sure?", "Really?", ("Yes", "No"), on_choice=chosen.append).open(over=root)
        tap(root, Key.ESCAPE)
        tap(root, Key.E)
        result = (opened, dropdown.value, chosen, tabs.selected_index,
                  [m for m in ("OpenGL", "sdl2", "pygame") if m in sys.modules])
    """)
    assert result == (True, "High", ["No"], 1, [])


def test_open_popups_follow_a_theme_switch(gl_context):
    from guikit.gl import Framebuffer, Texture2D
    from guikit.render.gl import GLRenderer

    drawn = scene("dialog")
    dialog = drawn["dialog"]
    with Texture2D(W, 400, "rgba8") as texture, Framebuffer(texture) as target, \
            GLRenderer(Theme.default()) as renderer:
        looks = {}
        for name in ("default", "light"):
            renderer.theme = Theme.builtin(name)
            target.clear((0, 0, 0, 1))
            renderer.begin_frame(W, 400)
            drawn.draw(renderer)
            renderer.end_frame()
            looks[name] = target.read()
        light = Theme.builtin("light").style(DialogStyle)
        x, y = dialog.position
        h = dialog.size[1]
        assert np.abs(pixel(looks["light"], x + 12, y + h - 12) - rgb(light.fill)).max() <= 3
        assert np.abs(pixel(looks["light"], 3, 3) - pixel(looks["default"], 3, 3)).max() > 60
