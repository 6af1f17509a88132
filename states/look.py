"""How the demo's screens look: colours, the background, centred text, layout.

Screens are designed at 720 pixels high and scale with the window's height,
so the menus keep their proportions at any size.
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import Any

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


def column(buttons: Iterable[Any], *, centre_x: float, top: float,
           button_size: tuple[int, int], spacing: int, text_size: int) -> None:
    """Stack buttons in a column centred on `centre_x`, the first one's top at `top`."""
    width, height = button_size
    left = round(centre_x - width / 2)
    for index, button in enumerate(buttons):
        button.position = (left, round(top + index * (height + spacing)))
        button.size = (width, height)
        button.text_size = text_size


def menu_column(buttons: Iterable[Any], size: tuple[int, int], top_fraction: float) -> None:
    """Lay out a screen's menu buttons: centred, the column's top at `top_fraction` of
    the height, with the menu's button size, spacing and text size for that height."""
    width, height = size
    column(buttons, centre_x=width / 2, top=height * top_fraction,
           button_size=scaled_size(MENU_BUTTON, height), spacing=scaled(16, height),
           text_size=text_size(21, height))


__all__ = [
    "ACCENT_COLOR", "DEFAULT_SIZE", "DESIGN_HEIGHT", "MAX_SCALE", "MAX_TEXT_SIZE", "MENU_BUTTON",
    "PANEL_COLOR", "SUBTLE_COLOR", "TITLE_COLOR", "column", "draw_background", "fill", "font",
    "menu_column", "scaled", "scaled_size", "screen_size", "text_centred", "text_size",
]
