"""Which orbs the camera can see, and which of them the frame shows: orbs found on screen.

`expected_orbs` works from the orbs' positions and the scene's depth buffer (the
3D passes' own, at the render scale): an orb in the view whose centre is not
behind the scene's geometry is one the player should see. `shown_orbs` looks at
the frame: an orb is shown where the orb pass brightened the pixels around its
centre (the frame with the orbs against the same frame without them). Together
they say whether what the camera can see is what the player sees, at any
render scale; the orb pass once read the depth at window coordinates from a
smaller 3D buffer and drew nothing at all below scale 1.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    from guikit.app import Application

BRIGHTER = 60.0
"""How much brighter (0..255 luminance) an orb makes the pixels at its centre, at least
(or most of the way to white, over something bright already)."""
EDGE = 6
"""Pixels from the window's edges within which an orb is not counted (half out of view)."""


@dataclass(frozen=True)
class OrbView:
    """One orb as the camera sees it.

    Attributes:
        index: the orb's index in the round.
        pixel: its centre in window pixels (x, y down).
        visible: in the view and in front of the scene's geometry at its centre.
        hidden: clearly behind geometry (the scene is nearer by more than the orb's size
            all around its centre).
    """

    index: int
    pixel: tuple[int, int]
    visible: bool
    hidden: bool


def _view_z(depth: np.ndarray, near: float, far: float) -> np.ndarray:
    ndc = depth * 2.0 - 1.0
    return -2.0 * near * far / (far + near - ndc * (far - near))


def expected_orbs(game: Any, size: tuple[int, int], camera: Any = None) -> list[OrbView]:
    """Every orb still to take that projects into the window, visible or hidden.

    Args:
        game: a GameState that has drawn a frame (its scene renderer holds the depth).
        size: the window's (width, height).
        camera: the camera the frame was drawn with (the game's own by default).
    """
    from .game import objective

    radius = objective.ORB_RADIUS
    camera = camera or game.camera
    renderer = game.scene_view.scene_renderer
    depth = renderer.depth_texture.read()[..., 0].astype(np.float64)  # GL rows: bottom first
    depth_height, depth_width = depth.shape
    scene_z = _view_z(depth, camera.near, camera.far)
    width, height = size
    view = camera.view_matrix().astype(np.float64)
    proj = camera.projection_matrix(width / height).astype(np.float64)
    found = []
    for index in game.round.remaining:
        centre = np.array([*game.round.orbs[index].position, 1.0])
        eye = view @ centre
        clip = proj @ eye
        if clip[3] <= 1e-6:
            continue
        ndc = clip[:3] / clip[3]
        x = (ndc[0] * 0.5 + 0.5) * width
        y_up = (ndc[1] * 0.5 + 0.5) * height
        if not (EDGE <= x < width - EDGE and EDGE <= y_up < height - EDGE):
            continue
        tx = min(depth_width - 1, int(x * depth_width / width))
        ty = min(depth_height - 1, int(y_up * depth_height / height))
        orb_z = eye[2]
        around = scene_z[max(0, ty - 2): ty + 3, max(0, tx - 2): tx + 3]
        visible = orb_z > scene_z[ty, tx] - radius * 0.5
        hidden = bool(np.all(orb_z < around - 3 * radius))
        found.append(OrbView(index, (int(x), int(height - y_up)), bool(visible), hidden))
    return found


def luminance(frame: np.ndarray) -> np.ndarray:
    """Rec. 709 luminance of an RGB(A) uint8 frame, 0..255."""
    return frame[..., :3].astype(np.float64) @ np.array([0.2126, 0.7152, 0.0722])


def brightened(with_orbs: np.ndarray, without: np.ndarray, pixel: tuple[int, int],
               reach: int = 2) -> float:
    """How much brighter the frame is at `pixel` with the orbs, as a share of what it could.

    Over a small square around `pixel`, the most the orbs added to the luminance, as a
    share of min(BRIGHTER, the room left to white): an orb over the bright sky can only
    add what the sky leaves (it glows white there), one over a column adds BRIGHTER or
    more. 1 or more: the orb shows.
    """
    x, y = pixel
    area = (slice(max(0, y - reach), y + reach + 1), slice(max(0, x - reach), x + reach + 1))
    before = luminance(without[area])
    gain = luminance(with_orbs[area]) - before
    room = np.minimum(BRIGHTER, 0.7 * (255.0 - before))
    share = np.where(gain >= 5.0, gain / np.maximum(room, 5.0), 0.0)
    return float(share.max())


def scene_without_orbs(app: Application, game: Any, camera: Any = None) -> np.ndarray:
    """The 3D scene alone, as the last frame drew it (same camera, scale and lights)."""
    from OpenGL import GL

    from guikit.gl import Framebuffer, GLStateSnapshot, read_pixels

    width, height = app.size
    camera = camera or game.camera
    with GLStateSnapshot():
        Framebuffer.use_default(width, height)
        GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
        view = game.scene_view
        scale = view.render_scale
        setting = view.render_scale_setting
        view.set_render_scale(scale)  # the frame's scale, not Auto's next step
        view.draw(width, height, camera)
        view.render_scale_setting = setting
        GL.glFinish()
        GL.glReadBuffer(GL.GL_BACK)
        return read_pixels(0, 0, width, height)


@dataclass(frozen=True)
class OrbCount:
    """What one frame showed of the orbs.

    Attributes:
        scale: the render scale the frame was drawn at.
        expected: the orbs the camera can see.
        shown: those of them the frame shows.
        hidden_shown: orbs clearly behind geometry that the frame shows anyway.
    """

    scale: float
    expected: tuple[int, ...]
    shown: tuple[int, ...]
    hidden_shown: tuple[int, ...]


def count_orbs(app: Application, game: Any) -> OrbCount:
    """Draw a frame of `game` and count its orbs: those the camera sees against those shown.

    The game is frozen for it (its update is not run), so both frames, with and
    without the orbs, show the same instant.
    """
    scene = game.scene_view
    with_orbs = app.read_frame()
    scale = scene.render_scale
    camera = game.view_camera()
    views = expected_orbs(game, app.size, camera)
    without = scene_without_orbs(app, game, camera)
    shown = tuple(v.index for v in views if v.visible
                  and brightened(with_orbs, without, v.pixel) >= 1.0)
    leaked = tuple(v.index for v in views if v.hidden
                   and brightened(with_orbs, without, v.pixel, reach=0) >= 1.0)
    return OrbCount(scale, tuple(v.index for v in views if v.visible), shown, leaked)


__all__ = ["BRIGHTER", "EDGE", "OrbCount", "OrbView", "brightened", "count_orbs",
           "expected_orbs", "luminance", "scene_without_orbs"]
