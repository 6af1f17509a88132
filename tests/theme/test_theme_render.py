"""Both bundled themes draw a small screen with real GL (docs/images/theme_*.png come from here).

Run this file as a script to refresh the docs images:
    python tests/theme/test_theme_render.py docs/images
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

from guikit import Button, Container, Label
from guikit.events import Key, KeyPressed, KeyReleased
from guikit.imageio import save_png
from guikit.theme import Theme

W, H = 480, 420
DOCS_THEMES = ("default", "light")
"""The themes docs/themes.md shows (docs/images/theme_<name>.png)."""
BUTTON_W, BUTTON_H = 240, 46


def build_screen() -> Container:
    """A title, a line of text and four buttons (the second selected, the third disabled)."""
    screen = Container()
    title = Label("GUIKIT", size=52)
    title.style_section = "title"
    subtitle = Label("Pick a theme, any theme", size=17)
    y = 36.0
    for label in (title, subtitle):
        label.position = (round((W - label.size[0]) / 2), y)
        screen.pack(label)
        y += label.size[1] + 10
    y += 18
    for row, name in enumerate(("Play", "Settings", "Credits", "Quit")):
        screen.pack(Button(name, position=((W - BUTTON_W) / 2, y + row * (BUTTON_H + 14)),
                           size=(BUTTON_W, BUTTON_H)))
    screen.children[4].enabled = False
    # Settings selected: focus moves on the press (a release alone, as this once sent,
    # left Play selected, and the docs images then showed the first button lit).
    screen.handle_event(KeyPressed(Key.DOWN))
    screen.handle_event(KeyReleased(Key.DOWN))
    return screen


def button_rect(screen: Container, index: int) -> tuple[int, int, int, int]:
    button = screen.children[index]
    x, y = button.position
    return (round(x), round(y), round(button.size[0]), round(button.size[1]))


def render_screen(theme: Theme, path: Path | None = None) -> np.ndarray:
    """Draw the screen in `theme` offscreen (a GL context must be current); RGBA, row 0 top."""
    from guikit.gl import Framebuffer, Texture2D
    from guikit.render.gl import GLRenderer

    screen = build_screen()
    with Texture2D(W, H, "rgba8") as texture, Framebuffer(texture) as target, \
            GLRenderer(theme) as renderer:
        target.clear((1, 0, 1, 1))
        renderer.begin_frame(W, H)
        renderer.fill_rect((0, 0, W, H), theme.background)
        screen.draw(renderer)
        renderer.end_frame()
        pixels = target.read()
    if path is not None:
        save_png(path, pixels)
    return pixels


def region(pixels: np.ndarray, rect: tuple[int, int, int, int], inset: int = 4) -> np.ndarray:
    x, y, w, h = rect
    return pixels[y + inset:y + h - inset, x + inset:x + w - inset, :3].reshape(-1, 3) / 255.0


def luminance(rgb: np.ndarray) -> np.ndarray:
    linear = np.where(rgb <= 0.04045, rgb / 12.92, ((rgb + 0.055) / 1.055) ** 2.4)
    return linear @ np.array([0.2126, 0.7152, 0.0722])


def contrast(a: float, b: float) -> float:
    high, low = max(a, b), min(a, b)
    return (high + 0.05) / (low + 0.05)


@pytest.mark.parametrize("name", ["default", "light"])
def test_each_bundled_theme_draws_a_readable_screen(gl_context, name: str) -> None:
    theme = Theme.builtin(name)
    pixels = render_screen(theme)
    assert not ((pixels[..., 0] == 255) & (pixels[..., 1] == 0) & (pixels[..., 2] == 255)).any()
    screen = build_screen()
    assert [button.is_selected for button in screen.children[2:]] == [False, True, False, False]
    captions = {}
    for index in (2, 3, 4, 5):  # normal, selected, disabled, normal buttons
        lum = luminance(region(pixels, button_rect(screen, index)))
        fill = float(np.median(lum))
        # The caption is the ink farthest from the fill, dark or light.
        text = max(float(lum.min()), float(lum.max()), key=lambda ink: abs(ink - fill))
        captions[index] = (fill, contrast(fill, text))
    assert min(captions[i][1] for i in (2, 3, 5)) >= 4.5, captions
    assert 1.5 <= captions[4][1] < captions[2][1], "the disabled caption is dimmer, still there"
    assert contrast(captions[3][0], captions[2][0]) >= 2.5, "the selection stands out"
    title = screen.children[0]
    x, y = (round(v) for v in title.position)
    ink = luminance(pixels[y:y + round(title.size[1]), x:x + round(title.size[0]), :3] / 255.0)
    darkest, lightest = float(ink.min()), float(ink.max())
    assert contrast(darkest, lightest) >= 7.0, "the title reads against the background"


def test_the_light_theme_is_light_and_the_default_dark(gl_context) -> None:
    light = render_screen(Theme.builtin("light"))
    dark = render_screen(Theme.default())
    assert luminance(light[5, 5, :3] / 255.0) > 0.7
    assert luminance(dark[5, 5, :3] / 255.0) < 0.05


def test_bundled_theme_names() -> None:
    assert Theme.builtin_names()[0] == "default" and "light" in Theme.builtin_names()
    assert Theme.builtin("default") is Theme.default()
    with pytest.raises(ValueError,
                       match=r"no bundled theme 'neon' \(bundled: default, high_contrast, light"):
        Theme.builtin("neon")


if __name__ == "__main__":
    import os

    os.environ.setdefault("SDL_VIDEODRIVER", "offscreen")
    os.environ.setdefault("PYOPENGL_PLATFORM", "egl")
    from guikit.backends.sdl import SDLWindow

    window = SDLWindow("screenshot", (64, 64), headless=True, vsync=False)
    window.make_current()
    folder = Path(sys.argv[1] if len(sys.argv) > 1 else ".")
    for theme_name in DOCS_THEMES:
        out = folder / f"theme_{theme_name}.png"
        render_screen(Theme.builtin(theme_name), out)
        print(out)
    window.close()
