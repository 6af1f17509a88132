"""The value widgets drawn with real GL and by the software renderer, in both bundled themes.

docs/images/widgets_*.png come from tests/widget_gallery.py (run it as a script).
"""

from __future__ import annotations

import numpy as np
import pytest
from embedding_support import run_python
from widget_gallery import COLUMNS, ROWS, Gallery, cell_rect, render_gl, render_software

from guikit import Checkbox, Container, Slider
from guikit.events import Key, KeyPressed
from guikit.imageio import save_png
from guikit.theme import Theme

WIDGETS = ROWS
"""The catalog's value widgets (guikit.gui.CATALOG): a new one is drawn and checked here."""


def crop(pixels: np.ndarray, rect: tuple[int, int, int, int]) -> np.ndarray:
    x, y, w, h = rect
    return pixels[max(0, y):y + h, max(0, x):x + w, :3].astype(int)


@pytest.mark.parametrize("name", ["default", "light"])
def test_gl_and_software_draw_every_widget_within_two_levels(gl_context, tmp_path,
                                                             name: str) -> None:
    theme = Theme.builtin(name)
    gl_pixels = render_gl(theme)
    software = render_software(theme)
    save_png(tmp_path / f"widgets_{name}.png", gl_pixels)
    assert not ((gl_pixels[..., 0] == 255) & (gl_pixels[..., 1] == 0)
                & (gl_pixels[..., 2] == 255)).any(), "the GL frame covers the target"
    difference = np.abs(gl_pixels.astype(int) - software.astype(int))
    assert difference.max() <= 2, np.argwhere(difference.max(axis=2) > 2)[:10]
    gallery = Gallery()
    background = np.round(np.array(theme.background[:3]) * 255).astype(int)
    for widget in WIDGETS:
        looks = {}
        for column in COLUMNS:
            cell = crop(gl_pixels, cell_rect(gallery, widget, column))
            # Disabled looks are dim on purpose: they only need to be there.
            ink = np.abs(cell - background).max(axis=2) > (20 if column == "disabled" else 40)
            assert ink.sum() > 150, f"{widget} {column} draws something"
            looks[column] = cell
        assert not np.array_equal(looks["normal"], looks["disabled"]), f"{widget} disabled look"
        if gallery.cells[(widget, "normal")].is_selectable:
            assert np.abs(looks["normal"] - looks["focused"]).max() > 60, f"{widget} focus look"


def test_the_focused_slider_thumb_and_checkbox_show_the_selection_colour(gl_context) -> None:
    pixels = render_gl(Theme.default())
    gallery = Gallery()

    def amber(rect) -> int:
        cell = crop(pixels, rect)
        return int(((cell[..., 0] > 220) & (cell[..., 1] > 150) & (cell[..., 2] < 110)).sum())

    slider = gallery.cells[("Slider", "focused")]
    thumb_x = slider.absolute_position[0] + 11 + (slider.size[0] - 22) * 0.65
    thumb = (int(thumb_x) - 8, int(slider.absolute_position[1]) + 6, 16, 16)
    assert amber(thumb) > 150
    normal = gallery.cells[("Slider", "normal")]
    normal_thumb = (int(thumb_x - slider.absolute_position[0] + normal.absolute_position[0]) - 8,
                    thumb[1], 16, 16)
    assert amber(normal_thumb) == 0, "an unfocused thumb is not amber"
    box = gallery.cells[("Checkbox", "focused")]
    x, y = box_corner(box)
    assert amber((x + 2, y + 2, 20, 20)) > 100


def box_corner(box: Checkbox) -> tuple[int, int]:
    """Top-left corner of a check box's box (padding [2, 6], a 24 px box, both themes)."""
    x, y = box.absolute_position
    return int(x) + 2, round(y + (box.size[1] - 24) / 2)


def test_a_tick_is_drawn_only_when_checked_and_changes_redraw_one_widget(gl_context) -> None:
    from guikit.gl import Framebuffer, Texture2D
    from guikit.render.gl import GLRenderer

    root = Container()
    box = root.pack(Checkbox("Sound"))
    slider = root.pack(Slider(0, 10, 5, step=1))
    box.position, box.size = (10, 10), box.preferred_size
    slider.position, slider.size = (10, 60), slider.preferred_size
    slider.grab_focus()
    with Texture2D(200, 100, "rgba8") as texture, Framebuffer(texture) as target, \
            GLRenderer() as renderer:
        def frame() -> np.ndarray:
            target.clear((0, 0, 0, 1))
            renderer.begin_frame(200, 100)
            root.draw(renderer)
            renderer.end_frame()
            return target.read()

        unchecked = frame()
        box.checked = True
        checked = frame()
        assert renderer.stats.recorded == 1
        bx, by = box_corner(box)
        inner = (bx + 3, by + 3, 18, 18)
        tick = crop(checked, inner) - crop(unchecked, inner)
        assert (np.abs(tick).max(axis=2) > 80).sum() > 20, "the tick appears"
        frame()
        assert renderer.stats.recorded == 0 and renderer.stats.vertex_rebuilds == 0
        root.handle_event(KeyPressed(Key.RIGHT))
        assert slider.value == 6
        frame()
        assert renderer.stats.recorded == 1


