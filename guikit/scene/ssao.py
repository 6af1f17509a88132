"""The CPU side of SSAO: offset vectors, the random-vector map and blur weights.

Pure numpy, so tests and the docs can inspect what the shaders are given.
"""

from __future__ import annotations

import math

import numpy as np

RANDOM_MAP_SIZE = 256
"""The random-vector texture is 256 x 256 (Luna)."""

BLUR_SIGMA = 2.5
BLUR_RADIUS = 5
BLUR_NORMAL_THRESHOLD = 0.8
"""A blur neighbour counts only if its normal's dot with the centre's is at least this."""
BLUR_DEPTH_THRESHOLD = 0.2
"""... and its view depth differs from the centre's by at most this."""


def offset_vectors(seed: int = 0) -> np.ndarray:
    """Luna's 14 sample offsets: cube corners then face centres, opposite ones
    alternating (so any prefix stays spread out), each scaled to a random length
    in [0.25, 1].

    Returns:
        float32 (14, 3).
    """
    corners_and_faces = np.array([
        (1, 1, 1), (-1, -1, -1),
        (-1, 1, 1), (1, -1, -1),
        (1, 1, -1), (-1, -1, 1),
        (-1, 1, -1), (1, -1, 1),
        (-1, 0, 0), (1, 0, 0),
        (0, -1, 0), (0, 1, 0),
        (0, 0, -1), (0, 0, 1),
    ], dtype=np.float64)
    rng = np.random.default_rng(seed)
    lengths = rng.uniform(0.25, 1.0, size=(14, 1))
    unit = corners_and_faces / np.linalg.norm(corners_and_faces, axis=1, keepdims=True)
    return (unit * lengths).astype(np.float32)


def random_vector_map(seed: int = 1, size: int = RANDOM_MAP_SIZE) -> np.ndarray:
    """Random RGBA8 texels in [0, 255]; the shader maps them to [-1, 1].

    Returns:
        uint8 (size, size, 4).
    """
    rng = np.random.default_rng(seed)
    return rng.integers(0, 256, size=(size, size, 4), dtype=np.uint8)


def blur_weights(sigma: float = BLUR_SIGMA, radius: int = BLUR_RADIUS) -> np.ndarray:
    """Normalised Gaussian weights, float32 (2 * radius + 1,) (11 for Luna's 2.5 / 5)."""
    x = np.arange(-radius, radius + 1, dtype=np.float64)
    w = np.exp(-(x * x) / (2.0 * sigma * sigma))
    return (w / w.sum()).astype(np.float32)


def blur_radius(sigma: float) -> int:
    """Taps each side for a Gaussian of `sigma` texels: 3 sigma, at most Luna's 5
    (the edge test covers 5 neighbours each side). Past 3 sigma a tap weighs
    under 1 % of the centre's."""
    return max(1, min(BLUR_RADIUS, math.ceil(3.0 * sigma)))


def texture_matrix() -> np.ndarray:
    """Maps clip coordinates [-1, 1] to texture coordinates [0, 1] (float32 4x4)."""
    t = np.identity(4, dtype=np.float32)
    t[0, 0] = t[1, 1] = t[2, 2] = 0.5
    t[:3, 3] = 0.5
    return t


ACCESS_RANGE = 2.0
"""Packed access maps hold access / 2 (see ao_common.glsl)."""
GUIDE_DEPTH_RANGE = 255.0


def _pack16(values: np.ndarray) -> np.ndarray:
    s = np.floor(np.clip(values, 0.0, 1.0) * 65535.0 + 0.5).astype(np.uint32)
    return np.stack([s >> 8, s & 255], axis=-1).astype(np.uint8)


def pack_access(access: np.ndarray) -> np.ndarray:
    """Access (H, W) as the AO passes write it: uint8 (H, W, 4), 16 bits in R and G."""
    rg = _pack16(np.asarray(access, np.float64) / ACCESS_RANGE)
    out = np.zeros((*rg.shape[:-1], 4), np.uint8)
    out[..., :2] = rg
    out[..., 3] = 255
    return out


def pack_guide(normals: np.ndarray, depth: np.ndarray) -> np.ndarray:
    """Normals (H, W, 3) and view depth (H, W) as the blur guide (see ao_common.glsl):
    uint8 (H, W, 4), the normal's x and y in R and G, then the depth to 15 bits
    (B the high 8, A the low 7) with the sign of the normal's z as A's top bit."""
    n = np.asarray(normals, np.float64)
    q = np.floor(np.clip(np.asarray(depth, np.float64) / GUIDE_DEPTH_RANGE, 0, 1)
                 * 32767 + 0.5).astype(np.uint32)
    out = np.empty((*q.shape, 4), np.uint8)
    out[..., :2] = np.floor((0.5 * n[..., :2] + 0.5) * 255.0 + 0.5).astype(np.uint8)
    out[..., 2] = q >> 7
    out[..., 3] = (q & 127) + 128 * (n[..., 2] < 0)
    return out


def half_size(width: int, height: int, scale: float) -> tuple[int, int]:
    """The AO map's size for a window and resolution scale (at least 1 x 1)."""
    return max(1, math.ceil(width * scale)), max(1, math.ceil(height * scale))


__all__ = ["BLUR_DEPTH_THRESHOLD", "BLUR_NORMAL_THRESHOLD", "BLUR_RADIUS", "BLUR_SIGMA",
           "RANDOM_MAP_SIZE", "blur_radius", "blur_weights", "half_size", "offset_vectors",
           "pack_access", "pack_guide", "random_vector_map", "texture_matrix"]
