"""Random ray directions over the hemisphere around a surface normal."""

from __future__ import annotations

from typing import Literal

import numpy as np
from numpy.typing import NDArray

Weighting = Literal["uniform", "cosine"]
WEIGHTINGS: tuple[str, ...] = ("uniform", "cosine")


def unit_sphere(uniform: NDArray[np.float64]) -> NDArray[np.float64]:
    """Map pairs of uniform [0, 1) numbers (... x 2) to uniform unit vectors (... x 3)."""
    z = 1.0 - 2.0 * uniform[..., 0]
    phi = 2.0 * np.pi * uniform[..., 1]
    r = np.sqrt(np.maximum(0.0, 1.0 - z * z))
    return np.stack([r * np.cos(phi), r * np.sin(phi), z], axis=-1)


def hemisphere_directions(
    normals: NDArray[np.float64],
    rays: int,
    rng: np.random.Generator,
    weighting: Weighting = "uniform",
) -> NDArray[np.float64]:
    """`rays` random unit directions on the side of each normal.

    "uniform" spreads them evenly over the hemisphere (the design's choice:
    Luna's demo keeps the upper half of uniform directions), which is a
    uniform direction flipped onto the normal's side. "cosine" makes them
    denser towards the normal in proportion to the cosine of the angle,
    which is normal + a uniform unit vector, normalised.

    Args:
        normals: T x 3 unit normals.
        rays: Directions per normal.
        rng: Source of randomness; the same state gives the same directions.
        weighting: "uniform" or "cosine".

    Returns:
        T x rays x 3 unit directions.

    Raises:
        ValueError: weighting is neither "uniform" nor "cosine".
    """
    if weighting not in WEIGHTINGS:
        raise ValueError(f"weighting must be one of {WEIGHTINGS}, got {weighting!r}")
    sphere = unit_sphere(rng.random((len(normals), rays, 2)))
    n = normals[:, None, :]
    if weighting == "uniform":
        side = np.sign(np.einsum("trk,tk->tr", sphere, normals))
        return sphere * np.where(side < 0, -1.0, 1.0)[..., None]
    lifted = sphere + n
    length = np.linalg.norm(lifted, axis=-1, keepdims=True)
    # normal + s vanishes only when s is exactly -normal: fall back to the normal.
    safe = length[..., 0] > 1e-9
    out = np.broadcast_to(n, lifted.shape).copy()
    out[safe] = lifted[safe] / length[safe]
    return out
