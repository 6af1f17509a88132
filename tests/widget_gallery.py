"""Every value widget in its normal, focused and disabled look, for screenshots and tests.

Run as a script to refresh docs/images/widgets_*.png (one per bundled theme):
    PYTHONPATH=. python tests/widget_gallery.py docs/images
"""

from __future__ import annotations

import sys
from collections.abc import Callable
from pathlib import Path

import numpy as np
from gallery_support import draw_with_gl, draw_with_software

from guikit import (
    Button,
    Checkbox,
    Container,
    Image,
    Label,
    ProgressBar,
    Selector,
    Slider,
    TooltipLayer,
)
from guikit.gui.component import Component
from guikit.render.base import Renderer
from guikit.resources import Image as Picture
from guikit.theme import Theme

W, H = 960, 460
COLUMNS = ("normal", "focused", "disabled")
COLUMN_X = (170, 440, 710)
CELL_W = 230
ROW_H = 66
TOP = 64


def picture() -> Picture:
    """A small landscape: sky gradient, sun, hills (no file needed)."""
    h, w = 90, 160
    ys, xs = np.mgrid[0:h, 0:w].astype(np.float32)
    sky = np.stack([70 + ys, 120 + ys, 220 - ys * 0.3], axis=2)
    sun = np.hypot(xs - 118, ys - 28) < 14
    sky[sun] = (255, 214, 120)
    hill = ys > 62 + 10 * np.sin(xs / 17.0)
    sky[hill] = np.stack([40 + 0 * xs, 130 - ys * 0.5, 70 + 0 * xs], axis=2)[hill]
    return Picture(np.clip(sky, 0, 255).astype(np.uint8), name="landscape")


def _makers() -> list[tuple[str, Callable[[], Component]]]:
    image = picture()
    return [
        ("Button", lambda: Button("Apply", size=(CELL_W, 46))),
        ("Slider", lambda: Slider(0, 100, 65, step=5, size=(CELL_W, 28))),
        ("Checkbox", lambda: Checkbox("Vertical sync", True)),
        ("Selector", lambda: Selector(["Low", "Medium", "High", "Ultra"], 2,
                                      size=(CELL_W, 44))),
        ("ProgressBar", lambda: ProgressBar(0.42, show_text=True, size=(CELL_W, 18))),
        ("Image", lambda: Image(image, size=(96, 54), scale_mode="fill")),
    ]


class Gallery:
    """One root per cell (each focuses its own widget), plus row and column labels."""

    def __init__(self) -> None:
        self.labels = Container()
        self.cells: dict[tuple[str, str], Component] = {}
        self.roots: list[Container] = []
        for column, x in zip(COLUMNS, COLUMN_X, strict=True):
            header = self.labels.pack(Label(column, size=15))
            header.position = (x, TOP - 36)
        for row, (name, make) in enumerate(_makers()):
            label = self.labels.pack(Label(name, size=17))
            y = TOP + row * ROW_H
            label.position = (30, y + 10)
            for column, x in zip(COLUMNS, COLUMN_X, strict=True):
                root = Container()
                widget = make()
                widget.tooltip = f"{name}: {column}"
                root.pack(widget)
                width, height = widget.preferred_size
                widget.position = (x, y + round((40 - height) / 2))
                widget.size = (width, height)
                if column == "focused":
                    widget.grab_focus()
                else:
                    widget.deselect()
                if column == "disabled":
                    widget.enabled = False
                self.cells[(name, column)] = widget
                self.roots.append(root)
        # A tooltip shown over the focused slider, as a TooltipLayer draws it.
        self.tips = TooltipLayer(self.roots[4], delay=0.5)
        self.tips.show(self.cells[("Slider", "focused")])

    def handle_event(self, event: object) -> bool:
        """Takes nothing (a still picture; here so the pygame overlays accept it)."""
        return False

    def draw(self, renderer: Renderer) -> None:
        renderer.fill_rect((0, 0, W, H), renderer.theme.background)
        self.labels.draw(renderer)
        for root in self.roots:
            if root is not self.tips.root:
                root.draw(renderer)
        self.tips.draw(renderer)


def render_gl(theme: Theme, gallery: Gallery | None = None) -> np.ndarray:
    """The gallery drawn by the GL renderer (a GL context must be current)."""
    return draw_with_gl(theme, gallery or Gallery(), (W, H))


def render_software(theme: Theme, gallery: Gallery | None = None) -> np.ndarray:
    """The gallery drawn by the software renderer."""
    return draw_with_software(theme, gallery or Gallery(), (W, H))


def cell_rect(gallery: Gallery, name: str, column: str, grow: int = 10
              ) -> tuple[int, int, int, int]:
    """The pixels of one cell's widget (a little more, for its glow)."""
    widget = gallery.cells[(name, column)]
    x, y = widget.absolute_position
    w, h = widget.size
    return (int(x) - grow, int(y) - grow, int(w) + 2 * grow, int(h) + 2 * grow)


if __name__ == "__main__":
    import os

    os.environ.setdefault("SDL_VIDEODRIVER", "offscreen")
    os.environ.setdefault("PYOPENGL_PLATFORM", "egl")
    from guikit.backends.sdl import SDLWindow
    from guikit.imageio import save_png

    window = SDLWindow("screenshot", (64, 64), headless=True, vsync=False)
    window.make_current()
    folder = Path(sys.argv[1] if len(sys.argv) > 1 else ".")
    for theme_name in Theme.builtin_names():
        out = folder / f"widgets_{theme_name}.png"
        save_png(out, render_gl(Theme.builtin(theme_name)))
        print(out)
    window.close()
