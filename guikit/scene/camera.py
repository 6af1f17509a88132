"""A free-fly camera with OpenGL matrix conventions and no GL dependency.

Matrices are numpy float32 4x4 in maths layout: row-major, applied as
``M @ v`` to column vectors. View space looks down -z, y up; the projection
maps view depth [near, far] to clip z in [-1, 1] (OpenGL). At yaw 0 and
pitch 0 the camera faces world +z.
"""

from __future__ import annotations

import logging
import math

import numpy as np

_log = logging.getLogger(__name__)

MAX_PITCH = math.radians(89.0)
"""Pitch is clamped to +-89 degrees so the view never flips over the pole."""

WORLD_UP = np.array([0.0, 1.0, 0.0])
MAX_POSITION = 1e9
"""A move that would take a coordinate past this is ignored: the float32 view
matrix would overflow (and long before that, nothing would be visible)."""


def perspective(fov_y: float, aspect: float, near: float, far: float) -> np.ndarray:
    """An OpenGL perspective projection (clip z in [-1, 1], camera looking down -z).

    Args:
        fov_y: vertical field of view in radians.
        aspect: width / height.
        near: distance to the near plane, > 0.
        far: distance to the far plane, > near.

    Returns:
        float32 4x4 row-major matrix.

    Raises:
        ValueError: on a non-positive aspect, fov outside (0, pi) or bad planes.
    """
    if not 0.0 < fov_y < math.pi:
        raise ValueError(f"fov_y must be in (0, pi) radians, got {fov_y!r}")
    if not aspect > 0.0:
        raise ValueError(f"aspect must be > 0, got {aspect!r}")
    if not 0.0 < near < far:
        raise ValueError(f"need 0 < near < far, got near={near!r} far={far!r}")
    f = 1.0 / math.tan(fov_y / 2.0)
    m = np.zeros((4, 4), dtype=np.float64)
    m[0, 0] = f / aspect
    m[1, 1] = f
    m[2, 2] = (far + near) / (near - far)
    m[2, 3] = 2.0 * far * near / (near - far)
    m[3, 2] = -1.0
    return m.astype(np.float32)


def look_to(position: np.ndarray, forward: np.ndarray,
            up: np.ndarray = WORLD_UP) -> np.ndarray:
    """The view matrix of an eye at `position` looking along `forward`.

    Args:
        position: eye position in world space, shape (3,).
        forward: viewing direction, shape (3,), not parallel to `up`.
        up: world up direction.

    Returns:
        float32 4x4 row-major matrix mapping world to view space.
    """
    f = np.asarray(forward, dtype=np.float64)
    f = f / np.linalg.norm(f)
    r = np.cross(f, np.asarray(up, dtype=np.float64))
    r /= np.linalg.norm(r)
    u = np.cross(r, f)
    view = np.identity(4)
    view[0, :3], view[1, :3], view[2, :3] = r, u, -f
    view[:3, 3] = -view[:3, :3] @ np.asarray(position, dtype=np.float64)
    return view.astype(np.float32)


class FlyCamera:
    """A yaw/pitch camera that moves along its own axes.

    Yaw turns about world +y: yaw 0 faces +z and a positive yaw turns towards
    +x, which at yaw 0 is the camera's left (`right` = forward x up = -x: the
    world is right-handed). Pitch tilts up (positive) or down and is clamped to
    +-89 degrees.

    Args:
        position: start position in world units.
        yaw: start yaw in radians.
        pitch: start pitch in radians.
        fov_y: vertical field of view in radians.
        near: near plane distance.
        far: far plane distance.
    """

    def __init__(self, position: tuple[float, float, float] = (0.0, 2.0, -15.0),
                 yaw: float = 0.0, pitch: float = 0.0, fov_y: float = 0.25 * math.pi,
                 near: float = 1.0, far: float = 1000.0) -> None:
        if not 0.0 < near < far:
            raise ValueError(f"need 0 < near < far, got near={near!r} far={far!r}")
        if not 0.0 < fov_y < math.pi:
            raise ValueError(f"fov_y must be in (0, pi) radians, got {fov_y!r}")
        self.position = np.array(position, dtype=np.float64).reshape(3)
        self.yaw = float(yaw)
        self.pitch = _clamp_pitch(float(pitch))
        self.fov_y = float(fov_y)
        self.near = float(near)
        self.far = float(far)

    @property
    def forward(self) -> np.ndarray:
        """Unit viewing direction in world space, float64 (3,)."""
        cp = math.cos(self.pitch)
        return np.array([math.sin(self.yaw) * cp, math.sin(self.pitch),
                         math.cos(self.yaw) * cp])

    @property
    def right(self) -> np.ndarray:
        """Unit direction to the right of the view, horizontal, float64 (3,)."""
        # cross(forward, up) with the pitch factored out: always horizontal.
        return np.array([-math.cos(self.yaw), 0.0, math.sin(self.yaw)])

    @property
    def up(self) -> np.ndarray:
        """Unit up direction of the view (perpendicular to forward and right)."""
        return np.cross(self.right, self.forward)

    def move(self, forward: float, right: float, up: float) -> None:
        """Move along the camera's forward, right and up axes, in world units.

        A move that is not finite (or would take the position past the float
        range) is ignored, with one logged warning: a window system or a test
        can send anything, and a nan position would blank every later frame.
        """
        with np.errstate(over="ignore", invalid="ignore"):
            moved = self.position + (forward * self.forward + right * self.right + up * self.up)
        values = (forward, right, up, *moved)
        if _accept("move", _all_finite(values) and np.abs(moved).max() <= MAX_POSITION, values):
            self.position = moved

    def turn(self, dyaw: float, dpitch: float) -> None:
        """Turn by `dyaw` and `dpitch` radians; pitch stays within +-89 degrees.

        Non-finite deltas (a mouse delta of inf or nan) are ignored, with one
        logged warning, so yaw and pitch always stay finite.
        """
        values = (dyaw, dpitch, self.yaw + dyaw, self.pitch + dpitch)
        if not _accept("turn", _all_finite(values), values):
            return
        self.yaw = math.remainder(self.yaw + dyaw, 2.0 * math.pi)
        self.pitch = _clamp_pitch(self.pitch + dpitch)

    def view_matrix(self) -> np.ndarray:
        """World-to-view matrix, float32 4x4 row-major (view space looks down -z)."""
        return look_to(self.position, self.forward)

    def projection_matrix(self, aspect: float) -> np.ndarray:
        """OpenGL perspective projection for `aspect` = width / height, float32 4x4."""
        return perspective(self.fov_y, aspect, self.near, self.far)


_warned: set[str] = set()


def _all_finite(values: tuple[float, ...]) -> bool:
    return all(math.isfinite(v) for v in values)


def _accept(what: str, ok: bool, values: tuple[float, ...]) -> bool:
    """`ok`; when False, log one warning per kind of call (turn, move)."""
    if not ok and what not in _warned:
        _warned.add(what)
        _log.warning("FlyCamera.%s ignored non-finite or out-of-range input %r (logged once)",
                     what, values)
    return ok


def _clamp_pitch(pitch: float) -> float:
    return max(-MAX_PITCH, min(MAX_PITCH, pitch))


__all__ = ["MAX_PITCH", "FlyCamera", "look_to", "perspective"]
