"""The demo scene as data: objects with materials, lights and the shadow frustum.

This follows the scene of Frank Luna's DirectX 12 SSAO demo (constants in
shared/REFERENCE.md), with a generated grooved knot in place of the skull.
Pure numpy; `guikit.scene.renderer` turns it into GL buffers.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from guikit.scene.camera import look_to
from guikit.scene.geometry import (
    Mesh,
    box,
    cylinder,
    grid,
    merge,
    scaling,
    sphere,
    translation,
)

log = logging.getLogger(__name__)

DEFAULT_MESH = Path(__file__).resolve().parents[1] / "data" / "meshes" / "knot.obj"
"""The centre-piece mesh (written by assets/make_mesh.py; package data, so a wheel has it)."""

LIGHT_SPEED = 0.1
"""How fast the lights turn about +y, radians per second (Luna's demo)."""

AMBIENT_LIGHT = (0.4, 0.4, 0.6)
SHADOW_RADIUS = math.sqrt(10.0**2 + 15.0**2)
"""Radius of the sphere the shadow map must cover (the floor's half-diagonal)."""


@dataclass(frozen=True)
class Material:
    """Blinn-Phong material: diffuse albedo, Schlick F0 and roughness in [0, 1]."""

    albedo: tuple[float, float, float]
    fresnel: float = 0.02
    roughness: float = 0.7


@dataclass(frozen=True)
class SceneObject:
    """A mesh already in world space, with its material.

    `casts_shadow` False leaves it out of the shadow map (the floor: nothing
    lies below it, and it covers most of the map).
    """

    name: str
    mesh: Mesh
    material: Material
    casts_shadow: bool = True


@dataclass(frozen=True)
class DirectionalLight:
    """A light shining along `direction` (unit, world space) with RGB `strength`."""

    direction: tuple[float, float, float]
    strength: tuple[float, float, float]

    def rotated(self, angle: float) -> DirectionalLight:
        """This light turned by `angle` radians about +y."""
        c, s = math.cos(angle), math.sin(angle)
        x, y, z = self.direction
        return DirectionalLight((c * x + s * z, y, -s * x + c * z), self.strength)


LIGHTS = (
    DirectionalLight((0.57735, -0.57735, 0.57735), (0.4, 0.4, 0.5)),
    DirectionalLight((-0.57735, -0.57735, 0.57735), (0.1, 0.1, 0.1)),
    DirectionalLight((0.0, -0.707, -0.707), (0.0, 0.0, 0.0)),
)
"""Luna's three lights; the first casts the shadows."""

TILE = Material((0.78, 0.78, 0.74), 0.02, 0.8)
BRICK = Material((0.76, 0.46, 0.36), 0.02, 0.9)
STONE = Material((0.82, 0.74, 0.6), 0.03, 0.7)
MIRROR = Material((0.36, 0.46, 0.62), 0.1, 0.25)
IVORY = Material((0.9, 0.87, 0.78), 0.05, 0.4)


@dataclass
class Scene:
    """Objects, lights and ambient light of a scene.

    Attributes:
        objects: the meshes with their materials, in world space.
        lights: directional lights; lights[0] casts shadows.
        ambient: ambient light colour.
        shadow_center: centre of the sphere the shadow map covers.
        shadow_radius: its radius.
    """

    objects: list[SceneObject]
    lights: tuple[DirectionalLight, ...] = LIGHTS
    ambient: tuple[float, float, float] = AMBIENT_LIGHT
    shadow_center: tuple[float, float, float] = (0.0, 0.0, 0.0)
    shadow_radius: float = SHADOW_RADIUS
    _merged: Mesh | None = field(default=None, repr=False)

    @property
    def merged(self) -> Mesh:
        """All objects as one mesh (the renderer draws the scene in one call)."""
        if self._merged is None:
            self._merged = merge([o.mesh for o in self.objects])[0]
        return self._merged

    @property
    def triangle_count(self) -> int:
        """Triangles in the scene."""
        return self.merged.triangle_count

    def triangles(self, matrix: np.ndarray | None = None) -> np.ndarray:
        """Every triangle's corners, float32 (T, 3, 3), optionally moved by a 4x4 `matrix`."""
        tris = self.merged.triangles().astype(np.float64)
        if matrix is not None:
            m = np.asarray(matrix, np.float64)
            tris = tris @ m[:3, :3].T + m[:3, 3]
        return tris.astype(np.float32)

    @property
    def shadow_index_start(self) -> int:
        """Index (into merged.indices, flattened) where the shadow casters begin.

        Objects that cast no shadow are skipped only while they come first; one
        after a caster is drawn into the shadow map anyway.
        """
        start = 0
        for obj in self.objects:
            if obj.casts_shadow:
                break
            start += 3 * obj.mesh.triangle_count
        return start

    @property
    def materials(self) -> list[Material]:
        """The distinct materials, in the order objects first use them."""
        found: list[Material] = []
        for obj in self.objects:
            if obj.material not in found:
                found.append(obj.material)
        return found

    def vertex_data(self, access: np.ndarray | None = None) -> np.ndarray:
        """Interleaved float32 vertices: position 3, normal 3, albedo 3, fresnel,
        roughness, baked access (1 where `access` is None), material index (into
        `materials`; the normal pass writes it for the deferred lighting)."""
        materials = self.materials
        parts = []
        for obj in self.objects:
            n = len(obj.mesh.positions)
            m = obj.material
            material = np.tile([*m.albedo, m.fresnel, m.roughness], (n, 1))
            parts.append(np.hstack([obj.mesh.positions, obj.mesh.normals, material]))
        data = np.vstack(parts).astype(np.float32)
        baked = np.ones((len(data), 1), np.float32) if access is None else \
            np.asarray(access, np.float32).reshape(-1, 1)
        if len(baked) != len(data):
            raise ValueError(f"access has {len(baked)} values for {len(data)} vertices")
        index = np.concatenate([np.full(len(o.mesh.positions), materials.index(o.material),
                                        np.float32) for o in self.objects])
        return np.ascontiguousarray(np.hstack([data, baked, index[:, None]]))

    def lights_at(self, angle: float) -> tuple[DirectionalLight, ...]:
        """The lights after turning `angle` radians about +y."""
        return tuple(light.rotated(angle) for light in self.lights)

    def shadow_matrices(self, light: DirectionalLight) -> tuple[np.ndarray, np.ndarray]:
        """View and orthographic projection of the shadow map for `light` (float32 4x4)."""
        d = np.asarray(light.direction, np.float64)
        d /= np.linalg.norm(d)
        c = np.asarray(self.shadow_center, np.float64)
        r = self.shadow_radius
        up = np.array([0.0, 1.0, 0.0]) if abs(d[1]) < 0.99 else np.array([0.0, 0.0, 1.0])
        view = look_to(c - 2.0 * r * d, d, up)
        # The sphere sits at depth 2r in light view space; near r, far 3r.
        proj = np.identity(4)
        proj[0, 0] = proj[1, 1] = 1.0 / r
        proj[2, 2] = -2.0 / (2.0 * r)
        proj[2, 3] = -(3.0 * r + r) / (2.0 * r)
        return view, proj.astype(np.float32)


def load_detail_mesh(path: str | Path = DEFAULT_MESH) -> Mesh:
    """Load the centre-piece OBJ with `guikit.meshio.load_obj` (smooth normals if it has none).

    Raises:
        FileNotFoundError: the file does not exist.
        ValueError: the file is malformed (the message names the line).
    """
    from guikit.meshio import load_obj

    loaded = load_obj(path)
    uvs = loaded.uvs if loaded.missing_uv_line() is None else None  # used by AO maps
    return Mesh(loaded.positions, loaded.normals, np.asarray(loaded.indices, np.int64), uvs)


def demo_scene(detail: Mesh | None = None, mesh_path: str | Path | None = None) -> Scene:
    """Luna's SSAO scene: grid floor, box, five rows of columns with spheres, centre mesh.

    Args:
        detail: the centre-piece mesh in its own space (bottom at y 0); None loads
            `mesh_path` (a sphere stands in, with an error logged, if that fails).
        mesh_path: the OBJ to load when `detail` is None (default `DEFAULT_MESH`).
    """
    if detail is None:
        try:
            detail = load_detail_mesh(mesh_path or DEFAULT_MESH)
        except (OSError, ValueError) as error:
            # A missing or corrupt asset must not stop the game: show a plain
            # stand-in and say why.
            log.error("cannot load the centre mesh, using a sphere instead: %s", error)
            detail = sphere(0.55, slices=48, stacks=32).transformed(translation(0, 0.55, 0))
    objects = [
        SceneObject("floor", grid(20.0, 30.0, 60, 40), TILE, casts_shadow=False),
        SceneObject("box", box().transformed(translation(0, 0.5, 0) @ scaling(2, 1, 2)), BRICK),
        SceneObject("knot", detail.transformed(translation(0, 1.0, 0) @ scaling(0.9, 0.9, 0.9)),
                    IVORY),
    ]
    column = cylinder(0.5, 0.5, 3.0, slices=24, stacks=6)
    ball = sphere(0.5, slices=20, stacks=14)
    for i in range(5):
        z = -10.0 + 5.0 * i
        for x in (-5.0, 5.0):
            objects.append(SceneObject(f"column {x:+.0f},{z:+.0f}",
                                       column.transformed(translation(x, 1.5, z)), STONE))
            objects.append(SceneObject(f"sphere {x:+.0f},{z:+.0f}",
                                       ball.transformed(translation(x, 3.5, z)), MIRROR))
    return Scene(objects)


__all__ = ["AMBIENT_LIGHT", "DEFAULT_MESH", "LIGHTS", "LIGHT_SPEED", "SHADOW_RADIUS",
           "DirectionalLight", "Material", "Scene", "SceneObject", "demo_scene",
           "load_detail_mesh"]
