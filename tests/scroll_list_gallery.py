"""ScrollView and ListView in their normal, focused and disabled looks, for screenshots
and the GL-against-software tests.

Run as a script to refresh docs/images/widgets_scroll_list_*.png (one per bundled theme):
    PYTHONPATH=. python tests/scroll_list_gallery.py docs/images
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
from gallery_support import draw_with_gl, draw_with_software

from guikit import Button, Container, Label, ListView, ScrollView, VBox
from guikit.render.base import Renderer
from guikit.theme import Theme

W, H = 900, 520
COLUMNS = ("normal", "focused", "disabled")
COLUMN_X = (30, 320, 610)
VIEW_SIZE = (260, 190)


def scroll_content(focusable: bool) -> VBox:
    """A column taller than the view: a heading, lines of text, buttons when asked."""
    box = VBox(spacing=6, padding=10, align="stretch")
    box.pack(Label("Credits", size=22))
    for index in range(12):
        if focusable and index % 3 == 0:
            box.pack(Button(f"Track {index // 3 + 1}", size=(200, 34)))
        else:
            box.pack(Label(f"Line {index + 1}: thanks for playing", size=15))
    return box


def high_scores(count: int = 100_000) -> list[str]:
    """Items for a long list."""
    return [f"{index + 1}. Player {index * 7919 % 9973:04d}  {99_999 - index}"
            for index in range(count)]


class Gallery:
    """The scene: a row of scroll views and a row of lists, one column per look."""

    def __init__(self) -> None:
        self.root = Container()
        self.cells: dict[tuple[str, str], object] = {}
        self.roots: list[Container] = []
        for column, x in zip(COLUMNS, COLUMN_X, strict=True):
            for name, y in (("ScrollView", 60), ("ListView", 300)):
                holder = Container(position=(x, y))
                holder.pack(Label(f"{name} ({column})", size=14, position=(0, -24)))
                widget = self._make(name, column)
                holder.pack(widget)
                if column == "focused":
                    self._focus(widget)
                else:
                    # A root focuses its first focusable widget: show this one unfocused.
                    holder.clear_focus()
                if column == "disabled":
                    widget.enabled = False
                self.cells[(name, column)] = widget
                self.roots.append(holder)

    @staticmethod
    def _make(name: str, column: str) -> ScrollView | ListView:
        if name == "ScrollView":
            view = ScrollView(scroll_content(focusable=column != "normal"), size=VIEW_SIZE)
            view.scroll_offset = 0 if column == "normal" else 60
            return view
        items = high_scores()
        listing = ListView(items, row_height=28, size=VIEW_SIZE)
        listing.scroll_offset = 28 * 41.5
        listing.selected_index = 43
        return listing

    @staticmethod
    def _focus(widget: ScrollView | ListView) -> None:
        if isinstance(widget, ListView):
            widget.grab_focus()
            return
        buttons = [w for w in widget.content.children if isinstance(w, Button)]
        buttons[1].grab_focus()

    def draw(self, renderer: Renderer) -> None:
        renderer.fill_rect((0, 0, W, H), renderer.theme.background)
        for root in self.roots:
            root.draw(renderer)


def render_gl(theme: Theme, gallery: Gallery | None = None) -> np.ndarray:
    """The gallery drawn by the GL renderer (a GL context must be current)."""
    return draw_with_gl(theme, gallery or Gallery(), (W, H))


def render_software(theme: Theme, gallery: Gallery | None = None) -> np.ndarray:
    """The gallery drawn by the software renderer."""
    return draw_with_software(theme, gallery or Gallery(), (W, H))


if __name__ == "__main__":
    import os

    os.environ.setdefault("SDL_VIDEODRIVER", "offscreen")
    os.environ.setdefault("PYOPENGL_PLATFORM", "egl")
    from guikit.backends.sdl import SDLWindow
    from guikit.imageio import save_png

    folder = Path(sys.argv[1] if len(sys.argv) > 1 else "docs/images")
    window = SDLWindow("gallery", (64, 64), headless=True, vsync=False)
    try:
        window.make_current()
        for name in Theme.builtin_names():
            save_png(folder / f"widgets_scroll_list_{name}.png", render_gl(Theme.builtin(name)))
    finally:
        window.close()
