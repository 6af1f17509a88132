"""Draw docs/images/i18n-*.png: one settings panel built from Msgs, in four languages and pseudo.

The panel uses the demo's own catalogs (demo/data/locale): the same widgets, switched
with `set_language`, no screen rebuilt. Arabic mirrors the layout (the names on the
right, the sliders filling from the right).

Run:  python assets/i18n_screenshots.py   (software renderer; no window needed)
"""

from __future__ import annotations

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from guikit import (  # noqa: E402
    Button,
    Checkbox,
    Grid,
    HBox,
    Label,
    ProgressBar,
    Selector,
    Slider,
    VBox,
    i18n,
)
from guikit.i18n import Msg, PluralMsg  # noqa: E402
from guikit.imageio import save_png  # noqa: E402
from guikit.render.software import SoftwareRenderer  # noqa: E402

LANGUAGES = ("en", "de", "ar", "ja", "pseudo")
SIZES = ((640, 360),)


def panel() -> VBox:
    """A Settings page as a game would build it: every text a Msg."""
    screen = VBox(anchor="center", align="center", spacing=10, padding=12)
    screen.pack(Label(Msg("Settings"), size=28))
    rows = screen.pack(Grid(2, spacing=(16, 8), align="start"))
    rows.pack(Label(Msg("Language")))
    rows.pack(Selector([i18n.language_name(code) for code in ("en", "de", "ar", "ja")]))
    rows.pack(Label(Msg("AO quality")))
    rows.pack(Selector([Msg("Low"), Msg("Medium"), Msg("High")], 1))
    rows.pack(Label(Msg("Master volume")))
    rows.pack(Slider(0, 1, 0.7))
    rows.pack(Label(Msg("Fullscreen")))
    rows.pack(Checkbox(Msg("On"), True))
    rows.pack(Label(PluralMsg("{n} orb  {time}", "{n} orbs  {time}", 2, time="1:05")))
    rows.pack(ProgressBar(0.35))
    buttons = screen.pack(HBox(spacing=10))
    buttons.pack(Button(Msg("Reset to defaults")))
    buttons.pack(Button(Msg("Back")))
    return screen


def draw(screen: VBox, size: tuple[int, int], path: Path) -> None:
    width, height = size
    screen.window_size = size
    renderer = SoftwareRenderer()
    renderer.begin_frame(width, height)
    renderer.fill_rect((0, 0, width, height), renderer.theme.background)
    screen.draw(renderer)
    renderer.end_frame()
    save_png(path, renderer.read_pixels())
    print(path)


def main() -> None:
    i18n.load_catalogs(ROOT / "demo" / "data" / "locale", "demo")
    screen = panel()  # one screen for every language: set_language switches it live
    for language in LANGUAGES:
        i18n.set_language(language)
        for size in SIZES:
            draw(screen, size, ROOT / "docs" / "images" /
                 f"i18n-panel-{language}-{size[0]}x{size[1]}.png")
    i18n.set_language("en")


if __name__ == "__main__":
    main()