def text_columns(pixels: np.ndarray, colour, rect) -> np.ndarray:
    """The x of every column of `rect` holding a pixel within 40 levels of `colour`."""
    x, y, w, h = rect
    band = pixels[y:y + h, x:x + w, :3].astype(int)
    near = np.abs(band - np.round(np.asarray(colour[:3]) * 255)).max(axis=2) <= 40
    return x + np.flatnonzero(near.any(axis=0))


def test_a_selector_too_narrow_for_its_option_draws_it_smaller_between_its_arrows(
        gl_context) -> None:
    from gallery_support import draw_with_gl, draw_with_software

    from guikit import Selector, VBox
    from guikit.gui.selector import SelectorStyle

    theme = Theme.default()
    style = theme.style(SelectorStyle)
    root = VBox(position=(10, 10))
    selector = root.pack(Selector(["SSAO", "Baked (texture)"], 1))
    root.layout()
    selector.max_size = (selector.size[0] - 40, 10_000)  # a page narrower than it needs
    root.layout()
    x, y = (round(v) for v in selector.absolute_position)
    width, height = (round(v) for v in selector.size)
    side = 2 * style.padding[0] + style.arrow_size
    room = (x + side, y + 4, width - 2 * side, height - 8)  # between the arrows
    from guikit.gui.kit import skin_state

    colour = style.skins.for_state(skin_state(selector)).text_color  # focused: selected
    for pixels in (draw_with_gl(theme, root, (400, 80)),
                   draw_with_software(theme, root, (400, 80))):
        ink = text_columns(pixels, colour, room)
        assert len(ink) > 60, "the option is drawn"
        # Whole and centred between the arrows: not run up to the right one and cut there.
        before, after = ink.min() - room[0], room[0] + room[2] - 1 - ink.max()
        assert before >= 2 and after >= 2 and abs(before - after) <= 2, (before, after)


def test_widgets_work_with_no_gl_context_and_load_no_gl() -> None:
    result = run_python("""
        import sys
        import numpy as np
        from guikit import (Checkbox, Image, ProgressBar, Selector, Slider, TooltipLayer,
                            VBox)
        from guikit.events import Key, KeyPressed
        from guikit.resources import Picture
        root = VBox()
        slider = root.pack(Slider(0, 10, 5, step=1))
        root.pack(Checkbox("Vsync"))
        root.pack(Selector(["Low", "High"]))
        root.pack(ProgressBar(0.5))
        root.pack(Image(Picture(np.zeros((4, 4, 4), np.uint8))))
        tips = TooltipLayer(root)
        root.layout()
        slider.grab_focus()
        tips.handle_event(KeyPressed(Key.RIGHT))
        tips.update(1.0)
        result = (slider.value, [w.size for w in root.children],
                  [m for m in ("OpenGL", "sdl2", "pygame") if m in sys.modules])
    """)
    value, sizes, loaded = result
    assert value == 6 and all(w > 0 and h > 0 for w, h in sizes) and loaded == []


_PYGAME_CHILD = r"""
import sys
sys.path.insert(0, "tests")
import numpy as np
import pygame
from widget_gallery import H, W, Gallery
from guikit import Checkbox, Slider, VBox
from guikit.backends.pygame import SurfaceOverlay

pygame.display.init()
pygame.display.set_mode((W, H))
pygame.event.get()
surface = pygame.Surface((W, H))
SurfaceOverlay(Gallery()).draw(surface)
pixels = np.frombuffer(pygame.image.tobytes(surface, "RGBA"), np.uint8).reshape(H, W, 4)

root = VBox(spacing=8, position=(10, 10))
slider = root.pack(Slider(0, 10, 5, step=1))
box = root.pack(Checkbox("Vsync"))
root.layout()
overlay = SurfaceOverlay(root)
E = pygame.event.Event
for key in (pygame.K_RIGHT, pygame.K_RIGHT, pygame.K_DOWN, pygame.K_SPACE):
    pygame.event.post(E(pygame.KEYDOWN, key=key, mod=0))
    pygame.event.post(E(pygame.KEYUP, key=key, mod=0))
for event in pygame.event.get():
    overlay.handle_event(event)
result = {"pixels": pixels.copy(), "value": slider.value, "checked": box.checked,
          "sdl2": "sdl2" in sys.modules}
"""


def test_pygame_surfaces_show_the_widgets_as_gl_does_and_pygame_keys_drive_them(
        gl_context) -> None:
    child = run_python(_PYGAME_CHILD, video_driver="dummy")
    assert (child["value"], child["checked"], child["sdl2"]) == (7, True, False)
    gl_pixels = render_gl(Theme.default())
    difference = np.abs(gl_pixels[..., :3].astype(int) - child["pixels"][..., :3].astype(int))
    assert difference.max() <= 2, np.argwhere(difference.max(axis=2) > 2)[:10]
