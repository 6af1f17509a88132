"""The HUD's marks over the 3D view: a crosshair at the centre and an arrow toward an orb.

Both are guikit Components drawn with the renderer's primitives (fills and an
image), so they go through the same retained drawing as the rest of the HUD.

The arrow points from the centre of the view toward the nearest orb still to
collect while that orb is outside the view (behind the camera, or past an edge),
and sits at the window's edge on that line (drawn further in where a HUD panel
is there); while the orb is in view the arrow hides, the orb's glow shows where
it is.
"""

from __future__ import annotations

import math
from functools import cache
from typing import Any

import numpy as np

from guikit.gui.component import Component
from guikit.resources import Picture

ARROW_DIRECTIONS = 32
"""The arrow is drawn from one of this many pictures, each turned by 360/32 degrees."""
ARROW_PIXELS = 64


class Crosshair(Component):
    """A plus sign at the centre of the view: two bars with a dark outline.

    Attributes:
        color: the bars' colour; outline: the edge around them.
        thickness: a bar's thickness in pixels.
    """

    def __init__(self) -> None:
        super().__init__()
        self.anchor = "center"
        self.color: tuple[float, float, float, float] = (1.0, 1.0, 1.0, 0.9)
        self.outline: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 0.55)
        self.thickness = 2.0

    @property
    def is_selectable(self) -> bool:
        """False: it only shows."""
        return False

    def fit(self, side: float, thickness: float, color: Any, outline: Any) -> None:
        """Size it: `side` pixels across, bars `thickness` thick, in these colours."""
        self.thickness = float(max(1.0, thickness))
        self.color, self.outline = tuple(color), tuple(outline)
        self.size = (float(side), float(side))
        self.invalidate()

    def draw(self, renderer: Any) -> None:
        """The outline, then the bars, centred in its box (a gap in the middle)."""
        x, y = self._position
        side = self._size[0]
        t = self.thickness
        centre_x, centre_y = round(x + side / 2), round(y + side / 2)
        half = side / 2
        gap = max(1.0, round(side * 0.18))
        arms = ((centre_x - half, centre_y - t / 2, half - gap, t),
                (centre_x + gap, centre_y - t / 2, half - gap, t),
                (centre_x - t / 2, centre_y - half, t, half - gap),
                (centre_x - t / 2, centre_y + gap, t, half - gap))
        for ax, ay, aw, ah in arms:
            renderer.fill_rect((ax - 1, ay - 1, aw + 2, ah + 2), self.outline)
        for arm in arms:
            renderer.fill_rect(arm, self.color)


@cache
def arrow_picture(step: int) -> Picture:
    """The arrow turned by `step` / ARROW_DIRECTIONS of a turn (0 points right; y down).

    A filled triangle with a dark rim, anti-aliased by 4x4 supersampling.
    """
    n = ARROW_PIXELS * 4
    angle = 2.0 * math.pi * step / ARROW_DIRECTIONS
    y, x = (np.mgrid[0:n, 0:n] + 0.5) / n * 2.0 - 1.0
    # Into the arrow's own frame (pointing along +u).
    u = x * math.cos(angle) + y * math.sin(angle)
    v = -x * math.sin(angle) + y * math.cos(angle)

    def triangle(tip: float, back: float, half_width: float) -> np.ndarray:
        inside_back = u >= back
        span = (tip - u) / (tip - back) * half_width
        return inside_back & (u <= tip) & (np.abs(v) <= span)

    rim = triangle(0.92, -0.62, 0.78)
    body = triangle(0.80, -0.50, 0.62)
    rgba = np.zeros((n, n, 4), np.float32)
    rgba[rim] = (0.0, 0.0, 0.0, 0.6)
    rgba[body] = (1.0, 1.0, 1.0, 1.0)
    # Straight alpha, averaged over each 4x4 block (colour weighted by alpha).
    blocks = rgba.reshape(ARROW_PIXELS, 4, ARROW_PIXELS, 4, 4)
    alpha = blocks[..., 3].mean(axis=(1, 3))
    colour = (blocks[..., :3] * blocks[..., 3:]).mean(axis=(1, 3))
    colour = np.where(alpha[..., None] > 0, colour / np.maximum(alpha[..., None], 1e-6), 0.0)
    pixels = np.concatenate([colour, alpha[..., None]], axis=-1)
    return Picture(np.round(pixels * 255).astype(np.uint8), name=f"orb arrow {step}")


