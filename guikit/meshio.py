"""Reading and writing Wavefront OBJ triangle meshes (numpy only, no GL).

`load_obj` reads the geometry an OBJ file holds: ``v`` positions (extra
per-vertex colour values after x y z are read too), ``vn`` normals, ``vt``
texture coordinates (kept per triangle corner) and ``f`` faces in every index form
(``v``, ``v/vt``, ``v//vn``, ``v/vt/vn``; negative indices count back from the
latest element). Polygons are split into a triangle fan, which is right for
the convex polygons exporters write. Grouping and material statements
(``o``, ``g``, ``s``, ``usemtl``, ``mtllib``) and lines (``l``) are skipped,
as are statements this loader does not know. Any malformed line raises
ValueError naming the file and the line number; so does a value float32
cannot hold (``v 1e39 0 0``). A file that is not UTF-8 text (binary, UTF-16)
raises ValueError naming the file.

`save_obj` writes positions, triangles and optional vertex colours (as
``v x y z r g b``), atomically.
"""

from __future__ import annotations

import codecs
import math
import os
from array import array
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import BinaryIO

import numpy as np
from numpy.typing import ArrayLike, NDArray

_FLOAT32_MAX = float(np.finfo(np.float32).max)


@dataclass(frozen=True)
class Mesh:
    """A triangle mesh.

    Attributes:
        positions: V x 3 float32 vertex positions, in file order.
        normals: V x 3 float32 unit normals per vertex: the file's ``vn`` the
            faces give a vertex, averaged, or when a vertex has none, the
            area-weighted average of the normals of the triangles using it
            (zero for a vertex in no triangle).
        indices: T x 3 int32 vertex indices, counter-clockwise as in the file.
        colors: V x 3 float32 vertex colours when every ``v`` line has them,
            else None.
        uvs: T x 3 x 2 float32 texture coordinates (u, v) of each triangle
            corner, from the faces' ``vt`` indices (a corner without one is
            NaN), or None when no face gives any. Per corner, not per vertex,
            since OBJ lets a vertex have a different ``vt`` in each face
            (seams).
        face_lines: T int32 line numbers of the ``f`` statement each triangle
            came from, so later checks can name the line.
    """

    positions: NDArray[np.float32]
    normals: NDArray[np.float32]
    indices: NDArray[np.int32]
    colors: NDArray[np.float32] | None = None
    uvs: NDArray[np.float32] | None = None
    face_lines: NDArray[np.int32] | None = None

    def missing_uv_line(self) -> int | None:
        """The line of the first face with a corner that has no ``vt``, or None."""
        if self.uvs is None:
            return None
        missing = np.isnan(self.uvs).any(axis=(1, 2))
        if not missing.any():
            return None
        first = int(np.flatnonzero(missing)[0])
        return int(self.face_lines[first]) if self.face_lines is not None else None


