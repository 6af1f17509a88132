"""Colour checks the accessibility guidelines ask for: contrast, and colour blindness.

- `contrast_ratio(text, background)`: WCAG 2.2's contrast ratio, from 1 (none) to
  21 (black on white). Level AA asks 4.5 for text (3 for large text, 24 px or 19 px
  bold), AAA 7. A translucent text colour is first blended over its background.
- `simulate(colour, deficiency)`: how a colour looks with protanopia, deuteranopia
  or tritanopia (Machado, Oliveira and Fernandes 2009, severity 1.0, applied to
  linear RGB), so a pair of colours that must stay apart can be checked as a
  colour-blind player sees them.
- `delta_e(a, b)`: the CIEDE2000 difference of two colours (about 2.3 is "just
  noticeable"; game UIs want tens, since the colours also have to be told apart at
  a glance, small, and in motion).

Colours are (r, g, b) or (r, g, b, a) with channels from 0 to 1, or "#rrggbb[aa]"
strings, as in the theme files. No numpy: a handful of colours per check.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

Colour = Sequence[float] | str

AA_TEXT = 4.5
"""WCAG 2.2 level AA's minimum contrast ratio for text."""
AA_LARGE_TEXT = 3.0
"""Level AA's minimum for large text (24 px, or 19 px bold) and for UI components."""

# Machado et al. 2009, severity 1.0, for linear RGB.
_MACHADO = {
    "protanopia": ((0.152286, 1.052583, -0.204868),
                   (0.114503, 0.786281, 0.099216),
                   (-0.003882, -0.048116, 1.051998)),
    "deuteranopia": ((0.367322, 0.860646, -0.227968),
                     (0.280085, 0.672501, 0.047413),
                     (-0.011820, 0.042940, 0.968881)),
    "tritanopia": ((1.255528, -0.076749, -0.178779),
                   (-0.078411, 0.930809, 0.147602),
                   (0.004733, 0.691367, 0.303900)),
}
DEFICIENCIES = tuple(_MACHADO)
"""The colour vision deficiencies `simulate` knows."""


def rgba(colour: Colour) -> tuple[float, float, float, float]:
    """A colour as four floats from 0 to 1.

    Raises:
        ValueError: for a string that is not "#rrggbb" or "#rrggbbaa", or channels out
            of range.
    """
    if isinstance(colour, str):
        text = colour.strip().lstrip("#")
        if len(text) not in (6, 8) or any(c not in "0123456789abcdefABCDEF" for c in text):
            raise ValueError(f"a colour string is '#rrggbb' or '#rrggbbaa', got {colour!r}")
        channels = [int(text[i:i + 2], 16) / 255.0 for i in range(0, len(text), 2)]
    else:
        channels = [float(c) for c in colour]
    if len(channels) == 3:
        channels.append(1.0)
    if len(channels) != 4 or not all(0.0 <= c <= 1.0 for c in channels):
        raise ValueError(f"a colour is 3 or 4 channels from 0 to 1, got {colour!r}")
    return channels[0], channels[1], channels[2], channels[3]


def _linear(channel: float) -> float:
    return channel / 12.92 if channel <= 0.04045 else ((channel + 0.055) / 1.055) ** 2.4


def _encoded(channel: float) -> float:
    channel = min(1.0, max(0.0, channel))
    return channel * 12.92 if channel <= 0.0031308 else 1.055 * channel ** (1 / 2.4) - 0.055


def over(colour: Colour, background: Colour) -> tuple[float, float, float]:
    """`colour` blended over an opaque `background` (sRGB values, as a renderer blends)."""
    r, g, b, a = rgba(colour)
    br, bg, bb, _ = rgba(background)
    return (r * a + br * (1 - a), g * a + bg * (1 - a), b * a + bb * (1 - a))


def relative_luminance(colour: Colour) -> float:
    """WCAG's relative luminance of an opaque colour, from 0 (black) to 1 (white)."""
    r, g, b, _ = rgba(colour)
    return 0.2126 * _linear(r) + 0.7152 * _linear(g) + 0.0722 * _linear(b)


def contrast_ratio(text: Colour, background: Colour) -> float:
    """WCAG 2.2's contrast ratio of `text` over `background` (1 to 21)."""
    first = relative_luminance(over(text, background))
    second = relative_luminance(over(background, (0.0, 0.0, 0.0)))
    light, dark = max(first, second), min(first, second)
    return (light + 0.05) / (dark + 0.05)


