"""A themed main menu drawn with real GL and saved as PNG (docs/images/menu.png comes from here).

Run this file as a script to refresh the README image:
    python tests/render/test_render_screenshot.py docs/images/menu.png
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

from guikit import Button, Container, Label
from guikit.events import Key, KeyPressed
from guikit.imageio import load_image, save_png
from guikit.resources import Picture
from guikit.theme import Theme, rounded_box

W, H = 960, 600


def backdrop() -> Picture:
    """A dark blue radial vignette, drawn in numpy."""
    ys, xs = np.mgrid[0:H, 0:W].astype(np.float32)
    d = np.hypot((xs - W * 0.5) / W, (ys - H * 0.42) / H)
    glow = np.clip(1.0 - d * 1.6, 0.0, 1.0) ** 1.5
    base = np.array([13, 16, 23], np.float32)
    lit = np.array([40, 52, 82], np.float32)
    rgb = base + (lit - base) * glow[..., None]
    return Picture(np.dstack([rgb, np.full((H, W), 255.0)]).astype(np.uint8), name="backdrop")


def centred(label: Label, width: float, y: float) -> Label:
    label.position = (round((width - label.size[0]) / 2), y)
    return label


def build_menu(theme: Theme) -> Container:
    width = 260
    menu = Container(position=(W // 2 - width // 2, 180))
    menu.pack(centred(Label("GUIKIT", font=theme.title.font, size=60, color=theme.title.color),
                      width, -134))
    menu.pack(centred(Label("A retained-mode game GUI", size=17,
                            color=(0.62, 0.67, 0.78, 1.0)), width, -56))
    for row, name in enumerate(("Play", "Settings", "Credits", "Exit")):
        menu.pack(Button(name, position=(0, 16 + 60 * row), size=(width, 46)))
    menu.children[4].enabled = False  # Credits: shown dimmed
    menu.pack(centred(Label("↑ ↓  choose     Enter  confirm     Esc  back", size=14,
                            color=(0.55, 0.6, 0.7, 1.0)), width, 284))
    return menu


def render_menu(path: Path) -> np.ndarray:
    """Draw the menu offscreen (a GL context must be current) and save it as PNG."""
    from guikit.gl import Framebuffer, Texture2D
    from guikit.render.gl import GLRenderer

    theme = Theme.default()
    menu = build_menu(theme)
    menu.handle_event(KeyPressed(Key.DOWN))  # Settings selected: show a moved selection
    panel, margins = rounded_box(fill=(0.07, 0.085, 0.12, 0.82), border=(1, 1, 1, 0.09),
                                 border_width=1, radius=16)
    texture = Texture2D(W, H, "rgba8")
    target = Framebuffer(texture)
    with GLRenderer(theme) as renderer:
        target.clear((0, 0, 0, 1))
        renderer.begin_frame(W, H)
        renderer.image(backdrop(), (0, 0, W, H))
        renderer.nine_slice(panel, (W // 2 - 170, 160, 340, 290), margins)
        menu.draw(renderer)
        renderer.end_frame()
        pixels = target.read()
    target.release()
    texture.release()
    save_png(path, pixels)
    return pixels


def test_menu_screenshot(gl_context, tmp_path: Path) -> None:
    path = tmp_path / "menu.png"
    pixels = render_menu(path)
    saved = load_image(path)
    assert saved.shape == (H, W, 4) and np.array_equal(saved, pixels)
    amber = (pixels[..., 0] > 200) & (pixels[..., 1] > 120) & (pixels[..., 2] < 90)
    rows = np.flatnonzero(amber.any(axis=1))
    assert rows.min() >= 250 and rows.max() <= 310, "exactly one button, Settings, is amber"
    title = pixels[60:110, W // 2 - 120:W // 2 + 120, :3].min(axis=2) > 230
    assert title.sum() > 800, "the white title is drawn"


if __name__ == "__main__":
    import os

    os.environ.setdefault("SDL_VIDEODRIVER", "offscreen")
    from guikit.backends.sdl import SDLWindow

    window = SDLWindow("screenshot", (64, 64), headless=True, vsync=False)
    window.make_current()
    out = Path(sys.argv[1] if len(sys.argv) > 1 else "menu.png")
    render_menu(out)
    window.close()
    print(out)
