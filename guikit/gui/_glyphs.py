"""Small anti-aliased shapes drawn in numpy: a check mark and the selector's arrows.

Renderers draw rectangles, text and images; a tick or a triangle is an image made
once per (shape, size, colour) and kept, so both renderers draw the same pixels.
"""

from __future__ import annotations

from functools import cache

import numpy as np

from guikit.resources import Picture
from guikit.theme import Color


def _segment_distance(xs: np.ndarray, ys: np.ndarray, a: tuple[float, float],
                      b: tuple[float, float]) -> np.ndarray:
    ax, ay = a
    bx, by = b
    dx, dy = bx - ax, by - ay
    t = np.clip(((xs - ax) * dx + (ys - ay) * dy) / (dx * dx + dy * dy), 0.0, 1.0)
    return np.hypot(xs - (ax + t * dx), ys - (ay + t * dy))


def _image(coverage: np.ndarray, color: Color, name: str) -> Picture:
    rgba = np.empty((*coverage.shape, 4), np.uint8)
    rgba[..., :3] = np.round(np.array(color[:3]) * 255.0).astype(np.uint8)
    rgba[..., 3] = np.round(np.clip(coverage, 0.0, 1.0) * color[3] * 255.0).astype(np.uint8)
    return Picture(rgba, name=name)


@cache
def check_mark(size: int, color: Color) -> Picture:
    """A tick filling a `size` x `size` square, strokes about size/7 thick."""
    ys, xs = np.mgrid[0:size, 0:size].astype(np.float32) + 0.5
    s = float(size)
    points = ((0.18 * s, 0.52 * s), (0.42 * s, 0.76 * s), (0.82 * s, 0.26 * s))
    distance = np.minimum(_segment_distance(xs, ys, points[0], points[1]),
                          _segment_distance(xs, ys, points[1], points[2]))
    half = max(1.0, s / 14.0)
    return _image(half + 0.5 - distance, color, "check mark")


def _convex(xs: np.ndarray, ys: np.ndarray,
            corners: tuple[tuple[float, float], ...]) -> np.ndarray:
    """Distance inside a convex polygon (positive inside): the nearest edge line's."""
    cx = sum(x for x, _ in corners) / len(corners)
    cy = sum(y for _, y in corners) / len(corners)
    inside = np.full(xs.shape, np.inf, np.float32)
    for (ax, ay), (bx, by) in zip(corners, corners[1:] + corners[:1], strict=True):
        nx, ny = ay - by, bx - ax
        length = float(np.hypot(nx, ny))
        nx, ny = nx / length, ny / length
        if (cx - ax) * nx + (cy - ay) * ny < 0:  # make the normal point inwards
            nx, ny = -nx, -ny
        inside = np.minimum(inside, (xs - ax) * nx + (ys - ay) * ny)
    return inside


@cache
def arrow(size: int, color: Color, pointing: str) -> Picture:
    """A solid triangle in a `size` x `size` square, pointing "left" or "right"."""
    ys, xs = np.mgrid[0:size, 0:size].astype(np.float32) + 0.5
    s = float(size)
    if pointing == "left":
        xs = s - xs
    corners = ((0.3 * s, 0.18 * s), (0.78 * s, 0.5 * s), (0.3 * s, 0.82 * s))
    return _image(_convex(xs, ys, corners) + 0.5, color, f"{pointing} arrow")


__all__ = ["arrow", "check_mark"]
