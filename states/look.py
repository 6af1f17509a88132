"""How the demo's screens look: colours, the background, text, and their layout columns.

Screens are designed at 720 pixels high and scale with the window's height,
so the menus keep their proportions at any size.
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import Any

from guikit import Button, Label, VBox
from guikit.theme import Color

DESIGN_HEIGHT = 720
MAX_SCALE = 8.0
"""The most the screens grow (a 5760-pixel-high window): text designed at up to
128 pixels then stays within the 1..1024 pixels a font can rasterise, however
tall the window."""
MAX_TEXT_SIZE = 1024
DEFAULT_SIZE = (1280, 720)
MENU_BUTTON = (300, 52)

TITLE_COLOR: Color = (1.0, 1.0, 1.0, 1.0)
ACCENT_COLOR: Color = (0.98, 0.76, 0.35, 1.0)
SUBTLE_COLOR: Color = (0.66, 0.71, 0.80, 1.0)
PANEL_COLOR: Color = (0.02, 0.03, 0.06, 0.45)
BACKGROUND_TOP: Color = (0.05, 0.07, 0.12, 1.0)
BACKGROUND_BOTTOM: Color = (0.16, 0.13, 0.24, 1.0)
GRADIENT_BANDS = 90


def screen_size(context: Any) -> tuple[int, int]:
    """The framebuffer size the Application keeps in the context, or 1280 x 720."""
    width, height = getattr(context, "window_size", None) or DEFAULT_SIZE
    return max(1, int(width)), max(1, int(height))


def scaled(value: float, height: int) -> int:
    """`value` designed at 720 pixels high, for a screen `height` pixels high.

    Every screen's sizes come through here, so this is where they are bounded:
    the scale stops growing at `MAX_SCALE`, and the result is at least 1.
    """
    scale = min(max(height, 1) / DESIGN_HEIGHT, MAX_SCALE)
    return max(1, round(value * scale))


def text_size(value: float, height: int) -> int:
    """A text size designed at 720 pixels high, scaled like `scaled`, within 1..1024."""
    return min(scaled(value, height), MAX_TEXT_SIZE)


def scaled_size(size: tuple[float, float], height: int) -> tuple[int, int]:
    """A (width, height) designed at 720 pixels high, scaled like `scaled`."""
    return scaled(size[0], height), scaled(size[1], height)


def fill(renderer: Any, rect: tuple[float, float, float, float], color: Color) -> None:
    """Fill a rectangle (x, y, width, height) with a straight-alpha colour."""
    renderer.fill_rect(rect, color)


def draw_background(renderer: Any, width: int, height: int) -> None:
    """A dark vertical gradient, navy at the top to plum at the bottom."""
    top, bottom = BACKGROUND_TOP, BACKGROUND_BOTTOM
    for band in range(GRADIENT_BANDS):
        t = band / (GRADIENT_BANDS - 1)
        color = tuple(a + (b - a) * t for a, b in zip(top, bottom, strict=True))
        y0 = round(band * height / GRADIENT_BANDS)
        y1 = round((band + 1) * height / GRADIENT_BANDS)
        renderer.fill_rect((0, y0, width, y1 - y0), color)


def font(context: Any, bold: bool = False) -> Any:
    """The demo's "regular" or "bold" font from `context.fonts`, else guikit's default."""
    name = "bold" if bold else "regular"
    fonts = getattr(context, "fonts", None)
    if fonts is not None and name in fonts:
        return fonts.get(name)
    from guikit.text.font import default_font

    return default_font(bold=bold)


def text_centred(renderer: Any, text: str, centre_x: float, top: float, *, size: int,
                 color: Color, font: Any) -> None:
    """Draw one line of text horizontally centred on `centre_x`, its line box at `top`.

    `size` is kept within the 1..1024 pixels a font can rasterise."""
    size = min(max(int(size), 1), MAX_TEXT_SIZE)
    width, _ = renderer.measure(text, font, size)
    renderer.text(text, (round(centre_x - width / 2), round(top)), font=font, size=size,
                  color=color)


MIN_TEXT_SIZE = 9
"""Text never gets smaller than this, however small the window (320 x 180 stays legible)."""


def scaled_text(value: float, height: int) -> int:
    """A text size designed at 720 pixels high, scaled like `scaled`, within
    MIN_TEXT_SIZE..MAX_TEXT_SIZE."""
    return min(max(MIN_TEXT_SIZE, scaled(value, height)), MAX_TEXT_SIZE)


def screen_column(context: Any, *, offset: float = 0.0) -> VBox:
    """The root of a menu screen: a centred column, `offset` (design px) below the centre."""
    box = VBox(anchor="center", align="center")
    box.window_size = screen_size(context)
    box.anchor_offset = (0, scaled(offset, screen_size(context)[1]))
    return box


def heading(context: Any, text: str, *, color: Color = TITLE_COLOR, bold: bool = True) -> Label:
    """A heading label in the demo's font (its size is set by `fit_screen`)."""
    return Label(text, font=font(context, bold=bold), color=color)


def menu_buttons(context: Any, entries: Iterable[tuple[str, Any]]) -> VBox:
    """A column of equally wide menu buttons, one per (caption, callback)."""
    box = VBox(align="stretch")
    for text, callback in entries:
        box.pack(Button(text, on_click=callback))
    return box


def fit_menu_buttons(box: VBox, height: int) -> None:
    """Size a `menu_buttons` column for a screen `height` pixels high."""
    box.spacing = scaled(16, height)
    width, button_height = scaled_size(MENU_BUTTON, height)
    for button in box.children:
        button.text_size = scaled_text(21, height)
        # The design size, or what the caption needs when the window is tiny.
        need_width, need_height = button.measure(button.layout_theme)
        button.size = (max(width, need_width), max(button_height, need_height))


__all__ = [
    "ACCENT_COLOR", "DEFAULT_SIZE", "DESIGN_HEIGHT", "MAX_SCALE", "MAX_TEXT_SIZE", "MENU_BUTTON",
    "MIN_TEXT_SIZE", "PANEL_COLOR",
    "SUBTLE_COLOR", "TITLE_COLOR", "draw_background", "fill", "fit_menu_buttons",
    "font", "heading", "menu_buttons", "scaled", "scaled_size", "scaled_text",
    "screen_column", "screen_size", "text_centred", "text_size",
]
