"""The rich text and text area gallery: both widgets in their states, for pictures and tests.

``PYTHONPATH=tests:. python tests/text_gallery.py docs/images`` saves the pictures
docs/text.md shows (GL renderer, both bundled themes, two window sizes).
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Any

import numpy as np

from guikit import Panel, RichText, TextArea, VBox
from guikit.input.events import Key, KeyMod, KeyPressed
from guikit.resources import Picture

SAMPLE = (
    "[size=24][b]The Orb Hunt[/b][/size]\n"
    "Collect the [color=#1596c8][b]cyan orbs[/b][/color] (100 points) and the rare "
    "[color=#d63aa8][b]magenta[/b][/color] ones [img=orb] (250). [i]Italics[/i], "
    "[b][i]bold italics[/i][/b], [u]underlined[/u] and [s]struck[/s] text come from "
    "real font files.\n"
    "[center][wave amp=30]Good luck![/wave][/center]"
    "See the [url=controls]controls[/url] or [url=scores]the high scores[/url]. "
    "Keys in the [color=accent]accent[/color] colour: press [color=accent][b]Space[/b][/color]."
)

NOTES = ("Best run so far: took the knot orb first,\nthen the two corner ones.\n"
         "Next time: try the pedestal route, which looks shorter on the map")


def orb_image() -> Picture:
    """A small round magenta orb (the picture [img=orb] shows)."""
    size = 32
    y, x = np.mgrid[0:size, 0:size]
    distance = np.hypot(x - size / 2 + 0.5, y - size / 2 + 0.5) / (size / 2)
    pixels = np.zeros((size, size, 4), np.uint8)
    pixels[..., 0], pixels[..., 1], pixels[..., 2] = 255, 91, 214
    pixels[..., 3] = np.clip((1.0 - distance) * 4.0, 0.0, 1.0) * 255
    return Picture(pixels, name="orb")


class Gallery:
    """A panel with a RichText (its first link focused) and a TextArea with a selection."""

    def __init__(self, width: int = 560) -> None:
        self.root = VBox(padding=16, spacing=12, align="stretch")
        self.panel = self.root.pack(Panel("Rich text", spacing=10))
        self.rich = self.panel.pack(RichText(SAMPLE, width=width - 80,
                                             images={"orb": orb_image()}))
        self.notes = self.root.pack(Panel("Text area", spacing=10))
        self.area = self.notes.pack(TextArea(NOTES, size=(width - 72, 110)))
        self.root.layout()
        self.area.grab_focus()
        self.area.handle_event(KeyPressed(Key.DOWN))
        self.area.handle_event(KeyPressed(Key.END))
        for _ in range(10):
            self.area.handle_event(KeyPressed(Key.LEFT, KeyMod.LSHIFT))

    def draw(self, renderer: Any) -> None:
        width, height = renderer.size
        renderer.fill_rect((0, 0, width, height), renderer.theme.background)
        self.root.draw(renderer)


def focus_first_link(gallery: Gallery) -> None:
    """Put the focus on the rich text's first link (the area loses it)."""
    gallery.rich.children[1].grab_focus()


def save_pictures(folder: Path) -> list[Path]:
    """The docs' pictures, GL renderer, both themes (a GL context must be current)."""
    from gallery_support import draw_with_gl

    from guikit.imageio import save_png
    from guikit.theme import Theme

    saved = []
    for name in ("default", "light"):
        theme = Theme.builtin(name)
        for width, height in ((600, 470), (420, 560)):
            gallery = Gallery(width)
            if width < 500:
                focus_first_link(gallery)
            path = folder / f"text-widgets-{name}-{width}x{height}.png"
            save_png(path, draw_with_gl(theme, gallery, (width, height)))
            saved.append(path)
    return saved


if __name__ == "__main__":
    from guikit.backends.sdl import SDLWindow

    window = SDLWindow("text gallery", (64, 64), headless=True, vsync=False)
    try:
        for saved_path in save_pictures(Path(sys.argv[1] if len(sys.argv) > 1 else ".")):
            print(saved_path)
    finally:
        window.close()
