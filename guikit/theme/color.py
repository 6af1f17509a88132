"""Colours as themes write them: "#rrggbb", "#rrggbbaa", "#rgb" or [r, g, b(, a)]."""

from __future__ import annotations

Color = tuple[float, float, float, float]
"""Straight-alpha RGBA, each channel in [0, 1]."""

WHITE: Color = (1.0, 1.0, 1.0, 1.0)
"""Opaque white, as RGBA floats in 0..1."""
BLACK: Color = (0.0, 0.0, 0.0, 1.0)
"""Opaque black, as RGBA floats in 0..1."""

_FORMS = "a colour is '#rrggbb', '#rrggbbaa', '#rgb' or [r, g, b, a]"


def parse_color(value: object) -> Color:
    """Read "#rgb", "#rrggbb", "#rrggbbaa" or [r, g, b(, a)] with 0-255 channels.

    Raises:
        ValueError: describing what is wrong with the value.
    """
    if isinstance(value, str):
        text = value.strip()
        digits = text[1:] if text.startswith("#") else ""
        if len(digits) == 3:
            digits = "".join(c * 2 for c in digits)
        if len(digits) not in (6, 8) or any(c not in "0123456789abcdefABCDEF" for c in digits):
            raise ValueError(_FORMS)
        channels = [int(digits[i:i + 2], 16) for i in range(0, len(digits), 2)]
    elif isinstance(value, list | tuple) and len(value) in (3, 4):
        # bool is an int in Python; a colour channel of `true` is a mistake, not 1.
        if not all(isinstance(c, int) and not isinstance(c, bool) and 0 <= c <= 255
                   for c in value):
            raise ValueError("colour channels are whole numbers from 0 to 255")
        channels = list(value)
    else:
        raise ValueError(_FORMS)
    if len(channels) == 3:
        channels.append(255)
    r, g, b, a = (c / 255.0 for c in channels)
    return (r, g, b, a)


def fade(color: Color, amount: float) -> Color:
    """The colour with its alpha multiplied by `amount`."""
    r, g, b, a = color
    return (r, g, b, a * amount)