class _Reader:
    """Parses one OBJ file line by line into compact arrays (a few bytes per value).

    Python tuples per vertex and corner took about 100 bytes a corner: a
    10-million-triangle file (344 MB) ran out of 4 GB inside the reader.
    """

    def __init__(self, path: str) -> None:
        self.path = path
        self.positions = array("d")
        self.colors = array("d")
        self.colored = 0  # v lines with a colour
        self.normals = array("d")
        self.texcoords = array("d")
        # Per triangle corner: position index, and normal / texcoord index or
        # -1 (those two arrays are made when a face first gives one).
        self.corner_position = array("i")
        self.corner_normal: array | None = None
        self.corner_texcoord: array | None = None
        self.face_lines = array("i")  # per triangle

    @property
    def n_positions(self) -> int:
        return len(self.positions) // 3

    def error(self, line_no: int, message: str) -> ValueError:
        return ValueError(f"{self.path}:{line_no}: {message}")

    def floats(self, line_no: int, keyword: str, fields: list[str], counts: tuple[int, ...]
               ) -> list[float]:
        if len(fields) not in counts:
            wanted = " or ".join(str(c) for c in counts)
            raise self.error(line_no, f"'{keyword}' needs {wanted} numbers, got {len(fields)}")
        try:
            values = [float(f) for f in fields]
        except ValueError:
            raise self.error(line_no, f"'{keyword}' has a value that is not a number: "
                                      f"{' '.join(fields)!r}") from None
        if not all(math.isfinite(v) for v in values):
            raise self.error(line_no, f"'{keyword}' has a value that is not finite: "
                                      f"{' '.join(fields)!r}")
        too_big = [f for f, v in zip(fields, values, strict=True) if abs(v) > _FLOAT32_MAX]
        if too_big:
            raise self.error(line_no, f"'{keyword}' value {too_big[0]} overflows float32 "
                                      f"(largest {_FLOAT32_MAX:.4g})")
        return values

    def line(self, line_no: int, text: str) -> None:
        fields = text.split("#", 1)[0].split()
        if not fields:
            return
        keyword, args = fields[0], fields[1:]
        if keyword == "v":
            values = self.floats(line_no, "v", args, (3, 4, 6, 7))
            self.positions.extend(values[:3])
            if len(values) >= 6:
                self.colors.extend(values[-3:])
                self.colored += 1
        elif keyword == "vn":
            self.normals.extend(self.floats(line_no, "vn", args, (3,)))
        elif keyword == "vt":
            values = self.floats(line_no, "vt", args, (1, 2, 3))
            self.texcoords.extend((values[0], values[1] if len(values) > 1 else 0.0))
        elif keyword == "f":
            self.face(line_no, args)
        # Anything else (o, g, s, usemtl, mtllib, l, ...) carries no triangles.

    def resolve(self, line_no: int, token: str, what: str, count: int) -> int:
        try:
            index = int(token)
        except ValueError:
            raise self.error(line_no, f"face {what} index {token!r} is not an integer") from None
        if index == 0:
            raise self.error(line_no, f"face {what} index 0 is invalid (OBJ counts from 1)")
        resolved = index - 1 if index > 0 else count + index
        if not 0 <= resolved < count:
            raise self.error(line_no, f"face {what} index {index} is out of range: "
                                      f"{count} {what}s defined so far")
        return resolved

    def face(self, line_no: int, args: list[str]) -> None:
        if len(args) < 3:
            raise self.error(line_no, f"face needs at least 3 vertices, got {len(args)}")
        positions, normals, texcoords = [], [], []
        n_positions = self.n_positions
        for token in args:
            parts = token.split("/")
            if len(parts) > 3 or parts[0] == "":
                raise self.error(line_no, f"face vertex {token!r} is not v, v/vt, v//vn or "
                                          "v/vt/vn")
            positions.append(self.resolve(line_no, parts[0], "position", n_positions))
            texcoord = -1
            if len(parts) >= 2 and parts[1] != "":
                texcoord = self.resolve(line_no, parts[1], "texcoord", len(self.texcoords) // 2)
            normal = -1
            if len(parts) == 3 and parts[2] != "":
                normal = self.resolve(line_no, parts[2], "normal", len(self.normals) // 3)
            texcoords.append(texcoord)
            normals.append(normal)
        corners_before = len(self.corner_position)
        self.corner_position.extend(_fan(positions))
        self.face_lines.extend([line_no] * (len(args) - 2))
        if any(k >= 0 for k in normals) and self.corner_normal is None:
            self.corner_normal = array("i", [-1]) * corners_before
        if self.corner_normal is not None:
            self.corner_normal.extend(_fan(normals))
        if any(k >= 0 for k in texcoords) and self.corner_texcoord is None:
            self.corner_texcoord = array("i", [-1]) * corners_before
        if self.corner_texcoord is not None:
            self.corner_texcoord.extend(_fan(texcoords))

    def mesh(self) -> Mesh:
        positions = _as_array(self.positions, np.float64).astype(np.float32).reshape(-1, 3)
        self.positions = array("d")
        corner_position = _as_array(self.corner_position, np.int32)
        indices = corner_position.reshape(-1, 3)
        normals = _vertex_normals(
            positions, indices, _as_array(self.normals, np.float64).reshape(-1, 3),
            corner_position, None if self.corner_normal is None else
            _as_array(self.corner_normal, np.int32))
        colors = None
        if self.colored and self.colored == len(positions):
            colors = _as_array(self.colors, np.float64).astype(np.float32).reshape(-1, 3)
        uvs = None
        if self.corner_texcoord is not None:
            table = np.vstack([_as_array(self.texcoords, np.float64).astype(np.float32)
                               .reshape(-1, 2), np.full((1, 2), np.nan, np.float32)])
            # Index -1 picks the NaN row appended last: corners without vt.
            uvs = table[_as_array(self.corner_texcoord, np.int32)].reshape(-1, 3, 2)
        face_lines = _as_array(self.face_lines, np.int32).copy()
        return Mesh(positions, normals, indices.copy(), colors, uvs, face_lines)


def _fan(corners: list[int]) -> list[int]:
    """A polygon's corners as the triangles of a fan around the first."""
    if len(corners) == 3:
        return corners
    out: list[int] = []
    for k in range(1, len(corners) - 1):
        out += (corners[0], corners[k], corners[k + 1])
    return out


def _as_array(values: array, dtype: type) -> NDArray:
    """A compact array as numpy (no copy when it is not empty)."""
    return np.frombuffer(values, dtype) if len(values) else np.zeros(0, dtype)


# Triangles per batch of the face normals: bounds their float64 temporaries.
_NORMAL_BATCH = 1 << 18


def _vertex_normals(
    positions: NDArray, indices: NDArray, file_normals: NDArray, corner_position: NDArray,
    corner_normal: NDArray | None,
) -> NDArray[np.float32]:
    n_vertices = len(positions)
    summed = np.zeros((n_vertices, 3))
    if corner_normal is not None:
        given = corner_normal >= 0
        for axis in range(3):
            summed[:, axis] = np.bincount(corner_position[given],
                                          file_normals[corner_normal[given], axis],
                                          minlength=n_vertices)
    has_file_normal = np.linalg.norm(summed, axis=1) > 0
    if len(indices) and not has_file_normal.all():
        from_faces = np.zeros((n_vertices, 3))
        for first in range(0, len(indices), _NORMAL_BATCH):
            tris = indices[first:first + _NORMAL_BATCH]
            p0, p1, p2 = (positions[tris[:, k]].astype(np.float64) for k in range(3))
            # Unnormalised cross products weight each face by its area.
            face = np.cross(p1 - p0, p2 - p0)
            for k in range(3):
                for axis in range(3):
                    from_faces[:, axis] += np.bincount(tris[:, k], face[:, axis],
                                                       minlength=n_vertices)
        summed[~has_file_normal] = from_faces[~has_file_normal]
    length = np.linalg.norm(summed, axis=1, keepdims=True)
    return np.divide(summed, length, out=np.zeros_like(summed), where=length > 0).astype(
        np.float32
    )


# Bytes read at a time when checking that a file is UTF-8 text.
_CHUNK = 1 << 20


def _check_text(path: str | os.PathLike[str]) -> None:
    """Raise ValueError naming the file when it is not UTF-8 (or ASCII) text.

    Read a chunk at a time, so a large file is not held in memory twice.
    """
    name = os.fspath(path)
    decoder = codecs.getincrementaldecoder("utf-8")()
    offset = 0
    lines_before = 0
    with open(path, "rb") as handle:
        while True:
            chunk = handle.read(_CHUNK)
            if offset == 0 and chunk[:2] in (b"\xff\xfe", b"\xfe\xff"):
                raise ValueError(f"{name}: is UTF-16 text; an OBJ file must be ASCII or UTF-8")
            if b"\x00" in chunk:
                raise ValueError(f"{name}: is a binary file (it holds NUL bytes), not an OBJ "
                                 "text file")
            try:
                decoder.decode(chunk, final=not chunk)
            except UnicodeDecodeError as exc:
                # exc.start counts from the decoder's pending bytes, at most 3 before chunk.
                pending = len(exc.object) - len(chunk)
                at = exc.start - pending
                line_no = lines_before + chunk[:max(at, 0)].count(b"\n") + 1
                bad = exc.object[exc.start]
                raise ValueError(f"{name}:{line_no}: is not UTF-8 text (byte 0x{bad:02x}); "
                                 "an OBJ file must be ASCII or UTF-8") from None
            if not chunk:
                return
            lines_before += chunk.count(b"\n")
            offset += len(chunk)


def load_obj(path: str | os.PathLike[str]) -> Mesh:
    """Read the triangle mesh in a Wavefront OBJ file.

    The file is read line by line into compact arrays: reading takes about
    three times the file's size in memory at its peak.

    Args:
        path: The .obj file.

    Returns:
        The mesh; see `Mesh` for what each array holds. An empty file gives an
        empty mesh (callers that need triangles check for them).

    Raises:
        OSError: the file cannot be opened or read (FileNotFoundError if missing).
        ValueError: a line is malformed: "<path>:<line>: <what is wrong>", or
            the file is not UTF-8 text: "<path>: <what it is>".
    """
    _check_text(path)
    reader = _Reader(os.fspath(path))
    # utf-8-sig drops a byte order mark, which some editors write; newline="\n"
    # keeps line numbers as "\n" counts them (a lone "\r" is not a line break).
    with open(path, encoding="utf-8-sig", newline="\n") as handle:
        for line_no, text in enumerate(handle, start=1):
            reader.line(line_no, text)
    return reader.mesh()


def save_obj(
    path: str | os.PathLike[str],
    positions: ArrayLike,
    indices: ArrayLike,
    colors: ArrayLike | None = None,
    uvs: ArrayLike | None = None,
) -> None:
    """Write a triangle mesh as OBJ, atomically (temporary file + os.replace).

    Args:
        path: The file to write.
        positions: V x 3 vertex positions.
        indices: T x 3 zero-based vertex indices.
        colors: Optional per-vertex colour: V values (grey, e.g. ambient
            access) or V x 3 RGB, in [0, 1]; written as ``v x y z r g b``.
        uvs: Optional texture coordinates, V x 2 (one ``vt`` per vertex) or
            T x 3 x 2 (one per triangle corner); faces then read ``f v/vt``.

    Raises:
        ValueError: the arrays have the wrong shapes or an index is out of range.
        OSError: the file cannot be written.
    """
    points = np.asarray(positions, np.float64).reshape(-1, 3) if np.size(positions) else \
        np.zeros((0, 3))
    faces = np.asarray(indices).reshape(-1, 3) if np.size(indices) else np.zeros((0, 3), int)
    if np.shape(positions)[-1:] != (3,) and np.size(positions):
        raise ValueError(f"positions must have shape (V, 3), got {np.shape(positions)}")
    if np.size(faces) and (faces.min() < 0 or faces.max() >= len(points)):
        raise ValueError(f"indices must lie in 0 .. {len(points) - 1}")
    rgb = None
    if colors is not None:
        rgb = np.asarray(colors, np.float64)
        if rgb.shape == (len(points),):
            rgb = np.repeat(rgb[:, None], 3, axis=1)
        if rgb.shape != (len(points), 3):
            raise ValueError(f"colors must have shape ({len(points)},) or ({len(points)}, 3), "
                             f"got {np.shape(colors)}")
    lines = ["# written by guikit.meshio"]
    if rgb is None:
        lines += [f"v {x:.9g} {y:.9g} {z:.9g}" for x, y, z in points]
    else:
        lines += [f"v {x:.9g} {y:.9g} {z:.9g} {r:.6g} {g:.6g} {b:.6g}"
                  for (x, y, z), (r, g, b) in zip(points, rgb, strict=True)]
    lines += _uv_lines(faces.astype(np.int64), len(points), uvs)
    _write_text_atomic(Path(path), "\n".join(lines) + "\n")


def _uv_lines(faces: NDArray[np.int64], n_vertices: int, uvs: ArrayLike | None) -> list[str]:
    """The ``vt`` and ``f`` lines: plain faces, or faces naming a texture coordinate."""
    if uvs is None:
        return [f"f {a + 1} {b + 1} {c + 1}" for a, b, c in faces]
    table = np.asarray(uvs, np.float64)
    if table.shape == (n_vertices, 2):
        uv_index = faces
    elif table.shape == (len(faces), 3, 2):
        uv_index = np.arange(3 * len(faces)).reshape(-1, 3)
        table = table.reshape(-1, 2)
    else:
        raise ValueError(f"uvs must have shape ({n_vertices}, 2) or ({len(faces)}, 3, 2), "
                         f"got {table.shape}")
    lines = [f"vt {u:.9g} {v:.9g}" for u, v in table]
    lines += [" ".join(["f"] + [f"{p + 1}/{t + 1}" for p, t in zip(face, uv, strict=True)])
              for face, uv in zip(faces, uv_index, strict=True)]
    return lines


def _write_text_atomic(target: Path, text: str) -> None:
    with atomic_output(target) as handle:
        handle.write(text.encode("utf-8"))


@contextmanager
def atomic_output(target: str | os.PathLike[str]) -> Iterator[BinaryIO]:
    """A binary file handle whose contents replace `target` at once when the block ends.

    Through `guikit.savefile.replacing`: a temporary file beside the target
    with the mode the result keeps (the replaced file's, or for a new file
    0666 less the umask; mkstemp's 0600 had made the bake's outputs private),
    renamed over the target; on an exception the target is left as it was.
    The folder must exist.
    """
    from guikit.savefile import replacing

    with replacing(Path(target), durable=False, make_folders=False) as temp_name, \
            open(temp_name, "wb") as handle:
        yield handle