class OrbPointer(Component):
    """An arrow at the edge of the free view, toward an orb outside the view.

    `aim(...)` places it each frame; `visible` is False while there is nothing to
    point at (no orb left, or the nearest one in view).

    Attributes:
        direction: the arrow's angle in radians (0 points right, y down), or None.
        tint: the arrow's colour (it multiplies the white picture).
    """

    def __init__(self) -> None:
        super().__init__()
        self.direction: float | None = None
        self.tint: tuple[float, float, float, float] = (0.35, 0.95, 1.0, 0.95)
        self.visible = False

    @property
    def is_selectable(self) -> bool:
        """False: it only shows."""
        return False

    def aim(self, screen_direction: tuple[float, float] | None,
            bounds: tuple[float, float, float, float], side: float,
            avoid: tuple[tuple[float, float, float, float], ...] = ()) -> None:
        """Point toward `screen_direction` (dx, dy from the centre, y down) from the edge.

        Args:
            screen_direction: where the orb is from the view's centre, or None to hide.
            bounds: the (x, y, width, height) the arrow stays in (the window less a margin).
            side: the arrow's size in pixels.
            avoid: rectangles the arrow must not cover (the HUD's panels): it is drawn
                further in along its line until it clears them.
        """
        fx, fy, fw, fh = bounds
        if screen_direction is None or fw < side or fh < side:
            self.visible = False
            self.direction = None
            return
        dx, dy = screen_direction
        length = math.hypot(dx, dy)
        if length < 1e-9:
            dx, dy, length = 0.0, -1.0, 1.0
        dx, dy = dx / length, dy / length
        # From the centre of `bounds` along the direction to its edge (less half the arrow),
        # then back toward the centre while it would cover a panel.
        cx, cy = fx + fw / 2, fy + fh / 2
        reach_x = (fw - side) / 2 / abs(dx) if abs(dx) > 1e-9 else math.inf
        reach_y = (fh - side) / 2 / abs(dy) if abs(dy) > 1e-9 else math.inf
        reach = min(reach_x, reach_y)
        step = max(1.0, side / 4)
        while reach > 0 and any(_overlap((cx + dx * reach - side / 2, cy + dy * reach - side / 2,
                                          side, side), rect) for rect in avoid):
            reach -= step
        x, y = cx + dx * max(0.0, reach) - side / 2, cy + dy * max(0.0, reach) - side / 2
        self.direction = math.atan2(dy, dx)
        self.position = (round(x), round(y))
        self.size = (side, side)
        self.visible = True
        self.invalidate()

    def draw(self, renderer: Any) -> None:
        """The arrow picture nearest the direction, tinted."""
        if self.direction is None:
            return
        step = round(self.direction / (2 * math.pi) * ARROW_DIRECTIONS) % ARROW_DIRECTIONS
        x, y = self._position
        renderer.image(arrow_picture(step), (x, y, *self._size), tint=self.tint)


def _overlap(a: tuple[float, float, float, float], b: tuple[float, float, float, float]) -> bool:
    return a[0] < b[0] + b[2] and b[0] < a[0] + a[2] and a[1] < b[1] + b[3] and b[1] < a[1] + a[3]


def screen_direction(view: np.ndarray, proj: np.ndarray, point: Any,
                     margin: float = 0.0) -> tuple[float, float] | None:
    """Where `point` is from the view's centre (dx, dy in NDC, y down), or None when in view.

    Args:
        view, proj: the camera's view and projection matrices.
        point: the world position.
        margin: how far inside the edges (in NDC, 0..1) a point still counts as out of view.

    Returns:
        None while the point is in front of the camera and inside the view; else the
        direction toward it on the screen (for a point behind the camera, the side it
        is on, so the arrow says which way to turn).
    """
    eye = view @ np.array([*point, 1.0])
    clip = proj @ eye
    if clip[3] > 1e-6:
        ndc_x, ndc_y = clip[0] / clip[3], clip[1] / clip[3]
        if abs(ndc_x) <= 1.0 - margin and abs(ndc_y) <= 1.0 - margin:
            return None
        return float(ndc_x), float(-ndc_y)
    # Behind the camera: point to the side to turn toward (left or right), tilted up or
    # down a little where it is above or below.
    x, y = float(eye[0]), float(eye[1])
    tilt = -y / (abs(x) + abs(y) + 1e-6)
    return (1.0 if x >= 0 else -1.0), max(-0.5, min(0.5, tilt))


__all__ = ["ARROW_DIRECTIONS", "Crosshair", "OrbPointer", "arrow_picture", "screen_direction"]
