"""TextInput drawn by the GL renderer and the software renderer, in both bundled themes.

The same rows of fields (placeholder, focused, selection, IME composition,
scrolled, disabled) are drawn by both renderers and compared pixel by pixel;
the GL side draws into a framebuffer of a real offscreen context. Run as a
script to refresh the screenshots in docs/images:
``PYTHONPATH=. python tests/gui/test_text_input_render.py docs/images``.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

from guikit import Button, Container, TextInput
from guikit import events as ev
from guikit.backends.text_service import MemoryTextService
from guikit.gui.text_input import TextInputStyle
from guikit.render.base import Renderer
from guikit.render.software import SoftwareRenderer
from guikit.theme import Theme

W, H = 600, 392
FIELD_X, FIELD_W, ROW_H, TOP = 200, 370, 60, 24
CAPTIONS = ("Placeholder", "Focused, empty", "Selection", "IME composition", "Scrolled",
            "Disabled")


class Rows:
    """One field per row; each row that shows focus is a root of its own."""

    def __init__(self) -> None:
        self.service = MemoryTextService()
        self.roots: list[Container] = []
        self.fields = [self._row(index) for index in range(len(CAPTIONS))]
        placeholder, focused, selection, composing, scrolled, disabled = self.fields
        placeholder.placeholder = focused.placeholder = "Player name"
        selection.text = "Ada Lovelace"
        selection.set_selection(4, 12)
        composing.text = "Xin ch\u00e0o "
        composing.handle_event(ev.TextEditing("Vi\u1ec7t", 4, 0))
        composing.handle_event(ev.TextEditing("Vi\u1ec7t", 2, 2))  # the IME marks "ệt"
        scrolled.text = "a name far too long for the field, scrolled to its end"
        disabled.text = "Can't touch this"
        disabled.enabled = False

    def _row(self, index: int) -> TextInput:
        root = Container(position=(FIELD_X, TOP + index * ROW_H))
        root.text_service = self.service
        if index in (0, 5):
            # Something else has this root's focus, so its field is drawn unfocused.
            root.pack(Button("elsewhere", position=(-2000, 0)))
        field = root.pack(TextInput(size=(FIELD_W, 40)))
        root.layout()
        self.roots.append(root)
        return field

    def draw(self, renderer: Renderer) -> None:
        theme = renderer.theme
        renderer.fill_rect((0, 0, W, H), theme.background)
        for index, caption in enumerate(CAPTIONS):
            renderer.text(caption, (20, TOP + index * ROW_H + 10), color=theme.label.color)
        for root in self.roots:
            root.draw(renderer)


def draw_software(theme: Theme) -> np.ndarray:
    renderer = SoftwareRenderer(theme)
    renderer.begin_frame(W, H)
    Rows().draw(renderer)
    renderer.end_frame()
    return renderer.read_pixels()


def draw_gl(theme: Theme) -> np.ndarray:
    from guikit.gl import Framebuffer, Texture2D
    from guikit.render.gl import GLRenderer

    with Texture2D(W, H, "rgba8") as target, Framebuffer(target) as framebuffer, \
            GLRenderer(theme) as renderer:
        framebuffer.clear((0.0, 0.0, 0.0, 0.0))
        renderer.begin_frame(W, H)
        Rows().draw(renderer)
        renderer.end_frame()
        return framebuffer.read()


def _row(pixels: np.ndarray, index: int) -> np.ndarray:
    top = TOP + index * ROW_H
    return pixels[top:top + 40, FIELD_X:FIELD_X + FIELD_W, :3].astype(int)


def _colour(name: str) -> np.ndarray:
    return (np.array(name, float)[:3] * 255).round().astype(int)


@pytest.mark.parametrize("theme_name", ["default", "light"])
def test_gl_and_software_draw_the_same_fields(gl_context, theme_name) -> None:
    theme = Theme.builtin(theme_name)
    gl_pixels = draw_gl(theme)
    software = draw_software(theme)
    difference = np.abs(gl_pixels.astype(int) - software.astype(int))
    assert difference.max() <= 2, np.argwhere(difference.max(axis=2) > 2)[:10]
    assert difference.mean() < 0.05


@pytest.mark.parametrize("theme_name", ["default", "light"])
def test_each_row_shows_what_it_should(theme_name) -> None:
    theme = Theme.builtin(theme_name)
    style = theme.style(TextInputStyle)
    pixels = draw_software(theme)
    caret = _colour(style.caret)
    rows = [_row(pixels, index) for index in range(len(CAPTIONS))]

    def has(row: np.ndarray, colour: np.ndarray, tolerance: int = 12) -> int:
        return int((np.abs(row - colour).max(axis=2) <= tolerance).sum())

    # The caret is drawn only in focused fields: a solid caret-coloured bar.
    assert has(rows[0], caret) == 0 and has(rows[5], caret) == 0
    for index in (1, 2, 3, 4):
        assert has(rows[index], caret) >= 2 * 18, CAPTIONS[index]
    # The focused box (its border) differs from the normal one.
    assert not np.array_equal(rows[0][20, 1], rows[1][20, 1])
    # The selection's colour blended over the field lies under "Lovelace", not "Ada".
    selection_width = _coloured_columns(rows[2], style.selection)
    assert 70 < selection_width < 110
    # Disabled text is dimmer than enabled text (less contrast with its box).
    assert _contrast(rows[5]) < _contrast(rows[2])


def _coloured_columns(row: np.ndarray, selection: tuple) -> int:
    """How many columns of the row's middle line carry the selection's tint.

    The selection pulls pixels towards its hue: blue in the light theme, amber in
    the default one (whose text and box are greys).
    """
    middle = row[8:32]
    r, g, b = (middle[..., i] for i in range(3))
    bluish = selection[2] > selection[0]
    mask = (b - r > 40) if bluish else (r - b > 60) & (g > 60)
    return int(mask.any(axis=0).sum())


def _contrast(row: np.ndarray) -> int:
    grey = row.max(axis=2)[6:34, 12:-12]
    return int(grey.max()) - int(grey.min())


def test_a_composition_is_underlined_and_its_marked_part_thicker() -> None:
    theme = Theme.default()
    row = _row(draw_software(theme), 3)
    text = _colour(theme.style(TextInputStyle).skins.for_state("focused").text_color)
    ink = np.abs(row - text).max(axis=2) <= 30
    runs = [int(ink[y].sum()) for y in range(ink.shape[0])]
    # The underline: the one line below the text with a long run of text colour,
    # as wide as "Việt"; the IME's marked clause ("ệt") doubles it, over a shorter run.
    line = max(range(len(runs)), key=runs.__getitem__)
    word = theme.style(TextInputStyle).font.measure("Vi\u1ec7t", 18)[0]
    assert abs(runs[line] - word) <= 3, runs
    assert 8 <= runs[line + 1] <= runs[line] * 0.7, runs
    assert runs[line + 2] < 4 and runs[line - 1] < runs[line] / 2, runs


def save_screenshots(folder: Path) -> list[Path]:
    """Draw the rows with GL in both themes (a GL context current) and save PNGs in `folder`."""
    from guikit.imageio import save_png

    paths = []
    for name in ("default", "light"):
        frame = draw_gl(Theme.builtin(name))
        frame[..., 3] = 255
        paths.append(save_png(folder / f"text_input_{name}.png", frame))
    return paths


def test_screenshots_of_both_themes(gl_context, tmp_path) -> None:
    from guikit.imageio import load_image

    default, light = (load_image(path) for path in save_screenshots(tmp_path))
    assert default.shape == light.shape == (H, W, 4)
    # Each theme's own page colour shows around the fields.
    for image, name in ((default, "default"), (light, "light")):
        corner = image[2, 2, :3].astype(int)
        assert np.abs(corner - _colour(Theme.builtin(name).background)).max() <= 1


if __name__ == "__main__":
    from guikit.backends.sdl import SDLWindow

    shots_window = SDLWindow("shots", (64, 64), headless=True, vsync=False)
    try:
        for saved in save_screenshots(Path(sys.argv[1] if len(sys.argv) > 1 else "docs/images")):
            print(saved)
    finally:
        shots_window.close()
