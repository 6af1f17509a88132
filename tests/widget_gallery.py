"""Every value widget of the catalog in its normal, focused and disabled look, for screenshots
and tests.

Run as a script to refresh docs/images/widgets_*.png (one per bundled theme):
    PYTHONPATH=. python tests/widget_gallery.py docs/images
"""

from __future__ import annotations

import re
import sys
from pathlib import Path

import numpy as np
from gallery_support import draw_with_gl, draw_with_software

from guikit import Container, Label, TooltipLayer
from guikit.gui import CATALOG
from guikit.gui.component import Component
from guikit.render.base import Renderer
from guikit.theme import Theme

FAMILY = "value"
"""The catalog's family drawn here: every widget in it gets a row, with no list to keep."""
COLUMNS = ("normal", "focused", "disabled")
COLUMN_X = (170, 440, 710)
CELL_W = 230
ROW_H = 66
TOP = 64
W = 960
ROWS = tuple(entry.name for entry in CATALOG.family(FAMILY))
H = TOP + ROW_H * len(ROWS) + 8
STRETCH = {"Button": 46, "Slider": 28, "Selector": 44, "ProgressBar": 18}
"""Rows whose widget takes the cell's width: name -> its height (the rest keep their own)."""


def row_title(name: str) -> str:
    """A row's label: the class name in lowercase words ("ToggleSwitch" -> "toggle switch",
    as the column headers are written)."""
    return re.sub(r"(?<=[a-z])(?=[A-Z])", " ", name).lower()


def _make(name: str) -> Component:
    widget = CATALOG[name].make()
    if name in STRETCH:
        widget.size = (CELL_W, STRETCH[name])
    return widget


class Gallery:
    """One root per cell (each focuses its own widget), plus row and column labels."""

    def __init__(self) -> None:
        self.labels = Container()
        self.cells: dict[tuple[str, str], Component] = {}
        self.roots: list[Container] = []
        for column, x in zip(COLUMNS, COLUMN_X, strict=True):
            header = self.labels.pack(Label(column, size=15))
            header.position = (x, TOP - 36)
        for row, name in enumerate(ROWS):
            label = self.labels.pack(Label(row_title(name), size=17))
            y = TOP + row * ROW_H
            label.position = (30, y + 10)
            for column, x in zip(COLUMNS, COLUMN_X, strict=True):
                root = Container()
                widget = _make(name)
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
        slider_root = self.cells[("Slider", "focused")].parent
        self.tips = TooltipLayer(slider_root, delay=0.5)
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
