"""The camera as a sphere against the scene's simple colliders, sliding along walls.

Every collider answers one question, `closest_point(p)`: the point of its solid
nearest to `p`. A sphere of radius r at p overlaps the collider when that point
is nearer than r, and is pushed out along the line between them; for a centre
inside the solid the push goes out through the nearest face. Moving in steps no
longer than half the radius, with a push-out after each, makes the camera slide
along whatever it meets instead of stopping dead or tunnelling through.

Colliders are built from the scene's objects by name (`arena_for_scene`), so
they follow the scene's layout: "floor" bounds the arena, "box" and "knot" are
boxes around their meshes, "column ..." vertical cylinders, "sphere ..." spheres.
Pure numpy and math: no GL, usable by tests and tools.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import numpy as np

CAMERA_RADIUS = 0.3
"""The camera's collision sphere, in scene units (its near plane sits well inside it)."""

CEILING = 8.0
"""How high the camera may fly above the floor."""

RESOLVE_PASSES = 8
"""Push-out rounds per step; touching colliders (a sphere on its column) need a few."""


def _vector(values: Iterable[float]) -> np.ndarray:
    return np.asarray(tuple(values), dtype=np.float64).reshape(3)


@dataclass(frozen=True)
class SphereCollider:
    """A solid ball."""

    center: tuple[float, float, float]
    radius: float

    def bounds(self) -> tuple[np.ndarray, float]:
        """A sphere (centre, radius) around the solid, for quick rejection."""
        return _vector(self.center), float(self.radius)

    def closest_point(self, p: np.ndarray) -> np.ndarray:
        c = _vector(self.center)
        d = p - c
        length = float(np.linalg.norm(d))
        if length <= self.radius:
            return p.copy()
        return c + d * (self.radius / length)

    def exit_point(self, p: np.ndarray) -> np.ndarray:
        """For `p` inside: the nearest point on the surface."""
        c = _vector(self.center)
        d = p - c
        length = float(np.linalg.norm(d))
        if length < 1e-12:
            d, length = np.array([0.0, 1.0, 0.0]), 1.0
        return c + d * (self.radius / length)


@dataclass(frozen=True)
class CylinderCollider:
    """A solid upright cylinder (axis along +y) from `bottom` to `top`."""

    x: float
    z: float
    radius: float
    bottom: float
    top: float

    def bounds(self) -> tuple[np.ndarray, float]:
        half = (self.top - self.bottom) / 2
        return np.array([self.x, self.bottom + half, self.z]), float(np.hypot(self.radius, half))

    def closest_point(self, p: np.ndarray) -> np.ndarray:
        dx, dz = p[0] - self.x, p[2] - self.z
        planar = math.hypot(dx, dz)
        scale = 1.0 if planar <= self.radius else self.radius / planar
        y = min(max(p[1], self.bottom), self.top)
        return np.array([self.x + dx * scale, y, self.z + dz * scale])

    def exit_point(self, p: np.ndarray) -> np.ndarray:
        dx, dz = p[0] - self.x, p[2] - self.z
        planar = math.hypot(dx, dz)
        side = self.radius - planar
        up, down = self.top - p[1], p[1] - self.bottom
        if side <= min(up, down):
            if planar < 1e-12:
                dx, dz, planar = 1.0, 0.0, 1.0
            k = self.radius / planar
            return np.array([self.x + dx * k, p[1], self.z + dz * k])
        return np.array([p[0], self.top if up <= down else self.bottom, p[2]])


@dataclass(frozen=True)
class BoxCollider:
    """A solid axis-aligned box from `low` to `high` corners."""

    low: tuple[float, float, float]
    high: tuple[float, float, float]

    def bounds(self) -> tuple[np.ndarray, float]:
        low, high = _vector(self.low), _vector(self.high)
        return (low + high) / 2, float(np.linalg.norm(high - low) / 2)

    def closest_point(self, p: np.ndarray) -> np.ndarray:
        return np.clip(p, _vector(self.low), _vector(self.high))

    def exit_point(self, p: np.ndarray) -> np.ndarray:
        low, high = _vector(self.low), _vector(self.high)
        to_low, to_high = p - low, high - p
        axis_low, axis_high = int(np.argmin(to_low)), int(np.argmin(to_high))
        out = p.copy()
        if to_low[axis_low] < to_high[axis_high]:
            out[axis_low] = low[axis_low]
        else:
            out[axis_high] = high[axis_high]
        return out


Collider = SphereCollider | CylinderCollider | BoxCollider


def _push_out(p: np.ndarray, radius: float, collider: Collider) -> tuple[np.ndarray, float]:
    """`p` moved just clear of `collider`, and how deep it was (0 when clear)."""
    q = collider.closest_point(p)
    d = p - q
    distance = float(np.linalg.norm(d))
    if distance >= radius:
        return p, 0.0
    if distance > 1e-9:
        return q + d * (radius / distance), radius - distance
    # The centre is inside the solid: leave through the nearest surface.
    surface = collider.exit_point(p)
    outward = surface - p
    depth = float(np.linalg.norm(outward))
    if depth < 1e-12:
        outward, depth = np.array([0.0, 1.0, 0.0]), 0.0
    return surface + outward / max(depth, 1e-12) * radius, radius + depth


