"""Random ray directions over the hemisphere around a surface normal."""

from __future__ import annotations

from typing import Literal

import numpy as np
from numba import njit, prange
from numpy.typing import NDArray

Weighting = Literal["uniform", "cosine"]
WEIGHTINGS: tuple[str, ...] = ("uniform", "cosine")


@njit(parallel=True, cache=True, nogil=True)
def _directions(uniform, normals, cosine, out):
    """The kernel of `hemisphere_directions`: one triangle's rays per iteration."""
    for t in prange(normals.shape[0]):
        nx, ny, nz = normals[t, 0], normals[t, 1], normals[t, 2]
        for k in range(uniform.shape[1]):
            # A uniform unit vector (Archimedes: z uniform in [-1, 1], angle uniform).
            z = 1.0 - 2.0 * uniform[t, k, 0]
            phi = 2.0 * np.pi * uniform[t, k, 1]
            r = np.sqrt(max(0.0, 1.0 - z * z))
            x = r * np.cos(phi)
            y = r * np.sin(phi)
            if cosine:
                # normal + uniform unit vector, normalised, is cosine-distributed.
                x += nx
                y += ny
                z += nz
                length = np.sqrt(x * x + y * y + z * z)
                if length > 1e-9:
                    x /= length
                    y /= length
                    z /= length
                else:  # s was exactly -normal
                    x, y, z = nx, ny, nz
            elif x * nx + y * ny + z * nz < 0:
                # Flipped onto the normal's side: uniform over the hemisphere.
                x, y, z = -x, -y, -z
            out[t, k, 0] = x
            out[t, k, 1] = y
            out[t, k, 2] = z


def hemisphere_directions(
    normals: NDArray[np.float64],
    rays: int,
    rng: np.random.Generator,
    weighting: Weighting = "uniform",
) -> NDArray[np.float32]:
    """`rays` random unit directions on the side of each normal.

    "uniform" spreads them evenly over the hemisphere (the design's choice:
    Luna's demo keeps the upper half of uniform directions), which is a
    uniform direction flipped onto the normal's side. "cosine" makes them
    denser towards the normal in proportion to the cosine of the angle,
    which is normal + a uniform unit vector, normalised.

    Args:
        normals: T x 3 unit normals.
        rays: Directions per normal.
        rng: Source of randomness: two uniform numbers per direction, drawn
            in order, so the same state gives the same directions.
        weighting: "uniform" or "cosine".

    Returns:
        T x rays x 3 float32 unit directions.

    Raises:
        ValueError: weighting is neither "uniform" nor "cosine".
    """
    if weighting not in WEIGHTINGS:
        raise ValueError(f"weighting must be one of {WEIGHTINGS}, got {weighting!r}")
    uniform = rng.random((len(normals), rays, 2))
    out = np.empty((len(normals), rays, 3), np.float32)
    _directions(uniform, np.ascontiguousarray(normals, dtype=np.float64),
                weighting == "cosine", out)
    return out
