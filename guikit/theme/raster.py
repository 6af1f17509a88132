"""The rounded-box rasteriser: anti-aliased 9-slice images drawn in numpy from colours."""

from __future__ import annotations

from functools import cache

import numpy as np

from guikit.resources import Picture
from guikit.theme.color import Color


def rounded_box(
    *,
    fill: Color,
    fill_bottom: Color | None = None,
    border: Color | None = None,
    border_width: int = 0,
    radius: int = 6,
    glow: Color | None = None,
    glow_size: int = 0,
    highlight: float = 0.0,
) -> tuple[Picture, tuple[int, int, int, int]]:
    """Draw an anti-aliased rounded box for 9-slicing, and its margins.

    The image is tall enough that the gradient lies in the stretching middle band,
    so it spreads over any button height.

    Args:
        fill: colour at the top of the inside.
        fill_bottom: colour at the bottom of the inside (a vertical gradient), or None.
        border: border colour, or None for no border.
        border_width: border thickness in pixels.
        radius: corner radius in pixels.
        glow: colour of a soft halo outside the box, or None.
        glow_size: how far the halo reaches, in pixels (it is the skin's outset).
        highlight: strength (0..1) of a 1-pixel light line along the inside top edge.

    Returns:
        (image, margins) where margins are (left, top, right, bottom).
    """
    glow_px = glow_size if glow is not None else 0
    corner = max(radius, border_width) + 1
    margin = corner + glow_px
    middle = 32
    size_x = 2 * margin + 4
    size_y = 2 * margin + middle
    ys, xs = np.mgrid[0:size_y, 0:size_x].astype(np.float32) + 0.5
    # Signed distance to the box (negative inside), the box inset by the glow.
    half_w, half_h = size_x / 2 - glow_px, size_y / 2 - glow_px
    qx = np.abs(xs - size_x / 2) - (half_w - radius)
    qy = np.abs(ys - size_y / 2) - (half_h - radius)
    outside = np.hypot(np.maximum(qx, 0), np.maximum(qy, 0))
    distance = outside + np.minimum(np.maximum(qx, qy), 0) - radius
    shape = np.clip(0.5 - distance, 0.0, 1.0)
    inner = np.clip(0.5 - (distance + border_width), 0.0, 1.0) if border is not None else shape
    top = np.array(fill, np.float32)
    bottom = np.array(fill_bottom if fill_bottom is not None else fill, np.float32)
    t = np.clip((ys - margin) / middle, 0.0, 1.0)[..., None]
    inside = top * (1 - t) + bottom * t
    if highlight > 0:
        line = (np.abs(ys - (glow_px + border_width + 1.0)) < 0.75)[..., None] * highlight
        inside = inside + (1.0 - inside) * line * np.array([1, 1, 1, 0], np.float32)
    edge = np.array(border if border is not None else fill, np.float32)
    # Premultiply to blend the layers, then go back to straight alpha for a Picture.
    pre_inside = inside * inside[..., 3:4]
    pre_edge = edge * edge[..., 3:4]
    rgba = pre_inside * inner[..., None] + pre_edge * (shape - inner)[..., None]
    if glow is not None and glow_px:
        falloff = np.clip(1.0 - distance / glow_px, 0.0, 1.0) ** 2 * (distance > 0)
        halo = np.array(glow, np.float32)
        rgba = rgba + (halo * halo[3])[None, None, :] * (falloff * (1.0 - shape))[..., None]
    alpha = rgba[..., 3:4]
    color = np.where(alpha > 1e-6, rgba[..., :3] / np.maximum(alpha, 1e-6), 0.0)
    straight = np.concatenate([color, alpha], axis=2)
    pixels = np.clip(np.round(straight * 255.0), 0, 255).astype(np.uint8)
    return Picture(pixels, name="rounded box"), (margin, margin, margin, margin)


@cache
def cached_box(
    fill: Color, fill_bottom: Color | None, border: Color | None, border_width: int,
    radius: int, glow: Color | None, glow_size: int, highlight: float,
) -> tuple[Picture, tuple[int, int, int, int]]:
    """`rounded_box` drawn once per distinct look: reloading a theme reuses its images."""
    return rounded_box(fill=fill, fill_bottom=fill_bottom, border=border,
                       border_width=border_width, radius=radius, glow=glow,
                       glow_size=glow_size, highlight=highlight)