@dataclass
class Arena:
    """Colliders and the box the camera must stay in.

    Attributes:
        colliders: the solids.
        low: the lowest corner the camera's centre may reach (x, y, z).
        high: the highest corner.
        radius: the camera's collision radius.
    """

    colliders: Sequence[Collider]
    low: tuple[float, float, float]
    high: tuple[float, float, float]
    radius: float = CAMERA_RADIUS

    def __post_init__(self) -> None:
        self.colliders = tuple(self.colliders)
        bounds = [c.bounds() for c in self.colliders]
        self._centres = np.array([b[0] for b in bounds]).reshape(-1, 3)
        self._reaches = np.array([b[1] for b in bounds])
        self._low, self._high = _vector(self.low), _vector(self.high)

    def near(self, p: np.ndarray, radius: float) -> list[Collider]:
        """The colliders whose bounding spheres a sphere at `p` may touch."""
        if not self.colliders:
            return []
        distance = np.linalg.norm(self._centres - p, axis=1)
        return [self.colliders[i] for i in np.flatnonzero(distance < self._reaches + radius)]

    def clamp(self, p: np.ndarray) -> np.ndarray:
        """`p` kept inside the arena's bounds."""
        return np.clip(p, self._low, self._high)

    def penetration(self, p: Iterable[float], radius: float | None = None) -> float:
        """How deep a sphere at `p` reaches into the deepest collider (0 when clear)."""
        r = self.radius if radius is None else radius
        point = _vector(p)
        worst = 0.0
        for collider in self.near(point, r):
            distance = float(np.linalg.norm(point - collider.closest_point(point)))
            worst = max(worst, r - distance)
        return worst

    def is_clear(self, p: Iterable[float], radius: float | None = None,
                 tolerance: float = 1e-6) -> bool:
        """True when a sphere at `p` overlaps no collider and lies inside the bounds."""
        point = _vector(p)
        inside = bool(np.all(point >= self._low - tolerance)
                      and np.all(point <= self._high + tolerance))
        return inside and self.penetration(point, radius) <= tolerance

    def resolve(self, p: Iterable[float]) -> np.ndarray:
        """`p` pushed out of every collider and into the bounds (a few rounds)."""
        point = self.clamp(_vector(p))
        nearby = self.near(point, 2 * self.radius)
        for _ in range(RESOLVE_PASSES):
            deepest = 0.0
            for collider in nearby:
                point, depth = _push_out(point, self.radius, collider)
                deepest = max(deepest, depth)
            point = self.clamp(point)
            if deepest <= 1e-9:
                break
        return point

    def move(self, start: Iterable[float], delta: Iterable[float]) -> np.ndarray:
        """Where a sphere starting at `start` ends after trying to move by `delta`.

        The move is split into steps of at most half the radius; each step is
        pushed out of what it hit, so the sphere slides along walls. A step
        whose push-out still overlaps something (a tight corner) is not taken.
        Non-finite input moves nothing.
        """
        here = _vector(start)
        step = _vector(delta)
        if not (np.all(np.isfinite(here)) and np.all(np.isfinite(step))):
            return here
        length = float(np.linalg.norm(step))
        count = max(1, math.ceil(length / (0.5 * self.radius)))
        for _ in range(count):
            candidate = self.resolve(here + step / count)
            if self.is_clear(candidate):
                here = candidate
        return here


def arena_for_scene(scene: object, radius: float = CAMERA_RADIUS) -> Arena:
    """The colliders of the demo scene's objects, found by name.

    Args:
        scene: a `guikit.scene.scene.Scene` (objects named as in `demo_scene`).
        radius: the camera's collision radius.

    Raises:
        ValueError: when the scene has no "floor" to bound the arena.
    """
    colliders: list[Collider] = []
    floor = None
    for obj in getattr(scene, "objects", ()):
        positions = np.asarray(obj.mesh.positions, dtype=np.float64)
        low, high = positions.min(axis=0), positions.max(axis=0)
        centre = (low + high) / 2
        if obj.name == "floor":
            floor = (low, high)
        elif obj.name.startswith("column"):
            colliders.append(CylinderCollider(float(centre[0]), float(centre[2]),
                                              float((high[0] - low[0]) / 2),
                                              float(low[1]), float(high[1])))
        elif obj.name.startswith("sphere"):
            colliders.append(SphereCollider(tuple(centre), float((high - low).max() / 2)))
        else:  # the box, the knot and anything new: a box around the mesh
            colliders.append(BoxCollider(tuple(low), tuple(high)))
    if floor is None:
        raise ValueError("the scene has no object named 'floor' to bound the arena")
    low, high = floor
    return Arena(colliders, (float(low[0]), float(low[1]) + radius, float(low[2])),
                 (float(high[0]), float(low[1]) + CEILING, float(high[2])), radius)


__all__ = ["CAMERA_RADIUS", "CEILING", "Arena", "BoxCollider", "Collider", "CylinderCollider",
           "SphereCollider", "arena_for_scene"]