def simulate(colour: Colour, deficiency: str) -> tuple[float, float, float]:
    """How `colour` looks with `deficiency` (one of DEFICIENCIES), as sRGB from 0 to 1.

    Raises:
        ValueError: for an unknown deficiency.
    """
    matrix = _MACHADO.get(deficiency)
    if matrix is None:
        raise ValueError(f"unknown colour vision deficiency {deficiency!r}; known: "
                         f"{', '.join(DEFICIENCIES)}")
    r, g, b, _ = rgba(colour)
    linear = (_linear(r), _linear(g), _linear(b))
    red, green, blue = (_encoded(sum(row[i] * linear[i] for i in range(3))) for row in matrix)
    return (red, green, blue)


def _lab(colour: Colour) -> tuple[float, float, float]:
    r, g, b, _ = rgba(colour)
    lr, lg, lb = _linear(r), _linear(g), _linear(b)
    x = (0.4124564 * lr + 0.3575761 * lg + 0.1804375 * lb) / 0.95047
    y = 0.2126729 * lr + 0.7151522 * lg + 0.0721750 * lb
    z = (0.0193339 * lr + 0.1191920 * lg + 0.9503041 * lb) / 1.08883

    def f(t: float) -> float:
        return t ** (1 / 3) if t > (6 / 29) ** 3 else t / (3 * (6 / 29) ** 2) + 4 / 29

    fx, fy, fz = f(x), f(y), f(z)
    return 116 * fy - 16, 500 * (fx - fy), 200 * (fy - fz)


def delta_e(first: Colour | tuple[float, float, float], second: Colour) -> float:
    """The CIEDE2000 colour difference of two sRGB colours."""
    return delta_e_lab(_lab(first), _lab(second))


def delta_e_lab(lab1: tuple[float, float, float], lab2: tuple[float, float, float]) -> float:
    """CIEDE2000 between two CIELAB colours (Sharma, Wu and Dalal 2005)."""
    l1, a1, b1 = lab1
    l2, a2, b2 = lab2
    c_mean = (math.hypot(a1, b1) + math.hypot(a2, b2)) / 2
    g = 0.5 * (1 - math.sqrt(c_mean ** 7 / (c_mean ** 7 + 25 ** 7)))
    a1p, a2p = a1 * (1 + g), a2 * (1 + g)
    c1p, c2p = math.hypot(a1p, b1), math.hypot(a2p, b2)
    h1p = math.degrees(math.atan2(b1, a1p)) % 360 if c1p else 0.0
    h2p = math.degrees(math.atan2(b2, a2p)) % 360 if c2p else 0.0
    dl, dc = l2 - l1, c2p - c1p
    dh = 0.0
    if c1p * c2p:
        dh = h2p - h1p
        if dh > 180:
            dh -= 360
        elif dh < -180:
            dh += 360
    d_big_h = 2 * math.sqrt(c1p * c2p) * math.sin(math.radians(dh / 2))
    l_mean, cp_mean = (l1 + l2) / 2, (c1p + c2p) / 2
    if c1p * c2p == 0:
        h_mean = h1p + h2p
    elif abs(h1p - h2p) <= 180:
        h_mean = (h1p + h2p) / 2
    else:
        h_mean = (h1p + h2p + 360) / 2 if h1p + h2p < 360 else (h1p + h2p - 360) / 2
    t = (1 - 0.17 * math.cos(math.radians(h_mean - 30)) + 0.24 * math.cos(math.radians(
        2 * h_mean)) + 0.32 * math.cos(math.radians(3 * h_mean + 6))
         - 0.20 * math.cos(math.radians(4 * h_mean - 63)))
    d_theta = 30 * math.exp(-(((h_mean - 275) / 25) ** 2))
    r_c = 2 * math.sqrt(cp_mean ** 7 / (cp_mean ** 7 + 25 ** 7))
    s_l = 1 + 0.015 * (l_mean - 50) ** 2 / math.sqrt(20 + (l_mean - 50) ** 2)
    s_c = 1 + 0.045 * cp_mean
    s_h = 1 + 0.015 * cp_mean * t
    r_t = -math.sin(math.radians(2 * d_theta)) * r_c
    return math.sqrt((dl / s_l) ** 2 + (dc / s_c) ** 2 + (d_big_h / s_h) ** 2
                     + r_t * (dc / s_c) * (d_big_h / s_h))


def distinct_for_all(first: Colour, second: Colour) -> float:
    """The smallest CIEDE2000 difference of two colours over normal vision and each of
    DEFICIENCIES: how far apart they stay for the player who sees them closest."""
    seen = [delta_e(first, second)]
    seen.extend(delta_e(simulate(first, kind), simulate(second, kind))
                for kind in DEFICIENCIES)
    return min(seen)


__all__ = ["AA_LARGE_TEXT", "AA_TEXT", "DEFICIENCIES", "contrast_ratio", "delta_e",
           "delta_e_lab", "distinct_for_all", "over", "relative_luminance", "rgba",
           "simulate"]
