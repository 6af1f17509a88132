"""Checks on meshes and rays handed to the baker, with errors that name the bad element."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray


def _as_numeric(name: str, value: ArrayLike) -> NDArray:
    try:
        array = np.asarray(value)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{name} is not a numeric array: {exc}") from exc
    if array.dtype.kind not in "iuf":
        raise ValueError(f"{name} must be a real numeric array, got dtype {array.dtype}")
    return array


def _check_vectors(name: str, array: NDArray) -> NDArray:
    if array.size == 0:
        return array.reshape(0, 3)
    if array.ndim != 2 or array.shape[1] != 3:
        raise ValueError(f"{name} must have shape (N, 3), got {array.shape}")
    return array


def check_finite(name: str, array: NDArray) -> None:
    """Raise ValueError naming the first element of `array` that is NaN or infinite."""
    if array.dtype.kind != "f":
        return
    bad = ~np.isfinite(array)
    if bad.any():
        index = tuple(int(i) for i in np.argwhere(bad)[0])
        where = ", ".join(str(i) for i in index)
        raise ValueError(f"{name}[{where}] is {array[index]}: every value must be finite")


FLOAT32_MAX = float(np.finfo(np.float32).max)


def check_float32_range(name: str, array: NDArray) -> None:
    """Raise ValueError naming the first value of `array` that float32 cannot hold.

    The ray kernels work in float32, where such a value turns into inf and
    its triangle silently misses every ray.
    """
    too_big = np.abs(array) > FLOAT32_MAX
    if too_big.any():
        index = tuple(int(i) for i in np.argwhere(too_big)[0])
        where = ", ".join(str(i) for i in index)
        raise ValueError(f"{name}[{where}] = {float(array[index]):g} overflows float32 "
                         f"(largest {FLOAT32_MAX:.4g}), which the ray tests use")


def check_positions(positions: ArrayLike) -> NDArray[np.float64]:
    """Return positions as a Vx3 float64 array, or raise ValueError.

    Raises:
        ValueError: the array is not real numbers, not Vx3, holds NaN or inf,
            or a value too large for float32.
    """
    array = _check_vectors("positions", _as_numeric("positions", positions))
    check_finite("positions", array)
    checked = np.ascontiguousarray(array, dtype=np.float64)
    check_float32_range("positions", checked)
    return checked


def check_indices(indices: ArrayLike, n_vertices: int) -> NDArray[np.int64]:
    """Return triangle indices as a Tx3 int64 array, or raise ValueError.

    Raises:
        ValueError: the array is not integers, not Tx3, or an index is outside
            0 .. n_vertices - 1 (the first such index is named).
    """
    array = np.asarray(indices)
    if array.size == 0:
        return np.zeros((0, 3), np.int64)
    if array.dtype.kind not in "iu":
        raise ValueError(f"indices must be integers, got dtype {array.dtype}")
    array = _check_vectors("indices", array)
    bad = (array < 0) | (array >= n_vertices)
    if bad.any():
        row, col = (int(i) for i in np.argwhere(bad)[0])
        raise ValueError(
            f"indices[{row}, {col}] = {int(array[row, col])} is out of range "
            f"for {n_vertices} vertices"
        )
    return np.ascontiguousarray(array, dtype=np.int64)


def check_mesh(
    positions: ArrayLike, indices: ArrayLike
) -> tuple[NDArray[np.float64], NDArray[np.int64]]:
    """Validate a triangle mesh; see `check_positions` and `check_indices`."""
    checked = check_positions(positions)
    return checked, check_indices(indices, checked.shape[0])


def check_rays(
    origins: ArrayLike, directions: ArrayLike
) -> tuple[NDArray[np.float32], NDArray[np.float32]]:
    """Return rays as two C-contiguous Nx3 float32 arrays, or raise ValueError."""
    o = _check_vectors("origins", _as_numeric("origins", origins))
    d = _check_vectors("directions", _as_numeric("directions", directions))
    if o.shape != d.shape:
        raise ValueError(f"origins {o.shape} and directions {d.shape} differ in shape")
    return (
        np.ascontiguousarray(o, dtype=np.float32),
        np.ascontiguousarray(d, dtype=np.float32),
    )


def check_max_distance(max_distance: ArrayLike, n_rays: int) -> NDArray[np.float32]:
    """Broadcast a scalar or per-ray maximum distance to n_rays float32 values.

    Raises:
        ValueError: the value is not real, NaN, or has the wrong length.
    """
    array = _as_numeric("max_distance", max_distance)
    if array.ndim == 0:
        array = np.full(n_rays, array, np.float32)
    elif array.shape != (n_rays,):
        raise ValueError(
            f"max_distance must be a number or have shape ({n_rays},), got {array.shape}"
        )
    if array.dtype.kind == "f" and np.isnan(array).any():
        index = int(np.flatnonzero(np.isnan(array))[0])
        raise ValueError(f"max_distance[{index}] is nan")
    return np.ascontiguousarray(array, dtype=np.float32)
